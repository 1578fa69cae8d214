//! The Petri net that schedules the workers: which rows a worker owns at each
//! step, which token it waits for before a step and which it passes on after.
//! Pure functions, shared by the real workers (`pool::worker`) and the exhaustive
//! model check of the protocol (`tests`), so that what is checked is what runs.
//!
//! # The net
//!
//! The vertical axis is cut at even boundaries `b_0 = 0 < b_1 < … < b_p = L`.
//! Worker `w` owns layer `[b_w, b_{w+1})`.
//!
//! - An **even** step's blocks are `[2k, 2k+2)`: none crosses a boundary, so
//!   worker `w` steps exactly its layer, `E_w = [b_w, b_{w+1})`.
//! - An **odd** step's blocks are `[2k+1, 2k+3)` (and the clipped `[0, 1)`):
//!   the block `[b_w − 1, b_w + 1)` straddles boundary `w`. Worker `w` steps
//!   the odd blocks whose origin lies in its layer, `O_w = [b_w + 1, b_{w+1} + 1)`
//!   (`[0, b_1 + 1)` for worker 0, `[b_{p−1} + 1, L)` for the top one).
//!
//! So the only row two workers ever both touch is a boundary row `b_w`:
//! `O_{w−1}` (odd steps of the worker below) and `E_w` (even steps of the
//! worker above). Each boundary holds **one token** that alternates:
//!
//! ```text
//!            place U_w: "O_{w-1} done with step s-1"
//!   worker w-1 ──(odd step s-1)──► U_w ──► (even step s) worker w
//!   worker w-1 ◄──(odd step s+1)── D_w ◄── (even step s) worker w
//!            place D_w: "E_w done with step s"
//! ```
//!
//! Transitions: worker `w` fires *even step s* when it holds the token of
//! boundary `w` from below (place `U_w`), and then puts it on `D_w`; it fires
//! *odd step s* when it holds the token of boundary `w+1` from above (place
//! `D_{w+1}`), and then puts it on `U_{w+1}`. The bottom worker has no
//! boundary below, the top one none above: those waits and sends vanish.
//!
//! **No two workers touch a cell at once**: different workers' regions meet
//! only at a boundary row, and the single token of that boundary is held by
//! one of the two transitions that touch it.
//!
//! **Every block sees the state before its step**: a block of step `s` lies
//! in one region; each row of that region was last written by step `s − 1`
//! (by this worker, which runs its steps in order, or, for a boundary row, by
//! the neighbour whose token this step waited for), and nobody writes it for
//! step `s + 1` before this step passes the token on.
//!
//! **No deadlock**: a wait at step `s` depends only on a neighbour finishing
//! step `s − 1`; the worker with the smallest next step is never waiting for
//! anyone (by induction on the step), so some worker can always fire. Between
//! neighbours the lead is bounded: worker `w` cannot start step `s + 2` before
//! its neighbours have finished step `s`.

use std::ops::Range;

/// Which neighbour a token comes from or goes to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// The worker below (`w − 1`), across boundary `w`.
    Below,
    /// The worker above (`w + 1`), across boundary `w + 1`.
    Above,
}

/// The layer split: boundaries `b_0 = 0 < b_1 < … < b_p = L`, every interior
/// boundary even and every layer at least two rows.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Split {
    bounds: Vec<usize>,
}

impl Split {
    /// The balanced split of `layers` rows among up to `threads` workers: as
    /// many workers as there are two-row layers, at most `threads`.
    pub fn balanced(layers: usize, threads: usize) -> Split {
        let pairs = (layers / 2).max(1);
        let p = threads.clamp(1, pairs);
        let mut bounds: Vec<usize> = (0..p).map(|i| 2 * (i * pairs / p)).collect();
        bounds.push(layers);
        Split { bounds }
    }

