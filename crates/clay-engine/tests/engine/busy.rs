//! Busy cores: a pool that runs on fewer workers than it has (chunks of a
//! run on coarser splits, as the busy-cores policy does) gives the same
//! bits; workers that park — between runs, for a token, while the machine
//! is oversubscribed — always wake (every wait here is bounded).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use clay_core::rule::{Params, Rule};
use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_core::{Dims, Lattice, Scene, step};
use clay_engine::net::Split;
use clay_engine::{Engine, Pool, PoolConfig, RunRequest, Schedule};
use proptest::prelude::*;

use crate::{arb_params, random_lattice, split_from, within};

/// CPU-bound threads spinning until dropped.
struct Load(Arc<AtomicBool>, Vec<std::thread::JoinHandle<()>>);

impl Load {
    fn start(n: usize) -> Load {
        let stop = Arc::new(AtomicBool::new(false));
        let threads = (0..n)
            .map(|i| {
                let stop = stop.clone();
                std::thread::spawn(move || {
                    let mut x = i as u64;
                    while !stop.load(Ordering::Relaxed) {
                        x = std::hint::black_box(x.wrapping_mul(31).wrapping_add(1));
                    }
                })
            })
            .collect();
        Load(stop, threads)
    }
}

impl Drop for Load {
    fn drop(&mut self) {
        self.0.store(true, Ordering::Relaxed);
        for t in self.1.drain(..) {
            let _ = t.join();
        }
    }
}

fn arb_dims() -> impl Strategy<Value = Dims> {
    prop_oneof![
        (1usize..=24, 1usize..=40).prop_map(|(x, y)| Dims::new2(x, y).unwrap()),
        (1usize..=6, 1usize..=6, 1usize..=24).prop_map(|(x, y, z)| Dims::new3(x, y, z).unwrap()),
    ]
}

