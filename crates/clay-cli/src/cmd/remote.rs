//! The `clay` command as a gRPC client of `clayd`: `clay remote …` for one
//! session, `clay load` for load tests, `clay demo` for the whole loop on
//! loopback (server, strokes, frames written as PNGs).

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use clay_core::{Dims, Lattice};
use clay_proto::grid::{Grid, apply_frame};
use clay_proto::v1 as pb;
use clay_proto::v1::clay_client::ClayClient;
use hdrhistogram::Histogram;
use indicatif::{ProgressBar, ProgressStyle};
use tokio_stream::StreamExt;
use tonic::transport::Channel;

use crate::picture;
use crate::replicas::{Repeat, Replicas, key_prefix};

#[derive(Args)]
pub struct RemoteArgs {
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
        #[arg(long, default_value_t = 100)]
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
        #[arg(long, default_value_t = 100_000)]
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
        #[arg(long, default_value_t = 100_000)]
        settle: u64,
        /// Idempotency key of the stroke (as for `press`).
        #[arg(long)]
        key: Option<String>,
    },
    /// Watch the session and write each frame as a PNG.
    Watch {
        #[arg(long)]
        out: PathBuf,
        /// Stop after this many frames.
        #[arg(long, default_value_t = 30)]
        frames: u64,
        #[arg(long, default_value_t = 10.0)]
        fps: f64,
    },
    /// Save the session's state as .npz.
    Export {
        #[arg(long)]
        out: PathBuf,
    },
}

#[derive(Args)]
pub struct LoadArgs {
    #[arg(long, env = "CLAY_ADDR", default_value = "http://127.0.0.1:50051")]
    addr: String,
    /// Sessions to create.
    #[arg(long, default_value_t = 4)]
    sessions: usize,
    /// Stroking clients per session.
    #[arg(long, default_value_t = 1)]
    clients: usize,
    /// Viewers per session.
    #[arg(long, default_value_t = 2)]
    viewers: usize,
    /// Seconds to run.
    #[arg(long, default_value_t = 10.0)]
    duration: f64,
    /// press2d size of each session.
    #[arg(long, default_value_t = 256)]
    size: u32,
    /// Threads per session; several values run one load test each.
    #[arg(long, value_delimiter = ',', default_value = "1")]
    threads: Vec<u32>,
    /// Frames per second each viewer asks for.
    #[arg(long, default_value_t = 30.0)]
    fps: f64,
    /// 0: each client sends one command and waits for its ack (unary
    /// `ApplyStrokes`, closed loop). N > 0: each client keeps N commands in
    /// flight on one `Stroke` stream, as a drawing client does; latency is
    /// from sending a command to its ack.
    #[arg(long, default_value_t = 0)]
    in_flight: usize,
    /// Keep the sessions at the end (prints their ids and owner tokens), e.g.
    /// to time a restart's recovery.
    #[arg(long)]
    keep: bool,
    /// `press2d`: the scenario, its plate pressed and released. `spot`: an
    /// empty lattice with one small tool in a small heap of clay at its
    /// centre, moved to and fro (a settled session with one active spot).
    #[arg(long, default_value = "press2d")]
    scene: String,
    /// The server's pid: report the CPU it used during the run (from
    /// /proc/PID/stat), in % of one core.
    #[arg(long)]
    server_pid: Option<u32>,
    /// At most this many strokes a second per client (0: as fast as acks
    /// come back), so that runs with and without viewers do the same work.
    #[arg(long, default_value_t = 0.0)]
    rate: f64,
}

/// CPU seconds a process has used so far (user + system).
fn process_cpu_seconds(pid: u32) -> Result<f64> {
    let stat =
        std::fs::read_to_string(format!("/proc/{pid}/stat")).with_context(|| format!("reading /proc/{pid}/stat"))?;
    // Fields after the command name, which may hold spaces: state is 3rd.
    let rest = stat.rsplit_once(')').context("malformed /proc stat")?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = f.get(11).context("utime")?.parse::<f64>()? + f.get(12).context("stime")?.parse::<f64>()?;
    Ok(ticks / 100.0)
}

