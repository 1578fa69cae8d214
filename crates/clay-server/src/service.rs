//! The `clay.v1.Clay` service: the session registry, limits, authentication
//! and the RPCs. Conversions live in `convert`, the simulation in `session`.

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

use crate::auth::Access;
use crate::error::ServiceError;
use crate::frames::{FrameEncoder, View};
use crate::session::{Session, viewer_guard};

/// Every limit the server enforces; all configurable.
#[derive(Clone, Debug)]
pub struct Limits {
    pub max_sessions: usize,
    pub max_cells_per_session: usize,
    pub max_cells_total: usize,
    pub max_threads_per_session: usize,
    pub max_viewers_per_session: u64,
    pub max_commands_per_batch: usize,
    pub max_path_points: usize,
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
        }
    }
}

type Sessions = HashMap<String, Arc<Session>>;

#[derive(Clone)]
pub struct ClayService {
    sessions: Arc<RwLock<Sessions>>,
    limits: Limits,
    draining: Arc<AtomicBool>,
    /// Flips to true when the server drains: streams end.
    shutdown: watch::Receiver<bool>,
}

type Rpc<T> = Result<Response<T>, Status>;
type BoxStream<T> = Pin<Box<dyn Stream<Item = Result<T, Status>> + Send + 'static>>;

const EXPORT_CHUNK: usize = 1 << 20;

impl ClayService {
    pub fn new(limits: Limits, shutdown: watch::Receiver<bool>) -> ClayService {
        ClayService { sessions: Arc::default(), limits, draining: Arc::default(), shutdown }
    }

    /// Refuses new work from now on (health goes NOT_SERVING elsewhere).
    pub fn drain(&self) {
        self.draining.store(true, Ordering::Release);
    }

    /// Stops every session's actor (after the server stopped serving).
    pub fn stop_all(&self) {
        let all: Vec<Arc<Session>> = self.sessions.write().drain().map(|(_, s)| s).collect();
        for s in all {
            if let Ok(s) = Arc::try_unwrap(s) {
                s.stop();
            }
        }
    }

    fn check_open(&self) -> Result<(), ServiceError> {
        if self.draining.load(Ordering::Acquire) { Err(ServiceError::Unavailable) } else { Ok(()) }
    }

    fn session(&self, id: &str) -> Result<Arc<Session>, ServiceError> {
        if id.is_empty() {
            return Err(ServiceError::invalid("session_id", "missing"));
        }
        self.sessions.read().get(id).cloned().ok_or_else(|| ServiceError::NotFound(id.to_string()))
    }

    fn authorized<T>(&self, req: &Request<T>, id: &str, need: Access) -> Result<Arc<Session>, ServiceError> {
        let s = self.session(id)?;
        s.tokens.check(req.metadata(), need)?;
        Ok(s)
    }

    async fn info(&self, s: &Session) -> Result<pb::SessionInfo, ServiceError> {
        let i = s.info().await?;
        Ok(pb::SessionInfo {
            session_id: s.id.clone(),
            sides: s.sides.clone(),
            params: Some(crate::convert::params_to_pb(&s.params)),
            threads: s.threads as u32,
            step: i.step,
            stable: i.stable,
            total_mass: i.total_mass,
            tools: i.tools,
            viewers: s.viewers.load(Ordering::Acquire) as u32,
            history_len: i.history_len,
        })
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
                let side_cells = if kind.is_3d() { cfg.size.saturating_pow(3) } else { cfg.size.saturating_pow(2) };
                self.check_cells(side_cells)?;
                cfg.m0 = if s.m0 == 0 { 50 } else { s.m0 };
                setup(&cfg).map_err(|e| ServiceError::invalid("scenario", e))?.scene
            }
            Initial::Npz(bytes) => Scene::new(
                npz::from_bytes_limited(bytes, self.limits.max_cells_per_session)
                    .map_err(|e| ServiceError::invalid("npz", e))?
                    .lattice,
            ),
            Initial::Empty(e) => {
                let sides: Vec<usize> = e.sides.iter().map(|&s| s as usize).collect();
                let dims = Dims::from_sides(&sides).map_err(|e| ServiceError::invalid("empty.sides", e))?;
                self.check_cells(dims.len())?;
                Scene::new(Lattice::new(dims))
            }
        };
        self.check_cells(scene.lattice().dims().len())?;
        Ok(scene)
    }

    fn check_cells(&self, cells: usize) -> Result<(), ServiceError> {
        if cells > self.limits.max_cells_per_session {
            return Err(ServiceError::ResourceExhausted(format!(
                "{cells} cells is more than the limit of {} per session",
                self.limits.max_cells_per_session
            )));
        }
        Ok(())
    }
}

