//! `clay bench`: the thread-scaling table. Each workload runs on the token
//! engine and on the barrier-per-step baseline for p = 1..N threads; medians
//! of repeated runs, speedup and efficiency against p = 1.
//!
//! `--workload oversubscribed` (not part of `all`) measures the engine on
//! cores it does not have to itself: `press2d` at p = 1 and p = 2 while
//! CPU-bound background threads spin on every core, and several `press2d`
//! sessions at once at p = 1 and p = 2; p = 2 both with a fixed width and
//! with the pool's busy-cores policy.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use anyhow::{Result, bail};
use clap::Args;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_core::{Dims, Lattice, Params, Rule};
use clay_engine::baseline::{BarrierAutomaton, run_with_barriers};
use clay_engine::{Pool, PoolConfig, RunRequest};
use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use crate::picture::{Series, line_plot};

#[derive(Args)]
pub(crate) struct BenchArgs {
    /// dense-2048, dense-256, spot, press2d, dense-3d, all (those five), or
    /// oversubscribed.
    #[arg(long, default_value = "all")]
    workload: String,
    /// oversubscribed: CPU-bound background threads (default: one per core).
    #[arg(long)]
    background: Option<usize>,
    /// oversubscribed: sessions run at once (default 8).
    #[arg(long, default_value_t = 8)]
    sessions: usize,
    /// Thread counts, e.g. `1,2,4` (default: 1 up to the cores there are).
    #[arg(long, value_delimiter = ',')]
    threads: Vec<usize>,
    /// Runs per measurement; the median is reported.
    #[arg(long, default_value_t = 5)]
    repeat: usize,
    /// Smaller lattices, for a quick look (and for tests).
    #[arg(long)]
    quick: bool,
    /// One JSON document instead of the table.
    #[arg(long)]
    json: bool,
    /// Pools of exactly the thread count asked for: the busy-cores policy
    /// off, so that the table measures the split itself (a thread-scaling
    /// table on a machine of its own). By default the pools behave as in
    /// production, which may run fewer workers than asked.
    #[arg(long)]
    fixed_width: bool,
    /// Also draw the token engine's speedup against p, one line per
    /// workload, beside ideal scaling, into this PNG file.
    #[arg(long, value_name = "FILE")]
    plot: Option<std::path::PathBuf>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Workload {
    Dense2048,
    Dense256,
    Spot,
    Press2d,
    Dense3d,
}

impl Workload {
    const ALL: [Workload; 5] =
        [Workload::Dense2048, Workload::Dense256, Workload::Spot, Workload::Press2d, Workload::Dense3d];
    fn name(self) -> &'static str {
        match self {
            Workload::Dense2048 => "dense-2048",
            Workload::Dense256 => "dense-256",
            Workload::Spot => "spot",
            Workload::Press2d => "press2d",
            Workload::Dense3d => "dense-3d",
        }
    }
    fn describe(self, quick: bool) -> String {
        let q = |a: &str, b: &str| if quick { a.to_string() } else { b.to_string() };
        match self {
            Workload::Dense2048 => {
                q("512² prorata, masses uniform 0..=2T, 10 steps", "2048² prorata, masses uniform 0..=2T, 10 steps")
            }
            Workload::Dense256 => q("256² prorata, 100 steps", "256² prorata, 400 steps"),
            Workload::Spot => {
                q("512² settled, 32² overloaded spot, 50 steps", "2048² settled, 32² overloaded spot, 50 steps")
            }
            Workload::Press2d => q("press2d N=96 bingham, whole experiment", "press2d N=256 bingham, whole experiment"),
            Workload::Dense3d => q("64³ prorata, 4 steps", "256³ prorata, 3 steps"),
        }
    }
}