#[derive(Args)]
pub struct DemoArgs {
    /// Folder for the frames (PNG) and the final state.
    #[arg(long, default_value = "out/demo")]
    out: PathBuf,
    #[arg(long, default_value_t = 128)]
    size: u32,
    /// Unit moves of the plate.
    #[arg(long, default_value_t = 24)]
    moves: u64,
    #[arg(long, default_value_t = 2)]
    threads: u32,
}

/// The largest message the client reads (a whole 3D frame or export chunk).
pub const MAX_MESSAGE_BYTES: usize = 256 << 20;

fn runtime() -> Result<tokio::runtime::Runtime> {
    Ok(tokio::runtime::Builder::new_multi_thread().enable_all().build()?)
}

fn authed<T>(msg: T, token: &str) -> Result<tonic::Request<T>> {
    let mut r = tonic::Request::new(msg);
    r.metadata_mut()
        .insert("authorization", format!("Bearer {token}").parse().context("the token is not valid ASCII")?);
    Ok(r)
}

async fn connect(addr: &str) -> Result<ClayClient<Channel>> {
    Ok(ClayClient::connect(addr.to_string())
        .await
        .with_context(|| format!("connecting to {addr}"))?
        .max_decoding_message_size(MAX_MESSAGE_BYTES))
}

fn rule_pb(rule: &str) -> Result<i32> {
    let r: clay_core::Rule = rule.parse()?;
    Ok(match r {
        clay_core::Rule::Arata => pb::Rule::Arata,
        clay_core::Rule::Bingham => pb::Rule::Bingham,
        clay_core::Rule::Sorted => pb::Rule::Sorted,
        clay_core::Rule::Prorata => pb::Rule::Prorata,
    } as i32)
}

fn press_cmd(session: &str, id: u64, vertical: usize, down: bool, settle: u64) -> pb::ToolCommand {
    pb::ToolCommand {
        session_id: session.into(),
        command_id: id,
        command: Some(pb::tool_command::Command::UnitMove(pb::UnitMove {
            tool: 0,
            axis: vertical as i32,
            positive: !down,
        })),
        settle_max_steps: settle,
        ..Default::default()
    }
}

/// Writes a frame grid as a PNG (walls grey, tools red).
fn write_grid(grid: &Grid, threshold: u32, title: &str, path: &Path) -> Result<()> {
    let dims = Dims::new2(grid.width, grid.height)?;
    let lattice =
        Lattice::from_parts(dims, grid.mass.clone(), Some(grid.obstacle.iter().map(|&o| (o != 0) as u8).collect()))?;
    let tools: Vec<u8> = grid.obstacle.iter().map(|&o| (o == 2) as u8).collect();
    picture::render_state(&lattice, Some(&tools), threshold, title, path)
}

pub fn run_remote(a: RemoteArgs) -> Result<()> {
    runtime()?.block_on(remote(a))
}

