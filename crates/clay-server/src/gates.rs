//! One holder at a time per session id: what a takeover, a wake, a
//! hibernation or an expiry of one session takes, so that two of them
//! never run at once for the same session while other sessions go on. An
//! entry lives only while someone holds or waits for it.

use std::collections::HashMap;
use std::sync::Arc;

use parking_lot::Mutex;

/// Per-id locks, made on demand.
#[derive(Debug, Default)]
pub struct Gates(Mutex<HashMap<String, Arc<Mutex<()>>>>);

impl Gates {
    /// Runs `f` holding `id`'s gate, waiting for it if another holds it.
    pub fn with<T>(&self, id: &str, f: impl FnOnce() -> T) -> T {
        let gate = self.enter(id);
        let out = {
            let _one = gate.lock();
            f()
        };
        self.leave(id, gate);
        out
    }

    /// Runs `f` holding `id`'s gate if it is free; `None`, without running
    /// it, if another holds it.
    pub fn try_with<T>(&self, id: &str, f: impl FnOnce() -> T) -> Option<T> {
        let gate = self.enter(id);
        let out = gate.try_lock().map(|_one| f());
        self.leave(id, gate);
        out
    }

    fn enter(&self, id: &str) -> Arc<Mutex<()>> {
        self.0.lock().entry(id.to_string()).or_default().clone()
    }

    /// Drops this holder's share; the last one out removes the entry.
    fn leave(&self, id: &str, gate: Arc<Mutex<()>>) {
        let mut gates = self.0.lock();
        drop(gate);
        if gates.get(id).is_some_and(|g| Arc::strong_count(g) == 1) {
            gates.remove(id);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_holder_per_id_and_no_entry_left_behind() {
        let gates = Gates::default();
        let nested = gates.with("a", || {
            // Held: a try on the same id is refused, another id goes on.
            (gates.try_with("a", || ()), gates.try_with("b", || 7))
        });
        assert_eq!(nested, (None, Some(7)));
        assert_eq!(gates.try_with("a", || 1), Some(1));
        assert!(gates.0.lock().is_empty(), "entries go with their last holder");
    }
}
