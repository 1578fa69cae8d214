//! The `clay.v1.Clay` service: the session registry, limits, authentication
//! and the RPCs. Conversions live in `convert`, the simulation in `session`.
//!
//! Every request costs what it really does: sizes are checked before
//! anything is allocated (uploads by `clay_core::npz`'s limited reader),
//! admission of sessions, cells and viewers is atomic, stroke streams are
//! read ahead into a bounded buffer and applied in batches, frames and
//! exports are encoded off the async runtime and split to fit the message
//! limit.

use std::collections::HashMap;
use std::pin::Pin;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

use clay_core::scenario::{ScenarioConfig, ScenarioKind, setup};
use clay_core::{Dims, Lattice, Scene, npz};
use clay_proto::v1 as pb;
use clay_proto::v1::clay_server::Clay;
use parking_lot::RwLock;
use rand::RngExt;
use tokio::sync::{mpsc, watch};
use tokio_stream::wrappers::ReceiverStream;
use tokio_stream::{Stream, StreamExt};
use tonic::{Request, Response, Status, Streaming};

use crate::admission::Admission;
use crate::auth::{self, Access, Tokens};
use crate::convert;
use crate::error::ServiceError;
use crate::frames::{FrameEncoder, View};
use crate::session::{ActorConfig, Fault, Life, OpRequest, Origin, Session, SessionSpec};
use crate::store::{Cut, SessionRecord, Store};

/// Every limit the server enforces; all configurable (`clayd --help`).
#[derive(Clone, Debug)]
pub struct Limits {
    pub max_sessions: usize,
    pub max_cells_per_session: usize,
    pub max_cells_total: usize,
    pub max_threads_per_session: usize,
    pub max_viewers_per_session: u64,
    pub max_commands_per_batch: usize,
    pub max_path_points: usize,
    /// Steps one run of a session may take before it rests, capped.
    pub max_run_steps: u64,
    /// Operations a session keeps in its in-memory history.
    pub max_history: usize,
    /// Commands a stroke stream reads ahead of the session.
    pub stroke_read_ahead: usize,
}

impl Default for Limits {
    fn default() -> Limits {
        Limits {
            max_sessions: 64,
            max_cells_per_session: 1 << 25,
            max_cells_total: 1 << 27,
            max_threads_per_session: 16,
            max_viewers_per_session: 32,
            max_commands_per_batch: 4096,
            max_path_points: 4096,
            max_run_steps: 100_000,
            max_history: 1 << 16,
            stroke_read_ahead: 1024,
        }
    }
}

/// What the service needs beyond its limits.
#[derive(Clone, Debug)]
pub struct ServiceOptions {
    pub limits: Limits,
    /// Largest message either way: frames and export chunks are cut to fit.
    pub max_message_bytes: usize,
    /// A token that may list every session.
    pub admin_token: Option<String>,
    /// Where sessions are kept (`None`: ephemeral).
    pub store: Option<Arc<dyn Store>>,
    /// A snapshot every this many operations of a session.
    pub snapshot_every: u64,
    /// Honour the `x-clay-fault` test header on CreateSession.
    pub fault_injection: bool,
    /// Sessions shared with other replicas (`--store nats://…`): a call for
    /// a session not held here takes it over or names its holder.
    pub replicas: Option<Arc<crate::ownership::Replicas>>,
}

type Sessions = HashMap<String, Arc<Session>>;

#[derive(Clone)]
pub struct ClayService {
    sessions: Arc<RwLock<Sessions>>,
    admission: Admission,
    options: Arc<ServiceOptions>,
    admin: Option<auth::TokenHash>,
    draining: Arc<AtomicBool>,
    /// Flips to true when the server drains: streams end.
    shutdown: watch::Receiver<bool>,
}

type Rpc<T> = Result<Response<T>, Status>;
type BoxStream<T> = Pin<Box<dyn Stream<Item = Result<T, Status>> + Send + 'static>>;

/// Commands one actor message carries from a stroke stream.
const STROKE_BATCH: usize = 256;

