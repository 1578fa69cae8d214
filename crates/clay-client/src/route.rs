//! Where one caller sends a session's calls, and when it sends one again.
//!
//! A call that fails because the server went away (UNAVAILABLE, a
//! connection reset, a stream cut, a draining server's GOAWAY:
//! [`clay_proto::server_went_away`]; or no answer within the policy's
//! attempt timeout) is sent again until the policy's `retry_for` runs out,
//! to the replica that an answer's `x-clay-holder` names, else to the next
//! address. Only calls that are safe to repeat are ([`Repeat::Safe`]):
//! reads, and commands that carry an idempotency key (the server applies a
//! key once: SPEC's history keeps it across restarts and failovers). Calls
//! that are not (create, fork, undo, redo: [`Repeat::OnlyIfRefused`]) are
//! sent again only where the answer proves they were not applied: a
//! replica that does not hold the session refused them (`x-clay-holder`).
//!
//! A [`Route`] is one caller's place among shared [`Replicas`]: clone it
//! for another caller that should start where this one is.

use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::{Client, ClientError, Replicas};

/// Whether a call may be sent again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Repeat {
    /// A read, or a command with an idempotency key.
    Safe,
    /// Applied twice if sent twice: only after a refusal that names the holder.
    OnlyIfRefused,
}

/// The first wait before a call is sent again, and the longest.
pub const FIRST_BACKOFF: Duration = Duration::from_millis(50);
pub const MAX_BACKOFF: Duration = Duration::from_secs(1);

/// How a route retries.
#[derive(Clone, Debug)]
pub struct RoutePolicy {
    /// How long a call is sent again after failures (0: the first failure is reported).
    pub retry_for: Duration,
    /// The first wait between tries; it doubles up to `max_backoff`.
    pub first_backoff: Duration,
    pub max_backoff: Duration,
    /// A try of [`Route::call`] that has not answered in this long counts as
    /// a server gone (a paused or partitioned replica); `None`: wait.
    pub attempt_timeout: Option<Duration>,
    /// A holder that an answer names and that is not among the addresses
    /// is added to them (a client given one replica finds the others);
    /// otherwise only known addresses are followed.
    pub learn_holders: bool,
}

impl RoutePolicy {
    /// Retries for `retry_for`, back-off from 50 ms doubling to 1 s, no
    /// attempt timeout, holders learnt.
    pub fn new(retry_for: Duration) -> RoutePolicy {
        RoutePolicy {
            retry_for,
            first_backoff: FIRST_BACKOFF,
            max_backoff: MAX_BACKOFF,
            attempt_timeout: None,
            learn_holders: true,
        }
    }
}

/// A call about to be sent again: what, why, from where, to where.
pub struct Retrying<'a> {
    pub what: &'a str,
    pub status: &'a tonic::Status,
    pub from: &'a str,
    pub to: &'a str,
}

