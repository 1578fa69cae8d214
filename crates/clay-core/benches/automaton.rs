//! Criterion benchmarks of the hot paths: one step on a dense 2048² lattice
//! (every block active: the 2D lane kernels) per rule, the same with sparse
//! walls (the masked 2D lane groups), a quiet 2048² lattice (no donor),
//! dense 128³ and 256³ lattices per rule (the 3D lane kernels; odd steps
//! add masked groups at every line's end), and the press2d experiment end
//! to end per rule.
//!
//! `cargo bench -p clay-core --bench automaton`; throughput is in cells/s.
//! With `CLAY_BENCH_CLOCK=cpu` the clock is the benchmarking thread's
//! on-CPU time (`/proc/thread-self/schedstat`, Linux) instead of wall time:
//! on a shared, oversubscribed machine it leaves out the time the thread
//! waited for a core, which wall time counts (it still counts what sharing
//! the caches costs).

use std::hint::black_box;
use std::time::{Duration, Instant};

use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_core::{Dims, Lattice, Params, Rule, Sequential, step};
use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{BatchSize, Throughput, criterion_group, criterion_main};

type Criterion = criterion::Criterion<Clock>;

/// Wall time, or the thread's on-CPU time (`CLAY_BENCH_CLOCK=cpu`), in ns.
struct Clock {
    cpu: bool,
    origin: Instant,
    wall: WallTime,
}

impl Clock {
    fn from_env() -> Clock {
        let cpu = std::env::var("CLAY_BENCH_CLOCK").is_ok_and(|v| v == "cpu");
        if cpu {
            assert!(on_cpu_ns().is_some(), "CLAY_BENCH_CLOCK=cpu needs /proc/thread-self/schedstat");
        }
        Clock { cpu, origin: Instant::now(), wall: WallTime }
    }

    fn now(&self) -> u64 {
        if self.cpu { on_cpu_ns().expect("schedstat") } else { self.origin.elapsed().as_nanos() as u64 }
    }
}

/// Nanoseconds this thread has run on a CPU (the first field of schedstat).
fn on_cpu_ns() -> Option<u64> {
    std::fs::read_to_string("/proc/thread-self/schedstat").ok()?.split_whitespace().next()?.parse().ok()
}

impl Measurement for Clock {
    type Intermediate = u64;
    type Value = Duration;
    fn start(&self) -> u64 {
        self.now()
    }
    fn end(&self, start: u64) -> Duration {
        Duration::from_nanos(self.now() - start)
    }
    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }
    fn zero(&self) -> Duration {
        Duration::ZERO
    }
    fn to_f64(&self, v: &Duration) -> f64 {
        v.as_nanos() as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        self.wall.formatter()
    }
}

fn dense(c: &mut Criterion) {
    let dims = Dims::new2(2048, 2048).unwrap();
    let lattice = Lattice::uniform(dims, 200, 1);
    let mut g = c.benchmark_group("dense-2048");
    g.throughput(Throughput::Elements(dims.len() as u64));
    g.sample_size(20);
    for rule in Rule::ALL {
        let p = Params::new(rule, 100);
        g.bench_function(rule.name(), |b| {
            b.iter_batched_ref(|| lattice.clone(), |l| black_box(step::step(l, &p, 0)), BatchSize::LargeInput)
        });
    }
    g.finish();
}

/// Dense 2048² with a wall every 61 cells: most segments hold one, so
/// their blocks go through the masked lane groups (`lanes::group8_masked`).
fn dense_walls(c: &mut Criterion) {
    let dims = Dims::new2(2048, 2048).unwrap();
    let uniform = Lattice::uniform(dims, 200, 1);
    let walls: Vec<u8> = (0..dims.len()).map(|i| (i % 61 == 30) as u8).collect();
    let mass = uniform.mass().iter().zip(&walls).map(|(&m, &w)| if w == 1 { 0 } else { m }).collect();
    let lattice = Lattice::from_parts(dims, mass, Some(walls)).unwrap();
    let mut g = c.benchmark_group("dense-2048-walls");
    g.throughput(Throughput::Elements(dims.len() as u64));
    g.sample_size(20);
    for rule in Rule::ALL {
        let p = Params::new(rule, 100);
        g.bench_function(rule.name(), |b| {
            b.iter_batched_ref(|| lattice.clone(), |l| black_box(step::step(l, &p, 0)), BatchSize::LargeInput)
        });
    }
    g.finish();
}

fn quiet(c: &mut Criterion) {
    let dims = Dims::new2(2048, 2048).unwrap();
    let mut lattice = Lattice::uniform(dims, 100, 2);
    let p = Params::new(Rule::Prorata, 100);
    let mut g = c.benchmark_group("quiet-2048");
    g.throughput(Throughput::Elements(dims.len() as u64));
    g.bench_function("prorata", |b| b.iter(|| black_box(step::step(&mut lattice, &p, 0))));
    g.finish();
}

/// Dense 3D lattices: `dense-128^3` at step 1 (odd: clipped blocks at every
/// line's ends), `dense-128^3-even` at step 0, `dense-256^3` at step 1.
fn dense_3d(c: &mut Criterion) {
    for (name, side, step) in [("dense-128^3", 128, 1), ("dense-128^3-even", 128, 0), ("dense-256^3", 256, 1)] {
        let dims = Dims::new3(side, side, side).unwrap();
        let lattice = Lattice::uniform(dims, 200, 3);
        let mut g = c.benchmark_group(name);
        g.throughput(Throughput::Elements(dims.len() as u64));
        g.sample_size(if side > 128 { 10 } else { 20 });
        for rule in Rule::ALL {
            let p = Params::new(rule, 100);
            g.bench_function(rule.name(), |b| {
                b.iter_batched_ref(|| lattice.clone(), |l| black_box(step::step(l, &p, step)), BatchSize::LargeInput)
            });
        }
        g.finish();
    }
}

fn press2d(c: &mut Criterion) {
    let mut g = c.benchmark_group("press2d-256");
    g.sample_size(10);
    for rule in Rule::ALL {
        let cfg = ScenarioConfig::new(ScenarioKind::Press2d, rule);
        g.bench_function(rule.name(), |b| {
            b.iter(|| run_scenario(&cfg, &mut Sequential, |_, _| {}).unwrap().total_steps)
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = criterion::Criterion::default().with_measurement(Clock::from_env());
    targets = dense, dense_walls, quiet, dense_3d, press2d
}
criterion_main!(benches);
