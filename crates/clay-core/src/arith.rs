//! The arithmetic of the four rules (SPEC §2), written once for every kernel.
//!
//! [`apply`] is each rule's redistribution: what each donor gives, how the
//! given mass is shared among the acceptors and what remainder is left, the
//! sorted rule's greedy fill, the pro-rata shares. [`place_remainder`] adds
//! the remainder to the chosen acceptor (rank `h mod n` in local-index
//! order). Both are generic over [`Word`], a cell's mass as the rules see it:
//!
//! - [`Scalar`]: one block, in a `u64` (so that a sum of absorbances, up to
//!   `8·T`, is exact for any `T`). `block` (any block, its members by count)
//!   and `full_block` (all `N` cells free) run on it.
//! - any [`crate::simd::Lanes`]: eight blocks, one per `u32` lane; `lanes`
//!   runs on it, only for `T <` [`SMALL_THRESHOLD`] (the caller checks),
//!   which is what its exactness argument needs (module notes of `lanes`).
//!
//! The kernels differ only in how they gather a block's cells, compute the
//! chosen rank's hash and write the result back. Everything here is
//! branch-free per cell: every per-cell decision is a mask (all-ones for
//! true) and a select, because on a dense lattice donors and acceptors are
//! mixed at random and a per-cell branch mispredicts several times a block.
//!
//! The sorted rule without a sort: with `ab = T − m` for acceptors (0 for
//! donors and non-members), the greedy fill gives acceptor `l` exactly
//! `min(ab_l, max(0, E − P_l))`, where `P_l` is the absorbance of the
//! acceptors visited before it (smaller mass, or equal mass and smaller local
//! index): after visiting a set of acceptors with total absorbance `P`, what
//! is left of the excess is `max(0, E − P)`. `P_l` is a sum over the other
//! cells of `ab_k` masked by one comparison (one comparison per pair of
//! cells serves both orders). When `E > A` that formula fills every acceptor
//! to `T`, and `⌊(E−A)/n⌋` plus the remainder go on top, as SPEC §2 says;
//! when `E ≤ A`, `E − A` saturates to 0 and adds nothing.

use std::ops::{Add, BitAnd, BitOr, Sub};

use crate::rule::{Params, Rule, SMALL_THRESHOLD};

/// A cell's mass as the rules compute with it: one block's ([`Scalar`]) or
/// eight blocks' (`Lanes`). `+` and `-` wrap; comparisons give all-ones for
/// true and 0 for false, which `&`, [`Word::and_not`] and [`Word::bits`]
/// take. Masses are below 2^32 (SPEC §1: so is a lattice's total).
pub(crate) trait Word:
    Copy + Add<Output = Self> + Sub<Output = Self> + BitAnd<Output = Self> + BitOr<Output = Self>
{
    /// What a quotient by an acceptor count needs of it.
    type Count: Copy;
    /// What the pro-rata quotients `⌊E·ab / A⌋` need of `E` and `A`.
    type Prorata: Copy;

    fn splat(x: u32) -> Self;
    fn min(self, o: Self) -> Self;
    fn max(self, o: Self) -> Self;
    /// `!self & o`.
    fn and_not(self, o: Self) -> Self;
    /// `self ≤ o`, unsigned.
    fn le(self, o: Self) -> Self;
    fn eq(self, o: Self) -> Self;
    /// `self > o`, for absorbances: exact for values below 2^31 (the lanes
    /// compare as `i32`; the scalar compares unsigned, exact everywhere).
    fn gt_small(self, o: Self) -> Self;
    /// `⌊self · a / 2^16⌋` for `a < 2^16`.
    fn mul_q16(self, a: u32) -> Self;
    /// Nonzero where some lane's mask is true.
    fn bits(self) -> u32;
    /// The count `n ≥ 1` of each lane, ready for [`Word::div_count`].
    fn count(n: Self) -> Self::Count;
    /// `⌊x / n⌋` for `x < 2^32`, `1 ≤ n ≤ 8`.
    fn div_count(x: Self, n: &Self::Count) -> Self;
    /// `q · n`.
    fn mul_count(q: Self, n: &Self::Count) -> Self;
    /// Prepares `⌊E·ab / A⌋` for a block's excess and absorbance (`A ≥ 1`)
    /// under threshold `t`.
    fn prorata(excess: Self, absorbance: Self, t: u32) -> Self::Prorata;
    /// `⌊E·ab / A⌋` exactly, for `0 ≤ ab ≤ A`.
    fn prorata_gain(ab: Self, q: &Self::Prorata) -> Self;
}

