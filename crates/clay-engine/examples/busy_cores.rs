//! A driver for before/after runs of the busy-cores figures with binaries of
//! different engine versions in one sitting (`docs/BENCHMARKS.md`, "Busy
//! cores"): `S` `press2d` sessions (bingham, side N) at once, each on a fresh
//! pool of `p` threads, with (`1`) or without (`0`) the busy-cores policy.
//! Prints the wall time until the last ended, the steps of all, steps per
//! second, and per pool its width at the end and (shrinks, trials, kept).
//!
//! `cargo run --release -p clay-engine --example busy_cores -- P ADAPT S [N]`
//! (for an engine without the policy, drop `adapt` from the config).

use std::sync::{Arc, Barrier};
use std::time::Instant;

use clay_core::Rule;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_engine::{Pool, PoolConfig};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let arg = |i: usize, default: usize| args.get(i).map_or(default, |s| s.parse().expect("a number"));
    let (threads, adapt, sessions, size) = (arg(1, 2), arg(2, 1) == 1, arg(3, 1), arg(4, 256));
    let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
    cfg.size = size;
    let go = Arc::new(Barrier::new(sessions + 1));
    let handles: Vec<_> = (0..sessions)
        .map(|_| {
            let go = go.clone();
            std::thread::spawn(move || {
                let mut pool = Pool::new(PoolConfig { adapt, ..PoolConfig::new(threads) }).unwrap();
                go.wait();
                let r = run_scenario(&cfg, &mut pool, |_, _| {}).unwrap();
                (r.total_steps, (pool.effective_workers(), pool.width_changes()))
            })
        })
        .collect();
    go.wait();
    let t0 = Instant::now();
    let (mut steps, mut pools) = (0, Vec::new());
    for h in handles {
        let (s, end) = h.join().unwrap();
        steps += s;
        pools.push(end);
    }
    let wall = t0.elapsed().as_secs_f64();
    println!("{wall:.4} {steps} {:.0} {pools:?}", steps as f64 / wall);
}
