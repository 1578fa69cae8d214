//! Eight blocks at once, one per SIMD lane: the dense-lattice kernels.
//!
//! A group is 8 consecutive blocks of one block line: 16 cells of each of
//! its rows (2 rows in 2D, 4 in 3D; row `r = dy + 2·dz`). Each row is dealt
//! into its blocks' even and odd cells ([`Lanes::deal`]), which gives `C`
//! vectors by local index (`c[l]` lane `j` = cell `l` of the `j`-th block
//! in `simd::DEAL_ORDER`; `C = 4` in 2D, 8 in 3D), and every step of the rule is
//! one vector operation on them, written against [`Lanes`] (`crate::simd`):
//! AVX2 instructions where the build has them, plain arrays elsewhere. Only
//! the hash that places a remainder is scalar, for the lanes that have one.
//! [`kernel`] holds the four rules once, generic in the cell count `C` and
//! the vector type; [`group8`] runs it on full, free blocks read from and
//! written to the lattice, [`group8_masked`] on any 8 blocks (clipped,
//! holding walls, or fewer): a member mask per cell takes non-members out of
//! the acceptor and donor counts, so that only a segment's last lone block
//! and thresholds of [`crate::rule::SMALL_THRESHOLD`] (`2^20`) and more
//! leave the lanes.
//!
//! Exactness. With `T < SMALL_THRESHOLD = 2^20` (the caller checks) and a
//! total mass below `2^32`: `E`, `A` fit `u32` (`A ≤ 8T < 2^23`); pro-rata
//! numerators `E·(T−m) < 2^52` are exact in `f64`, and the floor of a correctly rounded
//! quotient is exact whenever `num + A < 2^53` (a non-integer quotient sits
//! at least `1/A` below the next integer, more than the rounding error
//! `(q+1)·2^-53`). The same holds for `x / n`. Measured before these
//! kernels were explicit: an estimate through `1/A` with an integer
//! correction was slower, since AVX2 has no 64-bit lane multiply; so was an
//! f32 variant for small masses, and so were all eight hashes in vector
//! lanes.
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
//! nothing. The property tests compare these kernels with the plain
//! reference, and the tests below compare both vector types with the
//! per-block `block::redistribute`.

use crate::rule::{Params, Rule};
pub(crate) use crate::simd::LANES;
use crate::simd::{Lanes, Native};

/// Cells of one row of a group: two per block.
const ROW: usize = 2 * LANES;

/// Runs the rule on 8 full, free blocks in `mass`: the group's `R` rows
/// (`R` = 2 in 2D, 4 in 3D, `C = 2R`) are the 16 cells from each of
/// `starts`, in increasing local-index order; block `j`'s key is
/// `key0 + 2j`. Returns whether any mass changed.
#[inline(always)]
pub(crate) fn group8<const R: usize, const C: usize, const RULE: u8>(
    p: &Params,
    step: u64,
    key0: u64,
    mass: &mut [u32],
    starts: &[usize; R],
) -> bool {
    group8_on::<Native, R, C, RULE>(p, step, key0, mass, starts)
}

#[inline(always)]
fn group8_on<V: Lanes, const R: usize, const C: usize, const RULE: u8>(
    p: &Params,
    step: u64,
    key0: u64,
    mass: &mut [u32],
    starts: &[usize; R],
) -> bool {
    debug_assert_eq!(C, 2 * R);
    let mut c = [V::splat(0); C];
    for (r, &s) in starts.iter().enumerate() {
        (c[2 * r], c[2 * r + 1]) = V::deal(mass[s..s + ROW].try_into().expect("16 cells"));
    }
    if !kernel::<V, C, RULE, false>(p, step, key0, &mut c, &[V::splat(u32::MAX); C]) {
        return false;
    }
    for (r, &s) in starts.iter().enumerate() {
        V::interleave(c[2 * r], c[2 * r + 1], (&mut mass[s..s + ROW]).try_into().expect("16 cells"));
    }
    true
}

/// Runs the rule on up to 8 blocks of any shape: clipped by the lattice's
/// ends, holding obstacles, or fewer than 8. `rows[s]` holds 16 cells of
/// the block line's row slot `s` (`S` = 2 slots in 2D, 4 in 3D, `C = 2S`),
/// `member[s][i]` is `u32::MAX` where that cell is a member (in the lattice
/// and free) and 0 elsewhere; a non-member holds mass 0, and the kernel
/// leaves it 0. A clipped block keeps its present rows in their order (slots
/// `0..`), so its members keep their order of local index, which is all the
/// rules use of it. Block `j`'s key is `key0 + 2j` (the caller starts a
/// group at a block's first column, never outside the lattice). Returns
/// whether any mass changed (`rows` is untouched otherwise).
#[inline(always)]
pub(crate) fn group8_masked<const S: usize, const C: usize, const RULE: u8>(
    p: &Params,
    step: u64,
    key0: u64,
    rows: &mut [[u32; ROW]; S],
    member: &[[u32; ROW]; S],
) -> bool {
    group8_masked_on::<Native, S, C, RULE>(p, step, key0, rows, member)
}

