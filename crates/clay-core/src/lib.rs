//! The clay automaton of `docs/SPEC.md`, exact to the last integer. (SPEC §N,
//! here and in every crate of the workspace, is that file's section N.)
//!
//! Clay lives on a 2D or 3D lattice of `u32` masses; tools push it around;
//! a cellular automaton on the Margolus neighbourhood spreads the overload by
//! one of four redistribution rules until the lattice is stable.
//!
//! This crate knows nothing of threads, async runtimes or protobuf: it is
//! the arithmetic, the geometry and the file format, and every other crate
//! (the threaded engine, the server, the command line) is built on it.
//!
//! # Layout
//! - [`lattice`]: sizes, indexing, the mass and owner arrays (SPEC §1).
//! - [`rule`]: the four rules, alpha in Q16, parameters, `splitmix64`, the
//!   small-threshold bound ([`rule::SMALL_THRESHOLD`]).
//! - [`defaults`]: SPEC §6 and §7's defaults (T, m0, the step cap, alpha, seed).
//! - `kernel`: the four rules' arithmetic on Margolus blocks (SPEC §2),
//!   written once, generic in the lane type it computes in.
//! - `lanes`: it on eight blocks at once, one per SIMD lane (dense 2D and 3D lattices).
//! - `simd`: the lanes' 8×u32 vector types (AVX-512 or AVX2, chosen at run
//!   time by [`lanes_in_use`], or plain arrays); the crate's only `unsafe`.
//! - `block`: it on one block (lone blocks, and thresholds the lanes cannot take).
//! - [`activity`]: which block lines are known quiet, kept between steps.
//! - [`step`]: steps over whole lattices or layer ranges; run-until-stable (SPEC §3).
//! - [`tool`]: shapes, tools, unit moves, strokes, deposit and carve (SPEC §4).
//! - [`history`]: a session's replayable record (SPEC §4).
//! - [`scenario`]: the paper's experiments and density statistics (SPEC §6).
//! - [`npz`]: state files (SPEC §1).

pub mod activity;
mod block;
pub mod defaults;
pub mod error;
pub mod history;
mod kernel;
mod lanes;
pub mod lattice;
pub mod npz;
pub mod rule;
pub mod scenario;
mod simd;
pub mod step;
pub mod tool;

pub use error::{ClayError, Result};
pub use lattice::{Dims, Lattice};
pub use rule::{AlphaQ16, Params, Rule};
pub use simd::{LANES_ENV, LaneKind, lanes_in_use};
pub use step::{Automaton, Sequential, Stabilization};
pub use tool::{Axis, Direction, OpOutcome, Operation, Scene, Shape, ToolId};
