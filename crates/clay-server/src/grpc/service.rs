//! The `clay.v1.Clay` service: each RPC authenticated, converted
//! (`convert`), answered by the session the registry finds, and converted
//! back. Sessions themselves are `crate::registry`'s and `crate::session`'s.
//!
//! Every request costs what it really does: sizes are checked before
//! anything is allocated (uploads by `clay_core::npz`'s limited reader),
//! admission of sessions, cells and viewers is atomic, stroke streams are
//! read ahead into a bounded buffer and applied in batches, frames and
//! exports are encoded off the async runtime and split to fit the message
//! limit.

use std::pin::Pin;
use std::sync::Arc;
use std::time::Duration;

use clay_core::scenario::{ScenarioConfig, ScenarioKind, setup};
use clay_core::{Dims, Lattice, Scene, npz};
use clay_proto::v1 as pb;
use clay_proto::v1::clay_server::Clay;
use tokio::sync::{mpsc, watch};
use tokio_stream::wrappers::ReceiverStream;
use tokio_stream::{Stream, StreamExt};
use tonic::metadata::MetadataMap;
use tonic::{Request, Response, Status, Streaming};

use super::convert;
use super::credentials;
use super::frames::{FrameEncoder, SharedFrames, View};
use crate::auth::{self, Access, Tokens};
use crate::config::Limits;
use crate::create_keys::CreateKeys;
use crate::error::ServiceError;
use crate::quota::{Creator, Rates};
use crate::registry::Registry;
use crate::session::{Fault, Life, OpRequest, Session};
use crate::store::jetstream::MAX_LISTED;

/// The service: the registry, and what the handlers need beside it.
#[derive(Clone)]
pub struct ClayService {
    registry: Arc<Registry>,
    admin: Option<auth::TokenHash>,
    /// `--create-tokens`: creating and forking need one of these keys.
    create_keys: Option<Arc<CreateKeys>>,
    /// Each creator's create and command rates.
    rates: Arc<Rates>,
    /// Flips to true when the server drains: streams end.
    shutdown: watch::Receiver<bool>,
}

type Rpc<T> = Result<Response<T>, Status>;
type BoxStream<T> = Pin<Box<dyn Stream<Item = Result<T, Status>> + Send + 'static>>;

/// Commands one actor message carries from a stroke stream.
const STROKE_BATCH: usize = 256;

impl ClayService {
    pub fn new(
        registry: Arc<Registry>,
        create_keys: Option<Arc<CreateKeys>>,
        shutdown: watch::Receiver<bool>,
    ) -> ClayService {
        let admin = registry.config().admin_token.as_deref().map(auth::hash);
        let rates = Arc::new(Rates::new(&registry.config().security.quotas));
        ClayService { registry, admin, create_keys, rates, shutdown }
    }

    /// The rates' state, for the server's housekeeping.
    pub fn rates(&self) -> &Arc<Rates> {
        &self.rates
    }

    /// Who a create (or fork) is charged to: the create key it presents
    /// (required with `--create-tokens`), else its client certificate's
    /// subject, else its peer's address. Then the creator's create rate.
    fn creator<T>(&self, req: &Request<T>, call: &str) -> Result<Creator, ServiceError> {
        let creator: Creator = if let Some(keys) = &self.create_keys {
            let presented = credentials::presented(req.metadata()).map_err(|_| {
                ServiceError::Unauthenticated(format!(
                    "{call} needs a create key: `authorization: Bearer <key>` (this clayd has --create-tokens)"
                ))
            })?;
            let name = keys.find(&presented).ok_or_else(|| {
                ServiceError::Unauthenticated(format!(
                    "{call}: no create key presented is valid here (revoked, or never issued)"
                ))
            })?;
            format!("key:{name}").into()
        } else if let Some(subject) = req.peer_certs().and_then(|c| c.first().and_then(crate::tls::subject)) {
            format!("cert:{subject}").into()
        } else {
            match req.remote_addr() {
                Some(a) => format!("addr:{}", a.ip()).into(),
                None => crate::quota::UNKNOWN_CREATOR.into(),
            }
        };
        self.rates.create(&creator)?;
        Ok(creator)
    }

    fn limits(&self) -> &Limits {
        &self.registry.config().limits
    }

    fn max_run_steps(&self) -> u64 {
        self.registry.config().session.max_run_steps
    }

    fn max_message_bytes(&self) -> usize {
        self.registry.config().transport.max_message_bytes
    }

    fn check_open(&self) -> Result<(), ServiceError> {
        self.registry.check_open()
    }

    /// The session `id`, if the metadata's credential gives `need` in it
    /// (checked before a hibernated session is woken for it).
    fn session(&self, id: &str, metadata: &MetadataMap, need: Access) -> Result<Arc<Session>, ServiceError> {
        self.registry.get(id, |tokens| credentials::check(tokens, metadata, need).map(|_| ()))
    }