async fn remote(a: RemoteArgs) -> Result<()> {
    anyhow::ensure!(
        a.retry_for.is_finite() && (0.0..=86_400.0).contains(&a.retry_for),
        "invalid parameter `retry-for`: {} is not a number of seconds in 0..=86400",
        a.retry_for
    );
    let mut r = Replicas::connect(&a.addr, Duration::from_secs_f64(a.retry_for)).await?;
    let need = |v: &Option<String>, what: &str| {
        v.clone().with_context(|| format!("--{what} is required (or CLAY_{})", what.to_uppercase()))
    };
    match a.command {
        RemoteCommand::Create { scenario, file, size, rule, threshold, threads } => {
            use pb::create_session_request::Initial;
            let initial = match (scenario, file) {
                (Some(name), None) => Initial::Scenario(pb::ScenarioInit { name, size, m0: 0 }),
                (None, Some(f)) => Initial::Npz(std::fs::read(&f).with_context(|| format!("reading {}", f.display()))?),
                _ => bail!("give --scenario NAME or --file S.npz"),
            };
            let params = Some(pb::Params { rule: rule_pb(&rule)?, threshold, alpha: 0.0, seed: 0 });
            let req = pb::CreateSessionRequest { params, threads, initial: Some(initial) };
            let r = r
                .call("create", Repeat::OnlyIfRefused, |mut c| {
                    let req = req.clone();
                    async move { c.create_session(req).await }
                })
                .await?
                .into_inner();
            println!("session={} owner={} viewer={}", r.session_id, r.owner_token, r.viewer_token);
        }
        RemoteCommand::History { from, limit } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let (mut next, mut left) = (from.max(1), limit);
            while next != 0 && left > 0 {
                let req = authed(
                    pb::ListHistoryRequest { session_id: s.clone(), start_seq: next, limit: left.min(1000) as u32 },
                    &t,
                )?;
                let page = r
                    .call("history", Repeat::Safe, |mut c| {
                        let req = clone_request(&req);
                        async move { c.list_history(req).await }
                    })
                    .await?
                    .into_inner();
                for e in &page.entries {
                    let undone = if e.undone { " undone" } else { "" };
                    let cmd = e.command.as_ref().and_then(|c| c.command.as_ref());
                    println!("seq={} step={}{undone} {cmd:?}", e.seq, e.step);
                }
                left = left.saturating_sub(page.entries.len() as u64);
                next = page.next_seq;
            }
        }
        RemoteCommand::Undo { count } | RemoteCommand::Redo { count } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let undo = matches!(a.command, RemoteCommand::Undo { .. });
            let i = if undo {
                let req = authed(pb::UndoRequest { session_id: s, count }, &t)?;
                r.call("undo", Repeat::OnlyIfRefused, |mut c| {
                    let req = clone_request(&req);
                    async move { c.undo(req).await }
                })
                .await?
            } else {
                let req = authed(pb::RedoRequest { session_id: s, count }, &t)?;
                r.call("redo", Repeat::OnlyIfRefused, |mut c| {
                    let req = clone_request(&req);
                    async move { c.redo(req).await }
                })
                .await?
            }
            .into_inner();
            println!(
                "step={} state={:?} total_mass={} history={} undo={} redo={}",
                i.step,
                pb::SessionState::try_from(i.state).unwrap_or_default(),
                i.total_mass,
                i.history_len,
                i.undo_len,
                i.redo_len
            );
        }
        RemoteCommand::Fork { before, threads } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let req = authed(pb::ForkSessionRequest { session_id: s, before_seq: before, threads }, &t)?;
            let r = r
                .call("fork", Repeat::OnlyIfRefused, |mut c| {
                    let req = clone_request(&req);
                    async move { c.fork_session(req).await }
                })
                .await?
                .into_inner();
            let step = r.info.as_ref().map_or(0, |i| i.step);
            println!("session={} owner={} viewer={} step={step}", r.session_id, r.owner_token, r.viewer_token);
        }
        RemoteCommand::Info => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let i = get_info(&mut r, &s, &t).await?;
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
        }
        RemoteCommand::Press { moves, settle, key } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let vertical = get_info(&mut r, &s, &t).await?.sides.len().saturating_sub(1);
            let prefix = key_prefix(key.as_deref());
            let command = |k| pb::ToolCommand {
                idempotency_key: format!("{prefix}-{k}"),
                ..press_cmd(&s, k, vertical, true, settle)
            };
            send_commands(&mut r, &s, &t, moves, settle, true, command).await?;
        }
        RemoteCommand::Stroke { points, tool, settle, key } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let text = std::fs::read_to_string(&points).with_context(|| format!("reading {}", points.display()))?;
            let mut path = Vec::new();
            for (n, line) in
                text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
            {
                let v: Vec<i64> = line
                    .split_whitespace()
                    .map(|w| w.parse())
                    .collect::<Result<_, _>>()
                    .with_context(|| format!("{}:{}: not integers", points.display(), n + 1))?;
                match v[..] {
                    [x, y] => path.push(pb::Point { x, y, z: 0 }),
                    [x, y, z] => path.push(pb::Point { x, y, z }),
                    _ => bail!("{}:{}: want `x y [z]`", points.display(), n + 1),
                }
            }
            let cmd = pb::ToolCommand {
                session_id: s.clone(),
                command_id: 0,
                command: Some(pb::tool_command::Command::Move(pb::MoveTool { tool, path })),
                settle_max_steps: settle,
                idempotency_key: key_prefix(key.as_deref()),
            };
            send_commands(&mut r, &s, &t, 1, settle, false, |_| cmd.clone()).await?;
        }
        RemoteCommand::Watch { out, frames, fps } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            std::fs::create_dir_all(&out)?;
            let mut written = 0;
            let mut attempts = r.attempts();
            while written < frames {
                let before = written;
                let mut c = r.client()?;
                match watch_to_pngs(&mut c, &s, &t, &out, frames, fps, 100, &mut written).await? {
                    None => break,
                    Some(status) => {
                        if written > before {
                            attempts.progressed(&r);
                        }
                        r.retry_after("watch", status, &mut attempts, Repeat::Safe).await?;
                    }
                }
            }
            println!("wrote {written} frames to {}", out.display());
        }
        RemoteCommand::Export { out } => {
            let (s, t) = (need(&a.session, "session")?, need(&a.token, "token")?);
            let req = authed(pb::ExportRequest { session_id: s, ..Default::default() }, &t)?;
            // The whole export again after a cut: chunks are not resumable.
            let bytes = r
                .call("export", Repeat::Safe, |mut c| {
                    let req = clone_request(&req);
                    async move {
                        let mut stream = c.export(req).await?.into_inner();
                        let mut bytes = Vec::new();
                        while let Some(chunk) = stream.next().await {
                            bytes.extend_from_slice(&chunk?.data);
                        }
                        Ok(bytes)
                    }
                })
                .await?;
            let state = clay_core::npz::from_bytes(&bytes)?;
            std::fs::write(&out, &bytes).with_context(|| format!("writing {}", out.display()))?;
            println!("wrote {} ({} total mass)", out.display(), state.lattice.total_mass());
        }
    }
    Ok(())
}