/// A block's donors and acceptors (SPEC §2), or each lane's block's.
pub(crate) struct Classes<W: Word, const C: usize> {
    /// `m ≤ T` (non-members too: they hold 0).
    pub(crate) le: [W; C],
    /// Which cells are acceptors (members with `m ≤ T`).
    pub(crate) acc: [W; C],
    /// The acceptor count (at least 1).
    pub(crate) count: W::Count,
    /// The blocks with a donor and an acceptor (`r > 0` and `n > 0`): only
    /// they change.
    pub(crate) active: W,
}

/// Classifies the `C` cells of `c` (local-index order). With `MASKED`,
/// `member[l]` (all-ones or 0) says which cells are members (non-members
/// hold 0); without, every cell is, and `member` is not read. `None` when
/// no block has both a donor and an acceptor.
#[inline(always)]
pub(crate) fn classify<W: Word, const C: usize, const MASKED: bool>(
    p: &Params,
    c: &[W; C],
    member: &[W; C],
) -> Option<Classes<W, C>> {
    let zero = W::splat(0);
    let t = W::splat(p.threshold);
    let le: [W; C] = std::array::from_fn(|l| c[l].le(t));
    let acc: [W; C] = std::array::from_fn(|l| if MASKED { le[l] & member[l] } else { le[l] });
    let (mut no_donor, mut some_acceptor, mut minus_n) = (le[0], acc[0], acc[0]);
    for l in 1..C {
        no_donor = no_donor & le[l];
        some_acceptor = some_acceptor | acc[l];
        minus_n = minus_n + acc[l];
    }
    let active = no_donor.and_not(some_acceptor);
    if active.bits() == 0 {
        return None;
    }
    // Inactive lanes may have n = 0; 1 keeps their (unused) quotients finite.
    let count = W::count((zero - minus_n).max(W::splat(1)));
    Some(Classes { le, acc, count, active })
}