    fn authorized<T>(&self, req: &Request<T>, id: &str, need: Access) -> Result<Arc<Session>, ServiceError> {
        self.session(id, req.metadata(), need)
    }

    /// A created session's response: its tokens, once.
    fn created(&self, (session, plain): (Arc<Session>, auth::PlainTokens)) -> pb::CreateSessionResponse {
        pb::CreateSessionResponse {
            session_id: session.id.clone(),
            owner_token: plain.owner,
            viewer_token: plain.viewer,
            info: Some(self.info(&session, pb::Role::Owner)),
        }
    }

    fn info(&self, s: &Session, role: pb::Role) -> pb::SessionInfo {
        convert::session_info(s, &s.status(), &s.life().borrow(), role)
    }

    /// What the request's credential may do in `s` (the admin token counts
    /// only where no session token does).
    fn role<T>(&self, req: &Request<T>, s: &Session) -> pb::Role {
        self.role_of(&s.tokens, &credentials::presented(req.metadata()).unwrap_or_default())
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
        self.registry.check_cells(cells)
    }

    fn fault<T>(&self, req: &Request<T>) -> Result<Option<Fault>, ServiceError> {
        let Some(v) = req.metadata().get("x-clay-fault") else { return Ok(None) };
        if !self.registry.config().fault_injection {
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

/// ListSessions' page when the request gives no size, and its largest (no
/// more than a store page, `MAX_LISTED`).
const DEFAULT_PAGE: usize = 1000;
const MAX_PAGE: usize = MAX_LISTED;

/// A session as ListSessions finds it.
enum Listing {
    Resident(Arc<Session>),
    Dormant(crate::registry::Dormant),
    /// On a replica: stored, stepped elsewhere or nowhere.
    Stored(crate::data::Listed, Tokens),
}

/// Resolves, with the status a stream ends with, once the stream must end:
/// its session (if it has one yet) ended, or the server drains.
async fn stream_over(s: Option<&Session>, shutdown: &mut watch::Receiver<bool>) -> Status {
    let ended = async {
        match s {
            Some(s) => {
                let mut life = s.life();
                let _ = life.wait_for(|l| *l != Life::Alive).await;
                ClayService::ended_status(s)
            }
            None => std::future::pending().await,
        }
    };
    let draining = async {
        if shutdown.wait_for(|stop| *stop).await.is_err() {
            // No drain can come any more (the server is gone with its sender).
            std::future::pending::<()>().await;
        }
    };
    tokio::select! {
        status = ended => status,
        () = draining => ServiceError::Unavailable.into(),
    }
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

/// Reads a stroke stream ahead of the session into a bounded buffer, so
/// HTTP/2 DATA frames never pile up unread in the transport (h2 closes a
/// connection whose unread small frames pass its budget) while the buffer
/// bounds what a fast client can queue.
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
        let creator = self.creator(&request, "CreateSession")?;
        let fault = self.fault(&request)?;
        let req = request.into_inner();
        let params = convert::params(req.params.as_ref())?;
        let threads = self.registry.check_threads(req.threads)?;
        // A slot first, so that parallel creates past the limit cost nothing.
        let reservation = self.registry.reserve(&creator)?;
        let service = self.clone();
        let created = tokio::task::spawn_blocking(move || {
            let scene = service.initial_scene(&req, &params)?;
            service.registry.create(scene, 0, params, threads, fault, reservation)
        })
        .await
        .map_err(|e| ServiceError::Internal(e.to_string()))??;
        Ok(Response::new(self.created(created)))
    }

    async fn list_history(&self, request: Request<pb::ListHistoryRequest>) -> Rpc<pb::ListHistoryResponse> {
        let s = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let req = request.into_inner();
        let limit = match req.limit {
            0 => 100,
            l => l.min(1000) as usize,
        };
        if req.idempotency_key.len() > convert::MAX_IDEMPOTENCY_KEY {
            return Err(ServiceError::invalid(
                "idempotency_key",
                format!("{} bytes, more than {}", req.idempotency_key.len(), convert::MAX_IDEMPOTENCY_KEY),
            )
            .into());
        }
        let key = Some(req.idempotency_key).filter(|k| !k.is_empty());
        let (first_seq, page) = s.history(req.start_seq.max(1), limit + 1, key).await?;
        let more = page.len() > limit;
        let entries: Vec<pb::HistoryEntry> = page.iter().take(limit).map(convert::history_entry).collect();
        let next_seq = if more { page[limit].seq } else { 0 };
        Ok(Response::new(pb::ListHistoryResponse { entries, next_seq, first_seq }))
    }

    async fn fork_session(&self, request: Request<pb::ForkSessionRequest>) -> Rpc<pb::CreateSessionResponse> {
        self.check_open()?;
        let source = self.authorized(&request, &request.get_ref().session_id, Access::View)?;
        let creator = self.creator(&request, "ForkSession")?;
        let req = request.into_inner();
        let threads = if req.threads == 0 { source.threads } else { self.registry.check_threads(req.threads)? };
        let reservation = self.registry.reserve(&creator)?;
        let (scene, step) = source.fork_state(req.before_seq).await?;
        let params = source.params;
        let service = self.clone();
        let created = tokio::task::spawn_blocking(move || {
            service.registry.create(scene, step, params, threads, None, reservation)
        })
        .await
        .map_err(|e| ServiceError::Internal(e.to_string()))??;
        tracing::info!(source = %source.id, before_seq = req.before_seq, step, "session forked");
        Ok(Response::new(self.created(created)))
    }

    async fn undo(&self, request: Request<pb::UndoRequest>) -> Rpc<pb::SessionInfo> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        self.rates.commands(&s.creator, 1).map_err(ServiceError::from)?;
        let status = s.undo(request.get_ref().count).await?;
        Ok(Response::new(convert::session_info(&s, &status, &s.life().borrow(), pb::Role::Owner)))
    }

    async fn redo(&self, request: Request<pb::RedoRequest>) -> Rpc<pb::SessionInfo> {
        self.check_open()?;
        let s = self.authorized(&request, &request.get_ref().session_id, Access::Own)?;
        self.rates.commands(&s.creator, 1).map_err(ServiceError::from)?;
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
        let presented = credentials::presented(request.metadata())?;
        let admin = self.is_admin(&presented);
        let pb::ListSessionsRequest { page_size, page_token } = request.get_ref().clone();
        let page = match page_size {
            0 => DEFAULT_PAGE,
            n => (n as usize).min(MAX_PAGE),
        };
        let after = |id: &str| page_token.is_empty() || id > page_token.as_str();
        let visible = |tokens: &Tokens| admin || presented.iter().any(|p| tokens.access(p).is_some());
        let run_cap = self.max_run_steps();
        // Ids first, cheaply; infos only for the page.
        let mut listed: Vec<(String, Listing)> = Vec::new();
        let resident = self.registry.all();
        for s in resident.iter().filter(|s| after(&s.id) && visible(&s.tokens)) {
            listed.push((s.id.clone(), Listing::Resident(s.clone())));
        }
        for d in self.registry.dormant(|d| after(&d.id) && visible(&d.tokens)) {
            listed.push((d.id.clone(), Listing::Dormant(d)));
        }
        // On a replica, the sessions the others step (or none does) are
        // listed too, from the store, so that the list does not depend on
        // where the proxy sent the call.
        // A store page that is full may have more after its last id, which
        // is then where this page ends (stored sessions after it were not
        // read): the next page goes on from there.
        let mut stored_end = None;
        if let Some(replicas) = self.registry.replicas().filter(|_| !presented.is_empty()) {
            let here = resident.iter().map(|s| s.id.clone()).collect();
            let store = replicas.store().clone();
            let from = (!page_token.is_empty()).then(|| page_token.clone());
            let stored = tokio::task::spawn_blocking(move || store.list(here, from, MAX_LISTED))
                .await
                .map_err(|e| ServiceError::Internal(e.to_string()))?
                .map_err(ServiceError::from)?;
            if stored.len() >= MAX_LISTED {
                stored_end = stored.last().map(|l| l.record.id.clone());
            }
            for l in stored.into_iter().filter(|l| after(&l.record.id)) {
                let Some(tokens) = Tokens::from_hashes_hex(&l.record.owner_hash, &l.record.viewer_hash) else {
                    continue;
                };
                if visible(&tokens) {
                    listed.push((l.record.id.clone(), Listing::Stored(l, tokens)));
                }
            }
        }
        listed.sort_by(|a, b| a.0.cmp(&b.0));
        if let Some(end) = &stored_end {
            listed.retain(|(id, _)| id <= end);
        }
        let more = listed.len() > page;
        listed.truncate(page);
        let next_page_token = match (more, stored_end) {
            (true, _) => listed.last().map(|(id, _)| id.clone()).unwrap_or_default(),
            (false, Some(end)) => end,
            (false, None) => String::new(),
        };
        let sessions = listed
            .into_iter()
            .filter_map(|(_, l)| match l {
                Listing::Resident(s) => Some(self.info(&s, self.role_of(&s.tokens, &presented))),
                Listing::Dormant(d) => {
                    Some(convert::dormant_session_info(&d, run_cap, self.role_of(&d.tokens, &presented)))
                }
                Listing::Stored(l, tokens) => {
                    let params = l.record.params().ok()?;
                    Some(convert::stored_session_info(&l, &params, run_cap, self.role_of(&tokens, &presented)))
                }
            })
            .collect();
        Ok(Response::new(pb::ListSessionsResponse { sessions, next_page_token }))
    }

    async fn delete_session(&self, request: Request<pb::DeleteSessionRequest>) -> Rpc<pb::DeleteSessionResponse> {
        let id = request.get_ref().session_id.clone();
        self.authorized(&request, &id, Access::Own)?;
        let removed = self.registry.remove(&id);
        if let Some(s) = removed {
            s.end(Life::Deleted);
            // Reply once its threads have ended and its budget is free.
            s.ended().await;
            let s2 = s.clone();
            let _ = tokio::task::spawn_blocking(move || s2.join()).await;
            let (registry, gone) = (self.registry.clone(), id.clone());
            tokio::task::spawn_blocking(move || registry.delete_stored(&gone))
                .await
                .map_err(|e| ServiceError::Internal(e.to_string()))??;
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
        let mut shutdown = self.shutdown.clone();
        tokio::spawn(async move {
            let mut session: Option<Arc<Session>> = None;
            let mut batch: Vec<pb::ToolCommand> = Vec::with_capacity(STROKE_BATCH);
            loop {
                // Everything the client has sent so far, up to a batch: acks
                // then leave together, in few DATA frames. A stream waiting
                // for its client's next command ends, saying why, when its
                // session ends (deleted, its lease lost) or the server
                // drains, after the acks of what it took before.
                batch.clear();
                let next = tokio::select! {
                    biased;
                    over = stream_over(session.as_deref(), &mut shutdown) => Err(over),
                    c = commands.recv() => Ok(c),
                };
                let first = match next {
                    Ok(Some(c)) => c,
                    Ok(None) => return,
                    Err(over) => {
                        let _ = in_flight.send(InFlight::End(over)).await;
                        return;
                    }
                };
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
                    (None, Some(c)) => match service.session(&c.session_id, &metadata, Access::Own) {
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
                    // Over its creator's command rate, a stream is paced,
                    // not refused: its acknowledgements come slower.
                    // A drain or the session's end cuts a wait short; a
                    // batch within the rate goes on at once, as without one.
                    tokio::select! {
                        biased;
                        () = service.rates.pace_commands(&s.creator, requests.len()) => {}
                        over = stream_over(Some(&s), &mut shutdown) => {
                            let _ = in_flight.send(InFlight::End(over)).await;
                            return;
                        }
                    }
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
        self.rates.commands(&s.creator, req.commands.len()).map_err(ServiceError::from)?;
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
        let view =
            View::new(&s.subscribe().borrow().lattice, req.slice.as_ref(), req.downsample, self.max_message_bytes())?;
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
                    let parts = enc.frame_shared(&state, &session.attachment::<SharedFrames>());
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
            0 => self.max_run_steps(),
            m => m,
        };
        let r = s.wait_rest(max).await?;
        Ok(Response::new(pb::RunUntilStableResponse {
            steps: r.steps,
            stable: r.state == crate::data::RunState::Stable,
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
        let chunk = export_chunk_bytes(self.max_message_bytes());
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

/// Data bytes an export chunk carries so that it is at most `max_message`
/// encoded: its offset and total at their widest, the data field's key and
/// length counted.
fn export_chunk_bytes(max_message: usize) -> usize {
    let envelope =
        clay_proto::size::encoded_len(&pb::ExportChunk { data: Vec::new(), offset: u64::MAX, total: u64::MAX });
    let room = max_message.saturating_sub(envelope);
    // The data field takes 1 + varint(n) + n bytes: the largest n that fits
    // (a varint is at most 10 bytes, so this runs at most 11 times).
    let mut n = room.saturating_sub(1);
    while n > 0 && clay_proto::size::bytes_field_len(n) > room {
        n -= 1;
    }
    n.max(1)
}

#[cfg(test)]
mod export_chunk_tests {
    use super::*;

    #[test]
    fn an_export_chunk_fills_the_limit_and_no_more() {
        for max in [crate::config::MIN_MESSAGE_BYTES, 1 << 20, 64 << 20, 64 << 20 | 127] {
            let n = export_chunk_bytes(max);
            let len = |n: usize| {
                clay_proto::size::encoded_len(&pb::ExportChunk { data: vec![0; n], offset: u64::MAX, total: u64::MAX })
            };
            assert!(len(n) <= max, "{n} bytes at {max}");
            assert!(len(n + 1) > max, "{n} bytes at {max}: one more fits");
        }
    }
}
