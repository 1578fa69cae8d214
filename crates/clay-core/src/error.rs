//! The one error type of the core: every refusal names what is wrong.

use thiserror::Error;

/// Why the core refused an input or an operation. A refused operation leaves
/// the state exactly as it was (SPEC §5.4).
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ClayError {
    #[error("invalid lattice size: {0}")]
    Size(String),
    #[error("invalid parameter `{name}`: {reason}")]
    Param { name: &'static str, reason: String },
    #[error("total mass {total} exceeds the u32 limit of 4294967295")]
    MassOverflow { total: u64 },
    #[error("obstacle cell at {coords:?} holds mass {mass}; obstacle cells must be empty")]
    ObstacleWithMass { coords: [usize; 3], mass: u32 },
    /// A state file's array is wrong; `over_limit`: it is well formed but
    /// larger than the reader's cell limit (a resource limit, not a bad
    /// file).
    #[error("state file: array `{array}`: {reason}")]
    StateArray { array: &'static str, reason: String, over_limit: bool },
    #[error("state file: {0}")]
    StateFile(String),
    #[error("tool refused: {0}")]
    Tool(String),
    #[error("automaton failed: {0}")]
    Automaton(String),
    #[error("unknown scenario `{0}` (known: press2d, cube-small-plate, cube-big-plate, cube-two-plates)")]
    UnknownScenario(String),
}

impl ClayError {
    pub(crate) fn param(name: &'static str, reason: impl Into<String>) -> Self {
        ClayError::Param { name, reason: reason.into() }
    }
    pub(crate) fn tool(reason: impl Into<String>) -> Self {
        ClayError::Tool(reason.into())
    }
}

pub type Result<T, E = ClayError> = std::result::Result<T, E>;
