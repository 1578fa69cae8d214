//! Why a session's actor stops: what it cannot go on from. The session is
//! then marked failed, with this as its reason.

use clay_engine::EngineError;

/// Why an actor stopped and its session failed.
#[derive(Debug, thiserror::Error)]
pub enum Fatal {
    #[error("the engine failed: {0}")]
    Engine(#[source] EngineError),
    #[error("cannot {doing}: {source}")]
    RollBack {
        doing: &'static str,
        #[source]
        source: EngineError,
    },
    #[error("redoing operation {seq}: {source}")]
    Redo {
        seq: u64,
        #[source]
        source: EngineError,
    },
    #[error("operation {seq} is at step {step}, before the state it follows (step {at})")]
    StepBehind { seq: u64, step: u64, at: u64 },
    #[error("no record of the run operation {0} found")]
    NoRun(u64),
    #[error("the session's actor panicked: {0}")]
    Panicked(String),
}

/// What a caught panic says.
pub(super) fn panic_message(e: &(dyn std::any::Any + Send)) -> String {
    e.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| e.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}
