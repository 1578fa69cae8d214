//! `clay remote …`: one session of a running `clayd` (or of several
//! replicas of one store), one function per subcommand. Routing, retries,
//! idempotency keys, frames and exports are `clay-client`'s; this module
//! parses the flags, prints what the calls return and writes the files.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use clay_client::command::{add_bearer, parse_points, press, rule_pb, stroke, with_key};
use clay_client::keys::{command_key, key_prefix};
use clay_client::route::clone_request;
use clay_client::session::Session;
use clay_client::{Repeat, Replicas, Retrying, Route, RoutePolicy, pb};
use clay_core::defaults;

use crate::args::{ConnectArgs, runtime};
use crate::picture::write_grid;

#[derive(Args)]
pub(crate) struct RemoteArgs {
    /// Server address; several replicas of one store, comma-separated.
    #[arg(long, env = "CLAY_ADDR", default_value = "http://127.0.0.1:50051")]
    addr: String,
    /// Seconds to keep sending a call again after the server went away (a
    /// restart, a failover, a drain) or answered that another replica holds
    /// the session; 0: report the first failure. Reads and keyed commands
    /// are sent again, others only where the answer proves they were not
    /// applied.
    #[arg(long, default_value_t = 30.0)]
    retry_for: f64,
    /// Session id (all commands but `create`).
    #[arg(long, env = "CLAY_SESSION")]
    session: Option<String>,
    /// Owner or viewer token of the session.
    #[arg(long, env = "CLAY_TOKEN")]
    token: Option<String>,
    #[command(flatten)]
    connect: ConnectArgs,
    #[command(subcommand)]
    command: RemoteCommand,
}

#[derive(Subcommand)]
enum RemoteCommand {
    /// Create a session from a scenario or a state file; prints its id and tokens.
    Create {
        #[arg(long, conflicts_with = "file")]
        scenario: Option<String>,
        /// An .npz state to upload.
        #[arg(long)]
        file: Option<PathBuf>,
        #[arg(long, default_value_t = 0)]
        size: u32,
        #[arg(long, default_value = "bingham")]
        rule: String,
        #[arg(long, default_value_t = defaults::THRESHOLD)]
        threshold: u32,
        #[arg(long, default_value_t = 1)]
        threads: u32,
    },
    /// Print the session's state.
    Info,
    /// List the operations applied to the session, oldest first.
    History {
        /// The first operation (seq) to list.
        #[arg(long, default_value_t = 1)]
        from: u64,
        /// At most this many.
        #[arg(long, default_value_t = 1000)]
        limit: u64,
    },
    /// Take back the last `--count` operations (owner token): the session
    /// returns to the state just before the earliest of them landed.
    Undo {
        #[arg(long, default_value_t = 1)]
        count: u64,
    },
    /// Apply again the first `--count` undone operations (owner token).
    Redo {
        #[arg(long, default_value_t = 1)]
        count: u64,
    },
    /// A new session from this one's state just before operation `--before`
    /// (0: its current state); prints its id and tokens.
    Fork {
        #[arg(long, default_value_t = 0)]
        before: u64,
        #[arg(long, default_value_t = 0)]
        threads: u32,
    },
    /// Press tool 0 down along the vertical axis, one unit at a time.
    Press {
        #[arg(long, default_value_t = 8)]
        moves: u64,
        /// Run to stability after each move (cap); 0 lets the session run on.
        #[arg(long, default_value_t = defaults::MAX_STEPS)]
        settle: u64,
        /// Idempotency key prefix (move k is `KEY-k`): the same command run
        /// again with the same key applies nothing twice. Default: unique to
        /// this run.
        #[arg(long)]
        key: Option<String>,
    },
    /// Move a tool along the points of a file (`x y [z]` per line).
    Stroke {
        #[arg(long)]
        points: PathBuf,
        #[arg(long, default_value_t = 0)]
        tool: u32,
        #[arg(long, default_value_t = defaults::MAX_STEPS)]
        settle: u64,
        /// Idempotency key of the stroke (as for `press`).
        #[arg(long)]
        key: Option<String>,
    },
    /// Watch the session and write each frame as a PNG. A session at rest
    /// sends no new frame until something changes: the watch says so (on
    /// stderr) and waits, unless `--until-rest`.
    Watch {
        #[arg(long)]
        out: PathBuf,
        /// Stop after this many frames.
        #[arg(long, default_value_t = 30)]
        frames: u64,
        #[arg(long, default_value_t = 10.0)]
        fps: f64,
        /// Stop once the session rests (stable, or stopped by the server's
        /// step cap), after writing that frame.
        #[arg(long)]
        until_rest: bool,
    },
    /// Save the session's state as .npz.
    Export {
        #[arg(long)]
        out: PathBuf,
    },
}

