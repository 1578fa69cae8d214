//! The service's errors: what a call can fail with, whatever layer it
//! failed in. One enum, each variant meaning one gRPC status code; the
//! mapping to codes is `grpc::status`, in one place (the table is also in
//! ARCHITECTURE.md):
//!
//! | kind                                  | code                |
//! |---------------------------------------|---------------------|
//! | invalid input                         | INVALID_ARGUMENT    |
//! | over a limit (incl. too-large upload) | RESOURCE_EXHAUSTED  |
//! | over a creator's quota                | RESOURCE_EXHAUSTED, `grpc-retry-pushback-ms` where waiting helps; QuotaFailure, RetryInfo details |
//! | no such session (or deleted)          | NOT_FOUND           |
//! | missing or unknown token              | UNAUTHENTICATED     |
//! | viewer token on an owner call         | PERMISSION_DENIED   |
//! | nothing to undo / redo, beyond history | FAILED_PRECONDITION |
//! | shutting down                         | UNAVAILABLE         |
//! | the session is held by another replica| UNAVAILABLE, `x-clay-holder: ADDR` |
//! | the store cannot write (not full)     | UNAVAILABLE         |
//! | the store did not confirm a write     | UNAVAILABLE         |
//! | this replica lost the session's lease | UNAVAILABLE, `x-clay-holder: ADDR` if known |
//! | the store is full                     | RESOURCE_EXHAUSTED  |
//! | the session failed                    | INTERNAL            |
//! | internal                              | INTERNAL            |
//!
//! Refused tool operations are not errors: they are acknowledged as refused,
//! with the reason, and change nothing.
//!
//! A message never claims more than the code knows: "not applied" only
//! where the store proves the command is not durable (`NotStored`), "may
//! have been applied" where it cannot tell (`Unconfirmed`).
//!
//! Errors of the layers below (the store, the engine, the core) convert
//! here by their variants, never by their text, and keep their cause as
//! the source.

use thiserror::Error;

use crate::store::StoreError;
use crate::store::jetstream::leases::TakeError;

#[derive(Debug, Error)]
pub enum ServiceError {
    #[error("{0}")]
    InvalidArgument(String),
    #[error("no session `{0}`")]
    NotFound(String),
    #[error("session `{0}` was deleted")]
    Deleted(String),
    #[error("{0}")]
    Unauthenticated(String),
    #[error("{0}")]
    PermissionDenied(String),
    #[error("{0}")]
    ResourceExhausted(String),
    /// A creator's quota (`--quota-*`) refuses the call: what was exceeded,
    /// and when a retry can pass (`None`: not by waiting, e.g. sessions
    /// held, until some are deleted).
    #[error("{0}")]
    Quota(#[from] crate::quota::Exceeded),
    /// The session is not in a state that allows the call (undo with
    /// nothing to undo, a fork of an undone operation).
    #[error("{0}")]
    FailedPrecondition(String),
    #[error("the server is shutting down")]
    Unavailable,
    /// Another replica steps the session (`--store nats://…`): retry there.
    #[error("the session is held by the replica at {holder}; retry there")]
    Held { holder: String },
    /// This replica lost the session's lease (paused or cut off past it,
    /// or fenced by a takeover): its copy stopped. `holder`: who holds the
    /// lease now, if anyone.
    #[error(
        "this replica lost the lease of session `{id}`{}",
        match holder {
            Some(h) => format!("; the replica at {h} holds it now: retry there"),
            None => "; no replica holds it now: retry (the next call takes it over)".to_string(),
        }
    )]
    LeaseLost { id: String, holder: Option<String> },
    /// The store refused to make a command durable, and it is known not to
    /// be (it was refused before it was written, or the log proves it
    /// never lands): it was not applied.
    #[error("not stored, not applied: {0}")]
    NotStored(#[source] StoreError),
    /// The store was handed the command and failed before it confirmed
    /// it: whether it was applied is not known until the log is read.
    #[error(
        "not confirmed, so it may have been applied or not: {0}; a command sent again with the same idempotency \
         key is applied once, and ListHistory shows whether one without a key landed (by its command id)"
    )]
    Unconfirmed(#[source] StoreError),
    /// The store is full: the command was not applied.
    #[error("not stored, not applied: {0}")]
    StoreFull(#[source] StoreError),
    /// What the store holds of a session cannot be read.
    #[error("{0}")]
    StoreCorrupt(#[source] StoreError),
    /// A takeover met a lease or a log that kept changing under it, or a
    /// lease it cannot read: nothing was applied; retry.
    #[error("{0}; retry")]
    Contended(#[source] TakeError),
    #[error("session `{id}` failed: {why}")]
    SessionFailed { id: String, why: String },
    /// A lower layer failed in a way the caller cannot fix (a stored
    /// session that does not replay); its error is the source.
    #[error("{0}")]
    Cause(#[source] Box<dyn std::error::Error + Send + Sync>),
    /// The engine failed (not for bad input).
    #[error("{0}")]
    Engine(#[source] clay_engine::EngineError),
    #[error("{0}")]
    Internal(String),
}

impl ServiceError {
    pub fn invalid(field: &str, why: impl std::fmt::Display) -> ServiceError {
        ServiceError::InvalidArgument(format!("`{field}`: {why}"))
    }

    /// The replica a client should send the call to instead, where the
    /// error knows it (`x-clay-holder`).
    pub fn holder(&self) -> Option<&str> {
        match self {
            ServiceError::Held { holder } => Some(holder),
            ServiceError::LeaseLost { holder, .. } => holder.as_deref(),
            ServiceError::NotStored(StoreError::TakenOver { holder, .. } | StoreError::NotHeld { holder, .. }) => {
                holder.as_deref()
            }
            // Never an unconfirmed write, even one fenced after a part of
            // it landed: clients read a holder as "refused, not applied,
            // send it there" (clay-client's `Repeat::OnlyIfRefused`).
            _ => None,
        }
    }
}

impl From<StoreError> for ServiceError {
    fn from(e: StoreError) -> ServiceError {
        match e {
            e @ StoreError::Full(_) => ServiceError::StoreFull(e),
            e @ StoreError::Corrupt(_) => ServiceError::StoreCorrupt(e),
            e @ StoreError::Unconfirmed { .. } => ServiceError::Unconfirmed(e),
            e => ServiceError::NotStored(e),
        }
    }
}

impl From<TakeError> for ServiceError {
    fn from(e: TakeError) -> ServiceError {
        match e {
            TakeError::NotFound(id) => ServiceError::NotFound(id),
            TakeError::Held(holder) => ServiceError::Held { holder },
            e @ (TakeError::Contended(_) | TakeError::MovedOn(_) | TakeError::Unreadable(_)) => {
                ServiceError::Contended(e)
            }
            TakeError::Store(e) => e.into(),
        }
    }
}

impl From<clay_core::ClayError> for ServiceError {
    fn from(e: clay_core::ClayError) -> ServiceError {
        ServiceError::InvalidArgument(e.to_string())
    }
}

impl From<clay_engine::EngineError> for ServiceError {
    fn from(e: clay_engine::EngineError) -> ServiceError {
        match e {
            clay_engine::EngineError::Param { .. } | clay_engine::EngineError::Clay(_) => {
                ServiceError::InvalidArgument(e.to_string())
            }
            other => ServiceError::Engine(other),
        }
    }
}
