//! Admission of sessions and cells against the server's limits, atomic: a
//! check and its reservation happen under one lock, so N parallel creates
//! against a limit of k make exactly k sessions. A reservation is given
//! back when it is dropped — by the session's actor thread, after its
//! engine and workers have ended — so a deleted session's budget is free
//! only once its threads are.
//!
//! The same reservations count, per creator, what each holds against its
//! quotas (`--quota-sessions`, `--quota-cells`), and, for the server, the
//! bytes resident sessions hold (`--max-resident-bytes`): a new session is
//! charged [`resident_estimate`] of its cells, and its actor then keeps its
//! charge to what it measures ([`Meter`]).
//!
//! A reservation is what a *resident* session holds (`--max-sessions`,
//! cells). Hibernated sessions hold no reservation, but are counted here
//! too ([`Admission::hibernated`], [`Admission::unhibernated`]): a creator's
//! session quota and `--max-stored-sessions` count resident and hibernated
//! sessions alike, so that leaving memory never frees a quota.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use parking_lot::Mutex;

use crate::error::ServiceError;
use crate::quota::{Creator, Exceeded, Limit, refuse};

/// Sessions and cells held (by the server, or by one creator).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Held {
    pub sessions: usize,
    pub cells: usize,
}

#[derive(Debug, Default)]
struct Usage {
    /// Resident sessions and their cells.
    all: Held,
    /// Creators holding anything (an entry leaves at zero).
    by_creator: HashMap<Creator, Held>,
    /// Bytes the resident sessions hold, as their meters last said.
    bytes: usize,
    /// Hibernated sessions, in all and per creator (an entry leaves at zero).
    dormant: usize,
    dormant_by_creator: HashMap<Creator, usize>,
}

/// The limits reservations are checked against (0 in a quota: none).
#[derive(Clone, Copy, Debug)]
struct Bounds {
    max_sessions: usize,
    max_stored: usize,
    max_cells_total: usize,
    max_resident_bytes: usize,
    quota_sessions: usize,
    quota_cells: usize,
}

/// What a resident session holds beyond its lattices and history: its
/// actor, queues, keys, engine and channels (measured: docs/BENCHMARKS.md,
/// "Issue 20").
pub const SESSION_BYTES: usize = 32 << 10;

/// Bytes a resident session of `cells` holds before its history grows: its
/// fixed part, the lattice, the history's base and the viewers' frame (a
/// u32 mass and an obstacle byte a cell, each).
pub fn resident_estimate(cells: usize) -> usize {
    cell_bytes(cells).saturating_add(SESSION_BYTES)
}

/// The part of [`resident_estimate`] that grows with the cells.
fn cell_bytes(cells: usize) -> usize {
    cells.saturating_mul(3 * 5)
}

/// A meter's charge once its reservation is given back.
const CLOSED: usize = usize::MAX;

#[derive(Clone, Debug)]
pub struct Admission {
    usage: Arc<Mutex<Usage>>,
    bounds: Bounds,
}

/// One session's share: a slot, and its cells once known, charged to its
/// creator.
#[derive(Debug)]
pub struct Reservation {
    usage: Arc<Mutex<Usage>>,
    creator: Creator,
    cells: usize,
    /// The bytes this session is charged (in `Usage::bytes`); changed only
    /// under the usage lock, [`CLOSED`] once the reservation is dropped.
    charged: Arc<AtomicUsize>,
    bounds: Bounds,
    /// Recovered sessions were admitted once already: quotas count them
    /// but never refuse them.
    quota_checked: bool,
}

impl Admission {
    /// The server's limits, and each creator's quotas (0: none).
    pub fn new(max_sessions: usize, max_cells_total: usize, quota_sessions: usize, quota_cells: usize) -> Admission {
        Admission {
            usage: Arc::default(),
            bounds: Bounds {
                max_sessions,
                max_stored: usize::MAX,
                max_cells_total,
                max_resident_bytes: usize::MAX,
                quota_sessions,
                quota_cells,
            },
        }
    }

    /// The same, with a bound on the sessions stored (resident and
    /// hibernated together).
    pub fn with_max_stored(mut self, max_stored: usize) -> Admission {
        self.bounds.max_stored = max_stored;
        self
    }

    /// A bound on the bytes resident sessions hold together.
    pub fn with_max_resident_bytes(mut self, bytes: usize) -> Admission {
        self.bounds.max_resident_bytes = bytes;
        self
    }

    /// Bytes the resident sessions hold now (their meters' sum).
    pub fn resident_bytes(&self) -> usize {
        self.usage.lock().bytes
    }

