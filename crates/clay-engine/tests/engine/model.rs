//! An exhaustive model check of the token protocol: every interleaving of
//! the workers' moves, for small splits, sweeps of every depth and both
//! sweep directions, built by the very functions the workers run
//! (`net::sweep`, `net::sweeps_up`, `net::Split::region`,
//! `net::initial_token_with_upper`). A worker's step of some rows begins
//! and ends as two events. It checks that no two workers hold a row at
//! once, that every piece of a step sees its rows exactly at the step
//! before, that a token taken says its step's predecessor is done, that a
//! step is finished only when all its rows are, and that no reachable state
//! is stuck. The stop point may drop once, as the ledger lowers it when the
//! lattice turns stable (to one past a step every worker has finished), and
//! the workers then skip the moves the real ones skip (those of steps at or
//! past it): every step before it still ends on every row, nothing waits
//! for ever.

use std::collections::HashSet;

use clay_engine::net::{Move, Side, Split, WHOLE, initial_token_with_upper, sweep, sweeps_up};

#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Place {
    /// In the channel to the upper worker of the boundary.
    Up,
    /// In the channel to the lower worker.
    Down,
    Held,
}

#[derive(Clone, PartialEq, Eq, Hash, Debug)]
struct State {
    /// Per worker: its next move, and whether it is inside that move's step.
    pc: Vec<usize>,
    running: Vec<bool>,
    /// Per boundary (1..p; 0 unused): where its token is, and the step it
    /// says is done.
    tokens: Vec<(Place, u64)>,
    /// Per row: the next step it is due (the last step applied + 1).
    version: Vec<u64>,
    /// Per row: 0 free, w + 1 held by worker w.
    holder: Vec<u8>,
    /// Per worker: one past the last step it finished.
    finished: Vec<u64>,
    /// The stop point: the run's end, or where it dropped.
    stop: u64,
}

struct Model {
    split: Split,
    start: u64,
    end: u64,
    /// Whether the stop point may drop.
    drops: bool,
    /// Every worker's moves for the whole run.
    moves: Vec<Vec<Move>>,
}

impl Model {
    /// A run `start..end` in which worker `w`'s sweeps have up to
    /// `depths[w]` steps, in the directions of a run of depth `depth`.
    fn new(split: Split, start: u64, end: u64, depth: u64, depths: &[u64], piece_rows: usize) -> Model {
        let moves = (0..split.workers())
            .map(|w| {
                let mut out = Vec::new();
                let mut s = start;
                while s < end {
                    let k = depths[w].min(end - s);
                    sweep(&split, w, s, k, sweeps_up(w, depth), piece_rows, &mut out);
                    s += k;
                }
                out
            })
            .collect();
        Model { split, start, end, drops: true, moves }
    }

    fn boundary(w: usize, side: Side) -> (usize, Place) {
        match side {
            Side::Below => (w, Place::Up),       // boundary w, travelling up to w
            Side::Above => (w + 1, Place::Down), // boundary w + 1, travelling down to w
        }
    }

