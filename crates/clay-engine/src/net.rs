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
//! step `s − 1` at the shared row. With one-step transitions, the worker with
//! the smallest next step is never waiting for anyone (by induction on the
//! step), so some worker can always fire; the sweeps below keep this true
//! by another argument (there).
//!
//! # Sweeps: the next step behind this one, within a layer
//!
//! A transition above is a whole step of a whole region. A worker makes
//! it in a *sweep* ([`sweep`]): it cuts the region into pieces of whole
//! blocks and steps them in order, taking the boundary's token just
//! before the one piece that touches the shared row and handing it on
//! just after. The neighbour may go on as soon as the shared row is done,
//! not when the whole region is. The net is the same; only the moment at
//! which each token moves within a transition changes.
//!
//! A sweep may also run several steps at once, as a wavefront: a piece of
//! step `t + 1` runs as soon as step `t` has done every row of it that
//! step `t` steps, so step `t + 1` follows step `t` up the layer one
//! piece behind, and so on for later steps. A piece of a large layer is
//! then still in the core's cache when the next step comes to it, where
//! a whole step would have pushed it out. The barrier baseline cannot do
//! this: it waits for every worker to finish step `t` before any starts
//! step `t + 1`. The rows of a piece of step `t + 1` were last written by
//! step `t` (by this worker, which has done them, or at the shared row by
//! the neighbour, whose token the piece waited for), and step `t` does
//! not touch them again. So every block still sees the state before its
//! step, and the bits are those of the sequential automaton.
//!
//! **No deadlock, with sweeps.** On each boundary a worker hands the token
//! on for step `t` before it waits for it for step `t + 2` (in a sweep the
//! piece with the shared row at step `t + 2` comes after the rows next to
//! it at step `t + 1`, which come after the shared row at step `t`). So
//! each boundary's token passes in one order that both its workers follow.
//! A worker stuck waiting on one boundary has a neighbour that is not
//! waiting on that boundary (what it owes came first), so it waits on its
//! other one; following the chain ends at a worker with no other boundary,
//! which cannot be stuck. The lead between neighbours is bounded by the
//! sweeps' depth: a worker that finished step `t` took that boundary's
//! token for step `t` or `t − 1` from each neighbour, which handed it on in
//! a sweep it began after finishing every step before that sweep, so the
//! neighbour has finished step `t − MAX_SWEEP_STEPS − 2` (the ledger's
//! ring is sized by this).
//!
//! **Which way a sweep goes.** The token of a boundary alternates: worker
//! `w`'s step `t + 2` at the shared row waits for the neighbour's step
//! `t + 1` there. If both neighbours swept upward in sweeps of more than
//! two steps, the upper one would reach the shared row (its bottom) at the
//! start of its sweep and wait for the lower one, which reaches it (its
//! top) only at the end of its sweep: one worker would wait through the
//! other's whole sweep. So deep sweeps alternate directions
//! ([`sweeps_up`]): even workers go up, odd ones down, and two neighbours
//! reach their shared row together, both at the start or both at the end
//! of their sweeps, and hand its token back and forth there, one step at
//! a time, as in the net above.
//!
//! **How deep.** Only layers larger than a core's cache, most of whose
//! lines move, gain from deep sweeps ([`sweep_depth`]); the rest sweep one
//! step at a time, in one piece (in pieces of the change log's bands when
//! the run keeps one): the rows stay in cache anyway, a one-step sweep
//! holds a neighbour up least, and a mostly quiet lattice would only run
//! past its resting step. `tests/engine/model.rs` checks every
//! interleaving of the moves that [`sweep`] makes, for depths up to four
//! (the engine's deep sweeps are eight; the arguments above do not depend
//! on the depth), whole regions and pieces, both directions, and a stop
//! point that drops as the ledger lowers it, skipping the moves the
//! worker skips (below).
//!
//! **Stability.** Within a deep sweep a worker may run steps past the
//! point where the lattice turned stable before the ledger says so. Those
//! steps change nothing (a block that did not change at a step of its
//! parity does not change at the next one, `clay_core::activity`), and the
//! worker stops making the moves of any step at or past the stop point as
//! soon as it sees it, finishing the earlier steps' moves (their tokens
//! are waited for).

