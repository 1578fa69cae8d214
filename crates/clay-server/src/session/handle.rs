//! [`Session`]: the handle the service keeps per session. Every call goes
//! to the actor through one of two bounded queues (changes in order;
//! reads and control between slices) and waits for its reply; status and
//! publications are read without asking.

use std::any::Any;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, OnceLock};

use clay_core::{Params, Scene};
use parking_lot::Mutex;
use tokio::sync::{mpsc, oneshot, watch};

use super::values::{HistoryPage, Life, OpRequest, OpResult, Published, RestReport, Status};
use crate::auth::Tokens;
use crate::error::ServiceError;

pub(super) enum Control {
    Export {
        reply: oneshot::Sender<(u64, Scene)>,
    },
    /// `key`: only the operations with this idempotency key.
    History {
        start_seq: u64,
        limit: usize,
        key: Option<String>,
        reply: oneshot::Sender<HistoryPage>,
    },
    ForkState {
        before_seq: u64,
        reply: oneshot::Sender<Result<(Scene, u64), ServiceError>>,
    },
    Publish,
    WaitRest {
        max_steps: u64,
        reply: oneshot::Sender<RestReport>,
    },
    Stop,
}

/// A batch queued with [`Session::submit`].
pub struct Submitted(pub(super) oneshot::Receiver<Result<Vec<OpResult>, ServiceError>>);

/// What changes a session, in the order it arrives.
pub(super) enum OpsMsg {
    Batch { batch: Vec<OpRequest>, reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>> },
    Undo { count: u64, reply: oneshot::Sender<Result<Status, ServiceError>> },
    Redo { count: u64, reply: oneshot::Sender<Result<Status, ServiceError>> },
}

/// What the handlers and the actor share.
pub(super) struct Shared {
    pub(super) status: Mutex<Status>,
    pub(super) life: watch::Sender<Life>,
    pub(super) stop: AtomicBool,
    /// Batches acknowledged so far.
    pub(super) acked: AtomicU64,
    pub(super) viewers: AtomicU64,
}

impl Shared {
    pub(super) fn new(status: Status, life: Life, stopped: bool) -> Shared {
        Shared {
            status: Mutex::new(status),
            life: watch::Sender::new(life),
            stop: AtomicBool::new(stopped),
            acked: AtomicU64::new(0),
            viewers: AtomicU64::new(0),
        }
    }

    /// Ends a living session's life with `why` (a session already ended
    /// keeps its first reason).
    pub(super) fn end(&self, why: Life) {
        self.life.send_if_modified(|l| {
            let alive = *l == Life::Alive;
            if alive {
                *l = why;
            }
            alive
        });
    }
}

/// The handle the service keeps per session.
pub struct Session {
    pub id: String,
    pub tokens: Tokens,
    /// Who created it: whose quotas it counts against.
    pub creator: crate::quota::Creator,
    pub params: Params,
    pub threads: usize,
    pub sides: Vec<u32>,
    pub cells: usize,
    pub run_cap: u64,
    pub(super) ops: mpsc::Sender<OpsMsg>,
    pub(super) control: mpsc::Sender<Control>,
    pub(super) frames: watch::Receiver<Arc<Published>>,
    pub(super) shared: Arc<Shared>,
    /// Becomes true when the actor has ended and its engine's workers with
    /// it.
    pub(super) ended: watch::Receiver<bool>,
    /// The same, for a blocking wait ([`Session::join`]).
    pub(super) done: Arc<Latch>,
    /// When a call last named it (Unix ms, the lifecycle clock's).
    pub(super) last_used: AtomicU64,
    /// What an upper layer keeps per session for as long as it lives (the
    /// service: frames encoded for one viewer, reused by the others of its
    /// view). Opaque here: the session knows nothing of frames.
    pub(super) attachment: OnceLock<Arc<dyn Any + Send + Sync>>,
}

impl Session {
    /// The error a call gets from a session that no longer lives.
    pub fn check_alive(&self) -> Result<(), ServiceError> {
        match &*self.shared.life.borrow() {
            Life::Alive => Ok(()),
            Life::Deleted => Err(ServiceError::Deleted(self.id.clone())),
            Life::ShuttingDown | Life::Hibernating => Err(ServiceError::Unavailable),
            Life::LeaseLost { holder } => Err(ServiceError::LeaseLost { id: self.id.clone(), holder: holder.clone() }),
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

    /// A page of the history from `start_seq`; with `key`, of the
    /// operations with that idempotency key only.
    pub async fn history(
        &self,
        start_seq: u64,
        limit: usize,
        key: Option<String>,
    ) -> Result<HistoryPage, ServiceError> {
        self.ask(|reply| Control::History { start_seq, limit, key, reply }).await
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
        self.shared.end(why);
        self.shared.stop.store(true, Ordering::Release);
        let _ = self.control.try_send(Control::Stop);
    }

    /// Waits until the actor thread and its workers have ended.
    pub async fn ended(&self) {
        let mut ended = self.ended.clone();
        let _ = ended.wait_for(|e| *e).await;
    }

    /// Waits until the actor and its engine's workers have ended (after
    /// `end`); blocking, off the runtime's workers (the actor's last phase
    /// runs on the blocking pool).
    pub fn join(&self) {
        self.done.wait();
    }

    /// A call names the session at `now_ms`.
    pub fn touch(&self, now_ms: u64) {
        self.last_used.fetch_max(now_ms, Ordering::AcqRel);
    }

    /// When a call last named it (Unix ms).
    pub fn last_used(&self) -> u64 {
        self.last_used.load(Ordering::Acquire)
    }

    /// At rest, alive and unwatched: nothing it does would be missed if it
    /// left memory (whether a call holds it is the registry's to see).
    pub fn resting_unwatched(&self) -> bool {
        *self.shared.life.borrow() == Life::Alive
            && self.shared.viewers.load(Ordering::Acquire) == 0
            && self.shared.status.lock().state.at_rest()
    }

    /// The upper layer's value kept with this session, made on first use.
    /// One type per session: asking for another is a bug, and panics.
    pub fn attachment<T: Default + Send + Sync + 'static>(&self) -> Arc<T> {
        let any = self.attachment.get_or_init(|| Arc::new(T::default())).clone();
        any.downcast::<T>().unwrap_or_else(|_| panic!("a session keeps one type of attachment"))
    }
}

/// A one-way flag a blocking caller can wait for.
#[derive(Default)]
pub(super) struct Latch {
    set: parking_lot::Mutex<bool>,
    changed: parking_lot::Condvar,
}

impl Latch {
    pub(super) fn set(&self) {
        *self.set.lock() = true;
        self.changed.notify_all();
    }

    pub(super) fn wait(&self) {
        let mut set = self.set.lock();
        while !*set {
            self.changed.wait(&mut set);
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