impl ClayService {
    pub fn new(options: ServiceOptions, shutdown: watch::Receiver<bool>) -> ClayService {
        let admission = Admission::new(options.limits.max_sessions, options.limits.max_cells_total);
        ClayService {
            sessions: Arc::default(),
            admission,
            admin: options.admin_token.as_deref().map(auth::hash),
            options: Arc::new(options),
            draining: Arc::default(),
            shutdown,
        }
    }

    fn limits(&self) -> &Limits {
        &self.options.limits
    }

    fn check_threads(&self, asked: u32) -> Result<usize, ServiceError> {
        let threads = asked.max(1) as usize;
        if threads > self.limits().max_threads_per_session {
            return Err(ServiceError::ResourceExhausted(format!(
                "`threads`: {threads} is more than the limit of {} per session",
                self.limits().max_threads_per_session
            )));
        }
        Ok(threads)
    }

    /// Starts a new session from `scene` at `step` (stored first when there
    /// is a store); blocking.
    fn start_session(
        &self,
        scene: Scene,
        step: u64,
        params: clay_core::Params,
        threads: usize,
        fault: Option<Fault>,
        mut reservation: crate::admission::Reservation,
    ) -> Result<(Arc<Session>, auth::PlainTokens), ServiceError> {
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
            created_unix_ms: std::time::SystemTime::now()
                .duration_since(std::time::UNIX_EPOCH)
                .map(|d| d.as_millis() as u64)
                .unwrap_or(0),
            owner_hash,
            viewer_hash,
        };
        let config = self.actor_config(fault);
        let origin = Origin::New { record, step };
        let session = Session::start(SessionSpec { id, tokens, scene, params, threads, config, reservation, origin })?;
        Ok((Arc::new(session), plain))
    }

    /// Puts a started session in the registry; its creation response.
    fn register(&self, (session, plain): (Arc<Session>, auth::PlainTokens)) -> pb::CreateSessionResponse {
        let id = session.id.clone();
        self.sessions.write().insert(id.clone(), session.clone());
        metrics::gauge!("clay_sessions").set(self.sessions.read().len() as f64);
        tracing::info!(session = %id, cells = session.cells, threads = session.threads, rule = %session.params.rule, "session created");
        pb::CreateSessionResponse {
            session_id: id,
            owner_token: plain.owner,
            viewer_token: plain.viewer,
            info: Some(self.info(&session, pb::Role::Owner)),
        }
    }

    fn actor_config(&self, fault: Option<Fault>) -> ActorConfig {
        let limits = self.limits();
        ActorConfig {
            run_cap: limits.max_run_steps,
            max_history: limits.max_history,
            fault,
            store: self.options.store.clone(),
            snapshot_every: self.options.snapshot_every,
        }
    }

    /// Brings back every stored session (its newest snapshot before any
    /// undone operation plus the log after it, SPEC §8 replay; the undo
    /// window from its base). One that cannot be rebuilt is kept as a
    /// failed session — its owner sees why and can delete it — without
    /// stopping the others. Returns how many came back alive.
    pub fn recover(&self) -> Result<usize, ServiceError> {
        let Some(store) = self.options.store.clone() else { return Ok(0) };
        let t0 = std::time::Instant::now();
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
                            (id.clone(), self.failed_session(id, Some(record), format!("cannot be recovered: {e}")))
                        }
                    }
                }
                Err(bad) => {
                    tracing::error!(session = %bad.id, error = %bad.why, "cannot read the stored session; it is marked failed");
                    let why = format!("its stored data cannot be read: {}", bad.why);
                    (bad.id.clone(), self.failed_session(bad.id, bad.record, why))
                }
            };
            self.sessions.write().insert(id, Arc::new(session));
        }
        metrics::gauge!("clay_sessions").set(self.sessions.read().len() as f64);
        tracing::info!(sessions = n, seconds = t0.elapsed().as_secs_f64(), "sessions recovered");
        Ok(n)
    }

    fn failed_session(&self, id: String, record: Option<SessionRecord>, why: String) -> Session {
        let tokens = record
            .as_ref()
            .and_then(|r| Tokens::from_hashes_hex(&r.owner_hash, &r.viewer_hash))
            .unwrap_or_else(|| Tokens::generate().0);
        let params = record
            .as_ref()
            .and_then(|r| record_params(r).ok())
            .unwrap_or_else(|| clay_core::Params::new(clay_core::Rule::Bingham, 1));
        let sides = record.map(|r| r.sides).unwrap_or_default();
        Session::failed(id, tokens, params, sides, why)
    }

    fn recover_one(&self, stored: crate::store::StoredSession) -> Result<Session, ServiceError> {
        let r = &stored.record;
        let params = record_params(r)?;
        let tokens = Tokens::from_hashes_hex(&r.owner_hash, &r.viewer_hash)
            .ok_or_else(|| ServiceError::Internal("the stored token hashes are malformed".into()))?;
        let mut reservation = self.admission.reserve_session()?;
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
        let origin = Origin::Recovered { cut: start.cut, base, log: stored.log, undone_from: stored.undone_from };
        Session::start(SessionSpec {
            id: r.id.clone(),
            tokens,
            scene: start.scene,
            params,
            threads: r.threads,
            config: self.actor_config(None),
            reservation,
            origin,
        })
    }

    /// Refuses new work from now on (health goes NOT_SERVING elsewhere).
    pub fn drain(&self) {
        self.draining.store(true, Ordering::Release);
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

    fn check_open(&self) -> Result<(), ServiceError> {
        if self.draining.load(Ordering::Acquire) { Err(ServiceError::Unavailable) } else { Ok(()) }
    }

    fn session(&self, id: &str) -> Result<Arc<Session>, ServiceError> {
        if id.is_empty() {
            return Err(ServiceError::invalid("session_id", "missing"));
        }
        if let Some(replicas) = &self.options.replicas {
            return replicas.session(self, id);
        }
        self.sessions.read().get(id).cloned().ok_or_else(|| ServiceError::NotFound(id.to_string()))
    }

    fn authorized<T>(&self, req: &Request<T>, id: &str, need: Access) -> Result<Arc<Session>, ServiceError> {
        let s = self.session(id)?;
        s.tokens.check(req.metadata(), need)?;
        Ok(s)
    }

    fn info(&self, s: &Session, role: pb::Role) -> pb::SessionInfo {
        convert::session_info(s, &s.status(), &s.life().borrow(), role)
    }

    /// What the request's credential may do in `s` (the admin token counts
    /// only where no session token does).
    fn role<T>(&self, req: &Request<T>, s: &Session) -> pb::Role {
        self.role_of(&s.tokens, &auth::presented(req.metadata()).unwrap_or_default())
    }

    fn role_of(&self, tokens: &Tokens, presented: &[auth::TokenHash]) -> pb::Role {
        match presented.iter().filter_map(|p| tokens.access(p)).max() {
            Some(Access::Own) => pb::Role::Owner,
            Some(Access::View) => pb::Role::Viewer,
            None if self.is_admin(presented) => pb::Role::Admin,
            None => pb::Role::Unspecified,
        }
    }

    fn is_admin(&self, presented: &[auth::TokenHash]) -> bool {
        self.admin.is_some_and(|a| presented.iter().any(|p| auth::constant_time_eq(p, &a)))
    }

    fn initial_scene(&self, req: &pb::CreateSessionRequest, params: &clay_core::Params) -> Result<Scene, ServiceError> {
        use pb::create_session_request::Initial;
        let initial = req.initial.as_ref().ok_or_else(|| {
            ServiceError::invalid("initial", "missing: give a scenario, an npz state or an empty lattice")
        })?;
        let scene = match initial {
            Initial::Scenario(s) => {
                let kind: ScenarioKind = s.name.parse().map_err(|e| ServiceError::invalid("scenario.name", e))?;
                let mut cfg = ScenarioConfig::new(kind, params.rule);
                cfg.params = *params;
                cfg.size = if s.size == 0 { kind.default_size() } else { s.size as usize };
                let cells = if kind.is_3d() { cfg.size.checked_pow(3) } else { cfg.size.checked_pow(2) };
                self.check_cells(cells.unwrap_or(usize::MAX))?;
                if s.m0 != 0 {
                    cfg.m0 = s.m0;
                }
                setup(&cfg).map_err(|e| ServiceError::invalid("scenario", e))?.scene
            }
            Initial::Npz(bytes) => npz::from_bytes_limited(bytes, self.limits().max_cells_per_session)
                .and_then(|f| f.into_scene())
                .map_err(convert::upload_error)?,
            Initial::Empty(e) => {
                let sides: Vec<usize> = e.sides.iter().map(|&s| s as usize).collect();
                let cells = sides.iter().try_fold(1usize, |a, &s| a.checked_mul(s)).unwrap_or(usize::MAX);
                self.check_cells(cells)?;
                let dims = Dims::from_sides(&sides).map_err(|e| ServiceError::invalid("empty.sides", e))?;
                Scene::new(Lattice::new(dims))
            }
        };
        self.check_cells(scene.lattice().dims().len())?;
        Ok(scene)
    }

    fn check_cells(&self, cells: usize) -> Result<(), ServiceError> {
        let max = self.limits().max_cells_per_session;
        if cells > max {
            return Err(ServiceError::ResourceExhausted(format!(
                "{cells} cells is more than the limit of {max} per session"
            )));
        }
        Ok(())
    }

    fn fault<T>(&self, req: &Request<T>) -> Result<Option<Fault>, ServiceError> {
        let Some(v) = req.metadata().get("x-clay-fault") else { return Ok(None) };
        if !self.options.fault_injection {
            return Err(ServiceError::invalid("x-clay-fault", "fault injection is not enabled on this server"));
        }
        let v = v.to_str().unwrap_or_default();
        match v.split_once('@') {
            None if v == "actor-panic" => Ok(Some(Fault::ActorPanic)),
            Some(("worker-panic", step)) => step
                .parse()
                .map(|s| Some(Fault::WorkerPanic(s)))
                .map_err(|_| ServiceError::invalid("x-clay-fault", format!("`{step}` is not a step"))),
            _ => Err(ServiceError::invalid("x-clay-fault", "expected `actor-panic` or `worker-panic@STEP`")),
        }
    }

    /// The status a stream ends with when its session ends.
    fn ended_status(s: &Session) -> Status {
        s.check_alive().err().unwrap_or_else(|| ServiceError::Internal("the session stopped".into())).into()
    }
}

