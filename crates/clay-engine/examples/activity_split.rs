//! How evenly a split shares the work of a scenario, counted rather than
//! timed (a loaded host cannot time it): the scenario runs sequentially
//! with a kept activity; before every step the active lines per layer are
//! read, and for `p` workers the busiest worker's share of them is summed
//! over the steps — the pipeline's critical path in active lines — once for
//! the balanced split and once for `Split::weighted` recomputed every `K`
//! steps (the pool's chunks), against the ideal (all lines / p).
//!
//! `cargo run --release -p clay-engine --example activity_split -- SCENARIO RULE K P...`

use clay_core::Rule;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, setup};
use clay_core::step::{Activity, StabilityTracker, step_tracked};
use clay_engine::net::Split;

/// Lines of the busiest worker of `split` under per-layer counts `active`.
fn busiest(split: &Split, active: &[u32]) -> u64 {
    split.bounds().windows(2).map(|b| active[b[0]..b[1]].iter().map(|&a| a as u64).sum::<u64>()).max().unwrap_or(0)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "activity_split SCENARIO RULE K P...";
    let kind: ScenarioKind = args.get(1).expect(usage).parse().expect("scenario");
    let rule: Rule = args.get(2).expect(usage).parse().expect("rule");
    let every: u64 = args.get(3).expect(usage).parse().expect("K");
    let ps: Vec<usize> = args[4..].iter().map(|p| p.parse().expect("P")).collect();
    let cfg = ScenarioConfig::new(kind, rule);
    let mut s = setup(&cfg).expect("scenario");
    let dims = s.scene.lattice().dims();
    let layers = dims.layers();
    let activity = Activity::new(&dims);
    let mut active = Vec::new();
    // Per p: (balanced, weighted, ideal) sums, and the weighted split in use.
    let mut sums = vec![(0u64, 0u64, 0u64); ps.len()];
    let mut weighted: Vec<Split> = ps.iter().map(|&p| Split::balanced(layers, p)).collect();
    let mut step = 0u64;
    for (tool, dir) in s.moves.clone() {
        s.scene.take_touched();
        if s.scene.unit_move(tool, dir).is_err() {
            break;
        }
        if let Some((lo, hi)) = s.scene.take_touched() {
            activity.touch_span(lo, hi);
        }
        let mut tracker = StabilityTracker::default();
        let mut in_run = 0u64;
        loop {
            activity.active_per_layer(&mut active);
            for (k, &p) in ps.iter().enumerate() {
                if in_run.is_multiple_of(every) {
                    weighted[k] = Split::weighted(layers, p, |l| 32 * active[l] as u64 + 1);
                }
                let all: u64 = active.iter().map(|&a| a as u64).sum();
                sums[k].0 += busiest(&Split::balanced(layers, p), &active);
                sums[k].1 += busiest(&weighted[k], &active);
                sums[k].2 += all.div_ceil(p as u64);
            }
            let moved = step_tracked(s.scene.lattice_mut(), &cfg.params, step, &activity);
            step += 1;
            in_run += 1;
            if tracker.record(moved) || in_run >= cfg.max_steps {
                break;
            }
        }
    }
    println!("{} {} ({step} steps), split recomputed every {every} steps:", kind.name(), rule.name());
    for (k, &p) in ps.iter().enumerate() {
        let (b, w, i) = sums[k];
        println!(
            "  p={p:2}: busiest worker's active lines, summed over steps: balanced {b}, weighted {w} \
             (ideal {i}); balanced/weighted {:.2}",
            b as f64 / w.max(1) as f64
        );
    }
}
