//! Admission of sessions and cells against the server's limits, atomic: a
//! check and its reservation happen under one lock, so N parallel creates
//! against a limit of k make exactly k sessions. A reservation is given
//! back when it is dropped — by the session's actor thread, after its
//! engine and workers have ended — so a deleted session's budget is free
//! only once its threads are.

use std::sync::Arc;

use parking_lot::Mutex;

use crate::error::ServiceError;

#[derive(Debug, Default)]
struct Usage {
    sessions: usize,
    cells: usize,
}

#[derive(Clone, Debug)]
pub struct Admission {
    usage: Arc<Mutex<Usage>>,
    max_sessions: usize,
    max_cells_total: usize,
}

/// One session's share: a slot, and its cells once known.
#[derive(Debug)]
pub struct Reservation {
    usage: Arc<Mutex<Usage>>,
    cells: usize,
    max_cells_total: usize,
}

impl Admission {
    pub fn new(max_sessions: usize, max_cells_total: usize) -> Admission {
        Admission { usage: Arc::default(), max_sessions, max_cells_total }
    }

    /// Takes a session slot, or refuses if the server holds its limit.
    pub fn reserve_session(&self) -> Result<Reservation, ServiceError> {
        let mut u = self.usage.lock();
        if u.sessions >= self.max_sessions {
            return Err(ServiceError::ResourceExhausted(format!(
                "the server holds its limit of {} sessions",
                self.max_sessions
            )));
        }
        u.sessions += 1;
        Ok(Reservation { usage: self.usage.clone(), cells: 0, max_cells_total: self.max_cells_total })
    }

    /// (sessions, cells) in use.
    pub fn usage(&self) -> (usize, usize) {
        let u = self.usage.lock();
        (u.sessions, u.cells)
    }
}

impl Reservation {
    /// Adds `cells` to this session's share, or refuses (changing nothing)
    /// if all sessions together would pass the server's cell limit.
    pub fn add_cells(&mut self, cells: usize) -> Result<(), ServiceError> {
        let mut u = self.usage.lock();
        match u.cells.checked_add(cells) {
            Some(total) if total <= self.max_cells_total => {
                u.cells = total;
                self.cells += cells;
                Ok(())
            }
            _ => Err(ServiceError::ResourceExhausted(format!(
                "{cells} more cells would pass the server's limit of {} cells in all sessions",
                self.max_cells_total
            ))),
        }
    }
}

impl Drop for Reservation {
    fn drop(&mut self) {
        let mut u = self.usage.lock();
        u.sessions -= 1;
        u.cells -= self.cells;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parallel_reservations_never_pass_the_limits() {
        let a = Admission::new(8, 100);
        let got: Vec<_> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..64)
                .map(|_| {
                    s.spawn(|| {
                        let mut r = a.reserve_session().ok()?;
                        r.add_cells(20).ok()?;
                        Some(r)
                    })
                })
                .collect();
            handles.into_iter().filter_map(|h| h.join().unwrap()).collect()
        });
        assert_eq!(got.len(), 5, "100 cells hold five sessions of 20");
        assert_eq!(a.usage(), (5, 100));
        drop(got);
        assert_eq!(a.usage(), (0, 0));
    }
}
