//! The comparison point for the token net: the same layer split and the
//! same per-step regions, but every worker waits at a `std::sync::Barrier`
//! after every step (twice when detecting stability: once to finish the
//! step, once to publish the verdict). Used by benchmarks only.

use std::sync::Barrier;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use clay_core::step::{Activity, step_layers_tracked};
use clay_core::{Automaton, Lattice, Params, Stabilization};

use crate::net::Split;
use crate::shared::SharedLattice;

/// Runs steps from `start` on `threads` scoped threads with a barrier per
/// step: `steps` of them, or until stable if `detect_stability`.
pub fn run_with_barriers(
    lattice: &mut Lattice,
    params: &Params,
    start: u64,
    steps: u64,
    threads: usize,
    detect_stability: bool,
) -> Stabilization {
    let dims = lattice.dims();
    let split = Split::balanced(dims.layers(), threads);
    let p = split.workers();
    // Quiet lines are skipped as in the token engine, so that the two
    // differ only in how the steps are ordered.
    let activity = Activity::new(&dims);
    let shared = SharedLattice::new(lattice, None, &activity);
    let barrier = Barrier::new(p);
    let moved = AtomicBool::new(false);
    let stop = AtomicBool::new(false);
    let result = AtomicU64::new(u64::MAX);
    // Shared: the barrier's leader is a different thread from step to step.
    let quiet_streak = AtomicU64::new(0);
    std::thread::scope(|scope| {
        for w in 0..p {
            let (shared, barrier, split, moved, stop, result) = (&shared, &barrier, &split, &moved, &stop, &result);
            let quiet_streak = &quiet_streak;
            scope.spawn(move || {
                for s in start..start + steps {
                    let region = split.region(w, s % 2 == 1);
                    {
                        // Within one step the regions are disjoint; the
                        // barrier orders the steps.
                        let rows = shared.rows(region.clone());
                        let a = shared.activity();
                        if step_layers_tracked(&dims, params, s, rows.mass, rows.owner, region.start, a).moved {
                            moved.store(true, Ordering::Relaxed);
                        }
                    }
                    if !detect_stability {
                        barrier.wait();
                        continue;
                    }
                    if barrier.wait().is_leader() {
                        let streak = if moved.swap(false, Ordering::AcqRel) {
                            0
                        } else {
                            quiet_streak.load(Ordering::Acquire) + 1
                        };
                        quiet_streak.store(streak, Ordering::Release);
                        if streak >= 2 {
                            result.store(s + 1 - start, Ordering::Release);
                            stop.store(true, Ordering::Release);
                        }
                    }
                    barrier.wait();
                    if stop.load(Ordering::Acquire) {
                        return;
                    }
                }
            });
        }
    });
    match result.load(Ordering::Acquire) {
        u64::MAX => Stabilization { steps, stable: false },
        n => Stabilization { steps: n, stable: true },
    }
}

/// The barrier baseline as an [`Automaton`], for whole experiments.
pub struct BarrierAutomaton {
    pub threads: usize,
}

impl Automaton for BarrierAutomaton {
    fn stabilize(
        &mut self,
        lattice: &mut Lattice,
        p: &Params,
        start: u64,
        max_steps: u64,
    ) -> clay_core::Result<Stabilization> {
        Ok(run_with_barriers(lattice, p, start, max_steps, self.threads, true))
    }
}