    /// A session of `creator` left memory: it holds no reservation now,
    /// but still counts against the stored bound and the creator's quota.
    pub fn hibernated(&self, creator: &Creator) {
        let mut u = self.usage.lock();
        u.dormant += 1;
        *u.dormant_by_creator.entry(creator.clone()).or_default() += 1;
    }

    /// A hibernated session of `creator` woke (and reserves again) or was
    /// deleted.
    pub fn unhibernated(&self, creator: &Creator) {
        let mut u = self.usage.lock();
        u.dormant = u.dormant.saturating_sub(1);
        if let Some(n) = u.dormant_by_creator.get_mut(creator) {
            *n -= 1;
            if *n == 0 {
                u.dormant_by_creator.remove(creator);
            }
        }
    }

    /// Whether `cells` more cells, and (with `slot`) a resident session
    /// more, fit the server's resident limits now, bytes included; the
    /// registry hibernates the least recently used resting sessions until
    /// they do (with nothing more: whether the resident bytes are within
    /// their budget).
    pub fn resident_room_for(&self, slot: bool, cells: usize) -> bool {
        let b = self.bounds;
        let u = self.usage.lock();
        let more_bytes = if slot { resident_estimate(cells) } else { cell_bytes(cells) };
        (!slot || u.all.sessions < b.max_sessions)
            && u.all.cells.checked_add(cells).is_some_and(|t| t <= b.max_cells_total)
            && u.bytes.checked_add(more_bytes).is_some_and(|t| t <= b.max_resident_bytes)
    }

    /// Hibernated sessions (in all).
    pub fn dormant(&self) -> usize {
        self.usage.lock().dormant
    }

    /// Takes a session slot for `creator`, or refuses if the server holds
    /// its limit or the creator its quota.
    pub fn reserve_session(&self, creator: &Creator) -> Result<Reservation, ServiceError> {
        self.reserve(creator, true)
    }

    /// Takes a slot for a session that comes back from the store: within
    /// the server's limit, counted against its creator's quota but never
    /// refused by it.
    pub fn reserve_recovered(&self, creator: &Creator) -> Result<Reservation, ServiceError> {
        self.reserve(creator, false)
    }

    fn reserve(&self, creator: &Creator, quota_checked: bool) -> Result<Reservation, ServiceError> {
        let b = self.bounds;
        let mut u = self.usage.lock();
        if u.all.sessions >= b.max_sessions {
            return Err(ServiceError::ResourceExhausted(format!(
                "the server holds its limit of {} resident sessions, none of them resting unused",
                b.max_sessions
            )));
        }
        // A new session counts against the stored bound; one recovered or
        // woken is stored already.
        if quota_checked && u.all.sessions.saturating_add(u.dormant) >= b.max_stored {
            return Err(ServiceError::ResourceExhausted(format!(
                "the server stores its limit of {} sessions; delete one to create another",
                b.max_stored
            )));
        }
        let mine = u.by_creator.get(creator).copied().unwrap_or_default();
        let mine_stored = mine.sessions + u.dormant_by_creator.get(creator).copied().unwrap_or(0);
        if quota_checked && b.quota_sessions > 0 && mine_stored >= b.quota_sessions {
            return Err(ServiceError::from(refuse(Exceeded {
                creator: creator.clone(),
                limit: Limit::Sessions,
                detail: format!("it holds {mine_stored} sessions, its quota; delete one to create another"),
                retry_after: None,
            })));
        }
        if u.bytes.checked_add(SESSION_BYTES).is_none_or(|t| t > b.max_resident_bytes) {
            return Err(ServiceError::ResourceExhausted(format!(
                "resident sessions hold {} bytes of the server's budget of {} (--max-resident-bytes), \
                 none of them resting unused",
                u.bytes, b.max_resident_bytes
            )));
        }
        u.all.sessions += 1;
        u.bytes += SESSION_BYTES;
        gauge_bytes(&u);
        u.by_creator.entry(creator.clone()).or_default().sessions += 1;
        Ok(Reservation {
            usage: self.usage.clone(),
            creator: creator.clone(),
            cells: 0,
            charged: Arc::new(AtomicUsize::new(SESSION_BYTES)),
            bounds: b,
            quota_checked,
        })
    }

    /// What the server holds.
    pub fn usage(&self) -> Held {
        self.usage.lock().all
    }

    /// What `creator` holds.
    pub fn held_by(&self, creator: &str) -> Held {
        self.usage.lock().by_creator.get(creator).copied().unwrap_or_default()
    }
}

