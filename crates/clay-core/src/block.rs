//! One block at a time: SPEC §2's rules ([`crate::kernel`]) on a single
//! Margolus block, for what the eight-lane groups (`crate::lanes`) leave:
//! a segment's last lone block, and every block when the threshold is
//! [`crate::rule::SMALL_THRESHOLD`] or more. [`full_block`] takes `N`
//! members (all of a block wholly inside and free, or any `N` members in
//! local-index order), [`redistribute`] any number up to 8.
//!
//! Both run the kernel on [`One`]: a single lane of `u64`, whose
//! arithmetic is exact for every threshold and mass (its notes), and which
//! needs no integer division on the common paths: the quotient by the
//! acceptor count is a multiply by a reciprocal ([`div_small`]), the
//! pro-rata quotient of a small threshold one exact `f64` division, the
//! hash's residue a multiply ([`mod_small`]).

use std::ops::{Add, BitAnd, BitOr, Sub};

use crate::kernel::{Arith, kernel};
use crate::rule::{Params, Rule, block_hash};

/// Members of one block: masses in increasing local index order.
pub(crate) const MAX_MEMBERS: usize = 8;

/// Runs the rule on the `N` members in `m` (local index order) of the
/// block whose key is `key`. Returns whether any mass changed.
#[inline(always)]
pub(crate) fn full_block<const N: usize, const RULE: u8>(p: &Params, step: u64, key: u64, m: &mut [u32; N]) -> bool {
    on_one::<N, RULE, false>(p, step, key, m, &[One(u64::MAX); N])
}

/// Runs `p`'s rule on the first `count` members of `m` (increasing local
/// index; the rest hold 0 and stay 0) of the block whose key is `key`.
/// Returns whether any member's mass changed.
pub(crate) fn redistribute(p: &Params, step: u64, key: u64, m: &mut [u32; MAX_MEMBERS], count: usize) -> bool {
    debug_assert!(count <= MAX_MEMBERS && m[count..].iter().all(|&x| x == 0));
    match (p.rule, count) {
        // One member cannot both give and take.
        (_, 0 | 1) => false,
        (Rule::Arata, 2..=4) => masked::<4, { Rule::Arata as u8 }>(p, step, key, m, count),
        (Rule::Bingham, 2..=4) => masked::<4, { Rule::Bingham as u8 }>(p, step, key, m, count),
        (Rule::Sorted, 2..=4) => masked::<4, { Rule::Sorted as u8 }>(p, step, key, m, count),
        (Rule::Prorata, 2..=4) => masked::<4, { Rule::Prorata as u8 }>(p, step, key, m, count),
        (Rule::Arata, _) => masked::<8, { Rule::Arata as u8 }>(p, step, key, m, count),
        (Rule::Bingham, _) => masked::<8, { Rule::Bingham as u8 }>(p, step, key, m, count),
        (Rule::Sorted, _) => masked::<8, { Rule::Sorted as u8 }>(p, step, key, m, count),
        (Rule::Prorata, _) => masked::<8, { Rule::Prorata as u8 }>(p, step, key, m, count),
    }
}

/// The kernel on the first `C ≥ count` cells of `m`, the first `count`
/// of them members.
#[inline(always)]
fn masked<const C: usize, const RULE: u8>(
    p: &Params,
    step: u64,
    key: u64,
    m: &mut [u32; MAX_MEMBERS],
    count: usize,
) -> bool {
    let member: [One; C] = std::array::from_fn(|k| One(if k < count { u64::MAX } else { 0 }));
    on_one::<C, RULE, true>(p, step, key, m, &member)
}

/// The kernel on `One` lanes for the first `C` cells of `m` (`member`
/// read only with `MASKED`), written back if any changed.
#[inline(always)]
fn on_one<const C: usize, const RULE: u8, const MASKED: bool>(
    p: &Params,
    step: u64,
    key: u64,
    m: &mut [u32],
    member: &[One; C],
) -> bool {
    let mut c: [One; C] = std::array::from_fn(|k| One(m[k] as u64));
    if !kernel::<One, C, RULE, MASKED>(p, step, key, &mut c, member) {
        return false;
    }
    for (mk, ck) in m.iter_mut().zip(c) {
        *mk = ck.0 as u32;
    }
    true
}

