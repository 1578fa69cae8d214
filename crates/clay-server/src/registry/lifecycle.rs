//! Sessions as virtual actors: resident only while used, hibernated when
//! idle, woken by the next call, expired when abandoned (README, "Sessions at
//! scale").
//!
//! - **Hibernation.** A session that rests, has no viewer, and that no call
//!   or stream holds (the registry's `Arc` is its only one) leaves memory
//!   once unused for `--idle-seconds`, or sooner, least recently used
//!   first, when a new or waking session needs its room. Its actor stores
//!   it as it stands (the drain's hand-over) and ends with its workers; on
//!   a replica its lease is released, so that any replica may take it.
//! - **Waking.** A call for a hibernated session checks its tokens against
//!   what the registry kept (a stranger wakes nothing), then rebuilds it
//!   from the store as recovery does (SPEC §8 replay): the same step, run,
//!   tools, undo/redo reach and idempotency keys.
//! - **Expiry.** A stored session nobody called for `--session-ttl` is
//!   deleted. When each session was last used is written to the store as
//!   it hibernates or stops, and by the sweep at most once a minute while
//!   it is used, so that expiry after a restart is measured from the last
//!   use, not the creation (at most a minute early).
//!
//! One wake, hibernation or expiry at a time per session (its gate;
//! on a replica, the takeover lock). A hibernation only tries its gate:
//! the sweep and `make_room` never wait for another session.

use std::sync::Arc;
use std::time::Instant;

use clay_core::Params;
use parking_lot::Mutex;

use super::{Registry, creator_of, failed_session, unreadable, unrecoverable};
use crate::auth::Tokens;
use crate::data::{Cut, Listed};
use crate::error::ServiceError;
use crate::quota::Creator;
use crate::replicas::{Replicas, in_place};
use crate::session::{Life, Session, Status};
use crate::store::Store;
use crate::store::jetstream::MAX_LISTED;

/// The last use of a session in use is written at most this often.
const PERSIST_USE_EVERY_MS: u64 = 60_000;
/// The longest between two scans of every session (`Registry::scan_due`).
const SCAN_EVERY_MAX_MS: u64 = 10_000;
/// How often a replica reads the whole directory for sessions to expire.
const EXPIRY_SCAN_EVERY_MS: u64 = 60_000;
/// Sessions one call may hibernate to make room, at most.
const MAX_EVICTIONS: usize = 64;

/// A hibernated session, as the registry keeps it: enough to check a
/// caller's tokens, count it against its creator and list it, and nothing
/// of its state.
#[derive(Clone)]
pub struct Dormant {
    pub id: String,
    pub tokens: Tokens,
    pub creator: Creator,
    pub params: Params,
    pub threads: usize,
    pub sides: Vec<u32>,
    /// What `GetSession` said as it hibernated (`None`: not resident since
    /// this server started; the listing shows its newest stored cut).
    pub status: Option<Status>,
    pub newest: Option<Cut>,
    pub last_used_ms: u64,
}

impl Dormant {
    /// A stored session as the store lists it, or `None` if its record
    /// cannot be used (its tokens or parameters do not read).
    fn from_listed(l: Listed) -> Option<Dormant> {
        let r = &l.record;
        let (Some(tokens), Ok(params)) = (Tokens::from_hashes_hex(&r.owner_hash, &r.viewer_hash), r.params()) else {
            return None;
        };
        Some(Dormant {
            id: r.id.clone(),
            tokens,
            creator: creator_of(r),
            params,
            threads: r.threads,
            sides: r.sides.clone(),
            status: None,
            newest: l.newest,
            last_used_ms: l.last_used_ms,
        })
    }
}

impl Registry {
    /// Whether sessions hibernate: with a store, unless `--idle-seconds 0`.
    pub(super) fn hibernates(&self) -> bool {
        self.store.is_some() && !self.config.lifecycle.idle.is_zero()
    }