/// What a takeover (`ownership`) needs of the registry.
impl crate::ownership::Registry for ClayService {
    fn running(&self, id: &str) -> Option<Arc<Session>> {
        self.sessions.read().get(id).cloned()
    }

    fn forget(&self, id: &str) -> Option<Arc<Session>> {
        self.sessions.write().remove(id)
    }

    fn adopt(&self, stored: crate::store::StoredSession) -> Result<Arc<Session>, ServiceError> {
        let s = Arc::new(self.recover_one(stored)?);
        self.sessions.write().insert(s.id.clone(), s.clone());
        Ok(s)
    }
}

/// Reads a stroke stream ahead of the session into a bounded buffer, so
/// HTTP/2 DATA frames never pile up unread in the transport (h2 closes a
/// connection whose unread small frames pass its budget) while the buffer
/// bounds what a fast client can queue.
fn record_params(r: &SessionRecord) -> Result<clay_core::Params, ServiceError> {
    let rule = clay_core::Rule::from_number(r.rule)
        .ok_or_else(|| ServiceError::Internal(format!("stored rule {} is not a rule", r.rule)))?;
    let alpha = clay_core::AlphaQ16::new(r.alpha_q16).map_err(|e| ServiceError::Internal(e.to_string()))?;
    Ok(clay_core::Params::new(rule, r.threshold).with_alpha(alpha).with_seed(r.seed))
}

