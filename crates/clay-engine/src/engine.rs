//! A session's engine: a scene on a worker pool, with a step counter,
//! operations applied at exact step boundaries, the history that replays
//! them, change tracking for delta frames, and recovery after a failure.

use std::ops::Range;

use clay_core::history::History;
use clay_core::step::Activity;
use clay_core::{Lattice, OpOutcome, Operation, Params, Scene, Stabilization};

use crate::changes::ChangeLog;
use crate::error::{EngineError, Result};
use crate::pool::{Pool, PoolConfig, RunOutcome, RunRequest};

pub struct Engine {
    scene: Scene,
    params: Params,
    step: u64,
    /// Set once a run to stability ended stable, cleared by any change.
    stable: bool,
    pool: Pool,
    pool_config: PoolConfig,
    history: History,
    changes: ChangeLog,
    /// Which block lines are known quiet, kept from run to run: every
    /// write to the scene goes through this type, and each one tells it
    /// (`apply`: the span the operation touched; a replayed or recovered
    /// state: everything).
    activity: Activity,
    /// Why the last run failed; the engine then refuses work until recovered.
    failed: Option<String>,
}

impl Engine {
    pub fn new(scene: Scene, params: Params, config: PoolConfig) -> Result<Engine> {
        let pool = Pool::new(config.clone())?;
        let scene_dims = scene.lattice().dims();
        let layers = scene_dims.layers();
        Ok(Engine {
            history: History::new(scene.clone(), params),
            scene,
            params,
            step: 0,
            stable: false,
            pool,
            pool_config: config,
            changes: ChangeLog::new(layers),
            activity: Activity::new(&scene_dims),
            failed: None,
        })
    }

    /// The next step to run: steps `0 .. step_index()` have run.
    pub fn step_index(&self) -> u64 {
        self.step
    }
    pub fn params(&self) -> &Params {
        &self.params
    }
    pub fn scene(&self) -> &Scene {
        &self.scene
    }
    pub fn lattice(&self) -> &Lattice {
        self.scene.lattice()
    }
    /// What it holds in memory that grows with the lattice and the
    /// history: the scene, and the history's states and operations.
    pub fn heap_bytes(&self) -> usize {
        self.scene.heap_bytes() + self.history.heap_bytes()
    }

    pub fn threads(&self) -> usize {
        self.pool.threads()
    }
    /// Workers the next run uses: `threads()`, or fewer while the pool's
    /// busy-cores policy has shrunk it (same bits either way).
    pub fn effective_threads(&self) -> usize {
        self.pool.effective_workers()
    }
    /// Whether the last run to stability ended stable and nothing changed
    /// since: running on would change nothing.
    pub fn is_stable(&self) -> bool {
        self.stable
    }
    pub fn history(&self) -> &History {
        &self.history
    }
    /// A consistent copy of the state at the current step boundary.
    pub fn snapshot(&self) -> (u64, Lattice) {
        (self.step, self.scene.lattice().clone())
    }
    /// Forgets which block lines are known quiet: the next run scans every
    /// line once. Never needed for the bits (every write to the scene goes
    /// through the engine, which keeps track); for measuring a run that
    /// starts from knowing nothing.
    pub fn forget_activity(&self) {
        self.activity.touch_all();
    }
    /// Block lines not known quiet (of both parities): what the next step
    /// will read.
    pub fn active_lines(&self) -> usize {
        self.activity.active_lines()
    }
    /// Row bands changed by steps (or operations before steps) `since` or later.
    pub fn changed_since(&self, since: u64) -> Vec<Range<usize>> {
        self.changes.changed_since(since)
    }

    fn check(&self) -> Result<()> {
        match &self.failed {
            Some(why) => Err(EngineError::Poisoned(why.clone())),
            None => Ok(()),
        }
    }

    /// Applies an operation before step `step_index()`, or refuses it and
    /// changes nothing. Accepted operations are recorded in the history
    /// (with the scene they led to, which a bounded history may copy as a
    /// checkpoint).
    pub fn apply(&mut self, op: Operation) -> Result<OpOutcome> {
        self.check()?;
        self.scene.take_touched();
        let outcome = self.scene.apply(&op)?;
        if let Some((lo, hi)) = self.scene.take_touched() {
            let ll = self.scene.lattice().dims().layer_len();
            self.changes.mark(lo / ll..hi / ll + 1, self.step);
            self.activity.touch_span(lo, hi);
            self.stable = false;
        }
        self.history.record_applied(self.step, op, &self.scene);
        Ok(outcome)
    }

    /// Keeps at most `max_entries` operations in the history from the next
    /// operation on; older ones are folded into its base (see
    /// `clay_core::history`), so replay and [`Engine::recover`] stay exact
    /// from `history().base_step()` on. Unbounded until called.
    pub fn set_history_limit(&mut self, max_entries: usize) {
        self.history.set_limit(max_entries);
    }

    /// Keeps the retained history within `max_bytes`
    /// (`clay_core::history::entry_bytes`), besides the limit in entries.
    pub fn set_history_byte_limit(&mut self, max_bytes: usize) {
        self.history.set_byte_limit(max_bytes);
    }

    fn run_pool(&mut self, steps: u64, detect_stability: bool) -> Result<Stabilization> {
        self.run_pool_outcome(steps, detect_stability, false).map(RunOutcome::stabilization)
    }