#[tonic::async_trait]
impl Clay for ClayService {
    async fn create_session(&self, request: Request<pb::CreateSessionRequest>) -> Rpc<pb::CreateSessionResponse> {
        self.check_open()?;
        let req = request.into_inner();
        let params = crate::convert::params(req.params.as_ref())?;
        let threads = req.threads.max(1) as usize;
        if threads > self.limits.max_threads_per_session {
            return Err(ServiceError::ResourceExhausted(format!(
                "`threads`: {threads} is more than the limit of {} per session",
                self.limits.max_threads_per_session
            ))
            .into());
        }
        let scene = self.initial_scene(&req, &params)?;
        let cells = scene.lattice().dims().len();
        {
            let sessions = self.sessions.read();
            if sessions.len() >= self.limits.max_sessions {
                return Err(ServiceError::ResourceExhausted(format!(
                    "the server holds its limit of {} sessions",
                    self.limits.max_sessions
                ))
                .into());
            }
            let total: usize = sessions.values().map(|s| s.cells).sum();
            if total + cells > self.limits.max_cells_total {
                return Err(ServiceError::ResourceExhausted(format!(
                    "{cells} more cells would pass the server's limit of {} cells in all sessions",
                    self.limits.max_cells_total
                ))
                .into());
            }
        }
        let id: String = rand::rng().random::<[u8; 8]>().iter().map(|b| format!("{b:02x}")).collect();
        let session = Arc::new(Session::start(id.clone(), scene, params, threads, self.limits.max_path_points)?);
        let (owner, viewer) = (session.tokens.owner().to_string(), session.tokens.viewer().to_string());
        self.sessions.write().insert(id.clone(), session.clone());
        metrics::gauge!("clay_sessions").set(self.sessions.read().len() as f64);
        tracing::info!(session = %id, cells, threads, rule = %params.rule, "session created");
        let info = self.info(&session).await?;
        Ok(Response::new(pb::CreateSessionResponse {
            session_id: id,
            owner_token: owner,
            viewer_token: viewer,
            info: Some(info),
        }))
    }

    async fn get_session(&self, request: Request<pb::GetSessionRequest>) -> Rpc<pb::SessionInfo> {
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        Ok(Response::new(self.info(&s).await?))
    }

