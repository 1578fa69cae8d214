//! Quiet lines skipped between steps (`step::Activity`): the same bits as
//! the stateless steps and the plain reference, with writes from outside
//! the automaton between steps (told to the activity), any block-aligned
//! layer split changing from step to step, walls, odd sides, both parities.

use clay_core::lattice::{Dims, Lattice};
use clay_core::rule::Params;
use clay_core::step::{Activity, is_block_boundary, step, step_layers_tracked, step_tracked};
use proptest::prelude::*;

use crate::props::arb_params;
use crate::reference::reference_step;

/// A mostly settled lattice: cells at or below `t` with a few hot spots, so
/// that lines turn quiet and wake again. Odd and 1-wide sides, 2D and 3D.
fn arb_settling() -> impl Strategy<Value = (Lattice, u32)> {
    let sides = prop_oneof![
        (1usize..=40, 1usize..=40).prop_map(|(x, y)| vec![x, y]),
        (1usize..=9, 1usize..=9, 1usize..=12).prop_map(|(x, y, z)| vec![x, y, z]),
    ];
    arb_lattice(sides.boxed(), (0u32..=120).boxed(), Just(Mix { cold: 12, hot: 1, heat: 4, walls: 0.08 }).boxed())
}

/// Rows longer than a donor map's 64-bit word, odd and even: lines that
/// cross map words. Hot cells rare and very hot (a few spreading spots:
/// the mapped walk, lane groups among them), or common (the whole-line
/// walk, and lines switching between the two as they settle). Thresholds
/// small, or from 2^20 on (where the walk leaves the lanes), with rare hot
/// cells there so that the total stays below 2^32.
fn arb_wide() -> impl Strategy<Value = (Lattice, u32)> {
    let sides = || {
        prop_oneof![
            (60usize..=200, 1usize..=10).prop_map(|(x, y)| vec![x, y]),
            (60usize..=140, 1usize..=4, 1usize..=4).prop_map(|(x, y, z)| vec![x, y, z]),
        ]
        .boxed()
    };
    let sparse = |walls| Mix { cold: 400, hot: 1, heat: 60, walls };
    let mix = prop_oneof![
        Just(sparse(0.0)),
        Just(sparse(0.01)),
        Just(Mix { cold: 12, hot: 3, heat: 4, walls: 0.0 }),
        Just(Mix { cold: 12, hot: 12, heat: 4, walls: 0.08 }),
    ];
    let large = prop_oneof![Just(sparse(0.0)), Just(sparse(0.01))];
    prop_oneof![
        4 => arb_lattice(sides(), (0u32..=120).boxed(), mix.boxed()),
        1 => arb_lattice(sides(), ((1u32 << 20)..(1 << 20) + 200).boxed(), large.boxed()),
    ]
}

/// What a random lattice is made of: cells at or below `t` (weight
/// `cold`), above it up to `heat · t + 8` (weight `hot`), empty (weight
/// 1); walls with probability `walls`.
#[derive(Clone, Copy, Debug)]
struct Mix {
    cold: u32,
    hot: u32,
    heat: u32,
    walls: f64,
}