    fn run_pool_outcome(&mut self, steps: u64, detect_stability: bool, quiet_before: bool) -> Result<RunOutcome> {
        self.check()?;
        let end = self.step.checked_add(steps).ok_or_else(|| EngineError::param("steps", "step counter overflow"))?;
        let req = RunRequest {
            params: &self.params,
            start: self.step,
            end,
            until_stable: detect_stability,
            quiet_before,
            changes: Some(&self.changes),
            activity: Some(&self.activity),
        };
        let result = self.pool.run_outcome(self.scene.lattice_mut(), req);
        match result {
            Ok(run) => {
                self.step += run.steps;
                Ok(run)
            }
            Err(e) => {
                tracing::error!(error = %e, step = self.step, "engine run failed; state must be recovered");
                self.failed = Some(e.to_string());
                Err(e)
            }
        }
    }

    /// Runs exactly `steps` steps.
    pub fn run(&mut self, steps: u64) -> Result<()> {
        let run = self.run_pool(steps, false)?;
        debug_assert_eq!(run.steps, steps);
        if steps > 0 {
            self.stable = false;
        }
        Ok(())
    }

    /// Runs until stable (SPEC §3) or `max_steps` steps. A stable engine
    /// runs nothing and reports 0 steps, stable.
    pub fn run_until_stable(&mut self, max_steps: u64) -> Result<Stabilization> {
        if self.stable {
            return Ok(Stabilization { steps: 0, stable: true });
        }
        let run = self.run_pool(max_steps, true)?;
        self.stable = run.stable;
        Ok(run)
    }

    /// One slice of a run to stability that may have begun in an earlier
    /// slice: at most `max_steps` steps, ending early at SPEC §3 stability.
    /// `quiet_before` says that the step before this slice belongs to the
    /// same run and moved nothing, so one quiet step completes the two.
    /// Unlike [`Engine::run_until_stable`], it runs even if the engine is
    /// stable: the caller (a session, SPEC §8) decides when a run begins.
    pub fn run_slice(&mut self, max_steps: u64, quiet_before: bool) -> Result<RunOutcome> {
        let run = self.run_pool_outcome(max_steps, true, quiet_before)?;
        self.stable = run.stable;
        Ok(run)
    }

    /// SPEC §8 creation: a fresh engine whose first run ended stable after
    /// exactly two steps was at rest from the start (steps 0 and 1 moved
    /// nothing, so they changed nothing): its counter goes back to 0, as if
    /// no step had run. Refused in any other situation.
    pub fn rewind_initial_quiet_steps(&mut self) -> Result<()> {
        let start = self.history.base_step();
        if !(self.stable && self.step == start + 2 && self.history.entries.is_empty() && self.history.folded() == 0) {
            return Err(EngineError::param(
                "rewind",
                "only a fresh engine that became stable in its first two steps is at rest at step 0",
            ));
        }
        self.step = start;
        Ok(())
    }

    /// A fresh engine (nothing run, nothing applied) whose state is at step
    /// `step` — a state restored from a snapshot taken there.
    pub fn start_at(&mut self, step: u64) -> Result<()> {
        if self.step != 0 || !self.history.entries.is_empty() || self.history.folded() > 0 {
            return Err(EngineError::param("start_at", "only a fresh engine can start at another step"));
        }
        self.history = History::starting_at(self.scene.clone(), step, self.params).with_limits_of(&self.history);
        self.step = step;
        Ok(())
    }

    /// Replaces the history by `history`, which must record the same
    /// operations as the present one and more before them (an older base:
    /// a recovered session's undo window). Keeps the current limits.
    pub fn extend_history(&mut self, history: History) -> Result<()> {
        let (new, old) = (&history.entries, &self.history.entries);
        if !new.ends_with(old) || history.recorded() < self.history.recorded() {
            return Err(EngineError::param("history", "does not end with the operations this engine applied"));
        }
        self.history = history.with_limits_of(&self.history);
        Ok(())
    }

    /// Takes back every operation after the first `keep` retained ones and
    /// the steps after `step`: the state becomes the history's replay to
    /// `step` (operations that were applied but could not be kept, e.g.
    /// not stored). Refused if those operations were already folded.
    pub fn roll_back(&mut self, keep: usize, step: u64) -> Result<()> {
        self.history.truncate(keep)?;
        let (scene, _) = self.history.replay(step)?;
        self.scene = scene;
        self.step = step;
        self.stable = false;
        self.changes.mark(0..self.scene.lattice().dims().layers(), step);
        self.activity.touch_all();
        Ok(())
    }

    /// After a failed run the lattice may be half-stepped. Rebuilds the state
    /// at the last consistent boundary (`step_index()`, which a failed run
    /// does not advance) by replaying the history, and starts a fresh pool.
    pub fn recover(&mut self) -> Result<()> {
        if self.failed.is_none() {
            return Ok(());
        }
        let (scene, _) = self.history.replay(self.step)?;
        self.scene = scene;
        self.pool = Pool::new(self.pool_config.clone())?;
        self.failed = None;
        self.stable = false;
        self.changes.mark(0..self.scene.lattice().dims().layers(), self.step);
        self.activity.touch_all();
        Ok(())
    }

    /// Uses a new thread count from now on (same bits, by contract).
    pub fn set_threads(&mut self, threads: usize) -> Result<()> {
        self.check()?;
        let config = PoolConfig { threads, ..self.pool_config.clone() };
        self.pool = Pool::new(config.clone())?;
        self.pool_config = config;
        Ok(())
    }
}
