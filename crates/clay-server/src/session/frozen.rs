//! The cells of a published state, shared between publications band by
//! band (copy on write): a publication copies only the bands of layers that
//! changed since the one before, and says, per band, which publication
//! last changed it — so a viewer refreshes only those rows of its grid.
//! What a settled session with one small active spot costs its viewers is
//! then proportional to the spot, not to the lattice.

use std::ops::Range;
use std::sync::Arc;

use clay_core::{Dims, Lattice};

/// Layers per band.
pub const BAND_LAYERS: usize = 8;

/// A frozen copy of a lattice's masses and owners.
#[derive(Clone, Debug)]
pub struct Frozen {
    dims: Dims,
    band_cells: usize,
    mass: Vec<Arc<[u32]>>,
    owner: Vec<Arc<[u8]>>,
    /// Per band, the publication that last changed it.
    changed_at: Vec<u64>,
}

impl Frozen {
    /// Every band copied from `lattice`, all changed at publication `seq`.
    pub fn capture(lattice: &Lattice, seq: u64) -> Frozen {
        let dims = lattice.dims();
        let band_cells = BAND_LAYERS * dims.layer_len();
        let bands = dims.layers().div_ceil(BAND_LAYERS);
        let cut = |b: usize| b * band_cells..((b + 1) * band_cells).min(dims.len());
        Frozen {
            dims,
            band_cells,
            mass: (0..bands).map(|b| Arc::from(&lattice.mass()[cut(b)])).collect(),
            owner: (0..bands).map(|b| Arc::from(&lattice.owner()[cut(b)])).collect(),
            changed_at: vec![seq; bands],
        }
    }

    /// The next publication (`seq`): this one with the bands that hold the
    /// layers `changed` copied again from `lattice`, the others shared. A
    /// lattice of other dimensions is captured whole.
    pub fn update(&self, lattice: &Lattice, changed: &[Range<usize>], seq: u64) -> Frozen {
        if lattice.dims() != self.dims {
            return Frozen::capture(lattice, seq);
        }
        let mut next = self.clone();
        let mut last = usize::MAX;
        for rows in changed.iter().filter(|r| !r.is_empty()) {
            let end = rows.end.min(self.dims.layers());
            for b in rows.start / BAND_LAYERS..end.div_ceil(BAND_LAYERS) {
                if b == last {
                    continue;
                }
                last = b;
                let cells = b * self.band_cells..((b + 1) * self.band_cells).min(self.dims.len());
                let (mass, owner) = (&lattice.mass()[cells.clone()], &lattice.owner()[cells]);
                // A band marked changed whose cells did not is kept shared.
                if *next.mass[b] != *mass || *next.owner[b] != *owner {
                    next.mass[b] = Arc::from(mass);
                    next.owner[b] = Arc::from(owner);
                    next.changed_at[b] = seq;
                }
            }
        }
        next
    }

    pub fn dims(&self) -> Dims {
        self.dims
    }

    pub fn mass_at(&self, i: usize) -> u32 {
        self.mass[i / self.band_cells][i % self.band_cells]
    }

    pub fn owner_at(&self, i: usize) -> u8 {
        self.owner[i / self.band_cells][i % self.band_cells]
    }

    /// The publication that last changed layer `layer`.
    pub fn layer_changed_at(&self, layer: usize) -> u64 {
        self.changed_at[layer / BAND_LAYERS]
    }

    /// Whether band `b` is the same allocation in both (shared, unchanged).
    pub fn shares_band(&self, other: &Frozen, b: usize) -> bool {
        Arc::ptr_eq(&self.mass[b], &other.mass[b]) && Arc::ptr_eq(&self.owner[b], &other.owner[b])
    }

    pub fn bands(&self) -> usize {
        self.mass.len()
    }

    /// The cells as a lattice again (tests, exports of a publication).
    pub fn total_mass(&self) -> u64 {
        self.mass.iter().flat_map(|b| b.iter()).map(|&m| m as u64).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lattice(n: usize, seed: u64) -> Lattice {
        let dims = Dims::new2(n, n + 3).unwrap();
        let mut z = seed;
        let mass = (0..dims.len())
            .map(|_| {
                z = clay_core::rule::splitmix64(z);
                (z % 300) as u32
            })
            .collect();
        Lattice::from_parts(dims, mass, None).unwrap()
    }

    #[test]
    fn an_update_copies_only_changed_bands_and_reads_back_the_lattice() {
        let a = lattice(37, 1);
        let f = Frozen::capture(&a, 1);
        let mut b = a.clone();
        // One cell in layer 20 (band 2) changes.
        let i = 20 * 37 + 5;
        b.parts_mut().0[i] += 1;
        let g = f.update(&b, &[16..24, 0..8], 2);
        for k in 0..b.dims().len() {
            assert_eq!(g.mass_at(k), b.mass()[k]);
            assert_eq!(g.owner_at(k), b.owner()[k]);
        }
        assert!(!g.shares_band(&f, 2), "the changed band is copied");
        assert_eq!(g.layer_changed_at(20), 2);
        for band in (0..g.bands()).filter(|&band| band != 2) {
            assert!(g.shares_band(&f, band), "band {band} is shared");
            assert_eq!(g.changed_at[band], 1, "band 0 was marked but did not change");
        }
        assert_eq!(g.total_mass(), b.total_mass() as u64);
    }

    #[test]
    fn a_change_outside_the_marked_rows_would_be_missed_so_marks_must_cover_changes() {
        // The contract: `changed` covers every layer that changed. A band
        // not listed is shared even if the lattice differs there.
        let a = lattice(16, 2);
        let f = Frozen::capture(&a, 1);
        let mut b = a.clone();
        b.parts_mut().0[0] += 7;
        let g = f.update(&b, &[], 2);
        assert_eq!(g.mass_at(0), a.mass()[0]);
        let first_layer = 0..1;
        let g = f.update(&b, std::slice::from_ref(&first_layer), 2);
        assert_eq!(g.mass_at(0), b.mass()[0]);
    }
}