/// Runs rule `RULE` on the `C` cells of `c` (local-index order), classified
/// by `k` ([`classify`]; `member` as there): the masses after the rule and
/// the remainder still to give to the chosen acceptor
/// ([`place_remainder`]), for the lanes of `k.active` (the others are
/// meaningless). `None` when no block changes.
#[inline(always)]
pub(crate) fn apply<W: Word, const C: usize, const RULE: u8, const MASKED: bool>(
    p: &Params,
    c: &[W; C],
    member: &[W; C],
    k: &Classes<W, C>,
) -> Option<([W; C], W)> {
    let zero = W::splat(0);
    let t = W::splat(p.threshold);
    let Classes { le, acc, count, active } = k;
    let (active, count) = (*active, count);
    let mut out = [zero; C];
    let rem;
    if RULE == Rule::Arata as u8 || RULE == Rule::Bingham as u8 {
        // Arata: each donor gives ⌊m·a/2^16⌋; Bingham: m − T (ends at T).
        // Each acceptor gains ⌊D/n⌋, the chosen one also D mod n.
        let mut given = zero;
        for l in 0..C {
            let d =
                if RULE == Rule::Arata as u8 { le[l].and_not(c[l].mul_q16(p.alpha.q16())) } else { c[l].max(t) - t };
            given = given + d;
            out[l] = c[l] - d;
        }
        let share = W::div_count(given, count);
        rem = given - W::mul_count(share, count);
        for l in 0..C {
            out[l] = out[l] + (share & acc[l]);
        }
        // Arata's donors may give 0 (⌊m·a/2^16⌋ of a small mass).
        if given.eq(zero).and_not(active).bits() == 0 {
            return None;
        }
    } else {
        // Donors give `m − T` and end at T; acceptors absorb up to `T − m`.
        let mut excess = zero;
        let mut absorbance = zero;
        let mut ab = [zero; C];
        for l in 0..C {
            ab[l] = if MASKED { (t - c[l].min(t)) & member[l] } else { t - c[l].min(t) };
            excess = excess + (c[l].max(t) - t);
            absorbance = absorbance + ab[l];
            out[l] = c[l].min(t);
        }
        if RULE == Rule::Prorata as u8 {
            // Each acceptor gains ⌊E·ab/A⌋ (A > 0), or ⌊E/n⌋ (A = 0: then
            // every ab is 0 and the pro-rata part adds nothing); the chosen
            // one also what is left. Either part is skipped when no active
            // block needs it: A = 0 is rare in a dense lattice but common
            // where clay has settled at T, and the scalar kernels take only
            // one of the two (the quotients where no block absorbs cost them
            // +60 % instructions on a settled lattice at T ≥ 2^20).
            let none_absorb = absorbance.eq(zero) & active;
            let equal = if none_absorb.bits() != 0 { W::div_count(excess, count) & none_absorb } else { zero };
            let mut placed = zero;
            if absorbance.eq(zero).and_not(active).bits() != 0 {
                let q = W::prorata(excess, absorbance.max(W::splat(1)), p.threshold);
                for l in 0..C {
                    let g = W::prorata_gain(ab[l], &q) + (equal & acc[l]);
                    placed = placed + g;
                    out[l] = out[l] + g;
                }
            } else {
                for l in 0..C {
                    let g = equal & acc[l];
                    placed = placed + g;
                    out[l] = out[l] + g;
                }
            }
            rem = excess - placed;
        } else {
            // The greedy fill without a sort (module notes). For `k < l`,
            // `k` comes first unless `ab_l > ab_k`: equal `ab` are equal
            // masses, except donors and non-members, whose `ab = 0` adds
            // nothing and gains nothing.
            let mut before = [zero; C];
            for l in 1..C {
                for k in 0..l {
                    let l_first = ab[l].gt_small(ab[k]);
                    before[l] = before[l] + l_first.and_not(ab[k]);
                    before[k] = before[k] + (l_first & ab[l]);
                }
            }
            // What is left when every acceptor is at T: E − A if E > A.
            let over = excess.max(absorbance) - absorbance;
            let share = W::div_count(over, count);
            rem = over - W::mul_count(share, count);
            for l in 0..C {
                let fill = ab[l].min(excess.max(before[l]) - before[l]);
                out[l] = out[l] + fill + (share & acc[l]);
            }
        }
    }
    Some((out, rem))
}

/// Adds `rem` to the chosen acceptor: the one of rank `rank` (`h mod n`)
/// among the acceptors in local-index order (SPEC §2), the one with `rank`
/// acceptors before it. (`full_block` finds it by a table of the acceptor
/// bits instead: the same acceptor, fewer instructions; see there.)
#[inline(always)]
pub(crate) fn place_remainder<W: Word, const C: usize>(out: &mut [W; C], acc: &[W; C], rem: W, rank: W) {
    let mut before = W::splat(0);
    for l in 0..C {
        out[l] = out[l] + (rem & acc[l] & before.eq(rank));
        before = before - acc[l];
    }
}

/// One block's cell, in a `u64`: masks are all-ones or 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Scalar(pub(crate) u64);

impl Scalar {
    /// A comparison's result: all-ones for true.
    #[inline(always)]
    fn truth(b: bool) -> Scalar {
        Scalar(0u64.wrapping_sub(b as u64))
    }
}

impl Add for Scalar {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Scalar(self.0.wrapping_add(o.0))
    }
}

impl Sub for Scalar {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Scalar(self.0.wrapping_sub(o.0))
    }
}

impl BitAnd for Scalar {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        Scalar(self.0 & o.0)
    }
}

impl BitOr for Scalar {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        Scalar(self.0 | o.0)
    }
}

/// The scalar pro-rata quotient: `E`, `A` and what either method needs.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ScalarProrata {
    excess: u64,
    absorbance: u64,
    excess_f: f64,
    absorbance_f: f64,
    /// `E / A`, for [`mul_div_exact`] when `T ≥ SMALL_THRESHOLD`.
    ratio: f64,
    small: bool,
}

impl Word for Scalar {
    type Count = u32;
    type Prorata = ScalarProrata;

