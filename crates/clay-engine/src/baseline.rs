//! The comparison point for the token net: the same layer split, the same
//! per-step regions, but every worker waits at a `std::sync::Barrier` after
//! every step. Used by benchmarks only.

use std::sync::Barrier;

use clay_core::step::step_layers;
use clay_core::{Lattice, Params};

use crate::net::Split;
use crate::shared::SharedLattice;

/// Runs steps `start .. start + steps` on `threads` scoped threads with a
/// barrier per step.
pub fn run_with_barriers(lattice: &mut Lattice, params: &Params, start: u64, steps: u64, threads: usize) {
    let dims = lattice.dims();
    let split = Split::balanced(dims.layers(), threads);
    let p = split.workers();
    let shared = SharedLattice::new(lattice, None);
    let barrier = Barrier::new(p);
    std::thread::scope(|scope| {
        for w in 0..p {
            let (shared, barrier, split) = (&shared, &barrier, &split);
            scope.spawn(move || {
                for s in start..start + steps {
                    let region = split.region(w, s % 2 == 1);
                    {
                        // Within one step the regions are disjoint; the
                        // barrier orders the steps.
                        let rows = shared.rows(region.clone());
                        step_layers(&dims, params, s, rows.mass, rows.owner, region.start);
                    }
                    barrier.wait();
                }
            });
        }
    });
}
