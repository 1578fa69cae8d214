//! The idempotency keys of a session's operations in effect (SPEC §8's
//! exactly-once for a client that sends again): by key, to answer a
//! duplicate with its operation's seq and step; by seq, to forget the
//! oldest, and those undone or taken back.

use std::collections::{BTreeMap, HashMap};

/// Idempotency keys remembered per session, at most (the newest).
pub const MAX_KEYS: usize = 8192;

/// The idempotency keys of a session's applied operations in effect: by
/// key (its operation's seq and step) and by seq (to forget the oldest, and
/// those undone or taken back).
#[derive(Default)]
pub(super) struct Keys {
    by_key: HashMap<String, (u64, u64)>,
    by_seq: BTreeMap<u64, String>,
}

impl Keys {
    pub(super) fn insert(&mut self, key: &str, seq: u64, step: u64) {
        if let Some((old, _)) = self.by_key.insert(key.to_string(), (seq, step)) {
            self.by_seq.remove(&old);
        }
        self.by_seq.insert(seq, key.to_string());
        while self.by_seq.len() > MAX_KEYS {
            let (_, k) = self.by_seq.pop_first().expect("not empty");
            self.by_key.remove(&k);
        }
    }

    pub(super) fn get(&self, key: &str) -> Option<(u64, u64)> {
        self.by_key.get(key).copied()
    }

    /// Forgets the keys of operations `from` on.
    pub(super) fn forget_from(&mut self, from: u64) {
        for (_, k) in self.by_seq.split_off(&from) {
            self.by_key.remove(&k);
        }
    }
}
