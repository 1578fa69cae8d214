//! `clay`: the clay automaton on the command line (SPEC §7) and the paper's
//! experiments. A thin shell: parsing and validation here, all the work in
//! `clay-core`.

mod bench_cmd;
mod export_cmd;
mod picture;
mod remote;
mod replicas;
mod scenario_cmd;

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Args, Parser, Subcommand};
use clay_core::{AlphaQ16, Params, Rule, npz};
use clay_engine::{Pool, PoolConfig, RunRequest};

#[derive(Parser)]
#[command(
    name = "clay",
    version,
    about = "Virtual clay on Margolus cellular automata (Druon, Crosnier & Brigandat 2003)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run steps J .. J+K-1 on a state file.
    Step(StepArgs),
    /// Run from step J until stable (two quiet steps) or M steps.
    Stabilize(StabilizeArgs),
    /// Run one of the paper's experiments and print its figure-6 table.
    Scenario(scenario_cmd::ScenarioArgs),
    /// Draw a state file as a PNG picture (3D: the middle slice and the shaded clay surface).
    Render(RenderArgs),
    /// Export a state file as npz, png, vti, or its clay surface as stl, obj or ply.
    Export(export_cmd::ExportArgs),
    /// Thread-scaling table: the token engine against a barrier per step.
    Bench(bench_cmd::BenchArgs),
    /// Talk to a running clayd: create, press, stroke, watch, export.
    Remote(remote::RemoteArgs),
    /// Load-test a clayd: sessions × stroking clients × viewers.
    Load(remote::LoadArgs),
    /// Start clayd on loopback, press clay through gRPC, write the frames as PNGs.
    Demo(remote::DemoArgs),
}

/// The automaton's parameters as typed on the command line.
#[derive(Args, Clone)]
pub struct RuleArgs {
    /// Redistribution rule: arata, bingham, sorted or prorata (or 0..3).
    #[arg(long)]
    rule: String,
    /// Threshold T: cells above it are donors.
    #[arg(long)]
    threshold: u32,
    /// Alpha of Arata's rule, a real number mapped to Q16.
    #[arg(long, default_value_t = 0.5)]
    alpha: f64,
    /// Seed of the remainder placement.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

impl RuleArgs {
    fn params(&self) -> Result<Params> {
        Ok(Params::new(self.rule.parse()?, self.threshold)
            .with_alpha(AlphaQ16::from_real(self.alpha)?)
            .with_seed(self.seed))
    }
}

#[derive(Args)]
struct IoArgs {
    /// Input state (.npz with `mass` and optional `obstacle`).
    #[arg(long = "in")]
    input: PathBuf,
    /// Output state.
    #[arg(long)]
    out: PathBuf,
    /// First step index J (its parity picks the block offset).
    #[arg(long, default_value_t = 0)]
    start_step: u64,
    /// Worker threads P.
    #[arg(long, default_value_t = 1)]
    threads: usize,
    #[command(flatten)]
    limit: LimitArgs,
}

#[derive(Args)]
struct StepArgs {
    #[command(flatten)]
    io: IoArgs,
    #[command(flatten)]
    rule: RuleArgs,
    /// Number of steps K.
    #[arg(long, default_value_t = 1)]
    steps: u64,
}

#[derive(Args)]
struct StabilizeArgs {
    #[command(flatten)]
    io: IoArgs,
    #[command(flatten)]
    rule: RuleArgs,
    /// Cap M on the steps run.
    #[arg(long, default_value_t = 100_000)]
    max_steps: u64,
}

#[derive(Args)]
struct RenderArgs {
    /// State file to draw.
    input: PathBuf,
    /// PNG to write.
    #[arg(long)]
    out: PathBuf,
    /// Threshold T that the colour ramp is centred on.
    #[arg(long, default_value_t = 100)]
    threshold: u32,
    #[command(flatten)]
    limit: LimitArgs,
}

/// The most cells a state file may declare unless `--max-cells` says otherwise.
const DEFAULT_MAX_CELLS: usize = 1 << 28;

/// How large a state file the command will read.
#[derive(Args, Clone, Copy)]
pub(crate) struct LimitArgs {
    /// Refuse state files whose arrays hold more than this many cells, before
    /// reading their data (a file's header cannot make `clay` allocate more).
    #[arg(long, env = "CLAY_MAX_CELLS", default_value_t = DEFAULT_MAX_CELLS)]
    pub(crate) max_cells: usize,
}

impl LimitArgs {
    /// Reads a state file, refusing one larger than the limit.
    pub(crate) fn load(self, path: &std::path::Path) -> Result<npz::StateFile> {
        Ok(npz::load_limited(path, self.max_cells)?)
    }
}

/// The pipelined engine's worker pool for `--threads P`.
pub fn pool(p: usize) -> Result<Pool> {
    Ok(Pool::new(PoolConfig::new(p))?)
}

fn run_step(a: StepArgs) -> Result<()> {
    let params = a.rule.params()?;
    let mut pool = pool(a.io.threads)?;
    let mut state = a.io.limit.load(&a.io.input)?.lattice;
    let end = a.io.start_step.checked_add(a.steps).context("invalid parameter `steps`: start + steps overflows")?;
    pool.run(&mut state, RunRequest::steps(&params, a.io.start_step, end - a.io.start_step))?;
    npz::save(&a.io.out, &state)?;
    println!("steps={} total_mass={}", a.steps, state.total_mass());
    Ok(())
}

fn run_stabilize(a: StabilizeArgs) -> Result<()> {
    let params = a.rule.params()?;
    let mut pool = pool(a.io.threads)?;
    let mut state = a.io.limit.load(&a.io.input)?.lattice;
    let end =
        a.io.start_step.checked_add(a.max_steps).context("invalid parameter `max-steps`: start + max overflows")?;
    let run = pool.run(&mut state, RunRequest::until_stable(&params, a.io.start_step, end - a.io.start_step))?;
    npz::save(&a.io.out, &state)?;
    println!("steps={} stable={} total_mass={}", run.steps, run.stable, state.total_mass());
    Ok(())
}

fn run_render(a: RenderArgs) -> Result<()> {
    let state = a.limit.load(&a.input)?;
    let title = a.input.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    picture::render_state(&state.lattice, state.tools.as_deref(), a.threshold, &title, &a.out)
        .with_context(|| format!("rendering {}", a.input.display()))?;
    println!("wrote {}", a.out.display());
    Ok(())
}

fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::try_from_env("CLAY_LOG").unwrap_or_else(|_| "warn".into()))
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Step(a) => run_step(a),
        Command::Stabilize(a) => run_stabilize(a),
        Command::Scenario(a) => scenario_cmd::run(a),
        Command::Render(a) => run_render(a),
        Command::Export(a) => export_cmd::run(a),
        Command::Bench(a) => bench_cmd::run(a),
        Command::Remote(a) => remote::run_remote(a),
        Command::Load(a) => remote::run_load(a),
        Command::Demo(a) => remote::run_demo(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// Rules named on the command line: one, or `all`.
pub fn parse_rules(s: &str) -> Result<Vec<Rule>> {
    if s.eq_ignore_ascii_case("all") { Ok(Rule::ALL.to_vec()) } else { Ok(vec![s.parse()?]) }
}
