//! The paper's experiments (SPEC §6), as `clay scenario` runs them: one
//! rule at a time, on the engine's pool, with the GIL released.

use clay_core::defaults;
use clay_core::scenario::{ScenarioConfig, ScenarioKind, interior_density_stats, run_scenario};
use clay_engine::{Pool, PoolConfig};
use pyo3::prelude::*;
use pyo3::types::PyList;

use crate::args::{self, engine_error, u32_arg, u64_arg, usize_arg, value_error};
use crate::lattice::Lattice;

/// What one scenario run gave: the row of `clay scenario`'s table (the
/// paper's figure 6), the steps to stability after each unit move, and
/// the final lattice with its plates.
#[pyclass(module = "clay", frozen, get_all)]
pub struct ScenarioResult {
    pub name: String,
    pub rule: String,
    pub size: usize,
    pub threshold: u32,
    /// Unit moves done (until the plan ran out or a move was refused).
    pub unit_moves: u64,
    pub steps_per_move: Vec<u64>,
    pub total_steps: u64,
    pub max_steps_per_move: u64,
    /// Runs that hit `max_steps` before stabilizing.
    pub capped_runs: u64,
    /// Why the experiment ended early, if a move was refused.
    pub refused: Option<String>,
    pub wall_seconds: f64,
    /// Density statistics of the clay cells (SPEC §6).
    pub mean: f64,
    pub cv: f64,
    pub cv_inner: f64,
    pub at_threshold: f64,
    pub lattice: Py<Lattice>,
}

#[pymethods]
impl ScenarioResult {
    fn __repr__(&self) -> String {
        format!(
            "clay.ScenarioResult(name={:?}, rule={:?}, size={}, unit_moves={}, total_steps={}, max_steps_per_move={}, capped_runs={}, mean={:.2}, cv={:.4})",
            self.name,
            self.rule,
            self.size,
            self.unit_moves,
            self.total_steps,
            self.max_steps_per_move,
            self.capped_runs,
            self.mean,
            self.cv
        )
    }
}

fn kind_and_size(name: &str, size: Option<&Bound<'_, PyAny>>) -> PyResult<(ScenarioKind, usize)> {
    let kind: ScenarioKind = name.parse().map_err(value_error)?;
    Ok((kind, args::opt(size, kind.default_size(), |v| usize_arg("size", v))?))
}

/// Runs scenario `name` (press2d, cube-small-plate, cube-big-plate,
/// cube-two-plates) for one rule, as `clay scenario NAME --rule RULE` does.
#[pyfunction]
#[pyo3(signature = (name, rule=None, size=None, threshold=None, m0=None, alpha=None, seed=None, max_steps=None, threads=None), text_signature = "(name, rule='prorata', size=None, threshold=100, m0=50, alpha=0.5, seed=0, max_steps=100000, threads=1)")]
#[allow(clippy::too_many_arguments)]
pub fn scenario(
    py: Python<'_>,
    name: &str,
    rule: Option<&Bound<'_, PyAny>>,
    size: Option<&Bound<'_, PyAny>>,
    threshold: Option<&Bound<'_, PyAny>>,
    m0: Option<&Bound<'_, PyAny>>,
    alpha: Option<&Bound<'_, PyAny>>,
    seed: Option<&Bound<'_, PyAny>>,
    max_steps: Option<&Bound<'_, PyAny>>,
    threads: Option<&Bound<'_, PyAny>>,
) -> PyResult<ScenarioResult> {
    let (kind, size) = kind_and_size(name, size)?;
    let params = args::params(rule, threshold, alpha, seed)?;
    let mut cfg = ScenarioConfig::new(kind, params.rule);
    cfg.size = size;
    cfg.params = params;
    cfg.m0 = args::opt(m0, defaults::M0, |v| u32_arg("m0", v))?;
    cfg.max_steps = args::opt(max_steps, defaults::MAX_STEPS, |v| u64_arg("max_steps", v))?;
    if cfg.max_steps == 0 {
        return Err(value_error("invalid parameter `max-steps`: must be at least 1"));
    }
    let threads = args::opt(threads, 1, |v| usize_arg("threads", v))?;
    let mut pool = Pool::new(PoolConfig::new(threads)).map_err(engine_error)?;
    let report = py.detach(|| run_scenario(&cfg, &mut pool, |_, _| {})).map_err(value_error)?;
    let t = cfg.params.threshold;
    Ok(ScenarioResult {
        name: kind.name().to_owned(),
        rule: cfg.params.rule.name().to_owned(),
        size,
        threshold: t,
        unit_moves: report.unit_moves,
        max_steps_per_move: report.max_steps_per_move(),
        steps_per_move: report.steps_per_move.clone(),
        total_steps: report.total_steps,
        capped_runs: report.capped_runs,
        refused: report.refused.clone(),
        wall_seconds: report.wall.as_secs_f64(),
        mean: report.stats.mean,
        cv: report.stats.cv,
        cv_inner: interior_density_stats(report.final_scene.lattice(), t).cv,
        at_threshold: report.stats.at_threshold,
        lattice: Py::new(py, Lattice::from_scene(report.final_scene))?,
    })
}

/// Scenario `name`'s initial lattice (clay and plates) and the unit moves
/// it will try, in order: `(lattice, [(tool, axis, positive), …])`, for
/// driving the experiment by hand (`lattice.unit_move(*m)`, then
/// `lattice.stabilize(…)`).
#[pyfunction]
#[pyo3(signature = (name, size=None, m0=None), text_signature = "(name, size=None, m0=50)")]
pub fn scenario_setup<'py>(
    py: Python<'py>,
    name: &str,
    size: Option<&Bound<'py, PyAny>>,
    m0: Option<&Bound<'py, PyAny>>,
) -> PyResult<(Lattice, Bound<'py, PyList>)> {
    let (kind, size) = kind_and_size(name, size)?;
    let mut cfg = ScenarioConfig::new(kind, clay_core::Rule::Prorata);
    cfg.size = size;
    cfg.m0 = args::opt(m0, defaults::M0, |v| u32_arg("m0", v))?;
    let setup = clay_core::scenario::setup(&cfg).map_err(value_error)?;
    let moves = PyList::empty(py);
    for (tool, dir) in &setup.moves {
        moves.append((tool.0, dir.axis.index(), dir.positive))?;
    }
    Ok((Lattice::from_scene(setup.scene), moves))
}