    /// At start, with hibernation: every stored session is registered
    /// hibernated, from the store's listing (records only), and comes back
    /// when first called. Returns how many.
    pub(super) fn register_stored(&self, store: &dyn Store) -> Result<usize, ServiceError> {
        let t0 = Instant::now();
        let mut n = 0;
        for listed in store.list_stored()? {
            let id = listed.record.id.clone();
            let Some(d) = Dormant::from_listed(listed) else {
                // Its record is unreadable: waking it shows why.
                tracing::warn!(session = %id, "a stored session's record cannot be used; it is shown failed");
                let s = failed_session(id.clone(), None, "its stored record cannot be read".into());
                self.sessions.write().insert(id, Arc::new(s));
                continue;
            };
            self.admission.hibernated(&d.creator);
            self.dormant.write().insert(id, d);
            n += 1;
        }
        self.count();
        tracing::info!(
            sessions = n,
            seconds = t0.elapsed().as_secs_f64(),
            "stored sessions registered; each comes back when called"
        );
        Ok(n)
    }

    /// Brings hibernated `id` back, if `check` accepts its tokens; blocking.
    pub(super) fn wake(
        &self,
        id: &str,
        check: &dyn Fn(&Tokens) -> Result<(), ServiceError>,
    ) -> Result<Arc<Session>, ServiceError> {
        let not_found = || ServiceError::NotFound(id.to_string());
        let Some(store) = self.store.clone() else { return Err(not_found()) };
        match self.dormant.read().get(id) {
            Some(d) => check(&d.tokens)?,
            None => return Err(not_found()),
        }
        in_place(|| self.gates.with(id, || self.wake_locked(id, &*store)))
    }

    fn wake_locked(&self, id: &str, store: &dyn Store) -> Result<Arc<Session>, ServiceError> {
        // Woken by the call before this one, or hibernating when this one
        // came (its gate held us until it was stored).
        if let Some(s) = self.sessions.read().get(id) {
            return Ok(s.clone());
        }
        let Some(d) = self.dormant.read().get(id).cloned() else { return Err(ServiceError::NotFound(id.to_string())) };
        let t0 = Instant::now();
        let session = match store.load_one(id)? {
            None => {
                // Deleted under us (another server on the same directory
                // cannot be: redb locks it): forget it.
                self.dormant.write().remove(id);
                self.admission.unhibernated(&d.creator);
                self.count();
                return Err(ServiceError::NotFound(id.to_string()));
            }
            Some(Ok(stored)) => {
                let record = stored.record.clone();
                match self.recover_one(stored, d.last_used_ms) {
                    Ok(s) => s,
                    // No room: it stays hibernated, and the caller is told.
                    Err(e @ (ServiceError::ResourceExhausted(_) | ServiceError::Quota(_))) => return Err(e),
                    Err(e) => unrecoverable(id, Some(record), &e),
                }
            }
            Some(Err(bad)) => unreadable(bad),
        };
        let s = Arc::new(session);
        {
            let mut sessions = self.sessions.write();
            sessions.insert(id.to_string(), s.clone());
            self.dormant.write().remove(id);
        }
        self.admission.unhibernated(&d.creator);
        self.persisted_use.lock().insert(id.to_string(), d.last_used_ms);
        self.count();
        let seconds = t0.elapsed().as_secs_f64();
        metrics::histogram!("clay_wake_seconds").record(seconds);
        tracing::info!(session = %id, seconds, "session woke");
        Ok(s)
    }

