//! Whether layers that follow the active lines pay: one scenario run on a
//! fresh pool of `p` threads with the balanced split and with the split
//! that follows the activity (`PoolConfig::follow_activity`), alternating,
//! `R` rounds; prints per round and the medians of wall time and the
//! process's on-CPU time (all threads, `/proc/self/task/*/schedstat`), and
//! checks that both give the same steps and final state.
//!
//! `cargo run --release -p clay-engine --example follow_activity -- SCENARIO RULE P R [ADAPT]`
//! (`ADAPT` 0: a fixed width, without the busy-cores policy, which on a
//! loaded host may shrink both arms to one worker).

use std::time::Instant;

use clay_core::Rule;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_engine::{Pool, PoolConfig};

/// On-CPU nanoseconds of every thread of this process so far (threads that
/// ended are not counted, so read it while the pool is alive).
fn process_cpu_ns() -> u64 {
    let Ok(tasks) = std::fs::read_dir("/proc/self/task") else { return 0 };
    tasks
        .filter_map(|t| std::fs::read_to_string(t.ok()?.path().join("schedstat")).ok())
        .filter_map(|s| s.split_whitespace().next()?.parse::<u64>().ok())
        .sum()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "follow_activity SCENARIO RULE P ROUNDS [ADAPT]";
    let kind: ScenarioKind = args.get(1).expect(usage).parse().expect("scenario");
    let rule: Rule = args.get(2).expect(usage).parse().expect("rule");
    let p: usize = args.get(3).expect(usage).parse().expect("P");
    let rounds: usize = args.get(4).map_or(3, |r| r.parse().expect("ROUNDS"));
    let adapt = args.get(5).is_none_or(|a| a != "0");
    let cfg = ScenarioConfig::new(kind, rule);
    let mut times: [Vec<(f64, f64)>; 2] = [Vec::new(), Vec::new()];
    let mut reference = None;
    for r in 0..rounds {
        let order = if r % 2 == 0 { [false, true] } else { [true, false] };
        for follow in order {
            let config = PoolConfig { follow_activity: follow, adapt, ..PoolConfig::new(p) };
            let mut pool = Pool::new(config).expect("pool");
            let cpu0 = process_cpu_ns();
            let t0 = Instant::now();
            let report = run_scenario(&cfg, &mut pool, |_, _| {}).expect("scenario");
            let wall = t0.elapsed().as_secs_f64();
            let cpu = (process_cpu_ns() - cpu0) as f64 * 1e-9;
            drop(pool);
            let outcome = (report.total_steps, report.final_scene.lattice().clone());
            match &reference {
                None => reference = Some(outcome),
                Some(want) => assert!(*want == outcome, "follow={follow} gave other bits"),
            }
            println!("round {r} follow={follow}: wall {wall:.3} s, cpu {cpu:.3} s, steps {}", report.total_steps);
            times[follow as usize].push((wall, cpu));
        }
    }
    for (follow, t) in times.iter().enumerate() {
        let mut wall: Vec<f64> = t.iter().map(|x| x.0).collect();
        let mut cpu: Vec<f64> = t.iter().map(|x| x.1).collect();
        println!(
            "{} {} p={p} adapt={adapt} follow={}: median wall {:.3} s, median cpu {:.3} s ({} rounds)",
            kind.name(),
            rule.name(),
            follow == 1,
            median(&mut wall),
            median(&mut cpu),
            t.len()
        );
    }
}