/// The threshold frames are drawn with.
const FRAME_THRESHOLD: u32 = 100;

pub(crate) fn run(a: RemoteArgs) -> Result<()> {
    runtime()?.block_on(remote(a))
}

/// Tells the user that a call is sent again, and where.
fn tell(r: &Retrying<'_>) {
    eprintln!("{}: {} at {} ({:?}); trying {}", r.what, r.status.message(), r.from, r.status.code(), r.to);
}

async fn remote(a: RemoteArgs) -> Result<()> {
    anyhow::ensure!(
        a.retry_for.is_finite() && (0.0..=86_400.0).contains(&a.retry_for),
        "invalid parameter `retry-for`: {} is not a number of seconds in 0..=86400",
        a.retry_for
    );
    let policy = RoutePolicy::new(Duration::from_secs_f64(a.retry_for));
    let replicas = Replicas::parse(&a.addr)?.with_tls(a.connect.tls()?);
    let mut r = Route::connect_first(replicas, policy).await?.on_retry(tell);
    let key = a.connect.create_key.as_deref();
    let need = |v: &Option<String>, what: &str| {
        v.clone().with_context(|| format!("--{what} is required (or CLAY_{})", what.to_uppercase()))
    };
    let session = || -> Result<Session> { Ok(Session::new(need(&a.session, "session")?, need(&a.token, "token")?)) };
    match a.command {
        RemoteCommand::Create { scenario, file, size, rule, threshold, threads } => {
            create(&mut r, key, scenario, file, size, &rule, threshold, threads).await
        }
        RemoteCommand::Info => info(&mut r, &session()?).await,
        RemoteCommand::History { from, limit } => history(&mut r, &session()?, from, limit).await,
        RemoteCommand::Undo { count } => undo_or_redo(&mut r, &session()?, count, true).await,
        RemoteCommand::Redo { count } => undo_or_redo(&mut r, &session()?, count, false).await,
        RemoteCommand::Fork { before, threads } => fork(&mut r, key, &session()?, before, threads).await,
        RemoteCommand::Press { moves, settle, key } => press_down(&mut r, &session()?, moves, settle, key).await,
        RemoteCommand::Stroke { points, tool, settle, key } => {
            stroke_path(&mut r, &session()?, &points, tool, settle, key).await
        }
        RemoteCommand::Watch { out, frames, fps, until_rest } => {
            watch(&mut r, &session()?, &out, frames, fps, until_rest).await
        }
        RemoteCommand::Export { out } => export(&mut r, &session()?, &out).await,
    }
}

#[allow(clippy::too_many_arguments)]
async fn create(
    r: &mut Route,
    key: Option<&str>,
    scenario: Option<String>,
    file: Option<PathBuf>,
    size: u32,
    rule: &str,
    threshold: u32,
    threads: u32,
) -> Result<()> {
    use pb::create_session_request::Initial;
    let initial = match (scenario, file) {
        (Some(name), None) => Initial::Scenario(pb::ScenarioInit { name, size, m0: 0 }),
        (None, Some(f)) => Initial::Npz(std::fs::read(&f).with_context(|| format!("reading {}", f.display()))?),
        _ => bail!("give --scenario NAME or --file S.npz"),
    };
    let params = Some(pb::Params { rule: rule_pb(rule)?, threshold, alpha: 0.0, seed: 0 });
    let req = with_key(pb::CreateSessionRequest { params, threads, initial: Some(initial) }, key)?;
    let s = r
        .call("create", Repeat::OnlyIfRefused, |mut c| {
            let req = clone_request(&req);
            async move { c.create_session(req).await }
        })
        .await?
        .into_inner();
    println!("session={} owner={} viewer={}", s.session_id, s.owner_token, s.viewer_token);
    Ok(())
}

async fn info(r: &mut Route, s: &Session) -> Result<()> {
    let i = s.info(r).await?;
    println!(
        "session={} sides={:?} threads={} step={} stable={} total_mass={} tools={} viewers={} history={}",
        i.session_id,
        i.sides,
        i.threads,
        i.step,
        i.stable,
        i.total_mass,
        i.tools.len(),
        i.viewers,
        i.history_len
    );
    Ok(())
}

async fn history(r: &mut Route, s: &Session, from: u64, limit: u64) -> Result<()> {
    for e in s.history(r, from, limit, None).await? {
        let undone = if e.undone { " undone" } else { "" };
        let cmd = e.command.as_ref().and_then(|c| c.command.as_ref());
        // The command it came from, as it was sent: what a client
        // matches against before it sends one again.
        let key = if e.idempotency_key.is_empty() { String::new() } else { format!(" key={}", e.idempotency_key) };
        println!("seq={} step={}{undone} command={}{key} {cmd:?}", e.seq, e.step, e.command_id);
    }
    Ok(())
}