use std::ops::Range;

use clay_core::step::Activity;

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

/// The most steps one sweep ([`sweep`]) runs.
pub const MAX_SWEEP_STEPS: u64 = 8;

/// Bytes a cell takes in the lattice: its mass and its owner.
pub const CELL_BYTES: usize = std::mem::size_of::<u32>() + std::mem::size_of::<u8>();

/// Bytes of a worker's layer above which its sweeps go
/// [`MAX_SWEEP_STEPS`] deep ([`sweep_depth`]): about a core's L2 cache.
pub const DEEP_LAYER_BYTES: usize = 1 << 20;

/// The least share of a lattice's block lines not known quiet for deep
/// sweeps ([`sweep_depth`]).
pub const DEEP_ACTIVE_SHARE: f64 = 0.5;

/// Steps of a run's sweeps on `split`, for layers of `layer_len` cells
/// whose block lines `activity` knows quiet or not:
/// [`MAX_SWEEP_STEPS`] where a worker's layer outgrows a core's cache
/// and at least [`DEEP_ACTIVE_SHARE`] of the lines may move (a sweep then
/// brings each piece of the layer in once for all its steps), else one. A
/// layer that fits in cache stays there from step to step, and a deeper
/// sweep would only make neighbours wait for each other at its ends. A
/// mostly quiet lattice is mostly skipped, not read, and a deep sweep
/// would run steps past its resting step before the ledger sees it
/// (changing nothing, but not for free). The lines are counted only for
/// a large layer.
pub fn sweep_depth(split: &Split, layer_len: usize, activity: &Activity) -> u64 {
    let rows = split.bounds.windows(2).map(|b| b[1] - b[0]).max().unwrap_or(0);
    let bytes = rows.saturating_mul(layer_len).saturating_mul(CELL_BYTES);
    let deep = bytes > DEEP_LAYER_BYTES
        && activity.active_lines() as f64 >= DEEP_ACTIVE_SHARE * activity.lines().max(1) as f64;
    if deep { MAX_SWEEP_STEPS } else { 1 }
}

/// `piece_rows` of a one-step [`sweep`] whose region is not cut.
pub const WHOLE: usize = 0;

/// One move of a worker's sweep ([`sweep`]), in the order it makes them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Move {
    /// Wait for the token of the boundary on `side`: the neighbour is done
    /// with step `step − 1` at the row both share, which `step` touches next.
    Take { side: Side, step: u64 },
    /// Step rows `rows` (whole blocks of the step's parity) at step `step`.
    Step { step: u64, rows: Range<usize> },
    /// Hand that boundary's token on: done with step `step` at the shared row.
    Give { side: Side, step: u64 },
    /// Done with every row of step `step` (what the ledger is told).
    Finish { step: u64 },
}

impl Move {
    /// The step the move belongs to.
    pub fn step(&self) -> u64 {
        match *self {
            Move::Take { step, .. } | Move::Step { step, .. } | Move::Give { step, .. } | Move::Finish { step } => step,
        }
    }
}

/// The first cut (a multiple of `every`, plus one if `odd`) above `row`.
fn next_cut_above(row: usize, odd: bool, every: usize) -> usize {
    let shift = odd as usize;
    (((row + every - shift) / every) * every + shift).max(row + 1)
}

/// The last cut (a multiple of `every`, plus one if `odd`) below `row`, or
/// 0 if none.
fn last_cut_below(row: usize, odd: bool, every: usize) -> usize {
    let shift = odd as usize;
    if row <= shift { 0 } else { ((row - 1 - shift) / every) * every + shift }
}

/// Whether worker `w` sweeps its layer upward in a run whose sweeps have
/// up to `depth` steps: every worker does when a sweep is one or two
/// steps; in deeper sweeps the even workers go up and the odd ones down,
/// so that two neighbours reach the row they share at the same end of
/// their sweeps (module docs).
pub fn sweeps_up(w: usize, depth: u64) -> bool {
    depth <= 2 || w.is_multiple_of(2)
}

