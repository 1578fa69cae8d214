//! The same bits as the sequential core: any thread count, any split, every
//! rule, both parities, runs of fixed length and runs to stability, and
//! engines driven by random histories of steps and tool operations.

use clay_core::rule::{Params, Rule};
use clay_core::tool::{Axis, Direction, Operation, Shape, ToolId};
use clay_core::{Dims, Scene, step};
use clay_engine::{Engine, Pool, RunRequest};
use proptest::prelude::*;

use crate::{arb_params, fixed, random_lattice, split_from};

fn arb_dims() -> impl Strategy<Value = Dims> {
    prop_oneof![
        (1usize..=24, 1usize..=40).prop_map(|(x, y)| Dims::new2(x, y).unwrap()),
        (1usize..=7, 1usize..=7, 1usize..=20).prop_map(|(x, y, z)| Dims::new3(x, y, z).unwrap()),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn fixed_runs_equal_the_sequential_core(
        dims in arb_dims(), p in arb_params(), seed in any::<u64>(), walls in any::<bool>(),
        threads in 1usize..=8, cuts in prop::collection::vec(any::<prop::sample::Index>(), 0..8),
        start in 0u64..50, steps in 1u64..24,
    ) {
        let lattice = random_lattice(dims, p.threshold, seed, walls);
        let mut want = lattice.clone();
        step::run(&mut want, &p, start, steps);
        let mut pool = Pool::new(fixed(threads)).unwrap();
        let split = split_from(dims.layers(), &cuts, threads);
        let mut got = lattice.clone();
        let run = pool.run_split(&mut got, RunRequest::steps(&p, start, steps), split.clone()).unwrap();
        prop_assert_eq!(run.steps, steps);
        prop_assert_eq!(got.mass(), want.mass(), "split {:?}", split.bounds());
        prop_assert_eq!(got.total_mass(), lattice.total_mass());
        // The balanced split too, on the same pool (a second run).
        let mut balanced = lattice.clone();
        pool.run(&mut balanced, RunRequest::steps(&p, start, steps)).unwrap();
        prop_assert_eq!(balanced.mass(), want.mass());
    }

    #[test]
    fn runs_to_stability_equal_the_sequential_core(
        dims in arb_dims(), p in arb_params(), seed in any::<u64>(),
        threads in 1usize..=6, start in 0u64..10, cap in 1u64..400,
    ) {
        let lattice = random_lattice(dims, p.threshold, seed, true);
        let mut want = lattice.clone();
        let want_run = step::stabilize(&mut want, &p, start, cap);
        let mut pool = Pool::new(fixed(threads)).unwrap();
        let mut got = lattice.clone();
        let got_run = pool.run(&mut got, RunRequest::until_stable(&p, start, cap)).unwrap();
        prop_assert_eq!(got_run, want_run);
        prop_assert_eq!(got.mass(), want.mass());
    }
}

/// A random operation on a 2D lattice of `dims`.
fn arb_op(nx: i64, ny: i64) -> impl Strategy<Value = Operation> {
    let point = move || (-1..nx + 1, -1..ny + 1).prop_map(|(x, y)| [x, y, 0]);
    let shape = move || {
        prop_oneof![
            (point(), 1u64..5, 1u64..3).prop_map(|(min, w, h)| Shape::Box { min, size: [w, h, 1] }),
            (point(), 0u32..3).prop_map(|(center, radius)| Shape::Sphere { center, radius }),
        ]
    };
    let tool = || (0u8..2).prop_map(ToolId);
    prop_oneof![
        (tool(), shape()).prop_map(|(tool, shape)| Operation::Place { tool, shape }),
        (tool(), 0usize..2, any::<bool>()).prop_map(|(tool, a, positive)| Operation::Move {
            tool,
            direction: Direction { axis: Axis::from_index(a).unwrap(), positive }
        }),
        (tool(), prop::collection::vec(point(), 1..3)).prop_map(|(tool, path)| Operation::Stroke { tool, path }),
        tool().prop_map(|tool| Operation::Remove { tool }),
        (shape(), 0u32..200).prop_map(|(shape, amount)| Operation::Deposit { shape, amount }),
        shape().prop_map(|shape| Operation::Carve { shape }),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// Random histories: operations between runs of random length; the
    /// engine's state equals the sequential replay of its own history, and
    /// the history equals what a sequential driver records.
    #[test]
    fn engine_histories_replay_bit_for_bit(
        nx in 4i64..20, ny in 4i64..30, p in arb_params(), seed in any::<u64>(), threads in 1usize..=5,
        script in prop::collection::vec((arb_op(20, 30), 0u64..30, any::<bool>()), 1..12),
    ) {
        let dims = Dims::new2(nx as usize, ny as usize).unwrap();
        let scene = Scene::new(random_lattice(dims, p.threshold, seed, false));
        let mut engine = Engine::new(scene.clone(), p, fixed(threads)).unwrap();
        let mut seq = scene;
        let mut s = 0u64;
        for (op, steps, to_stability) in script {
            let before = engine.scene().clone();
            let a = engine.apply(op.clone());
            let b = seq.apply(&op);
            prop_assert_eq!(a.is_ok(), b.is_ok());
            if a.is_err() {
                prop_assert_eq!(engine.scene(), &before, "a refused operation changes nothing");
            }
            if to_stability {
                let run = engine.run_until_stable(steps).unwrap();
                let want = step::stabilize(seq.lattice_mut(), &p, s, steps);
                if !(run.steps == 0 && run.stable) {
                    prop_assert_eq!(run, want);
                }
                s += run.steps;
            } else {
                engine.run(steps).unwrap();
                step::run(seq.lattice_mut(), &p, s, steps);
                s += steps;
            }
            prop_assert_eq!(engine.step_index(), s);
            prop_assert_eq!(engine.lattice(), seq.lattice());
        }
        let (replayed, _) = engine.history().replay(engine.step_index()).unwrap();
        prop_assert_eq!(replayed.lattice(), engine.lattice());
    }
}

#[test]
fn a_stable_engine_runs_nothing_until_something_changes() {
    let dims = Dims::new2(16, 16).unwrap();
    let mut lattice = clay_core::Lattice::new(dims);
    lattice.set_mass([8, 8, 0], 1000).unwrap();
    let p = Params::new(Rule::Bingham, 10);
    let mut engine = Engine::new(Scene::new(lattice), p, fixed(2)).unwrap();
    let first = engine.run_until_stable(100_000).unwrap();
    assert!(first.stable && first.steps > 2);
    let at = engine.step_index();
    assert_eq!(engine.run_until_stable(100).unwrap(), clay_core::Stabilization { steps: 0, stable: true });
    assert_eq!(engine.step_index(), at);
    assert!(engine.changed_since(at).is_empty());
    engine.apply(Operation::Deposit { shape: Shape::Box { min: [0, 0, 0], size: [2, 2, 1] }, amount: 50 }).unwrap();
    assert!(!engine.is_stable());
    assert_eq!(engine.changed_since(at), vec![0..8]);
    let again = engine.run_until_stable(100_000).unwrap();
    assert!(again.stable && again.steps > 2, "{again:?}");
    assert_eq!(engine.lattice().total_mass(), 1000 + 4 * 50);
}

#[test]
fn the_barrier_baseline_gives_the_same_bits() {
    use clay_engine::baseline::run_with_barriers;
    for threads in [1, 2, 3, 5] {
        let lattice = random_lattice(Dims::new2(30, 50).unwrap(), 80, threads as u64, true);
        let p = Params::new(Rule::Prorata, 80);
        let mut want = lattice.clone();
        let want_run = step::stabilize(&mut want, &p, 1, 500);
        let mut got = lattice.clone();
        assert_eq!(run_with_barriers(&mut got, &p, 1, 500, threads, true), want_run);
        assert_eq!(got, want);
        let mut fixed = lattice.clone();
        run_with_barriers(&mut fixed, &p, 0, 7, threads, false);
        let mut want = lattice.clone();
        step::run(&mut want, &p, 0, 7);
        assert_eq!(fixed, want);
    }
}

/// Lattices whose layers outgrow a core's cache at two to four workers, so
/// that the workers sweep several steps at once (`net::sweep`, deep sweeps
/// in alternating directions), with the sequential bits: fixed runs from
/// both parities, runs to stability, hostile schedules (random yields and
/// sleeps), and runs that keep a change log (pieces within its bands).
#[test]
fn deep_sweeps_on_large_layers_give_the_sequential_bits() {
    use clay_core::Lattice;
    use clay_core::step::Activity;
    use clay_engine::PoolConfig;
    use clay_engine::changes::ChangeLog;
    use clay_engine::net::{MAX_SWEEP_STEPS, Split, sweep_depth};
    let cases = [(Dims::new2(2048, 412).unwrap(), 11u64), (Dims::new3(128, 128, 64).unwrap(), 5)];
    for (ci, (dims, steps)) in cases.into_iter().enumerate() {
        for threads in 1..=4 {
            let split = Split::balanced(dims.layers(), threads);
            assert_eq!(
                sweep_depth(&split, dims.layer_len(), &Activity::new(&dims)),
                MAX_SWEEP_STEPS,
                "{dims:?} p={threads} sweeps deep"
            );
        }
        for (r, rule) in Rule::ALL.into_iter().enumerate() {
            let p = Params::new(rule, 40).with_seed(ci as u64 * 7 + r as u64);
            let lattice = random_lattice(dims, p.threshold, 11 + r as u64, true);
            for threads in [2usize, 3, 4] {
                let start = (r as u64 + threads as u64) % 2;
                let mut want = lattice.clone();
                step::run(&mut want, &p, start, steps);
                let jitter = threads == 3;
                let mut pool = Pool::new(PoolConfig { jitter, ..fixed(threads) }).unwrap();
                let mut got = lattice.clone();
                let log = ChangeLog::new(dims.layers());
                let req = RunRequest::steps(&p, start, steps);
                let req = if threads == 4 { req.tracking(&log) } else { req };
                pool.run(&mut got, req).unwrap();
                assert_eq!(got.mass(), want.mass(), "{dims:?} {rule:?} p={threads} from step {start}");
                if threads == 4 {
                    // Every band whose rows differ from the start was marked.
                    let changed = log.changed_since(start);
                    let ll = dims.layer_len();
                    for row in 0..dims.layers() {
                        let differs = got.mass()[row * ll..(row + 1) * ll] != lattice.mass()[row * ll..(row + 1) * ll];
                        assert!(!differs || changed.iter().any(|b| b.contains(&row)), "row {row} changed, unmarked");
                    }
                }
            }
        }
        // To stability: settled clay (nothing above T) with one overloaded
        // spot. One chunk (no split to follow), whose start finds every
        // line active (nothing known yet): deep sweeps to the end, and the
        // stop point drops in the middle of one.
        let p = Params::new(Rule::Prorata, 50);
        let mut lattice = Lattice::uniform(dims, 50, 5);
        let [nx, ny, nz] = dims.sides();
        for i in 0..64 {
            let c = [nx / 2 + i % 8, ny / 2 + i / 8 % 8, if dims.rank() == 3 { nz / 2 } else { 0 }];
            lattice.set_mass(c, 400).unwrap();
        }
        let mut want = lattice.clone();
        let want_run = step::stabilize(&mut want, &p, 0, 5_000);
        assert!(want_run.stable, "the spot settles");
        assert_ne!(want_run.steps % MAX_SWEEP_STEPS, 0, "{dims:?}: the run ends inside a sweep");
        for threads in [1usize, 2, 3] {
            let mut pool = Pool::new(PoolConfig { follow_activity: false, ..fixed(threads) }).unwrap();
            let mut got = lattice.clone();
            let got_run = pool.run(&mut got, RunRequest::until_stable(&p, 0, 5_000)).unwrap();
            assert_eq!(got_run, want_run, "{dims:?} p={threads}");
            assert_eq!(got.mass(), want.mass(), "{dims:?} p={threads}");
        }
    }
}

/// A pool counts its workers' time on its runs and the part of it they
/// waited for tokens (`Pool::token_waits`, what `clay bench` reports): a
/// run on one worker adds time and never a wait; a run on two adds both
/// workers' time, of which the waits are a part, and keeps the bits.
#[test]
fn a_pool_counts_its_workers_time_and_their_token_waits() {
    let dims = Dims::new2(64, 96).unwrap();
    let p = Params::new(Rule::Prorata, 100).with_seed(5);
    let lattice = random_lattice(dims, p.threshold, 11, false);
    let mut want = lattice.clone();
    step::run(&mut want, &p, 0, 12);

    let mut one = Pool::new(fixed(1)).unwrap();
    assert_eq!(one.token_waits(), clay_engine::TokenWaits::default(), "nothing run yet");
    let mut got = lattice.clone();
    one.run(&mut got, RunRequest::steps(&p, 0, 12)).unwrap();
    let w = one.token_waits();
    assert!(w.worker_ns > 0, "{w:?}");
    assert_eq!(w.waited_ns, 0, "one worker has no neighbour to wait for");
    assert_eq!(w.share(), 0.0);
    assert_eq!(got.mass(), want.mass());

    // Two layers against 94: the small one's worker waits on its
    // neighbour at each step (how long depends on the host, not checked).
    let mut two = Pool::new(fixed(2)).unwrap();
    let split = clay_engine::net::Split::from_bounds(96, vec![0, 2, 96]).unwrap();
    let mut got = lattice.clone();
    two.run_split(&mut got, RunRequest::steps(&p, 0, 12), split).unwrap();
    let first = two.token_waits();
    assert!(first.worker_ns > 0 && first.waited_ns <= first.worker_ns, "{first:?}");
    assert!((0.0..=1.0).contains(&first.share()));
    assert_eq!(got.mass(), want.mass());
    // Totals grow run by run, and `since` gives one run's part.
    let mut again = lattice.clone();
    two.run(&mut again, RunRequest::steps(&p, 0, 12)).unwrap();
    let later = two.token_waits();
    assert!(later.worker_ns > first.worker_ns && later.waited_ns >= first.waited_ns, "{first:?} then {later:?}");
    let part = later.since(first);
    assert_eq!(part.worker_ns + first.worker_ns, later.worker_ns);
    assert_eq!(again.mass(), want.mass());
}
