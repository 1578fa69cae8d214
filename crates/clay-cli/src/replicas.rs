//! Where `clay remote` sends a session's calls, and when it sends one again.
//!
//! A call that fails because the server went away (UNAVAILABLE, a
//! connection reset, a stream cut: a restart, a failover, a drain) is sent
//! again until `--retry-for` runs out, to the replica that an answer's
//! `x-clay-holder` names, else to the next address given. Only calls that
//! are safe to repeat are: reads, and commands that carry an idempotency
//! key (the server applies a key once: SPEC's history keeps it across
//! restarts and failovers). Calls that are not (create, fork, undo, redo)
//! are sent again only where the answer proves they were not applied: a
//! replica that does not hold the session refused them (`x-clay-holder`).
//!
//! The first connection is not retried: an address that never answered is
//! most likely a wrong one, and says so at once.

use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use clay_proto::v1::clay_client::ClayClient;
use tonic::transport::{Channel, Endpoint};

/// Whether a call may be sent again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Repeat {
    /// A read, or a command with an idempotency key.
    Safe,
    /// Applied twice if sent twice: only after a refusal that names the holder.
    OnlyIfRefused,
}

/// The first wait before a call is sent again, and the longest.
const FIRST_BACKOFF: Duration = Duration::from_millis(50);
const MAX_BACKOFF: Duration = Duration::from_secs(1);

/// The replicas a client may call, the one it calls now, and how long a
/// failed call is retried.
pub struct Replicas {
    /// Addresses with their scheme, as given (and holders learnt since).
    addrs: Vec<String>,
    at: usize,
    channels: Vec<Option<Channel>>,
    retry_for: Duration,
}

/// The replica a refusal names as the session's holder.
fn holder(status: &tonic::Status) -> Option<String> {
    let h = status.metadata().get("x-clay-holder")?.to_str().ok()?.trim();
    (!h.is_empty()).then(|| if h.contains("://") { h.to_string() } else { format!("http://{h}") })
}

impl Replicas {
    /// Connects to the first of `addrs` (comma-separated in `--addr`) that
    /// answers.
    pub async fn connect(addrs: &str, retry_for: Duration) -> Result<Replicas> {
        let addrs: Vec<String> = addrs.split(',').map(str::trim).filter(|a| !a.is_empty()).map(String::from).collect();
        anyhow::ensure!(!addrs.is_empty(), "invalid parameter `addr`: no address given");
        let mut r = Replicas { channels: vec![None; addrs.len()], addrs, at: 0, retry_for };
        let mut last = None;
        for i in 0..r.addrs.len() {
            match r.endpoint(i)?.connect().await {
                Ok(ch) => {
                    r.channels[i] = Some(ch);
                    r.at = i;
                    return Ok(r);
                }
                Err(e) => last = Some(e),
            }
        }
        let e = last.expect("at least one address was tried");
        Err(anyhow::Error::new(e).context(format!("connecting to {}", r.addrs.join(", "))))
    }

    fn endpoint(&self, i: usize) -> Result<Endpoint> {
        let addr = &self.addrs[i];
        Ok(Endpoint::from_shared(addr.clone())
            .with_context(|| format!("invalid parameter `addr`: {addr}"))?
            .connect_timeout(Duration::from_secs(2)))
    }

    /// The address calls go to now.
    pub fn current(&self) -> &str {
        &self.addrs[self.at]
    }

    /// A client of the current replica (its channel reconnects by itself).
    pub fn client(&mut self) -> Result<ClayClient<Channel>> {
        let ch = match &self.channels[self.at] {
            Some(ch) => ch.clone(),
            None => {
                let ch = self.endpoint(self.at)?.connect_lazy();
                self.channels[self.at] = Some(ch.clone());
                ch
            }
        };
        Ok(ClayClient::new(ch).max_decoding_message_size(crate::remote::MAX_MESSAGE_BYTES))
    }

    /// A new round of retries for one call.
    pub fn attempts(&self) -> Attempts {
        Attempts { deadline: Instant::now() + self.retry_for, backoff: FIRST_BACKOFF }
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
    ) -> Result<()> {
        let named = holder(&status);
        let may = match repeat {
            Repeat::Safe => clay_proto::server_went_away(&status),
            Repeat::OnlyIfRefused => status.code() == tonic::Code::Unavailable && named.is_some(),
        };
        if !may || Instant::now() >= attempts.deadline {
            return Err(anyhow::Error::new(status).context(format!("{what} at {}", self.current())));
        }
        let from = self.current().to_string();
        match named {
            Some(h) => {
                self.at = match self.addrs.iter().position(|a| *a == h) {
                    Some(i) => i,
                    None => {
                        self.addrs.push(h);
                        self.channels.push(None);
                        self.addrs.len() - 1
                    }
                };
            }
            None => self.at = (self.at + 1) % self.addrs.len(),
        }
        eprintln!("{what}: {} at {from} ({:?}); trying {}", status.message(), status.code(), self.current());
        tokio::time::sleep(attempts.backoff).await;
        attempts.backoff = (attempts.backoff * 2).min(MAX_BACKOFF);
        Ok(())
    }

