//! Properties: the fast core equals the plain reference on random lattices,
//! any block-aligned layer split gives the same bits, and SPEC §5 holds.

use clay_core::lattice::{Dims, Lattice};
use clay_core::rule::{AlphaQ16, Params, Rule};
use clay_core::step::{is_block_boundary, step, step_layers};
use proptest::prelude::*;

use crate::reference::reference_step;

/// A random lattice: odd and even sides, 1-wide ones, 2D and 3D, masses
/// around the threshold with a few large ones, some walls.
pub fn arb_lattice() -> impl Strategy<Value = (Lattice, u32)> {
    let sides = prop_oneof![
        (1usize..=12, 1usize..=12).prop_map(|(x, y)| vec![x, y]),
        (1usize..=6, 1usize..=6, 1usize..=6).prop_map(|(x, y, z)| vec![x, y, z]),
    ];
    (sides, 0u32..=200).prop_flat_map(|(sides, t)| {
        let n: usize = sides.iter().product();
        let cell = prop_oneof![
            6 => 0..=2 * t + 1,
            1 => Just(0u32),
            1 => 0u32..=100_000,
        ];
        (Just(sides), Just(t), prop::collection::vec(cell, n), prop::collection::vec(prop::bool::weighted(0.15), n))
            .prop_map(|(sides, t, mut mass, walls)| {
                for (m, &w) in mass.iter_mut().zip(&walls) {
                    if w {
                        *m = 0;
                    }
                }
                let walls = walls.into_iter().map(u8::from).collect();
                (Lattice::from_parts(Dims::from_sides(&sides).unwrap(), mass, Some(walls)).unwrap(), t)
            })
    })
}

pub fn arb_params(t: u32) -> impl Strategy<Value = Params> {
    (0u32..4, 1u32..=65535, any::<u64>()).prop_map(move |(r, a, seed)| {
        Params::new(Rule::from_number(r).unwrap(), t).with_alpha(AlphaQ16::new(a).unwrap()).with_seed(seed)
    })
}

fn arb_case() -> impl Strategy<Value = (Lattice, Params, u64, u64)> {
    arb_lattice().prop_flat_map(|(l, t)| (Just(l), arb_params(t), 0u64..1000, 1u64..6))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn fast_core_equals_the_reference((lattice, p, start, steps) in arb_case()) {
        let mut fast = lattice.clone();
        let mut slow = lattice.clone();
        for s in start..start + steps {
            step(&mut fast, &p, s);
            let next = reference_step(&slow, &p, s);
            slow = Lattice::from_parts(slow.dims(), next, Some(slow.obstacle_flags())).unwrap();
            prop_assert_eq!(fast.mass(), slow.mass(), "rule {} step {}", p.rule, s);
        }
    }

    #[test]
    fn steps_conserve_mass_and_keep_obstacles_empty((lattice, p, start, steps) in arb_case()) {
        let mut l = lattice.clone();
        for s in start..start + steps {
            step(&mut l, &p, s);
            prop_assert_eq!(l.total_mass(), lattice.total_mass());
            for i in 0..l.mass().len() {
                if l.is_obstacle(i) {
                    prop_assert_eq!(l.mass()[i], 0);
                }
            }
        }
    }

    #[test]
    fn any_block_aligned_layer_split_gives_the_same_bits(
        (lattice, p, s, _) in arb_case(),
        cuts in prop::collection::vec(any::<prop::sample::Index>(), 0..4),
    ) {
        let dims = lattice.dims();
        let o = (s & 1) as usize;
        let mut bounds: Vec<usize> = cuts.iter().map(|c| c.index(dims.layers() + 1)).filter(|&v| is_block_boundary(&dims, o, v)).collect();
        bounds.extend([0, dims.layers()]);
        bounds.sort();
        bounds.dedup();
        let mut whole = lattice.clone();
        step(&mut whole, &p, s);
        let mut split = lattice.clone();
        let ll = dims.layer_len();
        let (mass, owner) = split.parts_mut();
        for w in bounds.windows(2) {
            let r = w[0] * ll..w[1] * ll;
            step_layers(&dims, &p, s, &mut mass[r.clone()], &owner[r], w[0]);
        }
        prop_assert_eq!(whole.mass(), split.mass());
    }
}

