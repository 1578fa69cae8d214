//! The server's workers: the engine's threads, one [`Crew`] shared by every
//! session (`--worker-threads`), and the turns that say which sessions
//! compute now (`--busy-sessions`).
//!
//! A session's actor holds as many turns as its engine's threads (at most
//! all of them) for each busy phase. Tokio's semaphore is fair: a phase
//! waiting for turns is served before any asked later, and a phase gives its
//! turns up after `BUSY_BUDGET` whenever another waits ([`Workers::contended`]),
//! so a long run queues again behind short commands and cannot starve them
//! (nor hops through the runtime for nothing when none waits). Within a phase, each chunk of a run borrows its
//! p workers from the crew, which lends what it has free (fewer: the chunk
//! runs on fewer workers, with the same bits).

use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use clay_engine::pool::MAX_CREW;
use clay_engine::{Crew, CrewCounts};
use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// The server's crew and turns; clones share them.
#[derive(Clone, Debug)]
pub struct Workers {
    turns: Arc<Semaphore>,
    /// Phases waiting for turns now.
    waiting: Arc<AtomicUsize>,
    size: usize,
    crew: Crew,
}

impl Workers {
    /// A crew of `threads` (within `1..=MAX_CREW`) and `turns` busy
    /// sessions at once (at least one).
    pub fn new(threads: usize, turns: usize) -> Workers {
        let size = turns.max(1);
        let crew = Crew::shared(threads.clamp(1, MAX_CREW), Some(Box::new(crew_gauges)))
            .expect("a crew's size within 1..=MAX_CREW is accepted");
        crew_gauges(crew.counts());
        Workers { turns: Arc::new(Semaphore::new(size)), waiting: Arc::new(AtomicUsize::new(0)), size, crew }
    }

    /// The most turns a phase takes.
    pub fn size(&self) -> usize {
        self.size
    }

    /// The engine's threads, for the sessions' pools.
    pub fn crew(&self) -> &Crew {
        &self.crew
    }

    /// Turns free now.
    pub fn idle(&self) -> usize {
        self.turns.available_permits()
    }

    /// Waits, in turn, for `n` turns (at most `size`).
    pub(super) async fn acquire(&self, n: usize) -> Held {
        if let Some(held) = self.try_acquire(n) {
            return held;
        }
        let n = n.clamp(1, self.size) as u32;
        // Counted while it waits, however the wait ends (a dropped future
        // too).
        let waiting = Waiting::new(&self.waiting);
        let permit = self.turns.clone().acquire_many_owned(n).await.expect("the turns' semaphore is never closed");
        drop(waiting);
        self.gauge();
        Held { permit: Some(permit), workers: self.clone() }
    }

    /// `n` turns now, if they are free and nobody waits for them.
    pub(super) fn try_acquire(&self, n: usize) -> Option<Held> {
        let n = n.clamp(1, self.size) as u32;
        let permit = self.turns.clone().try_acquire_many_owned(n).ok()?;
        self.gauge();
        Some(Held { permit: Some(permit), workers: self.clone() })
    }

    /// Whether a phase waits for turns now: a busy phase past its budget
    /// gives its turns up only then (with nobody waiting, queueing again
    /// would only cost a hop through the runtime).
    pub(super) fn contended(&self) -> bool {
        self.waiting.load(Ordering::Acquire) > 0
    }

    /// `clay_busy_sessions`: the turns taken.
    fn gauge(&self) {
        metrics::gauge!("clay_busy_sessions").set(self.size.saturating_sub(self.idle()) as f64);
    }
}

/// `clay_workers_busy` (lent to a chunk), `clay_workers_idle` (the rest
/// of `--worker-threads`) and `clay_worker_threads` (running now).
fn crew_gauges(c: CrewCounts) {
    metrics::gauge!("clay_workers_busy").set(c.lent as f64);
    metrics::gauge!("clay_workers_idle").set(c.size.saturating_sub(c.lent) as f64);
    metrics::gauge!("clay_worker_threads").set(c.threads as f64);
}

/// One phase counted as waiting for turns, until dropped.
struct Waiting<'a>(&'a AtomicUsize);

impl<'a> Waiting<'a> {
    fn new(count: &'a AtomicUsize) -> Waiting<'a> {
        count.fetch_add(1, Ordering::AcqRel);
        Waiting(count)
    }
}

impl Drop for Waiting<'_> {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::AcqRel);
    }
}

/// Turns held for one busy phase; the gauge follows their release.
pub(super) struct Held {
    permit: Option<OwnedSemaphorePermit>,
    workers: Workers,
}

impl Drop for Held {
    fn drop(&mut self) {
        drop(self.permit.take());
        self.workers.gauge();
    }
}
