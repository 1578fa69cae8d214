//! Where sessions are kept: the one small trait the session's actor writes
//! through, its errors, and its two implementations.
//!
//! - [`redb`]: the embedded store (`--data-dir`): one redb file and the
//!   state files beside it, fsynced before an acknowledgement.
//! - [`jetstream`]: the replicated store (`--store nats://…`), shared by
//!   replicas, with leases saying which one steps a session.
//!
//! Both keep the operation log in `codec`'s encoding, and read every
//! format they ever wrote (redb upgrades in place; JetStream messages,
//! which cannot be rewritten, are read as they are).
//!
//! The store knows sessions only as data (`crate::data`): nothing here
//! knows the actor, the service or the wire protocol.

pub mod jetstream;
pub mod redb;
mod wal;

use std::sync::Arc;

use clay_core::Scene;
use thiserror::Error;

use crate::data::{Cut, Listed, Loaded, LogEntry, SessionRecord};

/// Why a store call failed. Cloned to every batch an append carried.
#[derive(Debug, Error, Clone)]
pub enum StoreError {
    /// Out of space (ENOSPC, EDQUOT, or EFBIG: a file-size limit is full as
    /// far as we can tell). Commands are refused as RESOURCE_EXHAUSTED.
    #[error("the store is full: {0}")]
    Full(#[source] Arc<std::io::Error>),
    /// A read or write of the disk failed.
    #[error("the store failed: {0}")]
    Io(#[source] Arc<std::io::Error>),
    /// The embedded database failed (not for lack of space).
    #[error("the store failed: {0}")]
    Database(#[source] Arc<::redb::Error>),
    /// NATS or JetStream failed, or did not answer.
    #[error("the store failed: NATS: {0}")]
    Nats(#[source] Arc<dyn std::error::Error + Send + Sync>),
    /// A state could not be encoded as a state file.
    #[error("the store failed: encoding a state file: {0}")]
    Encode(#[source] Arc<clay_core::ClayError>),
    /// The store is closing, or its committer or writer has stopped,
    /// before the write was handed to it.
    #[error("the store failed: the store is closing")]
    Closing,
    /// The write was handed to the store, which stopped (or NATS went
    /// away) before it said whether the write is durable: it may be, or
    /// not. Only a later read of the log can tell.
    #[error("the store did not confirm the write of session `{id}`, which may or may not be stored: {cause}")]
    Unconfirmed { id: String, cause: Box<StoreError> },
    /// The store takes no writes until clayd restarts, after `0` met an
    /// earlier write (the embedded store's write-ahead log: a record whose
    /// fate is unknown): this write was not made.
    #[error("the store takes no writes until clayd restarts, after an earlier failure: {0}")]
    Stopped(Box<StoreError>),
    /// An append that does not follow the last committed one of its
    /// session (a batch behind one that failed): the log never has a hole.
    #[error("the store failed: session {0}: an append after a failed one is refused until the session takes it back")]
    OutOfOrder(String),
    /// This replica does not hold the session (any more), so it wrote
    /// nothing; `holder` is who does, if anyone.
    #[error(
        "the store refused the write: session `{id}` is no longer held by this replica{}",
        holder.as_ref().map(|h| format!(" (the replica at {h} holds it)")).unwrap_or_default()
    )]
    NotHeld { id: String, holder: Option<String> },
    /// The session's log moved on under another writer: the message after
    /// the position this replica wrote at is another's, so this replica's
    /// (which could only land right there) never will. It lost the session
    /// and dropped it; `holder` is who holds its lease now, if anyone.
    #[error(
        "the store refused the write: the log of session `{id}` moved on under another writer{}; this replica dropped it",
        holder.as_ref().map(|h| format!(" (the session is held by the replica at {h})")).unwrap_or_default()
    )]
    TakenOver { id: String, holder: Option<String> },
    /// A snapshot later in a run found the log moved on since this replica
    /// last wrote or read it.
    #[error("the store failed: session `{id}` moved on elsewhere (its log ends at {end}, not {expected})")]
    MovedOn { id: String, end: u64, expected: u64 },
    /// A snapshot names an operation this replica has neither written nor
    /// read.
    #[error("the store failed: operation {seq} of `{id}` is not in this replica's log")]
    NotInLog { id: String, seq: u64 },
    /// A session id that is already stored.
    #[error("the store failed: session id `{id}` is taken (by {holder})")]
    IdTaken { id: String, holder: String },
    /// What is stored cannot be what was written (a gap in a log, a
    /// snapshot that does not read): the session cannot be rebuilt.
    #[error("{0}")]
    Corrupt(String),
    /// The server is stopping: what was not stored is refused, to be sent
    /// again wherever the session goes.
    #[error("the server is stopping; send it again")]
    Stopping,
    /// The store cannot be used at all (corrupt, newer format, unwritable):
    /// `what` names the file or the server.
    #[error("{what}: {why}")]
    Unusable { what: String, why: String },
}

impl StoreError {
    /// An I/O error: full (by its kind, never its text) or failed.
    pub fn io(e: std::io::Error) -> StoreError {
        use std::io::ErrorKind as K;
        match e.kind() {
            K::StorageFull | K::QuotaExceeded | K::FileTooLarge => StoreError::Full(Arc::new(e)),
            _ => StoreError::Io(Arc::new(e)),
        }
    }