/// A copy of `req` to send again: its message and metadata (the token).
fn clone_request<T: Clone>(req: &tonic::Request<T>) -> tonic::Request<T> {
    let mut copy = tonic::Request::new(req.get_ref().clone());
    *copy.metadata_mut() = req.metadata().clone();
    copy
}

async fn get_info(r: &mut Replicas, session: &str, token: &str) -> Result<pb::SessionInfo> {
    let req = authed(pb::GetSessionRequest { session_id: session.into() }, token)?;
    Ok(r.call("info", Repeat::Safe, |mut c| {
        let req = clone_request(&req);
        async move { c.get_session(req).await }
    })
    .await?
    .into_inner())
}

/// Sends commands `0..count` (`command(k)`, each with its idempotency key
/// and `settle_max_steps` = `settle`) on a `Stroke` stream and prints each
/// ack as it comes (with its command id if `ids`). After a cut, the
/// commands not yet acknowledged go again on a new stream: those that had
/// landed come back as duplicates, with their steps. With `settle`, the
/// first command of each stream waits for the session to rest (each later
/// one lands after its predecessor's settle run): a session restarted or
/// moved runs again after its last stored operation, and a command must
/// land where it would have, at the resting step (SPEC §8), so that a cut
/// press ends on the bits of one that nothing cut.
async fn send_commands(
    r: &mut Replicas,
    session: &str,
    token: &str,
    count: u64,
    settle: u64,
    ids: bool,
    command: impl Fn(u64) -> pb::ToolCommand,
) -> Result<()> {
    let mut next = 0;
    let mut attempts = r.attempts();
    while next < count {
        if settle > 0 {
            wait_for_rest(r, session, token).await?;
        }
        let cmds: Vec<_> = (next..count).map(&command).collect();
        let mut c = r.client()?;
        let request = authed(tokio_stream::iter(cmds), token)?;
        let sent_from = next;
        let outcome: Result<(), tonic::Status> = async {
            let mut acks = c.stroke(request).await?.into_inner();
            while let Some(ack) = acks.next().await {
                let a = ack?;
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
                next = a.command_id + 1;
            }
            Ok(())
        }
        .await;
        match outcome {
            Ok(()) if next >= count => {}
            Ok(()) => bail!("{session}: the server ended the stroke stream after {next} of {count} acks"),
            Err(status) => {
                if next > sent_from {
                    attempts.progressed(r);
                }
                r.retry_after("sending commands", status, &mut attempts, Repeat::Safe).await?;
            }
        }
    }
    Ok(())
}

