//! The actor: what owns a session's engine. It runs the current run in
//! slices of about [`RUN_SLICE`], and between slices takes what its queues
//! bring (control first, then changes, unless a batch waits for its settle
//! run or too many commits are in flight). A fatal error ends it and marks
//! the session failed.
//!
//! It holds a thread only while it has work: it is a task on the server's
//! runtime ([`Actor::drive`]) that, while busy, runs phases on the
//! blocking pool, each with a permit of the server's workers (`Workers`: a
//! fair queue; after [`BUSY_BUDGET`] a phase goes to the back if another
//! waits, so a long run cannot starve short ones); at rest it awaits its queues
//! and its oldest commit as a task, holding no thread and using no CPU.

use std::collections::VecDeque;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use clay_core::scenario::density_stats;
use clay_engine::Engine;
use tokio::sync::{mpsc, oneshot, watch};

use super::fatal::{Fatal, panic_message};
use super::handle::{Control, OpsMsg, Shared};
use super::keys::Keys;
use super::recovery::{Restored, Retained};
use super::run::Run;
use super::workers::{Held, Workers};
use clay_core::Scene;

use super::values::{Fault, HistoryItem, Life, OpRequest, OpResult, Published, RestReport, tool_positions};
use crate::admission::{Meter, SESSION_BYTES};
use crate::config::SessionConfig;
use crate::data::RunState;
use crate::data::{Cut, LogEntry};
use crate::error::ServiceError;
use crate::store::{Appended, Store, StoreError};

mod batch;
mod park;
mod publish;
mod undo;

/// Target length of one slice of a run.
const RUN_SLICE: Duration = Duration::from_millis(2);
/// How long a busy phase computes on its turns before it gives them up to
/// a phase that waits for them (with nobody waiting, it goes on).
pub(super) const BUSY_BUDGET: Duration = Duration::from_millis(20);
/// How long a busy phase at rest keeps its thread for what may come next
/// (no permits held): then the actor waits as a task.
pub(super) const GRACE: Duration = Duration::from_millis(10);
/// Viewers never see more than this many publications a second.
pub(super) const MAX_PUBLISH_HZ: f64 = 120.0;

/// A batch whose next command waits for the run after the one before it.
pub(super) struct PendingBatch {
    pub(super) done: Vec<OpResult>,
    pub(super) rest: VecDeque<OpRequest>,
    pub(super) reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>>,
    /// The run steps at which the waiting command's ack is due.
    pub(super) due_at: u64,
    /// The run steps when it started to wait (0 for an applied command,
    /// whose run starts with it; later for a duplicate).
    pub(super) waited_from: u64,
    /// The accepted operations, for the store.
    pub(super) log: Vec<LogEntry>,
    /// A snapshot cut right after one of them (where, the state, the
    /// oldest seq undo can reach), stored once they are.
    pub(super) snapshot: Option<(Cut, Scene, u64)>,
    /// What to return to if the store refuses the batch.
    pub(super) before: Before,
}

/// A batch applied and waiting for its commit (acks leave in order).
pub(super) struct Committing {
    pub(super) reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>>,
    pub(super) done: Vec<OpResult>,
    pub(super) before: Before,
    /// `None`: nothing to store (ephemeral, or nothing accepted), or the
    /// commit's result already taken into `result`.
    pub(super) commit: Option<Appended>,
    pub(super) result: Option<Result<(), StoreError>>,
    pub(super) snapshot: Option<(Cut, Scene, u64)>,
}

/// Batches applied before the first of them is committed, at most.
pub(super) const MAX_COMMITTING: usize = 4;

/// The session as a batch found it.
pub(super) struct Before {
    pub(super) history_len: usize,
    pub(super) step: u64,
    pub(super) run: Run,
    pub(super) seq: u64,
    pub(super) total_mass: u64,
    pub(super) landed_len: usize,
    /// The redo branch the batch's first operation discarded.
    pub(super) redo: Option<Vec<LogEntry>>,
}

/// The actor's ends of the session's queues and channels.
pub(super) struct Channels {
    pub(super) ops: mpsc::Receiver<OpsMsg>,
    pub(super) control: mpsc::Receiver<Control>,
    pub(super) frames: watch::Sender<Arc<Published>>,
}

