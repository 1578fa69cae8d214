//! `clay`: the clay automaton on the command line (SPEC §7) and the paper's
//! experiments. A thin shell: the subcommands and their dispatch here, each
//! subcommand in its module under `cmd/`, the work in `clay-core`,
//! `clay-engine` and `clay-export` (and, for the gRPC commands, in
//! `clay-client`).

mod args;
mod cmd;
mod picture;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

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
    Step(cmd::step::StepArgs),
    /// Run from step J until stable (two quiet steps) or M steps.
    Stabilize(cmd::stabilize::StabilizeArgs),
    /// Run one of the paper's experiments and print its figure-6 table.
    Scenario(cmd::scenario::ScenarioArgs),
    /// Draw a state file as a PNG picture (3D: the middle slice and the shaded clay surface).
    Render(cmd::render::RenderArgs),
    /// Export a state file as npz, png, vti, or its clay surface as stl, obj or ply.
    Export(cmd::export::ExportArgs),
    /// Thread-scaling table: the token engine against a barrier per step.
    Bench(cmd::bench::BenchArgs),
    /// Talk to a running clayd: create, press, stroke, watch, export.
    Remote(cmd::remote::RemoteArgs),
    /// Load-test a clayd: sessions × stroking clients × viewers.
    Load(cmd::load::LoadArgs),
    /// Start clayd on loopback, press clay through gRPC, write the frames as PNGs.
    Demo(cmd::demo::DemoArgs),
}

fn main() -> ExitCode {
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::try_from_env("CLAY_LOG").unwrap_or_else(|_| "warn".into()))
        .with_writer(std::io::stderr)
        .init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Step(a) => cmd::step::run(a),
        Command::Stabilize(a) => cmd::stabilize::run(a),
        Command::Scenario(a) => cmd::scenario::run(a),
        Command::Render(a) => cmd::render::run(a),
        Command::Export(a) => cmd::export::run(a),
        Command::Bench(a) => cmd::bench::run(a),
        Command::Remote(a) => cmd::remote::run(a),
        Command::Load(a) => cmd::load::run(a),
        Command::Demo(a) => cmd::demo::run(a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
