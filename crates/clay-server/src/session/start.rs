//! Making a session: its engine (new, or rebuilt from the store), its
//! queues and channels, and its actor as a task on the server's runtime;
//! and the stand-in for a stored session that cannot be rebuilt.

use std::sync::Arc;
use std::sync::atomic::AtomicU64;

use clay_core::{Lattice, Params, Scene};
use clay_engine::PoolConfig;
use tokio::sync::{mpsc, watch};
use tracing::Instrument;

use super::actor::{Actor, Channels, Settings};
use super::frozen::Frozen;
use super::handle::{Latch, Session, Shared};
use super::recovery::{self, Restored, Stored};
use super::values::{Fault, Life, Published, Status, now_us, tool_positions};
use super::workers::Workers;
use crate::admission::Reservation;
use crate::auth::Tokens;
use crate::config::SessionConfig;
use crate::data::RunState;
use crate::data::SessionRecord;
use crate::error::ServiceError;
use crate::store::Store;

/// Batches of operations queued per session: each stream or unary call has
/// at most one in flight, so this bounds waiting callers, not memory.
const OPS_QUEUE: usize = 16;
const CONTROL_QUEUE: usize = 64;

/// Everything a new session needs.
pub struct SessionSpec {
    pub id: String,
    pub tokens: Tokens,
    pub scene: Scene,
    pub params: Params,
    pub threads: usize,
    pub config: SessionConfig,
    /// Where operations are made durable before they are acknowledged
    /// (`None`: ephemeral).
    pub store: Option<Arc<dyn Store>>,
    /// A test hook (the server's fault injection).
    pub fault: Option<Fault>,
    /// The session's share of the server's limits, given back when its
    /// actor and engine have ended.
    pub reservation: Reservation,
    /// A new session (stored at start) or one recovered from the store.
    pub origin: Origin,
    /// When a call last named it (Unix ms): now for a new one, the store's
    /// for one recovered.
    pub last_used_ms: u64,
    /// The server's worker permits its busy phases take.
    pub workers: Workers,
}

/// Where a session comes from.
pub enum Origin {
    /// Created now at `step` (0, or a fork's step); stored (with this
    /// record) before it answers anything.
    New { record: SessionRecord, step: u64 },
    /// Recovered from what the store holds ([`Stored`]; the spec's scene is
    /// the state cut at its `cut`).
    Recovered(Stored),
}

impl Session {
    /// Starts the session: stored first if it is new, rebuilt if it is
    /// recovered, then its actor runs as a task on the server's runtime.
    pub fn start(spec: SessionSpec) -> Result<Session, ServiceError> {
        let SessionSpec {
            id,
            tokens,
            scene,
            params,
            threads,
            config,
            store,
            fault,
            reservation,
            origin,
            last_used_ms,
            workers,
        } = spec;
        // The actor is a task: a session needs the server's runtime.
        let handle = tokio::runtime::Handle::try_current()
            .map_err(|_| ServiceError::Internal("a session runs on the server's runtime, and there is none".into()))?;
        let creator = reservation.creator().clone();
        let dims = scene.lattice().dims();
        let sides = dims.sides()[..dims.rank()].iter().map(|&s| s as u32).collect();
        // The engine's workers are the server's, lent to each chunk.
        let mut pool = PoolConfig { crew: Some(workers.crew().clone()), ..PoolConfig::new(threads) };
        if let Some(Fault::WorkerPanic(step)) = fault {
            pool.fault = Some((0, step));
        }
        let run_cap = config.max_run_steps.max(2);
        let restored = match origin {
            Origin::New { record, step } => {
                if let Some(store) = &store {
                    store.create(&record, &scene, step)?;
                }
                recovery::fresh(scene, params, pool, &config, run_cap, step, store.is_some())?
            }
            Origin::Recovered(stored) => recovery::restore(scene, params, pool, &config, run_cap, stored)
                .map_err(|e| ServiceError::Cause(Box::new(e)))?,
        };
        let status = status_of(&restored);
        let (frames_tx, frames) = watch::channel(Arc::new(first_publication(&restored, &status)));
        let shared = Arc::new(Shared::new(status, Life::Alive, false));
        let (ops, ops_rx) = mpsc::channel(OPS_QUEUE);
        let (control, control_rx) = mpsc::channel(CONTROL_QUEUE);
        let (ended_tx, ended) = watch::channel(false);
        let channels = Channels { ops: ops_rx, control: control_rx, frames: frames_tx };
        let settings = Settings { run_cap, config, store, fault, meter: reservation.meter() };
        let actor = Box::new(Actor::new(id.clone(), restored, channels, shared.clone(), settings));
        let span = tracing::info_span!("session", id = %id);
        let (actor_shared, done) = (shared.clone(), Arc::new(Latch::default()));
        let ended_latch = done.clone();
        handle.spawn(
            async move {
                if let Err(fatal) = actor.drive(workers).await {
                    tracing::error!(error = %fatal, "session failed");
                    actor_shared.end(Life::Failed(fatal.to_string()));
                }
                // The engine (and its workers) are gone by now: give the
                // limits back, then say so.
                drop(reservation);
                ended_latch.set();
                let _ = ended_tx.send(true);
            }
            .instrument(span),
        );
        Ok(Session {
            id,
            tokens,
            creator,
            params,
            threads,
            sides,
            cells: dims.len(),
            run_cap,
            ops,
            control,
            frames,
            shared,
            ended,
            done,
            last_used: AtomicU64::new(last_used_ms),
            attachment: Default::default(),
        })
    }