/// Large thresholds and masses take the single-block path (the lane groups
/// stop at T = 2^20), below 2^52 through its exact `f64` quotient.
fn arb_large_case() -> impl Strategy<Value = (Lattice, Params, u64)> {
    let sides = prop_oneof![
        (2usize..=5, 2usize..=5).prop_map(|(x, y)| vec![x, y]),
        (2usize..=3, 2usize..=3, 2usize..=3).prop_map(|(x, y, z)| vec![x, y, z]),
    ];
    (sides, (1u32 << 19)..(1u32 << 25)).prop_flat_map(|(sides, t)| {
        let n: usize = sides.iter().product();
        // Keep the total under 2^32: at most 27 cells of at most 2T + 1 < 2^26.
        (Just(sides), prop::collection::vec(0..=2 * t + 1, n), arb_params(t), 0u64..100).prop_map(
            |(sides, mass, p, s)| (Lattice::from_parts(Dims::from_sides(&sides).unwrap(), mass, None).unwrap(), p, s),
        )
    })
}

/// Thresholds from 2^25 up to `u32::MAX − 1`, where only a few cells can
/// be donors under a total below 2^32: the single-block lane's `u64` sums
/// and products at their widest, and its integer pro-rata quotient.
fn arb_huge_case() -> impl Strategy<Value = (Lattice, Params, u64)> {
    let sides = prop_oneof![
        (2usize..=4, 2usize..=4).prop_map(|(x, y)| vec![x, y]),
        Just(vec![2usize, 2, 2]),
        Just(vec![3usize, 2, 2]),
    ];
    (sides, (1u32 << 25)..u32::MAX, any::<u64>()).prop_flat_map(|(sides, t, z0)| {
        let n: usize = sides.iter().product();
        // The total stays below 2^32: each cell takes from what is left, a
        // quarter of them heavier than T where that is still possible.
        let mut left = u32::MAX as u64 - 1;
        let mut z = z0;
        let mass: Vec<u32> = (0..n)
            .map(|_| {
                z = clay_core::rule::splitmix64(z);
                let m =
                    if z % 4 == 0 { t as u64 + 1 + (z >> 8) % (t as u64 / 2 + 1) } else { (z >> 8) % (t as u64 + 1) };
                let m = m.min(left);
                left -= m;
                m as u32
            })
            .collect();
        let lattice = Lattice::from_parts(Dims::from_sides(&sides).unwrap(), mass, None).unwrap();
        (Just(lattice), arb_params(t), 0u64..100)
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn fast_core_equals_the_reference_for_large_thresholds((lattice, p, s) in arb_large_case()) {
        let mut fast = lattice.clone();
        step(&mut fast, &p, s);
        prop_assert_eq!(fast.mass(), &reference_step(&lattice, &p, s)[..], "rule {}", p.rule);
    }

    #[test]
    fn fast_core_equals_the_reference_for_huge_thresholds((lattice, p, s) in arb_huge_case()) {
        let mut fast = lattice.clone();
        step(&mut fast, &p, s);
        prop_assert_eq!(fast.mass(), &reference_step(&lattice, &p, s)[..], "rule {}", p.rule);
    }

    /// Wide 2D lattices exercise the 8-lane kernel with walls, clipped ends
    /// and both offsets.
    #[test]
    fn lane_kernel_equals_the_reference(
        nx in 16usize..=40, ny in 1usize..=5, t in 0u32..=300,
        seed in any::<u64>(), s in 0u64..4, wall_every in 0usize..40,
        rule in 0u32..4,
    ) {
        let dims = Dims::new2(nx, ny).unwrap();
        let mut z = seed;
        let mut walls = vec![0u8; dims.len()];
        let mass = (0..dims.len()).map(|i| {
            z = clay_core::rule::splitmix64(z);
            if wall_every > 0 && i % (wall_every + 7) == 3 { walls[i] = 1; 0 } else { (z % (2 * t as u64 + 2)) as u32 }
        }).collect();
        let lattice = Lattice::from_parts(dims, mass, Some(walls)).unwrap();
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed);
        let mut fast = lattice.clone();
        step(&mut fast, &p, s);
        prop_assert_eq!(fast.mass(), &reference_step(&lattice, &p, s)[..]);
    }
}

/// A lattice of the given sides with masses drawn by `cell` from a
/// splitmix64 stream, and a wall at every `wall_every + 7`-th cell
/// (none when `wall_every` is 0).
fn drawn_lattice(sides: &[usize], seed: u64, wall_every: usize, mut cell: impl FnMut(u64) -> u32) -> Lattice {
    let dims = Dims::from_sides(sides).unwrap();
    let mut z = seed;
    let mut walls = vec![0u8; dims.len()];
    let mass = (0..dims.len())
        .map(|i| {
            z = clay_core::rule::splitmix64(z);
            if wall_every > 0 && i % (wall_every + 7) == 3 {
                walls[i] = 1;
                0
            } else {
                cell(z)
            }
        })
        .collect();
    Lattice::from_parts(dims, mass, Some(walls)).unwrap()
}

fn one_step_equals_the_reference(lattice: &Lattice, p: &Params, s: u64) -> Result<(), TestCaseError> {
    let mut fast = lattice.clone();
    step(&mut fast, p, s);
    prop_assert_eq!(fast.mass(), &reference_step(lattice, p, s)[..], "rule {} T {} step {}", p.rule, p.threshold, s);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// Wide 3D lattices exercise the 3D lane kernel (8 cells a block) with
    /// walls, clipped ends in every axis, 1-wide sides and both offsets.
    #[test]
    fn lane_kernel_3d_equals_the_reference(
        nx in 16usize..=40, ny in 1usize..=5, nz in 1usize..=5, t in 0u32..=300,
        seed in any::<u64>(), s in 0u64..4, walls in any::<bool>(), wall_every in 0usize..40,
        rule in 0u32..4, alpha in 1u32..=65535,
    ) {
        // Half the cases wall-free: a segment with a wall leaves the lanes.
        let wall_every = if walls { wall_every } else { 0 };
        let lattice = drawn_lattice(&[nx, ny, nz], seed, wall_every, |z| (z % (2 * t as u64 + 2)) as u32);
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed).with_alpha(AlphaQ16::new(alpha).unwrap());
        one_step_equals_the_reference(&lattice, &p, s)?;
    }

    /// Thresholds just under the lane kernels' limit (2^20) and a few huge
    /// masses: the lanes' u32 sums, the sorted fill's i32 comparisons and
    /// Arata's split Q16 product at their widest, 2D and 3D.
    #[test]
    fn lane_kernels_equal_the_reference_near_their_limits(
        nx in 16usize..=40, ny in 1usize..=4, nz in 0usize..=4,
        t in (1u32 << 19)..(1u32 << 20), seed in any::<u64>(), s in 0u64..4,
        rule in 0u32..4, alpha in 1u32..=65535,
    ) {
        let sides: Vec<usize> = if nz == 0 { vec![nx, ny] } else { vec![nx, ny, nz] };
        // At most 640 cells: masses below 2^22 keep the total under 2^32.
        let lattice = drawn_lattice(&sides, seed, 0, |z| match z % 16 {
            0 => ((z >> 8) % (1 << 22)) as u32,
            1 => t,
            _ => ((z >> 8) % (2 * t as u64 + 2)) as u32,
        });
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed).with_alpha(AlphaQ16::new(alpha).unwrap());
        one_step_equals_the_reference(&lattice, &p, s)?;
    }

    /// The sorted rule with many equal masses: the fill order's ties go by
    /// local index, in the lane kernels (wide sides), the full-block kernel
    /// (walls nearby) and the general path, 2D and 3D, small and large T.
    #[test]
    fn sorted_ties_equal_the_reference(
        nx in 1usize..=36, ny in 1usize..=5, nz in 0usize..=4,
        small_t in 1u32..=12, large in any::<bool>(), seed in any::<u64>(), s in 0u64..4,
        walls in any::<bool>(), wall_every in 0usize..40,
    ) {
        let wall_every = if walls { wall_every } else { 0 };
        let t = if large { (1 << 20) + small_t } else { small_t };
        let sides: Vec<usize> = if nz == 0 { vec![nx, ny] } else { vec![nx, ny, nz] };
        let levels = [0, 1, t / 2, t - 1, t, t + 1, t + t / 2, 2 * t];
        let lattice = drawn_lattice(&sides, seed, wall_every, |z| levels[(z % 8) as usize]);
        one_step_equals_the_reference(&lattice, &Params::new(Rule::Sorted, t).with_seed(seed), s)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// The masked lane groups: rows long enough for several segments, a few
    /// walls (a segment with one leaves the plain groups), short runs at
    /// the line's end, clipped rows and 1-cell-wide blocks at both ends, both
    /// offsets, every rule, thresholds up to just under the lanes' limit.
    #[test]
    fn masked_lane_groups_equal_the_reference(
        nx in 17usize..=90, ny in 1usize..=4, nz in 0usize..=3,
        t in prop_oneof![0u32..=300, (1u32 << 19)..(1u32 << 20)],
        seed in any::<u64>(), s in 0u64..4, wall_every in prop_oneof![Just(0usize), 20usize..200],
        rule in 0u32..4, alpha in 1u32..=65535,
    ) {
        let sides: Vec<usize> = if nz == 0 { vec![nx, ny] } else { vec![nx, ny, nz] };
        let lattice = drawn_lattice(&sides, seed, wall_every, |z| (z % (2 * t as u64 + 2)) as u32);
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed).with_alpha(AlphaQ16::new(alpha).unwrap());
        one_step_equals_the_reference(&lattice, &p, s)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    /// The explicit-lane kernels (`simd`, `lanes`) at their edges: the
    /// threshold just under the lanes' limit and at it (where every block
    /// leaves the lanes), heavy cells beside light ones (pro-rata quotients
    /// of large numerators, remainders in most blocks), rows of several
    /// segments, clipped ends, walls or none, both parities, every rule,
    /// 2D and 3D.
    #[test]
    fn lane_kernels_equal_the_reference_at_the_threshold_limit(
        nx in 16usize..=70, ny in 1usize..=4, nz in 0usize..=3,
        t in prop_oneof![Just((1u32 << 20) - 1), Just(1u32 << 20), 0u32..=4],
        heavy in 0u64..8, seed in any::<u64>(), s in 0u64..4,
        wall_every in prop_oneof![Just(0usize), 20usize..120],
        rule in 0u32..4, alpha in 1u32..=65535,
    ) {
        let sides: Vec<usize> = if nz == 0 { vec![nx, ny] } else { vec![nx, ny, nz] };
        // At most 840 cells below 2^22: the total stays under 2^32.
        let lattice = drawn_lattice(&sides, seed, wall_every, |z| {
            if z % 8 < heavy { ((z >> 8) % (1 << 22)) as u32 } else { ((z >> 8) % (2 * t as u64 + 2)) as u32 }
        });
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed).with_alpha(AlphaQ16::new(alpha).unwrap());
        one_step_equals_the_reference(&lattice, &p, s)?;
    }
}
