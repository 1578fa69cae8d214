//! The branch-free kernel for the common block: all `N` cells in the lattice
//! and free (`N = 4` in 2D, 8 in 3D). Same bits as [`crate::block`], which
//! handles every other block; the property tests compare both with the plain
//! reference.
//!
//! Why it is shaped this way: on a dense lattice, donor and acceptor cells
//! are mixed at random, so the per-cell `if donor` of the plain code
//! mispredicts several times a block. Here every per-cell decision is a
//! select (`saturating_sub`, `min`, a 0/1 mask), the quotient by the acceptor
//! count is a multiply by a reciprocal (exact, see [`div_small`]), the
//! pro-rata quotient in floating point with an exact integer correction, and
//! the sorted rule's greedy fill by comparisons instead of a sort.

use crate::rule::{Params, Rule, SMALL_THRESHOLD, block_hash};

/// `NTH[mask][rank]`: the position of the `rank`-th set bit of `mask`.
pub(crate) static NTH: [[u8; 8]; 256] = {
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

/// `⌈2^64 / n⌉` for `n = 2..=8` (entries 0 and 1 unused).
const RECIPROCAL64: [u64; 9] = {
    let mut r = [0u64; 9];
    let mut n = 2;
    while n <= 8 {
        r[n] = (u64::MAX / n as u64) + 1;
        n += 1;
    }
    r
};

/// `⌊x / n⌋` for `x < 2^32`, `1 ≤ n ≤ 8`, by a multiply instead of a
/// division: `x·⌈2^64/n⌉ / 2^64` exceeds `x/n` by less than
/// `x / 2^64 < 2^-32`, while a non-integer `x/n` sits at least `1/n ≥ 1/8`
/// below the next integer, so the floor is exact.
#[inline(always)]
fn div_small(x: u64, n: u32) -> u64 {
    debug_assert!(x < 1 << 32 && (1..=8).contains(&n));
    let q = ((x as u128 * RECIPROCAL64[n as usize] as u128) >> 64) as u64;
    if n == 1 { x } else { q }
}

/// `⌊a·b / den⌋` for `a, b < 2^32`, `den ≥ 1`, where the quotient is below
/// `2^33`, given `ratio ≈ a / den` in floating point: the estimate `b·ratio`
/// is within one of the truth (two roundings of about `2^-53` each on a
/// quotient under `2^33`), and one integer check each way makes it exact.
/// One division per block (`ratio`) instead of one per acceptor.
#[inline(always)]
fn mul_div_exact(a: u64, b: u64, den: u64, ratio: f64) -> u64 {
    let num = (a * b) as u128;
    let den = den as u128;
    let mut q = (b as i64 as f64 * ratio) as i64 as u128;
    q -= (q * den > num) as u128;
    q += (q * den + den <= num) as u128;
    q as u64
}

/// `⌈2^32 / n⌉` for `n = 0..=8` (entry 0 unused).
const RECIPROCAL: [u64; 9] = {
    let mut r = [0u64; 9];
    let mut n = 1;
    while n <= 8 {
        r[n] = (1u64 << 32).div_ceil(n as u64);
        n += 1;
    }
    r
};

/// `h mod n` for `1 ≤ n ≤ 8` without a division instruction. 840 is a
/// multiple of every such `n`, so `x = h mod 840` (a multiply by a constant)
/// keeps the residue; then `⌊x/n⌋ = ⌊x·⌈2^32/n⌉ / 2^32⌋` exactly, because the
/// reciprocal's rounding adds less than `x·8/2^32 < 2^-19` while a
/// non-integer `x/n` sits at least `1/n` below the next integer.
#[inline(always)]
pub(crate) fn mod_small(h: u64, n: u32) -> u32 {
    let x = h % 840;
    let q = (x * RECIPROCAL[n as usize]) >> 32;
    (x - q * n as u64) as u32
}

/// Runs the rule on a full block of `N` free cells (`m` in local index
/// order). Returns whether any mass changed.
#[inline(always)]
pub(crate) fn full_block<const N: usize, const RULE: u8>(p: &Params, step: u64, key: u64, m: &mut [u32; N]) -> bool {
    let t = p.threshold;
    let mut acc_mask = 0u32;
    for (k, &mk) in m.iter().enumerate() {
        acc_mask |= ((mk <= t) as u32) << k;
    }
    let n = acc_mask.count_ones();
    if n == 0 || n == N as u32 {
        return false;
    }
    let is_acc = |k: usize| (acc_mask >> k & 1) as u64;
    let mut gain = [0u64; N];
    let rem: u64;
    if RULE == Rule::Sorted as u8 {
        // The greedy fill without a sort (the reasoning is in `lanes`): each
        // acceptor gains `min(ab, max(0, E − P))`, `P` the absorbance of the
        // acceptors visited before it; when `E > A` that fills every acceptor
        // to `T` and `⌊(E−A)/n⌋` goes on top. Donors have `ab = 0`.
        let orig = *m;
        let mut ab = [0u64; N];
        let mut excess = 0u64;
        let mut absorbance = 0u64;
        for (k, mk) in m.iter_mut().enumerate() {
            let ex = mk.saturating_sub(t);
            ab[k] = t.saturating_sub(*mk) as u64;
            excess += ex as u64;
            absorbance += ab[k];
            *mk -= ex;
        }
        let over = excess.saturating_sub(absorbance);
        let share = div_small(over, n);
        for (l, g) in gain.iter_mut().enumerate() {
            let mut before = 0u64;
            for k in 0..N {
                let first = if k < l { orig[k] <= orig[l] } else { orig[k] < orig[l] };
                before += ab[k] * (k != l && first) as u64;
            }
            *g = ab[l].min(excess.saturating_sub(before)) + share * is_acc(l);
        }
        rem = over - share * n as u64;
    } else if RULE == Rule::Prorata as u8 {
        let mut excess = 0u64;
        let mut absorbance = 0u64;
        for (g, mk) in gain.iter_mut().zip(m.iter_mut()) {
            let ex = mk.saturating_sub(t);
            let ab = t.saturating_sub(*mk);
            excess += ex as u64;
            absorbance += ab as u64;
            *mk -= ex;
            *g = ab as u64;
        }
        let mut placed = 0u64;
        // Thresholds below SMALL_THRESHOLD take the pro-rata path with one
        // exact floating division per acceptor.
        if absorbance > 0 && t < SMALL_THRESHOLD {
            // E·(T−m) ≤ E·T < 2^52 and A < 2^23: the product is exact in f64
            // and so is the floor of the correctly rounded quotient, since a
            // non-integer quotient sits at least 1/A below the next integer,
            // more than the rounding error (q+1)·2^-53 whenever num + A < 2^53.
            let (ef, af) = (excess as i64 as f64, absorbance as i64 as f64);
            for g in gain.iter_mut() {
                *g = ((ef * *g as i64 as f64) / af) as i64 as u64;
                placed += *g;
            }
        } else if absorbance > 0 {
            let ratio = excess as i64 as f64 / absorbance as i64 as f64;
            for g in gain.iter_mut() {
                *g = mul_div_exact(excess, *g, absorbance, ratio);
                placed += *g;
            }
        } else {
            let share = excess / n as u64;
            for (k, g) in gain.iter_mut().enumerate() {
                *g = share * is_acc(k);
            }
            placed = share * n as u64;
        }
        rem = excess - placed;
    } else {
        let mut given = 0u64;
        for mk in m.iter_mut() {
            let d = if RULE == Rule::Arata as u8 {
                ((*mk as u64 * p.alpha.q16() as u64) >> 16) * (*mk > t) as u64
            } else {
                mk.saturating_sub(t) as u64
            };
            *mk -= d as u32;
            given += d;
        }
        if given == 0 {
            return false;
        }
        let share = div_small(given, n);
        for (k, g) in gain.iter_mut().enumerate() {
            *g = share * is_acc(k);
        }
        rem = given - share * n as u64;
    }
    for (mk, g) in m.iter_mut().zip(gain) {
        *mk += g as u32;
    }
    // Unconditional: whether a remainder is left is a coin toss on a dense
    // lattice, and a mispredicted branch costs more than the hash. Not so
    // for sorted, whose remainder is rare (only when `E > A`).
    if RULE == Rule::Sorted as u8 && rem == 0 {
        return true;
    }
    let rank = mod_small(block_hash(p.seed, step, key), n);
    m[NTH[acc_mask as usize][rank as usize] as usize] += rem as u32;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn div_small_is_exact_at_the_edges() {
        for n in 1..=8u32 {
            for x in [0u64, 1, 7, 8, 9, 255, (1 << 32) - 1, (1 << 32) - 8, 4_294_967_288, 3_000_000_001] {
                assert_eq!(div_small(x, n), x / n as u64, "{x}/{n}");
            }
        }
        let mut z = 3u64;
        for _ in 0..200_000 {
            z = crate::rule::splitmix64(z);
            let x = z >> 32;
            for n in 1..=8u32 {
                assert_eq!(div_small(x, n), x / n as u64, "{x}/{n}");
            }
        }
    }

    #[test]
    fn mul_div_exact_matches_integer_division() {
        let mut z = 1u64;
        let check = |a: u64, b: u64, den: u64| {
            let ratio = a as f64 / den as f64;
            assert_eq!(mul_div_exact(a, b, den, ratio), a * b / den, "{a}·{b}/{den}");
        };
        for _ in 0..200_000 {
            z = crate::rule::splitmix64(z);
            let a = z >> 32;
            let b = z & 0xFFFF_FFFF;
            // den ≥ b keeps the quotient ≤ a, as in the pro-rata rule.
            let den = b + (crate::rule::splitmix64(z) >> 30);
            check(a, b, den.max(1));
            check(a % 1000, b % 1000, (b % 1000).max(1) + z % 7);
        }
        let m = u32::MAX as u64;
        check(m, m, m);
        check(m, m - 1, m);
        check(m, m, 8 * m);
        check(3, 2, 6);
    }

    #[test]
    fn mod_small_is_exact() {
        let mut z = 7u64;
        for _ in 0..100_000 {
            z = crate::rule::splitmix64(z);
            for n in 1..=8 {
                assert_eq!(mod_small(z, n) as u64, z % n as u64);
            }
        }
        assert_eq!(mod_small(u64::MAX, 7) as u64, u64::MAX % 7);
    }

    #[test]
    fn nth_table() {
        assert_eq!(NTH[0b1010_0110][0], 1);
        assert_eq!(NTH[0b1010_0110][2], 5);
        assert_eq!(NTH[0b1010_0110][3], 7);
    }
}
