//! `clay load`: a load test of a running `clayd`: sessions × stroking
//! clients (unary, or N commands in flight on a `Stroke` stream) ×
//! viewers, for a while; prints strokes/s, ack latency percentiles,
//! frames/s and the server's CPU if its pid is given.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use anyhow::{Context, Result, bail};
use clap::Args;
use clay_client::command::{authed, box_shape, command, empty, params, press, scenario, with_key};
use clay_client::{Client, connect_with, pb};
use clay_core::defaults;
use hdrhistogram::Histogram;
use tokio_stream::StreamExt;

use crate::args::{ConnectArgs, runtime};

#[derive(Args)]
pub(crate) struct LoadArgs {
    #[arg(long, env = "CLAY_ADDR", default_value = "http://127.0.0.1:50051")]
    addr: String,
    #[command(flatten)]
    connect: ConnectArgs,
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
    /// Meanwhile, a hostile client: CreateSession attempts at this rate
    /// (a second) for the whole run, with `--flood-key` (quotas hold it;
    /// what it got is reported). 0: none.
    #[arg(long, default_value_t = 0.0)]
    flood_creates: f64,
    /// The create key the flood presents (the measured clients present
    /// `--create-key`).
    #[arg(long, env = "CLAY_FLOOD_KEY", hide_env_values = true)]
    flood_key: Option<String>,
}

/// What a create flood got: created, refused over a quota, other errors.
#[derive(Default)]
struct Flood {
    created: AtomicU64,
    over_quota: AtomicU64,
    failed: AtomicU64,
}

/// CreateSession attempts at `rate` a second until `deadline`, each on a
/// task of its own (at most 4096 in flight: a flooder does not wait for
/// answers); sessions it gets are deleted at once.
async fn flood(c: Client, key: Option<String>, rate: f64, size: u32, deadline: Instant, got: Arc<Flood>) {
    let inflight = Arc::new(tokio::sync::Semaphore::new(4096));
    let every = Duration::from_secs_f64(1.0 / rate);
    let mut tick = tokio::time::interval(every);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Burst);
    while Instant::now() < deadline {
        tick.tick().await;
        let Ok(permit) = inflight.clone().acquire_owned().await else { return };
        let (mut c, key, got) = (c.clone(), key.clone(), got.clone());
        tokio::spawn(async move {
            let _permit = permit;
            let req = pb::CreateSessionRequest {
                params: Some(params(pb::Rule::Bingham, 100)),
                threads: 1,
                initial: Some(scenario("press2d", size)),
            };
            let Ok(req) = with_key(req, key.as_deref()) else { return };
            match c.create_session(req).await {
                Ok(s) => {
                    got.created.fetch_add(1, Ordering::Relaxed);
                    let s = s.into_inner();
                    if let Ok(del) = authed(pb::DeleteSessionRequest { session_id: s.session_id }, &s.owner_token) {
                        let _ = c.delete_session(del).await;
                    }
                }
                // gRPC code 8, RESOURCE_EXHAUSTED (the code enum is tonic's, not a dependency here).
                Err(e) if e.code() as i32 == 8 => {
                    got.over_quota.fetch_add(1, Ordering::Relaxed);
                }
                Err(_) => {
                    got.failed.fetch_add(1, Ordering::Relaxed);
                }
            }
        });
    }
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

pub(crate) fn run(a: LoadArgs) -> Result<()> {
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
    mut c: Client,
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
                let cmd = press(&session, id + 1_000_000_000 * k as u64, axis, id.is_multiple_of(2), 0);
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
    let c = connect_with(&a.addr, a.connect.tls()?.as_ref()).await?;
    let mut sessions = Vec::new();
    for _ in 0..a.sessions {
        let mut c = c.clone();
        let params = Some(params(pb::Rule::Bingham, 100));
        let init = match a.scene.as_str() {
            "press2d" => scenario("press2d", a.size),
            "spot" => empty(&[a.size, a.size]),
            other => bail!("--scene {other}: give press2d or spot"),
        };
        let req = with_key(
            pb::CreateSessionRequest { params, threads, initial: Some(init) },
            a.connect.create_key.as_deref(),
        )?;
        let s = c.create_session(req).await?.into_inner();
        if a.scene == "spot" {
            use pb::tool_command::Command::{Deposit, Place};
            let mid = (a.size / 2) as i64;
            let boxed = |x: i64, y: i64, w: i64| Some(box_shape([x, y, 0], [w, w, 1]));
            let cmds = vec![
                command(
                    &s.session_id,
                    0,
                    Place(pb::PlaceTool { tool: 0, shape: boxed(mid - 2, mid - 2, 4) }),
                    defaults::MAX_STEPS,
                ),
                command(
                    &s.session_id,
                    1,
                    Deposit(pb::Deposit { shape: boxed(mid + 2, mid - 12, 24), amount: 90 }),
                    defaults::MAX_STEPS,
                ),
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
    let flooded = Arc::new(Flood::default());
    // The flood on a connection of its own, as another client's would be.
    let flooder = if a.flood_creates > 0.0 {
        let own = connect_with(&a.addr, a.connect.tls()?.as_ref()).await?;
        Some(tokio::spawn(flood(own, a.flood_key.clone(), a.flood_creates, a.size, deadline, flooded.clone())))
    } else {
        None
    };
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
                    let cmd = press(&s.session_id, id + 1_000_000 * k as u64, axis, down, 0);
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
    if let Some(f) = flooder {
        f.await?;
        println!(
            "flood: {:.0} creates/s asked; created={} over quota={} failed={}",
            a.flood_creates,
            flooded.created.load(Ordering::Relaxed),
            flooded.over_quota.load(Ordering::Relaxed),
            flooded.failed.load(Ordering::Relaxed)
        );
    }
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