/// How the actor runs its session.
pub(super) struct Settings {
    pub(super) run_cap: u64,
    pub(super) config: SessionConfig,
    pub(super) store: Option<Arc<dyn Store>>,
    pub(super) fault: Option<Fault>,
    /// Its charge against `--max-resident-bytes`.
    pub(super) meter: Meter,
}

pub(super) struct Actor {
    pub(super) id: String,
    /// Operations accepted so far (the store's sequence numbers).
    pub(super) seq: u64,
    pub(super) engine: Engine,
    pub(super) ops: mpsc::Receiver<OpsMsg>,
    pub(super) control: mpsc::Receiver<Control>,
    pub(super) frames: watch::Sender<Arc<Published>>,
    pub(super) shared: Arc<Shared>,
    /// Steps a run may take before it rests, capped (at least 2).
    pub(super) run_cap: u64,
    pub(super) config: SessionConfig,
    pub(super) store: Option<Arc<dyn Store>>,
    pub(super) fault: Option<Fault>,
    /// Its charge against `--max-resident-bytes`, kept to what it holds.
    pub(super) meter: Meter,
    pub(super) publications: u64,
    pub(super) last_publish: Option<Instant>,
    /// Steps per slice, adapted so that a slice lasts about `RUN_SLICE`.
    pub(super) steps_per_slice: u64,
    pub(super) total_mass: u64,
    pub(super) run: Run,
    pub(super) pending: Option<PendingBatch>,
    pub(super) waiters: Vec<Waiter>,
    /// Each retained operation's run and command, by seq, oldest first.
    pub(super) landed: VecDeque<Retained>,
    /// Undone operations, oldest first: what Redo applies again.
    pub(super) redo: Vec<LogEntry>,
    /// The idempotency keys of the operations in effect.
    pub(super) keys: Keys,
    /// Batches applied, their commits in flight, oldest first.
    pub(super) committing: VecDeque<Committing>,
    /// The step of the last publication (its bands' changes are counted
    /// from there), and whether the session went back in time since.
    pub(super) published_step: Option<u64>,
    pub(super) rewound: bool,
    /// An operation was applied since the last publication.
    pub(super) changed_since_publish: bool,
    /// The (seq, step) of the newest stored snapshot, while no operation,
    /// undo or redo came after it: a drain need not store it again.
    pub(super) stored_at: Option<(u64, u64)>,
    /// What woke it at rest, handled first by the next busy phase.
    pub(super) woken: Option<Wake>,
}

/// What woke an actor at rest.
pub(super) enum Wake {
    Ops(OpsMsg),
    Control(Control),
    Committed(Result<(), StoreError>),
    Closed,
}

/// How a busy phase ended.
pub(super) enum Busy {
    /// At rest with nothing to do: wait for a wake.
    Rest,
    /// Its budget is spent with work left: queue again.
    Yield,
    /// The session stops.
    Stop,
}

pub(super) struct Waiter {
    pub(super) reply: oneshot::Sender<RestReport>,
    pub(super) from: u64,
    pub(super) due_at: u64,
}

impl Actor {
    pub(super) fn new(id: String, r: Restored, channels: Channels, shared: Arc<Shared>, settings: Settings) -> Actor {
        let Channels { ops, control, frames } = channels;
        let Settings { run_cap, config, store, fault, meter } = settings;
        // The status was just made from the same state: no second scan.
        let total_mass = shared.status.lock().total_mass;
        Actor {
            id,
            seq: r.seq,
            total_mass,
            engine: r.engine,
            ops,
            control,
            frames,
            shared,
            run_cap,
            config,
            store,
            fault,
            meter,
            publications: 0,
            last_publish: None,
            steps_per_slice: 1,
            run: r.run,
            pending: None,
            waiters: Vec::new(),
            landed: r.landed,
            redo: r.redo,
            committing: VecDeque::new(),
            published_step: None,
            rewound: true,
            changed_since_publish: true,
            stored_at: r.stored_at,
            keys: r.keys,
            woken: None,
        }
    }

