//! A session (SPEC §8): an engine owned by its own thread (the actor), fed
//! through two bounded queues, publishing its state through a latest-value
//! channel and a status snapshot.
//!
//! - **Running or at rest.** After creation and after each applied
//!   operation the actor runs steps until two consecutive quiet steps (SPEC
//!   §3) or the per-run cap, in slices of about 2 ms so that it stays
//!   responsive; a quiet step that ends one slice counts toward the two that
//!   the next may complete, so the resting step does not depend on the
//!   slicing. At rest it blocks on its queues and uses no CPU.
//! - **Where an operation lands.** Operations are applied between slices,
//!   at the step the engine is at: at rest, the resting step.
//! - **Read your writes.** The status snapshot (`GetSession`) is updated
//!   before a batch's acknowledgements leave; exports are cut by the actor at
//!   the current boundary; publications carry the count of acknowledged
//!   batches, and a viewer that sees an older one asks for a fresh one.
//! - **Two queues.** Operations (bounded, not read while a batch waits for
//!   its settle run) and control (exports, publication requests, waits,
//!   stop), always read between slices — so reads and deletes never wait
//!   behind a long run or a settling batch.
//! - **Faults stay inside.** A failed run or a panic on the actor marks the
//!   session failed: its calls get INTERNAL, its streams end, the server
//!   and other sessions go on.
//!
//! The actor knows nothing of protobuf: it takes core operations and gives
//! back core results; `convert` builds the messages.

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use clay_core::scenario::{DensityStats, density_stats};
use clay_core::{Lattice, OpOutcome, Operation, Params, Scene};
use clay_engine::{Engine, PoolConfig};
use parking_lot::Mutex;
use tokio::sync::{mpsc, oneshot, watch};

use crate::admission::Reservation;
use crate::auth::Tokens;
use crate::error::ServiceError;
use crate::published::Frozen;
use crate::store::{Cut, Landed, LogEntry, SessionRecord, Store, StoreError, StoredSnapshot};

/// Where a session is in SPEC §8's cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum RunState {
    Running,
    /// At rest: two quiet steps.
    Stable,
    /// At rest: the run reached its step cap first.
    Capped,
}

impl RunState {
    pub fn at_rest(self) -> bool {
        self != RunState::Running
    }
}

/// Whether a session lives, and if not, why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Life {
    Alive,
    Deleted,
    ShuttingDown,
    Failed(String),
}

/// A tool's id and anchor position.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ToolPos {
    pub id: u8,
    pub position: [i64; 3],
}

/// What `GetSession` reports; updated by the actor before it replies.
#[derive(Clone, Debug)]
pub struct Status {
    pub step: u64,
    pub state: RunState,
    pub run_steps: u64,
    pub total_mass: u64,
    pub tools: Vec<ToolPos>,
    pub history_len: u64,
    /// Operations Undo can take back (the retained history).
    pub undo_len: u64,
    /// Undone operations Redo can apply again.
    pub redo_len: u64,
}

/// The state a session publishes for its viewers.
pub struct Published {
    /// Increases with every publication: viewers count what they skipped.
    pub seq: u64,
    /// Batches acknowledged before this publication was cut.
    pub version: u64,
    pub step: u64,
    pub state: RunState,
    pub total_mass: u64,
    /// The cells, band by band shared with the publication before where
    /// they did not change.
    pub lattice: Frozen,
    pub tools: Vec<ToolPos>,
    pub published_us: u64,
}

/// One command for the actor: a core operation, or why the request could
/// not become one (acknowledged as refused, in order).
pub struct OpRequest {
    pub op: Result<Operation, String>,
    /// When > 0, the acknowledgement waits until the session rests or this
    /// many steps have run after the operation.
    pub settle_max_steps: u64,
    /// Its idempotency key, if any.
    pub key: Option<String>,
}

/// What became of one command.
#[derive(Clone, Debug)]
pub struct OpResult {
    /// The step before which it was applied (or would have been).
    pub step: u64,
    pub outcome: Result<OpOutcome, String>,
    /// Steps run after it before the acknowledgement (with settle).
    pub settle_steps: u64,
    /// The session's state when the acknowledgement left.
    pub state: RunState,
    /// Its idempotency key was that of this applied operation (seq): it
    /// was not applied again, and `step` is that operation's.
    pub duplicate_of: Option<u64>,
}

/// Idempotency keys remembered per session, at most (the newest).
pub const MAX_KEYS: usize = 8192;

/// The idempotency keys of a session's applied operations in effect: by
/// key (its operation's seq and step) and by seq (to forget the oldest, and
/// those undone or taken back).
#[derive(Default)]
struct Keys {
    by_key: HashMap<String, (u64, u64)>,
    by_seq: BTreeMap<u64, String>,
}

impl Keys {
    fn insert(&mut self, key: &str, seq: u64, step: u64) {
        if let Some((old, _)) = self.by_key.insert(key.to_string(), (seq, step)) {
            self.by_seq.remove(&old);
        }
        self.by_seq.insert(seq, key.to_string());
        while self.by_seq.len() > MAX_KEYS {
            let (_, k) = self.by_seq.pop_first().expect("not empty");
            self.by_key.remove(&k);
        }
    }

    fn get(&self, key: &str) -> Option<(u64, u64)> {
        self.by_key.get(key).copied()
    }

    fn key_of(&self, seq: u64) -> Option<String> {
        self.by_seq.get(&seq).cloned()
    }

    /// Forgets the keys of operations `from` on.
    fn forget_from(&mut self, from: u64) {
        for (_, k) in self.by_seq.split_off(&from) {
            self.by_key.remove(&k);
        }
    }
}

/// What a wait for rest (`RunUntilStable`) reports.
pub struct RestReport {
    pub steps: u64,
    pub state: RunState,
    pub step: u64,
    pub stats: DensityStats,
}

/// Test hooks, honoured only when the server was started with fault
/// injection enabled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fault {
    /// The actor panics when it applies its first operation.
    ActorPanic,
    /// Worker 0 panics at this step.
    WorkerPanic(u64),
}

/// How a session's actor behaves.
#[derive(Clone, Debug)]
pub struct ActorConfig {
    /// Steps one run may take before the session rests, capped.
    pub run_cap: u64,
    /// Operations kept in the in-memory history (older ones are folded).
    pub max_history: usize,
    pub fault: Option<Fault>,
    /// Where operations are made durable before they are acknowledged
    /// (`None`: ephemeral).
    pub store: Option<Arc<dyn Store>>,
    /// A snapshot every this many operations (bounds recovery's replay).
    pub snapshot_every: u64,
}

impl std::fmt::Debug for dyn Store {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Store")
    }
}

/// One entry of a history page.
pub struct HistoryItem {
    pub seq: u64,
    pub step: u64,
    pub op: Operation,
    /// Undone: Redo can apply it again.
    pub undone: bool,
}

/// A page of a session's history: the oldest seq kept, and its entries.
pub type HistoryPage = (u64, Vec<HistoryItem>);

enum Control {
    Export { reply: oneshot::Sender<(u64, Scene)> },
    History { start_seq: u64, limit: usize, reply: oneshot::Sender<HistoryPage> },
    ForkState { before_seq: u64, reply: oneshot::Sender<Result<(Scene, u64), ServiceError>> },
    Publish,
    WaitRest { max_steps: u64, reply: oneshot::Sender<RestReport> },
    Stop,
}

