//! The service's errors, mapped to gRPC status codes in one place (the table
//! is also in ARCHITECTURE.md):
//!
//! | kind                                  | code                |
//! |---------------------------------------|---------------------|
//! | invalid input                         | INVALID_ARGUMENT    |
//! | over a limit (incl. too-large upload) | RESOURCE_EXHAUSTED  |
//! | no such session (or deleted)          | NOT_FOUND           |
//! | missing or unknown token              | UNAUTHENTICATED     |
//! | viewer token on an owner call         | PERMISSION_DENIED   |
//! | nothing to undo / redo, beyond history | FAILED_PRECONDITION |
//! | shutting down                         | UNAVAILABLE         |
//! | the session is held by another replica| UNAVAILABLE, `x-clay-holder: ADDR` |
//! | the store cannot write (not full)     | UNAVAILABLE         |
//! | the store is full                     | RESOURCE_EXHAUSTED  |
//! | the session failed                    | INTERNAL            |
//! | internal                              | INTERNAL            |
//!
//! Refused tool operations are not errors: they are acknowledged as refused,
//! with the reason, and change nothing.

use thiserror::Error;
use tonic::{Code, Status};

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
    /// The session is not in a state that allows the call (undo with
    /// nothing to undo, a fork of an undone operation).
    #[error("{0}")]
    FailedPrecondition(String),
    #[error("the server is shutting down")]
    Unavailable,
    /// Another replica steps the session (`--store nats://…`): retry there.
    #[error("the session is held by the replica at {holder}; retry there")]
    Held { holder: String },
    /// The store could not make a command durable (it was not applied).
    #[error("not stored, not applied: {0}")]
    StoreUnavailable(String),
    #[error("session `{id}` failed: {why}")]
    SessionFailed { id: String, why: String },
    #[error("{0}")]
    Internal(String),
}

impl ServiceError {
    pub fn invalid(field: &str, why: impl std::fmt::Display) -> ServiceError {
        ServiceError::InvalidArgument(format!("`{field}`: {why}"))
    }

    pub fn code(&self) -> Code {
        match self {
            ServiceError::InvalidArgument(_) => Code::InvalidArgument,
            ServiceError::NotFound(_) | ServiceError::Deleted(_) => Code::NotFound,
            ServiceError::Unauthenticated(_) => Code::Unauthenticated,
            ServiceError::PermissionDenied(_) => Code::PermissionDenied,
            ServiceError::ResourceExhausted(_) => Code::ResourceExhausted,
            ServiceError::FailedPrecondition(_) => Code::FailedPrecondition,
            ServiceError::Unavailable | ServiceError::StoreUnavailable(_) | ServiceError::Held { .. } => {
                Code::Unavailable
            }
            ServiceError::SessionFailed { .. } | ServiceError::Internal(_) => Code::Internal,
        }
    }
}

impl From<ServiceError> for Status {
    fn from(e: ServiceError) -> Status {
        let mut status = Status::new(e.code(), e.to_string());
        if let ServiceError::Held { holder } = &e
            && let Ok(v) = holder.parse()
        {
            status.metadata_mut().insert("x-clay-holder", v);
        }
        status
    }
}

impl From<crate::store::StoreError> for ServiceError {
    fn from(e: crate::store::StoreError) -> ServiceError {
        match e {
            crate::store::StoreError::Full(why) => {
                ServiceError::ResourceExhausted(format!("not stored, not applied: {why}"))
            }
            other => ServiceError::StoreUnavailable(other.to_string()),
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
            other => ServiceError::Internal(other.to_string()),
        }
    }
}

/// tonic refuses a message over the size limit with OUT_OF_RANGE before the
/// handler sees it; by our table that is RESOURCE_EXHAUSTED (as in gRPC's
/// own implementations). Rewrites such a trailers-only response.
pub fn oversize_as_resource_exhausted<B>(mut response: http::Response<B>) -> http::Response<B> {
    let headers = response.headers_mut();
    let oversize = headers.get("grpc-status").is_some_and(|v| v == "11")
        && headers.get("grpc-message").is_some_and(|m| {
            // grpc-message is percent-encoded on the wire.
            m.to_str().is_ok_and(|m| m.replace("%20", " ").contains("message length too large"))
        });
    if oversize {
        headers.insert("grpc-status", http::HeaderValue::from_static("8"));
    }
    response
}
