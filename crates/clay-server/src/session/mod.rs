//! A session (SPEC §8): an engine owned by its actor — a task on the
//! server's runtime that holds a thread (and worker permits) only while it
//! has work — fed through two bounded queues, publishing its state through
//! a latest-value channel and a status snapshot.
//!
//! - **Running or at rest.** After creation and after each applied
//!   operation the actor runs steps until two consecutive quiet steps (SPEC
//!   §3) or the per-run cap, in slices of about 2 ms so that it stays
//!   responsive; a quiet step that ends one slice counts toward the two that
//!   the next may complete, so the resting step does not depend on the
//!   slicing. At rest it awaits its queues as a task: no thread, no CPU.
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
//! - `start`: making one, new or recovered, and its actor's task.
//! - `workers`: the server's worker permits that busy phases take, fairly.
//! - `recovery`: SPEC §8 replay of a stored session.
//! - `actor`: the actor's state and loop (queues, slices of the run,
//!   waits, drain), with what it does in files of their own:
//!   `actor/batch` (batches, settle runs, the commit pipeline: acknowledged
//!   in order once durable, taken back if refused), `actor/undo` (undo,
//!   redo, the state before an operation for forks), `actor/publish`
//!   (publications for viewers).
//! - `keys`: idempotency keys of the operations in effect.
//! - `run`: the current run and the first steps of a new session.
//! - `values`: what goes in and out of a session (requests, results,
//!   status, publications).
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
mod values;
mod workers;

pub use self::fatal::Fatal;
pub use self::frozen::Frozen;
pub use self::handle::{Session, Submitted, ViewerGuard};
pub use self::keys::MAX_KEYS;
pub use self::recovery::{RecoveryError, Stored};
pub use self::start::{Origin, SessionSpec};
pub use self::values::{
    Fault, HistoryItem, HistoryPage, Life, OpRequest, OpResult, Published, RestReport, Status, ToolPos,
};
pub use self::workers::Workers;
pub use crate::data::RunState;
