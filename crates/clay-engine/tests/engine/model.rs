//! An exhaustive model check of the token protocol: every interleaving of
//! the workers' "begin step" and "end step" events, for small splits, using
//! the very functions the workers run (`net::Split::region`,
//! `net::shared_boundary`, `net::initial_token_with_upper`). It checks that
//! no two workers hold a row at once, that every step sees exactly the rows
//! of the step before, and that no reachable state is stuck.

use std::collections::HashSet;

use clay_engine::net::{Side, Split, initial_token_with_upper, shared_boundary};

#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Token {
    /// In the channel to the upper worker of the boundary.
    Up,
    /// In the channel to the lower worker.
    Down,
    Held,
}

#[derive(Clone, PartialEq, Eq, Hash, Debug)]
struct State {
    next: Vec<u64>,
    running: Vec<bool>,
    tokens: Vec<Token>, // index = boundary (1..p), 0 unused
    version: Vec<u64>,  // last step applied to each row, +1 (0 = none)
    holder: Vec<u8>,    // 0 = free, w + 1 = held by w
}

struct Model {
    split: Split,
    end: u64,
}

impl Model {
    fn boundary(&self, w: usize, s: u64) -> Option<(usize, Token)> {
        match shared_boundary(w, self.split.workers(), s) {
            Some(Side::Below) => Some((w, Token::Up)), // boundary w, token travelling up to w
            Some(Side::Above) => Some((w + 1, Token::Down)), // boundary w+1, travelling down to w
            None => None,
        }
    }

    /// Successor states, checking the invariants on the way.
    fn successors(&self, st: &State) -> Vec<State> {
        let mut out = Vec::new();
        for w in 0..self.split.workers() {
            let s = st.next[w];
            if s >= self.end {
                continue;
            }
            let region = self.split.region(w, s % 2 == 1);
            if !st.running[w] {
                if let Some((b, want)) = self.boundary(w, s)
                    && st.tokens[b] != want
                {
                    continue;
                }
                let mut n = st.clone();
                if let Some((b, _)) = self.boundary(w, s) {
                    n.tokens[b] = Token::Held;
                }
                for r in region {
                    assert_eq!(
                        n.holder[r],
                        0,
                        "row {r} held by worker {} while worker {w} starts step {s}",
                        n.holder[r] as i64 - 1
                    );
                    assert_eq!(
                        n.version[r],
                        s,
                        "row {r} is at step {} when worker {w} starts step {s}",
                        n.version[r] as i64 - 1
                    );
                    n.holder[r] = w as u8 + 1;
                }
                n.running[w] = true;
                out.push(n);
            } else {
                let mut n = st.clone();
                for r in region {
                    n.holder[r] = 0;
                    n.version[r] = s + 1;
                }
                if let Some((b, took)) = self.boundary(w, s) {
                    n.tokens[b] = if took == Token::Up { Token::Down } else { Token::Up };
                }
                n.running[w] = false;
                n.next[w] = s + 1;
                out.push(n);
            }
        }
        out
    }

    fn check_all(&self, start: u64) -> usize {
        let p = self.split.workers();
        let layers = self.split.layers();
        let first = if initial_token_with_upper(start) { Token::Up } else { Token::Down };
        let init = State {
            next: vec![start; p],
            running: vec![false; p],
            tokens: (0..p).map(|b| if b == 0 { Token::Held } else { first }).collect(),
            version: vec![start; layers],
            holder: vec![0; layers],
        };
        let mut seen = HashSet::new();
        let mut stack = vec![init];
        while let Some(st) = stack.pop() {
            if !seen.insert(st.clone()) {
                continue;
            }
            let next = self.successors(&st);
            if next.is_empty() {
                assert!(st.next.iter().all(|&s| s == self.end), "stuck: {st:?}");
                assert!(st.version.iter().all(|&v| v == self.end), "a row missed a step: {st:?}");
            }
            stack.extend(next);
        }
        seen.len()
    }
}

#[test]
fn every_interleaving_is_safe_and_live() {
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
        let split = Split::from_bounds(layers, bounds.to_vec()).unwrap();
        for start in [0u64, 1, 2, 7] {
            let steps = if split.workers() >= 4 { 4 } else { 6 };
            states += Model { split: split.clone(), end: start + steps }.check_all(start);
        }
    }
    assert!(states > 10_000, "the model explored {states} states");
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
