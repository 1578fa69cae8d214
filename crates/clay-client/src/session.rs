//! One session's calls against a [`Route`], retried as it says: its info,
//! waiting until it rests, a run of commands on a `Stroke` stream that goes
//! on after a cut, a watch that subscribes again, a whole export.
//!
//! A [`Session`] is the id and the token; every call presents the token.

use std::time::{Duration, Instant};

use tokio_stream::StreamExt;

use crate::command::authed;
use crate::frames::{Assembler, FrameHead, Grid};
use crate::route::clone_request;
use crate::{ClientError, Repeat, Route, pb};

/// A session's id and the token presented with its calls.
#[derive(Clone, Debug)]
pub struct Session {
    pub id: String,
    pub token: String,
}

/// How long [`Session::wait_for_rest`] waits.
pub const REST_WAIT: Duration = Duration::from_secs(600);

impl Session {
    pub fn new(id: impl Into<String>, token: impl Into<String>) -> Session {
        Session { id: id.into(), token: token.into() }
    }

    /// `msg` with this session's token.
    pub fn request<T>(&self, msg: T) -> Result<tonic::Request<T>, ClientError> {
        authed(msg, &self.token)
    }

    /// The session's state.
    pub async fn info(&self, route: &mut Route) -> Result<pb::SessionInfo, ClientError> {
        let req = self.request(pb::GetSessionRequest { session_id: self.id.clone() })?;
        Ok(route
            .call("info", Repeat::Safe, |mut c| {
                let req = clone_request(&req);
                async move { c.get_session(req).await }
            })
            .await?
            .into_inner())
    }