    /// Runs `call` until it succeeds, retrying as [`Replicas::retry_after`] says.
    pub async fn call<T, F, Fut>(&mut self, what: &str, repeat: Repeat, mut call: F) -> Result<T>
    where
        F: FnMut(ClayClient<Channel>) -> Fut,
        Fut: std::future::Future<Output = Result<T, tonic::Status>>,
    {
        let mut attempts = self.attempts();
        loop {
            match call(self.client()?).await {
                Ok(v) => return Ok(v),
                Err(status) => self.retry_after(what, status, &mut attempts, repeat).await?,
            }
        }
    }
}

/// One call's retries: until when, and the next wait.
pub struct Attempts {
    deadline: Instant,
    backoff: Duration,
}

impl Attempts {
    /// The call made progress (a stream delivered an answer): its retries
    /// start over.
    pub fn progressed(&mut self, replicas: &Replicas) {
        *self = replicas.attempts();
    }
}

/// A key prefix for this run's commands: `--key` if given, else one made
/// from the clock and the process id (unique among this client's runs).
pub fn key_prefix(given: Option<&str>) -> String {
    if let Some(k) = given {
        return k.to_string();
    }
    let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos() as u64);
    let mixed = clay_core::rule::splitmix64(nanos ^ (u64::from(std::process::id()) << 32));
    format!("clay-{mixed:016x}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn status_with_holder(code: tonic::Code, h: &str) -> tonic::Status {
        let mut s = tonic::Status::new(code, "held elsewhere");
        s.metadata_mut().insert("x-clay-holder", h.parse().unwrap());
        s
    }

    fn replicas(addrs: &[&str]) -> Replicas {
        Replicas {
            addrs: addrs.iter().map(|a| a.to_string()).collect(),
            at: 0,
            channels: vec![None; addrs.len()],
            retry_for: Duration::from_secs(5),
        }
    }

    #[tokio::test]
    async fn a_refusal_naming_the_holder_goes_there_and_others_go_round() {
        let mut r = replicas(&["http://a:1", "http://b:2"]);
        let mut att = r.attempts();
        // The holder is named without a scheme; it is new to the list.
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "c:3"), &mut att, Repeat::OnlyIfRefused)
            .await
            .unwrap();
        assert_eq!(r.current(), "http://c:3");
        // Named again: the same entry, not a second one.
        r.retry_after("x", status_with_holder(tonic::Code::Unavailable, "c:3"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.addrs.len(), 3);
        // A server gone: the next address, round the list.
        r.retry_after("x", tonic::Status::unavailable("down"), &mut att, Repeat::Safe).await.unwrap();
        assert_eq!(r.current(), "http://a:1");
    }

    #[tokio::test]
    async fn only_safe_calls_are_repeated_after_an_unclear_failure() {
        let mut r = replicas(&["http://a:1"]);
        let mut att = r.attempts();
        // Not repeatable: a cut connection may have applied it.
        let e = r.retry_after("undo", tonic::Status::unavailable("down"), &mut att, Repeat::OnlyIfRefused).await;
        assert!(e.unwrap_err().to_string().contains("undo at http://a:1"));
        // Bad input is never retried.
        let e = r.retry_after("press", tonic::Status::invalid_argument("no"), &mut att, Repeat::Safe).await;
        assert!(e.is_err());
        // Past the deadline nothing is.
        let mut done = Attempts { deadline: Instant::now(), backoff: FIRST_BACKOFF };
        let e = r.retry_after("press", tonic::Status::unavailable("down"), &mut done, Repeat::Safe).await;
        assert!(e.is_err());
    }

    #[tokio::test]
    async fn a_goaway_from_a_draining_server_is_retried_and_a_servers_internal_is_not() {
        let mut r = replicas(&["http://a:1"]);
        let mut att = r.attempts();
        // What tonic made of a GOAWAY in one run of the rolling-restart test.
        let transport = Endpoint::from_static("http://127.0.0.1:1").connect().await.unwrap_err();
        let mut goaway = tonic::Status::internal("h2 protocol error: http2 error");
        goaway.set_source(std::sync::Arc::new(transport));
        r.retry_after("press", goaway, &mut att, Repeat::Safe).await.unwrap();
        let e = r.retry_after("press", tonic::Status::internal("the session failed"), &mut att, Repeat::Safe).await;
        assert!(e.is_err());
    }

    #[test]
    fn keys_are_the_given_prefix_or_unique() {
        assert_eq!(key_prefix(Some("job-7")), "job-7");
        let (a, b) = (key_prefix(None), key_prefix(None));
        assert!(a.starts_with("clay-") && a.len() == 21, "{a}");
        assert_ne!(a, b);
    }
}
