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
}

#[cfg(test)]
mod tests {
    use super::*;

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