/// A stream's batch on its way: submitted to the session (its results to
/// come, in order), or the status that ends the stream after the batches
/// before it are acknowledged.
enum InFlight {
    Batch(Arc<Session>, Vec<u64>, crate::session::Submitted),
    End(Status),
}

/// Batches of one stream applied while earlier ones commit, at most.
const STROKE_IN_FLIGHT: usize = 4;

async fn read_ahead(mut inbound: Streaming<pb::ToolCommand>, tx: mpsc::Sender<Result<pb::ToolCommand, Status>>) {
    while let Some(msg) = inbound.next().await {
        let end = msg.is_err();
        let msg = msg.map_err(|s| {
            if s.code() == tonic::Code::OutOfRange {
                ServiceError::ResourceExhausted(s.message().to_string()).into()
            } else {
                s
            }
        });
        if tx.send(msg).await.is_err() || end {
            return;
        }
    }
}

#[tonic::async_trait]
impl Clay for ClayService {
    async fn create_session(&self, request: Request<pb::CreateSessionRequest>) -> Rpc<pb::CreateSessionResponse> {
        self.check_open()?;
        let fault = self.fault(&request)?;
        let req = request.into_inner();
        let params = convert::params(req.params.as_ref())?;
        let threads = self.check_threads(req.threads)?;
        // A slot first, so that parallel creates past the limit cost nothing.
        let reservation = self.admission.reserve_session()?;
        let service = self.clone();
        let created = tokio::task::spawn_blocking(move || {
            let scene = service.initial_scene(&req, &params)?;
            service.start_session(scene, 0, params, threads, fault, reservation)
        })
        .await
        .map_err(|e| ServiceError::Internal(e.to_string()))??;
        Ok(Response::new(self.register(created)))
    }