impl Reservation {
    /// Adds `cells` to this session's share, or refuses (changing nothing)
    /// if all sessions together would pass the server's cell limit, or the
    /// creator's would pass its quota.
    pub fn add_cells(&mut self, cells: usize) -> Result<(), ServiceError> {
        let b = self.bounds;
        let mut u = self.usage.lock();
        let Some(total) = u.all.cells.checked_add(cells).filter(|&t| t <= b.max_cells_total) else {
            return Err(ServiceError::ResourceExhausted(format!(
                "{cells} more cells would pass the server's limit of {} cells in all sessions",
                b.max_cells_total
            )));
        };
        let more_bytes = cell_bytes(cells);
        let Some(bytes) = u.bytes.checked_add(more_bytes).filter(|&t| t <= b.max_resident_bytes) else {
            return Err(ServiceError::ResourceExhausted(format!(
                "a session of {cells} cells holds about {more_bytes} bytes, past what the server's budget of {} \
                 resident bytes (--max-resident-bytes) has left ({}), with no session resting unused",
                b.max_resident_bytes,
                b.max_resident_bytes.saturating_sub(u.bytes)
            )));
        };
        let mine = u.by_creator.get(&self.creator).copied().unwrap_or_default();
        let theirs = mine.cells.saturating_add(cells);
        if self.quota_checked && b.quota_cells > 0 && theirs > b.quota_cells {
            return Err(ServiceError::from(refuse(Exceeded {
                creator: self.creator.clone(),
                limit: Limit::Cells,
                detail: format!(
                    "{cells} more cells would make {theirs}, past its quota of {}; delete a session first",
                    b.quota_cells
                ),
                retry_after: None,
            })));
        }
        u.all.cells = total;
        u.bytes = bytes;
        gauge_bytes(&u);
        self.charged.fetch_add(more_bytes, Ordering::Relaxed);
        u.by_creator.entry(self.creator.clone()).or_default().cells = theirs;
        self.cells += cells;
        Ok(())
    }

    /// What the session's actor keeps its charge with.
    pub fn meter(&self) -> Meter {
        Meter { usage: self.usage.clone(), charged: self.charged.clone() }
    }

    pub fn creator(&self) -> &Creator {
        &self.creator
    }
}

impl Drop for Reservation {
    fn drop(&mut self) {
        let mut u = self.usage.lock();
        u.all.sessions -= 1;
        u.all.cells -= self.cells;
        u.bytes -= self.charged.swap(CLOSED, Ordering::Relaxed);
        gauge_bytes(&u);
        if let Some(mine) = u.by_creator.get_mut(&self.creator) {
            mine.sessions -= 1;
            mine.cells -= self.cells;
            if *mine == Held::default() {
                u.by_creator.remove(&self.creator);
            }
        }
    }
}

/// `clay_resident_bytes`, under the usage lock.
fn gauge_bytes(u: &Usage) {
    metrics::gauge!("clay_resident_bytes").set(u.bytes as f64);
}

/// A resident session's charge against `--max-resident-bytes`, kept by its
/// actor to what it measures; nothing once its reservation is given back.
#[derive(Clone, Debug)]
pub struct Meter {
    usage: Arc<Mutex<Usage>>,
    charged: Arc<AtomicUsize>,
}