    #[inline(always)]
    fn splat(x: u32) -> Self {
        Scalar(x as u64)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        Scalar(self.0.min(o.0))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        Scalar(self.0.max(o.0))
    }
    #[inline(always)]
    fn and_not(self, o: Self) -> Self {
        Scalar(!self.0 & o.0)
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        Scalar::truth(self.0 <= o.0)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        Scalar::truth(self.0 == o.0)
    }
    #[inline(always)]
    fn gt_small(self, o: Self) -> Self {
        Scalar::truth(self.0 > o.0)
    }
    #[inline(always)]
    fn mul_q16(self, a: u32) -> Self {
        Scalar((self.0 * a as u64) >> 16)
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        (self.0 >> 63) as u32
    }
    #[inline(always)]
    fn count(n: Self) -> u32 {
        n.0 as u32
    }
    #[inline(always)]
    fn div_count(x: Self, n: &u32) -> Self {
        Scalar(div_small(x.0, *n))
    }
    #[inline(always)]
    fn mul_count(q: Self, n: &u32) -> Self {
        Scalar(q.0 * *n as u64)
    }
    #[inline(always)]
    fn prorata(excess: Self, absorbance: Self, t: u32) -> ScalarProrata {
        let (excess_f, absorbance_f) = (excess.0 as i64 as f64, absorbance.0 as i64 as f64);
        let small = t < SMALL_THRESHOLD;
        // The ratio's division is only needed (and only paid) on the rare
        // large thresholds.
        let ratio = if small { 0.0 } else { excess_f / absorbance_f };
        ScalarProrata { excess: excess.0, absorbance: absorbance.0, excess_f, absorbance_f, ratio, small }
    }
    #[inline(always)]
    fn prorata_gain(ab: Self, q: &ScalarProrata) -> Self {
        if q.small {
            // E·(T−m) ≤ E·T < 2^52 and A < 2^23: the product is exact in f64
            // and so is the floor of the correctly rounded quotient, since a
            // non-integer quotient sits at least 1/A below the next integer,
            // more than the rounding error (q+1)·2^-53 whenever num + A < 2^53.
            Scalar(((q.excess_f * ab.0 as i64 as f64) / q.absorbance_f) as i64 as u64)
        } else {
            Scalar(mul_div_exact(q.excess, ab.0, q.absorbance, q.ratio))
        }
    }
}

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

/// `h mod n` for `1 ≤ n ≤ 8` without a division instruction: the chosen
/// acceptor's rank for the scalar kernels. 840 is a multiple of every such
/// `n`, so `x = h mod 840` (a multiply by a constant) keeps the residue;
/// then `⌊x/n⌋ = ⌊x·⌈2^32/n⌉ / 2^32⌋` exactly, because the reciprocal's
/// rounding adds less than `x·8/2^32 < 2^-19` while a non-integer `x/n`
/// sits at least `1/n` below the next integer.
#[inline(always)]
pub(crate) fn mod_small(h: u64, n: u32) -> u32 {
    let x = h % 840;
    let q = (x * RECIPROCAL[n as usize]) >> 32;
    (x - q * n as u64) as u32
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

    /// Both words pick the same acceptor (the scalar's, `full_block`'s
    /// table, is held to it by `full_block`'s tests).
    fn places_by_rank<W: Word>(t: W, f: W, value: impl Fn(W) -> u64) {
        // Acceptors at local indices 1, 2, 5, 7 (the mask 0b1010_0110).
        let acc = [f, t, t, f, f, t, f, t];
        for (rank, want) in [(0, 1), (1, 2), (2, 5), (3, 7)] {
            let mut out = [W::splat(10); 8];
            place_remainder(&mut out, &acc, W::splat(3), W::splat(rank));
            let got: Vec<usize> = (0..8).filter(|&l| value(out[l]) == 13).collect();
            assert_eq!(got, [want], "rank {rank}");
            assert_eq!(out.iter().map(|&s| value(s)).sum::<u64>(), 83, "only the remainder is added");
        }
    }

    #[test]
    fn place_remainder_goes_to_the_acceptor_of_that_rank() {
        places_by_rank(Scalar::truth(true), Scalar::truth(false), |s| s.0);
        use crate::simd::{Lanes, Portable};
        let lane0 = |v: Portable| v.to_array()[0] as u64;
        places_by_rank(<Portable as Lanes>::splat(u32::MAX), <Portable as Lanes>::splat(0), lane0);
    }
}
