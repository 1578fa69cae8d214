//! Quiet lines kept between runs (`clay_core::step::Activity`) and layers
//! that follow the active lines: the same bits as the stateless sequential
//! steps, with writes and tool operations between runs, p = 1..4, random
//! and rebalanced splits, 2D and 3D, odd sides, walls, both parities.

use clay_core::rule::{Params, Rule, splitmix64};
use clay_core::step::{self, Activity};
use clay_core::tool::{Direction, Operation, Shape, ToolId};
use clay_core::{Dims, Lattice, Scene};
use clay_engine::net::Split;
use clay_engine::{Engine, Pool, PoolConfig, RunRequest, Schedule};
use proptest::prelude::*;

use crate::{fixed, split_from};

/// A mostly settled lattice: cells at or below `t`, one in `hot` above
/// it, one in 16 a wall (if `walls`).
fn settling_lattice(dims: Dims, t: u32, seed: u64, walls: bool, hot: u64) -> Lattice {
    let mut z = seed;
    let mut wall = vec![0u8; dims.len()];
    let mass = (0..dims.len())
        .map(|i| {
            z = splitmix64(z);
            if walls && z.is_multiple_of(16) {
                wall[i] = 1;
                0
            } else if (z >> 20).is_multiple_of(hot) {
                t + 1 + ((z >> 8) % (3 * t as u64 + 5)) as u32
            } else {
                ((z >> 8) % (t as u64 + 1)) as u32
            }
        })
        .collect();
    Lattice::from_parts(dims, mass, Some(wall)).unwrap()
}

fn arb_dims() -> impl Strategy<Value = Dims> {
    prop_oneof![
        (1usize..=33, 1usize..=41).prop_map(|(x, y)| Dims::new2(x, y).unwrap()),
        (1usize..=9, 1usize..=7, 1usize..=21).prop_map(|(x, y, z)| Dims::new3(x, y, z).unwrap()),
    ]
}

/// The stateless sequential steps `start .. start + n` (no activity).
fn plain_run(lattice: &mut Lattice, p: &Params, start: u64, n: u64) {
    for s in start..start + n {
        step::step(lattice, p, s);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// A caller keeps one activity across runs of random lengths, writes
    /// single cells between them and tells the activity; the pool runs on
    /// its rebalanced split, a random split or chunks on varying widths.
    /// Every run ends with the stateless steps' bits.
    #[test]
    fn a_kept_activity_gives_the_stateless_bits(
        dims in arb_dims(), rule in 0u32..4, t in 0u32..=120, seed in any::<u64>(), walls in any::<bool>(),
        threads in 1usize..=4, hot in 3u64..40, start in 0u64..5,
        runs in prop::collection::vec((1u64..30, any::<usize>(), 0u32..400, 0u8..3, any::<bool>()), 1..8),
        cuts in prop::collection::vec(any::<prop::sample::Index>(), 0..6),
        schedule in prop::option::of((1u64..6, prop::collection::vec(1usize..=4, 1..4))),
    ) {
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed);
        let lattice = settling_lattice(dims, t, seed, walls, hot);
        let config = PoolConfig {
            schedule: schedule.map(|(chunk_steps, widths)| Schedule { chunk_steps, widths }),
            ..fixed(threads)
        };
        let mut pool = Pool::new(config).unwrap();
        let activity = Activity::new(&dims);
        let split = split_from(dims.layers(), &cuts, threads);
        let (mut got, mut want) = (lattice.clone(), lattice);
        let mut s = start;
        for (k, (steps, cell, mass, kind, given_split)) in runs.into_iter().enumerate() {
            if k > 0 {
                // A write from outside the automaton, told to the activity.
                let i = cell % dims.len();
                for l in [&mut got, &mut want] {
                    let (mut m, mut w) = (l.mass().to_vec(), l.obstacle_flags());
                    match kind {
                        0 if w[i] == 0 => m[i] = mass,
                        1 => { m[i] = 0; w[i] = 1; }
                        _ => w[i] = 0,
                    }
                    *l = Lattice::from_parts(dims, m, Some(w)).unwrap();
                }
                activity.touch_span(i, i);
            }
            let req = RunRequest::steps(&p, s, steps).with_activity(&activity);
            if given_split {
                pool.run_split(&mut got, req, split.clone()).unwrap();
            } else {
                pool.run(&mut got, req).unwrap();
            }
            plain_run(&mut want, &p, s, steps);
            prop_assert_eq!(got.mass(), want.mass(), "run {} ending at step {}", k, s + steps);
            s += steps;
        }
    }

    /// Runs to stability with a kept activity: the step count and the
    /// bits of the sequential core's stateless steps.
    #[test]
    fn runs_to_stability_with_a_kept_activity(
        dims in arb_dims(), rule in 0u32..4, t in 0u32..=120, seed in any::<u64>(),
        threads in 1usize..=4, hot in 3u64..40, start in 0u64..5, cap in 1u64..300, pushes in 1usize..4,
    ) {
        let p = Params::new(Rule::from_number(rule).unwrap(), t).with_seed(seed);
        let lattice = settling_lattice(dims, t, seed, true, hot);
        let mut pool = Pool::new(fixed(threads)).unwrap();
        let activity = Activity::new(&dims);
        let (mut got, mut want) = (lattice.clone(), lattice);
        let mut s = start;
        for k in 0..pushes {
            if k > 0 {
                // More clay on a free cell of the middle layer.
                let i = dims.layer_len() * (dims.layers() / 2) + k % dims.layer_len();
                if got.owner()[i] == 0 {
                    for l in [&mut got, &mut want] {
                        let mut m = l.mass().to_vec();
                        m[i] += 3 * t + 7;
                        *l = Lattice::from_parts(dims, m, Some(l.obstacle_flags())).unwrap();
                    }
                    activity.touch_span(i, i);
                }
            }
            let run = pool.run(&mut got, RunRequest::until_stable(&p, s, cap).with_activity(&activity)).unwrap();
            let mut tracker = step::StabilityTracker::default();
            let mut n = 0;
            let mut stable = false;
            while n < cap {
                n += 1;
                if tracker.record(step::step(&mut want, &p, s + n - 1)) {
                    stable = true;
                    break;
                }
            }
            prop_assert_eq!((run.steps, run.stable), (n, stable));
            prop_assert_eq!(got.mass(), want.mass());
            s += n;
        }
    }

    /// Any weights give a valid split with as many layers as the balanced one.
    #[test]
    fn weighted_splits_are_valid(
        layers in 1usize..200, threads in 1usize..=8, weights in prop::collection::vec(0u64..1000, 200),
    ) {
        let split = Split::weighted(layers, threads, |l| weights[l]);
        prop_assert_eq!(split.workers(), Split::balanced(layers, threads).workers());
        prop_assert!(Split::from_bounds(layers, split.bounds().to_vec()).is_ok(), "{:?}", split.bounds());
    }
}