    /// A split of `layers` rows among up to `threads` workers whose layers
    /// carry about equal sums of `weight(row)` (each at least two rows,
    /// interior boundaries even; as many workers as [`Split::balanced`]).
    /// Which split is chosen never changes what a step computes.
    pub fn weighted(layers: usize, threads: usize, weight: impl Fn(usize) -> u64) -> Split {
        let pairs = (layers / 2).max(1);
        let p = threads.clamp(1, pairs);
        if p == 1 {
            return Split { bounds: vec![0, layers] };
        }
        // Prefix sums over row pairs (the last pair takes an odd top row).
        let mut prefix = Vec::with_capacity(pairs + 1);
        prefix.push(0u64);
        for k in 0..pairs {
            let rows = 2 * k..if k + 1 == pairs { layers } else { 2 * k + 2 };
            let w: u64 = rows.map(&weight).sum();
            prefix.push(prefix[k] + w);
        }
        let total = prefix[pairs];
        let mut bounds = vec![0];
        let mut prev = 0;
        for i in 1..p {
            let target = (total as u128 * i as u128 / p as u128) as u64;
            // The first pair boundary whose prefix reaches the target, leaving
            // at least one pair to each layer on either side.
            let k = prefix.partition_point(|&c| c < target).clamp(prev + 1, pairs - (p - i));
            bounds.push(2 * k);
            prev = k;
        }
        bounds.push(layers);
        Split { bounds }
    }

    /// A split from its boundaries, validated.
    pub fn from_bounds(layers: usize, bounds: Vec<usize>) -> Result<Split, String> {
        if bounds.len() < 2 || bounds[0] != 0 || *bounds.last().unwrap() != layers {
            return Err(format!("boundaries must run from 0 to {layers}, got {bounds:?}"));
        }
        for w in bounds.windows(2) {
            if w[1] < w[0] + 2 && !(bounds.len() == 2 && layers < 2) {
                return Err(format!("layer {}..{} has fewer than two rows", w[0], w[1]));
            }
        }
        if let Some(b) = bounds[1..bounds.len() - 1].iter().find(|&&b| b % 2 != 0) {
            return Err(format!("interior boundary {b} is odd"));
        }
        Ok(Split { bounds })
    }

    pub fn workers(&self) -> usize {
        self.bounds.len() - 1
    }

    /// The same cut with at most `workers` layers, each a run of whole
    /// layers of this split (so every interior boundary is one of its
    /// boundaries, still even): what a pool runs when it uses fewer workers
    /// than the split has layers. Groups differ by at most one layer.
    pub fn coarsen(&self, workers: usize) -> Split {
        let p = self.workers();
        let q = workers.clamp(1, p);
        if q == p {
            return self.clone();
        }
        Split { bounds: (0..=q).map(|i| self.bounds[i * p / q]).collect() }
    }

    pub fn bounds(&self) -> &[usize] {
        &self.bounds
    }

    pub fn layers(&self) -> usize {
        *self.bounds.last().unwrap()
    }

    /// The rows worker `w` steps at a step of parity `odd`.
    pub fn region(&self, w: usize, odd: bool) -> Range<usize> {
        let (lo, hi) = (self.bounds[w], self.bounds[w + 1]);
        if !odd {
            lo..hi
        } else {
            let start = if w == 0 { 0 } else { lo + 1 };
            let end = if w + 1 == self.workers() { hi } else { hi + 1 };
            start..end
        }
    }
}

/// The boundary that worker `w` (of `p`) shares with a neighbour at step
/// `s`: even steps touch boundary `w` (with the worker below), odd steps
/// boundary `w + 1` (with the worker above). The worker takes that
/// boundary's token before the step and hands it to the neighbour after it;
/// since each side uses the boundary every other step, the token alternates.
pub fn shared_boundary(w: usize, p: usize, s: u64) -> Option<Side> {
    if s.is_multiple_of(2) { (w > 0).then_some(Side::Below) } else { (w + 1 < p).then_some(Side::Above) }
}

/// The initial marking for a run that starts at step `s0`: every boundary's
/// token says "step `s0 − 1` is done" and sits with the worker whose step
/// `s0` needs it — the upper worker when `s0` is even, the lower when odd.
pub fn initial_token_with_upper(s0: u64) -> bool {
    s0.is_multiple_of(2)
}
