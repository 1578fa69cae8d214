//! The sessions this server holds: by id, admitted against the limits,
//! started (stored first when there is a store), recovered from the store
//! at start, found for a call (on a replica: taken over, or refused with
//! the holder), drained and stopped. Knows nothing of gRPC: the service
//! asks it for sessions and converts what they answer.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use clay_core::{Params, Scene};
use parking_lot::RwLock;
use rand::RngExt;

use crate::admission::{Admission, Reservation};
use crate::auth::{PlainTokens, Tokens};
use crate::config::ServerConfig;
use crate::data::{Cut, SessionRecord, StoredSession};
use crate::error::ServiceError;
use crate::quota::{Creator, UNKNOWN_CREATOR};
use crate::replicas::{LocalSessions, Replicas};
use crate::session::{Fault, Life, Origin, Session, SessionSpec, Stored};
use crate::store::Store;

/// The registry of sessions.
pub struct Registry {
    sessions: RwLock<HashMap<String, Arc<Session>>>,
    admission: Admission,
    config: Arc<ServerConfig>,
    /// Where sessions are kept (`None`: ephemeral).
    store: Option<Arc<dyn Store>>,
    /// Sessions shared with other replicas (`--store nats://…`): a call for
    /// a session not held here takes it over or names its holder.
    replicas: Option<Arc<Replicas>>,
    draining: AtomicBool,
}

impl Registry {
    pub fn new(config: Arc<ServerConfig>, store: Option<Arc<dyn Store>>, replicas: Option<Arc<Replicas>>) -> Registry {
        Registry {
            sessions: RwLock::default(),
            admission: Admission::new(
                config.limits.max_sessions,
                config.limits.max_cells_total,
                config.security.quotas.sessions,
                config.security.quotas.cells,
            ),
            config,
            store,
            replicas,
            draining: AtomicBool::new(false),
        }
    }

    pub fn config(&self) -> &ServerConfig {
        &self.config
    }

    pub fn replicas(&self) -> Option<&Arc<Replicas>> {
        self.replicas.as_ref()
    }

    /// A session slot for `creator`, taken before anything is built, so
    /// that parallel creates past the limit cost nothing.
    pub fn reserve(&self, creator: &Creator) -> Result<Reservation, ServiceError> {
        self.admission.reserve_session(creator)
    }

    /// Worker threads a new session asks for, within the limit.
    pub fn check_threads(&self, asked: u32) -> Result<usize, ServiceError> {
        let threads = asked.max(1) as usize;
        let max = self.config.limits.max_threads_per_session;
        if threads > max {
            return Err(ServiceError::ResourceExhausted(format!(
                "`threads`: {threads} is more than the limit of {max} per session"
            )));
        }
        Ok(threads)
    }

    /// A session of this many cells is within the per-session limit.
    pub fn check_cells(&self, cells: usize) -> Result<(), ServiceError> {
        let max = self.config.limits.max_cells_per_session;
        if cells > max {
            return Err(ServiceError::ResourceExhausted(format!(
                "{cells} cells is more than the limit of {max} per session"
            )));
        }
        Ok(())
    }

