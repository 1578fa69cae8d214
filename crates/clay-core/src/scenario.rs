//! The paper's experiments (SPEC §6) and the density statistics they report.

use std::str::FromStr;
use std::time::{Duration, Instant};

use crate::defaults;
use crate::error::{ClayError, Result};
use crate::lattice::{Dims, Lattice};
use crate::rule::{Params, Rule};
use crate::step::{Activity, Automaton};
use crate::tool::{Direction, Scene, Shape, ToolId};

/// A named experiment of SPEC §6.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ScenarioKind {
    Press2d,
    CubeSmallPlate,
    CubeBigPlate,
    CubeTwoPlates,
}

impl ScenarioKind {
    pub const ALL: [ScenarioKind; 4] =
        [ScenarioKind::Press2d, ScenarioKind::CubeSmallPlate, ScenarioKind::CubeBigPlate, ScenarioKind::CubeTwoPlates];

    pub fn name(self) -> &'static str {
        match self {
            ScenarioKind::Press2d => "press2d",
            ScenarioKind::CubeSmallPlate => "cube-small-plate",
            ScenarioKind::CubeBigPlate => "cube-big-plate",
            ScenarioKind::CubeTwoPlates => "cube-two-plates",
        }
    }
    /// SPEC §6's default size N.
    pub fn default_size(self) -> usize {
        if self == ScenarioKind::Press2d { 256 } else { 96 }
    }
    pub fn is_3d(self) -> bool {
        self != ScenarioKind::Press2d
    }
}

impl FromStr for ScenarioKind {
    type Err = ClayError;
    fn from_str(s: &str) -> Result<Self> {
        ScenarioKind::ALL.into_iter().find(|k| k.name() == s).ok_or_else(|| ClayError::UnknownScenario(s.to_string()))
    }
}

/// The smallest N a scenario accepts: below it the clay or the plates vanish
/// under integer division.
pub const MIN_SCENARIO_SIZE: usize = 8;

/// A scenario with all its parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ScenarioConfig {
    pub kind: ScenarioKind,
    pub size: usize,
    pub params: Params,
    /// Mass of every clay cell at the start.
    pub m0: u32,
    /// Cap of each run to stability.
    pub max_steps: u64,
}

impl ScenarioConfig {
    /// SPEC §6's defaults: T = 100, m0 = 50, alpha 0.5, seed 0, cap 100 000.
    pub fn new(kind: ScenarioKind, rule: Rule) -> ScenarioConfig {
        let params = Params::new(rule, defaults::THRESHOLD);
        ScenarioConfig { kind, size: kind.default_size(), params, m0: defaults::M0, max_steps: defaults::MAX_STEPS }
    }
}

/// The initial scene of a scenario and the unit moves it will try, in order.
#[derive(Clone, Debug)]
pub struct ScenarioSetup {
    pub scene: Scene,
    pub moves: Vec<(ToolId, Direction)>,
}

/// The plate tools of the scenarios.
pub const TOP_PLATE: ToolId = ToolId(0);
pub const BOTTOM_PLATE: ToolId = ToolId(1);

/// Builds the initial scene (SPEC §6).
pub fn setup(cfg: &ScenarioConfig) -> Result<ScenarioSetup> {
    let n = cfg.size;
    if n < MIN_SCENARIO_SIZE {
        return Err(ClayError::param("size", format!("{n} is below the scenario minimum of {MIN_SCENARIO_SIZE}")));
    }
    let c = |v: usize| v as i64;
    match cfg.kind {
        ScenarioKind::Press2d => {
            let dims = Dims::new2(n, n)?;
            let (w, h) = (n / 3, n / 2);
            let left = (n - w) / 2;
            let mut scene = Scene::new(Lattice::new(dims));
            scene.deposit(&Shape::Box { min: [c(left), 0, 0], size: [w as u64, h as u64, 1] }, cfg.m0)?;
            let widen = n / 4;
            let plate = Shape::Box { min: [c(left) - c(widen), c(h), 0], size: [(w + 2 * widen) as u64, 2, 1] };
            scene.place(TOP_PLATE, plate)?;
            Ok(ScenarioSetup { scene, moves: vec![(TOP_PLATE, Direction::DOWN_2D); n / 4] })
        }
        ScenarioKind::CubeSmallPlate | ScenarioKind::CubeBigPlate | ScenarioKind::CubeTwoPlates => {
            let dims = Dims::new3(n, n, n)?;
            let side = n / 3;
            let left = c((n - side) / 2);
            let floor = if cfg.kind == ScenarioKind::CubeTwoPlates { c((n - side) / 2) } else { 0 };
            let mut scene = Scene::new(Lattice::new(dims));
            let s = side as u64;
            scene.deposit(&Shape::Box { min: [left, left, floor], size: [s, s, s] }, cfg.m0)?;
            let top = floor + c(side);
            let (pmin, pside) = if cfg.kind == ScenarioKind::CubeSmallPlate {
                (c((n - n / 8) / 2), (n / 8) as u64)
            } else {
                (left - c(n / 4), (side + 2 * (n / 4)) as u64)
            };
            let plate = |z: i64| Shape::Box { min: [pmin, pmin, z], size: [pside, pside, 2] };
            scene.place(TOP_PLATE, plate(top))?;
            let moves = if cfg.kind == ScenarioKind::CubeTwoPlates {
                scene.place(BOTTOM_PLATE, plate(floor - 2))?;
                (0..n / 8).flat_map(|_| [(TOP_PLATE, Direction::DOWN_3D), (BOTTOM_PLATE, Direction::UP_3D)]).collect()
            } else {
                vec![(TOP_PLATE, Direction::DOWN_3D); n / 4]
            };
            Ok(ScenarioSetup { scene, moves })
        }
    }
}