/// One block's lane: a cell's mass, or a sum over the block, in `u64`.
/// Comparisons give `u64::MAX` for true. Exact for every threshold `T`
/// and every total mass below 2^32:
/// - sums of up to 8 cells, excesses or absorbances (`A ≤ 8T < 2^35`) fit;
/// - [`Arith::gt_small`] compares the whole `u64`;
/// - the wide lane is the same integer ([`Arith::Wide`] = `u64`): the
///   pro-rata product `E·(T−m) < 2^32·2^32` fits, and the quotients the
///   kernel takes are integer ones;
/// - [`Arith::wide_div`] divides only by the acceptor count, what the
///   kernel asks ([`div_small`]);
/// - the block's key is `key0` itself.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct One(u64);

/// A comparison's lane: all-ones for true.
#[inline(always)]
fn truth(b: bool) -> One {
    One(0u64.wrapping_sub(b as u64))
}

impl Add for One {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        One(self.0.wrapping_add(o.0))
    }
}

impl Sub for One {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        One(self.0.wrapping_sub(o.0))
    }
}

impl BitAnd for One {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, o: Self) -> Self {
        One(self.0 & o.0)
    }
}

impl BitOr for One {
    type Output = Self;
    #[inline(always)]
    fn bitor(self, o: Self) -> Self {
        One(self.0 | o.0)
    }
}

impl Arith for One {
    type Wide = u64;
    const SINGLE: bool = true;

