//! A session's history (SPEC §4): the initial state, the parameters and the
//! operations with the step index before which each was applied. Replaying
//! it reproduces every state bit for bit.
//!
//! # Retention
//! A history may keep at most `max_entries` operations. Older ones are
//! *folded* into its base: the scene they led to, at the step of the last
//! one folded. `replay(until)` stays exact for every `until` at or after the
//! base step; what came before the base can no longer be replayed (nor
//! undone). Memory is the retained entries plus two scenes: the base and
//! one checkpoint.
//!
//! With a limit `L ≥ 1` and `H = ⌈L/2⌉`: once `H` entries are retained
//! the history copies the scene the latest operation led to (a
//! checkpoint); when a record makes `L + 1`, it folds the entries up to the
//! checkpoint into the base (the checkpoint becomes the base: a move, no
//! replay) and checkpoints the present. So after the first fold between
//! `H` and `L` entries stay, and each fold, one scene copy, comes about
//! every `L/2` records. A bound in bytes (`B`, [`History::set_byte_limit`],
//! each entry weighed by [`entry_bytes`]) works the same way, alone or with
//! `L`: a checkpoint once the retained entries weigh `⌈B/2⌉`, a fold when a
//! record takes them past `B`, so that they weigh at most `B` after every
//! record (an operation heavier than `B` alone folds everything into the
//! present). The copy comes from the caller
//! ([`History::record_applied`]; the engine passes its live scene) or, for
//! [`History::record`], from a replay.

use crate::error::{ClayError, Result};
use crate::rule::Params;
use crate::step;
use crate::tool::{OpOutcome, Operation, Scene};

/// One recorded operation: applied after steps `0 .. step` had run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    pub step: u64,
    pub op: Operation,
}

/// The state after `base` and `entries[..entries]` replayed to `step`, the
/// step of the last of those entries.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Checkpoint {
    scene: Scene,
    step: u64,
    entries: usize,
    /// What those entries weigh ([`entry_bytes`]).
    bytes: usize,
}

/// What one retained entry costs in memory, about: the entry itself and
/// what its operation holds on the heap (a stroke's path).
pub fn entry_bytes(e: &Entry) -> usize {
    let heap = match &e.op {
        Operation::Stroke { path, .. } => path.len() * std::mem::size_of::<[i64; 3]>(),
        _ => 0,
    };
    std::mem::size_of::<Entry>() + heap
}

fn weigh(entries: &[Entry]) -> usize {
    entries.iter().map(entry_bytes).sum()
}

/// The record of a session.
///
/// Invariants:
/// - `base` is the state after steps `0 .. base_step` with the first
///   `folded` recorded operations applied (the initial scene while nothing
///   is folded, `base_step = 0`);
/// - `entries` are the operations recorded since, with non-decreasing steps,
///   all `≥ base_step`;
/// - a checkpoint, if any, is the state after the first `k` entries
///   (`1 ≤ k ≤ entries.len()`) at the step of the `k`-th; a fold uses it
///   only after a later record, so a fold leaves at least one entry
///   (unless no checkpoint folds enough, after the limit was lowered or
///   with limit 0: then everything is folded into the present);
/// - with a limit `L`, `entries.len() ≤ L` after every record (a limit set
///   below the current length applies from the next record on); with a
///   byte limit `B`, the same of `bytes`;
/// - `bytes` is what `entries` weigh ([`entry_bytes`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct History {
    base: Scene,
    base_step: u64,
    params: Params,
    /// The retained operations, oldest first. Read it; record through
    /// [`History::record`] or [`History::record_applied`], which keep the
    /// invariants.
    pub entries: Vec<Entry>,
    folded: u64,
    limit: Option<usize>,
    byte_limit: Option<usize>,
    bytes: usize,
    checkpoint: Option<Checkpoint>,
}

impl History {
    /// A history that keeps every operation.
    pub fn new(initial: Scene, params: Params) -> History {
        History {
            base: initial,
            base_step: 0,
            params,
            entries: Vec::new(),
            folded: 0,
            limit: None,
            byte_limit: None,
            bytes: 0,
            checkpoint: None,
        }
    }

    /// A history whose base is `base` at step `base_step` (a state restored
    /// from a snapshot): it replays from there on.
    pub fn starting_at(base: Scene, base_step: u64, params: Params) -> History {
        History { base_step, ..History::new(base, params) }
    }