/// Worker `w`'s moves for steps `s .. s + k` (`1 ≤ k ≤ MAX_SWEEP_STEPS`),
/// appended to `out`: its region of each step cut in pieces at the
/// multiples of `piece_rows` (even; [`WHOLE`], for one step: not cut),
/// upward if `up`, each step's pieces following the step before as
/// closely as the blocks allow (a wavefront),
/// the token of a boundary taken just before the piece that touches the
/// shared row and handed on just after it.
pub fn sweep(split: &Split, w: usize, s: u64, k: u64, up: bool, piece_rows: usize, out: &mut Vec<Move>) {
    assert!((1..=MAX_SWEEP_STEPS).contains(&k), "a sweep has 1..={MAX_SWEEP_STEPS} steps, not {k}");
    assert!(
        (piece_rows == WHOLE && k == 1) || (piece_rows >= 2 && piece_rows.is_multiple_of(2)),
        "pieces of {piece_rows} rows are not whole blocks (or a whole region, for one step)"
    );
    let k = k as usize;
    let p = split.workers();
    if piece_rows == WHOLE {
        // The net's transition as drawn in the module docs, in one piece,
        // without the wavefront's bookkeeping (a settling lattice's steps
        // take microseconds).
        let side = shared_boundary(w, p, s);
        if let Some(side) = side {
            out.push(Move::Take { side, step: s });
        }
        out.push(Move::Step { step: s, rows: split.region(w, s % 2 == 1) });
        if let Some(side) = side {
            out.push(Move::Give { side, step: s });
        }
        out.push(Move::Finish { step: s });
        return;
    }
    let (lo, hi) = (split.bounds[w], split.bounds[w + 1]);
    const N: usize = MAX_SWEEP_STEPS as usize;
    let regions: [Range<usize>; N] =
        std::array::from_fn(|i| if i < k { split.region(w, (s + i as u64) % 2 == 1) } else { 0..0 });
    // Per step: the end of the rows done so far, seen from where the sweep
    // starts (an upward sweep has done `region.start .. front`, a downward
    // one `front .. region.end`).
    let mut front: [usize; N] = std::array::from_fn(|i| if up { regions[i].start } else { regions[i].end });
    let done = |front: &[usize; N], i: usize| front[i] == if up { regions[i].end } else { regions[i].start };
    let mut finished = [false; N];
    loop {
        for i in 0..k {
            // The leading step takes one piece a round; each later one as
            // many as the step before has made ready.
            while !finished[i] {
                if done(&front, i) {
                    out.push(Move::Finish { step: s + i as u64 });
                    finished[i] = true;
                    break;
                }
                let t = s + i as u64;
                let odd = t % 2 == 1;
                let region = &regions[i];
                let rows = if up {
                    front[i]..next_cut_above(front[i], odd, piece_rows).min(region.end)
                } else {
                    last_cut_below(front[i], odd, piece_rows).max(region.start)..front[i]
                };
                if i > 0 {
                    // The step before must be done with every row of this
                    // piece that it steps.
                    let before = &regions[i - 1];
                    let ready = if up {
                        front[i - 1] >= rows.end.min(before.end)
                    } else {
                        front[i - 1] <= rows.start.max(before.start)
                    };
                    if !ready {
                        break;
                    }
                }
                // The row this step shares with a neighbour, if in this piece.
                let shared = match shared_boundary(w, p, t) {
                    Some(Side::Below) if rows.start == lo => Some(Side::Below),
                    Some(Side::Above) if rows.end == hi + 1 => Some(Side::Above),
                    _ => None,
                };
                if let Some(side) = shared {
                    out.push(Move::Take { side, step: t });
                }
                front[i] = if up { rows.end } else { rows.start };
                out.push(Move::Step { step: t, rows });
                if let Some(side) = shared {
                    out.push(Move::Give { side, step: t });
                }
                if i == 0 && !done(&front, 0) {
                    break;
                }
            }
        }
        if finished[..k].iter().all(|&f| f) {
            return;
        }
    }
}
