//! The threads that carry the pools' workers: a [`Crew`] of at most `size`
//! threads, which lends some of them to one chunk of one pool at a time.
//!
//! A pool made alone gets a crew of its own, its threads started at once and
//! kept until the pool drops: the pool of the command line and the
//! benchmarks, as before. A server makes one shared crew, sized to the
//! machine, and gives it to every session's pool ([`PoolConfig::crew`]):
//! then a resting session holds no thread, a chunk borrows its p workers for
//! its length, and threads start when first needed and end after
//! `keep_alive` without work, so a server at rest holds none.
//!
//! Lending never waits. A chunk asks for p threads and gets those idle (up
//! to p): a pool that gets fewer runs the chunk on fewer workers (its split
//! coarsened; the same bits, SPEC §5.3), on its calling thread if it gets
//! fewer than two. Waiting could deadlock: two chunks each holding half of
//! the threads, each waiting for the rest. Who runs first is the server's
//! business (its fair queue of busy phases); the crew only shares out what is
//! free now.
//!
//! The lock guards only who is lent: taken once per lease and once per
//! return (once per chunk, a few milliseconds), never on the token path.
//!
//! [`PoolConfig::crew`]: super::PoolConfig::crew

use std::sync::{Arc, Mutex, MutexGuard, Weak};
use std::thread::JoinHandle;
use std::time::Duration;

use crossbeam_channel::{Receiver, RecvTimeoutError, Sender, unbounded};

use super::worker::{Assignment, run_assignment};
use crate::error::{EngineError, Result};

/// How long a shared crew's thread waits for work before it ends.
pub const KEEP_ALIVE: Duration = Duration::from_secs(10);

/// The most threads a crew runs.
pub const MAX_CREW: usize = 4096;

/// Threads lent to the pools' chunks; clones share them.
#[derive(Clone)]
pub struct Crew(Arc<Inner>);

/// What a crew's threads are doing now.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CrewCounts {
    /// The most threads the crew runs.
    pub size: usize,
    /// Threads started and not yet ended.
    pub threads: usize,
    /// Threads lent to a chunk now.
    pub lent: usize,
}

type Observer = Box<dyn Fn(CrewCounts) + Send + Sync>;

struct Inner {
    size: usize,
    /// `None`: threads start with the crew and stay until it drops.
    keep_alive: Option<Duration>,
    state: Mutex<State>,
    /// Told the counts after each lease and return.
    observer: Option<Observer>,
}

struct State {
    /// Per slot: the job channel of the thread there, if one runs.
    slots: Vec<Option<Sender<Assignment>>>,
    /// Slots whose thread waits for a job (a subset of the running ones).
    idle: Vec<usize>,
    lent: usize,
    handles: Vec<JoinHandle<()>>,
}

impl State {
    fn counts(&self, size: usize) -> CrewCounts {
        CrewCounts { size, threads: self.slots.iter().filter(|s| s.is_some()).count(), lent: self.lent }
    }
}

impl Crew {
    /// A shared crew of at most `size` threads (`1..=`[`MAX_CREW`]),
    /// started as chunks need them and ended after [`KEEP_ALIVE`] without
    /// work. `observer` hears the counts after each
    /// lease and return (a server's gauges).
    pub fn shared(size: usize, observer: Option<Observer>) -> Result<Crew> {
        Crew::make(size, Some(KEEP_ALIVE), observer)
    }

    /// [`Crew::shared`] with another keep-alive (tests).
    pub fn with_keep_alive(size: usize, keep_alive: Duration) -> Result<Crew> {
        Crew::make(size, Some(keep_alive), None)
    }

    /// A pool's own crew: `size` threads started now, kept until it drops.
    pub(super) fn private(size: usize) -> Result<Crew> {
        let crew = Crew::make(size, None, None)?;
        {
            let mut state = crew.state();
            for slot in 0..size {
                crew.start(&mut state, slot)?;
                state.idle.push(slot);
            }
        }
        Ok(crew)
    }

    fn make(size: usize, keep_alive: Option<Duration>, observer: Option<Observer>) -> Result<Crew> {
        if size == 0 || size > MAX_CREW {
            return Err(EngineError::param("worker threads", format!("{size} is outside 1..={MAX_CREW}")));
        }
        let state = State { slots: (0..size).map(|_| None).collect(), idle: Vec::new(), lent: 0, handles: Vec::new() };
        Ok(Crew(Arc::new(Inner { size, keep_alive, state: Mutex::new(state), observer })))
    }

    pub fn size(&self) -> usize {
        self.0.size
    }

    pub fn counts(&self) -> CrewCounts {
        self.state().counts(self.0.size)
    }