/// A 3D engine whose plate is pushed down between runs to stability (the
/// scenario's own operation), with clay deposited and carved: the state
/// after every run is the stateless sequential replay, at p = 1..4.
#[test]
fn an_engine_pressing_3d_clay_keeps_the_stateless_bits() {
    for threads in 1..=4 {
        let dims = Dims::new3(13, 11, 17).unwrap();
        let mut scene = Scene::new(Lattice::new(dims));
        scene.deposit(&Shape::Box { min: [3, 2, 0], size: [7, 6, 6] }, 50).unwrap();
        scene.place(ToolId(0), Shape::Box { min: [1, 1, 6], size: [11, 9, 2] }).unwrap();
        let p = Params::new(Rule::Bingham, 100);
        let mut engine = Engine::new(scene.clone(), p, fixed(threads)).unwrap();
        let mut seq = scene;
        let mut s = 0;
        for k in 0..8 {
            let op = match k {
                3 => Operation::Deposit { shape: Shape::Box { min: [4, 4, 0], size: [2, 2, 2] }, amount: 170 },
                6 => Operation::Carve { shape: Shape::Sphere { center: [6, 5, 1], radius: 2 } },
                _ => Operation::Move { tool: ToolId(0), direction: Direction::DOWN_3D },
            };
            let a = engine.apply(op.clone()).is_ok();
            assert_eq!(a, seq.apply(&op).is_ok());
            let run = engine.run_until_stable(5_000).unwrap();
            if run.steps == 0 && run.stable {
                // A refused push on a stable engine: nothing to run.
                continue;
            }
            let mut tracker = step::StabilityTracker::default();
            let mut n = 0;
            while n < 5_000 {
                n += 1;
                if tracker.record(step::step(seq.lattice_mut(), &p, s + n - 1)) {
                    break;
                }
            }
            assert_eq!(run.steps, n, "threads {threads}, push {k}");
            assert_eq!(engine.lattice(), seq.lattice(), "threads {threads}, push {k}");
            s += n;
            // Settled: both parities' lines are known quiet.
            assert_eq!(engine.active_lines(), 0, "threads {threads}, push {k}");
        }
    }
}

/// A pool refuses an activity made for another lattice shape.
#[test]
fn an_activity_of_another_shape_is_refused() {
    let mut pool = Pool::new(fixed(2)).unwrap();
    let mut lattice = Lattice::new(Dims::new2(8, 8).unwrap());
    let activity = Activity::new(&Dims::new2(8, 10).unwrap());
    let p = Params::new(Rule::Bingham, 10);
    assert!(pool.run(&mut lattice, RunRequest::steps(&p, 0, 3).with_activity(&activity)).is_err());
}