    /// Successor states, checking the invariants on the way.
    fn successors(&self, st: &State) -> Vec<State> {
        let mut out = Vec::new();
        if self.drops && st.stop == self.end {
            // Stable at the last step every worker finished.
            let at = *st.finished.iter().min().expect("a worker");
            if at > self.start && at < self.end {
                out.push(State { stop: at, ..st.clone() });
            }
        }
        for w in 0..self.split.workers() {
            let Some(mv) = self.moves[w].get(st.pc[w]) else { continue };
            let mut n = st.clone();
            if !st.running[w] && mv.step() >= st.stop {
                // Given up, as `pool::worker::run_worker` does.
                n.pc[w] += 1;
                out.push(n);
                continue;
            }
            match mv {
                Move::Take { side, step } => {
                    let (b, want) = Model::boundary(w, *side);
                    if st.tokens[b].0 != want {
                        continue;
                    }
                    assert_eq!(st.tokens[b].1 + 1, *step, "worker {w} takes boundary {b}'s token for step {step}");
                    n.tokens[b].0 = Place::Held;
                    n.pc[w] += 1;
                }
                Move::Give { side, step } => {
                    let (b, took) = Model::boundary(w, *side);
                    assert_eq!(st.tokens[b].0, Place::Held, "worker {w} gives boundary {b}'s token it does not hold");
                    n.tokens[b] = (if took == Place::Up { Place::Down } else { Place::Up }, *step);
                    n.pc[w] += 1;
                }
                Move::Step { step, rows } if !st.running[w] => {
                    for r in rows.clone() {
                        assert_eq!(
                            n.holder[r],
                            0,
                            "row {r} held by worker {} while worker {w} starts step {step}",
                            n.holder[r] as i64 - 1
                        );
                        assert_eq!(
                            n.version[r], *step,
                            "row {r} is due step {} when worker {w} starts step {step}",
                            n.version[r]
                        );
                        n.holder[r] = w as u8 + 1;
                    }
                    n.running[w] = true;
                }
                Move::Step { step, rows } => {
                    for r in rows.clone() {
                        n.holder[r] = 0;
                        n.version[r] = step + 1;
                    }
                    n.running[w] = false;
                    n.pc[w] += 1;
                }
                Move::Finish { step } => {
                    for r in self.split.region(w, step % 2 == 1) {
                        assert!(st.version[r] > *step, "worker {w} finishes step {step} before row {r}");
                    }
                    n.finished[w] = step + 1;
                    n.pc[w] += 1;
                }
            }
            out.push(n);
        }
        out
    }

    fn check_all(&self) -> usize {
        let p = self.split.workers();
        let layers = self.split.layers();
        let first = if initial_token_with_upper(self.start) { Place::Up } else { Place::Down };
        let done = self.start.wrapping_sub(1);
        let init = State {
            pc: vec![0; p],
            running: vec![false; p],
            tokens: (0..p).map(|b| if b == 0 { (Place::Held, done) } else { (first, done) }).collect(),
            version: vec![self.start; layers],
            holder: vec![0; layers],
            finished: vec![self.start; p],
            stop: self.end,
        };
        let mut seen = HashSet::new();
        let mut stack = vec![init];
        while let Some(st) = stack.pop() {
            if !seen.insert(st.clone()) {
                continue;
            }
            let next = self.successors(&st);
            if next.is_empty() {
                assert!(st.pc.iter().zip(&self.moves).all(|(&pc, m)| pc == m.len()), "stuck: {st:?}");
                // Every step before the stop point on every row; past it,
                // parts of steps that change nothing.
                assert!(st.version.iter().all(|&v| v >= st.stop), "a row missed a step: {st:?}");
            }
            stack.extend(next);
        }
        seen.len()
    }
}

fn split(layers: usize, bounds: &[usize]) -> Split {
    Split::from_bounds(layers, bounds.to_vec()).unwrap()
}

#[test]
fn every_interleaving_of_one_and_two_step_sweeps_is_safe_and_live() {
    // Sweeps of one step in one piece are the net's transitions as drawn
    // in `net`'s docs.
    let splits: &[(usize, &[usize])] = &[
        (2, &[0, 2]),
        (5, &[0, 5]),
        (6, &[0, 2, 6]),
        (7, &[0, 4, 7]),
        (8, &[0, 2, 4, 8]),
        (9, &[0, 2, 6, 9]),
        (9, &[0, 2, 4, 6, 9]),
        (10, &[0, 2, 4, 6, 8, 10]),
    ];
    let mut states = 0;
    for &(layers, bounds) in splits {
        let split = split(layers, bounds);
        let p = split.workers();
        for (depth, piece_rows) in [(1, WHOLE), (1, 2), (2, 2)] {
            for start in [0u64, 1, 2, 7] {
                let steps = if p >= 4 { 3 } else { 5 };
                let mut model = Model::new(split.clone(), start, start + steps, depth, &vec![depth; p], piece_rows);
                // A stop point that may drop multiplies the states: on the
                // splits of up to two workers (the deep cases have three).
                model.drops = p <= 2;
                states += model.check_all();
            }
        }
    }
    assert!(states > 10_000, "the model explored {states} states");
}