    /// A history rebuilt from stored parts (a session recovered from its
    /// store): `base` at `base_step` with `folded` operations already in it,
    /// the operations retained after it, and optionally a checkpoint — the
    /// state right after the first `k` of them, at the step of the `k`-th
    /// (a newer snapshot), which a later fold can move into the base without
    /// a replay. Refused if the parts break the invariants (steps going
    /// back, a checkpoint that is not after one of the entries).
    pub fn restored(
        base: Scene,
        base_step: u64,
        folded: u64,
        entries: Vec<Entry>,
        params: Params,
        checkpoint: Option<(Scene, u64, usize)>,
    ) -> Result<History> {
        let bad = |reason: String| ClayError::Param { name: "history", reason };
        let mut last = base_step;
        for (k, e) in entries.iter().enumerate() {
            if e.step < last {
                return Err(bad(format!("operation {} is at step {}, before step {last}", k + 1, e.step)));
            }
            last = e.step;
        }
        let checkpoint = match checkpoint {
            None => None,
            Some((mut scene, step, k)) => {
                if k == 0 || k > entries.len() || entries[k - 1].step != step {
                    return Err(bad(format!("a checkpoint after {k} operations at step {step} does not fit")));
                }
                scene.take_touched();
                Some(Checkpoint { scene, step, entries: k, bytes: weigh(&entries[..k]) })
            }
        };
        let bytes = weigh(&entries);
        Ok(History { base, base_step, params, entries, folded, limit: None, byte_limit: None, bytes, checkpoint })
    }

    /// Forgets the retained operations after the first `keep` (operations
    /// that turned out not to be kept, e.g. not stored). Refused if fewer
    /// than `keep` are retained.
    pub fn truncate(&mut self, keep: usize) -> Result<()> {
        if keep > self.entries.len() {
            return Err(ClayError::Param {
                name: "keep",
                reason: format!("only {} operations are retained", self.entries.len()),
            });
        }
        self.entries.truncate(keep);
        self.bytes = weigh(&self.entries);
        if self.checkpoint.as_ref().is_some_and(|cp| cp.entries > keep) {
            self.checkpoint = None;
        }
        Ok(())
    }

    /// The same history, keeping at most `max_entries` operations.
    pub fn with_limit(mut self, max_entries: usize) -> History {
        self.set_limit(max_entries);
        self
    }

    /// Keeps at most `max_entries` operations from the next record on
    /// (`0` folds every operation as it is recorded).
    pub fn set_limit(&mut self, max_entries: usize) {
        self.limit = Some(max_entries);
    }

    /// The retention limit, if any.
    pub fn limit(&self) -> Option<usize> {
        self.limit
    }

    /// Keeps the retained operations within `max_bytes` ([`entry_bytes`])
    /// from the next record on, besides any limit in entries.
    pub fn set_byte_limit(&mut self, max_bytes: usize) {
        self.byte_limit = Some(max_bytes);
    }

    /// The byte limit, if any.
    pub fn byte_limit(&self) -> Option<usize> {
        self.byte_limit
    }

    /// This history with `other`'s limits, in entries and in bytes (a
    /// history that replaces `other`).
    pub fn with_limits_of(mut self, other: &History) -> History {
        self.limit = other.limit;
        self.byte_limit = other.byte_limit;
        self
    }

    /// What the retained operations weigh ([`entry_bytes`]).
    pub fn bytes(&self) -> usize {
        self.bytes
    }

    /// What it holds in memory: the base state, the checkpoint's and the
    /// retained operations.
    pub fn heap_bytes(&self) -> usize {
        self.base.heap_bytes() + self.checkpoint.as_ref().map_or(0, |c| c.scene.heap_bytes()) + self.bytes
    }

    /// Past a limit with `n` entries weighing `bytes`.
    fn over(&self, n: usize, bytes: usize) -> bool {
        self.limit.is_some_and(|l| n > l) || self.byte_limit.is_some_and(|b| bytes > b)
    }

