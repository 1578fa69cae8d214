//! `clay stabilize`: from step J until the state is stable (two quiet
//! steps, SPEC §7) or M steps have run; prints SPEC's last line.

use anyhow::{Context, Result};
use clap::Args;
use clay_core::{defaults, npz};
use clay_engine::RunRequest;

use crate::args::{IoArgs, RuleArgs, pool};

#[derive(Args)]
pub(crate) struct StabilizeArgs {
    #[command(flatten)]
    io: IoArgs,
    #[command(flatten)]
    rule: RuleArgs,
    /// Cap M on the steps run.
    #[arg(long, default_value_t = defaults::MAX_STEPS)]
    max_steps: u64,
}

pub(crate) fn run(a: StabilizeArgs) -> Result<()> {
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
