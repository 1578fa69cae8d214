//! `clay._clay`, the extension module behind `import clay`: the exact
//! automaton of `docs/SPEC.md` on NumPy arrays, and a client of `clayd`.
//!
//! - `args`: Python values into the core's parameters, refused as the CLI
//!   refuses them (`ValueError`, `TypeError`; never a panic).
//! - `views`: NumPy arrays that look into a lattice's own cells: the
//!   crate's only `unsafe`.
//! - `lattice`: `clay.Lattice` (a scene: cells and tools), its steps and
//!   runs on the engine's pool with the GIL released, state files.
//! - `shapes`: `clay.Box`, `clay.Sphere`, `clay.Cylinder`.
//! - `scenario`: the paper's experiments (`clay.scenario`).
//! - `client`: `clay.connect`: `clay-client` (routing, retries, keys,
//!   frames, exports) on a runtime of the module's own, calls released from
//!   the GIL and interruptible by Ctrl-C.
//!
//! The client wraps the Rust `clay-client` rather than grpcio stubs: the
//! retry and holder routing, the idempotency keys, the frame assembler and
//! the export reader then exist once, for the CLI, the tests and Python
//! alike (ARCHITECTURE.md, "python").

mod args;
mod client;
mod lattice;
mod scenario;
mod shapes;
mod views;

use pyo3::prelude::*;

#[pymodule]
fn _clay(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("THRESHOLD", clay_core::defaults::THRESHOLD)?;
    m.add("M0", clay_core::defaults::M0)?;
    m.add("MAX_STEPS", clay_core::defaults::MAX_STEPS)?;
    m.add("ALPHA", clay_core::defaults::ALPHA)?;
    m.add("SEED", clay_core::defaults::SEED)?;
    m.add("RULES", clay_core::Rule::ALL.map(|r| r.name()).to_vec())?;
    m.add_class::<lattice::Lattice>()?;
    m.add_class::<shapes::Box>()?;
    m.add_class::<shapes::Sphere>()?;
    m.add_class::<shapes::Cylinder>()?;
    m.add_class::<scenario::ScenarioResult>()?;
    m.add_function(wrap_pyfunction!(lattice::load_npz, m)?)?;
    m.add_function(wrap_pyfunction!(lattice::save_npz, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::scenario, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::scenario_setup, m)?)?;
    client::register(m)?;
    Ok(())
}