    /// Starts a new session from `scene` at `step` (stored first when there
    /// is a store) and registers it; blocking. Its plain tokens leave once,
    /// here.
    pub fn create(
        &self,
        scene: Scene,
        step: u64,
        params: Params,
        threads: usize,
        fault: Option<Fault>,
        mut reservation: Reservation,
    ) -> Result<(Arc<Session>, PlainTokens), ServiceError> {
        reservation.add_cells(scene.lattice().dims().len())?;
        let id: String = rand::rng().random::<[u8; 8]>().iter().map(|b| format!("{b:02x}")).collect();
        let (tokens, plain) = Tokens::generate();
        let (owner_hash, viewer_hash) = tokens.hashes_hex();
        let dims = scene.lattice().dims();
        let record = SessionRecord {
            id: id.clone(),
            rule: params.rule as u32,
            threshold: params.threshold,
            alpha_q16: params.alpha.q16(),
            seed: params.seed,
            threads,
            sides: dims.sides()[..dims.rank()].iter().map(|&s| s as u32).collect(),
            created_unix_ms: SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_millis() as u64).unwrap_or(0),
            owner_hash,
            viewer_hash,
            creator: reservation.creator().to_string(),
        };
        let origin = Origin::New { record, step };
        let session = Arc::new(Session::start(self.spec(
            id.clone(),
            tokens,
            scene,
            params,
            threads,
            fault,
            reservation,
            origin,
        ))?);
        self.sessions.write().insert(id.clone(), session.clone());
        self.count();
        metrics::counter!("clay_sessions_created_total", "creator" => crate::quota::label(&session.creator))
            .increment(1);
        tracing::info!(session = %id, creator = %session.creator, cells = session.cells, threads, rule = %params.rule, "session created");
        Ok((session, plain))
    }

    #[allow(clippy::too_many_arguments)]
    fn spec(
        &self,
        id: String,
        tokens: Tokens,
        scene: Scene,
        params: Params,
        threads: usize,
        fault: Option<Fault>,
        reservation: Reservation,
        origin: Origin,
    ) -> SessionSpec {
        SessionSpec {
            id,
            tokens,
            scene,
            params,
            threads,
            config: self.config.session.clone(),
            store: self.store.clone(),
            fault,
            reservation,
            origin,
        }
    }

    fn count(&self) {
        metrics::gauge!("clay_sessions").set(self.sessions.read().len() as f64);
    }

    /// Brings back every stored session (its newest snapshot before any
    /// undone operation plus the log after it, SPEC §8 replay; the undo
    /// window from its base). One that cannot be rebuilt is kept as a
    /// failed session — its owner sees why and can delete it — without
    /// stopping the others. Returns how many came back alive; blocking.
    pub fn recover(&self) -> Result<usize, ServiceError> {
        let Some(store) = self.store.clone() else { return Ok(0) };
        let t0 = Instant::now();
        let mut n = 0;
        for stored in store.load()? {
            let (id, session) = match stored {
                Ok(stored) => {
                    let id = stored.record.id.clone();
                    let record = stored.record.clone();
                    match self.recover_one(stored) {
                        Ok(s) => {
                            n += 1;
                            (id, s)
                        }
                        Err(e) => {
                            tracing::error!(session = %id, error = %e, "cannot recover the session; it is marked failed");
                            (id.clone(), failed_session(id, Some(record), format!("cannot be recovered: {e}")))
                        }
                    }
                }
                Err(bad) => {
                    tracing::error!(session = %bad.id, error = %bad.why, "cannot read the stored session; it is marked failed");
                    let why = format!("its stored data cannot be read: {}", bad.why);
                    (bad.id.clone(), failed_session(bad.id, bad.record, why))
                }
            };
            self.sessions.write().insert(id, Arc::new(session));
        }
        self.count();
        tracing::info!(sessions = n, seconds = t0.elapsed().as_secs_f64(), "sessions recovered");
        Ok(n)
    }

    fn recover_one(&self, stored: StoredSession) -> Result<Session, ServiceError> {
        let r = &stored.record;
        let params = r.params().map_err(|e| ServiceError::Internal(format!("the stored parameters: {e}")))?;
        let tokens = Tokens::from_hashes_hex(&r.owner_hash, &r.viewer_hash)
            .ok_or_else(|| ServiceError::Internal("the stored token hashes are malformed".into()))?;
        let mut reservation = self.admission.reserve_recovered(&creator_of(r))?;
        reservation.add_cells(stored.base.scene.lattice().dims().len())?;
        let latest = stored.latest.filter(|l| {
            let fits = l.cut.fits(&stored.log);
            if !fits {
                let Cut { seq, step, .. } = l.cut;
                tracing::warn!(session = %r.id, seq, step, "a snapshot cut past a later operation is ignored");
            }
            fits
        });
        let (start, base) = match latest {
            Some(latest) => (latest, Some(stored.base)),
            None => (stored.base, None),
        };
        let origin =
            Origin::Recovered(Stored { cut: start.cut, base, log: stored.log, undone_from: stored.undone_from });
        Session::start(self.spec(r.id.clone(), tokens, start.scene, params, r.threads, None, reservation, origin))
    }

    /// Refuses new work from now on (health goes NOT_SERVING elsewhere).
    pub fn drain(&self) {
        self.draining.store(true, Ordering::Release);
    }

    /// UNAVAILABLE once the server drains.
    pub fn check_open(&self) -> Result<(), ServiceError> {
        if self.draining.load(Ordering::Acquire) { Err(ServiceError::Unavailable) } else { Ok(()) }
    }

    /// Ends every session and joins its actor (after the server stopped
    /// serving); blocking.
    pub fn stop_all(&self) {
        let all: Vec<Arc<Session>> = self.sessions.write().drain().map(|(_, s)| s).collect();
        for s in &all {
            s.end(Life::ShuttingDown);
        }
        for s in all {
            s.join();
        }
    }

    /// The session a call names: here, or (on a replica) taken over now,
    /// or refused with its holder.
    pub fn get(&self, id: &str) -> Result<Arc<Session>, ServiceError> {
        if id.is_empty() {
            return Err(ServiceError::invalid("session_id", "missing"));
        }
        if let Some(replicas) = &self.replicas {
            return replicas.session(self, id);
        }
        self.sessions.read().get(id).cloned().ok_or_else(|| ServiceError::NotFound(id.to_string()))
    }

    /// Every session held here.
    pub fn all(&self) -> Vec<Arc<Session>> {
        self.sessions.read().values().cloned().collect()
    }

    /// Takes `id` out of the registry; the caller ends it.
    pub fn remove(&self, id: &str) -> Option<Arc<Session>> {
        let removed = self.sessions.write().remove(id);
        self.count();
        removed
    }

    /// Deletes `id` from the store (after its session ended); blocking.
    pub fn delete_stored(&self, id: &str) -> Result<(), ServiceError> {
        match &self.store {
            Some(store) => Ok(store.delete(id)?),
            None => Ok(()),
        }
    }
}

