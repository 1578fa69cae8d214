//! Which parts of the lattice changed since a given step, in horizontal
//! bands of rows: what a viewer needs for delta frames.

use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};

/// Rows per band; even, so that band cuts are block boundaries of even
/// steps and band cuts plus one are block boundaries of odd steps.
pub const BAND_ROWS: usize = 8;

/// Per band, one more than the last step (or operation boundary) at which
/// something in it changed; 0 = never since the log began.
#[derive(Debug)]
pub struct ChangeLog {
    bands: Vec<AtomicU64>,
    layers: usize,
}

impl ChangeLog {
    pub fn new(layers: usize) -> ChangeLog {
        ChangeLog { bands: (0..layers.div_ceil(BAND_ROWS)).map(|_| AtomicU64::new(0)).collect(), layers }
    }

    /// Marks rows as changed by step `s`.
    pub fn mark(&self, rows: Range<usize>, s: u64) {
        if rows.is_empty() {
            return;
        }
        for b in rows.start / BAND_ROWS..=(rows.end - 1) / BAND_ROWS {
            self.bands[b].fetch_max(s + 1, Ordering::AcqRel);
        }
    }

    /// Bands changed by step `since` or later (operations applied before a
    /// step count as that step), as row ranges.
    pub fn changed_since(&self, since: u64) -> Vec<Range<usize>> {
        self.bands
            .iter()
            .enumerate()
            .filter(|(_, b)| b.load(Ordering::Acquire) > since)
            .map(|(i, _)| i * BAND_ROWS..((i + 1) * BAND_ROWS).min(self.layers))
            .collect()
    }

    /// The pieces in which a region is stepped so that each piece's change
    /// lands in the right bands: cut at multiples of the band size (plus one
    /// on odd steps), all block boundaries of the step. With `by_band` false,
    /// the whole region in one piece.
    pub(crate) fn pieces(region: Range<usize>, odd: bool, by_band: bool) -> impl Iterator<Item = Range<usize>> {
        let shift = odd as usize;

        let mut lo = region.start;
        std::iter::from_fn(move || {
            if lo >= region.end {
                return None;
            }
            let next_cut =
                if by_band { ((lo + BAND_ROWS - shift) / BAND_ROWS) * BAND_ROWS + shift } else { region.end };
            let hi = next_cut.max(lo + 1).min(region.end);
            let piece = lo..hi;
            lo = hi;
            Some(piece)
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pieces_cut_at_band_boundaries() {
        let p: Vec<_> = ChangeLog::pieces(0..20, false, true).collect();
        assert_eq!(p, vec![0..8, 8..16, 16..20]);
        let p: Vec<_> = ChangeLog::pieces(0..20, true, true).collect();
        assert_eq!(p, vec![0..1, 1..9, 9..17, 17..20]);
        let p: Vec<_> = ChangeLog::pieces(5..12, true, true).collect();
        assert_eq!(p, vec![5..9, 9..12]);
        let p: Vec<_> = ChangeLog::pieces(5..12, true, false).collect();
        assert_eq!(p, vec![5..12]);
        let p: Vec<_> = ChangeLog::pieces(0..12, true, false).collect();
        assert_eq!(p, vec![0..12]);
    }

    #[test]
    fn changes_are_reported_by_band() {
        let log = ChangeLog::new(20);
        log.mark(3..9, 4);
        assert_eq!(log.changed_since(4), vec![0..8, 8..16]);
        assert_eq!(log.changed_since(5), Vec::<Range<usize>>::new());
        log.mark(17..18, 9);
        assert_eq!(log.changed_since(6), vec![16..20]);
    }
}
