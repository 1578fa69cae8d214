//! A session: an engine on its own thread (the actor), fed through a bounded
//! command queue, publishing its state through a latest-value channel.
//!
//! - Strokes enter through the bounded queue: a client that sends faster
//!   than the engine applies waits on `send`, which holds back its HTTP/2
//!   stream (flow control), never an unbounded buffer.
//! - Snapshots leave through a `watch` channel holding only the latest
//!   state: a slow viewer skips states, never slows the engine.
//! - While not stable, the actor alternates commands and short runs (about
//!   2 ms each); once stable it blocks on the queue and uses no CPU.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use clay_core::scenario::density_stats;
use clay_core::{Lattice, OpOutcome, Params, Scene, Stabilization};
use clay_engine::{Engine, PoolConfig};
use clay_proto::v1 as pb;
use tokio::sync::{mpsc, oneshot, watch};

use crate::auth::Tokens;
use crate::convert;
use crate::error::ServiceError;

/// The state a session publishes for its viewers.
pub struct Published {
    /// Increases with every publication: viewers count what they skipped.
    pub seq: u64,
    pub step: u64,
    pub stable: bool,
    pub lattice: Arc<Lattice>,
    pub tools: Vec<pb::ToolState>,
    pub published_us: u64,
}

pub enum Command {
    Apply { commands: Vec<pb::ToolCommand>, reply: oneshot::Sender<Vec<pb::Ack>> },
    RunUntilStable { max_steps: u64, reply: oneshot::Sender<Result<(Stabilization, u64, pb::Stats), ServiceError>> },
    Info { reply: oneshot::Sender<Info> },
}

/// What `GetSession` reports, read on the actor.
pub struct Info {
    pub step: u64,
    pub stable: bool,
    pub total_mass: u64,
    pub tools: Vec<pb::ToolState>,
    pub history_len: u64,
}

/// The handle the service keeps per session.
pub struct Session {
    pub id: String,
    pub tokens: Tokens,
    pub params: Params,
    pub threads: usize,
    pub sides: Vec<u32>,
    pub cells: usize,
    commands: mpsc::Sender<Command>,
    frames: watch::Receiver<Arc<Published>>,
    pub viewers: Arc<AtomicU64>,
    thread: parking_lot::Mutex<Option<std::thread::JoinHandle<()>>>,
}

/// Queue depth of a session's commands: enough to keep the actor busy,
/// small enough that a flood waits instead of piling up.
const QUEUE: usize = 64;
/// Target length of one run between command checks.
const RUN_SLICE: Duration = Duration::from_millis(2);
/// Viewers never see more than this many publications a second.
const MAX_PUBLISH_HZ: f64 = 120.0;

fn now_us() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_micros() as u64).unwrap_or(0)
}

fn tool_states(scene: &Scene) -> Vec<pb::ToolState> {
    scene
        .tools()
        .map(|(id, t)| pb::ToolState { id: id.0 as u32, position: Some(convert::point_to_pb(t.position())) })
        .collect()
}

impl Session {
    pub fn start(
        id: String,
        scene: Scene,
        params: Params,
        threads: usize,
        max_path: usize,
    ) -> Result<Session, ServiceError> {
        let dims = scene.lattice().dims();
        let sides = dims.sides()[..dims.rank()].iter().map(|&s| s as u32).collect();
        let engine = Engine::new(scene, params, PoolConfig::new(threads))?;
        let first = Arc::new(Published {
            seq: 0,
            step: 0,
            stable: false,
            lattice: Arc::new(engine.lattice().clone()),
            tools: tool_states(engine.scene()),
            published_us: now_us(),
        });
        let (frames_tx, frames) = watch::channel(first);
        let (commands, rx) = mpsc::channel(QUEUE);
        let span = tracing::info_span!("session", id = %id);
        let thread = std::thread::Builder::new()
            .name(format!("session-{}", &id[..8.min(id.len())]))
            .spawn(move || {
                let _enter = span.enter();
                Actor {
                    engine,
                    commands: rx,
                    frames: frames_tx,
                    seq: 0,
                    last_publish: None,
                    max_path,
                    steps_per_slice: 1,
                }
                .run()
            })
            .map_err(|e| ServiceError::Internal(format!("cannot start session thread: {e}")))?;
        Ok(Session {
            id,
            tokens: Tokens::generate(),
            params,
            threads,
            sides,
            cells: dims.len(),
            commands,
            frames,
            viewers: Arc::new(AtomicU64::new(0)),
            thread: parking_lot::Mutex::new(Some(thread)),
        })
    }