/// Mean, coefficient of variation and the fraction at exactly T, over a set
/// of clay cells.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DensityStats {
    pub cells: u64,
    pub mean: f64,
    pub cv: f64,
    pub at_threshold: f64,
}

impl DensityStats {
    fn from_masses(masses: impl Iterator<Item = u32>, t: u32) -> DensityStats {
        let (mut n, mut sum, mut sum2, mut at_t) = (0u64, 0f64, 0f64, 0u64);
        for m in masses {
            n += 1;
            sum += m as f64;
            sum2 += (m as f64) * (m as f64);
            at_t += (m == t) as u64;
        }
        if n == 0 {
            return DensityStats { cells: 0, mean: 0.0, cv: 0.0, at_threshold: 0.0 };
        }
        let mean = sum / n as f64;
        let var = (sum2 / n as f64 - mean * mean).max(0.0);
        DensityStats { cells: n, mean, cv: var.sqrt() / mean, at_threshold: at_t as f64 / n as f64 }
    }
}

/// Statistics over the clay: every cell that holds mass.
pub fn density_stats(lattice: &Lattice, t: u32) -> DensityStats {
    DensityStats::from_masses(lattice.mass().iter().copied().filter(|&m| m > 0), t)
}

/// Statistics over the interior of the clay: cells with mass whose every
/// axis neighbour inside the lattice holds mass too (the surface, where
/// clay thins out to nothing, is left out).
pub fn interior_density_stats(lattice: &Lattice, t: u32) -> DensityStats {
    let dims = lattice.dims();
    let mass = lattice.mass();
    let interior = (0..mass.len()).filter(|&i| {
        if mass[i] == 0 {
            return false;
        }
        let c = dims.coords(i);
        let p = [c[0] as i64, c[1] as i64, c[2] as i64];
        (0..dims.rank()).all(|a| {
            [-1i64, 1].into_iter().all(|d| {
                let mut q = p;
                q[a] += d;
                dims.index_of(q).is_none_or(|j| mass[j] > 0)
            })
        })
    });
    DensityStats::from_masses(interior.map(|i| mass[i]), t)
}

/// The outcome of one scenario run.
#[derive(Clone, Debug)]
pub struct ScenarioReport {
    pub config: ScenarioConfig,
    /// Unit moves done (until the plan ran out or a move was refused).
    pub unit_moves: u64,
    /// Why the experiment ended early, if a move was refused.
    pub refused: Option<String>,
    /// Steps run to stability after each unit move, in order.
    pub steps_per_move: Vec<u64>,
    /// How many of those runs hit the cap instead of stabilizing.
    pub capped_runs: u64,
    pub total_steps: u64,
    pub wall: Duration,
    pub stats: DensityStats,
    pub final_scene: Scene,
}

impl ScenarioReport {
    pub fn max_steps_per_move(&self) -> u64 {
        self.steps_per_move.iter().copied().max().unwrap_or(0)
    }
}

/// Runs a scenario on an automaton. `progress(done, planned)` is called after
/// each unit move's run to stability.
pub fn run_scenario(
    cfg: &ScenarioConfig,
    automaton: &mut dyn Automaton,
    mut progress: impl FnMut(u64, u64),
) -> Result<ScenarioReport> {
    let ScenarioSetup { mut scene, moves } = setup(cfg)?;
    // Kept from run to run: a unit move wakes only the rows it wrote.
    let activity = Activity::new(&scene.lattice().dims());
    scene.take_touched();
    let start = Instant::now();
    let planned = moves.len() as u64;
    let mut step = 0u64;
    let mut steps_per_move = Vec::with_capacity(moves.len());
    let mut capped_runs = 0;
    let mut refused = None;
    for (tool, dir) in moves {
        if let Err(e) = scene.unit_move(tool, dir) {
            refused = Some(e.to_string());
            break;
        }
        if let Some((lo, hi)) = scene.take_touched() {
            activity.touch_span(lo, hi);
        }
        let run = automaton.stabilize_tracked(scene.lattice_mut(), &cfg.params, step, cfg.max_steps, &activity)?;
        step += run.steps;
        capped_runs += (!run.stable) as u64;
        steps_per_move.push(run.steps);
        progress(steps_per_move.len() as u64, planned);
    }
    let stats = density_stats(scene.lattice(), cfg.params.threshold);
    Ok(ScenarioReport {
        config: *cfg,
        unit_moves: steps_per_move.len() as u64,
        refused,
        steps_per_move,
        capped_runs,
        total_steps: step,
        wall: start.elapsed(),
        stats,
        final_scene: scene,
    })
}