/// A batch queued with [`Session::submit`].
pub struct Submitted(oneshot::Receiver<Result<Vec<OpResult>, ServiceError>>);

/// What changes a session, in the order it arrives.
enum OpsMsg {
    Batch { batch: Vec<OpRequest>, reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>> },
    Undo { count: u64, reply: oneshot::Sender<Result<Status, ServiceError>> },
    Redo { count: u64, reply: oneshot::Sender<Result<Status, ServiceError>> },
}

/// What the handlers and the actor share.
struct Shared {
    status: Mutex<Status>,
    life: watch::Sender<Life>,
    stop: AtomicBool,
    /// Batches acknowledged so far.
    acked: AtomicU64,
    viewers: AtomicU64,
}

/// The handle the service keeps per session.
pub struct Session {
    pub id: String,
    pub tokens: Tokens,
    pub params: Params,
    pub threads: usize,
    pub sides: Vec<u32>,
    pub cells: usize,
    pub run_cap: u64,
    ops: mpsc::Sender<OpsMsg>,
    control: mpsc::Sender<Control>,
    frames: watch::Receiver<Arc<Published>>,
    shared: Arc<Shared>,
    /// Becomes true when the actor thread has ended and its workers with it.
    ended: watch::Receiver<bool>,
    thread: Mutex<Option<std::thread::JoinHandle<()>>>,
    /// Frames encoded for one viewer, reused by the others of its view.
    pub frames_shared: crate::frames::SharedFrames,
}

/// Batches of operations queued per session: each stream or unary call has
/// at most one in flight, so this bounds waiting callers, not memory.
const OPS_QUEUE: usize = 16;
const CONTROL_QUEUE: usize = 64;
/// Target length of one slice of a run.
const RUN_SLICE: Duration = Duration::from_millis(2);
/// Viewers never see more than this many publications a second.
const MAX_PUBLISH_HZ: f64 = 120.0;

fn now_us() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_micros() as u64).unwrap_or(0)
}

fn tool_positions(scene: &Scene) -> Vec<ToolPos> {
    scene.tools().map(|(id, t)| ToolPos { id: id.0, position: t.position() }).collect()
}

/// Everything a new session needs.
pub struct SessionSpec {
    pub id: String,
    pub tokens: Tokens,
    pub scene: Scene,
    pub params: Params,
    pub threads: usize,
    pub config: ActorConfig,
    /// The session's share of the server's limits, given back when its
    /// threads have ended.
    pub reservation: Reservation,
    /// A new session (stored at start) or one recovered from the store.
    pub origin: Origin,
}

/// Where a session comes from.
pub enum Origin {
    /// Created now at `step` (0, or a fork's step); stored (with this
    /// record) before it answers anything.
    New { record: SessionRecord, step: u64 },
    /// Recovered: `scene` is the state cut at `cut`; `log` are the
    /// operations logged after `base` (or after the scene when there is no
    /// older base), undone ones from `undone_from`.
    Recovered { cut: Cut, base: Option<StoredSnapshot>, log: Vec<LogEntry>, undone_from: Option<u64> },
}

/// A recovered session's engine and where it stands.
struct Restored {
    engine: Engine,
    run: Run,
    seq: u64,
    landed: VecDeque<(u64, Landed)>,
    redo: Vec<LogEntry>,
    keys: Keys,
    /// The (seq, step) of a stored snapshot that is the state it stands in.
    stored_at: Option<(u64, u64)>,
}

fn internal(e: impl std::fmt::Display) -> ServiceError {
    ServiceError::Internal(format!("replaying the log: {e}"))
}

/// SPEC §8 replay of a stored session: the operations after the scene's
/// snapshot applied at their steps; then, with an undo in effect, the run
/// to the first undone operation's step, in the run it found. A snapshot
/// cut later in a run goes on in that run when no operation follows it.
/// The undo window goes back to `base` when there is an older one.
#[allow(clippy::too_many_arguments)]
fn restore(
    scene: Scene,
    params: Params,
    pool: PoolConfig,
    config: &ActorConfig,
    Cut { seq, step, run: cut_in }: Cut,
    base: Option<StoredSnapshot>,
    log: Vec<LogEntry>,
    undone_from: Option<u64>,
) -> Result<Restored, ServiceError> {
    // A later cut is not the state right after an operation: it cannot
    // stand in the history as one.
    let checkpoint = base.as_ref().filter(|_| cut_in.is_none()).map(|_| scene.clone());
    let mut engine = Engine::new(scene, params, pool)?;
    engine.start_at(step)?;
    let mut run = match cut_in {
        Some(l) => run_of(l, config.run_cap),
        None if seq == 0 => first_steps(&mut engine, config.run_cap)?,
        None => Run::fresh(config.run_cap),
    };
    let (active, undone): (Vec<LogEntry>, Vec<LogEntry>) =
        log.into_iter().partition(|e| undone_from.is_none_or(|u| e.seq < u));
    let mut last = seq;
    for e in active.iter().filter(|e| e.seq > seq) {
        run_to(&mut engine, e).map_err(internal)?;
        engine.apply(e.op.clone()).map_err(internal)?;
        run = Run::fresh(config.run_cap);
        last = e.seq;
    }
    let stored_at = (last == seq && engine.step_index() == step).then_some((seq, step));
    tracing::info!(
        from_seq = seq,
        from_step = step,
        cut_in_run = cut_in.is_some(),
        replayed_ops = last - seq,
        replayed_steps = engine.step_index() - step,
        "session restored"
    );
    if let Some(first) = undone.first() {
        run_to(&mut engine, first).map_err(internal)?;
        run = run_of(first.landed, config.run_cap);
    }
    let (folded, base_scene, base_step) = match base {
        Some(b) => (b.cut.seq, b.scene, b.cut.step),
        None => (seq, engine.history().base().clone(), step),
    };
    let entries: Vec<clay_core::history::Entry> = active
        .iter()
        .filter(|e| e.seq > folded)
        .map(|e| clay_core::history::Entry { step: e.step, op: e.op.clone() })
        .collect();
    let checkpoint = checkpoint.map(|scene| (scene, step, (seq - folded) as usize)).filter(|c| c.2 > 0);
    let history = clay_core::history::History::restored(base_scene, base_step, folded, entries, params, checkpoint)
        .map_err(internal)?;
    engine.extend_history(history).map_err(internal)?;
    engine.set_history_limit(config.max_history);
    let landed = active.iter().filter(|e| e.seq > folded).map(|e| (e.seq, e.landed)).collect();
    let mut keys = Keys::default();
    for e in &active {
        if let Some(k) = &e.key {
            keys.insert(k, e.seq, e.step);
        }
    }
    Ok(Restored { engine, run, seq: last, landed, redo: undone, keys, stored_at })
}

/// Runs `engine` exactly to the step logged operation `e` landed at.
fn run_to(engine: &mut Engine, e: &LogEntry) -> Result<(), String> {
    let gap = e.step.checked_sub(engine.step_index()).ok_or_else(|| {
        format!("operation {} is at step {}, before the state it follows (step {})", e.seq, e.step, engine.step_index())
    })?;
    engine.run(gap).map_err(|e| format!("the engine failed: {e}"))
}

/// The run a landed operation found, to go on with.
fn run_of(l: Landed, cap: u64) -> Run {
    Run { steps: l.run_steps, cap, quiet: l.quiet, state: l.state }
}

