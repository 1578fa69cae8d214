//! The token engine against the barrier-per-step baseline, on a dense 256²
//! lattice (where synchronisation dominates) and a dense 2048² one.
//! `cargo bench -p clay-engine`; `clay bench` prints the full scaling table.

use std::hint::black_box;

use clay_core::rule::splitmix64;
use clay_core::{Dims, Lattice, Params, Rule};
use clay_engine::baseline::run_with_barriers;
use clay_engine::{Pool, PoolConfig, RunRequest};
use criterion::{BatchSize, Criterion, Throughput, criterion_group, criterion_main};

fn uniform(side: usize) -> Lattice {
    let dims = Dims::new2(side, side).unwrap();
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
            let mut pool = Pool::new(PoolConfig::new(t)).unwrap();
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

criterion_group!(benches, scaling);
criterion_main!(benches);