    /// Polls the session until it is at rest (stable or capped), without
    /// asking it to run further (`RunUntilStable` would go on past a cap).
    pub async fn wait_for_rest(&self, route: &mut Route) -> Result<(), ClientError> {
        let deadline = Instant::now() + REST_WAIT;
        loop {
            let state = pb::SessionState::try_from(self.info(route).await?.state).unwrap_or_default();
            match state {
                pb::SessionState::Running => {}
                pb::SessionState::Failed => return Err(ClientError::SessionFailed { session: self.id.clone() }),
                _ => return Ok(()),
            }
            if Instant::now() >= deadline {
                return Err(ClientError::StillRunning { session: self.id.clone(), minutes: REST_WAIT.as_secs() / 60 });
            }
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }

    /// Sends commands `0..count` (`command(k)`, each with its idempotency
    /// key and `settle_max_steps` = `settle`) on a `Stroke` stream and
    /// hands each ack to `on_ack` as it comes. After a cut, the commands
    /// not yet acknowledged go again on a new stream: those that had landed
    /// come back as duplicates, with their steps. With `settle`, the first
    /// command of each stream waits for the session to rest (each later one
    /// lands after its predecessor's settle run): a session restarted or
    /// moved runs again after its last stored operation, and a command must
    /// land where it would have, at the resting step (SPEC §8), so that a
    /// cut press ends on the bits of one that nothing cut.
    pub async fn send_commands(
        &self,
        route: &mut Route,
        count: u64,
        settle: u64,
        command: impl Fn(u64) -> pb::ToolCommand,
        mut on_ack: impl FnMut(&pb::Ack),
    ) -> Result<(), ClientError> {
        let mut next = 0;
        let mut attempts = route.attempts();
        while next < count {
            if settle > 0 {
                self.wait_for_rest(route).await?;
            }
            let cmds: Vec<_> = (next..count).map(&command).collect();
            let mut c = route.client()?;
            let request = self.request(tokio_stream::iter(cmds))?;
            let sent_from = next;
            let outcome: Result<(), tonic::Status> = async {
                let mut acks = c.stroke(request).await?.into_inner();
                while let Some(ack) = acks.next().await {
                    let a = ack?;
                    on_ack(&a);
                    next = a.command_id + 1;
                }
                Ok(())
            }
            .await;
            match outcome {
                Ok(()) if next >= count => {}
                Ok(()) => return Err(ClientError::StreamEnded { session: self.id.clone(), acked: next, count }),
                Err(status) => {
                    if next > sent_from {
                        attempts.progressed(route);
                    }
                    route.retry_after("sending commands", status, &mut attempts, Repeat::Safe).await?;
                }
            }
        }
        Ok(())
    }

    /// Takes back the last `count` operations (owner token); the session's
    /// state after. Sent again only after an answer proving it was not applied.
    pub async fn undo(&self, route: &mut Route, count: u64) -> Result<pb::SessionInfo, ClientError> {
        let req = self.request(pb::UndoRequest { session_id: self.id.clone(), count })?;
        let info = route
            .call("undo", Repeat::OnlyIfRefused, |mut c| {
                let req = clone_request(&req);
                async move { c.undo(req).await }
            })
            .await?;
        Ok(info.into_inner())
    }

    /// Applies again the first `count` undone operations (owner token); the
    /// session's state after. Sent again as `undo` is.
    pub async fn redo(&self, route: &mut Route, count: u64) -> Result<pb::SessionInfo, ClientError> {
        let req = self.request(pb::RedoRequest { session_id: self.id.clone(), count })?;
        let info = route
            .call("redo", Repeat::OnlyIfRefused, |mut c| {
                let req = clone_request(&req);
                async move { c.redo(req).await }
            })
            .await?;
        Ok(info.into_inner())
    }

    /// The session's operations from seq `start` (1: the first), oldest
    /// first, at most `limit` of them, read a page (at most 1000) at a
    /// time; with `key`, only the one sent with that idempotency key.
    pub async fn history(
        &self,
        route: &mut Route,
        start: u64,
        limit: u64,
        key: Option<&str>,
    ) -> Result<Vec<pb::HistoryEntry>, ClientError> {
        let (mut next, mut left, mut all) = (start.max(1), limit, Vec::new());
        while next != 0 && left > 0 {
            let req = self.request(pb::ListHistoryRequest {
                session_id: self.id.clone(),
                start_seq: next,
                limit: left.min(1000) as u32,
                idempotency_key: key.unwrap_or_default().to_owned(),
            })?;
            let page = route
                .call("history", Repeat::Safe, |mut c| {
                    let req = clone_request(&req);
                    async move { c.list_history(req).await }
                })
                .await?
                .into_inner();
            // An empty page ends it whatever `next_seq` says: the loop is
            // bounded by what the server sends.
            if page.entries.is_empty() {
                break;
            }
            left = left.saturating_sub(page.entries.len() as u64);
            all.extend(page.entries);
            next = page.next_seq;
        }
        Ok(all)
    }

    /// The session exported (`.npz` by default), asked for whole again
    /// after a cut: chunks are not resumable.
    pub async fn export(&self, route: &mut Route, req: pb::ExportRequest) -> Result<Vec<u8>, ClientError> {
        let req = self.request(pb::ExportRequest { session_id: self.id.clone(), ..req })?;
        route
            .call("export", Repeat::Safe, |mut c| {
                let req = clone_request(&req);
                async move { crate::export::read_chunks(c.export(req).await?.into_inner()).await }
            })
            .await
    }

    /// A watch of the session at `max_fps` frames a second at most.
    pub fn watch(&self, max_fps: f64) -> Watch {
        Watch {
            session: self.clone(),
            req: pb::WatchRequest { session_id: self.id.clone(), max_fps, slice: None, downsample: 0 },
            stream: None,
            assembler: Assembler::new(),
            attempts: None,
        }
    }
}

/// A session's frames, whole, across cuts: a stream cut (the server gone)
/// is subscribed to again as the route says, and the new stream's keyframe
/// is the next frame.
pub struct Watch {
    session: Session,
    req: pb::WatchRequest,
    stream: Option<tonic::Streaming<pb::Frame>>,
    assembler: Assembler,
    /// Retries since the last whole frame.
    attempts: Option<crate::Attempts>,
}

impl Watch {
    /// The same watch of one plane or the whole volume of a 3D session
    /// (`slice`; None: the server's default plane), keeping every
    /// `downsample`-th cell (0 or 1: all).
    pub fn with_view(self, slice: Option<pb::SliceSpec>, downsample: u32) -> Watch {
        Watch { req: pb::WatchRequest { slice, downsample, ..self.req }, ..self }
    }

    /// The next whole frame (its grid is [`Watch::grid`]), or `None` once
    /// the server ends the stream (the session deleted, the server closing).
    pub async fn next(&mut self, route: &mut Route) -> Result<Option<FrameHead>, ClientError> {
        loop {
            let failure = match &mut self.stream {
                None => match route.client()?.watch(self.session.request(self.req.clone())?).await {
                    Ok(s) => {
                        self.stream = Some(s.into_inner());
                        self.assembler.restart();
                        continue;
                    }
                    Err(status) => status,
                },
                Some(stream) => match stream.next().await {
                    None => return Ok(None),
                    Some(Ok(frame)) => match self.assembler.push(&frame)? {
                        None => continue,
                        Some(head) => {
                            // Progress: the next cut gets a whole round of retries.
                            self.attempts = None;
                            return Ok(Some(head));
                        }
                    },
                    Some(Err(status)) => status,
                },
            };
            self.stream = None;
            let attempts = self.attempts.get_or_insert_with(|| route.attempts());
            route.retry_after("watch", failure, attempts, Repeat::Safe).await?;
        }
    }

    /// The grid as of the last whole frame.
    pub fn grid(&self) -> Option<&Grid> {
        self.assembler.grid()
    }
}
