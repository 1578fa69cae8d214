//! How long the engine alone takes to apply a unit plate move on a 256²
//! press2d scene (no network, no queue): the baseline for `clay load`'s
//! acknowledgement latency. `cargo run --release -p clay-engine --example apply_latency`.

use std::time::Instant;

use clay_core::scenario::{ScenarioConfig, ScenarioKind, TOP_PLATE, setup};
use clay_core::{Direction, Operation, Rule};
use clay_engine::{Engine, PoolConfig};

fn main() {
    let cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
    let scene = setup(&cfg).expect("press2d").scene;
    let mut engine = Engine::new(scene, cfg.params, PoolConfig::new(1)).expect("engine");
    let mut times = Vec::new();
    for k in 0..20_000u32 {
        let direction =
            if k % 2 == 0 { Direction::DOWN_2D } else { Direction { positive: true, ..Direction::DOWN_2D } };
        let t0 = Instant::now();
        engine.apply(Operation::Move { tool: TOP_PLATE, direction }).expect("the plate moves");
        times.push(t0.elapsed().as_secs_f64() * 1e6);
    }
    times.sort_by(f64::total_cmp);
    let q = |f: f64| times[((times.len() - 1) as f64 * f) as usize];
    println!(
        "engine.apply(unit move), 256² press2d: p50 {:.1} µs, p99 {:.1} µs, max {:.1} µs",
        q(0.5),
        q(0.99),
        q(1.0)
    );
}
