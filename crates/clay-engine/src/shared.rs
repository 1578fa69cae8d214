//! The one module of the crate with `unsafe` code: how a run lends the
//! lattice (and the run's description) to the worker threads.
//!
//! # Invariants that make it sound
//!
//! 1. **The borrow outlives every use.** [`lend`] hands out [`Lent`] copies
//!    of a reference and does not return — not on success, not on a panic of
//!    its own caller's closure — before every copy has been dropped (a
//!    counter of outstanding copies, waited on by a drop guard). So the
//!    lifetime erased in `Lent` is never outlived, just as in
//!    `std::thread::scope`.
//! 2. **Slices handed out at the same time cover disjoint rows.** Every
//!    [`SharedLattice::rows`] call claims its rows in a per-row bit (64 rows
//!    to an atomic word, set and tested with one `fetch_or` per word) and
//!    panics if one is already claimed; the claim is released when the
//!    [`Rows`] drops. The token protocol (`net`) is what keeps claims from
//!    ever colliding; the flags make a protocol bug a panic instead of a data
//!    race. `tests::overlapping_claims_are_caught` shows the check firing.
//! 3. The owner array is only read during a run: tool operations happen
//!    between runs, when the engine holds the lattice alone (it lends it
//!    through a `&mut` borrow).

use std::ops::Range;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};

use clay_core::Lattice;
use clay_core::step::Activity;

use crate::changes::ChangeLog;

/// A lattice's memory (and the run's change log), shared by the workers of
/// one run. It carries no lifetime so that it can cross the job channel; it
/// is made in `Pool::run_chunk` from a `&mut Lattice` held for the whole
/// call and only reached through [`lend`] within that call (invariant 1).
pub(crate) struct SharedLattice {
    mass: *mut u32,
    owner: *const u8,
    layer_len: usize,
    /// Bit `r % 64` of word `r / 64`: row `r` is claimed.
    claims: Vec<AtomicU64>,
    layers: usize,
    changes: *const ChangeLog,
    activity: *const Activity,
}

// SAFETY: access goes through `rows`, whose claims keep concurrent slices
// disjoint (invariant 2); the memory outlives every use (invariant 1); the
// change log and the activity are only used through `&` and are `Sync`.
unsafe impl Send for SharedLattice {}
unsafe impl Sync for SharedLattice {}

/// Claimed rows: the slices, released when dropped.
pub(crate) struct Rows<'s> {
    pub mass: &'s mut [u32],
    pub owner: &'s [u8],
    claims: &'s [AtomicU64],
    rows: Range<usize>,
}

impl Drop for Rows<'_> {
    fn drop(&mut self) {
        release(self.claims, self.rows.clone());
    }
}

/// The words of `claims` that rows `rows` touch, each with the mask of
/// their bits.
fn claim_words(rows: Range<usize>) -> impl Iterator<Item = (usize, u64)> {
    let (start, end) = (rows.start, rows.end);
    let words = if start < end { start / 64..(end - 1) / 64 + 1 } else { 0..0 };
    words.map(move |w| {
        let lo = start.max(w * 64) - w * 64;
        let hi = end.min(w * 64 + 64) - w * 64;
        let mask = if hi - lo == 64 { u64::MAX } else { ((1u64 << (hi - lo)) - 1) << lo };
        (w, mask)
    })
}

fn release(claims: &[AtomicU64], rows: Range<usize>) {
    for (w, mask) in claim_words(rows) {
        claims[w].fetch_and(!mask, Ordering::Release);
    }
}

impl SharedLattice {
    /// `activity` must describe this lattice (checked by the walk) and,
    /// like `changes`, be borrowed for the whole run.
    pub(crate) fn new(lattice: &mut Lattice, changes: Option<&ChangeLog>, activity: &Activity) -> SharedLattice {
        let dims = lattice.dims();
        let (mass, owner) = lattice.parts_mut();
        SharedLattice {
            mass: mass.as_mut_ptr(),
            owner: owner.as_ptr(),
            layer_len: dims.layer_len(),
            claims: (0..dims.layers().div_ceil(64)).map(|_| AtomicU64::new(0)).collect(),
            layers: dims.layers(),
            changes: changes.map_or(std::ptr::null(), |c| c as *const ChangeLog),
            activity,
        }
    }

    /// The run's record of quiet block lines.
    pub(crate) fn activity(&self) -> &Activity {
        // SAFETY: points at an activity borrowed for the run (invariant 1).
        unsafe { &*self.activity }
    }

    /// The run's change log, if it keeps one.
    pub(crate) fn changes(&self) -> Option<&ChangeLog> {
        // SAFETY: null or pointing at a log borrowed for the run (invariant 1).
        unsafe { self.changes.as_ref() }
    }