    /// Hibernates the least recently used resting sessions until `cells`
    /// more cells and (with `slot`) a resident session more fit (`except`:
    /// the one making room). Stops when nothing more can hibernate; the
    /// admission that follows then refuses. Blocking.
    pub(super) fn make_room(&self, slot: bool, cells: usize, except: Option<&str>) {
        if !self.hibernates() {
            return;
        }
        // Sessions another call is hibernating (or waking) right now: the
        // next least recently used one is taken instead.
        let mut busy: Vec<String> = Vec::new();
        for _ in 0..MAX_EVICTIONS {
            if self.admission.resident_room_for(slot, cells) {
                return;
            }
            let lru = self
                .sessions
                .read()
                .values()
                .filter(|s| Some(s.id.as_str()) != except && !busy.contains(&s.id) && unused(s))
                .min_by_key(|s| s.last_used())
                .map(|s| s.id.clone());
            let Some(id) = lru else {
                tracing::debug!(busy = busy.len(), "no resting session left to hibernate for room");
                return;
            };
            if !self.hibernate(&id, None) {
                busy.push(id);
            }
        }
    }

    /// Hibernates `id` if nothing uses it (and, with `unused_since`, it was
    /// last used then or before); whether it did. Blocking.
    fn hibernate(&self, id: &str, unused_since: Option<u64>) -> bool {
        let Some(store) = self.store.clone() else { return false };
        match &self.replicas {
            // On a replica, no takeover of it may run meanwhile here.
            Some(replicas) => replicas
                .exclusive(id, || {
                    let done = self.hibernate_locked(id, unused_since, &*store);
                    if done {
                        replicas.store().release(id);
                    }
                    done
                })
                .unwrap_or(false),
            None => self.gates.try_with(id, || self.hibernate_locked(id, unused_since, &*store)).unwrap_or(false),
        }
    }

    fn hibernate_locked(&self, id: &str, unused_since: Option<u64>, store: &dyn Store) -> bool {
        let s = {
            let mut sessions = self.sessions.write();
            let Some(s) = sessions.get(id) else { return false };
            // Under the write lock no call can pick it up: every call and
            // stream holds an `Arc` of its own, so the registry's being the
            // only one means none does.
            if !unused(s) || unused_since.is_some_and(|t| s.last_used() > t) {
                return false;
            }
            let s = sessions.remove(id).expect("just found");
            if self.replicas.is_none() {
                let d = Dormant {
                    id: id.to_string(),
                    tokens: s.tokens.clone(),
                    creator: s.creator.clone(),
                    params: s.params,
                    threads: s.threads,
                    sides: s.sides.clone(),
                    status: Some(s.status()),
                    newest: None,
                    last_used_ms: s.last_used(),
                };
                self.admission.hibernated(&d.creator);
                self.dormant.write().insert(id.to_string(), d);
            }
            s
        };
        let t0 = Instant::now();
        let idle_seconds = self.clock.now_ms().saturating_sub(s.last_used()) as f64 / 1000.0;
        // The actor stores it as it stands, then ends with its workers.
        s.end(Life::Hibernating);
        s.join();
        if let Err(e) = store.touch(&[(id.to_string(), s.last_used())]) {
            tracing::warn!(session = %id, error = %e, "writing when the session was last used failed");
        }
        self.persisted_use.lock().remove(id);
        self.count();
        metrics::counter!("clay_hibernations_total").increment(1);
        tracing::info!(session = %id, idle_seconds, seconds = t0.elapsed().as_secs_f64(), "session hibernated");
        true
    }

