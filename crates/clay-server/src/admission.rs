//! Admission of sessions and cells against the server's limits, atomic: a
//! check and its reservation happen under one lock, so N parallel creates
//! against a limit of k make exactly k sessions. A reservation is given
//! back when it is dropped — by the session's actor thread, after its
//! engine and workers have ended — so a deleted session's budget is free
//! only once its threads are.
//!
//! The same reservations count, per creator, what each holds against its
//! quotas (`--quota-sessions`, `--quota-cells`).

use std::collections::HashMap;
use std::sync::Arc;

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
    all: Held,
    /// Creators holding anything (an entry leaves at zero).
    by_creator: HashMap<Creator, Held>,
}

/// The limits reservations are checked against (0 in a quota: none).
#[derive(Clone, Copy, Debug)]
struct Bounds {
    max_sessions: usize,
    max_cells_total: usize,
    quota_sessions: usize,
    quota_cells: usize,
}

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
            bounds: Bounds { max_sessions, max_cells_total, quota_sessions, quota_cells },
        }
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
                "the server holds its limit of {} sessions",
                b.max_sessions
            )));
        }
        let mine = u.by_creator.get(creator).copied().unwrap_or_default();
        if quota_checked && b.quota_sessions > 0 && mine.sessions >= b.quota_sessions {
            return Err(refuse(Exceeded {
                creator: creator.clone(),
                limit: Limit::Sessions,
                detail: format!("it holds {} sessions, its quota; delete one to create another", mine.sessions),
                retry_after: None,
            }));
        }
        u.all.sessions += 1;
        u.by_creator.entry(creator.clone()).or_default().sessions += 1;
        Ok(Reservation { usage: self.usage.clone(), creator: creator.clone(), cells: 0, bounds: b, quota_checked })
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
        let mine = u.by_creator.get(&self.creator).copied().unwrap_or_default();
        let theirs = mine.cells.saturating_add(cells);
        if self.quota_checked && b.quota_cells > 0 && theirs > b.quota_cells {
            return Err(refuse(Exceeded {
                creator: self.creator.clone(),
                limit: Limit::Cells,
                detail: format!(
                    "{cells} more cells would make {theirs}, past its quota of {}; delete a session first",
                    b.quota_cells
                ),
                retry_after: None,
            }));
        }
        u.all.cells = total;
        u.by_creator.entry(self.creator.clone()).or_default().cells = theirs;
        self.cells += cells;
        Ok(())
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
        if let Some(mine) = u.by_creator.get_mut(&self.creator) {
            mine.sessions -= 1;
            mine.cells -= self.cells;
            if *mine == Held::default() {
                u.by_creator.remove(&self.creator);
            }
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
}
