//! Batches of operations: applied in order, each waiting for its settle
//! run where it asks for one, then committed in the background while the
//! next batch is applied — at most [`MAX_COMMITTING`] in flight. Acks leave
//! in order, once their batch is durable; a batch the store refuses is
//! taken back, with every batch applied after it.

use std::sync::atomic::Ordering;
use std::time::Instant;

use clay_core::{OpOutcome, Operation};
use tokio::sync::oneshot;

use super::{Actor, Before, Committing, PendingBatch};
use crate::data::{Cut, LogEntry};
use crate::error::ServiceError;
use crate::session::fatal::Fatal;
use crate::session::recovery::Retained;
use crate::session::run::Run;
use crate::session::values::{Fault, OpRequest, OpResult};
use crate::store::StoreError;

impl Actor {
    pub(super) fn start_batch(
        &mut self,
        batch: Vec<OpRequest>,
        reply: oneshot::Sender<Result<Vec<OpResult>, ServiceError>>,
    ) -> Result<(), Fatal> {
        let before = Before {
            history_len: self.engine.history().len(),
            step: self.engine.step_index(),
            run: self.run,
            seq: self.seq,
            total_mass: self.total_mass,
            landed_len: self.landed.len(),
            redo: None,
        };
        let p = PendingBatch {
            done: Vec::with_capacity(batch.len()),
            rest: batch.into(),
            reply,
            due_at: 0,
            waited_from: 0,
            log: Vec::new(),
            snapshot: None,
            before,
        };
        self.continue_batch(p)
    }

    /// Parks the batch until the session rests or its last command's
    /// settle (`settle` run steps from step `from` of the current run)
    /// runs out; `serve` then goes on with it.
    pub(super) fn wait_for_settle(&mut self, mut p: PendingBatch, from: u64, settle: u64) -> Result<(), Fatal> {
        p.due_at = from.saturating_add(settle);
        p.waited_from = from;
        self.pending = Some(p);
        self.update_status();
        Ok(())
    }

    /// Applies the batch's commands in order until one has to wait for its
    /// settle run; replies once all are done.
    pub(super) fn continue_batch(&mut self, mut p: PendingBatch) -> Result<(), Fatal> {
        if let Some(last) = p.done.last_mut()
            && last.settle_steps == u64::MAX
        {
            // The command that waited: its settle run is over (a
            // duplicate's: the steps it waited).
            last.settle_steps = self.run.steps.saturating_sub(p.waited_from);
            last.state = self.run.state;
        }
        while let Some(req) = p.rest.pop_front() {
            let step = self.engine.step_index();
            if let Some((seq, at)) = req.key.as_deref().and_then(|k| self.keys.get(k)) {
                // Applied before: acknowledged again, after the batch that
                // holds it (acks leave in order, and a refused batch takes
                // every later one with it), never applied twice. With a
                // settle, its ack waits for the session to rest, as the
                // first one did: a client that resends after a lost ack
                // and goes on sends its next command to a resting session,
                // where it would have landed (SPEC §8), not into the run
                // after the operation.
                let waits = req.settle_max_steps > 0 && !self.run.state.at_rest();
                p.done.push(OpResult {
                    step: at,
                    outcome: Err(format!("a duplicate of operation {seq}")),
                    settle_steps: if waits { u64::MAX } else { 0 },
                    state: self.run.state,
                    duplicate_of: Some(seq),
                });
                if waits {
                    let from = self.run.steps;
                    return self.wait_for_settle(p, from, req.settle_max_steps);
                }
                continue;
            }
            let outcome = match req.op {
                Err(why) => Err(why),
                Ok(op) => {
                    let logged = self.store.is_some().then(|| op.clone());
                    let found = self.run.landed();
                    let outcome = self.apply(op)?;
                    if outcome.is_ok() {
                        self.seq += 1;
                        self.stored_at = None;
                        if p.before.redo.is_none() {
                            // A new operation discards the redo branch.
                            p.before.redo = Some(std::mem::take(&mut self.redo));
                        }
                        let (command_id, key) = (req.command_id, req.key.clone());
                        self.landed.push_back(Retained { seq: self.seq, landed: found, command_id, key });
                        self.prune_landed();
                        if let Some(k) = &req.key {
                            self.keys.insert(k, self.seq, step);
                        }
                        if let Some(op) = logged {
                            p.log.push(LogEntry {
                                seq: self.seq,
                                step,
                                op,
                                landed: found,
                                key: req.key.clone(),
                                command_id: req.command_id,
                            });
                            if self.seq.is_multiple_of(self.config.snapshot_every.max(1)) {
                                // Right after the operation, before any step.
                                let cut = Cut::after(self.seq, step);
                                p.snapshot = Some((cut, self.engine.scene().clone(), self.first_retained()));
                            }
                        }
                    }
                    outcome
                }
            };
            let applied = outcome.is_ok();
            let waits = applied && req.settle_max_steps > 0;
            p.done.push(OpResult {
                step,
                outcome,
                settle_steps: if waits { u64::MAX } else { 0 },
                state: self.run.state,
                duplicate_of: None,
            });
            if waits {
                // Its run starts with it.
                return self.wait_for_settle(p, 0, req.settle_max_steps);
            }
        }
        // Committed in the background: the next batch may be applied while
        // this one commits (its acks leave in order, once it has).
        let commit = match &self.store {
            Some(store) if !p.log.is_empty() => Some(store.append_async(&self.id, std::mem::take(&mut p.log))),
            _ => None,
        };
        self.update_status();
        self.committing.push_back(Committing {
            reply: p.reply,
            done: p.done,
            before: p.before,
            commit,
            result: None,
            snapshot: p.snapshot.take(),
        });
        self.finish_commits(false)
    }