    /// What the lifecycle does by the clock: hibernates sessions idle for
    /// `--idle-seconds`, expires those unused for `--session-ttl`, writes
    /// recent uses to the store. The server calls it every second (and at
    /// once when a test moves its clock); blocking.
    pub fn sweep(&self) {
        let Some(store) = self.store.clone() else { return };
        let now = self.clock.now_ms();
        let lifecycle = &self.config.lifecycle;
        // What scans every session runs only when `scan_due`: at rest
        // with 10^4 resident and 10^5 stored, the sweep of each second
        // costs a clock read and a lock.
        let scan = self.scan_due(now);
        if self.hibernates() {
            let before = now.saturating_sub(lifecycle.idle.as_millis() as u64);
            if scan {
                for id in self.unused_ids(before) {
                    self.hibernate(&id, Some(before));
                }
            }
            // Histories grew past `--max-resident-bytes`: the least
            // recently used resting sessions go until it holds.
            self.make_room(false, 0, None);
        }
        if !scan {
            return;
        }
        if !lifecycle.ttl.is_zero()
            && let Some(replicas) = &self.replicas
        {
            self.expire_replicated(replicas, now.saturating_sub(lifecycle.ttl.as_millis() as u64), now);
        }
        if !lifecycle.ttl.is_zero() && self.replicas.is_none() {
            let before = now.saturating_sub(lifecycle.ttl.as_millis() as u64);
            let expired: Vec<String> =
                self.dormant.read().values().filter(|d| d.last_used_ms <= before).map(|d| d.id.clone()).collect();
            for id in expired {
                self.expire_dormant(&id, before, &*store);
            }
            // Resident ones expire only when they never hibernate.
            if !self.hibernates() {
                for id in self.unused_ids(before) {
                    self.expire_resident(&id, before, &*store);
                }
            }
        }
        self.persist_uses(&*store);
    }

    /// On JetStream: every stored session that no replica holds and nobody
    /// used since `before` is deleted, each first taken over (so that a
    /// replica that would take it meanwhile is fenced, and finds it gone).
    /// The directory is read at most once a minute, a page of
    /// `MAX_LISTED` sessions (in id order) each time, each scan going on
    /// after the last one's page, and from the first again after the end.
    fn expire_replicated(&self, replicas: &Replicas, before: u64, now: u64) {
        if !due(&self.expiry_scanned, now, EXPIRY_SCAN_EVERY_MS) {
            return;
        }
        let store = replicas.store();
        let here = self.sessions.read().keys().cloned().collect();
        let from = self.expiry_cursor.lock().clone();
        let listed = match store.list(here, from, MAX_LISTED) {
            Ok(l) => {
                let full = l.len() >= MAX_LISTED;
                *self.expiry_cursor.lock() = if full { l.last().map(|l| l.record.id.clone()) } else { None };
                l
            }
            Err(e) => {
                tracing::warn!(error = %e, "listing the stored sessions for expiry failed; retried");
                *self.expiry_scanned.lock() = None;
                return;
            }
        };
        for l in listed.into_iter().filter(|l| l.last_used_ms <= before && l.holder.is_none()) {
            let id = l.record.id;
            replicas.exclusive(&id, || {
                if self.sessions.read().contains_key(&id) {
                    return;
                }
                // Its last use as written, read again: the listing may be
                // a while old. None written (a session from before the
                // bucket, or a replica of an older clayd): its clock starts
                // now, rather than at its creation.
                match store.last_used(&id) {
                    Ok(Some(t)) if t <= before => {}
                    Ok(Some(_)) => return,
                    Ok(None) => {
                        if let Err(e) = store.touch(&[(id.clone(), now)]) {
                            tracing::warn!(session = %id, error = %e, "starting a session's expiry clock failed");
                        }
                        return;
                    }
                    Err(e) => {
                        tracing::warn!(session = %id, error = %e, "reading when a session was last used failed");
                        return;
                    }
                }
                if let Err(e) = store.take_over(&id) {
                    // Another replica took it: it is in use after all.
                    tracing::debug!(session = %id, error = %e, "an expiring session was taken over elsewhere");
                    return;
                }
                // Taken over, it is fenced from every other replica: a use
                // written before that (a hibernation elsewhere writes its
                // use, then lets go) is seen here.
                match store.last_used(&id) {
                    Ok(Some(t)) if t <= before => {}
                    _ => {
                        store.release(&id);
                        return;
                    }
                }
                match store.delete(&id) {
                    Ok(()) => self.expired(&id, l.last_used_ms),
                    Err(e) => {
                        store.release(&id);
                        tracing::warn!(session = %id, error = %e, "deleting an expired session failed; retried");
                    }
                }
            });
        }
    }

