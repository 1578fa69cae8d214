//! A session's data as the server keeps it, below everything else: where a
//! run stands, the operations that landed and where, the cuts of stored
//! states, and what the stores hand back. Plain values: no I/O, no wire
//! format (the log's bytes are `codec`'s), no threads.

use clay_core::{Operation, Scene};
use serde::{Deserialize, Serialize};

/// Where a session is in SPEC §8's cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum RunState {
    Running,
    /// At rest: two quiet steps.
    Stable,
    /// At rest: the run reached its step cap first.
    Capped,
}

impl RunState {
    pub fn at_rest(self) -> bool {
        self != RunState::Running
    }
}

/// The run an operation found when it landed (SPEC §8: undoing it returns
/// the session to this run, at rest or running); also the run a snapshot
/// was cut in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Landed {
    pub state: RunState,
    /// Steps that run had taken.
    pub run_steps: u64,
    /// Its last step moved nothing.
    pub quiet: bool,
}

/// One logged operation.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogEntry {
    pub seq: u64,
    pub step: u64,
    pub op: Operation,
    pub landed: Landed,
    /// The command's idempotency key, if it had one.
    pub key: Option<String>,
    /// The command's id, as its client sent it (0 where it was logged by a
    /// clayd that did not keep it).
    pub command_id: u64,
}

/// What is kept of a session besides its log.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct SessionRecord {
    pub id: String,
    pub rule: u32,
    pub threshold: u32,
    pub alpha_q16: u32,
    pub seed: u64,
    pub threads: usize,
    pub sides: Vec<u32>,
    pub created_unix_ms: u64,
    pub owner_hash: String,
    pub viewer_hash: String,
    /// Who created it (`key:NAME`, `cert:SUBJECT`, `addr:IP`): whose quotas
    /// it counts against. Empty in sessions an older clayd stored.
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub creator: String,
}

impl SessionRecord {
    /// The automaton parameters it records, validated as a new session's.
    pub fn params(&self) -> Result<clay_core::Params, clay_core::ClayError> {
        let rule = clay_core::Rule::from_number(self.rule).ok_or_else(|| clay_core::ClayError::Param {
            name: "rule",
            reason: format!("the stored rule {} is not one", self.rule),
        })?;
        let alpha = clay_core::AlphaQ16::new(self.alpha_q16)?;
        Ok(clay_core::Params::new(rule, self.threshold).with_alpha(alpha).with_seed(self.seed))
    }
}

/// Where a snapshot was cut: right after operation `seq` (0: the initial
/// state), at `step`; or, with `run`, at a later `step` of the run that
/// operation began (the session stored as it stopped), in that run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cut {
    pub seq: u64,
    pub step: u64,
    pub run: Option<Landed>,
}

impl Cut {
    /// Right after operation `seq`, at `step`, before any step of its run.
    pub fn after(seq: u64, step: u64) -> Cut {
        Cut { seq, step, run: None }
    }

    /// Whether the session can go on from here given the operations logged
    /// after it: a cut later in a run must precede, in steps, every
    /// operation logged after its own (a former holder's late snapshot must
    /// never put the session past an operation).
    pub fn fits(&self, log: &[LogEntry]) -> bool {
        self.run.is_none() || log.iter().filter(|e| e.seq > self.seq).all(|e| e.step >= self.step)
    }
}

/// A stored state and where it was cut.
pub struct StoredSnapshot {
    pub cut: Cut,
    pub scene: Scene,
}

/// A session as recovery finds it.
pub struct StoredSession {
    pub record: SessionRecord,
    /// The oldest kept snapshot: the undo window starts after it.
    pub base: StoredSnapshot,
    /// The newest snapshot before the undone operations, when newer than
    /// the base: the state is rebuilt from it.
    pub latest: Option<StoredSnapshot>,
    /// Every kept operation after the base, in order, undone ones included.
    pub log: Vec<LogEntry>,
    /// The first undone seq, if an undo is in effect.
    pub undone_from: Option<u64>,
}

/// A stored session that cannot be rebuilt: it is shown failed, so that
/// its owner (if its record is readable) or an admin can see why and
/// delete it.
#[derive(Debug)]
pub struct Unreadable {
    pub id: String,
    pub record: Option<SessionRecord>,
    pub why: String,
}

/// A stored session, or one that cannot be read and why.
pub type Loaded = Result<StoredSession, Unreadable>;

/// A stored session as a replica that does not step it lists it.
#[derive(Clone, Debug)]
pub struct Listed {
    pub record: SessionRecord,
    /// Where its newest kept snapshot was cut.
    pub newest: Option<Cut>,
    /// The replica holding its lease (`None`: nobody does, or the store
    /// has no leases).
    pub holder: Option<String>,
    /// When a call last named it (Unix ms), as the store last heard; its
    /// creation time if never told.
    pub last_used_ms: u64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_snapshot_cut_later_in_a_run_fits_only_before_the_operations_after_it() {
        let op = |seq, step| LogEntry {
            seq,
            step,
            op: Operation::Move { tool: clay_core::ToolId(0), direction: clay_core::Direction::DOWN_2D },
            landed: Landed { state: RunState::Stable, run_steps: 2, quiet: true },
            key: None,
            command_id: 0,
        };
        let run = Some(Landed { state: RunState::Stable, run_steps: 9, quiet: true });
        let cut = Cut { seq: 3, step: 30, run };
        assert!(cut.fits(&[op(1, 5), op(3, 21), op(4, 30), op(5, 44)]));
        assert!(!cut.fits(&[op(4, 29)]), "an operation logged after it landed before its step");
        assert!(Cut::after(3, 30).fits(&[op(4, 29)]));
    }
}