/// Polls the session until it is at rest (stable or capped), without
/// asking it to run further (`RunUntilStable` would go on past a cap).
async fn wait_for_rest(r: &mut Replicas, session: &str, token: &str) -> Result<()> {
    let deadline = Instant::now() + Duration::from_secs(600);
    loop {
        let state = pb::SessionState::try_from(get_info(r, session, token).await?.state).unwrap_or_default();
        match state {
            pb::SessionState::Running => {}
            pb::SessionState::Failed => bail!("{session}: the session failed"),
            _ => return Ok(()),
        }
        anyhow::ensure!(Instant::now() < deadline, "{session}: still running after 10 minutes");
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
}

/// Writes the frames of one `Watch` stream as PNGs, numbered from
/// `*written`, until `max_frames` are written or the stream ends: `None`;
/// `Some` with the status that cut it.
#[allow(clippy::too_many_arguments)]
async fn watch_to_pngs(
    c: &mut ClayClient<Channel>,
    session: &str,
    token: &str,
    out: &Path,
    max_frames: u64,
    fps: f64,
    threshold: u32,
    written: &mut u64,
) -> Result<Option<tonic::Status>> {
    let req = pb::WatchRequest { session_id: session.into(), max_fps: fps, slice: None, downsample: 0 };
    let mut frames = match c.watch(authed(req, token)?).await {
        Ok(r) => r.into_inner(),
        Err(status) => return Ok(Some(status)),
    };
    // A new stream starts with a keyframe.
    let mut grid: Option<Grid> = None;
    while *written < max_frames {
        let Some(frame) = frames.next().await else { break };
        let frame = match frame {
            Ok(f) => f,
            Err(status) => return Ok(Some(status)),
        };
        apply_frame(&mut grid, &frame)?;
        if frame.partial {
            // More messages of this frame follow.
            continue;
        }
        let g = grid.as_ref().expect("applied");
        write_grid(
            g,
            threshold,
            &format!("step {}{}", frame.step, if frame.stable { " (stable)" } else { "" }),
            &out.join(format!("frame-{:04}.png", *written)),
        )?;
        *written += 1;
    }
    Ok(None)
}

pub fn run_demo(a: DemoArgs) -> Result<()> {
    runtime()?.block_on(demo(a))
}

async fn demo(a: DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&a.out).with_context(|| format!("creating {}", a.out.display()))?;
    let listener = tokio::net::TcpListener::bind("127.0.0.1:0").await?;
    let addr = listener.local_addr()?;
    let (stop, stopped) = tokio::sync::oneshot::channel::<()>();
    let server = tokio::spawn(clay_server::serve(listener, clay_server::ServerConfig::default(), async {
        let _ = stopped.await;
    }));
    println!("clayd on {addr}");
    let url = format!("http://{addr}");
    let mut c = connect(&url).await?;
    let params = Some(pb::Params { rule: pb::Rule::Bingham as i32, threshold: 100, alpha: 0.0, seed: 0 });
    let scenario =
        pb::create_session_request::Initial::Scenario(pb::ScenarioInit { name: "press2d".into(), size: a.size, m0: 0 });
    let s = c
        .create_session(pb::CreateSessionRequest { params, threads: a.threads, initial: Some(scenario) })
        .await?
        .into_inner();
    println!("session {} ({}² press2d, bingham, {} threads)", s.session_id, a.size, a.threads);
    let mut viewer = c.clone();
    let (sid, vtok, out) = (s.session_id.clone(), s.viewer_token.clone(), a.out.clone());
    let watcher = tokio::spawn(async move {
        let req = pb::WatchRequest { session_id: sid, max_fps: 20.0, slice: None, downsample: 0 };
        let mut frames = viewer.watch(authed(req, &vtok)?).await?.into_inner();
        let mut grid: Option<Grid> = None;
        let (mut n, mut bytes, mut key_bytes) = (0u64, 0usize, 0usize);
        while let Some(frame) = frames.next().await {
            let Ok(frame) = frame else { break };
            let size: usize = frame.tiles.iter().map(|t| t.mass.len() + t.obstacle.len()).sum();
            if frame.keyframe {
                key_bytes = size;
            } else {
                bytes += size;
            }
            apply_frame(&mut grid, &frame)?;
            if frame.partial {
                continue;
            }
            let g = grid.as_ref().expect("applied");
            write_grid(g, 100, &format!("press2d, step {}", frame.step), &out.join(format!("frame-{n:04}.png")))?;
            n += 1;
        }
        anyhow::Ok((n, bytes, key_bytes))
    });
    let bar = ProgressBar::new(a.moves).with_style(
        ProgressStyle::with_template("pressing [{bar:30}] {pos}/{len} moves").expect("static").progress_chars("=> "),
    );
    // Paced like a hand on a plate, so that the viewer sees every move.
    let (tx, rx) = tokio::sync::mpsc::channel(4);
    let (sid, moves) = (s.session_id.clone(), a.moves);
    tokio::spawn(async move {
        for k in 0..moves {
            if tx.send(press_cmd(&sid, k, 1, true, 100_000)).await.is_err() {
                return;
            }
            tokio::time::sleep(Duration::from_millis(60)).await;
        }
    });
    let mut acks =
        c.stroke(authed(tokio_stream::wrappers::ReceiverStream::new(rx), &s.owner_token)?).await?.into_inner();
    let (mut done, mut steps) = (0, 0);
    while let Some(ack) = acks.next().await {
        let ack = ack?;
        if ack.refused {
            bar.println(format!("move {} refused: {}", ack.command_id, ack.reason));
            break;
        }
        done += 1;
        steps += ack.settle_steps;
        bar.inc(1);
    }
    bar.finish_and_clear();
    // Let the viewer catch the final state, then end the session.
    tokio::time::sleep(Duration::from_millis(300)).await;
    let mut bytes = Vec::new();
    let mut stream = c
        .export(authed(pb::ExportRequest { session_id: s.session_id.clone(), ..Default::default() }, &s.owner_token)?)
        .await?
        .into_inner();
    while let Some(chunk) = stream.next().await {
        bytes.extend_from_slice(&chunk?.data);
    }
    std::fs::write(a.out.join("final.npz"), &bytes)?;
    c.delete_session(authed(pb::DeleteSessionRequest { session_id: s.session_id.clone() }, &s.owner_token)?).await?;
    let (frames, delta_bytes, key_bytes) = watcher.await??;
    let _ = stop.send(());
    server.await??;
    println!("pressed {done} unit moves ({steps} steps to stability in all) through gRPC");
    println!(
        "received {frames} frames; keyframe {key_bytes} B, deltas {:.0} B on average ({:.1}% of a keyframe)",
        delta_bytes as f64 / (frames.saturating_sub(1)).max(1) as f64,
        100.0 * delta_bytes as f64 / (frames.saturating_sub(1)).max(1) as f64 / key_bytes.max(1) as f64
    );
    println!("wrote {} frame PNGs and final.npz to {}", frames, a.out.display());
    Ok(())
}