impl Session {
    pub fn start(spec: SessionSpec) -> Result<Session, ServiceError> {
        let SessionSpec { id, tokens, scene, params, threads, config, reservation, origin } = spec;
        let dims = scene.lattice().dims();
        let sides = dims.sides()[..dims.rank()].iter().map(|&s| s as u32).collect();
        let mut pool = PoolConfig::new(threads);
        if let Some(Fault::WorkerPanic(step)) = config.fault {
            pool.fault = Some((0, step));
        }
        let run_cap = config.run_cap.max(2);
        let mut landed = VecDeque::new();
        let mut redo = Vec::new();
        let mut keys = Keys::default();
        let stored_at;
        let (engine, run, seq) = match origin {
            Origin::New { record, step } => {
                if let Some(store) = &config.store {
                    store.create(&record, &scene, step)?;
                }
                let mut engine = Engine::new(scene, params, pool)?;
                engine.set_history_limit(config.max_history);
                engine.start_at(step)?;
                let run = first_steps(&mut engine, run_cap)?;
                stored_at = (config.store.is_some() && engine.step_index() == step).then_some((0, step));
                (engine, run, 0)
            }
            Origin::Recovered { cut, base, log, undone_from } => {
                let r = restore(
                    scene,
                    params,
                    pool,
                    &ActorConfig { run_cap, ..config.clone() },
                    cut,
                    base,
                    log,
                    undone_from,
                )?;
                landed = r.landed;
                redo = r.redo;
                keys = r.keys;
                stored_at = r.stored_at;
                (r.engine, r.run, r.seq)
            }
        };
        let total_mass = engine.lattice().total_mass() as u64;
        let status = Status {
            step: engine.step_index(),
            state: run.state,
            run_steps: run.steps,
            total_mass,
            tools: tool_positions(engine.scene()),
            history_len: seq,
            undo_len: engine.history().len() as u64,
            redo_len: redo.len() as u64,
        };
        let first = Arc::new(Published {
            seq: 0,
            version: 0,
            step: engine.step_index(),
            state: run.state,
            total_mass,
            lattice: Frozen::capture(engine.lattice(), 0),
            tools: status.tools.clone(),
            published_us: now_us(),
        });
        let (frames_tx, frames) = watch::channel(first);
        let (ops, ops_rx) = mpsc::channel(OPS_QUEUE);
        let (control, control_rx) = mpsc::channel(CONTROL_QUEUE);
        let (life, _) = watch::channel(Life::Alive);
        let shared = Arc::new(Shared {
            status: Mutex::new(status),
            life,
            stop: AtomicBool::new(false),
            acked: AtomicU64::new(0),
            viewers: AtomicU64::new(0),
        });
        let (ended_tx, ended) = watch::channel(false);
        let span = tracing::info_span!("session", id = %id);
        let actor_shared = shared.clone();
        let actor_id = id.clone();
        let runtime = tokio::runtime::Builder::new_current_thread()
            .build()
            .map_err(|e| ServiceError::Internal(format!("cannot start the session's waiting loop: {e}")))?;
        let thread = std::thread::Builder::new()
            .name(format!("session-{}", &id[..8.min(id.len())]))
            .spawn(move || {
                let _enter = span.enter();
                let shared = actor_shared;
                let actor = Actor {
                    id: actor_id,
                    seq,
                    engine,
                    ops: ops_rx,
                    control: control_rx,
                    frames: frames_tx,
                    shared: shared.clone(),
                    runtime,
                    config: ActorConfig { run_cap, ..config },
                    publications: 0,
                    last_publish: None,
                    steps_per_slice: 1,
                    total_mass,
                    run,
                    pending: None,
                    waiters: Vec::new(),
                    landed,
                    redo,
                    committing: VecDeque::new(),
                    published_step: None,
                    rewound: true,
                    changed_since_publish: true,
                    stored_at,
                    keys,
                };
                let outcome = catch_unwind(AssertUnwindSafe(move || actor.run()));
                let failure = match outcome {
                    Ok(Ok(())) => None,
                    Ok(Err(why)) => Some(why),
                    Err(panic) => Some(format!("the session's actor panicked: {}", panic_message(&*panic))),
                };
                if let Some(why) = failure {
                    tracing::error!(error = %why, "session failed");
                    shared.life.send_if_modified(|l| {
                        let alive = *l == Life::Alive;
                        if alive {
                            *l = Life::Failed(why);
                        }
                        alive
                    });
                }
                // The engine (and its workers) are gone by now: give the
                // limits back, then say so.
                drop(reservation);
                let _ = ended_tx.send(true);
            })
            .map_err(|e| ServiceError::Internal(format!("cannot start session thread: {e}")))?;
        Ok(Session {
            id,
            tokens,
            params,
            threads,
            sides,
            cells: dims.len(),
            run_cap,
            ops,
            control,
            frames,
            shared,
            ended,
            thread: Mutex::new(Some(thread)),
            frames_shared: Default::default(),
        })
    }

    /// A stored session that could not be rebuilt: it answers every call
    /// with its failure (INTERNAL, naming why) until it is deleted. No
    /// engine, no threads, no cells reserved.
    pub fn failed(id: String, tokens: Tokens, params: Params, sides: Vec<u32>, why: String) -> Session {
        let lattice = Lattice::new(clay_core::Dims::new2(2, 2).expect("2 × 2 is a lattice"));
        let status = Status {
            step: 0,
            state: RunState::Stable,
            run_steps: 0,
            total_mass: 0,
            tools: Vec::new(),
            history_len: 0,
            undo_len: 0,
            redo_len: 0,
        };
        let (_, frames) = watch::channel(Arc::new(Published {
            seq: 0,
            version: 0,
            step: 0,
            state: RunState::Stable,
            total_mass: 0,
            lattice: Frozen::capture(&lattice, 0),
            tools: Vec::new(),
            published_us: now_us(),
        }));
        let (ops, _) = mpsc::channel(1);
        let (control, _) = mpsc::channel(1);
        let (life, _) = watch::channel(Life::Failed(why));
        let (_, ended) = watch::channel(true);
        let shared = Arc::new(Shared {
            status: Mutex::new(status),
            life,
            stop: AtomicBool::new(true),
            acked: AtomicU64::new(0),
            viewers: AtomicU64::new(0),
        });
        Session {
            id,
            tokens,
            params,
            threads: 1,
            cells: 0,
            sides,
            run_cap: 0,
            ops,
            control,
            frames,
            shared,
            ended,
            thread: Mutex::new(None),
            frames_shared: Default::default(),
        }
    }

    /// The error a call gets from a session that no longer lives.
    pub fn check_alive(&self) -> Result<(), ServiceError> {
        match &*self.shared.life.borrow() {
            Life::Alive => Ok(()),
            Life::Deleted => Err(ServiceError::Deleted(self.id.clone())),
            Life::ShuttingDown => Err(ServiceError::Unavailable),
            Life::Failed(why) => Err(ServiceError::SessionFailed { id: self.id.clone(), why: why.clone() }),
        }
    }

    /// Why a reply did not come: the session ended meanwhile. A reply is
    /// dropped only by an actor on its way out, which records why before
    /// its thread ends.
    async fn gone(&self) -> ServiceError {
        self.ended().await;
        self.check_alive().err().unwrap_or_else(|| ServiceError::Internal("the session stopped".into()))
    }

    pub fn life(&self) -> watch::Receiver<Life> {
        self.shared.life.subscribe()
    }