    async fn ask<T>(&self, make: impl FnOnce(oneshot::Sender<T>) -> Command) -> Result<T, ServiceError> {
        let (tx, rx) = oneshot::channel();
        self.commands.send(make(tx)).await.map_err(|_| ServiceError::NotFound(self.id.clone()))?;
        rx.await.map_err(|_| ServiceError::Internal("the session stopped".into()))
    }

    pub async fn apply(&self, commands: Vec<pb::ToolCommand>) -> Result<Vec<pb::Ack>, ServiceError> {
        self.ask(|reply| Command::Apply { commands, reply }).await
    }

    pub async fn run_until_stable(&self, max_steps: u64) -> Result<(Stabilization, u64, pb::Stats), ServiceError> {
        self.ask(|reply| Command::RunUntilStable { max_steps, reply }).await?
    }

    pub async fn info(&self) -> Result<Info, ServiceError> {
        self.ask(|reply| Command::Info { reply }).await
    }

    /// A receiver of published states; the first `borrow` is the latest.
    pub fn subscribe(&self) -> watch::Receiver<Arc<Published>> {
        self.frames.clone()
    }

    /// The latest published state.
    pub fn latest(&self) -> Arc<Published> {
        self.frames.borrow().clone()
    }

    /// Stops the actor (dropping the queue ends its loop) and waits for it.
    pub fn stop(self) {
        let thread = self.thread.lock().take();
        drop(self.commands);
        if let Some(t) = thread {
            let _ = t.join();
        }
    }
}

struct Actor {
    engine: Engine,
    commands: mpsc::Receiver<Command>,
    frames: watch::Sender<Arc<Published>>,
    seq: u64,
    last_publish: Option<Instant>,
    max_path: usize,
    /// Steps per run, adapted so that a run lasts about `RUN_SLICE`.
    steps_per_slice: u64,
}

impl Actor {
    fn run(mut self) {
        loop {
            let cmd = if self.engine.is_stable() {
                match self.commands.blocking_recv() {
                    Some(c) => Some(c),
                    None => return,
                }
            } else {
                match self.commands.try_recv() {
                    Ok(c) => Some(c),
                    Err(mpsc::error::TryRecvError::Empty) => None,
                    Err(mpsc::error::TryRecvError::Disconnected) => return,
                }
            };
            if let Some(cmd) = cmd {
                self.handle(cmd);
                continue;
            }
            if let Err(e) = self.advance() {
                tracing::error!(error = %e, "session engine failed; recovering from its history");
                if let Err(e) = self.engine.recover() {
                    tracing::error!(error = %e, "recovery failed; the session stops");
                    return;
                }
            }
        }
    }

    /// One short run toward stability.
    fn advance(&mut self) -> Result<(), ServiceError> {
        let t0 = Instant::now();
        let run = self.engine.run_until_stable(self.steps_per_slice)?;
        metrics::counter!("clay_steps_total").increment(run.steps);
        let per_step = t0.elapsed().as_secs_f64() / run.steps.max(1) as f64;
        self.steps_per_slice = ((RUN_SLICE.as_secs_f64() / per_step.max(1e-9)) as u64).clamp(1, 4096);
        self.publish(run.stable);
        Ok(())
    }

