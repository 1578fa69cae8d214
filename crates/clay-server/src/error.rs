//! The service's errors, mapped to gRPC status codes in one place.

use thiserror::Error;
use tonic::{Code, Status};

#[derive(Debug, Error)]
pub enum ServiceError {
    #[error("{0}")]
    InvalidArgument(String),
    #[error("no session `{0}`")]
    NotFound(String),
    #[error("{0}")]
    Unauthenticated(String),
    #[error("{0}")]
    PermissionDenied(String),
    #[error("{0}")]
    ResourceExhausted(String),
    #[error("the server is draining")]
    Unavailable,
    #[error("{0}")]
    Internal(String),
}

impl ServiceError {
    pub fn invalid(field: &str, why: impl std::fmt::Display) -> ServiceError {
        ServiceError::InvalidArgument(format!("`{field}`: {why}"))
    }
}

impl From<ServiceError> for Status {
    fn from(e: ServiceError) -> Status {
        let code = match &e {
            ServiceError::InvalidArgument(_) => Code::InvalidArgument,
            ServiceError::NotFound(_) => Code::NotFound,
            ServiceError::Unauthenticated(_) => Code::Unauthenticated,
            ServiceError::PermissionDenied(_) => Code::PermissionDenied,
            ServiceError::ResourceExhausted(_) => Code::ResourceExhausted,
            ServiceError::Unavailable => Code::Unavailable,
            ServiceError::Internal(_) => Code::Internal,
        };
        Status::new(code, e.to_string())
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