    async fn list_sessions(&self, _request: Request<pb::ListSessionsRequest>) -> Rpc<pb::ListSessionsResponse> {
        let all: Vec<Arc<Session>> = self.sessions.read().values().cloned().collect();
        let mut sessions = Vec::with_capacity(all.len());
        for s in all {
            if let Ok(i) = self.info(&s).await {
                sessions.push(i);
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
            // Others may still hold the Arc for a moment (a running RPC);
            // the actor ends when the last handle drops its queue.
            tokio::task::spawn_blocking(move || {
                if let Ok(s) = Arc::try_unwrap(s) {
                    s.stop();
                }
            });
        }
        tracing::info!(session = %id, "session deleted");
        Ok(Response::new(pb::DeleteSessionResponse {}))
    }

    type StrokeStream = BoxStream<pb::Ack>;

    async fn stroke(&self, request: Request<Streaming<pb::ToolCommand>>) -> Rpc<Self::StrokeStream> {
        self.check_open()?;
        let metadata = request.metadata().clone();
        let mut inbound = request.into_inner();
        let (tx, rx) = mpsc::channel::<Result<pb::Ack, Status>>(16);
        let service = self.clone();
        tokio::spawn(async move {
            let mut session: Option<Arc<Session>> = None;
            while let Some(msg) = inbound.next().await {
                // A client that goes away mid-stream ends the loop; its
                // applied commands stay applied, nothing else is held.
                let Ok(cmd) = msg else { break };
                let s = match &session {
                    Some(s) if s.id == cmd.session_id => s.clone(),
                    Some(_) => {
                        let _ = tx
                            .send(Err(ServiceError::invalid(
                                "session_id",
                                "every command of a stream must name the same session",
                            )
                            .into()))
                            .await;
                        break;
                    }
                    None => {
                        let s = match service
                            .session(&cmd.session_id)
                            .and_then(|s| s.tokens.check(&metadata, Access::Own).map(|_| s))
                        {
                            Ok(s) => s,
                            Err(e) => {
                                let _ = tx.send(Err(e.into())).await;
                                break;
                            }
                        };
                        session = Some(s.clone());
                        s
                    }
                };
                match s.apply(vec![cmd]).await {
                    Ok(acks) => {
                        for ack in acks {
                            if tx.send(Ok(ack)).await.is_err() {
                                return;
                            }
                        }
                    }
                    Err(e) => {
                        let _ = tx.send(Err(e.into())).await;
                        break;
                    }
                }
            }
        });
        Ok(Response::new(Box::pin(ReceiverStream::new(rx))))
    }

    async fn apply_strokes(&self, request: Request<pb::ApplyStrokesRequest>) -> Rpc<pb::ApplyStrokesResponse> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        let req = request.into_inner();
        if req.commands.len() > self.limits.max_commands_per_batch {
            return Err(ServiceError::ResourceExhausted(format!(
                "`commands`: {} is more than the limit of {} per batch",
                req.commands.len(),
                self.limits.max_commands_per_batch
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
        Ok(Response::new(pb::ApplyStrokesResponse { acks: s.apply(req.commands).await? }))
    }

    type WatchStream = BoxStream<pb::Frame>;

    async fn watch(&self, request: Request<pb::WatchRequest>) -> Rpc<Self::WatchStream> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let req = request.into_inner();
        if s.viewers.load(Ordering::Acquire) >= self.limits.max_viewers_per_session {
            return Err(ServiceError::ResourceExhausted(format!(
                "the session has its limit of {} viewers",
                self.limits.max_viewers_per_session
            ))
            .into());
        }
        let fps = if req.max_fps == 0.0 { 30.0 } else { req.max_fps };
        if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
            return Err(ServiceError::invalid("max_fps", format!("{fps} is outside (0, 1000]")).into());
        }
        let view = View::new(&s.latest().lattice, req.slice.as_ref(), req.downsample)?;
        let guard = viewer_guard(&s.viewers);
        let mut states = s.subscribe();
        let mut shutdown = self.shutdown.clone();
        drop(s);
        let (tx, rx) = mpsc::channel::<Result<pb::Frame, Status>>(1);
        let interval = Duration::from_secs_f64(1.0 / fps);
        tokio::spawn(async move {
            let _guard = guard;
            let mut encoder = FrameEncoder::new(view);
            loop {
                let state = states.borrow_and_update().clone();
                if let Some(frame) = encoder.frame(&state) {
                    metrics::counter!("clay_frames_sent_total").increment(1);
                    metrics::counter!("clay_frames_skipped_total").increment(frame.skipped);
                    // A slow viewer waits here; the session never does.
                    tokio::select! {
                        sent = tx.send(Ok(frame)) => if sent.is_err() { return },
                        _ = shutdown.changed() => return,
                    }
                }
                tokio::select! {
                    _ = tokio::time::sleep(interval) => {}
                    _ = shutdown.changed() => return,
                }
                tokio::select! {
                    changed = states.changed() => if changed.is_err() { return },
                    _ = shutdown.changed() => return,
                    _ = tx.closed() => return,
                }
            }
        });
        Ok(Response::new(Box::pin(ReceiverStream::new(rx))))
    }

    async fn run_until_stable(&self, request: Request<pb::RunUntilStableRequest>) -> Rpc<pb::RunUntilStableResponse> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        let max = match request.get_ref().max_steps {
            0 => 100_000,
            m => m,
        };
        let (run, step, stats) = s.run_until_stable(max).await?;
        Ok(Response::new(pb::RunUntilStableResponse { steps: run.steps, stable: run.stable, step, stats: Some(stats) }))
    }

    type ExportStream = BoxStream<pb::ExportChunk>;

    async fn export(&self, request: Request<pb::ExportRequest>) -> Rpc<Self::ExportStream> {
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let state = s.latest();
        let bytes = tokio::task::spawn_blocking(move || npz::to_bytes(&state.lattice))
            .await
            .map_err(|e| ServiceError::Internal(e.to_string()))?
            .map_err(|e| ServiceError::Internal(e.to_string()))?;
        let total = bytes.len() as u64;
        let chunks: Vec<Result<pb::ExportChunk, Status>> = bytes
            .chunks(EXPORT_CHUNK)
            .enumerate()
            .map(|(i, c)| Ok(pb::ExportChunk { data: c.to_vec(), offset: (i * EXPORT_CHUNK) as u64, total }))
            .collect();
        Ok(Response::new(Box::pin(tokio_stream::iter(chunks))))
    }
}
