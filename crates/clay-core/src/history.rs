//! A session's history (SPEC §4): the initial state, the parameters and the
//! operations with the step index before which each was applied. Replaying
//! it reproduces every state bit for bit.

use crate::error::Result;
use crate::rule::Params;
use crate::step;
use crate::tool::{OpOutcome, Operation, Scene};

/// One recorded operation: applied after steps `0 .. step` had run.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Entry {
    pub step: u64,
    pub op: Operation,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct History {
    /// The initial scene: lattice and any tools already placed.
    pub initial: Scene,
    pub params: Params,
    pub entries: Vec<Entry>,
}

impl History {
    pub fn new(initial: Scene, params: Params) -> History {
        History { initial, params, entries: Vec::new() }
    }

    /// Records an accepted operation. Refused operations change nothing and
    /// need no record.
    pub fn record(&mut self, step: u64, op: Operation) {
        debug_assert!(self.entries.last().is_none_or(|e| e.step <= step), "history goes forward");
        self.entries.push(Entry { step, op });
    }

    /// Replays the history sequentially up to `until` steps; returns the scene
    /// and each operation's outcome.
    pub fn replay(&self, until: u64) -> Result<(Scene, Vec<OpOutcome>)> {
        let mut scene = self.initial.clone();
        let mut outcomes = Vec::with_capacity(self.entries.len());
        let mut s = 0u64;
        for e in &self.entries {
            assert!(e.step <= until, "entry at step {} is past the replay end {until}", e.step);
            step::run(scene.lattice_mut(), &self.params, s, e.step - s);
            s = e.step;
            outcomes.push(scene.apply(&e.op)?);
        }
        step::run(scene.lattice_mut(), &self.params, s, until - s);
        Ok((scene, outcomes))
    }
}
