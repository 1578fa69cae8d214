//! The wall clock that session lifetimes are measured by (idle
//! hibernation, expiry, `last_used`): the system's, or, in tests, one that
//! moves only when told, so that a 30-day expiry is tested without waiting
//! 30 days. Moving a manual clock wakes whoever waits for it to change (the
//! server's lifecycle sweep), so that the effect follows at once.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use tokio::sync::Notify;

/// Milliseconds since the Unix epoch, from the system or a test.
#[derive(Clone, Debug, Default)]
pub struct Clock(Option<Arc<Manual>>);

/// A clock that moves only when told (`Clock::manual`).
#[derive(Debug)]
pub struct Manual {
    now_ms: AtomicU64,
    moved: Notify,
}

impl Clock {
    /// The system clock.
    pub fn system() -> Clock {
        Clock(None)
    }

    /// A clock standing at `start_ms`, and the handle that moves it.
    pub fn manual(start_ms: u64) -> (Clock, Arc<Manual>) {
        let m = Arc::new(Manual { now_ms: AtomicU64::new(start_ms), moved: Notify::new() });
        (Clock(Some(m.clone())), m)
    }

    pub fn now_ms(&self) -> u64 {
        match &self.0 {
            Some(m) => m.now_ms.load(Ordering::Acquire),
            None => system_ms(),
        }
    }

    /// Resolves after `every` of real time, or sooner when a manual clock
    /// is moved.
    pub async fn tick(&self, every: Duration) {
        match &self.0 {
            Some(m) => {
                tokio::select! {
                    _ = m.moved.notified() => {}
                    _ = tokio::time::sleep(every) => {}
                }
            }
            None => tokio::time::sleep(every).await,
        }
    }
}

impl Manual {
    /// Moves the clock on by `by` and wakes the sweep.
    pub fn advance(&self, by: Duration) {
        self.now_ms.fetch_add(by.as_millis() as u64, Ordering::AcqRel);
        self.moved.notify_one();
    }

    /// Wakes the sweep without moving the clock (a test that changed
    /// something else the sweep looks at).
    pub fn nudge(&self) {
        self.moved.notify_one();
    }
}

fn system_ms() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_millis() as u64).unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[tokio::test]
    async fn a_manual_clock_moves_when_told_and_wakes_its_waiter() {
        let (clock, hand) = Clock::manual(1_000);
        assert_eq!(clock.now_ms(), 1_000);
        let waiter = {
            let clock = clock.clone();
            tokio::spawn(async move { clock.tick(Duration::from_secs(3600)).await })
        };
        // One waiter (the sweep): a move while it is busy elsewhere is
        // kept for its next wait.
        hand.advance(Duration::from_secs(1));
        tokio::time::timeout(Duration::from_secs(5), waiter).await.expect("woken, not after an hour").unwrap();
        assert!(clock.now_ms() >= 2_000);
        assert!(Clock::system().now_ms() > 1_700_000_000_000, "the system clock reads the real time");
    }
}
