//! A session (SPEC §8): an engine owned by its own thread (the actor), fed
//! through two bounded queues, publishing its state through a latest-value
//! channel and a status snapshot.
//!
//! - **Running or at rest.** After creation and after each applied
//!   operation the actor runs steps until two consecutive quiet steps (SPEC
//!   §3) or the per-run cap, in slices of about 2 ms so that it stays
//!   responsive; a quiet step that ends one slice counts toward the two that
//!   the next may complete, so the resting step does not depend on the
//!   slicing. At rest it blocks on its queues and uses no CPU.
//! - **Where an operation lands.** Operations are applied between slices,
//!   at the step the engine is at: at rest, the resting step.
//! - **Read your writes.** The status snapshot (`GetSession`) is updated
//!   before a batch's acknowledgements leave; exports are cut by the actor at
//!   the current boundary; publications carry the count of acknowledged
//!   batches, and a viewer that sees an older one asks for a fresh one.
//! - **Two queues.** Operations (bounded, not read while a batch waits for
//!   its settle run) and control (exports, publication requests, waits,
//!   stop), always read between slices — so reads and deletes never wait
//!   behind a long run or a settling batch.
//! - **Faults stay inside.** A failed run or a panic on the actor marks the
//!   session failed: its calls get INTERNAL, its streams end, the server
//!   and other sessions go on.
//!
//! The session knows nothing of protobuf or gRPC: it takes core operations
//! and gives back core results; the service's `convert` builds the
//! messages.
//!
//! # Layout
//! - `handle`: [`Session`], what the service holds and calls: queues in,
//!   status and publications out.
//! - `start`: making one, new or recovered, and its actor thread.
//! - `recovery`: SPEC §8 replay of a stored session.
//! - `actor`: the actor's state and loop (queues, slices of the run,
//!   waits, drain), with what it does in files of their own:
//!   `actor/batch` (batches, settle runs, the commit pipeline: acknowledged
//!   in order once durable, taken back if refused), `actor/undo` (undo,
//!   redo, the state before an operation for forks), `actor/publish`
//!   (publications for viewers).
//! - `keys`: idempotency keys of the operations in effect.
//! - `run`: the current run and the first steps of a new session.
//! - `fatal`: why an actor stops.
//! - [`frozen`]: the cells of a publication, copy on write.
//!
//! Within `session`, the arrows run one way too: `start` → `actor` →
//! `recovery`, `handle`, `keys`, `run`, `fatal`; the actor's own files only
//! add behaviour to its state.

mod actor;
mod fatal;
pub mod frozen;
mod handle;
mod keys;
mod recovery;
mod run;
mod start;

use std::time::{SystemTime, UNIX_EPOCH};

use clay_core::scenario::DensityStats;
use clay_core::{OpOutcome, Operation, Scene};

pub use self::fatal::Fatal;
pub use self::frozen::Frozen;
pub use self::handle::{Session, Submitted, ViewerGuard};
pub use self::keys::MAX_KEYS;
pub use self::recovery::{RecoveryError, Stored};
pub use self::start::{Origin, SessionSpec};
pub use crate::data::RunState;

/// Whether a session lives, and if not, why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Life {
    Alive,
    Deleted,
    ShuttingDown,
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
}

/// A page of a session's history: the oldest seq kept, and its entries.
pub type HistoryPage = (u64, Vec<HistoryItem>);

fn now_us() -> u64 {
    SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_micros() as u64).unwrap_or(0)
}

fn tool_positions(scene: &Scene) -> Vec<ToolPos> {
    scene.tools().map(|(id, t)| ToolPos { id: id.0, position: t.position() }).collect()
}
