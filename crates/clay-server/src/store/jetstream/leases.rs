//! Who steps a session when several replicas share one JetStream store: a
//! lease per session in a key-value bucket, renewed while it is held. (The
//! service's side of a takeover is `crate::replicas`.)
//!
//! - **The lease.** Key `<session id>` of the bucket `clay-leases`, whose
//!   entries age out after the lease's time to live (the bucket's `max_age`,
//!   enforced by the NATS server, so no two replicas' clocks are compared).
//!   Its value names the holder (the address clients should retry at) and
//!   the holding process (a random instance id), as JSON (`golden/`
//!   pins it). Taking a lease is a create (only if absent or expired), or
//!   an update with the last revision (a compare-and-set) where it names
//!   this address under another instance: a replica restarted on its
//!   address takes its former process's sessions at once, since that
//!   process is gone (this one holds the address); renewing it is an update with the
//!   last revision; releasing it deletes it, with the revision too.
//! - **Held, locally.** A replica counts a lease as held only while its last
//!   renewal began less than three quarters of the time to live ago (on the
//!   monotonic clock, which also runs while the process is stopped): past
//!   that, another replica may have taken it, and the local copy of the
//!   session is not to be served.
//! - **The last word.** A lease can be lost while a replica does not know it
//!   (paused, partitioned): every append names the subject's sequence it
//!   expects (see `jetstream`), and a replica that takes a session over
//!   writes to the subject first, so a former holder's next append is
//!   refused by JetStream itself. A refused append drops the session here.

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use async_nats::jetstream::kv;
use parking_lot::Mutex;
use serde::{Deserialize, Serialize};

use crate::store::StoreError;

/// The bucket of leases.
pub const LEASE_BUCKET: &str = "clay-leases";

/// What a lease says.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq, Eq)]
pub struct LeaseValue {
    /// Where the holder serves (`--advertise-addr`).
    pub holder: String,
    /// The holding process: a restarted replica with the same address is
    /// another holder.
    pub instance: String,
}

struct Held {
    revision: u64,
    /// When the last successful renewal (or the take) began.
    renewed: Instant,
    /// False once the lease is known lost (renewal refused, append fenced,
    /// or the log position is uncertain): the session must be reloaded.
    valid: bool,
}

/// This replica's leases.
pub struct Leases {
    kv: kv::Store,
    me: LeaseValue,
    ttl: Duration,
    held: Mutex<HashMap<String, Held>>,
}

/// Why a session could not be taken: its lease, or (at a takeover) what
/// the store holds of it.
#[derive(Debug, thiserror::Error)]
pub enum TakeError {
    /// No such session is stored.
    #[error("no session `{0}`")]
    NotFound(String),
    /// Another replica holds it (its address).
    #[error("the session is held by the replica at {0}")]
    Held(String),
    /// The lease changed under every try.
    #[error("the lease of `{0}` kept changing")]
    Contended(String),
    /// The lease names a holder this clayd cannot read (it expires).
    #[error("the lease of `{0}` cannot be read")]
    Unreadable(String),
    /// The session's log moved on while it was read for a takeover.
    #[error("the log of `{0}` moved on while it was read")]
    MovedOn(String),
    /// NATS did not answer, or what it holds cannot be read.
    #[error(transparent)]
    Store(#[from] StoreError),
}

impl Leases {
    pub fn new(kv: kv::Store, holder: String, ttl: Duration) -> Leases {
        let instance: String = rand::random::<[u8; 8]>().iter().map(|b| format!("{b:02x}")).collect();
        Leases { kv, me: LeaseValue { holder, instance }, ttl, held: Mutex::default() }
    }

    pub fn holder(&self) -> &str {
        &self.me.holder
    }

    /// This process's instance id (a replica restarted is another one).
    pub fn instance(&self) -> &str {
        &self.me.instance
    }

    pub fn ttl(&self) -> Duration {
        self.ttl
    }

    fn value(&self) -> bytes::Bytes {
        serde_json::to_vec(&self.me).expect("a lease encodes").into()
    }

    /// Whether this replica may serve `id` from its own copy now.
    pub fn holds(&self, id: &str) -> bool {
        self.held.lock().get(id).is_some_and(|h| h.valid && h.renewed.elapsed() < self.ttl * 3 / 4)
    }

    /// Marks `id` as not held (fenced, renewal refused, or the log position
    /// uncertain); the next call reloads it or finds its holder.
    pub fn lose(&self, id: &str) {
        if let Some(h) = self.held.lock().get_mut(id) {
            h.valid = false;
        }
    }

