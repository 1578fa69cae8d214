//! Stability without a barrier: every worker reports each step it finishes
//! (and whether its region moved) into a ring of per-step slots. The worker
//! whose report completes a step checks it and the step before; two quiet
//! steps in a row (SPEC §3) set the run's stop point. Reports are lock-free
//! (one compare-and-swap each).

use std::sync::atomic::{AtomicU64, Ordering};

use crossbeam_channel::Sender;

use crate::net::MAX_SWEEP_STEPS;

/// The most workers a run may use.
pub const MAX_WORKERS: usize = 256;

/// Slots in the ring of a run on `workers` workers: more than the largest
/// spread between the slowest and the fastest worker, plus one (a report
/// reads the slot of the step before). Neighbours differ by at most
/// `MAX_SWEEP_STEPS + 2` steps: a worker that reports step `t` has taken
/// the token for `t` (or `t − 1`) from each neighbour, which gave it in
/// a sweep that began after that neighbour had reported every step before
/// it, and a sweep holds at most `MAX_SWEEP_STEPS` steps.
fn ring_len(workers: usize) -> usize {
    let spread = (MAX_SWEEP_STEPS as usize + 2) * workers.saturating_sub(1);
    (spread + 2).next_power_of_two()
}

/// A run has fewer steps than this: a slot keeps the step relative to the
/// run's start in its upper 32 bits.
pub(crate) const MAX_RUN_STEPS: u64 = 1 << 31;

/// Per step: `(relative step << 32) | (reports << 1) | moved`.
pub(crate) struct StepLedger {
    start: u64,
    workers: u64,
    /// `ring_len(workers)` slots.
    slots: Vec<AtomicU64>,
    /// The first step not to run: lowered when stability is seen.
    stop_at: AtomicU64,
    stable_at: AtomicU64,
    /// The step before `start` ran quiet in the same run to stability (a
    /// run sliced in time): then a quiet `start` already completes §3.
    quiet_before: bool,
    /// Wakes every worker when the stop point moves, so that one waiting
    /// for a token that will never come gives up at once.
    wake: Vec<Sender<()>>,
}

fn pack(rel: u64, reports: u64, moved: bool) -> u64 {
    rel << 32 | reports << 1 | moved as u64
}

/// [`pack`]'s fields back: (relative step, reports, moved).
fn unpack(slot: u64) -> (u64, u64, bool) {
    (slot >> 32, (slot >> 1) & 0x7FFF_FFFF, slot & 1 == 1)
}

impl StepLedger {
    #[cfg(test)]
    pub(crate) fn new(start: u64, end: u64, workers: usize, wake: Vec<Sender<()>>) -> StepLedger {
        StepLedger::continuing(start, end, workers, wake, false)
    }

    /// A ledger for a run that goes on from an earlier slice of the same run
    /// to stability, whose last step was quiet if `quiet_before`.
    pub(crate) fn continuing(
        start: u64,
        end: u64,
        workers: usize,
        wake: Vec<Sender<()>>,
        quiet_before: bool,
    ) -> StepLedger {
        debug_assert!(workers <= MAX_WORKERS);
        StepLedger {
            start,
            quiet_before,
            workers: workers as u64,
            slots: (0..ring_len(workers)).map(|_| AtomicU64::new(u64::MAX)).collect(),
            stop_at: AtomicU64::new(end),
            stable_at: AtomicU64::new(u64::MAX),
            wake,
        }
    }

    pub(crate) fn stop_at(&self) -> u64 {
        self.stop_at.load(Ordering::Acquire)
    }

    /// The first step at which the lattice was seen stable, if any.
    pub(crate) fn stable_at(&self) -> Option<u64> {
        let s = self.stable_at.load(Ordering::Acquire);
        (s != u64::MAX).then_some(s)
    }

    /// Records that one worker finished step `s`, moving or not.
    pub(crate) fn report(&self, s: u64, moved: bool) {
        let rel = s - self.start;
        debug_assert!(rel < MAX_RUN_STEPS, "runs are limited to 2^31 steps");
        let slot = &self.slots[rel as usize % self.slots.len()];
        let mut cur = slot.load(Ordering::Acquire);
        let done = loop {
            let (srel, reports, was_moved) = unpack(cur);
            let new = if cur != u64::MAX && srel == rel {
                pack(rel, reports + 1, was_moved | moved)
            } else {
                pack(rel, 1, moved)
            };
            match slot.compare_exchange_weak(cur, new, Ordering::AcqRel, Ordering::Acquire) {
                Ok(_) => break new,
                Err(actual) => cur = actual,
            }
        };
        let before_quiet = if rel == 0 { self.quiet_before } else { self.quiet(rel - 1) };
        let (_, reports, any_moved) = unpack(done);
        if reports == self.workers && !any_moved && before_quiet {
            self.stable_at.fetch_min(s, Ordering::AcqRel);
            self.stop_at.fetch_min(s + 1, Ordering::AcqRel);
            self.wake_all();
        }
    }

    /// Stops the run at once (a worker failed): waiting workers give up.
    pub(crate) fn abort(&self) {
        self.stop_at.store(0, Ordering::Release);
        self.wake_all();
    }

    fn wake_all(&self) {
        for w in &self.wake {
            // A full channel already holds a wake-up: nothing lost.
            let _ = w.try_send(());
        }
    }

    /// Whether every worker reported step `s` of this run and none moved.
    pub(crate) fn step_was_quiet(&self, s: u64) -> bool {
        s >= self.start && self.quiet(s - self.start)
    }

    /// Whether every worker reported relative step `rel` and none moved.
    fn quiet(&self, rel: u64) -> bool {
        let v = self.slots[rel as usize % self.slots.len()].load(Ordering::Acquire);
        let (vrel, reports, moved) = unpack(v);
        v != u64::MAX && vrel == rel && reports == self.workers && !moved
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_quiet_steps_stop_the_run() {
        let l = StepLedger::new(10, 100, 2, Vec::new());
        l.report(10, false);
        l.report(10, false);
        assert_eq!(l.stable_at(), None, "one quiet step is not enough");
        l.report(11, true);
        l.report(11, false);
        l.report(12, false);
        assert_eq!(l.stable_at(), None, "step 12 has one report of two");
        l.report(12, false);
        l.report(13, false);
        l.report(13, false);
        assert_eq!(l.stable_at(), Some(13));
        assert_eq!(l.stop_at(), 14);
    }

    #[test]
    fn the_earliest_stable_step_wins_whatever_the_report_order() {
        let l = StepLedger::new(0, 100, 2, Vec::new());
        // Worker 1 runs ahead; worker 0 completes steps 1 and 2 later.
        for s in 0..4 {
            l.report(s, false);
        }
        for s in 0..4 {
            l.report(s, false);
        }
        assert_eq!(l.stable_at(), Some(1));
    }

    #[test]
    fn a_quiet_step_before_the_slice_counts() {
        let l = StepLedger::continuing(7, 100, 1, Vec::new(), true);
        l.report(7, false);
        assert_eq!(l.stable_at(), Some(7), "step 6 (last slice) and 7 are two quiet steps");
        let l = StepLedger::continuing(7, 100, 1, Vec::new(), false);
        l.report(7, false);
        assert_eq!(l.stable_at(), None);
        assert!(l.step_was_quiet(7));
        l.report(8, true);
        assert!(!l.step_was_quiet(8));
    }
}
