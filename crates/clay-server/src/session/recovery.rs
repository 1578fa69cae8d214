//! SPEC §8 replay of a stored session, and the start of a new one: the
//! engine and where the session stands (its run, seq, undo window, redo
//! branch and keys) as its actor begins.

use std::collections::VecDeque;

use clay_core::{Params, Scene};
use clay_engine::{Engine, EngineError, PoolConfig};

use super::fatal::Fatal;
use super::keys::Keys;
use super::run::{Run, first_steps};
use crate::config::SessionConfig;
use crate::data::{Cut, Landed, LogEntry, StoredSnapshot};

/// What the store holds of a session to recover: `scene` (given apart) is
/// the state cut at `cut`; `log` are the operations logged after `base` (or
/// after the scene when there is no older base), undone ones from
/// `undone_from`.
pub struct Stored {
    pub cut: Cut,
    pub base: Option<StoredSnapshot>,
    pub log: Vec<LogEntry>,
    pub undone_from: Option<u64>,
}

/// What a session keeps of each retained operation beside the engine's
/// history: the run it found (undo returns there) and the command it came
/// from (the history names it).
#[derive(Clone, Debug)]
pub(super) struct Retained {
    pub(super) seq: u64,
    pub(super) landed: Landed,
    pub(super) command_id: u64,
    pub(super) key: Option<String>,
}

impl Retained {
    pub(super) fn of(e: &LogEntry) -> Retained {
        Retained { seq: e.seq, landed: e.landed, command_id: e.command_id, key: e.key.clone() }
    }
}

/// A session's engine and where it stands, as its actor starts.
pub(super) struct Restored {
    pub(super) engine: Engine,
    pub(super) run: Run,
    /// Operations applied so far.
    pub(super) seq: u64,
    /// Each retained operation's run and command, by seq, oldest first.
    pub(super) landed: VecDeque<Retained>,
    /// Undone operations, oldest first.
    pub(super) redo: Vec<LogEntry>,
    pub(super) keys: Keys,
    /// The (seq, step) of a stored snapshot that is the state it stands in.
    pub(super) stored_at: Option<(u64, u64)>,
}

/// Why a stored session could not be rebuilt.
#[derive(Debug, thiserror::Error)]
pub enum RecoveryError {
    #[error("replaying the log: {0}")]
    Replay(#[from] Fatal),
    #[error("replaying the log: the history: {0}")]
    History(#[from] clay_core::ClayError),
}

/// A new session at `step`: its first steps tell whether it starts at rest.
pub(super) fn fresh(
    scene: Scene,
    params: Params,
    pool: PoolConfig,
    config: &SessionConfig,
    run_cap: u64,
    step: u64,
    stored: bool,
) -> Result<Restored, EngineError> {
    let mut engine = Engine::new(scene, params, pool)?;
    engine.set_history_limit(config.max_history);
    engine.set_history_byte_limit(config.max_history_bytes);
    engine.start_at(step)?;
    let run = first_steps(&mut engine, run_cap)?;
    let stored_at = (stored && engine.step_index() == step).then_some((0, step));
    Ok(Restored { engine, run, seq: 0, landed: VecDeque::new(), redo: Vec::new(), keys: Keys::default(), stored_at })
}

/// SPEC §8 replay of a stored session: the operations after the scene's
/// snapshot applied at their steps; then, with an undo in effect, the run
/// to the first undone operation's step, in the run it found. A snapshot
/// cut later in a run goes on in that run when no operation follows it.
/// The undo window goes back to `base` when there is an older one.
pub(super) fn restore(
    scene: Scene,
    params: Params,
    pool: PoolConfig,
    config: &SessionConfig,
    run_cap: u64,
    stored: Stored,
) -> Result<Restored, RecoveryError> {
    let Stored { cut: Cut { seq, step, run: cut_in }, base, log, undone_from } = stored;
    // A later cut is not the state right after an operation: it cannot
    // stand in the history as one.
    let checkpoint = base.as_ref().filter(|_| cut_in.is_none()).map(|_| scene.clone());
    let mut engine = Engine::new(scene, params, pool).map_err(Fatal::Engine)?;
    engine.start_at(step).map_err(Fatal::Engine)?;
    let mut run = match cut_in {
        Some(l) => Run::of(l, run_cap),
        None if seq == 0 => first_steps(&mut engine, run_cap).map_err(Fatal::Engine)?,
        None => Run::fresh(run_cap),
    };
    let (active, undone): (Vec<LogEntry>, Vec<LogEntry>) =
        log.into_iter().partition(|e| undone_from.is_none_or(|u| e.seq < u));
    let mut last = seq;
    for e in active.iter().filter(|e| e.seq > seq) {
        run_to(&mut engine, e)?;
        engine.apply(e.op.clone()).map_err(Fatal::Engine)?;
        run = Run::fresh(run_cap);
        last = e.seq;
    }
    let stored_at = (last == seq && engine.step_index() == step).then_some((seq, step));
    tracing::info!(
        from_seq = seq,
        from_step = step,
        cut_in_run = cut_in.is_some(),
        replayed_ops = last - seq,
        replayed_steps = engine.step_index() - step,
        "session restored"
    );
    if let Some(first) = undone.first() {
        run_to(&mut engine, first)?;
        run = Run::of(first.landed, run_cap);
    }
    let (folded, base_scene, base_step) = match base {
        Some(b) => (b.cut.seq, b.scene, b.cut.step),
        None => (seq, engine.history().base().clone(), step),
    };
    let entries: Vec<clay_core::history::Entry> = active
        .iter()
        .filter(|e| e.seq > folded)
        .map(|e| clay_core::history::Entry { step: e.step, op: e.op.clone() })
        .collect();
    let checkpoint = checkpoint.map(|scene| (scene, step, (seq - folded) as usize)).filter(|c| c.2 > 0);
    let history = clay_core::history::History::restored(base_scene, base_step, folded, entries, params, checkpoint)?;
    engine.extend_history(history).map_err(Fatal::Engine)?;
    engine.set_history_limit(config.max_history);
    engine.set_history_byte_limit(config.max_history_bytes);
    let landed = active.iter().filter(|e| e.seq > folded).map(Retained::of).collect();
    let mut keys = Keys::default();
    for e in &active {
        if let Some(k) = &e.key {
            keys.insert(k, e.seq, e.step);
        }
    }
    Ok(Restored { engine, run, seq: last, landed, redo: undone, keys, stored_at })
}

/// Runs `engine` exactly to the step logged operation `e` landed at.
pub(super) fn run_to(engine: &mut Engine, e: &LogEntry) -> Result<(), Fatal> {
    let at = engine.step_index();
    let gap = e.step.checked_sub(at).ok_or(Fatal::StepBehind { seq: e.seq, step: e.step, at })?;
    engine.run(gap).map_err(Fatal::Engine)
}