    async fn list_history(&self, request: Request<pb::ListHistoryRequest>) -> Rpc<pb::ListHistoryResponse> {
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let req = request.into_inner();
        let limit = match req.limit {
            0 => 100,
            l => l.min(1000) as usize,
        };
        let (first_seq, page) = s.history(req.start_seq.max(1), limit + 1).await?;
        let more = page.len() > limit;
        let entries: Vec<pb::HistoryEntry> = page
            .iter()
            .take(limit)
            .map(|e| pb::HistoryEntry {
                seq: e.seq,
                step: e.step,
                command: Some(convert::operation_to_pb(&e.op)),
                undone: e.undone,
            })
            .collect();
        let next_seq = if more { page[limit].seq } else { 0 };
        Ok(Response::new(pb::ListHistoryResponse { entries, next_seq, first_seq }))
    }

    async fn fork_session(&self, request: Request<pb::ForkSessionRequest>) -> Rpc<pb::CreateSessionResponse> {
        self.check_open()?;
        let source = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let req = request.into_inner();
        let threads = if req.threads == 0 { source.threads } else { self.check_threads(req.threads)? };
        let reservation = self.admission.reserve_session()?;
        let (scene, step) = source.fork_state(req.before_seq).await?;
        let params = source.params;
        let service = self.clone();
        let created =
            tokio::task::spawn_blocking(move || service.start_session(scene, step, params, threads, None, reservation))
                .await
                .map_err(|e| ServiceError::Internal(e.to_string()))??;
        tracing::info!(source = %source.id, before_seq = req.before_seq, step, "session forked");
        Ok(Response::new(self.register(created)))
    }

