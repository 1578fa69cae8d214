//! The core's contract tests: SPEC.md, checked at the crate boundary.

mod activity;
mod blocks;
mod files;
mod geometry;
mod layout;
mod props;
mod reference;
mod retention;
mod scenarios;
mod spec_copy;
mod tools;

use clay_core::{Dims, Lattice};

/// A lattice from masses listed in linear order, with walls where `walls` is 1.
pub fn lattice(sides: &[usize], mass: &[u32], walls: Option<&[u8]>) -> Lattice {
    Lattice::from_parts(Dims::from_sides(sides).unwrap(), mass.to_vec(), walls.map(|w| w.to_vec())).unwrap()
}