async fn undo_or_redo(r: &mut Route, s: &Session, count: u64, undo: bool) -> Result<()> {
    let i = if undo { s.undo(r, count).await? } else { s.redo(r, count).await? };
    println!(
        "step={} state={:?} total_mass={} history={} undo={} redo={}",
        i.step,
        pb::SessionState::try_from(i.state).unwrap_or_default(),
        i.total_mass,
        i.history_len,
        i.undo_len,
        i.redo_len
    );
    Ok(())
}

async fn fork(r: &mut Route, key: Option<&str>, s: &Session, before: u64, threads: u32) -> Result<()> {
    let mut req = s.request(pb::ForkSessionRequest { session_id: s.id.clone(), before_seq: before, threads })?;
    if let Some(key) = key {
        add_bearer(&mut req, key)?;
    }
    let f = r
        .call("fork", Repeat::OnlyIfRefused, |mut c| {
            let req = clone_request(&req);
            async move { c.fork_session(req).await }
        })
        .await?
        .into_inner();
    let step = f.info.as_ref().map_or(0, |i| i.step);
    println!("session={} owner={} viewer={} step={step}", f.session_id, f.owner_token, f.viewer_token);
    Ok(())
}

/// Prints an ack as `clay remote press|stroke` do (with its command id for a press).
fn print_ack(a: &pb::Ack, ids: bool) {
    let id = if ids { format!("command={} ", a.command_id) } else { String::new() };
    println!(
        "{id}step={} refused={} moves={} settle_steps={} stable={}{} {}",
        a.step,
        a.refused,
        a.unit_moves,
        a.settle_steps,
        a.stable,
        if a.duplicate { " duplicate=true" } else { "" },
        a.reason
    );
}

async fn press_down(r: &mut Route, s: &Session, moves: u64, settle: u64, key: Option<String>) -> Result<()> {
    let vertical = s.info(r).await?.sides.len().saturating_sub(1);
    let prefix = key_prefix(key.as_deref());
    let command =
        |k| pb::ToolCommand { idempotency_key: command_key(&prefix, k), ..press(&s.id, k, vertical, true, settle) };
    s.send_commands(r, moves, settle, command, |a| print_ack(a, true)).await?;
    Ok(())
}

async fn stroke_path(
    r: &mut Route,
    s: &Session,
    points: &Path,
    tool: u32,
    settle: u64,
    key: Option<String>,
) -> Result<()> {
    let text = std::fs::read_to_string(points).with_context(|| format!("reading {}", points.display()))?;
    let path = parse_points(&text, &points.display().to_string())?;
    let cmd = pb::ToolCommand { idempotency_key: key_prefix(key.as_deref()), ..stroke(&s.id, 0, tool, path, settle) };
    s.send_commands(r, 1, settle, |_| cmd.clone(), |a| print_ack(a, false)).await?;
    Ok(())
}

/// Writes each whole frame as `frame-NNNN.png` until `max` are written,
/// the stream ends, or (with `until_rest`) the session rests.
async fn watch(r: &mut Route, s: &Session, out: &Path, max: u64, fps: f64, until_rest: bool) -> Result<()> {
    std::fs::create_dir_all(out)?;
    let mut watch = s.watch(fps);
    let mut written = 0;
    while written < max {
        let Some(head) = watch.next(r).await? else { break };
        let grid = watch.grid().expect("a whole frame has a grid");
        let title = format!("step {}{}", head.step, if head.stable { " (stable)" } else { "" });
        write_grid(grid, FRAME_THRESHOLD, &title, &out.join(format!("frame-{written:04}.png")))?;
        written += 1;
        if head.at_rest() && written < max {
            if until_rest {
                break;
            }
            eprintln!(
                "watching: the session is resting at step {}: no new frame until something changes (--until-rest ends the watch at rest)",
                head.step
            );
        }
    }
    println!("wrote {written} frames to {}", out.display());
    Ok(())
}

async fn export(r: &mut Route, s: &Session, out: &Path) -> Result<()> {
    let bytes = s.export(r, pb::ExportRequest::default()).await?;
    let state = clay_client::export::state_file(&bytes)?;
    std::fs::write(out, &bytes).with_context(|| format!("writing {}", out.display()))?;
    println!("wrote {} ({} total mass)", out.display(), state.lattice.total_mass());
    Ok(())
}
