//! The per-block redistribution of SPEC §2: the arithmetic every rule does
//! on the (at most 8) members of one Margolus block.
//!
//! Works on a small fixed array, never allocates; the hash that picks the
//! chosen acceptor is computed only when a remainder must be placed, since
//! a zero remainder makes the choice irrelevant (same bits either way).

use crate::rule::{Params, Rule};

/// Members of one block: masses in increasing local index order.
pub(crate) const MAX_MEMBERS: usize = 8;

/// Position (index into the members) of the acceptor of rank `rank` among
/// the acceptors, which are the set bits of `acceptors` in increasing order.
#[inline(always)]
fn nth_member(mut acceptors: u32, rank: u32) -> usize {
    for _ in 0..rank {
        acceptors &= acceptors - 1;
    }
    acceptors.trailing_zeros() as usize
}

/// Redistributes mass among the `count` members in `m` (increasing local
/// index). `hash` gives the block's hash on demand. Returns whether any
/// member's mass changed.
#[inline(always)]
pub(crate) fn redistribute(p: &Params, m: &mut [u32; MAX_MEMBERS], count: usize, hash: impl FnOnce() -> u64) -> bool {
    let t = p.threshold;
    let mut acceptors: u32 = 0;
    for (k, &mk) in m.iter().enumerate().take(count) {
        acceptors |= ((mk <= t) as u32) << k;
    }
    let n = acceptors.count_ones();
    let r = count as u32 - n;
    if r == 0 || n == 0 {
        return false;
    }
    let is_acc = |k: usize| acceptors >> k & 1 == 1;
    let chosen = |h: u64| nth_member(acceptors, (h % n as u64) as u32);
    match p.rule {
        Rule::Arata | Rule::Bingham => {
            let mut given: u64 = 0;
            for (k, mk) in m.iter_mut().enumerate().take(count) {
                if !is_acc(k) {
                    let d = if p.rule == Rule::Arata {
                        (*mk as u64 * p.alpha.q16() as u64) >> 16
                    } else {
                        (*mk - t) as u64
                    };
                    *mk -= d as u32;
                    given += d;
                }
            }
            if given == 0 {
                return false;
            }
            let share = (given / n as u64) as u32;
            let rem = (given % n as u64) as u32;
            for (k, mk) in m.iter_mut().enumerate().take(count) {
                if is_acc(k) {
                    *mk += share;
                }
            }
            if rem != 0 {
                m[chosen(hash())] += rem;
            }
        }
        Rule::Sorted | Rule::Prorata => {
            let mut excess: u64 = 0;
            let mut absorbance: u64 = 0;
            for (k, mk) in m.iter_mut().enumerate().take(count) {
                if is_acc(k) {
                    absorbance += (t - *mk) as u64;
                } else {
                    excess += (*mk - t) as u64;
                    *mk = t;
                }
            }
            if p.rule == Rule::Sorted {
                if excess <= absorbance {
                    // Acceptors by increasing mass, ties by local index: the
                    // key packs both, so it is unique and a plain sort is exact.
                    let mut keys = [0u64; MAX_MEMBERS];
                    let mut nk = 0;
                    for (k, &mk) in m.iter().enumerate().take(count) {
                        if is_acc(k) {
                            keys[nk] = (mk as u64) << 3 | k as u64;
                            nk += 1;
                        }
                    }
                    keys[..nk].sort_unstable();
                    for &key in &keys[..nk] {
                        if excess == 0 {
                            break;
                        }
                        let k = (key & 7) as usize;
                        let gain = ((t - m[k]) as u64).min(excess);
                        m[k] += gain as u32;
                        excess -= gain;
                    }
                } else {
                    let over = excess - absorbance;
                    let share = (over / n as u64) as u32;
                    let rem = (over % n as u64) as u32;
                    for (k, mk) in m.iter_mut().enumerate().take(count) {
                        if is_acc(k) {
                            *mk = t + share;
                        }
                    }
                    if rem != 0 {
                        m[chosen(hash())] += rem;
                    }
                }
            } else {
                let mut placed: u64 = 0;
                if absorbance > 0 {
                    for (k, mk) in m.iter_mut().enumerate().take(count) {
                        if is_acc(k) {
                            let g = floor_div(excess * (t - *mk) as u64, absorbance);
                            *mk += g as u32;
                            placed += g;
                        }
                    }
                } else {
                    let g = excess / n as u64;
                    for (k, mk) in m.iter_mut().enumerate().take(count) {
                        if is_acc(k) {
                            *mk += g as u32;
                        }
                    }
                    placed = g * n as u64;
                }
                let rem = excess - placed;
                if rem != 0 {
                    m[chosen(hash())] += rem as u32;
                }
            }
        }
    }
    true
}

/// `⌊num / den⌋`; the caller has checked `den > 0` for the whole block, once.
#[inline(always)]
fn floor_div(num: u64, den: u64) -> u64 {
    num / den
}