    /// Up to `want` threads, those idle now or started for it; none if it
    /// cannot lend two (one is no better than the caller's own). Never
    /// waits.
    pub(super) fn lease(&self, want: usize) -> Lease {
        let mut lent = Vec::with_capacity(want);
        let counts = {
            let mut state = self.state();
            let vacant = state.slots.iter().filter(|s| s.is_none()).count();
            if state.idle.len() + vacant < 2 {
                return Lease { crew: self.clone(), lent };
            }
            while lent.len() < want {
                let slot = match state.idle.pop() {
                    Some(slot) => slot,
                    None => match state.slots.iter().position(Option::is_none) {
                        Some(slot) if self.start(&mut state, slot).is_ok() => slot,
                        _ => break,
                    },
                };
                let jobs = state.slots[slot].clone().expect("an idle or just started slot has its thread");
                lent.push((slot, jobs));
            }
            state.lent += lent.len();
            state.counts(self.0.size)
        };
        self.observe(counts);
        Lease { crew: self.clone(), lent }
    }

    /// Starts slot `slot`'s thread (the caller holds the state).
    fn start(&self, state: &mut State, slot: usize) -> Result<()> {
        let (jobs, rx) = unbounded::<Assignment>();
        let (crew, keep_alive) = (Arc::downgrade(&self.0), self.0.keep_alive);
        let handle = std::thread::Builder::new()
            .name(format!("clay-worker-{slot}"))
            .spawn(move || crew_thread(slot, rx, crew, keep_alive))
            .map_err(|e| EngineError::param("threads", format!("cannot start worker thread: {e}")))?;
        state.slots[slot] = Some(jobs);
        // A shared crew's threads end on their own; only a pool's own are
        // joined, when it drops.
        if keep_alive.is_none() {
            state.handles.push(handle);
        }
        Ok(())
    }

    fn state(&self) -> MutexGuard<'_, State> {
        // A panic never happens with the lock held (nothing in it panics
        // but an allocation failure); a poisoned lock's state is whole.
        self.0.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    fn observe(&self, counts: CrewCounts) {
        if let Some(observer) = &self.0.observer {
            observer(counts);
        }
    }
}

impl Drop for Inner {
    fn drop(&mut self) {
        let state = self.state.get_mut().unwrap_or_else(|e| e.into_inner());
        // Closing the job channels ends the threads' loops.
        state.slots.iter_mut().for_each(|s| *s = None);
        let me = std::thread::current().id();
        for handle in state.handles.drain(..) {
            if handle.thread().id() != me {
                let _ = handle.join();
            }
        }
    }
}

impl std::fmt::Debug for Crew {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_tuple("Crew").field(&self.counts()).finish()
    }
}

/// Threads lent to one chunk, given back when it drops.
pub(super) struct Lease {
    crew: Crew,
    lent: Vec<(usize, Sender<Assignment>)>,
}

impl Lease {
    pub(super) fn len(&self) -> usize {
        self.lent.len()
    }

    /// Hands the `w`-th lent thread its assignment; gives it back if that
    /// thread is gone (then it is not lent again).
    pub(super) fn send(&self, w: usize, job: Assignment) -> std::result::Result<(), Assignment> {
        let (slot, jobs) = &self.lent[w];
        jobs.send(job).map_err(|e| {
            let mut state = self.crew.state();
            if state.slots[*slot].as_ref().is_some_and(|s| s.same_channel(jobs)) {
                state.slots[*slot] = None;
            }
            e.into_inner()
        })
    }
}

impl Drop for Lease {
    fn drop(&mut self) {
        let counts = {
            let mut state = self.crew.state();
            state.lent -= self.lent.len();
            for (slot, jobs) in self.lent.drain(..) {
                // Idle again, unless its thread is gone (and the slot
                // perhaps started anew since, for another lease).
                if state.slots[slot].as_ref().is_some_and(|s| s.same_channel(&jobs)) {
                    state.idle.push(slot);
                }
            }
            state.counts(self.crew.0.size)
        };
        self.crew.observe(counts);
    }
}

/// A crew thread: runs the assignments it gets until its channel closes or,
/// in a shared crew, it has waited `keep_alive` for one while idle.
fn crew_thread(slot: usize, jobs: Receiver<Assignment>, crew: Weak<Inner>, keep_alive: Option<Duration>) {
    let mut thread = super::worker::ThreadState::new(slot);
    loop {
        let job = match keep_alive {
            None => jobs.recv().map_err(|_| RecvTimeoutError::Disconnected),
            Some(wait) => jobs.recv_timeout(wait),
        };
        match job {
            Ok(job) => run_assignment(job, &mut thread),
            Err(RecvTimeoutError::Disconnected) => return,
            Err(RecvTimeoutError::Timeout) => {
                let Some(crew) = crew.upgrade().map(Crew) else { return };
                let mut state = crew.state();
                // Only an idle thread ends: one just lent has a job coming
                // (the lease took it under this lock).
                if let Some(i) = state.idle.iter().position(|&s| s == slot) {
                    state.idle.swap_remove(i);
                    state.slots[slot] = None;
                    let counts = state.counts(crew.size());
                    drop(state);
                    crew.observe(counts);
                    return;
                }
            }
        }
    }
}