    /// Whether the scans of every session are due at `now`: every tenth
    /// of `--idle-seconds`, at most 10 s apart (hibernation and expiry
    /// are that much late at most).
    fn scan_due(&self, now: u64) -> bool {
        let idle = self.config.lifecycle.idle.as_millis() as u64;
        let every = if idle == 0 { SCAN_EVERY_MAX_MS } else { (idle / 10).min(SCAN_EVERY_MAX_MS) };
        due(&self.scanned, now, every)
    }

    fn unused_ids(&self, before: u64) -> Vec<String> {
        self.sessions.read().values().filter(|s| unused(s) && s.last_used() <= before).map(|s| s.id.clone()).collect()
    }

    fn expire_dormant(&self, id: &str, before: u64, store: &dyn Store) {
        self.gates.try_with(id, || {
            let d = self.dormant.read().get(id).cloned();
            let Some(d) = d.filter(|d| d.last_used_ms <= before) else { return };
            match store.delete(id) {
                Ok(()) => {
                    self.dormant.write().remove(id);
                    self.admission.unhibernated(&d.creator);
                    self.expired(id, d.last_used_ms);
                }
                Err(e) => tracing::warn!(session = %id, error = %e, "deleting an expired session failed; retried"),
            }
        });
    }

    fn expire_resident(&self, id: &str, before: u64, store: &dyn Store) {
        self.gates.try_with(id, || {
            let s = {
                let mut sessions = self.sessions.write();
                match sessions.get(id) {
                    Some(s) if unused(s) && s.last_used() <= before => sessions.remove(id),
                    _ => None,
                }
            };
            let Some(s) = s else { return };
            s.end(Life::Deleted);
            s.join();
            match store.delete(id) {
                Ok(()) => self.expired(id, s.last_used()),
                Err(e) => tracing::warn!(session = %id, error = %e, "deleting an expired session failed"),
            }
            self.persisted_use.lock().remove(id);
        });
    }

    fn expired(&self, id: &str, last_used_ms: u64) {
        self.count();
        metrics::counter!("clay_sessions_expired_total").increment(1);
        let unused_days = self.clock.now_ms().saturating_sub(last_used_ms) as f64 / 86_400_000.0;
        tracing::info!(session = %id, unused_days, "session expired: deleted from the store");
    }

    /// Writes the last use of sessions used since it was last written, a
    /// minute or more ago (one transaction for all on the embedded store).
    fn persist_uses(&self, store: &dyn Store) {
        if self.config.lifecycle.ttl.is_zero() {
            return;
        }
        let due: Vec<(String, u64)> = {
            let persisted = self.persisted_use.lock();
            self.sessions
                .read()
                .values()
                .filter(|s| {
                    let last = s.last_used();
                    persisted.get(&s.id).is_none_or(|&p| last >= p.saturating_add(PERSIST_USE_EVERY_MS))
                })
                .map(|s| (s.id.clone(), s.last_used()))
                .collect()
        };
        if due.is_empty() {
            return;
        }
        match store.touch(&due) {
            Ok(()) => self.persisted_use.lock().extend(due),
            Err(e) => tracing::warn!(error = %e, "writing when sessions were last used failed"),
        }
    }
}

/// Whether `every` ms have passed at `now` since `last` said (or it never
/// did); if so, `last` says `now`.
fn due(last: &Mutex<Option<u64>>, now: u64, every: u64) -> bool {
    let mut last = last.lock();
    if last.is_some_and(|t| now < t.saturating_add(every)) {
        return false;
    }
    *last = Some(now);
    true
}

/// Nothing uses `s`: it rests, unwatched, and no call or stream holds it
/// (only the registry's map does).
fn unused(s: &Arc<Session>) -> bool {
    Arc::strong_count(s) == 1 && s.resting_unwatched()
}