/// Whom a stored session counts against.
fn creator_of(r: &SessionRecord) -> Creator {
    if r.creator.is_empty() { UNKNOWN_CREATOR.into() } else { r.creator.as_str().into() }
}

/// A stored session that cannot be rebuilt, shown failed with `why`.
fn failed_session(id: String, record: Option<SessionRecord>, why: String) -> Session {
    let creator = record.as_ref().map_or_else(|| UNKNOWN_CREATOR.into(), creator_of);
    let tokens = record
        .as_ref()
        .and_then(|r| Tokens::from_hashes_hex(&r.owner_hash, &r.viewer_hash))
        .unwrap_or_else(|| Tokens::generate().0);
    let params = record
        .as_ref()
        .and_then(|r| r.params().ok())
        .unwrap_or_else(|| clay_core::Params::new(clay_core::Rule::Bingham, 1));
    let sides = record.map(|r| r.sides).unwrap_or_default();
    Session::failed(id, tokens, creator, params, sides, why)
}

/// What a takeover needs of the registry.
impl LocalSessions for Registry {
    fn running(&self, id: &str) -> Option<Arc<Session>> {
        self.sessions.read().get(id).cloned()
    }

    fn forget(&self, id: &str) -> Option<Arc<Session>> {
        self.sessions.write().remove(id)
    }

    fn adopt(&self, stored: StoredSession) -> Result<Arc<Session>, ServiceError> {
        let s = Arc::new(self.recover_one(stored)?);
        self.sessions.write().insert(s.id.clone(), s.clone());
        Ok(s)
    }
}
