//! Pools that share one crew of threads (a server's): the bits of the
//! sequential core whatever the crew lends, no deadlock when the pools
//! together want more threads than it has, threads that end when idle, and
//! a failure that stays with its own pool.

use std::time::Duration;

use clay_core::rule::{Params, Rule};
use clay_core::{Dims, step};
use clay_engine::{Crew, EngineError, Pool, PoolConfig, RunRequest, Schedule};

use crate::{random_lattice, within};

/// A pool of `threads` on `crew`, cut into chunks of 3 steps at the
/// widths given, so that the leases change within a run.
fn on_crew(crew: &Crew, threads: usize, widths: Vec<usize>) -> Pool {
    let config = PoolConfig {
        crew: Some(crew.clone()),
        adapt: false,
        schedule: Some(Schedule { chunk_steps: 3, widths }),
        ..PoolConfig::new(threads)
    };
    Pool::new(config).unwrap()
}

#[test]
fn pools_that_together_want_more_threads_than_the_crew_has_get_the_sequential_bits() {
    within(Duration::from_secs(120), || {
        // 4 pools of up to 4 workers each, on a crew of 3: most chunks get
        // fewer threads than they ask for, some none.
        let crew = Crew::with_keep_alive(3, Duration::from_secs(60)).unwrap();
        let runs: Vec<_> = (0..4u64)
            .map(|k| {
                let mut pool = on_crew(&crew, 2 + k as usize % 3, vec![4, 2, 3, 1]);
                std::thread::spawn(move || {
                    let p = Params::new(Rule::from_number(k as u32).unwrap(), 100).with_seed(k);
                    let dims = if k % 2 == 0 { Dims::new2(24, 64).unwrap() } else { Dims::new3(6, 6, 40).unwrap() };
                    let lattice = random_lattice(dims, 100, 7 + k, true);
                    let mut want = lattice.clone();
                    step::run(&mut want, &p, 1, 300);
                    let mut got = lattice.clone();
                    for (at, n) in [(1, 100), (101, 200)] {
                        pool.run(&mut got, RunRequest::steps(&p, at, n)).unwrap();
                    }
                    assert_eq!(got.total_mass(), lattice.total_mass(), "pool {k}");
                    (got.mass() == want.mass(), k)
                })
            })
            .collect();
        for run in runs {
            let (same, k) = run.join().expect("a pool's run panicked");
            assert!(same, "pool {k} differs from the sequential core");
        }
        let counts = crew.counts();
        assert_eq!(counts.lent, 0, "every lease given back: {counts:?}");
        assert!(counts.threads >= 2, "the chunks did borrow threads: {counts:?}");
    });
}

#[test]
fn a_crew_of_one_runs_every_chunk_on_the_calling_thread() {
    let crew = Crew::with_keep_alive(1, Duration::from_secs(60)).unwrap();
    let mut pool = on_crew(&crew, 4, vec![4]);
    let p = Params::new(Rule::Sorted, 60).with_seed(3);
    let lattice = random_lattice(Dims::new2(16, 48).unwrap(), 60, 5, false);
    let mut want = lattice.clone();
    let want_run = step::stabilize(&mut want, &p, 0, 2000);
    let mut got = lattice;
    assert_eq!(pool.run(&mut got, RunRequest::until_stable(&p, 0, 2000)).unwrap(), want_run);
    assert_eq!(got.mass(), want.mass());
    assert_eq!(crew.counts().threads, 0, "one thread is no better than the caller's: none started");
}

#[test]
fn idle_threads_end_after_the_keep_alive_and_start_again_when_needed() {
    let crew = Crew::with_keep_alive(2, Duration::from_millis(300)).unwrap();
    assert_eq!(crew.counts().threads, 0, "a shared crew starts no thread before a chunk needs it");
    let mut pool = on_crew(&crew, 2, vec![2]);
    let p = Params::new(Rule::Bingham, 100);
    let lattice = random_lattice(Dims::new2(16, 32).unwrap(), 100, 9, false);
    let mut want = lattice.clone();
    step::run(&mut want, &p, 0, 40);
    let mut got = lattice;
    pool.run(&mut got, RunRequest::steps(&p, 0, 20)).unwrap();
    assert_eq!(crew.counts().threads, 2, "the chunks borrowed two threads");
    // Bounded: 5 s for threads that wait 300 ms.
    let mut left = crew.counts().threads;
    for _ in 0..500 {
        if left == 0 {
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
        left = crew.counts().threads;
    }
    assert_eq!(left, 0, "idle threads end");
    pool.run(&mut got, RunRequest::steps(&p, 20, 20)).unwrap();
    assert_eq!(crew.counts().threads, 2, "the next run starts them again");
    assert_eq!(got.mass(), want.mass(), "with the same bits");
}

#[test]
fn a_failing_pool_leaves_the_crew_whole_for_the_others() {
    within(Duration::from_secs(60), || {
        let crew = Crew::with_keep_alive(2, Duration::from_secs(60)).unwrap();
        let mut faulty =
            Pool::new(PoolConfig { crew: Some(crew.clone()), adapt: false, fault: Some((1, 5)), ..PoolConfig::new(2) })
                .unwrap();
        let p = Params::new(Rule::Prorata, 100);
        let lattice = random_lattice(Dims::new2(20, 40).unwrap(), 100, 2, false);
        let mut broken = lattice.clone();
        let failed = faulty.run(&mut broken, RunRequest::steps(&p, 0, 30));
        assert!(matches!(failed, Err(EngineError::WorkerPanicked { worker: 1, step: 5, .. })), "{failed:?}");
        assert_eq!(crew.counts().lent, 0, "the failed chunk gave its threads back");
        let mut healthy = on_crew(&crew, 2, vec![2]);
        let mut want = lattice.clone();
        step::run(&mut want, &p, 0, 30);
        let mut got = lattice;
        healthy.run(&mut got, RunRequest::steps(&p, 0, 30)).unwrap();
        assert_eq!(got.mass(), want.mass());
    });
}

#[test]
fn a_crew_of_no_threads_is_refused() {
    assert!(Crew::shared(0, None).is_err());
}