#[derive(Serialize)]
struct Row {
    workload: &'static str,
    threads: usize,
    /// The pool ran exactly `threads` workers (`--fixed-width`).
    fixed_width: bool,
    /// The workers the busy-cores policy had the pool on at the end (with
    /// `fixed_width`, `threads`).
    workers_at_end: usize,
    steps: u64,
    cells: u64,
    seconds: f64,
    steps_per_s: f64,
    cell_updates_per_s: f64,
    speedup: f64,
    efficiency: f64,
    barrier_seconds: f64,
    barrier_steps_per_s: f64,
    token_over_barrier: f64,
    /// The median over the repeats of each one's barrier time over its
    /// token time: the two runs of a repeat are back to back (in turns
    /// first), so a host whose speed drifts between repeats moves both.
    token_over_barrier_paired: f64,
    /// The share of the token engine's worker time spent waiting for a
    /// neighbour's token, over every repeat (`Pool::token_waits`; 0 at
    /// p = 1): the hand-off's cost, and any imbalance of the split.
    token_waiting: f64,
    /// The kernels' lanes (`clay_core::lanes_in_use`): `avx512`, `avx2` or
    /// `portable`.
    lanes: &'static str,
}

/// A prepared workload: the lattice it starts from and how many steps.
struct Case {
    lattice: Lattice,
    params: Params,
    steps: u64,
}

fn case(w: Workload, quick: bool) -> Option<Case> {
    let t = 100;
    let prorata = Params::new(Rule::Prorata, t);
    let side = if quick { 512 } else { 2048 };
    Some(match w {
        Workload::Dense2048 => {
            Case { lattice: Lattice::uniform(Dims::new2(side, side).unwrap(), 2 * t, 1), params: prorata, steps: 10 }
        }
        Workload::Dense256 => Case {
            lattice: Lattice::uniform(Dims::new2(256, 256).unwrap(), 2 * t, 2),
            params: prorata,
            steps: if quick { 100 } else { 400 },
        },
        Workload::Spot => {
            let dims = Dims::new2(side, side).unwrap();
            let mut lattice = Lattice::uniform(dims, t, 3);
            for y in side / 2 - 16..side / 2 + 16 {
                for x in side / 2 - 16..side / 2 + 16 {
                    lattice.set_mass([x, y, 0], 4 * t).unwrap();
                }
            }
            Case { lattice, params: prorata, steps: 50 }
        }
        Workload::Dense3d => {
            let n = if quick { 64 } else { 256 };
            Case {
                lattice: Lattice::uniform(Dims::new3(n, n, n).unwrap(), 2 * t, 4),
                params: prorata,
                steps: if quick { 4 } else { 3 },
            }
        }
        Workload::Press2d => return None,
    })
}

fn median(mut v: Vec<Duration>) -> Duration {
    v.sort();
    v[v.len() / 2]
}

/// The median of `barrier[i] / token[i]` over the repeats.
fn paired_ratio(token: &[Duration], barrier: &[Duration]) -> f64 {
    let mut r: Vec<f64> =
        token.iter().zip(barrier).map(|(t, b)| b.as_secs_f64().max(1e-9) / t.as_secs_f64().max(1e-9)).collect();
    r.sort_by(f64::total_cmp);
    r[r.len() / 2]
}

/// `repeat` pairs of timed runs: `time(true)` times the token engine,
/// `time(false)` the barrier baseline, each going first in turn, so that
/// neither always meets the caches (or the clock) the other left.
/// Returns the token engine's times and the barrier's, pair by pair.
fn timed_pairs(
    repeat: usize,
    mut time: impl FnMut(bool) -> Result<Duration>,
) -> Result<(Vec<Duration>, Vec<Duration>)> {
    let (mut token, mut barrier) = (Vec::with_capacity(repeat), Vec::with_capacity(repeat));
    for i in 0..repeat {
        let token_first = i % 2 == 0;
        for token_engine in [token_first, !token_first] {
            let t = time(token_engine)?;
            if token_engine { token.push(t) } else { barrier.push(t) }
        }
    }
    Ok((token, barrier))
}

/// One workload at one thread count, timed.
struct Measured {
    steps: u64,
    cells: u64,
    token: Duration,
    barrier: Duration,
    /// [`paired_ratio`] of the repeats.
    paired: f64,
    /// The token runs' [`clay_engine::TokenWaits::share`].
    waiting: f64,
    /// The token pool's workers at the end.
    workers_at_end: usize,
}