impl Meter {
    /// The session holds `bytes` now (at least [`SESSION_BYTES`]). Never
    /// refuses: growth past the budget makes the least recently used
    /// resting sessions hibernate at the next sweep.
    pub fn set(&self, bytes: usize) {
        let bytes = bytes.max(SESSION_BYTES);
        // Unlocked first: most calls change nothing.
        if self.charged.load(Ordering::Relaxed) == bytes {
            return;
        }
        let mut u = self.usage.lock();
        let old = self.charged.load(Ordering::Relaxed);
        if old != CLOSED {
            u.bytes = u.bytes - old + bytes;
            self.charged.store(bytes, Ordering::Relaxed);
            gauge_bytes(&u);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_reservations_never_pass_the_limits() {
        let a = Admission::new(8, 100, 0, 0);
        let who: Creator = "addr:127.0.0.1".into();
        let got: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..64)
                .map(|_| {
                    s.spawn(|| {
                        let mut r = a.reserve_session(&who).ok()?;
                        r.add_cells(20).ok()?;
                        Some(r)
                    })
                })
                .collect();
            handles.into_iter().filter_map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(got.len(), 5, "100 cells hold five sessions of 20");
        assert_eq!(a.usage(), Held { sessions: 5, cells: 100 });
        assert_eq!(a.held_by(&who), Held { sessions: 5, cells: 100 });
        drop(got);
        assert_eq!(a.usage(), Held::default());
        assert!(a.usage.lock().by_creator.is_empty(), "a creator holding nothing leaves no entry");
    }

    #[test]
    fn a_creator_is_held_to_its_quota_while_another_goes_on() {
        let a = Admission::new(100, 1000, 2, 30);
        let (hostile, other): (Creator, Creator) = ("key:hostile".into(), "key:other".into());
        let mut kept = vec![a.reserve_session(&hostile).unwrap(), a.reserve_session(&hostile).unwrap()];
        let Err(ServiceError::Quota(e)) = a.reserve_session(&hostile) else { panic!("a third session passed") };
        assert_eq!((e.limit, e.retry_after), (Limit::Sessions, None));
        kept[0].add_cells(20).unwrap();
        let Err(ServiceError::Quota(e)) = kept[1].add_cells(20) else { panic!("40 cells passed a quota of 30") };
        assert_eq!(e.limit, Limit::Cells);
        assert_eq!(a.held_by(&hostile), Held { sessions: 2, cells: 20 }, "a refusal changes nothing");
        let mut theirs = a.reserve_session(&other).unwrap();
        theirs.add_cells(30).unwrap();
        // Recovered sessions count but are never refused.
        kept.push(a.reserve_recovered(&hostile).unwrap());
        kept[2].add_cells(500).unwrap();
        assert_eq!(a.held_by(&hostile), Held { sessions: 3, cells: 520 });
        drop(kept);
        a.reserve_session(&hostile).unwrap();
    }

    #[test]
    fn hibernated_sessions_count_against_quotas_and_the_stored_bound_but_not_residence() {
        let a = Admission::new(3, 1000, 3, 0).with_max_stored(5);
        let (me, other): (Creator, Creator) = ("key:me".into(), "key:other".into());
        let kept: Vec<_> = (0..3).map(|_| a.reserve_session(&me).unwrap()).collect();
        assert!(!a.resident_room_for(true, 0), "three resident of three");
        assert!(a.resident_room_for(false, 10), "but room for cells");
        // All three hibernate: residence is free, the quota is not.
        drop(kept);
        for _ in 0..3 {
            a.hibernated(&me);
        }
        assert!(a.resident_room_for(true, 10));
        let Err(ServiceError::Quota(e)) = a.reserve_session(&me) else { panic!("a fourth session of a quota of 3") };
        assert_eq!(e.limit, Limit::Sessions);
        // The stored bound: 3 hibernated + 2 resident = 5, then no more.
        let theirs = [a.reserve_session(&other).unwrap(), a.reserve_session(&other).unwrap()];
        let Err(ServiceError::ResourceExhausted(why)) = a.reserve_session(&other) else { panic!("past 5 stored") };
        assert!(why.contains("stores its limit of 5"), "{why}");
        // Waking one is never refused by the stored bound or the quota.
        a.unhibernated(&me);
        let woke = a.reserve_recovered(&me).unwrap();
        assert_eq!(a.dormant(), 2);
        drop((woke, theirs));
        a.unhibernated(&me);
        a.unhibernated(&me);
        assert_eq!(a.dormant(), 0);
        assert!(a.usage.lock().dormant_by_creator.is_empty());
        assert_eq!(a.usage(), Held::default());
    }

    #[test]
    fn resident_bytes_are_charged_by_estimate_then_by_meter_and_given_back() {
        let per = resident_estimate(10_000);
        let a = Admission::new(100, usize::MAX, 0, 0).with_max_resident_bytes(2 * per + per / 2);
        let who: Creator = "addr:127.0.0.1".into();
        let mut first = a.reserve_session(&who).unwrap();
        first.add_cells(10_000).unwrap();
        assert_eq!(a.resident_bytes(), per);
        let mut second = a.reserve_session(&who).unwrap();
        second.add_cells(10_000).unwrap();
        assert!(!a.resident_room_for(true, 10_000), "a third would pass the budget");
        assert!(a.resident_room_for(true, 100), "a small one fits");
        // The first session's history grows: its meter says so.
        let meter = first.meter();
        meter.set(per + per / 4);
        assert_eq!(a.resident_bytes(), 2 * per + per / 4);
        let mut third = a.reserve_session(&who).unwrap_or_else(|e| panic!("a slot still fits: {e}"));
        let Err(ServiceError::ResourceExhausted(why)) = third.add_cells(10_000) else { panic!("past the budget") };
        assert!(why.contains("--max-resident-bytes"), "{why}");
        drop(third);
        meter.set(per + per / 2);
        assert!(a.resident_room_for(false, 0), "at the budget, not past it");
        meter.set(per + per / 2 + 1);
        assert!(!a.resident_room_for(false, 0), "past it: the sweep makes room");
        // Given back: nothing is charged, and a late meter changes nothing.
        drop(first);
        meter.set(10 * per);
        assert_eq!(a.resident_bytes(), per);
        drop(second);
        assert_eq!(a.resident_bytes(), 0);
    }
}