    async fn undo(&self, request: Request<pb::UndoRequest>) -> Rpc<pb::SessionInfo> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        let status = s.undo(request.get_ref().count).await?;
        Ok(Response::new(convert::session_info(&s, &status, &s.life().borrow(), pb::Role::Owner)))
    }

    async fn redo(&self, request: Request<pb::RedoRequest>) -> Rpc<pb::SessionInfo> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        let status = s.redo(request.get_ref().count).await?;
        Ok(Response::new(convert::session_info(&s, &status, &s.life().borrow(), pb::Role::Owner)))
    }

    async fn get_session(&self, request: Request<pb::GetSessionRequest>) -> Rpc<pb::SessionInfo> {
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        s.check_alive()?;
        let role = self.role(&request, &s);
        Ok(Response::new(self.info(&s, role)))
    }

    async fn list_sessions(&self, request: Request<pb::ListSessionsRequest>) -> Rpc<pb::ListSessionsResponse> {
        let presented = auth::presented(request.metadata())?;
        let admin = self.is_admin(&presented);
        let all: Vec<Arc<Session>> = self.sessions.read().values().cloned().collect();
        let mut sessions: Vec<pb::SessionInfo> = all
            .iter()
            .filter(|s| admin || presented.iter().any(|p| s.tokens.access(p).is_some()))
            .map(|s| self.info(s, self.role(&request, s)))
            .collect();
        // On a replica, the sessions the others step are listed too, from
        // the store, so that the list does not depend on where the proxy
        // sent the call.
        if let Some(replicas) = self.options.replicas.as_ref().filter(|_| !presented.is_empty()) {
            let here = all.iter().map(|s| s.id.clone()).collect();
            let store = replicas.store().clone();
            let listed = tokio::task::spawn_blocking(move || store.list(here))
                .await
                .map_err(|e| ServiceError::Internal(e.to_string()))?
                .map_err(ServiceError::from)?;
            for l in &listed {
                let Some(tokens) = Tokens::from_hashes_hex(&l.record.owner_hash, &l.record.viewer_hash) else {
                    continue;
                };
                let role = self.role_of(&tokens, &presented);
                if role == pb::Role::Unspecified {
                    continue;
                }
                let Ok(params) = record_params(&l.record) else { continue };
                sessions.push(convert::stored_session_info(l, &params, self.limits().max_run_steps, role));
            }
        }
        sessions.sort_by(|a, b| a.session_id.cmp(&b.session_id));
        Ok(Response::new(pb::ListSessionsResponse { sessions }))
    }

    async fn delete_session(&self, request: Request<pb::DeleteSessionRequest>) -> Rpc<pb::DeleteSessionResponse> {
        let id = request.get_ref().session_id.clone();
        self.authorized(&request, &id, Access::Own)?;
        let removed = self.sessions.write().remove(&id);
        metrics::gauge!("clay_sessions").set(self.sessions.read().len() as f64);
        if let Some(s) = removed {
            s.end(Life::Deleted);
            // Reply once its threads have ended and its budget is free.
            s.ended().await;
            let s2 = s.clone();
            let _ = tokio::task::spawn_blocking(move || s2.join()).await;
            if let Some(store) = self.options.store.clone() {
                let gone = id.clone();
                tokio::task::spawn_blocking(move || store.delete(&gone))
                    .await
                    .map_err(|e| ServiceError::Internal(e.to_string()))?
                    .map_err(ServiceError::from)?;
            }
        }
        tracing::info!(session = %id, "session deleted");
        Ok(Response::new(pb::DeleteSessionResponse {}))
    }

    type StrokeStream = BoxStream<pb::Ack>;

    async fn stroke(&self, request: Request<Streaming<pb::ToolCommand>>) -> Rpc<Self::StrokeStream> {
        self.check_open()?;
        let metadata = request.metadata().clone();
        let inbound = request.into_inner();
        let read_ahead_len = self.limits().stroke_read_ahead.max(1);
        let (cmd_tx, mut commands) = mpsc::channel(read_ahead_len);
        tokio::spawn(read_ahead(inbound, cmd_tx));
        let (tx, rx) = mpsc::channel::<Result<pb::Ack, Status>>(2 * STROKE_BATCH);
        let service = self.clone();
        let max_path = self.limits().max_path_points;
        // Batches submitted and not yet acknowledged, in order.
        let (in_flight, mut submitted) = mpsc::channel::<InFlight>(STROKE_IN_FLIGHT);
        let acks = tx.clone();
        tokio::spawn(async move {
            while let Some(next) = submitted.recv().await {
                match next {
                    InFlight::Batch(s, ids, sub) => match s.results(sub).await {
                        Ok(results) => {
                            for (id, r) in ids.iter().zip(&results) {
                                if acks.send(Ok(convert::ack(*id, r))).await.is_err() {
                                    return;
                                }
                            }
                        }
                        Err(e) => {
                            let _ = acks.send(Err(e.into())).await;
                            return;
                        }
                    },
                    InFlight::End(status) => {
                        let _ = acks.send(Err(status)).await;
                        return;
                    }
                }
            }
        });
        tokio::spawn(async move {
            let mut session: Option<Arc<Session>> = None;
            let mut batch: Vec<pb::ToolCommand> = Vec::with_capacity(STROKE_BATCH);
            loop {
                // Everything the client has sent so far, up to a batch: acks
                // then leave together, in few DATA frames.
                batch.clear();
                let Some(first) = commands.recv().await else { return };
                let mut failure = None;
                let mut next = Some(first);
                while let Some(msg) = next.take() {
                    match msg {
                        Ok(c) => batch.push(c),
                        Err(e) => {
                            failure = Some(e);
                            break;
                        }
                    }
                    if batch.len() < STROKE_BATCH {
                        next = commands.try_recv().ok();
                    }
                }
                let s = match (&session, batch.first()) {
                    (Some(s), _) => s.clone(),
                    (None, Some(c)) => match service
                        .session(&c.session_id)
                        .and_then(|s| s.tokens.check(&metadata, Access::Own).map(|_| s))
                    {
                        Ok(s) => {
                            session = Some(s.clone());
                            s
                        }
                        Err(e) => {
                            let _ = in_flight.send(InFlight::End(e.into())).await;
                            return;
                        }
                    },
                    (None, None) => {
                        if let Some(e) = failure {
                            let _ = in_flight.send(InFlight::End(e)).await;
                        }
                        return;
                    }
                };
                // Every command of a stream names the same session: the
                // ones before a stranger are applied, then the stream ends.
                let same = batch.iter().position(|c| c.session_id != s.id).unwrap_or(batch.len());
                let ids: Vec<u64> = batch[..same].iter().map(|c| c.command_id).collect();
                let requests: Vec<OpRequest> = batch[..same].iter().map(|c| convert::op_request(c, max_path)).collect();
                if !requests.is_empty() {
                    // Submitted now, acknowledged by the acking task once
                    // committed: the next batch is applied meanwhile.
                    let submitted = match s.submit(requests).await {
                        Ok(sub) => InFlight::Batch(s.clone(), ids, sub),
                        Err(e) => InFlight::End(e.into()),
                    };
                    let ended = matches!(submitted, InFlight::End(_));
                    if in_flight.send(submitted).await.is_err() || ended {
                        return;
                    }
                }
                if same < batch.len() {
                    let e = ServiceError::invalid("session_id", "every command of a stream must name the same session");
                    let _ = in_flight.send(InFlight::End(e.into())).await;
                    return;
                }
                if let Some(e) = failure {
                    let _ = in_flight.send(InFlight::End(e)).await;
                    return;
                }
            }
        });
        Ok(Response::new(Box::pin(ReceiverStream::new(rx))))
    }

    async fn apply_strokes(&self, request: Request<pb::ApplyStrokesRequest>) -> Rpc<pb::ApplyStrokesResponse> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        let req = request.into_inner();
        if req.commands.len() > self.limits().max_commands_per_batch {
            return Err(ServiceError::ResourceExhausted(format!(
                "`commands`: {} is more than the limit of {} per batch",
                req.commands.len(),
                self.limits().max_commands_per_batch
            ))
            .into());
        }
        if let Some(c) = req.commands.iter().find(|c| !c.session_id.is_empty() && c.session_id != req.session_id) {
            return Err(ServiceError::invalid(
                "commands.session_id",
                format!("`{}` differs from the request's session", c.session_id),
            )
            .into());
        }
        let max_path = self.limits().max_path_points;
        let requests = req.commands.iter().map(|c| convert::op_request(c, max_path)).collect();
        let results = s.apply(requests).await?;
        let acks = req.commands.iter().zip(&results).map(|(c, r)| convert::ack(c.command_id, r)).collect();
        Ok(Response::new(pb::ApplyStrokesResponse { acks }))
    }

    type WatchStream = BoxStream<pb::Frame>;

    async fn watch(&self, request: Request<pb::WatchRequest>) -> Rpc<Self::WatchStream> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        s.check_alive()?;
        let req = request.into_inner();
        let fps = if req.max_fps == 0.0 { 30.0 } else { req.max_fps };
        if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
            return Err(ServiceError::invalid("max_fps", format!("{fps} is outside (0, 1000]")).into());
        }
        let view = View::new(
            &s.subscribe().borrow().lattice,
            req.slice.as_ref(),
            req.downsample,
            self.options.max_message_bytes,
        )?;
        let guard = s.add_viewer(self.limits().max_viewers_per_session)?;
        let mut states = s.subscribe();
        let mut life = s.life();
        let mut shutdown = self.shutdown.clone();
        let (tx, rx) = mpsc::channel::<Result<pb::Frame, Status>>(2);
        let interval = Duration::from_secs_f64(1.0 / fps);
        // A new viewer gets the current state, not the last one published
        // for earlier viewers.
        s.request_publication();
        let _ = states.changed().await;
        tokio::spawn(async move {
            let _guard = guard;
            let mut encoder = Some(FrameEncoder::new(view));
            loop {
                // Read your writes: a publication older than the last
                // acknowledgement is refreshed before a frame is cut.
                if states.borrow().version < s.acked() {
                    s.request_publication();
                    tokio::select! {
                        changed = states.changed() => if changed.is_err() { break },
                        _ = life.changed() => break,
                        _ = shutdown.changed() => break,
                    }
                    continue;
                }
                let state = states.borrow_and_update().clone();
                let mut enc = encoder.take().expect("the encoder comes back from each frame");
                // Cutting and diffing a large grid is CPU work: off the runtime.
                // Viewers of the same view share it.
                let session = s.clone();
                let (enc, parts) = match tokio::task::spawn_blocking(move || {
                    let parts = enc.frame_shared(&state, &session.frames_shared);
                    (enc, parts)
                })
                .await
                {
                    Ok(r) => r,
                    Err(_) => break,
                };
                encoder = Some(enc);
                for frame in parts.into_iter().flatten() {
                    metrics::counter!("clay_frames_sent_total").increment(1);
                    metrics::counter!("clay_frames_skipped_total").increment(frame.skipped);
                    // A slow viewer waits here; the session never does.
                    tokio::select! {
                        sent = tx.send(Ok(frame)) => if sent.is_err() { return },
                        _ = life.changed() => break,
                        _ = shutdown.changed() => break,
                    }
                }
                tokio::select! {
                    _ = tokio::time::sleep(interval) => {}
                    _ = life.changed() => break,
                    _ = shutdown.changed() => break,
                }
                tokio::select! {
                    changed = states.changed() => if changed.is_err() { break },
                    _ = life.changed() => break,
                    _ = shutdown.changed() => break,
                    _ = tx.closed() => return,
                }
            }
            // The stream ends with a status that says why.
            let status =
                if *shutdown.borrow() { ServiceError::Unavailable.into() } else { ClayService::ended_status(&s) };
            let _ = tx.send(Err(status)).await;
        });
        Ok(Response::new(Box::pin(ReceiverStream::new(rx))))
    }

    async fn run_until_stable(&self, request: Request<pb::RunUntilStableRequest>) -> Rpc<pb::RunUntilStableResponse> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        let max = match request.get_ref().max_steps {
            0 => self.limits().max_run_steps,
            m => m,
        };
        let r = s.wait_rest(max).await?;
        Ok(Response::new(pb::RunUntilStableResponse {
            steps: r.steps,
            stable: r.state == crate::session::RunState::Stable,
            step: r.step,
            stats: Some(convert::stats(&r.stats)),
        }))
    }

    type ExportStream = BoxStream<pb::ExportChunk>;

    async fn export(&self, request: Request<pb::ExportRequest>) -> Rpc<Self::ExportStream> {
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let req = request.into_inner();
        let format = pb::ExportFormat::try_from(req.format)
            .map_err(|_| ServiceError::invalid("format", format!("{} is not an export format", req.format)))?;
        let (_, scene) = s.scene().await?;
        let threshold = s.params.threshold;
        let bytes = tokio::task::spawn_blocking(move || convert::export(&scene, format, req.level, threshold))
            .await
            .map_err(|e| ServiceError::Internal(e.to_string()))??;
        let total = bytes.len() as u64;
        let chunk = self.options.max_message_bytes.saturating_sub(1024).max(1024);
        let (tx, rx) = mpsc::channel(2);
        tokio::spawn(async move {
            for (i, c) in bytes.chunks(chunk).enumerate() {
                let msg = pb::ExportChunk { data: c.to_vec(), offset: (i * chunk) as u64, total };
                if tx.send(Ok(msg)).await.is_err() {
                    return;
                }
            }
        });
        Ok(Response::new(Box::pin(ReceiverStream::new(rx))))
    }
}