/// Times one workload at one thread count.
fn measure(w: Workload, quick: bool, threads: usize, fixed_width: bool, repeat: usize) -> Result<Measured> {
    let mut pool = Pool::new(PoolConfig { adapt: !fixed_width, ..PoolConfig::new(threads) })?;
    let (steps, cells, token, barrier) = if let Some(c) = case(w, quick) {
        let cells = c.lattice.dims().len() as u64;
        let (token, barrier) = timed_pairs(repeat, |token_engine| {
            let mut l = c.lattice.clone();
            let t0 = Instant::now();
            if token_engine {
                pool.run(&mut l, RunRequest::steps(&c.params, 0, c.steps))?;
            } else {
                run_with_barriers(&mut l, &c.params, 0, c.steps, threads, false);
            }
            Ok(t0.elapsed())
        })?;
        (c.steps, cells, token, barrier)
    } else {
        let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
        cfg.size = if quick { 96 } else { 256 };
        let cells = (cfg.size * cfg.size) as u64;
        let mut steps = 0;
        let (token, barrier) = timed_pairs(repeat, |token_engine| {
            Ok(if token_engine {
                let r = run_scenario(&cfg, &mut pool, |_, _| {})?;
                steps = r.total_steps;
                r.wall
            } else {
                run_scenario(&cfg, &mut BarrierAutomaton { threads }, |_, _| {})?.wall
            })
        })?;
        (steps, cells, token, barrier)
    };
    Ok(Measured {
        steps,
        cells,
        paired: paired_ratio(&token, &barrier),
        // The pool is this measurement's own: its totals are the token runs'.
        waiting: pool.token_waits().share(),
        token: median(token),
        barrier: median(barrier),
        workers_at_end: pool.effective_workers(),
    })
}

pub(crate) fn run(a: BenchArgs) -> Result<()> {
    if a.workload == "oversubscribed" {
        return oversubscribed(&a);
    }
    let workloads: Vec<Workload> = if a.workload == "all" {
        Workload::ALL.to_vec()
    } else {
        match Workload::ALL.into_iter().find(|w| w.name() == a.workload) {
            Some(w) => vec![w],
            None => {
                bail!(
                    "unknown workload `{}` (known: dense-2048, dense-256, spot, press2d, dense-3d, all, oversubscribed)",
                    a.workload
                )
            }
        }
    };
    let threads = if a.threads.is_empty() {
        (1..=std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)).collect()
    } else {
        a.threads.clone()
    };
    if let Some(&p) = threads.iter().find(|&&p| p == 0 || p > clay_engine::MAX_WORKERS) {
        bail!("invalid parameter `threads`: {p} is outside 1..={}", clay_engine::MAX_WORKERS);
    }
    if a.repeat == 0 {
        bail!("invalid parameter `repeat`: must be at least 1");
    }
    let bar = ProgressBar::new((workloads.len() * threads.len()) as u64).with_style(
        ProgressStyle::with_template("{msg:>22} [{bar:30}] {pos}/{len}, {elapsed}")
            .expect("static template")
            .progress_chars("=> "),
    );
    let mut rows = Vec::new();
    for &w in &workloads {
        let mut base: Option<f64> = None;
        for &p in &threads {
            bar.set_message(format!("{} p={p}", w.name()));
            let Measured { steps, cells, token, barrier, paired, waiting, workers_at_end } =
                measure(w, a.quick, p, a.fixed_width, a.repeat)?;
            let secs = token.as_secs_f64().max(1e-9);
            let bsecs = barrier.as_secs_f64().max(1e-9);
            let sps = steps as f64 / secs;
            let first = *base.get_or_insert(sps);
            rows.push(Row {
                workload: w.name(),
                threads: p,
                fixed_width: a.fixed_width,
                workers_at_end,
                steps,
                cells,
                seconds: secs,
                steps_per_s: sps,
                cell_updates_per_s: sps * cells as f64,
                speedup: sps / first,
                efficiency: sps / first / p as f64,
                barrier_seconds: bsecs,
                barrier_steps_per_s: steps as f64 / bsecs,
                token_over_barrier: bsecs / secs,
                token_over_barrier_paired: paired,
                token_waiting: waiting,
                lanes: clay_core::lanes_in_use().name(),
            });
            bar.inc(1);
        }
    }
    bar.finish_and_clear();
    if let Some(path) = &a.plot {
        plot_speedups(&workloads, &rows, a.fixed_width, path)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(());
    }
    let pools = if a.fixed_width { "fixed-width pools" } else { "pools with the busy-cores policy" };
    let lanes = clay_core::lanes_in_use().name();
    for &w in &workloads {
        println!("{} — {}, {pools}, {lanes} lanes", w.name(), w.describe(a.quick));
        println!(
            "{:>3} {:>10} {:>12} {:>8} {:>6} {:>12} {:>9} {:>9} {:>6}",
            "p", "steps/s", "cell-upd/s", "speedup", "effic", "barrier st/s", "token/bar", "paired", "waits"
        );
        for r in rows.iter().filter(|r| r.workload == w.name()) {
            println!(
                "{:>3} {:>10.1} {:>11.1}M {:>7.2}x {:>5.0}% {:>12.1} {:>8.2}x {:>8.2}x {:>5.1}%",
                r.threads,
                r.steps_per_s,
                r.cell_updates_per_s / 1e6,
                r.speedup,
                100.0 * r.efficiency,
                r.barrier_steps_per_s,
                r.token_over_barrier,
                r.token_over_barrier_paired,
                100.0 * r.token_waiting
            );
        }
        println!();
    }
    Ok(())
}

