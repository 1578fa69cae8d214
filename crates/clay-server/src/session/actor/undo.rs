//! SPEC §8 undo and redo, and the state just before an operation (what a
//! fork starts from). An undo or redo stores its mark before the session
//! changes, so a refused store changes nothing.

use std::sync::atomic::Ordering;

use clay_core::Scene;

use super::{Actor, Waiter};
use crate::data::LogEntry;
use crate::error::ServiceError;
use crate::session::fatal::Fatal;
use crate::session::recovery::{Retained, run_to};
use crate::session::run::Run;

impl Actor {
    /// SPEC §8 undo: back to exactly the state just before the earliest of
    /// the last `count` operations landed, at its step, in the run it found.
    /// The mark is stored first: if the store refuses, nothing changes.
    pub(super) fn undo(&mut self, count: u64) -> Result<Result<(), ServiceError>, Fatal> {
        let k = count.max(1);
        let retained = self.engine.history().len() as u64;
        if self.seq == 0 || retained == 0 {
            return Ok(Err(ServiceError::FailedPrecondition(
                "nothing to undo: no operation is retained since the session began or its base state".into(),
            )));
        }
        if k > retained {
            return Ok(Err(ServiceError::FailedPrecondition(format!(
                "`count`: {k} is more than the {retained} operations that can be undone (older ones are folded \
                 into the base state; see --max-history)"
            ))));
        }
        let keep = (retained - k) as usize;
        let first = self.seq - k + 1;
        let mut undone = Vec::with_capacity(k as usize);
        for (e, seq) in self.engine.history().entries[keep..].iter().zip(first..) {
            let r = self.retained(seq)?;
            let (landed, key, command_id) = (r.landed, r.key.clone(), r.command_id);
            undone.push(LogEntry { seq, step: e.step, op: e.op.clone(), landed, key, command_id });
        }
        if let Some(store) = &self.store
            && let Err(e) = store.set_undone(&self.id, Some(first))
        {
            return Ok(Err(e.into()));
        }
        let step = undone[0].step;
        self.engine.roll_back(keep, step).map_err(|source| Fatal::RollBack { doing: "undo", source })?;
        self.rewound = true;
        self.changed_since_publish = true;
        self.run = Run::of(undone[0].landed, self.run_cap);
        undone.append(&mut self.redo);
        self.redo = undone;
        self.landed.retain(|r| r.seq < first);
        self.keys.forget_from(first);
        self.seq = first - 1;
        tracing::info!(count = k, step, "undone");
        self.changed_outside_batch();
        Ok(Ok(()))
    }

    /// SPEC §8 redo: the first `count` undone operations applied again at
    /// their own steps; the session then stands where undoing the rest
    /// would have left it (or, all redone, runs on after the last).
    pub(super) fn redo_ops(&mut self, count: u64) -> Result<Result<(), ServiceError>, Fatal> {
        let j = count.max(1);
        if self.redo.is_empty() {
            return Ok(Err(ServiceError::FailedPrecondition("nothing to redo".into())));
        }
        if j > self.redo.len() as u64 {
            return Ok(Err(ServiceError::FailedPrecondition(format!(
                "`count`: {j} is more than the {} undone operations",
                self.redo.len()
            ))));
        }
        let j = j as usize;
        if let Some(store) = &self.store
            && let Err(e) = store.set_undone(&self.id, self.redo.get(j).map(|e| e.seq))
        {
            return Ok(Err(e.into()));
        }
        let start = self.redo[0].step;
        if self.engine.step_index() != start {
            // The session ran on after the undo: back to where it left it.
            let len = self.engine.history().len();
            self.engine.roll_back(len, start).map_err(|source| Fatal::RollBack { doing: "redo", source })?;
            self.rewound = true;
            self.changed_since_publish = true;
        }
        let again: Vec<LogEntry> = self.redo.drain(..j).collect();
        for e in again {
            run_to(&mut self.engine, &e)?;
            let retained = Retained::of(&e);
            self.engine.apply(e.op).map_err(|source| Fatal::Redo { seq: e.seq, source })?;
            self.changed_since_publish = true;
            self.landed.push_back(retained);
            if let Some(k) = &e.key {
                self.keys.insert(k, e.seq, e.step);
            }
            self.seq = e.seq;
        }
        self.run = match self.redo.first() {
            Some(next) => {
                run_to(&mut self.engine, next)?;
                Run::of(next.landed, self.run_cap)
            }
            None => Run::fresh(self.run_cap),
        };
        self.prune_landed();
        tracing::info!(count = j, step = self.engine.step_index(), "redone");
        self.changed_outside_batch();
        Ok(Ok(()))
    }

    /// After an undo or redo: the mass from the lattice, waits and viewers
    /// told, the status before the reply.
    pub(super) fn changed_outside_batch(&mut self) {
        self.stored_at = None;
        self.total_mass = self.engine.lattice().total_mass() as u64;
        let at_rest = self.run.state.at_rest();
        let steps = self.run.steps;
        let (due, wait): (Vec<Waiter>, Vec<Waiter>) =
            std::mem::take(&mut self.waiters).into_iter().partition(|_| at_rest);
        self.waiters = wait
            .into_iter()
            .map(|w| Waiter { from: steps, due_at: steps.saturating_add(w.due_at - w.from), ..w })
            .collect();
        self.update_status();
        for w in due {
            self.resolve(w);
        }
        self.shared.acked.fetch_add(1, Ordering::AcqRel);
        if self.shared.viewers.load(Ordering::Acquire) > 0 {
            self.publish();
        }
    }

    /// The state just before operation `before_seq` landed, at its step,
    /// by replaying the retained history (SPEC §8 replay).
    pub(super) fn state_before(&self, before_seq: u64) -> Result<(Scene, u64), ServiceError> {
        let invalid = |why: String| ServiceError::invalid("before_seq", why);
        if before_seq == 0 {
            return Ok((self.engine.scene().clone(), self.engine.step_index()));
        }
        let history = self.engine.history();
        let first = self.first_retained();
        if self.redo.first().is_some_and(|e| before_seq >= e.seq) {
            return Err(ServiceError::FailedPrecondition(format!(
                "`before_seq`: operation {before_seq} is undone; redo it, or fork before an operation in effect"
            )));
        }
        if before_seq > self.seq {
            return Err(invalid(format!("the session has {} operations", self.seq)));
        }
        if before_seq < first {
            return Err(ServiceError::FailedPrecondition(format!(
                "`before_seq`: operations before {first} are folded into the base state; the history starts there"
            )));
        }
        let k = (before_seq - first) as usize;
        let step = history.entries[k].step;
        let mut prefix = history.clone();
        prefix.truncate(k).map_err(|e| ServiceError::Internal(e.to_string()))?;
        let (mut scene, _) = prefix.replay(step).map_err(|e| ServiceError::Internal(e.to_string()))?;
        scene.take_touched();
        Ok((scene, step))
    }
}
