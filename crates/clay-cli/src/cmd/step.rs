//! `clay step`: steps J .. J+K-1 of the automaton on a state file, on the
//! pipelined engine with P threads (the same bits for any P).

use anyhow::{Context, Result};
use clap::Args;
use clay_core::npz;
use clay_engine::RunRequest;

use crate::args::{IoArgs, RuleArgs, pool};

#[derive(Args)]
pub(crate) struct StepArgs {
    #[command(flatten)]
    io: IoArgs,
    #[command(flatten)]
    rule: RuleArgs,
    /// Number of steps K.
    #[arg(long, default_value_t = 1)]
    steps: u64,
}

pub(crate) fn run(a: StepArgs) -> Result<()> {
    let params = a.rule.params()?;
    let mut pool = pool(a.io.threads)?;
    let mut state = a.io.limit.load(&a.io.input)?.lattice;
    let end = a.io.start_step.checked_add(a.steps).context("invalid parameter `steps`: start + steps overflows")?;
    pool.run(&mut state, RunRequest::steps(&params, a.io.start_step, end - a.io.start_step))?;
    npz::save(&a.io.out, &state)?;
    println!("steps={} total_mass={}", a.steps, state.total_mass());
    Ok(())
}