fn arb_lattice(
    sides: BoxedStrategy<Vec<usize>>,
    threshold: BoxedStrategy<u32>,
    mix: BoxedStrategy<Mix>,
) -> BoxedStrategy<(Lattice, u32)> {
    (sides, threshold, mix)
        .prop_flat_map(|(sides, t, mix)| {
            let n: usize = sides.iter().product();
            let cell = prop_oneof![
                mix.cold => 0..=t,
                mix.hot => t..=mix.heat * t + 8,
                1 => Just(0u32),
            ];
            let walls = mix.walls;
            (
                Just(sides),
                Just(t),
                prop::collection::vec(cell, n),
                prop::collection::vec(prop::bool::weighted(walls), n),
            )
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
        .boxed()
}

/// A write from outside the automaton between steps: at cell `cell % len`,
/// 0 sets a mass, 1 puts a wall, 2 takes a wall away.
#[derive(Clone, Debug)]
struct Write {
    before_step: usize,
    cell: usize,
    kind: u8,
    mass: u32,
}

fn arb_writes() -> impl Strategy<Value = Vec<Write>> {
    prop::collection::vec(
        (0usize..40, any::<usize>(), 0u8..3, 0u32..=500).prop_map(|(before_step, cell, kind, mass)| Write {
            before_step,
            cell,
            kind,
            mass,
        }),
        0..8,
    )
}

/// Applies `w` to `lattice`; returns the linear index written.
fn apply(lattice: &Lattice, w: &Write) -> (Lattice, usize) {
    let dims = lattice.dims();
    let i = w.cell % dims.len();
    let mut mass = lattice.mass().to_vec();
    let mut walls = lattice.obstacle_flags();
    match w.kind {
        0 if walls[i] == 0 => mass[i] = w.mass,
        1 => {
            mass[i] = 0;
            walls[i] = 1;
        }
        _ => walls[i] = 0,
    }
    (Lattice::from_parts(dims, mass, Some(walls)).unwrap(), i)
}

/// The writes due before step `k`, on both lattices; the tracked one's
/// activity is told of each.
fn apply_writes_before(k: usize, writes: &[Write], plain: &mut Lattice, tracked: &mut Lattice, activity: &Activity) {
    for w in writes.iter().filter(|w| w.before_step == k) {
        let (next, i) = apply(plain, w);
        *plain = next;
        *tracked = apply(tracked, w).0;
        activity.touch_span(i, i);
    }
}

fn layer_ranges(dims: &Dims, o: usize, cuts: &[prop::sample::Index]) -> Vec<usize> {
    let mut bounds: Vec<usize> =
        cuts.iter().map(|c| c.index(dims.layers() + 1)).filter(|&v| is_block_boundary(dims, o, v)).collect();
    bounds.extend([0, dims.layers()]);
    bounds.sort();
    bounds.dedup();
    bounds
}

/// Whole-lattice tracked steps from `start`, `steps` of them with `writes`
/// between them, against the stateless steps, step by step.
fn tracked_against_stateless(
    lattice: Lattice,
    p: Params,
    start: u64,
    steps: usize,
    writes: &[Write],
) -> Result<(), TestCaseError> {
    let activity = Activity::new(&lattice.dims());
    let mut tracked = lattice.clone();
    let mut plain = lattice;
    for k in 0..steps {
        apply_writes_before(k, writes, &mut plain, &mut tracked, &activity);
        let s = start + k as u64;
        let a = step_tracked(&mut tracked, &p, s, &activity);
        let b = step(&mut plain, &p, s);
        prop_assert_eq!(a, b, "moved differs at step {}", s);
        prop_assert_eq!(tracked.mass(), plain.mass(), "rule {} step {}", p.rule, s);
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// Whole-lattice tracked steps, with writes between them, give the
    /// stateless steps' bits at every step.
    #[test]
    fn tracked_steps_equal_stateless_steps(
        (lattice, t) in arb_settling(), seed in any::<u64>(), rule in 0u32..4,
        start in 0u64..7, steps in 1usize..40, writes in arb_writes(),
    ) {
        let p = Params::new(clay_core::Rule::from_number(rule).unwrap(), t).with_seed(seed);
        tracked_against_stateless(lattice, p, start, steps, &writes)?;
    }

    /// The same on rows wider than a map word, settling or dense.
    #[test]
    fn tracked_steps_on_wide_rows_equal_stateless_steps(
        (lattice, t) in arb_wide(), seed in any::<u64>(), rule in 0u32..4,
        start in 0u64..7, steps in 1usize..40, writes in arb_writes(),
    ) {
        let p = Params::new(clay_core::Rule::from_number(rule).unwrap(), t).with_seed(seed);
        tracked_against_stateless(lattice, p, start, steps, &writes)?;
    }

    /// Tracked steps on random block-aligned layer ranges, a different cut
    /// at every step (as the engine's workers and rebalanced splits step
    /// them), equal the plain reference.
    #[test]
    fn tracked_layer_ranges_equal_the_reference(
        (lattice, t) in arb_settling(), p in (0u32..=120).prop_flat_map(arb_params),
        start in 0u64..7, steps in 1usize..24, writes in arb_writes(),
        cuts in prop::collection::vec(prop::collection::vec(any::<prop::sample::Index>(), 0..4), 24),
    ) {
        let p = Params { threshold: t, ..p };
        let dims = lattice.dims();
        let activity = Activity::new(&dims);
        let mut tracked = lattice.clone();
        let mut slow = lattice;
        let ll = dims.layer_len();
        for (k, cut) in cuts.iter().enumerate().take(steps) {
            apply_writes_before(k, &writes, &mut slow, &mut tracked, &activity);
            let s = start + k as u64;
            let bounds = layer_ranges(&dims, (s & 1) as usize, cut);
            let (mass, owner) = tracked.parts_mut();
            for b in bounds.windows(2) {
                let r = b[0] * ll..b[1] * ll;
                step_layers_tracked(&dims, &p, s, &mut mass[r.clone()], &owner[r], b[0], &activity);
            }
            let next = reference_step(&slow, &p, s);
            slow = Lattice::from_parts(dims, next, Some(slow.obstacle_flags())).unwrap();
            prop_assert_eq!(tracked.mass(), slow.mass(), "rule {} step {}", p.rule, s);
        }
    }
}

/// A settled lattice costs nothing after the first scans: once both
/// parities found every line quiet, nothing is active until a write wakes
/// the lines that hold it, and only those.
#[test]
fn a_settled_lattice_keeps_only_written_lines_active() {
    let dims = Dims::new2(64, 48).unwrap();
    let mut lattice = Lattice::uniform(dims, 100, 7);
    let p = Params::new(clay_core::Rule::Bingham, 100);
    let activity = Activity::new(&dims);
    let mut s = 0;
    while activity.active_lines() > 0 {
        step_tracked(&mut lattice, &p, s, &activity);
        s += 1;
        assert!(s < 10_000, "never settled");
    }
    let before = lattice.clone();
    assert!(!step_tracked(&mut lattice, &p, s, &activity));
    assert_eq!(lattice, before);
    // A hot cell in row 21 wakes the even line over rows 20..22 and the odd
    // one over 21..23; they move and wake their neighbours, and the steps
    // still give the stateless bits.
    lattice.set_mass([10, 21, 0], 1000).unwrap();
    activity.touch_span(dims.index([10, 21, 0]), dims.index([10, 21, 0]));
    assert_eq!(activity.active_lines(), 2);
    let mut plain = lattice.clone();
    for k in 0..50 {
        let moved = step_tracked(&mut lattice, &p, s + k, &activity);
        assert_eq!(moved, step(&mut plain, &p, s + k));
        assert_eq!(lattice, plain);
    }
}