    pub async fn apply(&self, batch: Vec<OpRequest>) -> Result<Vec<OpResult>, ServiceError> {
        self.change(|reply| OpsMsg::Batch { batch, reply }).await
    }

    /// Queues a batch and returns at once: its results come on the
    /// receiver, after those of every batch submitted before it (a stream
    /// keeps several in flight while they commit).
    pub async fn submit(&self, batch: Vec<OpRequest>) -> Result<Submitted, ServiceError> {
        self.check_alive()?;
        let (reply, rx) = oneshot::channel();
        if self.ops.send(OpsMsg::Batch { batch, reply }).await.is_err() {
            return Err(self.gone().await);
        }
        Ok(Submitted(rx))
    }

    /// The results of a submitted batch.
    pub async fn results(&self, s: Submitted) -> Result<Vec<OpResult>, ServiceError> {
        match s.0.await {
            Ok(r) => r,
            Err(_) => Err(self.gone().await),
        }
    }

    /// Takes back the last `count` operations (SPEC §8 undo); the status
    /// right after it (a running session moves on at once).
    pub async fn undo(&self, count: u64) -> Result<Status, ServiceError> {
        self.change(|reply| OpsMsg::Undo { count, reply }).await
    }

    /// Applies again the first `count` undone operations; the status right
    /// after it.
    pub async fn redo(&self, count: u64) -> Result<Status, ServiceError> {
        self.change(|reply| OpsMsg::Redo { count, reply }).await
    }

    async fn change<T>(
        &self,
        make: impl FnOnce(oneshot::Sender<Result<T, ServiceError>>) -> OpsMsg,
    ) -> Result<T, ServiceError> {
        self.check_alive()?;
        let (reply, rx) = oneshot::channel();
        if self.ops.send(make(reply)).await.is_err() {
            return Err(self.gone().await);
        }
        match rx.await {
            Ok(r) => r,
            Err(_) => Err(self.gone().await),
        }
    }

    async fn ask<T>(&self, make: impl FnOnce(oneshot::Sender<T>) -> Control) -> Result<T, ServiceError> {
        self.check_alive()?;
        let (reply, rx) = oneshot::channel();
        if self.control.send(make(reply)).await.is_err() {
            return Err(self.gone().await);
        }
        match rx.await {
            Ok(r) => Ok(r),
            Err(_) => Err(self.gone().await),
        }
    }

    /// Waits until the session rests, at most `max_steps` more steps; a
    /// session at rest because its last run was capped runs again.
    pub async fn wait_rest(&self, max_steps: u64) -> Result<RestReport, ServiceError> {
        self.ask(|reply| Control::WaitRest { max_steps, reply }).await
    }

    /// A page of the history from `start_seq`.
    pub async fn history(&self, start_seq: u64, limit: usize) -> Result<HistoryPage, ServiceError> {
        self.ask(|reply| Control::History { start_seq, limit, reply }).await
    }

    /// The state just before operation `before_seq` landed (0: now), and
    /// its step.
    pub async fn fork_state(&self, before_seq: u64) -> Result<(Scene, u64), ServiceError> {
        self.ask(|reply| Control::ForkState { before_seq, reply }).await?
    }

    /// The scene at the current step boundary, with every acknowledged
    /// operation in it.
    pub async fn scene(&self) -> Result<(u64, Scene), ServiceError> {
        self.ask(|reply| Control::Export { reply }).await
    }

    pub fn status(&self) -> Status {
        self.shared.status.lock().clone()
    }

    /// A receiver of published states.
    pub fn subscribe(&self) -> watch::Receiver<Arc<Published>> {
        self.frames.clone()
    }

    /// Batches acknowledged so far: a publication older than this misses
    /// some of them.
    pub fn acked(&self) -> u64 {
        self.shared.acked.load(Ordering::Acquire)
    }

    /// Asks the actor for a fresh publication (a new viewer, or one that
    /// saw a publication older than an acknowledgement).
    pub fn request_publication(&self) {
        // A full queue already holds work that wakes the actor, and it
        // publishes after every slice while viewers watch.
        let _ = self.control.try_send(Control::Publish);
    }

    pub fn viewers(&self) -> u64 {
        self.shared.viewers.load(Ordering::Acquire)
    }

    /// Counts a new viewer unless the session has `max` already.
    pub fn add_viewer(&self, max: u64) -> Result<ViewerGuard, ServiceError> {
        self.shared
            .viewers
            .fetch_update(Ordering::AcqRel, Ordering::Acquire, |v| (v < max).then_some(v + 1))
            .map_err(|_| ServiceError::ResourceExhausted(format!("the session has its limit of {max} viewers")))?;
        metrics::gauge!("clay_viewers").increment(1.0);
        Ok(ViewerGuard(self.shared.clone()))
    }

    /// Ends the session: from now on its calls get `why`'s error, its
    /// streams end with it, and its actor stops after the current slice.
    pub fn end(&self, why: Life) {
        self.shared.life.send_if_modified(|l| {
            let alive = *l == Life::Alive;
            if alive {
                *l = why;
            }
            alive
        });
        self.shared.stop.store(true, Ordering::Release);
        let _ = self.control.try_send(Control::Stop);
    }

    /// Waits until the actor thread and its workers have ended.
    pub async fn ended(&self) {
        let mut ended = self.ended.clone();
        let _ = ended.wait_for(|e| *e).await;
    }

    /// Joins the actor thread (after `end`); blocking.
    pub fn join(&self) {
        if let Some(t) = self.thread.lock().take() {
            let _ = t.join();
        }
    }
}

/// Counts a viewer while alive.
pub struct ViewerGuard(Arc<Shared>);

impl Drop for ViewerGuard {
    fn drop(&mut self) {
        self.0.viewers.fetch_sub(1, Ordering::AcqRel);
        metrics::gauge!("clay_viewers").decrement(1.0);
    }
}