    /// Takes the lease of `id`: if nobody holds it, its lease expired, or
    /// this process already holds it.
    pub async fn take(&self, id: &str) -> Result<(), TakeError> {
        let started = Instant::now();
        for _ in 0..3 {
            match self.kv.create(id, self.value()).await {
                Ok(revision) => {
                    self.held.lock().insert(id.to_string(), Held { revision, renewed: started, valid: true });
                    return Ok(());
                }
                Err(e) if e.kind() == kv::CreateErrorKind::AlreadyExists => {}
                Err(e) => return Err(TakeError::Store(StoreError::nats(e))),
            }
            let entry = self.kv.entry(id).await.map_err(StoreError::nats)?;
            let Some(entry) = entry.filter(|e| e.operation == kv::Operation::Put) else {
                continue; // expired or released in between: create again
            };
            let value: Option<LeaseValue> = serde_json::from_slice(&entry.value).ok();
            match value {
                // This process's, or that of a former process at this
                // address: this one has bound the address, so that one is
                // gone, and waiting out its lease would only send clients
                // here, to retry here. Taken at once; the claim a takeover
                // writes fences whatever it left in the log.
                Some(v) if v == self.me || v.holder == self.me.holder => {
                    match self.kv.update(id, self.value(), entry.revision).await {
                        Ok(revision) => {
                            if v != self.me {
                                tracing::info!(
                                    session = %id,
                                    former = %v.instance,
                                    "taken from a former process at this address"
                                );
                            }
                            self.held.lock().insert(id.to_string(), Held { revision, renewed: started, valid: true });
                            return Ok(());
                        }
                        Err(e) if e.kind() == kv::UpdateErrorKind::WrongLastRevision => continue,
                        Err(e) => return Err(TakeError::Store(StoreError::nats(e))),
                    }
                }
                Some(v) => return Err(TakeError::Held(v.holder)),
                // Naming no one: a client must not be sent to "unknown".
                None => return Err(TakeError::Unreadable(id.to_string())),
            }
        }
        Err(TakeError::Contended(id.to_string()))
    }

    /// Renews every valid lease once, all at the same time; the renewal
    /// loop calls this every quarter of the time to live.
    pub async fn renew_all(self: &Arc<Self>) {
        let due: Vec<(String, u64)> =
            self.held.lock().iter().filter(|(_, h)| h.valid).map(|(id, h)| (id.clone(), h.revision)).collect();
        let mut renewals = tokio::task::JoinSet::new();
        for (id, revision) in due {
            let leases = self.clone();
            renewals.spawn(async move { leases.renew(id, revision).await });
        }
        while renewals.join_next().await.is_some() {}
    }

    async fn renew(&self, id: String, revision: u64) {
        let started = Instant::now();
        let update = |revision| tokio::time::timeout(self.ttl / 2, self.kv.update(&id, self.value(), revision));
        let renewed = match update(revision).await {
            Ok(Ok(revision)) => Some(revision),
            Ok(Err(e)) if e.kind() == kv::UpdateErrorKind::WrongLastRevision => {
                // A renewal that timed out may have landed after all: the
                // lease is still ours if it still names this process.
                let entry = self.kv.entry(&id).await.ok().flatten().filter(|e| e.operation == kv::Operation::Put);
                match entry {
                    Some(e) if serde_json::from_slice::<LeaseValue>(&e.value).ok().as_ref() == Some(&self.me) => {
                        update(e.revision).await.ok().and_then(|r| r.ok())
                    }
                    _ => {
                        tracing::warn!(session = %id, "lease lost to another replica");
                        if let Some(h) = self.held.lock().get_mut(&id).filter(|h| h.revision == revision) {
                            h.valid = false;
                        }
                        return;
                    }
                }
            }
            // NATS unreachable or slow: the lease runs out on its own.
            Ok(Err(e)) => {
                tracing::debug!(session = %id, error = %e, "lease renewal failed");
                None
            }
            Err(_) => {
                tracing::debug!(session = %id, "lease renewal timed out");
                None
            }
        };
        if let Some(new) = renewed
            && let Some(h) = self.held.lock().get_mut(&id).filter(|h| h.revision == revision)
        {
            h.revision = new;
            h.renewed = started;
        }
    }

    /// Gives the lease of `id` up (after its session stopped).
    pub async fn release(&self, id: &str) {
        let held = self.held.lock().remove(id);
        let Some(h) = held.filter(|h| h.valid) else { return };
        if self.kv.delete_expect_revision(id, Some(h.revision)).await.is_ok() {
            return;
        }
        // A renewal that timed out may have landed, moving the revision on:
        // the lease is still this process's if it still names it, and is
        // released at the revision it has (else the next holder would wait
        // it out, being told to retry here).
        let entry = self.kv.entry(id).await.ok().flatten().filter(|e| e.operation == kv::Operation::Put);
        let released = match entry {
            Some(e) if serde_json::from_slice::<LeaseValue>(&e.value).ok().as_ref() == Some(&self.me) => {
                self.kv.delete_expect_revision(id, Some(e.revision)).await.is_ok()
            }
            _ => false,
        };
        if !released {
            tracing::debug!(session = %id, "lease release failed; it expires on its own");
        }
    }

    /// Forgets the lease of `id` without touching the bucket (it is lost).
    pub fn forget(&self, id: &str) {
        self.held.lock().remove(id);
    }

    /// The sessions whose leases this replica holds or held.
    pub fn ids(&self) -> Vec<String> {
        self.held.lock().keys().cloned().collect()
    }

    /// Who holds the lease of `id` now, as its value says (`None`: nobody,
    /// or it expired).
    pub async fn holder_of(&self, id: &str) -> Result<Option<String>, StoreError> {
        let entry = self.kv.entry(id).await.map_err(StoreError::nats)?;
        Ok(entry
            .filter(|e| e.operation == kv::Operation::Put)
            .and_then(|e| serde_json::from_slice::<LeaseValue>(&e.value).ok())
            .map(|v| v.holder))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The lease value as every clayd so far has written it: a newer one
    /// must read it (and what this one writes must read as it).
    #[test]
    fn lease_values_read_as_they_were_written() {
        let golden = include_bytes!("golden/lease-1.json");
        let v: LeaseValue = serde_json::from_slice(golden).unwrap();
        let want = LeaseValue { holder: "10.0.0.7:50051".into(), instance: "b7c1e0d2a9f34c58".into() };
        assert_eq!(v, want);
        assert_eq!(serde_json::to_vec(&want).unwrap(), golden.trim_ascii_end());
    }
}
