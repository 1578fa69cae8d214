//! The current run (SPEC §8: after creation or the last applied
//! operation) and how a new session's first run begins.

use clay_engine::{Engine, EngineError};

use crate::data::{Landed, RunState};

/// The current run (SPEC §8: after creation or the last applied operation).
#[derive(Clone, Copy)]
pub(super) struct Run {
    /// Steps of this run so far.
    pub(super) steps: u64,
    pub(super) cap: u64,
    /// The last step of this run moved nothing.
    pub(super) quiet: bool,
    pub(super) state: RunState,
}

impl Run {
    /// The run a landed operation found, to go on with.
    pub(super) fn of(l: Landed, cap: u64) -> Run {
        Run { steps: l.run_steps, cap, quiet: l.quiet, state: l.state }
    }

    /// The run an applied operation begins.
    pub(super) fn fresh(cap: u64) -> Run {
        Run { steps: 0, cap, quiet: false, state: RunState::Running }
    }

    /// This run as stored (with an operation that found it, or a snapshot
    /// cut in it); [`Run::of`] turns it back.
    pub(super) fn landed(&self) -> Landed {
        Landed { state: self.state, run_steps: self.steps, quiet: self.quiet }
    }
}

/// SPEC §8 creation, before the session answers anything: the first two
/// steps tell whether the initial state is at rest (neither parity moves),
/// in which case the session rests at step 0 as if no step had run.
/// Otherwise the run goes on from where these steps left it.
pub(super) fn first_steps(engine: &mut Engine, cap: u64) -> Result<Run, EngineError> {
    let first = engine.run_slice(1, false)?;
    let mut run = Run { steps: 1, cap, quiet: first.last_quiet, state: RunState::Running };
    if first.last_quiet {
        let second = engine.run_slice(1, true)?;
        if second.stable {
            engine.rewind_initial_quiet_steps()?;
            return Ok(Run { steps: 0, cap, quiet: true, state: RunState::Stable });
        }
        run.steps = 2;
        run.quiet = second.last_quiet;
    }
    Ok(run)
}
