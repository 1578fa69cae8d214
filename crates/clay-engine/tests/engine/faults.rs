//! Failures and hostile schedules: a panicking worker surfaces as an error
//! (never a hang), the engine recovers the exact state, and random yields
//! and sleeps between transitions change no bit.

use std::time::Duration;

use clay_core::rule::{Params, Rule};
use clay_core::{Dims, Scene, step};
use clay_engine::{Engine, EngineError, Pool, PoolConfig, RunRequest};

use crate::{random_lattice, within};

#[test]
fn a_panicking_worker_is_an_error_not_a_hang() {
    for (threads, faulty, at) in [(2, 0, 3u64), (3, 1, 4), (4, 3, 7), (4, 0, 0)] {
        let result = within(Duration::from_secs(30), move || {
            let mut cfg = PoolConfig::new(threads);
            cfg.fault = Some((faulty, at));
            let mut pool = Pool::new(cfg).unwrap();
            let mut lattice = random_lattice(Dims::new2(40, 64).unwrap(), 100, 1, false);
            let p = Params::new(Rule::Prorata, 100);
            let first = pool.run(&mut lattice, RunRequest::steps(&p, 0, 50));
            let second = pool.run(&mut lattice, RunRequest::steps(&p, 50, 10));
            (first, second)
        });
        match result.0 {
            Err(EngineError::WorkerPanicked { worker, step, message }) => {
                assert_eq!((worker, step), (faulty, at));
                assert!(message.contains("injected fault"), "{message}");
            }
            other => panic!("expected a worker failure, got {other:?}"),
        }
        assert!(matches!(result.1, Err(EngineError::Poisoned(_))), "a failed pool refuses work: {:?}", result.1);
    }
}

#[test]
fn a_worker_panicking_inside_a_deep_sweep_is_an_error_not_a_hang() {
    use clay_core::step::Activity;
    use clay_engine::net::{MAX_SWEEP_STEPS, Split, sweep_depth};
    // Layers of 2.1 MB at two workers: sweeps eight steps deep, the
    // neighbours in opposite directions; the fault in the middle of one.
    let dims = Dims::new2(2048, 412).unwrap();
    assert_eq!(
        sweep_depth(&Split::balanced(dims.layers(), 2), dims.layer_len(), &Activity::new(&dims)),
        MAX_SWEEP_STEPS
    );
    for (faulty, at) in [(0usize, 3u64), (1, 5), (1, 8)] {
        let result = within(Duration::from_secs(60), move || {
            let mut cfg = PoolConfig::new(2);
            cfg.fault = Some((faulty, at));
            let mut pool = Pool::new(cfg).unwrap();
            let mut lattice = random_lattice(dims, 100, 1, false);
            let p = Params::new(Rule::Prorata, 100);
            pool.run(&mut lattice, RunRequest::steps(&p, 0, 12))
        });
        match result {
            Err(EngineError::WorkerPanicked { worker, step, message }) => {
                assert_eq!((worker, step), (faulty, at));
                assert!(message.contains("injected fault"), "{message}");
            }
            other => panic!("expected a worker failure, got {other:?}"),
        }
    }
}

#[test]
fn the_engine_recovers_the_exact_state_after_a_failure() {
    within(Duration::from_secs(60), || {
        let dims = Dims::new2(32, 48).unwrap();
        let scene = Scene::new(random_lattice(dims, 100, 2, true));
        let p = Params::new(Rule::Bingham, 100).with_seed(5);
        let mut cfg = PoolConfig::new(3);
        cfg.fault = Some((2, 17));
        let mut engine = Engine::new(scene.clone(), p, cfg).unwrap();
        engine.run(10).unwrap();
        let err = engine.run(20).unwrap_err();
        assert!(matches!(err, EngineError::WorkerPanicked { worker: 2, step: 17, .. }), "{err}");
        assert_eq!(engine.step_index(), 10, "a failed run does not advance the counter");
        assert!(matches!(engine.run(1), Err(EngineError::Poisoned(_))));
        engine.recover().unwrap();
        let mut want = scene.lattice().clone();
        step::run(&mut want, &p, 0, 10);
        assert_eq!(engine.lattice(), &want, "recovered to the last consistent boundary");
        // The recovered pool keeps the fault hook (a test pool), so move past
        // step 17 on a fresh thread count.
        engine.set_threads(2).unwrap();
        engine.run(5).unwrap();
        step::run(&mut want, &p, 10, 5);
        assert_eq!(engine.lattice(), &want);
    });
}

#[test]
fn random_yields_and_sleeps_change_no_bit() {
    within(Duration::from_secs(120), || {
        for (threads, dims) in
            [(3, Dims::new2(33, 61).unwrap()), (5, Dims::new3(9, 8, 23).unwrap()), (8, Dims::new2(7, 40).unwrap())]
        {
            for rule in Rule::ALL {
                let p = Params::new(rule, 60).with_seed(threads as u64);
                let lattice = random_lattice(dims, 60, threads as u64, true);
                let mut want = lattice.clone();
                let want_run = step::stabilize(&mut want, &p, 3, 300);
                let mut cfg = PoolConfig::new(threads);
                cfg.jitter = true;
                let mut pool = Pool::new(cfg).unwrap();
                let mut got = lattice.clone();
                let got_run = pool.run(&mut got, RunRequest::until_stable(&p, 3, 300)).unwrap();
                assert_eq!(got_run, want_run, "{rule} with {threads} threads");
                assert_eq!(got, want, "{rule} with {threads} threads");
            }
        }
    });
}

#[test]
fn bad_thread_counts_are_refused() {
    assert!(matches!(Pool::new(PoolConfig::new(0)), Err(EngineError::Param { name: "threads", .. })));
    assert!(Pool::new(PoolConfig::new(clay_engine::MAX_WORKERS + 1)).is_err());
}
