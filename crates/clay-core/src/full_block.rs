//! The kernel for the common block: all `N` cells in the lattice and free
//! (`N = 4` in 2D, 8 in 3D), and for any block whose members are exactly
//! 2, 4 or 8 (taken in local-index order). It runs the rules of
//! [`crate::arith`] on one block in [`Scalar`] words: the rules' arithmetic
//! is there, shared with `block` and `lanes`; this module gathers the
//! block, classifies it and places the remainder.
//!
//! Why it is branch-free (`arith`'s masks rather than a per-cell
//! `if donor`): on a dense lattice donor and acceptor cells are mixed at
//! random, so a per-cell branch mispredicts several times a block.
//!
//! Its two copies of what `arith` also has, and why: the donors and
//! acceptors as a bit mask with its popcount, instead of
//! `arith::classify`'s masks and their sums, and the chosen acceptor by
//! [`NTH`] of that mask, instead of `arith::place_remainder`'s comparison
//! per cell. With `arith`'s two, instruction counts (cachegrind, one driver
//! per workload, same bits) rose for bingham from 87.1 M to 106.6 M (+22 %)
//! on 400 steps of a 60² lattice at `T = 1 100 000` (every block through
//! this kernel), and by +2 to +6 % on press2d at N = 96 (arata, bingham,
//! sorted); with these copies, +8 % and +1 to +2 %. The walk that inlines
//! this kernel is short of registers, and the masks spill.

use crate::arith::{self, Classes, Scalar, mod_small};
use crate::rule::{Params, Rule, block_hash};

/// `NTH[mask][rank]`: the position of the `rank`-th set bit of `mask`.
static NTH: [[u8; 8]; 256] = {
    let mut table = [[0u8; 8]; 256];
    let mut mask = 0;
    while mask < 256 {
        let mut rank = 0;
        let mut bit = 0;
        while bit < 8 {
            if mask >> bit & 1 == 1 {
                table[mask][rank] = bit as u8;
                rank += 1;
            }
            bit += 1;
        }
        mask += 1;
    }
    table
};

/// Runs the rule on a full block of `N` free cells (`m` in local index
/// order). Returns whether any mass changed.
#[inline(always)]
pub(crate) fn full_block<const N: usize, const RULE: u8>(p: &Params, step: u64, key: u64, m: &mut [u32; N]) -> bool {
    let t = p.threshold;
    // Acceptors `m ≤ T`, donors the rest (SPEC §2), as bits (module notes).
    let mut acc_mask = 0u32;
    for (k, &mk) in m.iter().enumerate() {
        acc_mask |= ((mk <= t) as u32) << k;
    }
    let n = acc_mask.count_ones();
    if n == 0 || n == N as u32 {
        return false;
    }
    let acc: [Scalar; N] = std::array::from_fn(|k| Scalar(0u64.wrapping_sub((acc_mask >> k & 1) as u64)));
    let classes = Classes { le: acc, acc, count: n, active: Scalar(u64::MAX) };
    let c: [Scalar; N] = m.map(|x| Scalar(x as u64));
    let Some((out, rem)) = arith::apply::<Scalar, N, RULE, false>(p, &c, &c, &classes) else {
        return false;
    };
    for (mk, g) in m.iter_mut().zip(out) {
        *mk = g.0 as u32;
    }
    // Unconditional: whether a remainder is left is a coin toss on a dense
    // lattice, and a mispredicted branch costs more than the hash. Not so
    // for sorted, whose remainder is rare (only when `E > A`).
    if RULE == Rule::Sorted as u8 && rem.0 == 0 {
        return true;
    }
    let rank = mod_small(block_hash(p.seed, step, key), n);
    m[NTH[acc_mask as usize][rank as usize] as usize] += rem.0 as u32;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nth_table() {
        assert_eq!(NTH[0b1010_0110][0], 1);
        assert_eq!(NTH[0b1010_0110][2], 5);
        assert_eq!(NTH[0b1010_0110][3], 7);
    }

    /// The table picks the acceptor `arith::place_remainder` picks, for
    /// every acceptor mask and rank.
    #[test]
    fn nth_is_the_acceptor_place_remainder_picks() {
        for (mask, positions) in NTH.iter().enumerate().skip(1) {
            let acc: [Scalar; 8] = std::array::from_fn(|l| Scalar(0u64.wrapping_sub((mask >> l & 1) as u64)));
            for (rank, &at) in positions.iter().enumerate().take(mask.count_ones() as usize) {
                let mut out = [Scalar(0); 8];
                arith::place_remainder(&mut out, &acc, Scalar(1), Scalar(rank as u64));
                let picked: Vec<usize> = (0..8).filter(|&l| out[l].0 == 1).collect();
                assert_eq!(picked, [at as usize], "mask {mask:#b} rank {rank}");
            }
        }
    }
}
