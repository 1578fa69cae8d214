//! `clay scenario`: one of the paper's experiments for one rule or all,
//! printed as a table like the paper's figure 6, optionally written out as
//! states, pictures and a plot.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, ScenarioReport, interior_density_stats, run_scenario};
use clay_core::{AlphaQ16, defaults, npz};
use indicatif::{ProgressBar, ProgressStyle};

use crate::picture::{self, Series};

#[derive(Args)]
pub(crate) struct ScenarioArgs {
    /// press2d, cube-small-plate, cube-big-plate or cube-two-plates.
    name: String,
    /// A rule, or `all` for the four of them.
    #[arg(long, default_value = "all")]
    rule: String,
    /// Lattice side N (default: 256 in 2D, 96 in 3D).
    #[arg(long)]
    size: Option<usize>,
    #[arg(long, default_value_t = defaults::THRESHOLD)]
    threshold: u32,
    /// Mass of each clay cell at the start.
    #[arg(long, default_value_t = defaults::M0)]
    m0: u32,
    #[arg(long, default_value_t = defaults::ALPHA)]
    alpha: f64,
    #[arg(long, default_value_t = defaults::SEED)]
    seed: u64,
    /// Cap of each run to stability.
    #[arg(long, default_value_t = defaults::MAX_STEPS)]
    max_steps: u64,
    /// Worker threads.
    #[arg(long, default_value_t = 1)]
    threads: usize,
    /// Folder for the final states (.npz), their pictures and the plot.
    #[arg(long)]
    out: Option<PathBuf>,
}

pub(crate) fn run(a: ScenarioArgs) -> Result<()> {
    let kind: ScenarioKind = a.name.parse()?;
    let rules = crate::args::parse_rules(&a.rule)?;
    let mut pool = crate::args::pool(a.threads)?;
    let alpha = AlphaQ16::from_real(a.alpha)?;
    if a.max_steps == 0 {
        bail!("invalid parameter `max-steps`: must be at least 1");
    }
    if let Some(dir) = &a.out {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let mut reports = Vec::new();
    for rule in rules {
        let mut cfg = ScenarioConfig::new(kind, rule);
        cfg.size = a.size.unwrap_or(kind.default_size());
        cfg.params = cfg.params.with_alpha(alpha).with_seed(a.seed);
        cfg.params.threshold = a.threshold;
        cfg.m0 = a.m0;
        cfg.max_steps = a.max_steps;
        let bar = ProgressBar::new(0).with_style(
            ProgressStyle::with_template("{prefix:>8} [{bar:30}] {pos}/{len} moves, {elapsed}")
                .expect("static template")
                .progress_chars("=> "),
        );
        bar.set_prefix(rule.name());
        let report = run_scenario(&cfg, &mut pool, |done, planned| {
            bar.set_length(planned);
            bar.set_position(done);
        })?;
        bar.finish_and_clear();
        tracing::info!(rule = rule.name(), moves = report.unit_moves, steps = report.total_steps, "scenario run done");
        if let Some(dir) = &a.out {
            let lattice = report.final_scene.lattice();
            let stem = format!("{}-{}", kind.name(), rule.name());
            npz::save(&dir.join(format!("{stem}.npz")), lattice)?;
            picture::render_state(
                lattice,
                None,
                cfg.params.threshold,
                &format!("{} / {rule}", kind.name()),
                &dir.join(format!("{stem}.png")),
            )?;
        }
        reports.push(report);
    }
    print_table(kind, &reports);
    if let Some(dir) = &a.out {
        let series: Vec<Series> =
            reports.iter().map(|r| Series::indexed(r.config.params.rule.name(), &r.steps_per_move)).collect();
        let path = dir.join(format!("{}-steps.png", kind.name()));
        picture::line_plot(
            &format!("{}: steps to stability after each unit move", kind.name()),
            "unit move",
            "steps",
            &series,
            &path,
        )?;
        println!(
            "wrote states, pictures and {} to {}",
            path.file_name().unwrap_or_default().to_string_lossy(),
            dir.display()
        );
    }
    Ok(())
}

fn print_table(kind: ScenarioKind, reports: &[ScenarioReport]) {
    let size = reports.first().map(|r| r.config.size).unwrap_or(0);
    println!("{} N={size}", kind.name());
    println!(
        "{:<8} {:>6} {:>10} {:>14} {:>7} {:>10} {:>8} {:>7} {:>9} {:>7}",
        "rule", "moves", "steps", "max steps/move", "capped", "wall", "mean", "CV", "CV inner", "at T"
    );
    for r in reports {
        println!(
            "{:<8} {:>6} {:>10} {:>14} {:>7} {:>9.3}s {:>8.2} {:>7.4} {:>9.4} {:>6.1}%",
            r.config.params.rule.name(),
            r.unit_moves,
            r.total_steps,
            r.max_steps_per_move(),
            r.capped_runs,
            r.wall.as_secs_f64(),
            r.stats.mean,
            r.stats.cv,
            interior_density_stats(r.final_scene.lattice(), r.config.params.threshold).cv,
            100.0 * r.stats.at_threshold,
        );
    }
    for r in reports {
        if let Some(why) = &r.refused {
            println!("{}: stopped early: {why}", r.config.params.rule.name());
        }
    }
}