#[test]
fn every_interleaving_of_deep_sweeps_is_safe_and_live() {
    let mut states = 0;
    // Deep sweeps alternate directions: neighbours meet at the end of
    // their sweeps (boundary 1 of two workers) or at the start (boundary 2
    // of three). Pieces of two and of four rows; the last sweep of a run
    // shorter; workers whose sweeps are cut at different steps (the engine
    // gives every worker one depth; checked for robustness).
    // (layers, bounds, the run's depth, each worker's depth, piece rows)
    type Case = (usize, &'static [usize], u64, &'static [u64], usize);
    let cases: &[Case] = &[
        (8, &[0, 4, 8], 3, &[3, 3], 2),
        (8, &[0, 4, 8], 4, &[4, 4], 2),
        (10, &[0, 6, 10], 4, &[4, 4], 4),
        (8, &[0, 4, 8], 4, &[2, 4], 2),
        (9, &[0, 2, 6, 9], 3, &[3, 3, 3], 2),
        (9, &[0, 2, 6, 9], 3, &[3, 1, 2], 2),
        (8, &[0, 2, 4, 8], 3, &[3, 3, 3], 4),
    ];
    for &(layers, bounds, depth, depths, piece_rows) in cases {
        let split = split(layers, bounds);
        for start in [0u64, 1] {
            let steps = if split.workers() >= 3 { 4 } else { 6 };
            states += Model::new(split.clone(), start, start + steps, depth, depths, piece_rows).check_all();
        }
    }
    assert!(states > 10_000, "the model explored {states} states");
}

#[test]
fn a_sweep_takes_each_token_just_before_the_shared_row_and_steps_in_wavefront_order() {
    // Worker 1 of three on rows 4..12, two steps from an even one, pieces
    // of four rows, upward.
    let split = split(16, &[0, 4, 12, 16]);
    let mut moves = Vec::new();
    sweep(&split, 1, 10, 2, true, 4, &mut moves);
    use Move::*;
    assert_eq!(
        moves,
        vec![
            Take { side: Side::Below, step: 10 },
            Step { step: 10, rows: 4..8 },
            Give { side: Side::Below, step: 10 },
            Step { step: 10, rows: 8..12 },
            Finish { step: 10 },
            Step { step: 11, rows: 5..9 },
            Take { side: Side::Above, step: 11 },
            Step { step: 11, rows: 9..13 },
            Give { side: Side::Above, step: 11 },
            Finish { step: 11 },
        ]
    );
    // Downward, from an odd step: the odd step's shared row comes first.
    moves.clear();
    sweep(&split, 1, 11, 2, false, 4, &mut moves);
    assert_eq!(
        moves,
        vec![
            Take { side: Side::Above, step: 11 },
            Step { step: 11, rows: 9..13 },
            Give { side: Side::Above, step: 11 },
            Step { step: 11, rows: 5..9 },
            Finish { step: 11 },
            Step { step: 12, rows: 8..12 },
            Take { side: Side::Below, step: 12 },
            Step { step: 12, rows: 4..8 },
            Give { side: Side::Below, step: 12 },
            Finish { step: 12 },
        ]
    );
}

#[test]
fn splits_are_validated() {
    assert!(Split::from_bounds(8, vec![0, 3, 8]).is_err(), "odd interior boundary");
    assert!(Split::from_bounds(8, vec![0, 8, 8]).is_err(), "empty layer");
    assert!(Split::from_bounds(8, vec![0, 2, 4]).is_err(), "does not reach the top");
    assert!(Split::from_bounds(1, vec![0, 1]).is_ok(), "a one-row lattice has one layer");
    let b = Split::balanced(100, 3);
    assert_eq!(b.bounds(), &[0, 32, 66, 100]);
    assert_eq!(Split::balanced(5, 8).workers(), 2, "as many workers as two-row layers");
    assert_eq!(Split::balanced(1, 4).workers(), 1);
}