    fn publish(&mut self, force: bool) {
        let due = self.last_publish.is_none_or(|t| t.elapsed().as_secs_f64() >= 1.0 / MAX_PUBLISH_HZ);
        if !(due || force) {
            return;
        }
        self.seq += 1;
        self.last_publish = Some(Instant::now());
        let _ = self.frames.send(Arc::new(Published {
            seq: self.seq,
            step: self.engine.step_index(),
            stable: self.engine.is_stable(),
            lattice: Arc::new(self.engine.lattice().clone()),
            tools: tool_states(self.engine.scene()),
            published_us: now_us(),
        }));
    }

    fn handle(&mut self, cmd: Command) {
        match cmd {
            Command::Apply { commands, reply } => {
                let acks: Vec<pb::Ack> = commands.iter().map(|c| self.apply_one(c)).collect();
                // A stable result is published at once (nothing else will
                // publish it); an unstable one at the usual rate, since the
                // run that follows publishes again and surely at stability.
                // Publishing copies the lattice, so a burst of strokes on a
                // big lattice must not copy it once per stroke.
                if acks.iter().any(|a| !a.refused) {
                    self.publish(self.engine.is_stable());
                }
                let _ = reply.send(acks);
            }
            Command::RunUntilStable { max_steps, reply } => {
                let result = self.engine.run_until_stable(max_steps).map_err(ServiceError::from).map(|run| {
                    metrics::counter!("clay_steps_total").increment(run.steps);
                    let stats = density_stats(self.engine.lattice(), self.engine.params().threshold);
                    (run, self.engine.step_index(), convert::stats(&stats))
                });
                if result.is_err() {
                    let _ = self.engine.recover();
                }
                self.publish(true);
                let _ = reply.send(result);
            }
            Command::Info { reply } => {
                let _ = reply.send(Info {
                    step: self.engine.step_index(),
                    stable: self.engine.is_stable(),
                    total_mass: self.engine.lattice().total_mass() as u64,
                    tools: tool_states(self.engine.scene()),
                    history_len: self.engine.history().entries.len() as u64,
                });
            }
        }
    }

    fn apply_one(&mut self, c: &pb::ToolCommand) -> pb::Ack {
        metrics::counter!("clay_strokes_total").increment(1);
        let step = self.engine.step_index();
        let mut ack = pb::Ack { command_id: c.command_id, step, ..Default::default() };
        let op = match convert::operation(c, self.max_path) {
            Ok(op) => op,
            Err(e) => {
                ack.refused = true;
                ack.reason = e.to_string();
                return ack;
            }
        };
        match self.engine.apply(op) {
            Ok(OpOutcome::Moved { unit_moves, refused }) => {
                ack.unit_moves = unit_moves;
                if let Some(why) = refused {
                    ack.reason = why;
                }
            }
            Ok(OpOutcome::Deposited { added }) => ack.mass_delta = added as i64,
            Ok(OpOutcome::Carved { removed }) => ack.mass_delta = -(removed as i64),
            Ok(OpOutcome::Placed { .. } | OpOutcome::Removed) => {}
            Err(e) => {
                ack.refused = true;
                ack.reason = e.to_string();
                return ack;
            }
        }
        if c.settle_max_steps > 0 {
            match self.engine.run_until_stable(c.settle_max_steps) {
                Ok(run) => {
                    metrics::counter!("clay_steps_total").increment(run.steps);
                    ack.settle_steps = run.steps;
                    ack.stable = run.stable;
                }
                Err(e) => {
                    ack.reason = format!("applied, but the run after it failed: {e}");
                    let _ = self.engine.recover();
                }
            }
        }
        ack
    }
}

/// The session's published state's bookkeeping for viewers.
pub fn viewer_guard(viewers: &Arc<AtomicU64>) -> ViewerGuard {
    viewers.fetch_add(1, Ordering::AcqRel);
    metrics::gauge!("clay_viewers").increment(1.0);
    ViewerGuard(viewers.clone())
}

/// Counts a viewer while alive.
pub struct ViewerGuard(Arc<AtomicU64>);

impl Drop for ViewerGuard {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
        metrics::gauge!("clay_viewers").decrement(1.0);
    }
}