pub fn run_load(a: LoadArgs) -> Result<()> {
    if a.sessions == 0 || a.duration <= 0.0 {
        bail!("invalid parameter: --sessions and --duration must be positive");
    }
    runtime()?.block_on(async {
        for &threads in &a.threads {
            load(&a, threads).await?;
        }
        Ok(())
    })
}

/// A drawing client: `in_flight` commands outstanding on one stream until
/// the deadline; the latency of each from its send to its ack.
async fn stream_client(
    mut c: ClayClient<Channel>,
    s: pb::CreateSessionResponse,
    k: usize,
    in_flight: usize,
    deadline: Instant,
    axis: usize,
) -> Result<Histogram<u64>> {
    use std::collections::VecDeque;
    let (tx, rx) = tokio::sync::mpsc::channel::<pb::ToolCommand>(in_flight);
    let sent = Arc::new(std::sync::Mutex::new(VecDeque::<Instant>::new()));
    let permits = Arc::new(tokio::sync::Semaphore::new(in_flight));
    let sender = {
        let (sent, permits, session) = (sent.clone(), permits.clone(), s.session_id.clone());
        tokio::spawn(async move {
            let mut id = 0u64;
            while Instant::now() < deadline {
                let Ok(Ok(permit)) = tokio::time::timeout_at(deadline.into(), permits.acquire()).await else { break };
                permit.forget();
                let cmd = press_cmd(&session, id + 1_000_000_000 * k as u64, axis, id.is_multiple_of(2), 0);
                sent.lock().expect("not poisoned").push_back(Instant::now());
                if tx.send(cmd).await.is_err() {
                    break;
                }
                id += 1;
            }
        })
    };
    let stream = tokio_stream::wrappers::ReceiverStream::new(rx);
    let mut acks = c.stroke(authed(stream, &s.owner_token)?).await?.into_inner();
    let mut hist = Histogram::<u64>::new_with_bounds(1, 60_000_000, 3)?;
    while let Some(ack) = acks.next().await {
        ack?;
        let t0 = sent.lock().expect("not poisoned").pop_front().context("an ack for a command never sent")?;
        hist.record(t0.elapsed().as_micros().max(1) as u64)?;
        permits.add_permits(1);
    }
    sender.await?;
    Ok(hist)
}