    /// Acknowledges the batches whose commits are done, oldest first;
    /// with `block`, waits for all of them.
    pub(super) fn finish_commits(&mut self, block: bool) -> Result<(), Fatal> {
        while let Some(front) = self.committing.front_mut() {
            let result = if let Some(r) = front.result.take() {
                r
            } else {
                match front.commit.as_mut() {
                    None => Ok(()),
                    Some(rx) => match rx.try_recv() {
                        Ok(r) => r,
                        Err(oneshot::error::TryRecvError::Empty) if !block => return Ok(()),
                        Err(oneshot::error::TryRecvError::Empty) => {
                            let rx = front.commit.take().expect("checked");
                            super::park::wait(rx).unwrap_or_else(|_| Err(StoreError::dropped(&self.id)))
                        }
                        Err(oneshot::error::TryRecvError::Closed) => Err(StoreError::dropped(&self.id)),
                    },
                }
            };
            let done = self.committing.pop_front().expect("checked");
            match result {
                Ok(()) => self.acknowledge(done),
                Err(e) => self.take_back(done, e)?,
            }
        }
        Ok(())
    }

    /// A batch is durable: its acks leave, then its snapshot is stored.
    pub(super) fn acknowledge(&mut self, c: Committing) {
        // Acknowledged from here on: publications cut earlier miss it.
        self.shared.acked.fetch_add(1, Ordering::AcqRel);
        if self.shared.viewers.load(Ordering::Acquire) > 0 && self.run.state.at_rest() {
            self.publish();
        }
        let _ = c.reply.send(Ok(c.done));
        if let Some(store) = &self.store
            && let Some((cut, scene, keep_from)) = c.snapshot
        {
            let (seq, step, t0) = (cut.seq, cut.step, Instant::now());
            match store.snapshot(&self.id, cut, &scene, keep_from) {
                Ok(()) => {
                    // Still the state, if nothing was applied meanwhile.
                    if self.seq == seq && self.engine.step_index() == step && self.committing.is_empty() {
                        self.stored_at = Some((seq, step));
                    }
                    tracing::debug!(seq, seconds = t0.elapsed().as_secs_f64(), "snapshot stored")
                }
                // The log still holds everything: recovery replays more.
                Err(e) => tracing::warn!(error = %e, seq, "snapshot failed"),
            }
        }
    }

    /// A batch the store refused: not durable, so not applied. The session
    /// goes back to where the batch began, and every batch applied after it
    /// (committing behind it) is refused with it.
    pub(super) fn take_back(&mut self, mut c: Committing, e: StoreError) -> Result<(), Fatal> {
        tracing::warn!(error = %e, "the store refused a batch; it is taken back");
        let later: Vec<Committing> = self.committing.drain(..).collect();
        let b = &c.before;
        self.engine
            .roll_back(b.history_len, b.step)
            .map_err(|source| Fatal::RollBack { doing: "take back a batch", source })?;
        self.rewound = true;
        self.changed_since_publish = true;
        self.run = b.run;
        self.seq = b.seq;
        self.keys.forget_from(b.seq + 1);
        self.stored_at = None;
        self.total_mass = b.total_mass;
        self.landed.truncate(b.landed_len);
        if let Some(redo) = c.before.redo.take() {
            self.redo = redo;
        }
        self.update_status();
        let _ = c.reply.send(Err(e.clone().into()));
        // Each later batch is answered by its own commit, which the store
        // refuses (it never follows a failed one) or, where it shared the
        // failed one's fate, leaves as unknown as that one: so a batch is
        // said not to be applied only where that is known of it.
        for mut l in later {
            let own = match (l.result.take(), l.commit.take()) {
                (Some(r), _) => r,
                (None, Some(rx)) => super::park::wait(rx).unwrap_or_else(|_| Err(StoreError::dropped(&self.id))),
                (None, None) => Err(e.clone()),
            };
            let _ = l.reply.send(Err(own.err().unwrap_or_else(|| e.clone()).into()));
        }
        Ok(())
    }

    /// Applies one operation; an applied one begins a new run.
    pub(super) fn apply(&mut self, op: Operation) -> Result<Result<OpOutcome, String>, Fatal> {
        metrics::counter!("clay_strokes_total").increment(1);
        if self.fault == Some(Fault::ActorPanic) {
            panic!("injected fault: the actor panics on its first operation");
        }
        match self.engine.apply(op) {
            Ok(outcome) => {
                self.changed_since_publish = true;
                match outcome {
                    OpOutcome::Deposited { added } => self.total_mass += added,
                    OpOutcome::Carved { removed } => self.total_mass -= removed,
                    _ => {}
                }
                self.run = Run::fresh(self.run_cap);
                Ok(Ok(outcome))
            }
            Err(clay_engine::EngineError::Clay(e)) => Ok(Err(e.to_string())),
            Err(e @ clay_engine::EngineError::Param { .. }) => Ok(Err(e.to_string())),
            Err(e) => Err(Fatal::Engine(e)),
        }
    }
}
