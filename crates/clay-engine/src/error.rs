//! The engine's errors.

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum EngineError {
    #[error("invalid parameter `{name}`: {reason}")]
    Param { name: &'static str, reason: String },
    #[error("worker {worker} failed at step {step}: {message}")]
    WorkerPanicked { worker: usize, step: u64, message: String },
    #[error("the engine is unusable after an earlier worker failure ({0}); its state is the last consistent one")]
    Poisoned(String),
    #[error(transparent)]
    Clay(#[from] clay_core::ClayError),
}

impl EngineError {
    pub(crate) fn param(name: &'static str, reason: impl Into<String>) -> Self {
        EngineError::Param { name, reason: reason.into() }
    }
}

pub type Result<T, E = EngineError> = std::result::Result<T, E>;