    /// The actor's life on the server's runtime: busy phases on the
    /// blocking pool, each with `permits` of `workers`, and waits at rest
    /// as a task. `Err` marks the session failed. Returns once the engine
    /// (and its workers) are gone.
    pub(super) async fn drive(self: Box<Self>, workers: Workers) -> Result<(), Fatal> {
        let span = tracing::Span::current();
        let mut actor = self;
        actor.update_status();
        let permits = actor.engine.threads().clamp(1, workers.size());
        let out = loop {
            let mut held = Some(workers.acquire(permits).await);
            let (phase, phase_workers) = (span.clone(), workers.clone());
            let (back, busy) = tokio::task::spawn_blocking(move || {
                let _in = phase.enter();
                let busy = catch_unwind(AssertUnwindSafe(|| actor.busy(&mut held, &phase_workers, permits)));
                drop(held);
                (actor, busy)
            })
            .await
            .map_err(|e| Fatal::Panicked(format!("a busy phase did not finish: {e}")))?;
            actor = back;
            match busy {
                Err(panic) => {
                    // No last phase on a state a panic left: dropped as it
                    // is (off the runtime's workers: dropping an engine
                    // joins nothing, but its history may be large).
                    let _ = tokio::task::spawn_blocking(move || drop(actor)).await;
                    return Err(Fatal::Panicked(panic_message(&*panic)));
                }
                Ok(Err(fatal)) => break Err(fatal),
                Ok(Ok(Busy::Stop)) => break Ok(()),
                Ok(Ok(Busy::Yield)) => {}
                Ok(Ok(Busy::Rest)) => match actor.wait().await {
                    Wake::Closed => break Ok(()),
                    wake => actor.woken = Some(wake),
                },
            }
        };
        let phase = span.clone();
        tokio::task::spawn_blocking(move || {
            let _in = phase.enter();
            match catch_unwind(AssertUnwindSafe(|| actor.finish(out))) {
                Ok(out) => out,
                Err(panic) => Err(Fatal::Panicked(panic_message(&*panic))),
            }
            // The actor, its engine and its workers are dropped here, off
            // the runtime.
        })
        .await
        .map_err(|e| Fatal::Panicked(format!("the last phase did not finish: {e}")))?
    }

    /// What was applied and is committing still gets its acks (or its
    /// refusal) before the actor ends; then, stopping for a drain or a
    /// hibernation, the session is stored as it stands.
    fn finish(&mut self, out: Result<(), Fatal>) -> Result<(), Fatal> {
        let last = self.finish_commits(true);
        let out = out.and(last);
        let handing_over = matches!(*self.shared.life.borrow(), Life::ShuttingDown | Life::Hibernating);
        if out.is_ok() && handing_over {
            self.hand_over()?;
        }
        out
    }

