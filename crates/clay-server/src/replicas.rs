//! Sessions shared between replicas (`--store nats://…`): which replica
//! serves a call. While this replica holds a session's lease it serves its
//! own copy; otherwise it takes the session over from the store (SPEC §8
//! replay) or tells the caller who holds it. Copies whose leases were lost
//! are stopped. The leases themselves are `store::jetstream::leases`.

use std::sync::Arc;
use std::time::Instant;

use crate::data::StoredSession;
use crate::error::ServiceError;
use crate::gates::Gates;
use crate::session::{Life, Session};
use crate::store::jetstream::JetStreamStore;

/// The sessions running here, as a takeover needs them (the registry's
/// side of it).
pub trait LocalSessions {
    /// The session running here, if any.
    fn running(&self, id: &str) -> Option<Arc<Session>>;
    /// Takes a session out of the registry.
    fn forget(&self, id: &str) -> Option<Arc<Session>>;
    /// Starts a session from what the store holds (SPEC §8 replay) and
    /// registers it.
    fn adopt(&self, stored: StoredSession) -> Result<Arc<Session>, ServiceError>;
}

/// Sessions shared between replicas: a call for a session is served from
/// the local copy while this replica holds its lease; otherwise the session
/// is taken over, or the call is told who holds it.
pub struct Replicas {
    store: Arc<JetStreamStore>,
    /// One takeover at a time per session.
    takeovers: Gates,
}

/// Runs blocking work from a handler: off the runtime's cooperative part
/// when there is a multi-threaded runtime (there always is in `clayd`).
pub(crate) fn in_place<T>(f: impl FnOnce() -> T) -> T {
    match tokio::runtime::Handle::try_current() {
        Ok(h) if h.runtime_flavor() == tokio::runtime::RuntimeFlavor::MultiThread => tokio::task::block_in_place(f),
        _ => f(),
    }
}

impl Replicas {
    pub fn new(store: Arc<JetStreamStore>) -> Replicas {
        Replicas { store, takeovers: Gates::default() }
    }

    pub fn store(&self) -> &Arc<JetStreamStore> {
        &self.store
    }

    /// The session `id` as this replica may serve it: its own copy while
    /// it holds the lease, or the session taken over now. A copy whose
    /// lease was lost is stopped first (it is reloaded from the log if the
    /// lease is still free). UNAVAILABLE with the holder if another
    /// replica holds it.
    pub fn session(&self, local: &impl LocalSessions, id: &str) -> Result<Arc<Session>, ServiceError> {
        if let Some(s) = local.running(id)
            && self.store.leases().holds(id)
        {
            return Ok(s);
        }
        in_place(|| {
            self.takeovers.with(id, || {
                if let Some(s) = local.running(id) {
                    if self.store.leases().holds(id) {
                        return Ok(s);
                    }
                    local.forget(id);
                    self.stop_lost(&s);
                }
                let t0 = Instant::now();
                let stored = self.store.take_over(id)?;
                let s = local.adopt(stored)?;
                metrics::histogram!("clay_takeover_seconds").record(t0.elapsed().as_secs_f64());
                tracing::info!(session = %id, seconds = t0.elapsed().as_secs_f64(), "session running here");
                Ok(s)
            })
        })
    }
}

impl Replicas {
    /// Runs `f` with no takeover of `id` under way or starting here
    /// meanwhile (a hibernation); `None`, without running it, if one is.
    pub fn exclusive<T>(&self, id: &str, f: impl FnOnce() -> T) -> Option<T> {
        self.takeovers.try_with(id, f)
    }

    /// Stops a local copy whose lease this replica lost: its calls and
    /// streams end saying so, naming the replica that holds the lease now
    /// (asked of the store; none if nobody does, or NATS does not answer soon).
    fn stop_lost(&self, s: &Session) {
        let holder = self.store.holder_elsewhere(&s.id);
        tracing::info!(session = %s.id, holder = holder.as_deref().unwrap_or("none"), "lease lost: the local copy stops");
        s.end(Life::LeaseLost { holder });
        s.join();
    }

    /// Stops the local copies of sessions whose leases this replica lost
    /// (taken over elsewhere, or not renewable): they are not served
    /// anyway, and their threads and admission go. The server calls this
    /// every half lease; a later call for such a session reloads it or
    /// names its holder.
    pub fn sweep(&self, local: &impl LocalSessions) {
        let leases = self.store.leases();
        for id in leases.ids() {
            if leases.holds(&id) {
                continue;
            }
            self.takeovers.with(&id, || {
                if leases.holds(&id) {
                    return;
                }
                if let Some(s) = local.forget(&id) {
                    self.stop_lost(&s);
                }
                leases.forget(&id);
            });
        }
    }
}

impl std::fmt::Debug for Replicas {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Replicas").field("holder", &self.store.leases().holder()).finish()
    }
}
