//! Criterion benchmarks of the hot paths: one step on a dense 2048² lattice
//! (every block active: the 2D lane kernels) per rule, a quiet 2048² lattice
//! (no donor), a dense 128³ lattice per rule (the 3D lane kernels), and the
//! press2d experiment end to end per rule.
//!
//! `cargo bench -p clay-core --bench automaton`; throughput is in cells/s.

use std::hint::black_box;

use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_core::{Dims, Lattice, Params, Rule, Sequential, step};
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};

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

fn quiet(c: &mut Criterion) {
    let dims = Dims::new2(2048, 2048).unwrap();
    let mut lattice = Lattice::uniform(dims, 100, 2);
    let p = Params::new(Rule::Prorata, 100);
    let mut g = c.benchmark_group("quiet-2048");
    g.throughput(Throughput::Elements(dims.len() as u64));
    g.bench_function("prorata", |b| b.iter(|| black_box(step::step(&mut lattice, &p, 0))));
    g.finish();
}

fn dense_3d(c: &mut Criterion) {
    let dims = Dims::new3(128, 128, 128).unwrap();
    let lattice = Lattice::uniform(dims, 200, 3);
    let mut g = c.benchmark_group("dense-128^3");
    g.throughput(Throughput::Elements(dims.len() as u64));
    g.sample_size(20);
    for rule in Rule::ALL {
        let p = Params::new(rule, 100);
        g.bench_function(rule.name(), |b| {
            b.iter_batched_ref(|| lattice.clone(), |l| black_box(step::step(l, &p, 1)), BatchSize::LargeInput)
        });
    }
    g.finish();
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

criterion_group!(benches, dense, quiet, dense_3d, press2d);
criterion_main!(benches);
