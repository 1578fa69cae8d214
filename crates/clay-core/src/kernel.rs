//! The arithmetic of SPEC §2's four rules on Margolus blocks, written
//! once: [`kernel`], generic in the cell count `C` and in [`Arith`], the
//! lane type it computes in, with one block per lane.
//!
//! Two kinds of lanes run it, and differ only in how they walk the
//! lattice:
//! - eight blocks at once, `crate::simd`'s [`crate::simd::Lanes`]
//!   (AVX-512, AVX2 or plain arrays), through `crate::lanes`, for thresholds below
//!   [`SMALL_THRESHOLD`];
//! - one block, `crate::block`'s `One` (`u64`, exact for every
//!   threshold), for lone blocks and thresholds of `SMALL_THRESHOLD` and
//!   more.
//!
//! Every per-cell decision is a mask (a comparison's all-ones), never a
//! branch: on a dense lattice donor and acceptor cells are mixed at
//! random, and a branch per cell mispredicts several times a block.
//! Non-members (cells outside the lattice or walls, `MASKED`) hold 0 and a
//! member mask of 0, which takes them out of the acceptor and donor counts.
//!
//! Exactness. The total mass is below `2^32` (SPEC §5), so the excess `E`,
//! what donors give, and every share fit 32 bits. For the eight-lane types,
//! `T < SMALL_THRESHOLD = 2^20` (their callers check): `A ≤ 8T < 2^23`, the
//! pro-rata numerators `E·(T−m) < 2^52` are exact in `f64`, and the floor
//! of a correctly rounded quotient is exact whenever `num + A < 2^53` (a
//! non-integer quotient sits at least `1/A` below the next integer, more
//! than the rounding error `(q+1)·2^-53`); the same holds for `x / n`, and
//! `ab ≤ T < 2^31` compares as `i32`. `One` computes in `u64`, exact for
//! any `T` (its notes).
//!
//! The pro-rata quotient without a division per cell: `recip` is `1/A`
//! raised by `1 + 2^-50` and rounded, so `fl(num · recip)` is
//! `q·(1+8ε)(1+δ₁)(1+δ₂)` for the exact quotient `q = num/A`, `ε = 2^-53`,
//! `|δ| ≤ ε`: at least `q` and below `q·(1 + 11ε)`. Its floor is `⌊q⌋`
//! whenever `11·q·ε < 1/A`, the least distance from a non-integer `q` to
//! the next integer (for an integer `q`, whenever `11·q·ε < 1`): that is
//! `num < 2^53/11`, so for every `num < 2^49`, which holds when the excess
//! `E < 2^29` (`num = E·(T−m)`, `T < 2^20`). Past that the floor may be one
//! too many, and `floor_quotient` corrects it by the remainder's sign. Measured before these
//! kernels were explicit: an estimate through `1/A` with an integer
//! correction was slower in the lanes, since AVX2 has no 64-bit lane
//! multiply; so was an f32 variant for small masses, and so were all eight
//! hashes in vector lanes.
//!
//! The sorted rule without a sort: with `ab = T − m` for acceptors (0 for
//! donors), the greedy fill gives acceptor `l` exactly
//! `min(ab_l, max(0, E − P_l))`, where `P_l` is the absorbance of the
//! acceptors visited before it (smaller mass, or equal mass and smaller local
//! index): after visiting a set of acceptors with total absorbance `P`, what
//! is left of the excess is `max(0, E − P)`. `P_l` is a sum over the other
//! cells of `ab_k` masked by one comparison, the same in every lane (one
//! comparison per pair of cells serves both orders). When `E > A` that
//! formula fills every acceptor to `T`, and `⌊(E−A)/n⌋` plus the remainder
//! go on top, as SPEC §2 says; when `E ≤ A`, `E − A` saturates to 0 and adds
//! nothing. The property tests compare every path with the plain
//! reference (`tests/core/reference.rs`), and the unit tests of `lanes`
//! hold each eight-lane type to `One`.

use std::ops::{Add, BitAnd, BitOr, Sub};

#[cfg(doc)]
use crate::rule::SMALL_THRESHOLD;
use crate::rule::{Params, Rule};