    /// Claims rows `rows` and returns them. Panics if a row is out of range
    /// or already claimed by someone else.
    pub(crate) fn rows(&self, rows: Range<usize>) -> Rows<'_> {
        assert!(rows.start <= rows.end && rows.end <= self.layers, "rows {rows:?} outside 0..{}", self.layers);
        // One atomic read-modify-write per 64 rows: a bit already set is a
        // row someone else holds.
        for (w, mask) in claim_words(rows.clone()) {
            let held = self.claims[w].fetch_or(mask, Ordering::AcqRel) & mask;
            if held != 0 {
                // Undo our own claims (only the bits this call set) before
                // panicking, so Rows' Drop is not needed.
                self.claims[w].fetch_and(!(mask & !held), Ordering::Release);
                release(&self.claims, rows.start..(w * 64).max(rows.start));
                panic!("row {} claimed by two workers at once", w * 64 + held.trailing_zeros() as usize);
            }
        }
        let start = rows.start * self.layer_len;
        let len = rows.len() * self.layer_len;
        // SAFETY: in bounds (asserted); no other live slice covers these rows
        // (we hold their claims); the memory outlives the run (invariant 1).
        let (mass, owner) = unsafe {
            (
                std::slice::from_raw_parts_mut(self.mass.add(start), len),
                std::slice::from_raw_parts(self.owner.add(start), len),
            )
        };
        Rows { mass, owner, claims: &self.claims, rows }
    }
}

/// A reference lent to another thread by [`lend`].
pub(crate) struct Lent<T> {
    ptr: *const T,
    outstanding: *const AtomicUsize,
}

// SAFETY: it only gives out `&T`, so `T: Sync` suffices; validity is
// invariant 1.
unsafe impl<T: Sync> Send for Lent<T> {}

impl<T> Lent<T> {
    pub(crate) fn get(&self) -> &T {
        // SAFETY: `lend` keeps the referent alive until this copy drops.
        unsafe { &*self.ptr }
    }
}

impl<T> Drop for Lent<T> {
    fn drop(&mut self) {
        // SAFETY: as for `get`; the counter lives on `lend`'s stack frame.
        unsafe { (*self.outstanding).fetch_sub(1, Ordering::Release) };
    }
}

/// Lends `value` to `copies` receivers through `send` (which returns the
/// copy back if it could not deliver it), then runs `wait(delivered)`. Does
/// not return before every copy has been dropped.
pub(crate) fn lend<T: Sync, R>(
    value: &T,
    copies: usize,
    mut send: impl FnMut(usize, Lent<T>) -> Result<(), Lent<T>>,
    wait: impl FnOnce(usize) -> R,
) -> R {
    struct WaitForCopies<'a>(&'a AtomicUsize);
    impl Drop for WaitForCopies<'_> {
        fn drop(&mut self) {
            while self.0.load(Ordering::Acquire) != 0 {
                std::thread::yield_now();
            }
        }
    }
    let outstanding = AtomicUsize::new(0);
    let _guard = WaitForCopies(&outstanding);
    let mut delivered = 0;
    for i in 0..copies {
        outstanding.fetch_add(1, Ordering::AcqRel);
        match send(i, Lent { ptr: value, outstanding: &outstanding }) {
            Ok(()) => delivered += 1,
            Err(copy) => drop(copy),
        }
    }
    wait(delivered)
}

#[cfg(test)]
mod tests {
    use super::*;
    use clay_core::Dims;

    #[test]
    #[should_panic(expected = "claimed by two workers")]
    fn overlapping_claims_are_caught() {
        let mut lattice = Lattice::new(Dims::new2(4, 6).unwrap());
        let activity = Activity::new(&lattice.dims());
        let shared = SharedLattice::new(&mut lattice, None, &activity);
        let _a = shared.rows(0..3);
        let _b = shared.rows(2..4);
    }

    #[test]
    fn claims_across_words_are_exclusive_and_released() {
        let mut lattice = Lattice::new(Dims::new2(2, 200).unwrap());
        let activity = Activity::new(&lattice.dims());
        let shared = SharedLattice::new(&mut lattice, None, &activity);
        let a = shared.rows(10..130);
        let b = shared.rows(130..200);
        let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| shared.rows(129..131)));
        assert!(caught.is_err(), "an overlap across a word boundary is caught");
        drop(a);
        // The failed claim took nothing: 0..130 is free again, 130.. still held.
        drop(shared.rows(0..130));
        assert!(std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| shared.rows(199..200))).is_err());
        drop(b);
        assert_eq!(shared.rows(0..200).mass.len(), 400);
    }

    #[test]
    fn released_rows_can_be_claimed_again() {
        let mut lattice = Lattice::new(Dims::new2(4, 6).unwrap());
        let activity = Activity::new(&lattice.dims());
        let shared = SharedLattice::new(&mut lattice, None, &activity);
        {
            let a = shared.rows(0..3);
            a.mass[0] = 7;
        }
        let b = shared.rows(0..6);
        assert_eq!(b.mass[0], 7);
        assert_eq!(b.mass.len(), 24);
    }

    #[test]
    fn lend_waits_for_every_copy() {
        use std::sync::atomic::AtomicU64;
        let value = AtomicU64::new(0);
        let (tx, rx) = crossbeam_channel::unbounded::<Lent<AtomicU64>>();
        let worker = std::thread::spawn(move || {
            for lent in rx {
                std::thread::sleep(std::time::Duration::from_millis(20));
                lent.get().fetch_add(1, Ordering::SeqCst);
            }
        });
        // `wait` returns at once; lend itself must still wait for the copies.
        lend(&value, 3, |_, l| tx.send(l).map_err(|e| e.into_inner()), |_| ());
        assert_eq!(value.load(Ordering::SeqCst), 3);
        drop(tx);
        worker.join().unwrap();
    }
}
