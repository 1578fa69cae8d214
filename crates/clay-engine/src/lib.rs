//! The pipelined layer engine: p worker threads own horizontal layers of one
//! lattice and run even and odd Margolus steps pipelined, handing ownership
//! of the boundary rows back and forth through a Petri-net token protocol on
//! crossbeam channels: no global barrier per step, no lock on the hot path.
//!
//! Knows nothing of gRPC or async runtimes; gives the same bits as
//! `clay-core`'s sequential automaton for any thread count and layer split.
//!
//! # Layout
//! - [`net`]: the net — layer split, regions per step parity, which boundary
//!   token a step takes and hands on. Pure functions.
//! - `shared`: the one `unsafe` module — lending the lattice to the workers.
//! - `ledger`: barrier-free stability detection.
//! - [`changes`]: which row bands changed since a step (for delta frames).
//! - [`pool`]: the run loop — a run as a chain of chunks, each lent to its
//!   workers; `pool::worker`: a worker's steps and token waits (waiting
//!   workers poll briefly, then park); `pool::crew`: the threads that carry
//!   the workers, a pool's own or one [`Crew`] shared by many pools (a
//!   server's), which lends each chunk the threads it has free.
//! - `policy`: what the run loop asks between chunks — each chunk's width,
//!   steps and split. Pure decisions, one policy to a module:
//!   [`width`] (the busy-cores policy: fewer workers while they do not get
//!   their cores, more again when trying them pays), `short_steps` (one
//!   worker while steps are too short to split), `follow` (splits that
//!   follow the measured work).
//! - `thread_clock`: a thread's on-CPU and run-queue time (schedstat), and the
//!   machine's runnable threads (`/proc/loadavg`).
//! - [`engine`]: a session's engine — scene, step counter, operations at
//!   exact step boundaries, history, snapshots.
//! - [`baseline`]: the same work with a barrier per step, for benchmarks.

pub mod baseline;
pub mod changes;
pub mod engine;
mod error;
mod ledger;
pub mod net;
mod policy;
pub mod pool;
mod shared;
mod thread_clock;

pub use engine::Engine;
pub use error::{EngineError, Result};
pub use ledger::MAX_WORKERS;
pub use policy::width;
pub use pool::{Crew, CrewCounts, Pool, PoolConfig, RunOutcome, RunRequest, Schedule, TokenWaits, WorkerGauge};
pub use width::WindowStats;
