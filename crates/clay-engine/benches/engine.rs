//! The token engine against the barrier-per-step baseline, on a dense 256²
//! lattice (where synchronisation dominates) and a dense 2048² one; the
//! token handoff itself (steps that cost almost nothing), waking a parked
//! pool, and what measuring chunks for the busy-cores policy costs; quiet
//! lines skipped between steps (a settled 2048² lattice with one active
//! spot, stepped with and without an activity) and whole `press2d` runs
//! with the balanced split and with layers that follow the active lines.
//! `cargo bench -p clay-engine`; `clay bench` prints the full scaling table
//! (`--workload oversubscribed`: busy cores).

use std::hint::black_box;
use std::time::{Duration, Instant};

use clay_core::rule::splitmix64;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_core::{Dims, Lattice, Params, Rule};
use clay_engine::baseline::run_with_barriers;
use clay_engine::{Pool, PoolConfig, RunRequest};
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};

fn uniform(side: usize) -> Lattice {
    uniform_dims(Dims::new2(side, side).unwrap())
}

fn uniform_dims(dims: Dims) -> Lattice {
    let mass = (0..dims.len() as u64).map(|i| (splitmix64(i) % 201) as u32).collect();
    Lattice::from_parts(dims, mass, None).unwrap()
}

fn scaling(c: &mut Criterion) {
    let p = Params::new(Rule::Prorata, 100);
    for (side, steps) in [(256usize, 100u64), (2048, 4)] {
        let lattice = uniform(side);
        let mut g = c.benchmark_group(format!("dense-{side}"));
        g.throughput(Throughput::Elements(side as u64 * side as u64 * steps));
        g.sample_size(10);
        let threads = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1).min(4);
        for t in 1..=threads {
            let mut pool = Pool::new(fixed(t)).unwrap();
            g.bench_function(format!("token/p{t}"), |b| {
                b.iter_batched_ref(
                    || lattice.clone(),
                    |l| black_box(pool.run(l, RunRequest::steps(&p, 0, steps)).unwrap()),
                    BatchSize::LargeInput,
                )
            });
            g.bench_function(format!("barrier/p{t}"), |b| {
                b.iter_batched_ref(
                    || lattice.clone(),
                    |l| black_box(run_with_barriers(l, &p, 0, steps, t, false)),
                    BatchSize::LargeInput,
                )
            });
        }
        g.finish();
    }
}

/// Fixed width and the balanced split in one chunk: these measure the
/// handoff, not the policies.
fn fixed(threads: usize) -> PoolConfig {
    PoolConfig { adapt: false, follow_activity: false, ..PoolConfig::new(threads) }
}

fn activity(c: &mut Criterion) {
    // 2048² at or below T = 100 but for one 16×16 spot of 400: after the
    // first two steps only the lines around the spot are active.
    let side = 2048;
    let dims = Dims::new2(side, side).unwrap();
    let mut mass: Vec<u32> = (0..dims.len() as u64).map(|i| (splitmix64(i) % 101) as u32).collect();
    for y in 1000..1016 {
        for x in 1000..1016 {
            mass[y * side + x] = 400;
        }
    }
    let spot = Lattice::from_parts(dims, mass, None).unwrap();
    let p = Params::new(Rule::Bingham, 100);
    let steps = 64;
    let mut g = c.benchmark_group("activity");
    g.throughput(Throughput::Elements((side * side) as u64 * steps));
    g.sample_size(10);
    g.bench_function("spot-2048/stateless", |b| {
        b.iter_batched_ref(
            || spot.clone(),
            |l| {
                for s in 0..steps {
                    black_box(clay_core::step::step(l, &p, s));
                }
            },
            BatchSize::LargeInput,
        )
    });
    g.bench_function("spot-2048/tracked", |b| {
        b.iter_batched_ref(|| spot.clone(), |l| clay_core::step::run(l, &p, 0, steps), BatchSize::LargeInput)
    });
    g.finish();

    let mut g = c.benchmark_group("press2d");
    g.sample_size(10);
    for (name, threads, follow) in [("bingham/p1", 1, false), ("bingham/p2", 2, false), ("bingham/p2-follow", 2, true)]
    {
        let cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
        let mut pool =
            Pool::new(PoolConfig { adapt: false, follow_activity: follow, ..PoolConfig::new(threads) }).unwrap();
        g.bench_function(name, |b| b.iter(|| black_box(run_scenario(&cfg, &mut pool, |_, _| {}).unwrap().total_steps)));
    }
    g.finish();
}

fn handoff(c: &mut Criterion) {
    let p = Params::new(Rule::Prorata, 100);
    // 16 × 8: two layers of four rows; a step is a few blocks, so a step's
    // time is the token handoff (p = 2) or the bare step (p = 1, inline).
    let tiny = uniform_dims(Dims::new2(16, 8).unwrap());
    let steps = 1000;
    let mut g = c.benchmark_group("handoff");
    g.throughput(Throughput::Elements(steps));
    g.sample_size(20);
    for t in [1usize, 2] {
        let mut pool = Pool::new(fixed(t)).unwrap();
        g.bench_function(format!("tiny-16x8/p{t}"), |b| {
            b.iter_batched_ref(
                || tiny.clone(),
                |l| black_box(pool.run(l, RunRequest::steps(&p, 0, steps)).unwrap()),
                BatchSize::SmallInput,
            )
        });
    }
    g.finish();

    // A run of two steps on a pool whose workers have parked on their job
    // channel (idle for 1 ms first, not timed): the cost of waking them.
    let small = uniform(64);
    let mut g = c.benchmark_group("wake");
    g.sample_size(20);
    for t in [1usize, 2, 4] {
        let mut pool = Pool::new(fixed(t)).unwrap();
        g.bench_function(format!("parked/p{t}"), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let mut l = small.clone();
                    std::thread::sleep(Duration::from_millis(1));
                    let t0 = Instant::now();
                    black_box(pool.run(&mut l, RunRequest::steps(&p, 0, 2)).unwrap());
                    total += t0.elapsed();
                }
                total
            })
        });
    }
    g.finish();

    // dense 256², 100 steps at p = 2: one run (fixed width) against chunks
    // of ~4 ms with the workers' scheduler accounts read per chunk.
    let dense = uniform(256);
    let mut g = c.benchmark_group("chunks");
    g.throughput(Throughput::Elements(256 * 256 * 100));
    g.sample_size(10);
    for (name, adapt) in [("fixed/p2", false), ("measured/p2", true)] {
        let mut pool = Pool::new(PoolConfig { adapt, ..PoolConfig::new(2) }).unwrap();
        g.bench_function(name, |b| {
            b.iter_batched_ref(
                || dense.clone(),
                |l| black_box(pool.run(l, RunRequest::steps(&p, 0, 100)).unwrap()),
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, scaling, handoff, activity);
criterion_main!(benches);