    /// A stored session that could not be rebuilt: it answers every call
    /// with its failure (INTERNAL, naming why) until it is deleted. No
    /// engine, no threads, no cells reserved.
    pub fn failed(
        id: String,
        tokens: Tokens,
        creator: crate::quota::Creator,
        params: Params,
        sides: Vec<u32>,
        why: String,
    ) -> Session {
        let lattice = Lattice::new(clay_core::Dims::new2(2, 2).expect("2 × 2 is a lattice"));
        let status = Status {
            step: 0,
            state: RunState::Stable,
            run_steps: 0,
            total_mass: 0,
            tools: Vec::new(),
            history_len: 0,
            undo_len: 0,
            redo_len: 0,
        };
        let (_, frames) = watch::channel(Arc::new(Published {
            seq: 0,
            version: 0,
            step: 0,
            state: RunState::Stable,
            total_mass: 0,
            lattice: Frozen::capture(&lattice, 0),
            tools: Vec::new(),
            published_us: now_us(),
        }));
        let (ops, _) = mpsc::channel(1);
        let (control, _) = mpsc::channel(1);
        let (_, ended) = watch::channel(true);
        let done = Arc::new(Latch::default());
        done.set();
        let shared = Arc::new(Shared::new(status, Life::Failed(why), true));
        Session {
            id,
            tokens,
            creator,
            params,
            threads: 1,
            cells: 0,
            sides,
            run_cap: 0,
            ops,
            control,
            frames,
            shared,
            ended,
            done,
            last_used: AtomicU64::new(0),
            attachment: Default::default(),
        }
    }
}

/// What `GetSession` reports before the actor's first update.
fn status_of(r: &Restored) -> Status {
    Status {
        step: r.engine.step_index(),
        state: r.run.state,
        run_steps: r.run.steps,
        total_mass: r.engine.lattice().total_mass() as u64,
        tools: tool_positions(r.engine.scene()),
        history_len: r.seq,
        undo_len: r.engine.history().len() as u64,
        redo_len: r.redo.len() as u64,
    }
}

/// The publication a session starts with, as `status` reports it.
fn first_publication(r: &Restored, status: &Status) -> Published {
    Published {
        seq: 0,
        version: 0,
        step: status.step,
        state: status.state,
        total_mass: status.total_mass,
        lattice: Frozen::capture(r.engine.lattice(), 0),
        tools: status.tools.clone(),
        published_us: now_us(),
    }
}
