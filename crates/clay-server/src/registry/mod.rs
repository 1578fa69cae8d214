//! The sessions this server holds: by id, admitted against the limits,
//! started (stored first when there is a store), recovered from the store
//! at start, found for a call (on a replica: taken over, or refused with
//! the holder), drained and stopped. Knows nothing of gRPC: the service
//! asks it for sessions and converts what they answer.
//!
//! With a store, sessions are resident (an actor and an engine in memory)
//! only while used: `lifecycle` hibernates the idle ones, wakes them on
//! the next call, and expires the abandoned ones.

mod lifecycle;

pub use self::lifecycle::Dormant;

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Instant, SystemTime, UNIX_EPOCH};

use clay_core::{Params, Scene};
use parking_lot::{Mutex, RwLock};
use rand::RngExt;

use crate::admission::{Admission, Reservation};
use crate::auth::{PlainTokens, Tokens};
use crate::clock::Clock;
use crate::config::ServerConfig;
use crate::data::{Cut, SessionRecord, StoredSession, Unreadable};
use crate::error::ServiceError;
use crate::gates::Gates;
use crate::quota::{Creator, UNKNOWN_CREATOR};
use crate::replicas::{LocalSessions, Replicas};
use crate::session::{Fault, Life, Origin, Session, SessionSpec, Stored, Workers};
use crate::store::Store;