fn now_us() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_micros() as u64).unwrap_or(0)
}

async fn load(a: &LoadArgs, threads: u32) -> Result<()> {
    let c = connect(&a.addr).await?;
    let mut sessions = Vec::new();
    for _ in 0..a.sessions {
        let mut c = c.clone();
        let params = Some(pb::Params { rule: pb::Rule::Bingham as i32, threshold: 100, alpha: 0.0, seed: 0 });
        let init = match a.scene.as_str() {
            "press2d" => pb::create_session_request::Initial::Scenario(pb::ScenarioInit {
                name: "press2d".into(),
                size: a.size,
                m0: 0,
            }),
            "spot" => pb::create_session_request::Initial::Empty(pb::EmptyInit { sides: vec![a.size, a.size] }),
            other => bail!("--scene {other}: give press2d or spot"),
        };
        let s = c.create_session(pb::CreateSessionRequest { params, threads, initial: Some(init) }).await?.into_inner();
        if a.scene == "spot" {
            let mid = (a.size / 2) as i64;
            let boxed = |x: i64, y: i64, w: u64| pb::Shape {
                kind: Some(pb::shape::Kind::Box(pb::BoxShape {
                    min: Some(pb::Point { x, y, z: 0 }),
                    size: Some(pb::Point { x: w as i64, y: w as i64, z: 1 }),
                })),
            };
            let cmds = vec![
                pb::ToolCommand {
                    session_id: s.session_id.clone(),
                    command_id: 0,
                    command: Some(pb::tool_command::Command::Place(pb::PlaceTool {
                        tool: 0,
                        shape: Some(boxed(mid - 2, mid - 2, 4)),
                    })),
                    settle_max_steps: 100_000,
                    ..Default::default()
                },
                pb::ToolCommand {
                    session_id: s.session_id.clone(),
                    command_id: 1,
                    command: Some(pb::tool_command::Command::Deposit(pb::Deposit {
                        shape: Some(boxed(mid + 2, mid - 12, 24)),
                        amount: 90,
                    })),
                    settle_max_steps: 100_000,
                    ..Default::default()
                },
            ];
            let req = pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: cmds };
            let acks = c.apply_strokes(authed(req, &s.owner_token)?).await?.into_inner().acks;
            if let Some(r) = acks.iter().find(|a| a.refused) {
                bail!("setting up the spot: {}", r.reason);
            }
        }
        sessions.push(s);
    }
    let axis = if a.scene == "spot" { 0 } else { 1 };
    let cpu0 = a.server_pid.map(process_cpu_seconds).transpose()?;
    let t0 = Instant::now();
    let deadline = Instant::now() + Duration::from_secs_f64(a.duration);
    let frames = Arc::new(AtomicU64::new(0));
    let skipped = Arc::new(AtomicU64::new(0));
    let max_lag_us = Arc::new(AtomicU64::new(0));
    let mut tasks = Vec::new();
    for s in &sessions {
        for _ in 0..a.viewers {
            let (mut c, s, frames, skipped, lag) =
                (c.clone(), s.clone(), frames.clone(), skipped.clone(), max_lag_us.clone());
            let fps = a.fps;
            tasks.push(tokio::spawn(async move {
                let req =
                    pb::WatchRequest { session_id: s.session_id.clone(), max_fps: fps, slice: None, downsample: 0 };
                let mut stream = c.watch(authed(req, &s.viewer_token)?).await?.into_inner();
                while Instant::now() < deadline {
                    let Ok(Some(f)) = tokio::time::timeout_at(deadline.into(), stream.next()).await else { break };
                    let f = f?;
                    frames.fetch_add(1, Ordering::Relaxed);
                    skipped.fetch_add(f.skipped, Ordering::Relaxed);
                    lag.fetch_max(now_us().saturating_sub(f.published_us), Ordering::Relaxed);
                }
                anyhow::Ok(Histogram::<u64>::new(3)?)
            }));
        }
        for k in 0..a.clients {
            let (mut c, s) = (c.clone(), s.clone());
            let pace = (a.rate > 0.0).then(|| Duration::from_secs_f64(1.0 / a.rate));
            if a.in_flight > 0 {
                tasks.push(tokio::spawn(stream_client(c, s, k, a.in_flight, deadline, axis)));
                continue;
            }
            tasks.push(tokio::spawn(async move {
                let mut hist = Histogram::<u64>::new_with_bounds(1, 60_000_000, 3)?;
                let mut id = 0u64;
                let start = Instant::now();
                while Instant::now() < deadline {
                    if let Some(pace) = pace {
                        tokio::time::sleep_until((start + pace * id as u32).into()).await;
                    }
                    // Down then up: the plate presses and releases, never blocked for long.
                    let down = id.is_multiple_of(2);
                    let cmd = press_cmd(&s.session_id, id + 1_000_000 * k as u64, axis, down, 0);
                    let t0 = Instant::now();
                    c.apply_strokes(authed(
                        pb::ApplyStrokesRequest { session_id: s.session_id.clone(), commands: vec![cmd] },
                        &s.owner_token,
                    )?)
                    .await?;
                    hist.record(t0.elapsed().as_micros().max(1) as u64)?;
                    id += 1;
                }
                anyhow::Ok(hist)
            }));
        }
    }
    let mut latency = Histogram::<u64>::new_with_bounds(1, 60_000_000, 3)?;
    for t in tasks {
        latency.add(t.await??)?;
    }
    let secs = a.duration;
    if let (Some(pid), Some(cpu0)) = (a.server_pid, cpu0) {
        let used = process_cpu_seconds(pid)? - cpu0;
        println!(
            "server cpu: {:.1}% of one core ({used:.2} s in {:.2} s)",
            100.0 * used / t0.elapsed().as_secs_f64(),
            t0.elapsed().as_secs_f64()
        );
    }
    println!(
        "threads={threads} sessions={} clients/session={} viewers/session={} size={}: strokes/s={:.0} ack p50={}µs p99={}µs max={}µs frames/s={:.0} skipped={} max frame lag={:.1}ms",
        a.sessions,
        a.clients,
        a.viewers,
        a.size,
        latency.len() as f64 / secs,
        latency.value_at_quantile(0.5),
        latency.value_at_quantile(0.99),
        latency.max(),
        frames.load(Ordering::Relaxed) as f64 / secs,
        skipped.load(Ordering::Relaxed),
        max_lag_us.load(Ordering::Relaxed) as f64 / 1000.0,
    );
    for s in sessions {
        if a.keep {
            println!("kept session={} owner={} viewer={}", s.session_id, s.owner_token, s.viewer_token);
            continue;
        }
        let mut c = c.clone();
        let _ = c.delete_session(authed(pb::DeleteSessionRequest { session_id: s.session_id }, &s.owner_token)?).await;
    }
    Ok(())
}
