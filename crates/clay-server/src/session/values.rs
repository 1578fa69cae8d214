//! What goes in and out of a session: the requests its handle takes, the
//! results, status and publications it gives back.

use std::time::{SystemTime, UNIX_EPOCH};

use clay_core::scenario::DensityStats;
use clay_core::{OpOutcome, Operation, Scene};

use super::frozen::Frozen;
use crate::data::RunState;

/// Whether a session lives, and if not, why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Life {
    Alive,
    Deleted,
    ShuttingDown,
    /// Idle: stored as it stands and leaving memory; the next call brings
    /// it back from the store (on a replica, wherever it lands).
    Hibernating,
    /// This replica lost the session's lease; the replica that holds it
    /// now, if one does.
    LeaseLost {
        holder: Option<String>,
    },
    Failed(String),
}

/// A tool's id and anchor position.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ToolPos {
    pub id: u8,
    pub position: [i64; 3],
}

/// What `GetSession` reports; updated by the actor before it replies.
#[derive(Clone, Debug)]
pub struct Status {
    pub step: u64,
    pub state: RunState,
    pub run_steps: u64,
    pub total_mass: u64,
    pub tools: Vec<ToolPos>,
    pub history_len: u64,
    /// Operations Undo can take back (the retained history).
    pub undo_len: u64,
    /// Undone operations Redo can apply again.
    pub redo_len: u64,
}

/// The state a session publishes for its viewers.
pub struct Published {
    /// Increases with every publication: viewers count what they skipped.
    pub seq: u64,
    /// Batches acknowledged before this publication was cut.
    pub version: u64,
    pub step: u64,
    pub state: RunState,
    pub total_mass: u64,
    /// The cells, band by band shared with the publication before where
    /// they did not change.
    pub lattice: Frozen,
    pub tools: Vec<ToolPos>,
    pub published_us: u64,
}

/// One command for the actor: a core operation, or why the request could
/// not become one (acknowledged as refused, in order).
pub struct OpRequest {
    pub op: Result<Operation, String>,
    /// When > 0, the acknowledgement waits until the session rests or this
    /// many steps have run after the operation.
    pub settle_max_steps: u64,
    /// Its idempotency key, if any.
    pub key: Option<String>,
    /// Its id, as the client sent it (logged with the operation).
    pub command_id: u64,
}

/// What became of one command.
#[derive(Clone, Debug)]
pub struct OpResult {
    /// The step before which it was applied (or would have been).
    pub step: u64,
    pub outcome: Result<OpOutcome, String>,
    /// Steps run after it before the acknowledgement (with settle).
    pub settle_steps: u64,
    /// The session's state when the acknowledgement left.
    pub state: RunState,
    /// Its idempotency key was that of this applied operation (seq): it
    /// was not applied again, and `step` is that operation's.
    pub duplicate_of: Option<u64>,
}

/// What a wait for rest (`RunUntilStable`) reports.
pub struct RestReport {
    pub steps: u64,
    pub state: RunState,
    pub step: u64,
    pub stats: DensityStats,
}

/// Test hooks, honoured only when the server was started with fault
/// injection enabled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fault {
    /// The actor panics when it applies its first operation.
    ActorPanic,
    /// Worker 0 panics at this step.
    WorkerPanic(u64),
}

/// One entry of a history page.
pub struct HistoryItem {
    pub seq: u64,
    pub step: u64,
    pub op: Operation,
    /// Undone: Redo can apply it again.
    pub undone: bool,
    /// The command it came from: its id and idempotency key as sent.
    pub command_id: u64,
    pub key: Option<String>,
}

/// A page of a session's history: the oldest seq kept, and its entries.
pub type HistoryPage = (u64, Vec<HistoryItem>);

pub(super) fn now_us() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_micros() as u64).unwrap_or(0)
}

pub(super) fn tool_positions(scene: &Scene) -> Vec<ToolPos> {
    scene.tools().map(|(id, t)| ToolPos { id: id.0, position: t.position() }).collect()
}