    #[inline(always)]
    fn splat(x: u32) -> Self {
        One(x as u64)
    }
    #[inline(always)]
    fn min(self, o: Self) -> Self {
        One(self.0.min(o.0))
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        One(self.0.max(o.0))
    }
    #[inline(always)]
    fn and_not(self, o: Self) -> Self {
        One(!self.0 & o.0)
    }
    #[inline(always)]
    fn le(self, o: Self) -> Self {
        truth(self.0 <= o.0)
    }
    #[inline(always)]
    fn eq(self, o: Self) -> Self {
        truth(self.0 == o.0)
    }
    #[inline(always)]
    fn gt_small(self, o: Self) -> Self {
        truth(self.0 > o.0)
    }
    #[inline(always)]
    fn select(mask: Self, a: Self, b: Self) -> Self {
        if mask.0 >> 63 != 0 { a } else { b }
    }
    #[inline(always)]
    fn mul_lo(self, o: Self) -> Self {
        One(self.0.wrapping_mul(o.0))
    }
    #[inline(always)]
    fn mul_q16(self, a: u32) -> Self {
        One((self.0 * a as u64) >> 16)
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        (self.0 >> 63) as u32
    }
    #[inline(always)]
    fn wide(self) -> u64 {
        self.0
    }
    #[inline(always)]
    fn wide_mul(a: u64, b: u64) -> u64 {
        a * b
    }
    #[inline(always)]
    fn wide_div(a: u64, n: u64) -> u64 {
        div_small(a, n as u32)
    }
    #[inline(always)]
    fn floor(x: u64) -> Self {
        debug_assert!(x < 1 << 32);
        One(x)
    }
    /// Unused: [`One::floor_quotient`] divides.
    #[inline(always)]
    fn recip(_d: u64) -> u64 {
        0
    }
    /// Below 2^52 (every block of a threshold under `SMALL_THRESHOLD`:
    /// `E·(T−m) < 2^32·2^20`), one `f64` division, exact: the numerator
    /// and `den < 2^35` are exact in `f64`, and the floor of the correctly
    /// rounded quotient is exact since `num + den < 2^53` (`crate::kernel`'s
    /// notes). Above, an integer division.
    #[inline(always)]
    fn floor_quotient(num: u64, den: u64, _recip: u64) -> Self {
        if num < 1 << 52 { One(((num as i64 as f64) / (den as i64 as f64)) as i64 as u64) } else { One(num / den) }
    }
    #[inline(always)]
    fn block_rank(seed: u64, step: u64, key0: u64, n: Self, _n_wide: u64) -> Self {
        One(mod_small(block_hash(seed, step, key0), n.0 as u32) as u64)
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
fn mod_small(h: u64, n: u32) -> u32 {
    let x = h % 840;
    let q = (x * RECIPROCAL[n as usize]) >> 32;
    (x - q * n as u64) as u32
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rule::splitmix64;

    #[test]
    fn div_small_is_exact_at_the_edges() {
        for n in 1..=8u32 {
            for x in [0u64, 1, 7, 8, 9, 255, (1 << 32) - 1, (1 << 32) - 8, 4_294_967_288, 3_000_000_001] {
                assert_eq!(div_small(x, n), x / n as u64, "{x}/{n}");
            }
        }
        let mut z = 3u64;
        for _ in 0..200_000 {
            z = splitmix64(z);
            let x = z >> 32;
            for n in 1..=8u32 {
                assert_eq!(div_small(x, n), x / n as u64, "{x}/{n}");
            }
        }
    }

    #[test]
    fn floor_quotient_matches_integer_division() {
        // Both paths: products below 2^52 and above.
        let check = |a: u64, b: u64, den: u64| {
            let got = One::floor_quotient(a * b, den, One::recip(den));
            assert_eq!(got.0, a * b / den, "{a}·{b}/{den}");
        };
        let mut z = 1u64;
        for _ in 0..200_000 {
            z = splitmix64(z);
            let a = z >> 32;
            let b = z & 0xFFFF_FFFF;
            // den ≥ b keeps the quotient ≤ a, as in the pro-rata rule
            // (E·(T−m)/A ≤ E, since T−m ≤ A).
            let den = b + (splitmix64(z) >> 30);
            check(a, b, den.max(1));
            check(a % 1000, b % 1000, (b % 1000).max(1) + z % 7);
        }
        let m = u32::MAX as u64;
        check(m, m, m);
        check(m, m - 1, m);
        check(m, m, 8 * m);
        check(3, 2, 6);
        check(0, m, 1);
        check(1 << 32, (1 << 20) - 1, 8 << 20);
        check((1 << 32) - 1, 1 << 20, 1 << 20);
        check((1 << 32) - 1, (1 << 20) + 1, 1 << 23);
    }

    #[test]
    fn mod_small_is_exact() {
        let mut z = 7u64;
        for _ in 0..100_000 {
            z = splitmix64(z);
            for n in 1..=8 {
                assert_eq!(mod_small(z, n) as u64, z % n as u64);
            }
        }
        assert_eq!(mod_small(u64::MAX, 7) as u64, u64::MAX % 7);
    }

    /// The largest values `One` meets: a threshold near 2^32, with the
    /// whole mass (just under 2^32) on one cell of a full 3D block, where
    /// the eight-lane types' `u32` sums and `f64` products would not do.
    #[test]
    fn the_widest_block_gets_the_rules_bits() {
        let t = u32::MAX - 8;
        let one = |rule| {
            let mut m = [u32::MAX - 1, 0, 0, 0, 0, 0, 0, 0];
            assert!(redistribute(&Params::new(rule, t), 3, 17, &mut m, 8), "{rule} moves");
            m
        };
        // Donor gives m − T = 7: one each (bingham), or one each pro rata
        // of equal absorbances T (prorata), or all to the first acceptor
        // by mass then local index (sorted).
        assert_eq!(one(Rule::Bingham), [t, 1, 1, 1, 1, 1, 1, 1]);
        assert_eq!(one(Rule::Prorata), [t, 1, 1, 1, 1, 1, 1, 1]);
        assert_eq!(one(Rule::Sorted), [t, 7, 0, 0, 0, 0, 0, 0]);
        // Arata, alpha 1/2: gives 2^31 − 1, which is 7 shares of 306 783 378
        // and a remainder of 1 for one acceptor.
        let m = one(Rule::Arata);
        assert_eq!(m[0], (1 << 31) - 1);
        let mut rest = m[1..].to_vec();
        rest.sort_unstable();
        assert_eq!(rest, [306_783_378, 306_783_378, 306_783_378, 306_783_378, 306_783_378, 306_783_378, 306_783_379]);
    }
}