#[inline(always)]
fn group8_masked_on<V: Lanes, const S: usize, const C: usize, const RULE: u8>(
    p: &Params,
    step: u64,
    key0: u64,
    rows: &mut [[u32; ROW]; S],
    member: &[[u32; ROW]; S],
) -> bool {
    debug_assert_eq!(C, 2 * S);
    let mut c = [V::splat(0); C];
    let mut mc = [V::splat(0); C];
    for s in 0..S {
        (c[2 * s], c[2 * s + 1]) = V::deal(&rows[s]);
        (mc[2 * s], mc[2 * s + 1]) = V::deal(&member[s]);
    }
    if !kernel::<V, C, RULE, true>(p, step, key0, &mut c, &mc) {
        return false;
    }
    for s in 0..S {
        V::interleave(c[2 * s], c[2 * s + 1], &mut rows[s]);
    }
    true
}

/// The rule on 8 blocks of `C` cells, dealt by local index: `c[l]` lane `j`
/// is cell `l` of block `DEAL_ORDER[j]`, whose key is
/// `key0 + 2·DEAL_ORDER[j]`. With `MASKED`, `member[l]` (all-ones or 0 per
/// lane) says which cells are members (non-members hold 0); without, every
/// cell is, and `member` is not read. Rewrites `c` and returns whether any
/// mass changed (`c` is untouched otherwise).
#[inline(always)]
fn kernel<V: Lanes, const C: usize, const RULE: u8, const MASKED: bool>(
    p: &Params,
    step: u64,
    key0: u64,
    c: &mut [V; C],
    member: &[V; C],
) -> bool {
    let zero = V::splat(0);
    let t = V::splat(p.threshold);
    // `le[l]`: m ≤ T (non-members too: they hold 0); `acc[l]`: an acceptor.
    let le: [V; C] = std::array::from_fn(|l| c[l].le(t));
    let acc: [V; C] = std::array::from_fn(|l| if MASKED { le[l] & member[l] } else { le[l] });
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
        // Arata's donors may give 0 (⌊m·a/2^16⌋ of a small mass).
        moved = given.eq(zero).and_not(active);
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
            // Exact: E·ab < 2^52 and A < 2^23 (module notes). With A = 0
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
            for l in 0..C {
                let num = V::wide_mul(excess_wide, ab[l].wide());
                let g = V::floor_quotient(num, absorbance_wide, recip) + (equal & acc[l]);
                placed = placed + g;
                out[l] = out[l] + g;
            }
            rem = excess - placed;
        } else {
            // Greedy fill without a sort (module notes). `ab < 2^20`
            // (`SMALL_THRESHOLD`), so it compares as i32; equal `ab` are
            // equal masses, except donors, whose `ab = 0` adds nothing and
            // gains nothing. For `k < l`,
            // `k` comes first unless `ab_l > ab_k`.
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
    // order: the one with `rank` acceptors before it. Skipped when no lane
    // has one (sorted: only where `E > A`).
    let need = rem.eq(zero).and_not(active);
    if need.bits() != 0 {
        let rank = V::block_rank(p.seed, step, key0, n1, n_wide);
        let rem = rem & need;
        let mut before = zero;
        for l in 0..C {
            out[l] = out[l] + (rem & acc[l] & before.eq(rank));
            before = before - acc[l];
        }
    }
    for l in 0..C {
        c[l] = V::select(active, out[l], c[l]);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{MAX_MEMBERS, redistribute};
    use crate::rule::{AlphaQ16, SMALL_THRESHOLD, block_hash, splitmix64};
    use crate::simd::Portable;

    /// Masses around `t` with a few far above it and some equal ones.
    fn draw(z: &mut u64, t: u32) -> u32 {
        *z = splitmix64(*z);
        match *z % 16 {
            0 => t,
            1 => 0,
            2 => ((*z >> 20) % (1 << 22)) as u32,
            _ => ((*z >> 20) % (2 * t as u64 + 2)) as u32,
        }
    }

    /// Every rule on random groups of `R` full rows of 16 cells, for one
    /// vector type: each block must get `block::redistribute`'s bits, and
    /// the return value must say whether any did change.
    fn full_groups_equal_redistribute<V: Lanes, const R: usize, const C: usize>() {
        let mut z = 11u64;
        for case in 0..3000 {
            let t = [0, 1, 3, 100, 1000, SMALL_THRESHOLD - 1][case % 6];
            let rule = Rule::ALL[case / 6 % 4];
            z = splitmix64(z);
            let p = Params::new(rule, t).with_seed(z).with_alpha(AlphaQ16::new(1 + (z >> 48) as u32 % 65535).unwrap());
            let (step, key0) = (z % 7, (z >> 8) % 1000);
            let mut mass = vec![0u32; R * ROW];
            mass.iter_mut().for_each(|m| *m = draw(&mut z, t));
            let before = mass.clone();
            let starts: [usize; R] = std::array::from_fn(|r| r * ROW);
            let changed = match rule {
                Rule::Arata => group8_on::<V, R, C, { Rule::Arata as u8 }>,
                Rule::Bingham => group8_on::<V, R, C, { Rule::Bingham as u8 }>,
                Rule::Sorted => group8_on::<V, R, C, { Rule::Sorted as u8 }>,
                Rule::Prorata => group8_on::<V, R, C, { Rule::Prorata as u8 }>,
            }(&p, step, key0, &mut mass, &starts);
            let mut want = before.clone();
            for b in 0..LANES {
                let mut m = [0u32; MAX_MEMBERS];
                for l in 0..C {
                    m[l] = before[(l >> 1) * ROW + 2 * b + (l & 1)];
                }
                redistribute(&p, &mut m, C, || block_hash(p.seed, step, key0 + 2 * b as u64));
                for l in 0..C {
                    want[(l >> 1) * ROW + 2 * b + (l & 1)] = m[l];
                }
            }
            assert_eq!(mass, want, "case {case}: {rule} T {t}");
            assert_eq!(changed, mass != before, "case {case}: {rule} T {t}");
        }
    }

    /// The masked group with random members (non-members hold 0), one
    /// vector type, against `redistribute` on each block's members.
    fn masked_groups_equal_redistribute<V: Lanes, const S: usize, const C: usize>() {
        let mut z = 5u64;
        for case in 0..3000 {
            let t = [0, 2, 100, SMALL_THRESHOLD - 1][case % 4];
            let rule = Rule::ALL[case / 4 % 4];
            z = splitmix64(z);
            let p = Params::new(rule, t).with_seed(z).with_alpha(AlphaQ16::new(1 + (z >> 48) as u32 % 65535).unwrap());
            let (step, key0) = (z % 7, (z >> 8) % 1000);
            let mut rows = [[0u32; ROW]; S];
            let mut member = [[0u32; ROW]; S];
            for s in 0..S {
                for i in 0..ROW {
                    z = splitmix64(z);
                    if !z.is_multiple_of(5) {
                        member[s][i] = u32::MAX;
                        rows[s][i] = draw(&mut z, t);
                    }
                }
            }
            let before = rows;
            let f = match rule {
                Rule::Arata => group8_masked_on::<V, S, C, { Rule::Arata as u8 }>,
                Rule::Bingham => group8_masked_on::<V, S, C, { Rule::Bingham as u8 }>,
                Rule::Sorted => group8_masked_on::<V, S, C, { Rule::Sorted as u8 }>,
                Rule::Prorata => group8_masked_on::<V, S, C, { Rule::Prorata as u8 }>,
            };
            if !f(&p, step, key0, &mut rows, &member) {
                assert_eq!(rows, before, "case {case}: unchanged when it says so");
            }
            for b in 0..LANES {
                let mut m = [0u32; MAX_MEMBERS];
                let mut at = [(0, 0); MAX_MEMBERS];
                let mut count = 0;
                for l in 0..C {
                    let (s, col) = (l >> 1, 2 * b + (l & 1));
                    if member[s][col] != 0 {
                        (m[count], at[count]) = (before[s][col], (s, col));
                        count += 1;
                    }
                }
                redistribute(&p, &mut m, count, || block_hash(p.seed, step, key0 + 2 * b as u64));
                for k in 0..count {
                    assert_eq!(rows[at[k].0][at[k].1], m[k], "case {case}: {rule} T {t} block {b}");
                }
            }
            for s in 0..S {
                for i in 0..ROW {
                    if member[s][i] == 0 {
                        assert_eq!(rows[s][i], 0, "case {case}: a non-member stays 0");
                    }
                }
            }
        }
    }

    #[test]
    fn portable_lanes_equal_redistribute() {
        full_groups_equal_redistribute::<Portable, 2, 4>();
        full_groups_equal_redistribute::<Portable, 4, 8>();
        masked_groups_equal_redistribute::<Portable, 2, 4>();
        masked_groups_equal_redistribute::<Portable, 4, 8>();
    }

    #[test]
    fn native_lanes_equal_redistribute() {
        full_groups_equal_redistribute::<Native, 2, 4>();
        full_groups_equal_redistribute::<Native, 4, 8>();
        masked_groups_equal_redistribute::<Native, 2, 4>();
        masked_groups_equal_redistribute::<Native, 4, 8>();
    }
}