fn scheduled(threads: usize, chunk_steps: u64, widths: Vec<usize>) -> PoolConfig {
    PoolConfig { schedule: Some(Schedule { chunk_steps, widths }), ..PoolConfig::new(threads) }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Chunks of 1–7 steps, each on 1..=8 workers (the split coarsened to
    /// that many layers), give the bits of the sequential core.
    #[test]
    fn shrinking_and_growing_between_chunks_keeps_the_bits(
        dims in arb_dims(), p in arb_params(), seed in any::<u64>(), walls in any::<bool>(),
        threads in 1usize..=8, cuts in prop::collection::vec(any::<prop::sample::Index>(), 0..8),
        chunk in 1u64..8, widths in prop::collection::vec(1usize..=8, 1..6),
        start in 0u64..40, steps in 1u64..40,
    ) {
        let lattice = random_lattice(dims, p.threshold, seed, walls);
        let mut want = lattice.clone();
        step::run(&mut want, &p, start, steps);
        let mut pool = Pool::new(scheduled(threads, chunk, widths.clone())).unwrap();
        let split = split_from(dims.layers(), &cuts, threads);
        let mut got = lattice.clone();
        let run = pool.run_split(&mut got, RunRequest::steps(&p, start, steps), split.clone()).unwrap();
        prop_assert_eq!(run.steps, steps);
        prop_assert_eq!(got.mass(), want.mass(), "split {:?}, widths {:?}", split.bounds(), widths);
        let mut balanced = lattice.clone();
        pool.run(&mut balanced, RunRequest::steps(&p, start, steps)).unwrap();
        prop_assert_eq!(balanced.mass(), want.mass());
    }

    /// Runs to stability cut into chunks on changing widths end at the
    /// step where the sequential core's run ends, with its bits.
    #[test]
    fn runs_to_stability_end_at_the_same_step_whatever_the_widths(
        dims in arb_dims(), p in arb_params(), seed in any::<u64>(),
        threads in 1usize..=8, cuts in prop::collection::vec(any::<prop::sample::Index>(), 0..8),
        chunk in 1u64..8, widths in prop::collection::vec(1usize..=8, 1..6),
        start in 0u64..10, cap in 1u64..300,
    ) {
        let lattice = random_lattice(dims, p.threshold, seed, true);
        let mut want = lattice.clone();
        let want_run = step::stabilize(&mut want, &p, start, cap);
        let mut pool = Pool::new(scheduled(threads, chunk, widths)).unwrap();
        let split = split_from(dims.layers(), &cuts, threads);
        let mut got = lattice.clone();
        let got_run = pool.run_split(&mut got, RunRequest::until_stable(&p, start, cap), split).unwrap();
        prop_assert_eq!(got_run, want_run);
        prop_assert_eq!(got.mass(), want.mass());
    }
}

#[test]
fn coarsened_splits_are_runs_of_whole_layers() {
    let split = Split::from_bounds(40, vec![0, 2, 6, 8, 14, 20, 22, 30, 40]).unwrap();
    for q in 1..=10 {
        let c = split.coarsen(q);
        assert_eq!(c.workers(), q.min(8));
        assert_eq!(c.layers(), 40);
        assert!(c.bounds().iter().all(|b| split.bounds().contains(b)), "{q}: {:?}", c.bounds());
        assert!(Split::from_bounds(40, c.bounds().to_vec()).is_ok());
    }
    assert_eq!(split.coarsen(8), split);
    assert_eq!(split.coarsen(1).bounds(), &[0, 40]);
}

/// An engine whose pool changes width between chunks: the history's replay
/// and the sequential core agree with it, p = 1..8.
#[test]
fn an_engine_on_a_shrinking_pool_keeps_the_bits() {
    within(Duration::from_secs(120), || {
        for threads in 1usize..=8 {
            let dims = Dims::new2(23, 61).unwrap();
            let lattice = random_lattice(dims, 90, threads as u64, true);
            let p = Params::new(Rule::Sorted, 90).with_seed(3);
            let widths = vec![threads, 1, threads.div_ceil(2), 3, 2];
            let mut engine = Engine::new(Scene::new(lattice.clone()), p, scheduled(threads, 3, widths)).unwrap();
            let mut want = lattice;
            engine.run(17).unwrap();
            step::run(&mut want, &p, 0, 17);
            let run = engine.run_until_stable(5000).unwrap();
            let want_run = step::stabilize(&mut want, &p, 17, 5000);
            assert_eq!(run, want_run, "p = {threads}");
            assert_eq!(engine.lattice(), &want, "p = {threads}");
        }
    });
}

/// Workers parked on their job channel for a while wake for the next run;
/// workers parked for a token wake when stability is found elsewhere.
#[test]
fn a_parked_pool_wakes() {
    within(Duration::from_secs(60), || {
        let p = Params::new(Rule::Prorata, 100);
        for threads in [2, 3, 4, 8] {
            let mut pool = Pool::new(PoolConfig::new(threads)).unwrap();
            let lattice = random_lattice(Dims::new2(32, 64).unwrap(), 100, 9, false);
            let mut got = lattice.clone();
            pool.run(&mut got, RunRequest::steps(&p, 0, 5)).unwrap();
            // Long enough for every worker to stop polling and park.
            std::thread::sleep(Duration::from_millis(30));
            pool.run(&mut got, RunRequest::steps(&p, 5, 5)).unwrap();
            let mut want = lattice;
            step::run(&mut want, &p, 0, 10);
            assert_eq!(got, want, "p = {threads}");
            // A quiet lattice: two steps, then every worker stops, including
            // those parked for a token that will never come.
            let mut quiet = Lattice::uniform(Dims::new2(32, 64).unwrap(), 100, 1);
            let run = pool.run(&mut quiet, RunRequest::until_stable(&p, 0, 1 << 30)).unwrap();
            assert_eq!((run.steps, run.stable), (2, true));
        }
    });
}

/// The real policy on a really oversubscribed machine (twice as many
/// spinning threads as cores): the bits do not change, nothing hangs, and
/// the pool says what it measured.
#[test]
fn an_oversubscribed_pool_keeps_the_bits_and_finishes() {
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(2);
    let (got, want, width, measured) = within(Duration::from_secs(300), move || {
        let _load = Load::start(2 * cores);
        let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
        cfg.size = 64;
        let mut pool = Pool::new(PoolConfig::new(2)).unwrap();
        let t0 = Instant::now();
        let got = run_scenario(&cfg, &mut pool, |_, _| {}).unwrap();
        let took = t0.elapsed();
        let want = run_scenario(&cfg, &mut clay_core::Sequential, |_, _| {}).unwrap();
        eprintln!("press2d N=64 on p=2 among {} spinning threads: {took:?}, {:?}", 2 * cores, pool.last_window());
        let shrinks = pool.width_changes().0;
        (got, want, pool.effective_workers(), pool.adapts().then(|| (pool.last_window(), shrinks)))
    });
    assert_eq!(got.final_scene, want.final_scene);
    assert_eq!(got.steps_per_move, want.steps_per_move);
    assert!((1..=2).contains(&width));
    if let Some((window, shrinks)) = measured {
        // It saw the spinning threads before its first chunk (and started
        // on one worker), or it measured them.
        assert!(shrinks >= 1 || window.is_some(), "an adapting pool noticed the load");
    }
}

#[test]
fn pools_made_from_clones_of_a_config_share_its_gauge() {
    let cfg = PoolConfig::new(3);
    let gauge = cfg.gauge.clone();
    let pool = Pool::new(cfg.clone()).unwrap();
    assert_eq!(gauge.effective(), 3);
    assert_eq!(pool.effective_workers(), 3);
    assert_eq!(pool.threads(), 3);
}