    /// A NATS error of any of the client's kinds.
    pub fn nats(e: impl std::error::Error + Send + Sync + 'static) -> StoreError {
        StoreError::Nats(Arc::new(e))
    }

    /// The store cannot be used; `what` names the file or server.
    pub fn unusable(what: impl std::fmt::Display, why: impl std::fmt::Display) -> StoreError {
        StoreError::Unusable { what: what.to_string(), why: why.to_string() }
    }

    /// Whether it is the disk being full.
    pub fn is_full(&self) -> bool {
        matches!(self, StoreError::Full(_))
    }

    /// A write refused, not made, because the store stopped after `cause`.
    pub fn stopped(cause: StoreError) -> StoreError {
        match cause {
            e @ StoreError::Stopped(_) => e,
            cause => StoreError::Stopped(Box::new(cause)),
        }
    }

    /// `cause` met a write of `id` after it was handed over: whether it is
    /// stored is not known.
    pub fn unconfirmed(id: &str, cause: StoreError) -> StoreError {
        match cause {
            e @ StoreError::Unconfirmed { .. } => e,
            cause => StoreError::Unconfirmed { id: id.to_string(), cause: Box::new(cause) },
        }
    }

    /// The reply to a write of `id` never came: the store stopped (or its
    /// writer did) with the write in its hands.
    pub fn dropped(id: &str) -> StoreError {
        StoreError::unconfirmed(id, StoreError::Closing)
    }

