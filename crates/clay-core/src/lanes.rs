//! Eight blocks at once, one per SIMD lane: the dense-lattice walk.
//!
//! A group is 8 consecutive blocks of one block line: 16 cells of each of
//! its rows (2 rows in 2D, 4 in 3D; row `r = dy + 2·dz`). Each row is dealt
//! into its blocks' even and odd cells ([`Lanes::deal`]), which gives `C`
//! vectors by local index (`c[l]` lane `j` = cell `l` of the `j`-th block
//! in `simd::DEAL_ORDER`; `C = 4` in 2D, 8 in 3D), and the rule
//! ([`kernel`], `crate::kernel`) runs on them, one vector operation per
//! step of its arithmetic: AVX-512 or AVX2 instructions where the CPU and
//! the build have them (`crate::simd`), plain arrays elsewhere.
//! [`group8`] runs it on full, free
//! blocks read from and written to the lattice, [`group8_masked`] on any 8
//! blocks (clipped, holding walls, or fewer): a member mask per cell takes
//! non-members out of the acceptor and donor counts, so that only a
//! segment's last lone block and thresholds of
//! [`crate::rule::SMALL_THRESHOLD`] (`2^20`) and more leave the lanes (the
//! kernel's exactness in the lanes needs `T` below it: `crate::kernel`).

use crate::kernel::kernel;
use crate::rule::Params;
pub(crate) use crate::simd::LANES;
use crate::simd::Lanes;

/// Cells of one row of a group: two per block.
const ROW: usize = 2 * LANES;

/// Runs the rule on 8 full, free blocks in `mass`: the group's `R` rows
/// (`R` = 2 in 2D, 4 in 3D, `C = 2R`) are the 16 cells from each of
/// `starts`, in increasing local-index order; block `j`'s key is
/// `key0 + 2j`. Returns whether any mass changed.
#[inline(always)]
pub(crate) fn group8<V: Lanes, const R: usize, const C: usize, const RULE: u8>(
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
pub(crate) fn group8_masked<V: Lanes, const S: usize, const C: usize, const RULE: u8>(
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::block::{MAX_MEMBERS, redistribute};
    use crate::rule::{AlphaQ16, Rule, SMALL_THRESHOLD, splitmix64};
    use crate::simd::{LaneWork, Portable};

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
                Rule::Arata => group8::<V, R, C, { Rule::Arata as u8 }>,
                Rule::Bingham => group8::<V, R, C, { Rule::Bingham as u8 }>,
                Rule::Sorted => group8::<V, R, C, { Rule::Sorted as u8 }>,
                Rule::Prorata => group8::<V, R, C, { Rule::Prorata as u8 }>,
            }(&p, step, key0, &mut mass, &starts);
            let mut want = before.clone();
            for b in 0..LANES {
                let mut m = [0u32; MAX_MEMBERS];
                for l in 0..C {
                    m[l] = before[(l >> 1) * ROW + 2 * b + (l & 1)];
                }
                redistribute(&p, step, key0 + 2 * b as u64, &mut m, C);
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
                Rule::Arata => group8_masked::<V, S, C, { Rule::Arata as u8 }>,
                Rule::Bingham => group8_masked::<V, S, C, { Rule::Bingham as u8 }>,
                Rule::Sorted => group8_masked::<V, S, C, { Rule::Sorted as u8 }>,
                Rule::Prorata => group8_masked::<V, S, C, { Rule::Prorata as u8 }>,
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
                redistribute(&p, step, key0 + 2 * b as u64, &mut m, count);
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

    /// The four checks on one lane type.
    struct AllGroups;

    impl LaneWork for AllGroups {
        type Output = ();
        fn run<V: Lanes>(self) {
            full_groups_equal_redistribute::<V, 2, 4>();
            full_groups_equal_redistribute::<V, 4, 8>();
            masked_groups_equal_redistribute::<V, 2, 4>();
            masked_groups_equal_redistribute::<V, 4, 8>();
        }
    }

    #[test]
    fn portable_lanes_equal_redistribute() {
        AllGroups.run::<Portable>();
    }

    #[test]
    fn native_and_avx512_lanes_equal_redistribute() {
        for kind in crate::simd::kinds_to_test() {
            crate::simd::run_on(kind, AllGroups);
        }
    }
}