/// The registry of sessions.
pub struct Registry {
    /// Resident sessions. Lock order: `sessions`, then `dormant`.
    sessions: RwLock<HashMap<String, Arc<Session>>>,
    /// Hibernated sessions (embedded store only: on a replica the store
    /// itself is the directory, and a call takes a session over).
    dormant: RwLock<HashMap<String, Dormant>>,
    /// One wake, hibernation or expiry at a time per session.
    gates: Gates,
    /// When each session's last use was last written to the store.
    persisted_use: Mutex<HashMap<String, u64>>,
    /// On JetStream, when the directory was last read for expiry.
    expiry_scanned: Mutex<Option<u64>>,
    /// Where the next expiry scan of the replicated directory goes on
    /// (after this id; from the first: `None`).
    expiry_cursor: Mutex<Option<String>>,
    /// When the lifecycle last scanned every session.
    scanned: Mutex<Option<u64>>,
    clock: Clock,
    /// The worker permits every session's busy phases take.
    workers: Workers,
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
            dormant: RwLock::default(),
            gates: Gates::default(),
            persisted_use: Mutex::default(),
            expiry_scanned: Mutex::default(),
            expiry_cursor: Mutex::default(),
            scanned: Mutex::default(),
            clock: config.lifecycle.clock.clone(),
            workers: Workers::new(config.session.worker_threads(), config.session.busy_sessions()),
            admission: Admission::new(
                config.limits.max_sessions,
                config.limits.max_cells_total,
                config.security.quotas.sessions,
                config.security.quotas.cells,
            )
            .with_max_stored(if store.is_some() { config.limits.max_stored_sessions } else { usize::MAX })
            .with_max_resident_bytes(config.limits.max_resident_bytes()),
            config,
            store,
            replicas,
            draining: AtomicBool::new(false),
        }
    }

    pub fn config(&self) -> &ServerConfig {
        &self.config
    }

    pub fn has_store(&self) -> bool {
        self.store.is_some()
    }

    pub fn replicas(&self) -> Option<&Arc<Replicas>> {
        self.replicas.as_ref()
    }

    /// A session slot for `creator`, taken before anything is built, so
    /// that parallel creates past the limit cost nothing. With a store, the
    /// least recently used resting sessions hibernate to make room first;
    /// blocking.
    pub fn reserve(&self, creator: &Creator) -> Result<Reservation, ServiceError> {
        crate::replicas::in_place(|| self.with_room(true, 0, None, || self.admission.reserve_session(creator)))
    }

    /// `take` (a reservation, or cells added to one), with the least
    /// recently used resting sessions hibernated first to make room, and
    /// again if a parallel call took the room made (a few times at most).
    fn with_room<T>(
        &self,
        slot: bool,
        cells: usize,
        except: Option<&str>,
        mut take: impl FnMut() -> Result<T, ServiceError>,
    ) -> Result<T, ServiceError> {
        let mut tries = 0;
        loop {
            self.make_room(slot, cells, except);
            match take() {
                Err(ServiceError::ResourceExhausted(_))
                    if tries < 8 && self.hibernates() && !self.admission.resident_room_for(slot, cells) =>
                {
                    // A parallel call took the room, or is still giving
                    // back what it hibernated.
                    tries += 1;
                    std::thread::sleep(std::time::Duration::from_millis(1));
                }
                taken => return taken,
            }
        }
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
        let cells = scene.lattice().dims().len();
        self.with_room(false, cells, None, || reservation.add_cells(cells))?;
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
        let now = self.clock.now_ms();
        let session = Arc::new(Session::start(self.spec(
            id.clone(),
            tokens,
            scene,
            params,
            threads,
            fault,
            reservation,
            origin,
            now,
        ))?);
        self.sessions.write().insert(id.clone(), session.clone());
        self.persisted_use.lock().insert(id.clone(), now);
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
        last_used_ms: u64,
    ) -> SessionSpec {
        SessionSpec {
            last_used_ms,
            workers: self.workers.clone(),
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

    /// The session gauges: `clay_sessions` (resident, as before),
    /// `clay_sessions_resident`, `_hibernated` and `_stored`.
    fn count(&self) {
        let resident = self.sessions.read().len();
        let dormant = self.dormant.read().len();
        metrics::gauge!("clay_sessions").set(resident as f64);
        metrics::gauge!("clay_sessions_resident").set(resident as f64);
        metrics::gauge!("clay_sessions_hibernated").set(dormant as f64);
        metrics::gauge!("clay_sessions_stored").set((resident + dormant) as f64);
    }

    /// Brings back every stored session (its newest snapshot before any
    /// undone operation plus the log after it, SPEC §8 replay; the undo
    /// window from its base). One that cannot be rebuilt is kept as a
    /// failed session — its owner sees why and can delete it — without
    /// stopping the others. Returns how many came back alive; blocking.
    pub fn recover(&self) -> Result<usize, ServiceError> {
        let Some(store) = self.store.clone() else { return Ok(0) };
        // On a replica the store is the directory: a call takes a session
        // over, and nothing is registered here.
        if self.hibernates() && self.replicas.is_none() {
            return self.register_stored(&*store);
        }
        let t0 = Instant::now();
        let mut n = 0;
        // When each was last used, for expiry (records only: cheap).
        let used: HashMap<String, u64> =
            store.list_stored()?.into_iter().map(|l| (l.record.id, l.last_used_ms)).collect();
        for stored in store.load()? {
            let (id, session) = match stored {
                Ok(stored) => {
                    let id = stored.record.id.clone();
                    let record = stored.record.clone();
                    let used = used.get(&id).copied().unwrap_or(record.created_unix_ms);
                    match self.recover_one(stored, used) {
                        Ok(s) => {
                            n += 1;
                            (id, s)
                        }
                        Err(e) => (id.clone(), unrecoverable(&id, Some(record), &e)),
                    }
                }
                Err(bad) => (bad.id.clone(), unreadable(bad)),
            };
            self.sessions.write().insert(id, Arc::new(session));
        }
        self.count();
        tracing::info!(sessions = n, seconds = t0.elapsed().as_secs_f64(), "sessions recovered");
        Ok(n)
    }

    fn recover_one(&self, stored: StoredSession, last_used_ms: u64) -> Result<Session, ServiceError> {
        let r = &stored.record;
        let params = r.params().map_err(|e| ServiceError::Internal(format!("the stored parameters: {e}")))?;
        let tokens = Tokens::from_hashes_hex(&r.owner_hash, &r.viewer_hash)
            .ok_or_else(|| ServiceError::Internal("the stored token hashes are malformed".into()))?;
        let (creator, cells) = (creator_of(r), stored.base.scene.lattice().dims().len());
        let mut reservation =
            self.with_room(true, cells, Some(&r.id), || self.admission.reserve_recovered(&creator))?;
        self.with_room(false, cells, Some(&r.id), || reservation.add_cells(cells))?;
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
        Session::start(self.spec(
            r.id.clone(),
            tokens,
            start.scene,
            params,
            r.threads,
            None,
            reservation,
            origin,
            last_used_ms,
        ))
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
    /// serving), then writes when each was last used; blocking.
    pub fn stop_all(&self) {
        let all: Vec<Arc<Session>> = self.sessions.write().drain().map(|(_, s)| s).collect();
        for s in &all {
            s.end(Life::ShuttingDown);
        }
        let used: Vec<(String, u64)> = all.iter().map(|s| (s.id.clone(), s.last_used())).collect();
        for s in all {
            s.join();
        }
        if let Some(store) = &self.store
            && let Err(e) = store.touch(&used)
        {
            tracing::warn!(error = %e, "writing when the sessions were last used failed");
        }
    }

    /// The session a call names, if `check` accepts its tokens: here, woken
    /// from hibernation (its tokens checked first: a stranger wakes
    /// nothing), or (on a replica) taken over now, or refused with its
    /// holder. Counts as a use. Blocking when it wakes or takes over.
    pub fn get(
        &self,
        id: &str,
        check: impl Fn(&Tokens) -> Result<(), ServiceError>,
    ) -> Result<Arc<Session>, ServiceError> {
        if id.is_empty() {
            return Err(ServiceError::invalid("session_id", "missing"));
        }
        let s = if let Some(replicas) = &self.replicas {
            replicas.session(self, id)?
        } else {
            let resident = self.sessions.read().get(id).cloned();
            match resident {
                Some(s) => s,
                None => self.wake(id, &check)?,
            }
        };
        check(&s.tokens)?;
        s.touch(self.clock.now_ms());
        Ok(s)
    }

    /// Every session resident here.
    pub fn all(&self) -> Vec<Arc<Session>> {
        self.sessions.read().values().cloned().collect()
    }

    /// The hibernated sessions (embedded store) that `keep` keeps: only
    /// those are copied (a listing's page of 10^5).
    pub fn dormant(&self, keep: impl Fn(&Dormant) -> bool) -> Vec<Dormant> {
        self.dormant.read().values().filter(|d| keep(d)).cloned().collect()
    }

    /// Takes `id` out of the registry; the caller ends it.
    pub fn remove(&self, id: &str) -> Option<Arc<Session>> {
        let removed = self.sessions.write().remove(id);
        self.persisted_use.lock().remove(id);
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

/// A stored session whose rebuilding failed with `e`, shown failed (and
/// logged).
fn unrecoverable(id: &str, record: Option<SessionRecord>, e: &ServiceError) -> Session {
    tracing::error!(session = %id, error = %e, "cannot recover the session; it is marked failed");
    failed_session(id.to_string(), record, format!("cannot be recovered: {e}"))
}

/// A stored session whose data cannot be read, shown failed (and logged).
fn unreadable(bad: Unreadable) -> Session {
    tracing::error!(session = %bad.id, error = %bad.why, "cannot read the stored session; it is marked failed");
    let why = format!("its stored data cannot be read: {}", bad.why);
    failed_session(bad.id, bad.record, why)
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
        let s = Arc::new(self.recover_one(stored, self.clock.now_ms())?);
        self.sessions.write().insert(s.id.clone(), s.clone());
        Ok(s)
    }
}