/// What [`kernel`] computes in: lanes of unsigned integers holding cells'
/// masses and sums of them, one block per lane. `+` and `-` wrap (at the
/// lane's width); comparisons give all-ones for true and 0 for false,
/// which [`Arith::select`], `&` and [`Arith::bits`] take. Each
/// implementation says for which values its operations are exact; the
/// kernel stays within them.
pub(crate) trait Arith:
    Copy + Add<Output = Self> + Sub<Output = Self> + BitAnd<Output = Self> + BitOr<Output = Self>
{
    /// The lanes for exact products and quotients.
    type Wide: Copy;
    /// One lane, so one block: past the kernel's early return the block
    /// is active, and a lane's mask is the block's own condition.
    const SINGLE: bool = false;

    fn splat(x: u32) -> Self;
    fn min(self, o: Self) -> Self;
    fn max(self, o: Self) -> Self;
    /// `!self & o`.
    fn and_not(self, o: Self) -> Self;
    /// `self ≤ o`, unsigned.
    fn le(self, o: Self) -> Self;
    fn eq(self, o: Self) -> Self;
    /// `self > o`: exact for values below 2^31 (as signed `i32` in the
    /// eight-lane types, which need no more).
    fn gt_small(self, o: Self) -> Self;
    /// `a` where `mask`'s lane has its top bit set (a comparison's true),
    /// `b` elsewhere.
    fn select(mask: Self, a: Self, b: Self) -> Self;
    /// `self · o`, wrapping.
    fn mul_lo(self, o: Self) -> Self;
    /// `⌊self · a / 2^16⌋` for `a < 2^16` (exact: the product is below 2^48).
    fn mul_q16(self, a: u32) -> Self;
    /// Bit `j` is lane `j`'s top bit (a comparison's result).
    fn bits(self) -> u32;
    /// Each lane, exactly, as a wide lane.
    fn wide(self) -> Self::Wide;
    fn wide_mul(a: Self::Wide, b: Self::Wide) -> Self::Wide;
    /// `a / b`; the kernel divides only by an acceptor count `1..=8`, and
    /// takes the quotient's [`Arith::floor`].
    fn wide_div(a: Self::Wide, b: Self::Wide) -> Self::Wide;
    /// `⌊x⌋` of each lane, for `0 ≤ x < 2^32`.
    fn floor(x: Self::Wide) -> Self;
    /// What [`Arith::floor_quotient`] needs of `1 / d` (about `1 / d`).
    fn recip(d: Self::Wide) -> Self::Wide;
    /// `⌊num / den⌋` exactly, for the kernel's pro-rata numerators and
    /// absorbances (a quotient below 2^32), given `recip = Self::recip(den)`:
    /// no division per call (see `simd::Avx2`'s and `block::One`'s, which
    /// estimate and correct).
    fn floor_quotient(num: Self::Wide, den: Self::Wide, recip: Self::Wide) -> Self;
    /// [`Arith::floor_quotient`] for numerators below `2^49`, where the
    /// estimate through `recip` needs no correction (module notes); the
    /// same as it unless an implementation says otherwise.
    #[inline(always)]
    fn floor_quotient_small(num: Self::Wide, den: Self::Wide, recip: Self::Wide) -> Self {
        Self::floor_quotient(num, den, recip)
    }
    /// Per lane: `block_hash(seed, step, key) mod n` for `1 ≤ n ≤ 8` (`n`
    /// and `n_wide = n.wide()`), where `key` is the lane's block's key,
    /// derived from `key0` as the implementation documents: the rank of the
    /// acceptor that gets a block's remainder (SPEC §2).
    fn block_rank(seed: u64, step: u64, key0: u64, n: Self, n_wide: Self::Wide) -> Self;
}