    /// The server is stopping (a drain), or the session hibernates: it is
    /// stored as it stands, so that whoever recovers it — this server
    /// restarted or waking it, or another replica — goes on from this step in this run rather than
    /// replaying from the last snapshot. A batch still waiting for its
    /// settle run was never stored: it is refused (UNAVAILABLE, to be sent
    /// again wherever the session goes) and taken back first. With an undo
    /// in effect the redo branch needs the states before it, so the
    /// snapshots stay as they are.
    pub(super) fn hand_over(&mut self) -> Result<(), Fatal> {
        if let Some(p) = self.pending.take() {
            let c = Committing {
                reply: p.reply,
                done: p.done,
                before: p.before,
                commit: None,
                result: None,
                snapshot: None,
            };
            self.take_back(c, StoreError::Stopping)?;
        }
        let Some(store) = self.store.clone() else { return Ok(()) };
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

    /// One busy phase, holding `held` (`permits` of `workers`): what woke
    /// it, then slices and queued work until the session rests with nothing
    /// to do, stops, or [`BUSY_BUDGET`] is spent. At rest it gives its
    /// permits back and waits on its thread for [`GRACE`]: what comes
    /// within it (the next stroke of a client, the commit of the last)
    /// goes on, with the permits taken again in turn, without the hop to a
    /// task and back.
    pub(super) fn busy(&mut self, held: &mut Option<Held>, workers: &Workers, permits: usize) -> Result<Busy, Fatal> {
        let mut t0 = Instant::now();
        if let Some(wake) = self.woken.take()
            && !self.on_wake(wake)?
        {
            return Ok(Busy::Stop);
        }
        loop {
            if self.shared.stop.load(Ordering::Acquire) {
                return Ok(Busy::Stop);
            }
            if t0.elapsed() >= BUSY_BUDGET {
                if workers.contended() {
                    return Ok(Busy::Yield);
                }
                // Nobody waits for turns: a new budget, on this thread.
                t0 = Instant::now();
            }
            self.finish_commits(false)?;
            if self.pending.as_ref().is_some_and(|p| self.run.state.at_rest() || self.run.steps >= p.due_at) {
                let p = self.pending.take().expect("checked");
                self.continue_batch(p)?;
                continue;
            }
            while let Ok(c) = self.control.try_recv() {
                if !self.on_control(c)? {
                    return Ok(Busy::Stop);
                }
            }
            if self.can_take() {
                match self.ops.try_recv() {
                    Ok(msg) => {
                        self.on_ops(msg)?;
                        continue;
                    }
                    Err(mpsc::error::TryRecvError::Disconnected) => return Ok(Busy::Stop),
                    Err(mpsc::error::TryRecvError::Empty) => {}
                }
            }
            if self.run.state == RunState::Running {
                self.slice()?;
                continue;
            }
            // At rest: the permits go back while it waits out its grace.
            *held = None;
            let can_take = self.can_take();
            let commit = self.committing.front_mut().and_then(|c| c.commit.as_mut());
            let wait = wait_on(&mut self.ops, &mut self.control, commit, &self.id, can_take);
            // On this thread, which keeps the deadline itself.
            let Some(wake) = park::wait_for(wait, GRACE) else { return Ok(Busy::Rest) };
            if let Wake::Closed = wake {
                return Ok(Busy::Stop);
            }
            // The permits again, in turn, waiting on this thread (the
            // session is busy again: a hop to a task and back would only
            // add to the wait).
            *held = Some(match workers.try_acquire(permits) {
                Some(h) => h,
                None => park::wait(workers.acquire(permits)),
            });
            // A budget from these turns: one that waited for them computes
            // before it queues again.
            t0 = Instant::now();
            if !self.on_wake(wake)? {
                return Ok(Busy::Stop);
            }
        }
    }

    /// Whether the next change may be taken now.
    fn can_take(&self) -> bool {
        self.pending.is_none() && self.committing.len() < MAX_COMMITTING
    }

    /// At rest with nothing to do: waits, as a task, until a command
    /// comes or the oldest commit is done.
    pub(super) async fn wait(&mut self) -> Wake {
        let can_take = self.can_take();
        let commit = self.committing.front_mut().and_then(|c| c.commit.as_mut());
        wait_on(&mut self.ops, &mut self.control, commit, &self.id, can_take).await
    }

    /// Handles what woke it; false means stop.
    fn on_wake(&mut self, wake: Wake) -> Result<bool, Fatal> {
        match wake {
            Wake::Ops(msg) => self.on_ops(msg)?,
            Wake::Control(c) => return self.on_control(c),
            Wake::Committed(r) => {
                if let Some(front) = self.committing.front_mut() {
                    front.commit = None;
                    front.result = Some(r);
                }
            }
            Wake::Closed => return Ok(false),
        }
        Ok(true)
    }

    /// Handles a control message; false means stop.
    pub(super) fn on_control(&mut self, c: Control) -> Result<bool, Fatal> {
        match c {
            Control::Stop => return Ok(false),
            Control::Publish => self.publish(),
            Control::Export { reply } => {
                let _ = reply.send((self.engine.step_index(), self.engine.scene().clone()));
            }
            Control::History { start_seq, limit, key, reply } => {
                let entries = &self.engine.history().entries;
                let first = self.first_retained();
                let from = start_seq.max(first);
                let active = entries.iter().zip(first..).skip_while(|(_, seq)| *seq < from).map(|(e, seq)| {
                    let (command_id, sent_key) = match self.retained(seq) {
                        Ok(r) => (r.command_id, r.key.clone()),
                        Err(_) => (0, None),
                    };
                    HistoryItem { seq, step: e.step, op: e.op.clone(), undone: false, command_id, key: sent_key }
                });
                let undone = self.redo.iter().skip_while(|e| e.seq < from).map(|e| HistoryItem {
                    seq: e.seq,
                    step: e.step,
                    op: e.op.clone(),
                    undone: true,
                    command_id: e.command_id,
                    key: e.key.clone(),
                });
                let page = active.chain(undone).filter(|i| key.is_none() || i.key == key).take(limit).collect();
                let _ = reply.send((first, page));
            }
            Control::ForkState { before_seq, reply } => {
                let _ = reply.send(self.state_before(before_seq));
            }
            Control::WaitRest { max_steps, reply } => {
                if self.run.state == RunState::Capped {
                    // Asked to go on: a new run, capped by the request.
                    self.run =
                        Run { steps: 0, cap: max_steps.clamp(1, self.run_cap), quiet: false, state: RunState::Running };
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

    pub(super) fn resolve(&self, w: Waiter) {
        let stats = density_stats(self.engine.lattice(), self.engine.params().threshold);
        let _ = w.reply.send(RestReport {
            steps: self.run.steps.saturating_sub(w.from),
            state: self.run.state,
            step: self.engine.step_index(),
            stats,
        });
    }

    pub(super) fn on_ops(&mut self, msg: OpsMsg) -> Result<(), Fatal> {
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
    pub(super) fn first_retained(&self) -> u64 {
        self.seq + 1 - self.engine.history().len() as u64
    }

    /// Forgets the runs of operations the history has folded.
    pub(super) fn prune_landed(&mut self) {
        let first = self.first_retained();
        while self.landed.front().is_some_and(|r| r.seq < first) {
            self.landed.pop_front();
        }
    }

    pub(super) fn retained(&self, seq: u64) -> Result<&Retained, Fatal> {
        // In seq order and consecutive: found where it must be, else searched.
        let at = self.landed.front().and_then(|r| seq.checked_sub(r.seq)).map(|k| k as usize);
        match at.and_then(|k| self.landed.get(k)).filter(|r| r.seq == seq) {
            Some(r) => Ok(r),
            None => self.landed.iter().find(|r| r.seq == seq).ok_or(Fatal::NoRun(seq)),
        }
    }

    /// One slice of the current run.
    pub(super) fn slice(&mut self) -> Result<(), Fatal> {
        let mut n = self.steps_per_slice.min(self.run.cap - self.run.steps);
        if let Some(p) = &self.pending {
            n = n.min(p.due_at.saturating_sub(self.run.steps).max(1));
        }
        for w in &self.waiters {
            n = n.min(w.due_at.saturating_sub(self.run.steps).max(1));
        }
        let t0 = Instant::now();
        let out = self.engine.run_slice(n, self.run.quiet).map_err(Fatal::Engine)?;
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

    pub(super) fn update_status(&self) {
        let mut s = self.shared.status.lock();
        s.step = self.engine.step_index();
        s.state = self.run.state;
        s.run_steps = self.run.steps;
        s.total_mass = self.total_mass;
        s.tools = tool_positions(self.engine.scene());
        s.history_len = self.seq;
        s.undo_len = self.engine.history().len() as u64;
        s.redo_len = self.redo.len() as u64;
        drop(s);
        // The engine's states and history, the viewers' frame (a lattice's
        // worth) and the fixed part.
        let frame = self.engine.lattice().heap_bytes();
        self.meter.set(self.engine.heap_bytes() + frame + SESSION_BYTES);
    }
}

/// What wakes an actor at rest: a control message, a change (if it may
/// take one), or its oldest commit's result.
async fn wait_on(
    ops: &mut mpsc::Receiver<OpsMsg>,
    control: &mut mpsc::Receiver<Control>,
    commit: Option<&mut Appended>,
    id: &str,
    can_take: bool,
) -> Wake {
    let committed = async {
        match commit {
            Some(rx) => (&mut *rx).await.unwrap_or_else(|_| Err(StoreError::dropped(id))),
            None => std::future::pending().await,
        }
    };
    tokio::select! {
        c = control.recv() => c.map_or(Wake::Closed, Wake::Control),
        m = ops.recv(), if can_take => m.map_or(Wake::Closed, Wake::Ops),
        r = committed => Wake::Committed(r),
    }
}