    /// Half way to a limit: time for a checkpoint.
    fn half_way(&self, n: usize, bytes: usize) -> bool {
        self.limit.is_some_and(|l| n >= l.div_ceil(2)) || self.byte_limit.is_some_and(|b| bytes >= b.div_ceil(2))
    }
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// The oldest state the history replays from: the initial scene, or the
    /// state at [`History::base_step`] with every folded operation applied.
    pub fn base(&self) -> &Scene {
        &self.base
    }
    /// The oldest replayable step: `replay(until)` is exact for every
    /// `until ≥ base_step()`.
    pub fn base_step(&self) -> u64 {
        self.base_step
    }
    /// How many operations have been folded into the base.
    pub fn folded(&self) -> u64 {
        self.folded
    }
    /// The retained operations.
    pub fn len(&self) -> usize {
        self.entries.len()
    }
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
    /// Every operation ever recorded, folded or retained.
    pub fn recorded(&self) -> u64 {
        self.folded + self.entries.len() as u64
    }

    /// Records an accepted operation. Refused operations change nothing and
    /// need no record. A history with a limit takes its checkpoints by
    /// replaying; a caller that holds the resulting scene should use
    /// [`History::record_applied`] instead.
    pub fn record(&mut self, step: u64, op: Operation) {
        self.push(step, op, None);
    }

    /// Records an accepted operation together with `after`, the scene it led
    /// to (the state after steps `0 .. step`, this operation and every
    /// earlier one applied), which the history copies when it needs a
    /// checkpoint.
    pub fn record_applied(&mut self, step: u64, op: Operation, after: &Scene) {
        self.push(step, op, Some(after));
    }

    fn push(&mut self, step: u64, op: Operation, after: Option<&Scene>) {
        debug_assert!(self.entries.last().map_or(self.base_step, |e| e.step) <= step, "history goes forward");
        let entry = Entry { step, op };
        self.bytes += entry_bytes(&entry);
        self.entries.push(entry);
        if self.limit.is_none() && self.byte_limit.is_none() {
            return;
        }
        let n = self.entries.len();
        if self.over(n, self.bytes) {
            match self.checkpoint.take() {
                Some(cp) if !self.over(n - cp.entries, self.bytes - cp.bytes) => {
                    self.fold(cp);
                    self.checkpoint = self.checkpoint_now(step, after);
                }
                // No checkpoint folds enough (the limit was lowered, is 0,
                // or one operation outweighs it): fold everything into the
                // present.
                _ => {
                    if let Some(cp) = self.checkpoint_now(step, after) {
                        self.fold(cp);
                    }
                }
            }
        } else if self.checkpoint.is_none() && self.half_way(n, self.bytes) {
            self.checkpoint = self.checkpoint_now(step, after);
        }
    }

    /// A checkpoint of the present, just after the last entry. `None` only
    /// if the history does not replay (an operation that was refused was
    /// recorded): then nothing is folded and the replay reports the error.
    fn checkpoint_now(&self, step: u64, after: Option<&Scene>) -> Option<Checkpoint> {
        let mut scene = match after {
            Some(scene) => scene.clone(),
            None => self.replay(step).ok()?.0,
        };
        scene.take_touched();
        Some(Checkpoint { scene, step, entries: self.entries.len(), bytes: self.bytes })
    }

    fn fold(&mut self, cp: Checkpoint) {
        self.entries.drain(..cp.entries);
        self.bytes -= cp.bytes;
        self.folded += cp.entries as u64;
        self.base = cp.scene;
        self.base_step = cp.step;
    }

    /// Replays the history sequentially from its base up to `until` steps;
    /// returns the scene and each retained operation's outcome. Refused if
    /// `until` is before the base step or before a retained operation.
    pub fn replay(&self, until: u64) -> Result<(Scene, Vec<OpOutcome>)> {
        if until < self.base_step {
            return Err(ClayError::Param {
                name: "until",
                reason: format!(
                    "step {until} is before step {}, the oldest this history replays ({} operations folded)",
                    self.base_step, self.folded
                ),
            });
        }
        if let Some(last) = self.entries.last().filter(|e| e.step > until) {
            return Err(ClayError::Param {
                name: "until",
                reason: format!("an operation was recorded at step {}, past the replay end {until}", last.step),
            });
        }
        let mut scene = self.base.clone();
        let mut outcomes = Vec::with_capacity(self.entries.len());
        let mut s = self.base_step;
        for e in &self.entries {
            step::run(scene.lattice_mut(), &self.params, s, e.step - s);
            s = e.step;
            outcomes.push(scene.apply(&e.op)?);
        }
        step::run(scene.lattice_mut(), &self.params, s, until - s);
        Ok((scene, outcomes))
    }
}