/// The rule on one block per lane of `V`, `C` cells each, by local index:
/// `c[l]` lane `j` is cell `l` of lane `j`'s block, whose key
/// [`Arith::block_rank`] derives from `key0`. With `MASKED`, `member[l]` (all-ones or 0 per
/// lane) says which cells are members (non-members hold 0); without, every
/// cell is, and `member` is not read. Rewrites `c` and returns whether any
/// mass changed (`c` is untouched otherwise).
#[inline(always)]
pub(crate) fn kernel<V: Arith, const C: usize, const RULE: u8, const MASKED: bool>(
    p: &Params,
    step: u64,
    key0: u64,
    c: &mut [V; C],
    member: &[V; C],
) -> bool {
    let zero = V::splat(0);
    let t = V::splat(p.threshold);
    // `le[l]`: m ≤ T (non-members too: they hold 0); `acc[l]`: an acceptor.
    // Loops, not `array::from_fn`: its closure is a function of its own,
    // which LLVM may leave uninlined and so not compiled for the lanes'
    // instructions (`simd::run_on`).
    let mut le = [zero; C];
    let mut acc = [zero; C];
    for l in 0..C {
        le[l] = c[l].le(t);
        acc[l] = if MASKED { le[l] & member[l] } else { le[l] };
    }
    let (mut no_donor, mut some_acceptor, mut minus_n) = (le[0], acc[0], acc[0]);
    for l in 1..C {
        no_donor = no_donor & le[l];
        some_acceptor = some_acceptor | acc[l];
        minus_n = minus_n + acc[l];
    }
    // A lane moves only with a donor and an acceptor.
    let active = no_donor.and_not(some_acceptor);
    if active.bits() == 0 {
        return false;
    }
    let n = zero - minus_n;
    // Inactive lanes may have n = 0; 1 keeps their (unused) quotients finite.
    let n1 = n.max(V::splat(1));
    let n_wide = n1.wide();
    let mut out = [zero; C];
    let rem;
    let moved;
    if RULE == Rule::Arata as u8 || RULE == Rule::Bingham as u8 {
        let mut given = zero;
        for l in 0..C {
            let d =
                if RULE == Rule::Arata as u8 { le[l].and_not(c[l].mul_q16(p.alpha.q16())) } else { c[l].max(t) - t };
            given = given + d;
            out[l] = c[l] - d;
        }
        let share = V::floor(V::wide_div(given.wide(), n_wide));
        rem = given - share.mul_lo(n);
        for l in 0..C {
            out[l] = out[l] + (share & acc[l]);
        }
        // Arata's donors may give 0 (⌊m·a/2^16⌋ of a small mass);
        // Bingham's give `m − T > 0`.
        moved = if RULE == Rule::Arata as u8 { given.eq(zero).and_not(active) } else { active };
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
            // Exact (module notes). With A = 0
            // every ab is 0, so the pro-rata part adds nothing and the equal
            // share takes over; on a dense lattice that is rare, so its
            // division is skipped when no active lane needs it.
            let excess_wide = excess.wide();
            let absorbance_wide = absorbance.max(V::splat(1)).wide();
            let recip = V::recip(absorbance_wide);
            let none_absorb = absorbance.eq(zero) & active;
            let equal =
                if none_absorb.bits() != 0 { V::floor(V::wide_div(excess_wide, n_wide)) & none_absorb } else { zero };
            let mut placed = zero;
            // Every excess below 2^29 (on any real lattice): numerators
            // `E·(T−m) < 2^49`, whose quotients need no correction (module
            // notes). The loop is written twice so that the test is made
            // once per block group, not once per cell.
            if V::splat(1 << 29).le(excess).bits() == 0 {
                for l in 0..C {
                    let num = V::wide_mul(excess_wide, ab[l].wide());
                    let g = V::floor_quotient_small(num, absorbance_wide, recip) + (equal & acc[l]);
                    placed = placed + g;
                    out[l] = out[l] + g;
                }
            } else {
                for l in 0..C {
                    let num = V::wide_mul(excess_wide, ab[l].wide());
                    let g = V::floor_quotient(num, absorbance_wide, recip) + (equal & acc[l]);
                    placed = placed + g;
                    out[l] = out[l] + g;
                }
            }
            rem = excess - placed;
        } else {
            // Greedy fill without a sort (module notes). `ab ≤ T`, within
            // `gt_small`'s range (module notes); equal `ab` are equal
            // masses, except donors, whose `ab = 0` adds nothing and gains
            // nothing. For `k < l`, `k` comes first unless `ab_l > ab_k`.
            let mut before = [zero; C];
            for l in 1..C {
                for k in 0..l {
                    let l_first = ab[l].gt_small(ab[k]);
                    before[l] = before[l] + l_first.and_not(ab[k]);
                    before[k] = before[k] + (l_first & ab[l]);
                }
            }
            let over = excess.max(absorbance) - absorbance;
            let share = V::floor(V::wide_div(over.wide(), n_wide));
            rem = over - share.mul_lo(n);
            for l in 0..C {
                let fill = ab[l].min(excess.max(before[l]) - before[l]);
                out[l] = out[l] + fill + (share & acc[l]);
            }
        }
        moved = active;
    }
    if moved.bits() == 0 {
        return false;
    }
    // The remainder goes to the acceptor of rank `h mod n` in local-index
    // order: the one with `rank` acceptors before it. In the lanes, skipped
    // when no lane has one (sorted: only where `E > A`). For one block,
    // computed whether or not there is one (a zero remainder adds
    // nothing), except for sorted: on a dense lattice a remainder is a coin
    // toss, and a mispredicted branch costs more than the hash.
    let need = rem.eq(zero).and_not(active);
    let place = if V::SINGLE { RULE != Rule::Sorted as u8 || need.bits() != 0 } else { need.bits() != 0 };
    if place {
        let rank = V::block_rank(p.seed, step, key0, n1, n_wide);
        let rem = if V::SINGLE { rem } else { rem & need };
        let mut before = zero;
        for l in 0..C {
            out[l] = out[l] + (rem & acc[l] & before.eq(rank));
            before = before - acc[l];
        }
    }
    if V::SINGLE {
        // One block, active: what it computed is the block.
        *c = out;
    } else {
        for l in 0..C {
            c[l] = V::select(active, out[l], c[l]);
        }
    }
    true
}