/// The token engine's speedup against p per workload, and ideal scaling.
fn plot_speedups(workloads: &[Workload], rows: &[Row], fixed_width: bool, path: &std::path::Path) -> Result<()> {
    let mut series: Vec<Series> = workloads
        .iter()
        .map(|w| Series {
            label: w.name().into(),
            points: rows.iter().filter(|r| r.workload == w.name()).map(|r| (r.threads as f64, r.speedup)).collect(),
            reference: false,
        })
        .collect();
    // Speedups are against each workload's first thread count.
    let p_first = rows.first().map_or(1, |r| r.threads) as f64;
    let p_max = rows.iter().map(|r| r.threads).max().unwrap_or(1) as f64;
    series.push(Series {
        label: "ideal".into(),
        points: vec![(p_first, 1.0), (p_max, p_max / p_first)],
        reference: true,
    });
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let pools = if fixed_width { "fixed width" } else { "busy-cores policy" };
    line_plot(
        &format!("clay bench: speedup against p = {p_first} ({cores} cores, {pools})"),
        "worker threads p",
        "speedup",
        &series,
        path,
    )
}

/// CPU-bound threads that spin until dropped.
struct Background {
    stop: Arc<AtomicBool>,
    threads: Vec<JoinHandle<()>>,
}

impl Background {
    fn start(n: usize) -> Result<Background> {
        let stop = Arc::new(AtomicBool::new(false));
        let mut threads = Vec::with_capacity(n);
        for i in 0..n {
            let stop = stop.clone();
            threads.push(std::thread::Builder::new().name(format!("clay-bench-load-{i}")).spawn(move || {
                let mut x = i as u64;
                while !stop.load(Ordering::Relaxed) {
                    for _ in 0..1000 {
                        x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
                    }
                }
            })?);
        }
        Ok(Background { stop, threads })
    }
}

impl Drop for Background {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        for t in self.threads.drain(..) {
            let _ = t.join();
        }
    }
}

/// One configuration of the oversubscribed workload.
#[derive(Clone, Copy, PartialEq, Eq)]
struct Width {
    threads: usize,
    adapt: bool,
}

impl Width {
    const ALL: [Width; 3] =
        [Width { threads: 1, adapt: true }, Width { threads: 2, adapt: false }, Width { threads: 2, adapt: true }];
    fn name(self) -> &'static str {
        match (self.threads, self.adapt) {
            (1, _) => "p=1",
            (_, false) => "p=2 fixed width",
            _ => "p=2 busy-cores policy",
        }
    }
    fn pool(self) -> Result<Pool> {
        Ok(Pool::new(PoolConfig { adapt: self.adapt, ..PoolConfig::new(self.threads) })?)
    }
}

#[derive(Serialize)]
struct OverRow {
    figure: &'static str,
    config: &'static str,
    threads: usize,
    adapt: bool,
    /// Median wall time of one experiment (figure 1) or of all sessions' experiments (figure 2).
    seconds: f64,
    /// Steps per second, summed over sessions.
    steps_per_s: f64,
    /// Against p = 1: time ratio (figure 1) or throughput ratio (figure 2).
    against_p1: f64,
    /// Workers the pools ran on at the end (median over pools and repeats).
    workers_after: usize,
    /// Over all pools and repeats: times a pool shrank, tried more workers.
    shrinks: u64,
    trials: u64,
}