fn panic_message(e: &(dyn std::any::Any + Send)) -> String {
    e.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| e.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// The current run (SPEC §8: after creation or the last applied operation).
#[derive(Clone, Copy)]
struct Run {
    /// Steps of this run so far.
    steps: u64,
    cap: u64,
    /// The last step of this run moved nothing.
    quiet: bool,
    state: RunState,
}

impl Run {
    /// The run an applied operation begins.
    fn fresh(cap: u64) -> Run {
        Run { steps: 0, cap, quiet: false, state: RunState::Running }
    }

    /// This run as stored (with an operation that found it, or a snapshot
    /// cut in it); [`run_of`] turns it back.
    fn landed(&self) -> Landed {
        Landed { state: self.state, run_steps: self.steps, quiet: self.quiet }
    }
}

/// SPEC §8 creation, before the session answers anything: the first two
/// steps tell whether the initial state is at rest (neither parity moves),
/// in which case the session rests at step 0 as if no step had run.
/// Otherwise the run goes on from where these steps left it.
fn first_steps(engine: &mut Engine, cap: u64) -> Result<Run, ServiceError> {
    let first = engine.run_slice(1, false)?;
    let mut run = Run { steps: 1, cap, quiet: first.last_quiet, state: RunState::Running };
    if first.last_quiet {
        let second = engine.run_slice(1, true)?;
        if second.stable {
            engine.rewind_initial_quiet_steps()?;
            return Ok(Run { steps: 0, cap, quiet: true, state: RunState::Stable });
        }
        run.steps = 2;
        run.quiet = second.last_quiet;
    }
    Ok(run)
}

/// A batch whose next command waits for the run after the one before it.
struct PendingBatch {
    done: Vec<OpResult>,
    rest: VecDeque<OpRequest>,
    reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>>,
    /// The run steps at which the waiting command's ack is due.
    due_at: u64,
    /// The run steps when it started to wait (0 for an applied command,
    /// whose run starts with it; later for a duplicate).
    waited_from: u64,
    /// The accepted operations, for the store.
    log: Vec<LogEntry>,
    /// A snapshot cut right after one of them (where, the state, the
    /// oldest seq undo can reach), stored once they are.
    snapshot: Option<(Cut, Scene, u64)>,
    /// What to return to if the store refuses the batch.
    before: Before,
}

/// A batch applied and waiting for its commit (acks leave in order).
struct Committing {
    reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>>,
    done: Vec<OpResult>,
    before: Before,
    /// `None`: nothing to store (ephemeral, or nothing accepted), or the
    /// commit's result already taken into `result`.
    commit: Option<oneshot::Receiver<Result<(), StoreError>>>,
    result: Option<Result<(), StoreError>>,
    snapshot: Option<(Cut, Scene, u64)>,
}

/// Batches applied before the first of them is committed, at most.
const MAX_COMMITTING: usize = 4;

/// The session as a batch found it.
struct Before {
    history_len: usize,
    step: u64,
    run: Run,
    seq: u64,
    total_mass: u64,
    landed_len: usize,
    /// The redo branch the batch's first operation discarded.
    redo: Option<Vec<LogEntry>>,
}

struct Waiter {
    reply: oneshot::Sender<RestReport>,
    from: u64,
    due_at: u64,
}

struct Actor {
    id: String,
    /// Operations accepted so far (the store's sequence numbers).
    seq: u64,
    engine: Engine,
    ops: mpsc::Receiver<OpsMsg>,
    control: mpsc::Receiver<Control>,
    frames: watch::Sender<Arc<Published>>,
    shared: Arc<Shared>,
    /// Blocks on both queues at rest (no I/O, no timers, no threads).
    runtime: tokio::runtime::Runtime,
    config: ActorConfig,
    publications: u64,
    last_publish: Option<Instant>,
    /// Steps per slice, adapted so that a slice lasts about `RUN_SLICE`.
    steps_per_slice: u64,
    total_mass: u64,
    run: Run,
    pending: Option<PendingBatch>,
    waiters: Vec<Waiter>,
    /// The run each retained operation found, by seq, oldest first.
    landed: VecDeque<(u64, Landed)>,
    /// Undone operations, oldest first: what Redo applies again.
    redo: Vec<LogEntry>,
    /// The idempotency keys of the operations in effect.
    keys: Keys,
    /// Batches applied, their commits in flight, oldest first.
    committing: VecDeque<Committing>,
    /// The step of the last publication (its bands' changes are counted
    /// from there), and whether the session went back in time since.
    published_step: Option<u64>,
    rewound: bool,
    /// An operation was applied since the last publication.
    changed_since_publish: bool,
    /// The (seq, step) of the newest stored snapshot, while no operation,
    /// undo or redo came after it: a drain need not store it again.
    stored_at: Option<(u64, u64)>,
}

enum Wake {
    Ops(OpsMsg),
    Control(Control),
    Committed(Result<(), StoreError>),
    Closed,
}

impl Actor {
    /// The actor's loop; `Err` marks the session failed.
    fn run(mut self) -> Result<(), String> {
        self.update_status();
        let out = self.serve();
        // What was applied and is committing still gets its acks (or its
        // refusal) before the actor ends.
        let last = self.finish_commits(true);
        let out = out.and(last);
        if out.is_ok() && *self.shared.life.borrow() == Life::ShuttingDown {
            self.hand_over()?;
        }
        out
    }

    /// The server is stopping (a drain): the session is stored as it
    /// stands, so that whoever recovers it — this server restarted, or
    /// another replica — goes on from this step in this run rather than
    /// replaying from the last snapshot. A batch still waiting for its
    /// settle run was never stored: it is refused (UNAVAILABLE, to be sent
    /// again wherever the session goes) and taken back first. With an undo
    /// in effect the redo branch needs the states before it, so the
    /// snapshots stay as they are.
    fn hand_over(&mut self) -> Result<(), String> {
        if let Some(p) = self.pending.take() {
            let c = Committing {
                reply: p.reply,
                done: p.done,
                before: p.before,
                commit: None,
                result: None,
                snapshot: None,
            };
            self.take_back(c, StoreError::Failed("the server is stopping; send it again".into()))?;
        }
        let Some(store) = self.config.store.clone() else { return Ok(()) };
        let (seq, step) = (self.seq, self.engine.step_index());
        if !self.redo.is_empty() || self.stored_at == Some((seq, step)) {
            return Ok(());
        }
        let t0 = Instant::now();
        let cut = Cut { seq, step, run: Some(self.run.landed()) };
        match store.snapshot(&self.id, cut, self.engine.scene(), self.first_retained()) {
            Ok(()) => {
                self.stored_at = Some((seq, step));
                tracing::info!(
                    seq,
                    step,
                    seconds = t0.elapsed().as_secs_f64(),
                    "stored as it stands, for whoever goes on"
                );
            }
            // The log still holds everything: whoever goes on replays more.
            Err(e) => tracing::warn!(error = %e, seq, step, "storing the session as it stands failed"),
        }
        Ok(())
    }

    fn serve(&mut self) -> Result<(), String> {
        loop {
            if self.shared.stop.load(Ordering::Acquire) {
                return Ok(());
            }
            self.finish_commits(false)?;
            if self.pending.as_ref().is_some_and(|p| self.run.state.at_rest() || self.run.steps >= p.due_at) {
                let p = self.pending.take().expect("checked");
                self.continue_batch(p)?;
                continue;
            }
            while let Ok(c) = self.control.try_recv() {
                if !self.on_control(c)? {
                    return Ok(());
                }
            }
            let can_take = self.pending.is_none() && self.committing.len() < MAX_COMMITTING;
            if can_take {
                match self.ops.try_recv() {
                    Ok(msg) => {
                        self.on_ops(msg)?;
                        continue;
                    }
                    Err(mpsc::error::TryRecvError::Disconnected) => return Ok(()),
                    Err(mpsc::error::TryRecvError::Empty) => {}
                }
            }
            if self.run.state == RunState::Running {
                self.slice()?;
                continue;
            }
            // At rest with nothing to do: block until a command comes or
            // the oldest commit is done.
            let (ops, control, runtime) = (&mut self.ops, &mut self.control, &self.runtime);
            let commit = self.committing.front_mut().and_then(|c| c.commit.as_mut());
            let wake = runtime.block_on(async {
                let committed = async {
                    match commit {
                        Some(rx) => (&mut *rx)
                            .await
                            .unwrap_or_else(|_| Err(StoreError::Failed("the store's committer stopped".into()))),
                        None => std::future::pending().await,
                    }
                };
                tokio::select! {
                    c = control.recv() => c.map_or(Wake::Closed, Wake::Control),
                    m = ops.recv(), if can_take => m.map_or(Wake::Closed, Wake::Ops),
                    r = committed => Wake::Committed(r),
                }
            });
            match wake {
                Wake::Ops(msg) => self.on_ops(msg)?,
                Wake::Control(c) => {
                    if !self.on_control(c)? {
                        return Ok(());
                    }
                }
                Wake::Committed(r) => {
                    if let Some(front) = self.committing.front_mut() {
                        front.commit = None;
                        front.result = Some(r);
                    }
                }
                Wake::Closed => return Ok(()),
            }
        }
    }

    /// Handles a control message; false means stop.
    fn on_control(&mut self, c: Control) -> Result<bool, String> {
        match c {
            Control::Stop => return Ok(false),
            Control::Publish => self.publish(),
            Control::Export { reply } => {
                let _ = reply.send((self.engine.step_index(), self.engine.scene().clone()));
            }
            Control::History { start_seq, limit, reply } => {
                let entries = &self.engine.history().entries;
                let first = self.first_retained();
                let from = start_seq.max(first);
                let active = entries.iter().enumerate().map(|(k, e)| (first + k as u64, e.step, &e.op, false));
                let undone = self.redo.iter().map(|e| (e.seq, e.step, &e.op, true));
                let page = active
                    .chain(undone)
                    .skip_while(|(seq, ..)| *seq < from)
                    .take(limit)
                    .map(|(seq, step, op, undone)| HistoryItem { seq, step, op: op.clone(), undone })
                    .collect();
                let _ = reply.send((first, page));
            }
            Control::ForkState { before_seq, reply } => {
                let _ = reply.send(self.state_before(before_seq));
            }
            Control::WaitRest { max_steps, reply } => {
                if self.run.state == RunState::Capped {
                    // Asked to go on: a new run, capped by the request.
                    self.run = Run {
                        steps: 0,
                        cap: max_steps.clamp(1, self.config.run_cap),
                        quiet: false,
                        state: RunState::Running,
                    };
                    self.update_status();
                }
                let waiter = Waiter { reply, from: self.run.steps, due_at: self.run.steps.saturating_add(max_steps) };
                if self.run.state.at_rest() {
                    self.resolve(waiter);
                } else {
                    self.waiters.push(waiter);
                }
            }
        }
        Ok(true)
    }

    /// The state just before operation `before_seq` landed, at its step,
    /// by replaying the retained history (SPEC §8 replay).
    fn state_before(&self, before_seq: u64) -> Result<(Scene, u64), ServiceError> {
        let invalid = |why: String| ServiceError::invalid("before_seq", why);
        if before_seq == 0 {
            return Ok((self.engine.scene().clone(), self.engine.step_index()));
        }
        let history = self.engine.history();
        let first = self.first_retained();
        if self.redo.first().is_some_and(|e| before_seq >= e.seq) {
            return Err(ServiceError::FailedPrecondition(format!(
                "`before_seq`: operation {before_seq} is undone; redo it, or fork before an operation in effect"
            )));
        }
        if before_seq > self.seq {
            return Err(invalid(format!("the session has {} operations", self.seq)));
        }
        if before_seq < first {
            return Err(ServiceError::FailedPrecondition(format!(
                "`before_seq`: operations before {first} are folded into the base state; the history starts there"
            )));
        }
        let k = (before_seq - first) as usize;
        let step = history.entries[k].step;
        let mut prefix = history.clone();
        prefix.truncate(k).map_err(|e| ServiceError::Internal(e.to_string()))?;
        let (mut scene, _) = prefix.replay(step).map_err(|e| ServiceError::Internal(e.to_string()))?;
        scene.take_touched();
        Ok((scene, step))
    }

    fn resolve(&self, w: Waiter) {
        let stats = density_stats(self.engine.lattice(), self.engine.params().threshold);
        let _ = w.reply.send(RestReport {
            steps: self.run.steps.saturating_sub(w.from),
            state: self.run.state,
            step: self.engine.step_index(),
            stats,
        });
    }

    fn on_ops(&mut self, msg: OpsMsg) -> Result<(), String> {
        match msg {
            OpsMsg::Batch { batch, reply } => self.start_batch(batch, reply),
            OpsMsg::Undo { count, reply } => {
                // The store sees the undo mark after every append before it.
                self.finish_commits(true)?;
                let r = self.undo(count)?;
                let _ = reply.send(r.map(|()| self.shared.status.lock().clone()));
                Ok(())
            }
            OpsMsg::Redo { count, reply } => {
                self.finish_commits(true)?;
                let r = self.redo_ops(count)?;
                let _ = reply.send(r.map(|()| self.shared.status.lock().clone()));
                Ok(())
            }
        }
    }

    /// The first retained operation's seq.
    fn first_retained(&self) -> u64 {
        self.seq + 1 - self.engine.history().len() as u64
    }

    /// Forgets the runs of operations the history has folded.
    fn prune_landed(&mut self) {
        let first = self.first_retained();
        while self.landed.front().is_some_and(|(s, _)| *s < first) {
            self.landed.pop_front();
        }
    }

    fn landed_of(&self, seq: u64) -> Result<Landed, String> {
        self.landed
            .iter()
            .find(|(s, _)| *s == seq)
            .map(|(_, l)| *l)
            .ok_or_else(|| format!("no record of the run operation {seq} found"))
    }

    /// SPEC §8 undo: back to exactly the state just before the earliest of
    /// the last `count` operations landed, at its step, in the run it found.
    /// The mark is stored first: if the store refuses, nothing changes.
    fn undo(&mut self, count: u64) -> Result<Result<(), ServiceError>, String> {
        let k = count.max(1);
        let retained = self.engine.history().len() as u64;
        if self.seq == 0 || retained == 0 {
            return Ok(Err(ServiceError::FailedPrecondition(
                "nothing to undo: no operation is retained since the session began or its base state".into(),
            )));
        }
        if k > retained {
            return Ok(Err(ServiceError::FailedPrecondition(format!(
                "`count`: {k} is more than the {retained} operations that can be undone (older ones are folded \
                 into the base state; see --max-history)"
            ))));
        }
        let keep = (retained - k) as usize;
        let first = self.seq - k + 1;
        let mut undone = Vec::with_capacity(k as usize);
        for (e, seq) in self.engine.history().entries[keep..].iter().zip(first..) {
            let (op, landed, key) = (e.op.clone(), self.landed_of(seq)?, self.keys.key_of(seq));
            undone.push(LogEntry { seq, step: e.step, op, landed, key });
        }
        if let Some(store) = &self.config.store
            && let Err(e) = store.set_undone(&self.id, Some(first))
        {
            return Ok(Err(e.into()));
        }
        let step = undone[0].step;
        self.engine.roll_back(keep, step).map_err(|e| format!("cannot undo: {e}"))?;
        self.rewound = true;
        self.changed_since_publish = true;
        self.run = run_of(undone[0].landed, self.config.run_cap);
        undone.append(&mut self.redo);
        self.redo = undone;
        self.landed.retain(|(s, _)| *s < first);
        self.keys.forget_from(first);
        self.seq = first - 1;
        tracing::info!(count = k, step, "undone");
        self.changed_outside_batch();
        Ok(Ok(()))
    }

    /// SPEC §8 redo: the first `count` undone operations applied again at
    /// their own steps; the session then stands where undoing the rest
    /// would have left it (or, all redone, runs on after the last).
    fn redo_ops(&mut self, count: u64) -> Result<Result<(), ServiceError>, String> {
        let j = count.max(1);
        if self.redo.is_empty() {
            return Ok(Err(ServiceError::FailedPrecondition("nothing to redo".into())));
        }
        if j > self.redo.len() as u64 {
            return Ok(Err(ServiceError::FailedPrecondition(format!(
                "`count`: {j} is more than the {} undone operations",
                self.redo.len()
            ))));
        }
        let j = j as usize;
        if let Some(store) = &self.config.store
            && let Err(e) = store.set_undone(&self.id, self.redo.get(j).map(|e| e.seq))
        {
            return Ok(Err(e.into()));
        }
        let start = self.redo[0].step;
        if self.engine.step_index() != start {
            // The session ran on after the undo: back to where it left it.
            let len = self.engine.history().len();
            self.engine.roll_back(len, start).map_err(|e| format!("cannot redo: {e}"))?;
            self.rewound = true;
            self.changed_since_publish = true;
        }
        let again: Vec<LogEntry> = self.redo.drain(..j).collect();
        for e in again {
            run_to(&mut self.engine, &e)?;
            self.engine.apply(e.op).map_err(|err| format!("redoing operation {}: {err}", e.seq))?;
            self.changed_since_publish = true;
            self.landed.push_back((e.seq, e.landed));
            if let Some(k) = &e.key {
                self.keys.insert(k, e.seq, e.step);
            }
            self.seq = e.seq;
        }
        self.run = match self.redo.first() {
            Some(next) => {
                run_to(&mut self.engine, next)?;
                run_of(next.landed, self.config.run_cap)
            }
            None => Run::fresh(self.config.run_cap),
        };
        self.prune_landed();
        tracing::info!(count = j, step = self.engine.step_index(), "redone");
        self.changed_outside_batch();
        Ok(Ok(()))
    }

    /// After an undo or redo: the mass from the lattice, waits and viewers
    /// told, the status before the reply.
    fn changed_outside_batch(&mut self) {
        self.stored_at = None;
        self.total_mass = self.engine.lattice().total_mass() as u64;
        let at_rest = self.run.state.at_rest();
        let steps = self.run.steps;
        let (due, wait): (Vec<Waiter>, Vec<Waiter>) =
            std::mem::take(&mut self.waiters).into_iter().partition(|_| at_rest);
        self.waiters = wait
            .into_iter()
            .map(|w| Waiter { from: steps, due_at: steps.saturating_add(w.due_at - w.from), ..w })
            .collect();
        self.update_status();
        for w in due {
            self.resolve(w);
        }
        self.shared.acked.fetch_add(1, Ordering::AcqRel);
        if self.shared.viewers.load(Ordering::Acquire) > 0 {
            self.publish();
        }
    }

    fn start_batch(
        &mut self,
        batch: Vec<OpRequest>,
        reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>>,
    ) -> Result<(), String> {
        let before = Before {
            history_len: self.engine.history().len(),
            step: self.engine.step_index(),
            run: self.run,
            seq: self.seq,
            total_mass: self.total_mass,
            landed_len: self.landed.len(),
            redo: None,
        };
        let p = PendingBatch {
            done: Vec::with_capacity(batch.len()),
            rest: batch.into(),
            reply,
            due_at: 0,
            waited_from: 0,
            log: Vec::new(),
            snapshot: None,
            before,
        };
        self.continue_batch(p)
    }

    /// Parks the batch until the session rests or its last command's
    /// settle (`settle` run steps from step `from` of the current run)
    /// runs out; `serve` then goes on with it.
    fn wait_for_settle(&mut self, mut p: PendingBatch, from: u64, settle: u64) -> Result<(), String> {
        p.due_at = from.saturating_add(settle);
        p.waited_from = from;
        self.pending = Some(p);
        self.update_status();
        Ok(())
    }

    /// Applies the batch's commands in order until one has to wait for its
    /// settle run; replies once all are done.
    fn continue_batch(&mut self, mut p: PendingBatch) -> Result<(), String> {
        if let Some(last) = p.done.last_mut()
            && last.settle_steps == u64::MAX
        {
            // The command that waited: its settle run is over (a
            // duplicate's: the steps it waited).
            last.settle_steps = self.run.steps.saturating_sub(p.waited_from);
            last.state = self.run.state;
        }
        while let Some(req) = p.rest.pop_front() {
            let step = self.engine.step_index();
            if let Some((seq, at)) = req.key.as_deref().and_then(|k| self.keys.get(k)) {
                // Applied before: acknowledged again, after the batch that
                // holds it (acks leave in order, and a refused batch takes
                // every later one with it), never applied twice. With a
                // settle, its ack waits for the session to rest, as the
                // first one did: a client that resends after a lost ack
                // and goes on sends its next command to a resting session,
                // where it would have landed (SPEC §8), not into the run
                // after the operation.
                let waits = req.settle_max_steps > 0 && !self.run.state.at_rest();
                p.done.push(OpResult {
                    step: at,
                    outcome: Err(format!("a duplicate of operation {seq}")),
                    settle_steps: if waits { u64::MAX } else { 0 },
                    state: self.run.state,
                    duplicate_of: Some(seq),
                });
                if waits {
                    let from = self.run.steps;
                    return self.wait_for_settle(p, from, req.settle_max_steps);
                }
                continue;
            }
            let outcome = match req.op {
                Err(why) => Err(why),
                Ok(op) => {
                    let logged = self.config.store.is_some().then(|| op.clone());
                    let found = self.run.landed();
                    let outcome = self.apply(op)?;
                    if outcome.is_ok() {
                        self.seq += 1;
                        self.stored_at = None;
                        if p.before.redo.is_none() {
                            // A new operation discards the redo branch.
                            p.before.redo = Some(std::mem::take(&mut self.redo));
                        }
                        self.landed.push_back((self.seq, found));
                        self.prune_landed();
                        if let Some(k) = &req.key {
                            self.keys.insert(k, self.seq, step);
                        }
                        if let Some(op) = logged {
                            p.log.push(LogEntry { seq: self.seq, step, op, landed: found, key: req.key.clone() });
                            if self.seq.is_multiple_of(self.config.snapshot_every.max(1)) {
                                // Right after the operation, before any step.
                                let cut = Cut::after(self.seq, step);
                                p.snapshot = Some((cut, self.engine.scene().clone(), self.first_retained()));
                            }
                        }
                    }
                    outcome
                }
            };
            let applied = outcome.is_ok();
            let waits = applied && req.settle_max_steps > 0;
            p.done.push(OpResult {
                step,
                outcome,
                settle_steps: if waits { u64::MAX } else { 0 },
                state: self.run.state,
                duplicate_of: None,
            });
            if waits {
                // Its run starts with it.
                return self.wait_for_settle(p, 0, req.settle_max_steps);
            }
        }
        // Committed in the background: the next batch may be applied while
        // this one commits (its acks leave in order, once it has).
        let commit = match &self.config.store {
            Some(store) if !p.log.is_empty() => Some(store.append_async(&self.id, std::mem::take(&mut p.log))),
            _ => None,
        };
        self.update_status();
        self.committing.push_back(Committing {
            reply: p.reply,
            done: p.done,
            before: p.before,
            commit,
            result: None,
            snapshot: p.snapshot.take(),
        });
        self.finish_commits(false)
    }

    /// Acknowledges the batches whose commits are done, oldest first;
    /// with `block`, waits for all of them.
    fn finish_commits(&mut self, block: bool) -> Result<(), String> {
        while let Some(front) = self.committing.front_mut() {
            let result = if let Some(r) = front.result.take() {
                r
            } else {
                match front.commit.as_mut() {
                    None => Ok(()),
                    Some(rx) => match rx.try_recv() {
                        Ok(r) => r,
                        Err(oneshot::error::TryRecvError::Empty) if !block => return Ok(()),
                        Err(oneshot::error::TryRecvError::Empty) => {
                            let rx = front.commit.take().expect("checked");
                            self.runtime
                                .block_on(rx)
                                .unwrap_or_else(|_| Err(StoreError::Failed("the store's committer stopped".into())))
                        }
                        Err(oneshot::error::TryRecvError::Closed) => {
                            Err(StoreError::Failed("the store's committer stopped".into()))
                        }
                    },
                }
            };
            let done = self.committing.pop_front().expect("checked");
            match result {
                Ok(()) => self.acknowledge(done),
                Err(e) => self.take_back(done, e)?,
            }
        }
        Ok(())
    }

    /// A batch is durable: its acks leave, then its snapshot is stored.
    fn acknowledge(&mut self, c: Committing) {
        // Acknowledged from here on: publications cut earlier miss it.
        self.shared.acked.fetch_add(1, Ordering::AcqRel);
        if self.shared.viewers.load(Ordering::Acquire) > 0 && self.run.state.at_rest() {
            self.publish();
        }
        let _ = c.reply.send(Ok(c.done));
        if let Some(store) = &self.config.store
            && let Some((cut, scene, keep_from)) = c.snapshot
        {
            let (seq, step, t0) = (cut.seq, cut.step, Instant::now());
            match store.snapshot(&self.id, cut, &scene, keep_from) {
                Ok(()) => {
                    // Still the state, if nothing was applied meanwhile.
                    if self.seq == seq && self.engine.step_index() == step && self.committing.is_empty() {
                        self.stored_at = Some((seq, step));
                    }
                    tracing::debug!(seq, seconds = t0.elapsed().as_secs_f64(), "snapshot stored")
                }
                // The log still holds everything: recovery replays more.
                Err(e) => tracing::warn!(error = %e, seq, "snapshot failed"),
            }
        }
    }

    /// A batch the store refused: not durable, so not applied. The session
    /// goes back to where the batch began, and every batch applied after it
    /// (committing behind it) is refused with it.
    fn take_back(&mut self, mut c: Committing, e: StoreError) -> Result<(), String> {
        tracing::warn!(error = %e, "the store refused a batch; it is taken back");
        let later: Vec<Committing> = self.committing.drain(..).collect();
        let b = &c.before;
        self.engine.roll_back(b.history_len, b.step).map_err(|e| format!("cannot take back a batch: {e}"))?;
        self.rewound = true;
        self.changed_since_publish = true;
        self.run = b.run;
        self.seq = b.seq;
        self.keys.forget_from(b.seq + 1);
        self.stored_at = None;
        self.total_mass = b.total_mass;
        self.landed.truncate(b.landed_len);
        if let Some(redo) = c.before.redo.take() {
            self.redo = redo;
        }
        self.update_status();
        let _ = c.reply.send(Err(e.clone().into()));
        for l in later {
            let _ = l.reply.send(Err(e.clone().into()));
        }
        Ok(())
    }

    /// Applies one operation; an applied one begins a new run.
    fn apply(&mut self, op: Operation) -> Result<Result<OpOutcome, String>, String> {
        metrics::counter!("clay_strokes_total").increment(1);
        if self.config.fault == Some(Fault::ActorPanic) {
            panic!("injected fault: the actor panics on its first operation");
        }
        match self.engine.apply(op) {
            Ok(outcome) => {
                self.changed_since_publish = true;
                match outcome {
                    OpOutcome::Deposited { added } => self.total_mass += added,
                    OpOutcome::Carved { removed } => self.total_mass -= removed,
                    _ => {}
                }
                self.run = Run::fresh(self.config.run_cap);
                Ok(Ok(outcome))
            }
            Err(clay_engine::EngineError::Clay(e)) => Ok(Err(e.to_string())),
            Err(e @ clay_engine::EngineError::Param { .. }) => Ok(Err(e.to_string())),
            Err(e) => Err(format!("the engine failed: {e}")),
        }
    }

    /// One slice of the current run.
    fn slice(&mut self) -> Result<(), String> {
        let mut n = self.steps_per_slice.min(self.run.cap - self.run.steps);
        if let Some(p) = &self.pending {
            n = n.min(p.due_at.saturating_sub(self.run.steps).max(1));
        }
        for w in &self.waiters {
            n = n.min(w.due_at.saturating_sub(self.run.steps).max(1));
        }
        let t0 = Instant::now();
        let out = self.engine.run_slice(n, self.run.quiet).map_err(|e| format!("the engine failed: {e}"))?;
        metrics::counter!("clay_steps_total").increment(out.steps);
        let per_step = t0.elapsed().as_secs_f64() / out.steps.max(1) as f64;
        self.steps_per_slice = ((RUN_SLICE.as_secs_f64() / per_step.max(1e-9)) as u64).clamp(1, 1 << 16);
        self.run.steps += out.steps;
        self.run.quiet = out.last_quiet;
        if out.stable {
            self.run.state = RunState::Stable;
        } else if self.run.steps >= self.run.cap {
            self.run.state = RunState::Capped;
        }
        self.update_status();
        let due: Vec<Waiter> = {
            let (due, wait): (Vec<Waiter>, Vec<Waiter>) = std::mem::take(&mut self.waiters)
                .into_iter()
                .partition(|w| self.run.state.at_rest() || self.run.steps >= w.due_at);
            self.waiters = wait;
            due
        };
        for w in due {
            self.resolve(w);
        }
        if self.shared.viewers.load(Ordering::Acquire) > 0 {
            let due = self.last_publish.is_none_or(|t| t.elapsed().as_secs_f64() >= 1.0 / MAX_PUBLISH_HZ);
            if due || self.run.state.at_rest() {
                self.publish();
            }
        }
        Ok(())
    }

    fn update_status(&self) {
        let mut s = self.shared.status.lock();
        s.step = self.engine.step_index();
        s.state = self.run.state;
        s.run_steps = self.run.steps;
        s.total_mass = self.total_mass;
        s.tools = tool_positions(self.engine.scene());
        s.history_len = self.seq;
        s.undo_len = self.engine.history().len() as u64;
        s.redo_len = self.redo.len() as u64;
    }

    fn publish(&mut self) {
        let version = self.shared.acked.load(Ordering::Acquire);
        let step = self.engine.step_index();
        let unchanged = {
            let last = self.frames.borrow();
            last.version == version && last.step == step && !self.changed_since_publish && last.seq > 0
        };
        if unchanged {
            // Nothing to show that the last one does not (several viewers
            // asking after the same ack): its subscribers are told again.
            self.frames.send_modify(|_| {});
            return;
        }
        self.publications += 1;
        self.last_publish = Some(Instant::now());
        // Copy on write: only the bands of layers that changed since the
        // last publication are copied; a session that went back in time
        // (undo, a taken-back batch) is captured whole.
        let lattice = {
            let last = self.frames.borrow();
            match self.published_step {
                Some(since) if since <= step && !self.rewound => {
                    last.lattice.update(self.engine.lattice(), &self.engine.changed_since(since), self.publications)
                }
                _ => Frozen::capture(self.engine.lattice(), self.publications),
            }
        };
        self.published_step = Some(step);
        self.rewound = false;
        self.changed_since_publish = false;
        let _ = self.frames.send(Arc::new(Published {
            seq: self.publications,
            version,
            step,
            state: self.run.state,
            total_mass: self.total_mass,
            lattice,
            tools: tool_positions(self.engine.scene()),
            published_us: now_us(),
        }));
    }
}
