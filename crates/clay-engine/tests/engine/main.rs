//! The engine's contract: the same bits as the sequential core for any
//! thread count and split, a protocol that is safe in every interleaving,
//! failures that surface as errors.

mod activity;
mod busy;
mod crew;
mod equivalence;
mod faults;
mod model;
mod slices;
mod soak;

use clay_core::rule::{AlphaQ16, Params, Rule, splitmix64};
use clay_core::{Dims, Lattice};
use clay_engine::PoolConfig;
use clay_engine::net::Split;
use proptest::prelude::*;

/// A pool of `threads` workers that runs every step on the split it is
/// given, so that a test of the bits covers that split: without the
/// busy-cores policy, which starts a pool shrunk on a machine busy with
/// other tests and runs short steps on one worker.
pub fn fixed(threads: usize) -> PoolConfig {
    PoolConfig { adapt: false, ..PoolConfig::new(threads) }
}

/// Runs `f` on a thread and fails the test if it takes longer than `limit`.
pub fn within<T: Send + 'static>(limit: std::time::Duration, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(limit).expect("hung: no result within the time limit")
}

/// A deterministic random lattice: masses around `t`, some walls.
pub fn random_lattice(dims: Dims, t: u32, seed: u64, walls: bool) -> Lattice {
    let mut z = seed;
    let mut wall = vec![0u8; dims.len()];
    let mass = (0..dims.len())
        .map(|i| {
            z = splitmix64(z);
            if walls && z.is_multiple_of(13) {
                wall[i] = 1;
                0
            } else {
                ((z >> 8) % (2 * t as u64 + 2)) as u32
            }
        })
        .collect();
    Lattice::from_parts(dims, mass, Some(wall)).unwrap()
}

/// Any rule, threshold, α and seed.
pub fn arb_params() -> impl Strategy<Value = Params> {
    (0u32..4, 0u32..=150, 1u32..=65535, any::<u64>()).prop_map(|(r, t, a, seed)| {
        Params::new(Rule::from_number(r).unwrap(), t).with_alpha(AlphaQ16::new(a).unwrap()).with_seed(seed)
    })
}

/// A random valid split of `layers` rows into at most `max` layers: random
/// even cuts, at least two rows apart.
pub fn split_from(layers: usize, cuts: &[prop::sample::Index], max: usize) -> Split {
    let mut bounds: Vec<usize> =
        cuts.iter().map(|c| 2 * c.index(layers / 2 + 1)).filter(|&b| b >= 2 && b + 2 <= layers).collect();
    bounds.sort();
    bounds.dedup();
    bounds.truncate(max - 1);
    bounds.insert(0, 0);
    bounds.push(layers);
    Split::from_bounds(layers, bounds).unwrap()
}
