//! The server's workers, as permits: a session's actor holds as many as its
//! engine's threads (at most all of them) for each busy phase, so that no
//! more runs compute at once than the machine has cores for
//! (`--worker-threads`). Tokio's semaphore is fair: a phase waiting for
//! permits is served before any asked later, and every phase is short
//! (`BUSY_BUDGET`), so a long run queues again behind short commands and
//! cannot starve them.

use std::sync::Arc;

use tokio::sync::{OwnedSemaphorePermit, Semaphore};

/// The server's worker permits; clones share them.
#[derive(Clone, Debug)]
pub struct Workers {
    permits: Arc<Semaphore>,
    size: usize,
}

impl Workers {
    /// `size` workers (at least one).
    pub fn new(size: usize) -> Workers {
        let size = size.max(1);
        Workers { permits: Arc::new(Semaphore::new(size)), size }
    }

    pub fn size(&self) -> usize {
        self.size
    }

    /// Permits free now (for the busy and idle gauges).
    pub fn idle(&self) -> usize {
        self.permits.available_permits()
    }

    /// Waits, in turn, for `n` permits (at most `size`).
    pub(super) async fn acquire(&self, n: usize) -> Held {
        let n = n.clamp(1, self.size) as u32;
        let permit = self.permits.clone().acquire_many_owned(n).await.expect("the workers' semaphore is never closed");
        self.gauge();
        Held { permit: Some(permit), workers: self.clone() }
    }

    /// `n` permits now, if they are free and nobody waits for them.
    pub(super) fn try_acquire(&self, n: usize) -> Option<Held> {
        let n = n.clamp(1, self.size) as u32;
        let permit = self.permits.clone().try_acquire_many_owned(n).ok()?;
        self.gauge();
        Some(Held { permit: Some(permit), workers: self.clone() })
    }

    /// `clay_workers_busy` and `clay_workers_idle`.
    fn gauge(&self) {
        let idle = self.idle();
        metrics::gauge!("clay_workers_busy").set(self.size.saturating_sub(idle) as f64);
        metrics::gauge!("clay_workers_idle").set(idle as f64);
    }
}

/// Permits held for one busy phase; the gauges follow their release.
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