type OnRetry = Arc<dyn Fn(&Retrying<'_>) + Send + Sync>;

/// One caller's route among the replicas: the address it calls now and how
/// it retries.
#[derive(Clone)]
pub struct Route {
    replicas: Replicas,
    at: String,
    policy: RoutePolicy,
    on_retry: Option<OnRetry>,
}

/// One call's retries: until when, the next wait, and how many tries found
/// the server gone (or silent) so far.
#[derive(Clone, Debug)]
pub struct Attempts {
    deadline: Instant,
    backoff: Duration,
    unanswered: u64,
}

impl Attempts {
    /// The call made progress (a stream delivered an answer): its deadline
    /// and back-off start over (the count of unanswered tries goes on).
    pub fn progressed(&mut self, route: &Route) {
        let unanswered = self.unanswered;
        *self = route.attempts();
        self.unanswered = unanswered;
    }

    /// Tries that failed because the server went away, did not answer in
    /// time, or refused naming another holder (retried or not).
    pub fn unanswered(&self) -> u64 {
        self.unanswered
    }
}

/// How a try failed.
enum Failure {
    Answered(tonic::Status),
    Silent(Duration),
}

/// How long a refusal over a quota asks to wait (gRPC's standard
/// `grpc-retry-pushback-ms`); a refusal with the hint was not applied, so
/// any call may be sent again after it.
pub fn pushback(status: &tonic::Status) -> Option<Duration> {
    if status.code() != tonic::Code::ResourceExhausted {
        return None;
    }
    let ms: i64 = status.metadata().get("grpc-retry-pushback-ms")?.to_str().ok()?.trim().parse().ok()?;
    // Negative: the server asks not to retry.
    u64::try_from(ms).ok().map(Duration::from_millis)
}

/// The replica a refusal names as the session's holder.
fn holder(status: &tonic::Status) -> Option<&str> {
    let h = status.metadata().get("x-clay-holder")?.to_str().ok()?.trim();
    (!h.is_empty()).then_some(h)
}

impl Route {
    /// A route among `replicas` starting at `at` (which need not be one of
    /// their addresses).
    pub fn new(replicas: Replicas, at: impl Into<String>, policy: RoutePolicy) -> Route {
        Route { replicas, at: at.into(), policy, on_retry: None }
    }

    /// A route starting at the first of `replicas` that answers a
    /// connection now ([`Replicas::first_answering`]).
    pub async fn connect_first(replicas: Replicas, policy: RoutePolicy) -> Result<Route, ClientError> {
        let at = replicas.first_answering().await?;
        Ok(Route::new(replicas, at, policy))
    }

    /// Calls `f` before each call is sent again (e.g. to tell a user).
    pub fn on_retry(mut self, f: impl Fn(&Retrying<'_>) + Send + Sync + 'static) -> Route {
        self.on_retry = Some(Arc::new(f));
        self
    }

    /// The address calls go to now.
    pub fn current(&self) -> &str {
        &self.at
    }

    /// Calls go to `addr` from now on.
    pub fn go_to(&mut self, addr: &str) {
        addr.clone_into(&mut self.at);
    }

    pub fn replicas(&self) -> &Replicas {
        &self.replicas
    }

    pub fn policy(&self) -> &RoutePolicy {
        &self.policy
    }

    /// A client of the current replica.
    pub fn client(&self) -> Result<Client, ClientError> {
        self.replicas.client(&self.at)
    }

    /// A new round of retries for one call, for the policy's `retry_for`.
    pub fn attempts(&self) -> Attempts {
        self.attempts_for(self.policy.retry_for)
    }

    /// A new round of retries for one call, for `retry_for` (0: none).
    pub fn attempts_for(&self, retry_for: Duration) -> Attempts {
        Attempts { deadline: Instant::now() + retry_for, backoff: self.policy.first_backoff, unanswered: 0 }
    }

    /// After `status` from the current replica: `Ok` once the next try is
    /// due (at the holder the answer names, else at the next address, after
    /// a back-off), or the error to report.
    pub async fn retry_after(
        &mut self,
        what: &str,
        status: tonic::Status,
        attempts: &mut Attempts,
        repeat: Repeat,
    ) -> Result<(), ClientError> {
        self.after(what, Failure::Answered(status), attempts, repeat).await
    }

    async fn after(
        &mut self,
        what: &str,
        failure: Failure,
        attempts: &mut Attempts,
        repeat: Repeat,
    ) -> Result<(), ClientError> {
        let (status, silent) = match failure {
            Failure::Answered(s) => (s, false),
            Failure::Silent(t) => (tonic::Status::deadline_exceeded(format!("no answer in {t:?}")), true),
        };
        let named = holder(&status);
        let gone = silent || clay_proto::server_went_away(&status);
        let refused_elsewhere = status.code() == tonic::Code::Unavailable && named.is_some();
        if gone {
            attempts.unanswered += 1;
        }
        let wait = pushback(&status);
        let may = wait.is_some()
            || match repeat {
                Repeat::Safe => gone,
                Repeat::OnlyIfRefused => refused_elsewhere,
            };
        // The next call goes elsewhere after these, whether this one is
        // sent again or not.
        let from = self.at.clone();
        if gone || refused_elsewhere {
            self.at = self.replicas.next_after(&from, named, self.policy.learn_holders);
        }
        // A wait the server asks for that would end past the deadline is
        // not begun: the refusal is reported at once.
        let due = Instant::now() + wait.unwrap_or_default();
        if !may || due >= attempts.deadline {
            return Err(ClientError::Call { what: what.to_owned(), addr: from, status: Box::new(status) });
        }
        tracing::info!(what, %from, to = %self.at, code = ?status.code(), message = status.message(), "retrying");
        if let Some(f) = &self.on_retry {
            f(&Retrying { what, status: &status, from: &from, to: &self.at });
        }
        match wait {
            // The server's hint, as asked: not doubled, not cut.
            Some(wait) => tokio::time::sleep(wait).await,
            None => {
                tokio::time::sleep(attempts.backoff).await;
                attempts.backoff = (attempts.backoff * 2).min(self.policy.max_backoff);
            }
        }
        Ok(())
    }

    /// Runs `call` until it succeeds, retrying as [`Route::retry_after`] says.
    pub async fn call<T, F, Fut>(&mut self, what: &str, repeat: Repeat, call: F) -> Result<T, ClientError>
    where
        F: FnMut(Client) -> Fut,
        Fut: std::future::Future<Output = Result<T, tonic::Status>>,
    {
        let mut attempts = self.attempts();
        self.call_with(&mut attempts, what, repeat, call).await
    }

    /// [`Route::call`] with the caller's own round of retries (to read its
    /// count, or to give it another deadline).
    pub async fn call_with<T, F, Fut>(
        &mut self,
        attempts: &mut Attempts,
        what: &str,
        repeat: Repeat,
        mut call: F,
    ) -> Result<T, ClientError>
    where
        F: FnMut(Client) -> Fut,
        Fut: std::future::Future<Output = Result<T, tonic::Status>>,
    {
        loop {
            let fut = call(self.client()?);
            let failure = match self.policy.attempt_timeout {
                None => match fut.await {
                    Ok(v) => return Ok(v),
                    Err(s) => Failure::Answered(s),
                },
                Some(t) => match tokio::time::timeout(t, fut).await {
                    Ok(Ok(v)) => return Ok(v),
                    Ok(Err(s)) => Failure::Answered(s),
                    Err(_) => Failure::Silent(t),
                },
            };
            self.after(what, failure, attempts, repeat).await?;
        }
    }
}

/// A copy of `req` to send again: its message and metadata (the token).
pub fn clone_request<T: Clone>(req: &tonic::Request<T>) -> tonic::Request<T> {
    let mut copy = tonic::Request::new(req.get_ref().clone());
    *copy.metadata_mut() = req.metadata().clone();
    copy
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status_with_holder(code: tonic::Code, h: &str) -> tonic::Status {
        let mut s = tonic::Status::new(code, "held elsewhere");
        s.metadata_mut().insert("x-clay-holder", h.parse().unwrap());
        s
    }

    fn route(addrs: &[&str]) -> Route {
        Route::new(Replicas::new(addrs.iter().copied()).unwrap(), addrs[0], RoutePolicy::new(Duration::from_secs(5)))
    }

    #[tokio::test]
    async fn a_refusal_naming_the_holder_goes_there_and_others_go_round() {
        let mut r = route(&["http://a:1", "http://b:2"]);
        let mut att = r.attempts();
        // The holder is named without a scheme; it is new to the list.
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "c:3"), &mut att, Repeat::OnlyIfRefused)
            .await
            .unwrap();
        assert_eq!(r.current(), "http://c:3");
        // Named again: the same entry, not a second one.
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "c:3"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.replicas().addrs().len(), 3);
        // A server gone: the next address, round the list.
        r.retry_after("x", tonic::Status::unavailable("down"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.current(), "http://a:1");
    }

    #[tokio::test]
    async fn a_pushback_is_waited_for_then_any_call_is_sent_again_where_it_was() {
        let mut r = route(&["http://a:1", "http://b:2"]);
        let mut att = r.attempts();
        let mut refused = tonic::Status::resource_exhausted("over the quota");
        refused.metadata_mut().insert("grpc-retry-pushback-ms", "120".parse().unwrap());
        assert_eq!(pushback(&refused), Some(Duration::from_millis(120)));
        let t0 = Instant::now();
        r.retry_after("create", refused.clone(), &mut att, Repeat::OnlyIfRefused).await.unwrap();
        assert!(t0.elapsed() >= Duration::from_millis(120), "{:?}", t0.elapsed());
        assert_eq!(r.current(), "http://a:1", "a quota is the same everywhere: no other replica is tried");
        // Without the hint (or with a negative one), not sent again.
        let mut never = tonic::Status::resource_exhausted("over");
        never.metadata_mut().insert("grpc-retry-pushback-ms", "-1".parse().unwrap());
        assert!(r.retry_after("create", never, &mut att, Repeat::Safe).await.is_err());
        // A wait past the deadline is not begun.
        let mut short = r.attempts_for(Duration::from_millis(50));
        let t0 = Instant::now();
        assert!(r.retry_after("create", refused, &mut short, Repeat::Safe).await.is_err());
        assert!(t0.elapsed() < Duration::from_millis(100));
    }

    #[tokio::test]
    async fn with_tls_addresses_without_a_scheme_are_https_and_holders_match_by_host() {
        let replicas = Replicas::new(["https://a:1", "b:2"]).unwrap().with_tls(Some(crate::ClientTls::default()));
        let mut r = Route::new(replicas.clone(), "https://a:1", RoutePolicy::new(Duration::from_secs(5)));
        let mut att = r.attempts();
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "a:1"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.current(), "https://a:1", "the holder is the known replica, whatever its scheme");
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "c:3"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.current(), "https://c:3");
        assert!(replicas.client("b:2").is_ok());
        let plain = Replicas::new(["http://a:1"]).unwrap().with_tls(Some(crate::ClientTls::default()));
        let e = plain.client("http://a:1").err().unwrap().to_string();
        assert!(e.contains("use https://"), "{e}");
    }

    #[tokio::test]
    async fn only_known_holders_are_followed_unless_learnt() {
        let replicas = Replicas::new(["127.0.0.1:1", "127.0.0.1:2", "127.0.0.1:3"]).unwrap();
        let policy = RoutePolicy { learn_holders: false, ..RoutePolicy::new(Duration::from_secs(5)) };
        let mut r = Route::new(replicas.clone(), "127.0.0.1:1", policy);
        let mut att = r.attempts();
        // Known (the same replica, with or without a scheme): followed.
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "127.0.0.1:3"), &mut att, Repeat::Safe)
            .await
            .unwrap();
        assert_eq!(r.current(), "127.0.0.1:3");
        // Unknown: the next address instead, and the list stays as it was.
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "10.0.0.9:7"), &mut att, Repeat::Safe)
            .await
            .unwrap();
        assert_eq!(r.current(), "127.0.0.1:1");
        assert_eq!(replicas.addrs().len(), 3);
        // An address no longer in the list (a replica replaced): the first.
        replicas.set(vec!["127.0.0.1:4".into(), "127.0.0.1:5".into()]);
        r.retry_after("x", tonic::Status::unavailable("down"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.current(), "127.0.0.1:4");
        assert_eq!(att.unanswered(), 3);
    }

    #[tokio::test]
    async fn only_safe_calls_are_repeated_after_an_unclear_failure() {
        let mut r = route(&["http://a:1"]);
        let mut att = r.attempts();
        // Not repeatable: a cut connection may have applied it.
        let e = r.retry_after("undo", tonic::Status::unavailable("down"), &mut att, Repeat::OnlyIfRefused).await;
        assert!(e.unwrap_err().to_string().contains("undo at http://a:1"));
        // Bad input is never retried.
        let e = r.retry_after("press", tonic::Status::invalid_argument("no"), &mut att, Repeat::Safe).await;
        assert!(e.is_err());
        // Past the deadline nothing is.
        let mut done = r.attempts_for(Duration::ZERO);
        let e = r.retry_after("press", tonic::Status::unavailable("down"), &mut done, Repeat::Safe).await;
        assert!(e.is_err());
    }

    #[tokio::test]
    async fn a_goaway_from_a_draining_server_is_retried_and_a_servers_internal_is_not() {
        let mut r = route(&["http://a:1"]);
        let mut att = r.attempts();
        // What tonic made of a GOAWAY in one run of the rolling-restart test.
        let transport = tonic::transport::Endpoint::from_static("http://127.0.0.1:1").connect().await.unwrap_err();
        let mut goaway = tonic::Status::internal("h2 protocol error: http2 error");
        goaway.set_source(Arc::new(transport));
        r.retry_after("press", goaway, &mut att, Repeat::Safe).await.unwrap();
        let e = r.retry_after("press", tonic::Status::internal("the session failed"), &mut att, Repeat::Safe).await;
        assert!(e.is_err());
    }

    #[tokio::test]
    async fn a_silent_replica_counts_as_gone_and_the_call_moves_on() {
        // A listener that accepts and never answers: a paused replica.
        let silent = tokio::net::TcpListener::bind("127.0.0.1:0").await.unwrap();
        let addr = silent.local_addr().unwrap().to_string();
        let replicas = Replicas::new([addr.clone()]).unwrap();
        let policy = RoutePolicy {
            attempt_timeout: Some(Duration::from_millis(200)),
            ..RoutePolicy::new(Duration::from_millis(500))
        };
        let mut r = Route::new(replicas, addr, policy);
        let mut att = r.attempts();
        let req = crate::command::authed(crate::pb::GetSessionRequest { session_id: "s".into() }, "t").unwrap();
        let e = r
            .call_with(&mut att, "info", Repeat::Safe, |mut c| {
                let req = clone_request(&req);
                async move { c.get_session(req).await }
            })
            .await
            .unwrap_err();
        assert_eq!(e.status().unwrap().code(), tonic::Code::DeadlineExceeded, "{e:?}");
        assert!(att.unanswered() >= 2, "tried again within retry_for: {}", att.unanswered());
    }
}