    /// Whether the write this error answers may be durable after all (the
    /// caller must not say "not applied").
    pub fn is_unconfirmed(&self) -> bool {
        matches!(self, StoreError::Unconfirmed { .. })
    }
}

impl From<::redb::Error> for StoreError {
    /// redb's I/O errors are told apart by their kind, like any other.
    fn from(e: ::redb::Error) -> StoreError {
        match e {
            ::redb::Error::Io(io) => StoreError::io(io),
            other => StoreError::Database(Arc::new(other)),
        }
    }
}

/// Every redb error type converts through [`redb::Error`].
macro_rules! from_redb {
    ($($t:ty),*) => {$(
        impl From<$t> for StoreError {
            fn from(e: $t) -> StoreError {
                StoreError::from(::redb::Error::from(e))
            }
        }
    )*};
}
from_redb!(
    ::redb::StorageError,
    ::redb::TableError,
    ::redb::TransactionError,
    ::redb::CommitError,
    ::redb::DatabaseError,
    ::redb::SetDurabilityError
);

impl From<std::io::Error> for StoreError {
    fn from(e: std::io::Error) -> StoreError {
        StoreError::io(e)
    }
}

impl From<clay_core::ClayError> for StoreError {
    fn from(e: clay_core::ClayError) -> StoreError {
        StoreError::Encode(Arc::new(e))
    }
}

/// The outcome of an append, delivered later ([`Store::append_async`]).
pub type Appended = tokio::sync::oneshot::Receiver<Result<(), StoreError>>;

/// Where sessions are kept. The actor calls it from its own thread; every
/// call is blocking and returns once the data is durable.
pub trait Store: Send + Sync + 'static {
    /// Stores a new session whose initial state is `initial` at `step`.
    fn create(&self, record: &SessionRecord, initial: &Scene, step: u64) -> Result<(), StoreError>;
    /// Stores operations with consecutive seqs. Appending seq `s` discards
    /// whatever is stored from `s` on and the undo mark (a new operation
    /// after an undo discards the redo branch).
    fn append(&self, id: &str, entries: Vec<LogEntry>) -> Result<(), StoreError>;
    /// [`Store::append`] without waiting: the result comes on the receiver,
    /// so that a session can apply its next batch while this one commits.
    /// Appends of one session are committed in the order they are made; an
    /// append that does not follow the last committed one of its session
    /// (`seq` past last + 1, after a failed commit) is refused, so the log
    /// never has a hole.
    fn append_async(&self, id: &str, entries: Vec<LogEntry>) -> Appended {
        let (tx, rx) = tokio::sync::oneshot::channel();
        let _ = tx.send(self.append(id, entries));
        rx
    }
    /// Stores `scene`, cut at `cut` (a cut later in a run only as the
    /// session stops: no later operation applied). It replaces a snapshot of
    /// the same seq. What replays operations `keep_from..` must stay; older
    /// snapshots and log entries may go.
    fn snapshot(&self, id: &str, cut: Cut, scene: &Scene, keep_from: u64) -> Result<(), StoreError>;
    /// Marks the operations from seq `from` on as undone (`None`: none).
    fn set_undone(&self, id: &str, from: Option<u64>) -> Result<(), StoreError>;
    fn delete(&self, id: &str) -> Result<(), StoreError>;
    /// Every stored session; one that cannot be read comes back as its id
    /// and the reason, without stopping the others.
    fn load(&self) -> Result<Vec<Loaded>, StoreError>;
    /// One stored session as [`Store::load`] gives it (`None`: not stored):
    /// what a hibernated session wakes from.
    fn load_one(&self, id: &str) -> Result<Option<Loaded>, StoreError>;
    /// Every stored session's record, newest cut and last use, without
    /// reading states or logs: what a server starts with when sessions
    /// come back only when called, and what expiry looks at.
    fn list_stored(&self) -> Result<Vec<Listed>, StoreError>;
    /// Records when sessions were last used (Unix ms), for expiry after a
    /// restart. Rows of sessions no longer stored are not written.
    fn touch(&self, used: &[(String, u64)]) -> Result<(), StoreError>;
}

impl std::fmt::Debug for dyn Store {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Store")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_disk_is_told_by_the_error_kind_not_its_text() {
        use std::io::{Error, ErrorKind};
        for kind in [ErrorKind::StorageFull, ErrorKind::QuotaExceeded, ErrorKind::FileTooLarge] {
            assert!(StoreError::io(Error::from(kind)).is_full(), "{kind:?}");
            assert!(StoreError::from(::redb::Error::Io(Error::from(kind))).is_full(), "{kind:?} through redb");
        }
        // The words alone are not enough.
        let lookalike = Error::other("No space left on device (os error 28)");
        assert!(!StoreError::io(lookalike).is_full());
        assert!(!StoreError::io(Error::from(ErrorKind::PermissionDenied)).is_full());
        // ENOSPC from the OS is StorageFull.
        assert!(StoreError::io(Error::from_raw_os_error(28)).is_full());
        assert!(StoreError::io(Error::from_raw_os_error(27)).is_full());
    }
}