/// What the runs of one configuration measured.
#[derive(Clone, Default)]
struct Tally {
    walls: Vec<Duration>,
    widths: Vec<usize>,
    steps: u64,
    shrinks: u64,
    trials: u64,
}

impl Tally {
    fn add(&mut self, steps: u64, wall: Duration, pools: &[PoolEnd]) {
        self.walls.push(wall);
        self.steps = steps;
        for &(w, (shrinks, trials, _)) in pools {
            self.widths.push(w);
            self.shrinks += shrinks;
            self.trials += trials;
        }
    }
}

/// Per pool: workers at the end, and (shrinks, trials, kept).
type PoolEnd = (usize, (u64, u64, u64));

/// One `press2d` on a fresh pool: (steps, wall, how the pool ended).
fn press2d_once(cfg: &ScenarioConfig, w: Width) -> Result<(u64, Duration, PoolEnd)> {
    let mut pool = w.pool()?;
    let r = run_scenario(cfg, &mut pool, |_, _| {})?;
    Ok((r.total_steps, r.wall, (pool.effective_workers(), pool.width_changes())))
}

/// `sessions` threads, each one `press2d` on its own pool, started together:
/// (steps of all, wall until the last ended, how each pool ended).
fn sessions_once(cfg: &ScenarioConfig, w: Width, sessions: usize) -> Result<(u64, Duration, Vec<PoolEnd>)> {
    let go = Arc::new(std::sync::Barrier::new(sessions + 1));
    let handles: Vec<_> = (0..sessions)
        .map(|_| {
            let (cfg, go) = (*cfg, go.clone());
            std::thread::spawn(move || -> Result<(u64, PoolEnd)> {
                let mut pool = w.pool()?;
                go.wait();
                let r = run_scenario(&cfg, &mut pool, |_, _| {})?;
                Ok((r.total_steps, (pool.effective_workers(), pool.width_changes())))
            })
        })
        .collect();
    go.wait();
    let t0 = Instant::now();
    let (mut steps, mut widths) = (0, Vec::new());
    for h in handles {
        let (s, wa) = h.join().map_err(|_| anyhow::anyhow!("a session thread panicked"))??;
        steps += s;
        widths.push(wa);
    }
    Ok((steps, t0.elapsed(), widths))
}

fn median_usize(mut v: Vec<usize>) -> usize {
    v.sort();
    v[v.len() / 2]
}

