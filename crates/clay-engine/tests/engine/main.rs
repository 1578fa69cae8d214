//! The engine's contract: the same bits as the sequential core for any
//! thread count and split, a protocol that is safe in every interleaving,
//! failures that surface as errors.

mod activity;
mod busy;
mod equivalence;
mod faults;
mod model;
mod slices;
mod soak;

use clay_core::rule::splitmix64;
use clay_core::{Dims, Lattice};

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
