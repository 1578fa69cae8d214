//! The defaults of SPEC §6 and §7, named once, for every crate's
//! parameters (command-line defaults, the server's, the scenarios'):
//! where the paper gives no number, these are the ones the spec decides.

/// The threshold `T` of the paper's experiments (SPEC §6).
pub const THRESHOLD: u32 = 100;

/// The mass of every clay cell at the start of an experiment (SPEC §6).
pub const M0: u32 = 50;

/// The cap of a run to stability (SPEC §6's experiments, `clay stabilize
/// --max-steps`, SPEC §7).
pub const MAX_STEPS: u64 = 100_000;

/// Arata's alpha when none is given (SPEC §6, §7); `AlphaQ16::default()`
/// is its Q16 form.
pub const ALPHA: f64 = 0.5;

/// The seed when none is given (SPEC §6, §7).
pub const SEED: u64 = 0;