fn oversubscribed(a: &BenchArgs) -> Result<()> {
    if a.repeat == 0 {
        bail!("invalid parameter `repeat`: must be at least 1");
    }
    if a.sessions == 0 {
        bail!("invalid parameter `sessions`: must be at least 1");
    }
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let background = a.background.unwrap_or(cores);
    let mut cfg = ScenarioConfig::new(ScenarioKind::Press2d, Rule::Bingham);
    cfg.size = if a.quick { 128 } else { 256 };
    let bar = ProgressBar::new((2 * a.repeat * Width::ALL.len()) as u64).with_style(
        ProgressStyle::with_template("{msg:>32} [{bar:30}] {pos}/{len}, {elapsed}")
            .expect("static template")
            .progress_chars("=> "),
    );
    // Figure 1: one session among CPU-bound threads. The configurations
    // take turns, so that a change in the rest of the machine's load falls
    // on all of them.
    let mut one = vec![Tally::default(); Width::ALL.len()];
    {
        let _load = Background::start(background)?;
        for _ in 0..a.repeat {
            for (k, &w) in Width::ALL.iter().enumerate() {
                bar.set_message(format!("{background} busy threads, {}", w.name()));
                let (steps, wall, end) = press2d_once(&cfg, w)?;
                one[k].add(steps, wall, &[end]);
                bar.inc(1);
            }
        }
    }
    // Figure 2: many sessions at once, nothing else.
    let mut many = vec![Tally::default(); Width::ALL.len()];
    for _ in 0..a.repeat {
        for (k, &w) in Width::ALL.iter().enumerate() {
            bar.set_message(format!("{} sessions, {}", a.sessions, w.name()));
            let (steps, wall, ends) = sessions_once(&cfg, w, a.sessions)?;
            many[k].add(steps, wall, &ends);
            bar.inc(1);
        }
    }
    bar.finish_and_clear();

    let mut rows = Vec::new();
    for (figure, tallies) in [("busy-threads", &one), ("sessions", &many)] {
        let p1 = median(tallies[0].walls.clone()).as_secs_f64();
        for (t, &w) in tallies.iter().zip(&Width::ALL) {
            let secs = median(t.walls.clone()).as_secs_f64();
            rows.push(OverRow {
                figure,
                config: w.name(),
                threads: w.threads,
                adapt: w.adapt,
                seconds: secs,
                steps_per_s: t.steps as f64 / secs,
                // Figure 1 compares times (lower is better), figure 2 throughput.
                against_p1: if figure == "sessions" { p1 / secs } else { secs / p1 },
                workers_after: median_usize(t.widths.clone()),
                shrinks: t.shrinks,
                trials: t.trials,
            });
        }
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
        return Ok(());
    }
    let n = cfg.size;
    println!(
        "oversubscribed 1 — press2d N={n} bingham among {background} CPU-bound threads on {cores} cores, medians of {}",
        a.repeat
    );
    print_figure(&rows, "busy-threads");
    let ratio = rows[2].against_p1;
    println!(
        "  goal: p=2 at most 1.15x the time of p=1 — {ratio:.2}x, {}",
        if ratio <= 1.15 { "met" } else { "not met" }
    );
    println!();
    println!(
        "oversubscribed 2 — {} press2d N={n} bingham sessions at once on {cores} cores, nothing else, medians of {}",
        a.sessions, a.repeat
    );
    print_figure(&rows, "sessions");
    let ratio = rows[5].against_p1;
    println!(
        "  goal: {s} x p=2 at least the throughput of {s} x p=1 — {ratio:.2}x, {}",
        if ratio >= 1.0 { "met" } else { "not met" },
        s = a.sessions
    );
    Ok(())
}

/// One figure's rows of the oversubscribed workload, as a table.
fn print_figure(rows: &[OverRow], figure: &str) {
    println!(
        "{:>24} {:>9} {:>11} {:>8} {:>13} {:>7} {:>6}",
        "config", "wall s", "steps/s", "vs p=1", "workers after", "shrinks", "trials"
    );
    for r in rows.iter().filter(|r| r.figure == figure) {
        println!(
            "{:>24} {:>9.3} {:>11.0} {:>7.2}x {:>13} {:>7} {:>6}",
            r.config, r.seconds, r.steps_per_s, r.against_p1, r.workers_after, r.shrinks, r.trials
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn timed_pairs_take_turns_going_first_and_keep_each_engines_times_apart() {
        let mut calls = Vec::new();
        let (token, barrier) = timed_pairs(3, |token_engine| {
            calls.push(token_engine);
            Ok(Duration::from_millis(if token_engine { 1 } else { 2 }))
        })
        .unwrap();
        assert_eq!(calls, [true, false, false, true, true, false]);
        assert_eq!(token, [Duration::from_millis(1); 3]);
        assert_eq!(barrier, [Duration::from_millis(2); 3]);
    }

    /// A host that slows down between repeats moves both runs of a
    /// repeat: the paired ratio sees through it, the ratio of medians
    /// need not.
    #[test]
    fn the_paired_ratio_is_the_median_of_each_repeats_own_ratio() {
        let ms = |v: &[u64]| v.iter().map(|&m| Duration::from_millis(m)).collect::<Vec<_>>();
        // Each repeat: barrier 1.5x the token engine's time, the host
        // three times slower every repeat.
        let (token, barrier) = (ms(&[100, 300, 900]), ms(&[150, 450, 1350]));
        assert!((paired_ratio(&token, &barrier) - 1.5).abs() < 1e-9);
        // One repeat disturbed: its ratio is outvoted.
        let (token, barrier) = (ms(&[100, 300, 900, 100, 100]), ms(&[150, 450, 1350, 900, 150]));
        assert!((paired_ratio(&token, &barrier) - 1.5).abs() < 1e-9);
        let medians = median(barrier).as_secs_f64() / median(token).as_secs_f64();
        assert!((medians - 1.5).abs() > 0.1, "{medians}: the drift shows in the ratio of medians");
    }
}
