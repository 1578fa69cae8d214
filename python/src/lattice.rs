//! `clay.Lattice`: a scene (cells and tools) of the core, its steps and
//! runs to stability on the engine's pool, its tool operations, and the
//! `.npz` state files the CLI reads and writes.

use std::path::PathBuf;

use clay_core::lattice::Dims;
use clay_core::tool::{Direction, OpOutcome, ToolId};
use clay_core::{Scene, Stabilization, npz};
use clay_engine::{Pool, PoolConfig, RunRequest};
use numpy::{PyArrayDyn, PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyTuple};

use crate::args::{self, engine_error, u64_arg, usize_arg, value_error};
use crate::shapes::{axis_arg, shape_arg};
use crate::views;

/// The most cells a state file may declare unless `max_cells` says
/// otherwise: the CLI's `--max-cells` default.
const DEFAULT_MAX_CELLS: usize = 1 << 28;

/// A lattice of clay: a `uint32` mass per cell, obstacles, and the tools on
/// it, in NumPy's axis order: `(ny, nx)` or `(nz, ny, nx)`.
///
/// `mass` is a writable view of the lattice's own cells (no copy); writes
/// are checked at the next step (obstacles empty, total within `uint32`).
/// `obstacle` is a read-only view of each cell's owner: 0 free, 1 wall,
/// 2 + k a cell of tool k. `step` and `stabilize` release the GIL: another
/// thread must not write `mass` while they run.
#[pyclass(module = "clay")]
pub struct Lattice {
    pub(crate) scene: Scene,
    /// The engine's workers and their count, kept between runs for the
    /// same `threads`.
    pool: Option<(usize, Pool)>,
}

impl Lattice {
    pub(crate) fn from_scene(scene: Scene) -> Lattice {
        Lattice { scene, pool: None }
    }

    /// Runs `req` on the pool for `threads` (`threads` as Python gave it;
    /// the pool is made on first use and kept for the same count), the
    /// cells checked first (a view may have written them), the GIL released.
    fn run(
        &mut self,
        py: Python<'_>,
        threads: Option<&Bound<'_, PyAny>>,
        req: RunRequest<'_>,
    ) -> PyResult<Stabilization> {
        let threads = args::opt(threads, 1, |v| usize_arg("threads", v))?;
        self.scene.lattice().validate().map_err(value_error)?;
        if self.pool.as_ref().map(|(p, _)| *p) != Some(threads) {
            self.pool = None;
            self.pool = Some((threads, Pool::new(PoolConfig::new(threads)).map_err(engine_error)?));
        }
        let (_, pool) = self.pool.as_mut().expect("just made");
        let lattice = self.scene.lattice_mut();
        py.detach(|| pool.run(lattice, req)).map_err(engine_error)
    }
}

/// `x` as a NumPy array (`numpy.asarray`).
fn asarray<'py>(x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    x.py().import("numpy")?.call_method1("asarray", (x,))
}

fn dtype_of(a: &Bound<'_, PyAny>) -> PyResult<(String, String)> {
    let d = a.getattr("dtype")?;
    Ok((d.getattr("kind")?.extract()?, d.getattr("name")?.extract()?))
}

/// The masses of `mass` (any integer array whose values fit `uint32`),
/// in C order whatever its strides, and its dims.
fn read_mass(mass: &Bound<'_, PyAny>) -> PyResult<(Dims, Vec<u32>)> {
    let a = asarray(mass)?;
    let (kind, name) = dtype_of(&a)?;
    if kind != "u" && kind != "i" {
        return Err(PyTypeError::new_err(format!(
            "array `mass`: must be a uint32 array of 2 or 3 dimensions, not dtype '{name}'"
        )));
    }
    let shape: Vec<usize> = a.getattr("shape")?.extract()?;
    if shape.len() != 2 && shape.len() != 3 {
        return Err(PyValueError::new_err(format!(
            "array `mass`: must be a uint32 array of 2 or 3 dimensions, not {} dimensions",
            shape.len()
        )));
    }
    let dims = Dims::from_numpy_shape(&shape).map_err(value_error)?;
    let a = if name != "uint32" {
        // Checked before the cast: a negative or too large mass is refused,
        // never wrapped.
        let low: i128 = a.call_method0("min")?.extract()?;
        let high: i128 = a.call_method0("max")?.extract()?;
        if low < 0 || high > u32::MAX as i128 {
            let bad = if low < 0 { low } else { high };
            return Err(PyValueError::new_err(format!("array `mass`: holds {bad}, outside a uint32's 0..=4294967295")));
        }
        a.call_method1("astype", ("uint32",))?
    } else {
        a
    };
    let arr: PyReadonlyArrayDyn<'_, u32> = a.extract()?;
    Ok((dims, c_order(&arr)))
}

/// Obstacle flags (nonzero: a wall) of `obstacle`, a bool or integer array
/// of `shape`.
fn read_obstacle(obstacle: &Bound<'_, PyAny>, shape: &[usize]) -> PyResult<Vec<u8>> {
    let a = asarray(obstacle)?;
    let (kind, name) = dtype_of(&a)?;
    if !matches!(kind.as_str(), "b" | "u" | "i") {
        return Err(PyTypeError::new_err(format!(
            "array `obstacle`: must be a bool or uint8 array, not dtype '{name}'"
        )));
    }
    let got: Vec<usize> = a.getattr("shape")?.extract()?;
    if got != shape {
        return Err(PyValueError::new_err(format!(
            "array `obstacle`: shape {got:?} differs from the mass array's {shape:?}"
        )));
    }
    let flags = a.py().import("numpy")?.call_method1("not_equal", (a, 0))?.call_method1("astype", ("uint8",))?;
    let arr: PyReadonlyArrayDyn<'_, u8> = flags.extract()?;
    Ok(c_order(&arr))
}

/// The array's elements in C order (the lattice's), whatever its strides:
/// a Fortran-ordered or strided array is read as NumPy indexes it.
fn c_order<T: numpy::Element + Copy>(arr: &PyReadonlyArrayDyn<'_, T>) -> Vec<T> {
    match arr.as_slice() {
        Ok(s) if arr.is_c_contiguous() => s.to_vec(),
        _ => arr.as_array().iter().copied().collect(),
    }
}

fn end_step(start: u64, count: u64, what: &str) -> PyResult<u64> {
    start
        .checked_add(count)
        .ok_or_else(|| PyValueError::new_err(format!("invalid parameter `{what}`: start + {what} overflows")))
}

#[pymethods]
impl Lattice {
    /// A lattice from `mass` (integers within `uint32`, `(ny, nx)` or
    /// `(nz, ny, nx)`) and optional `obstacle` flags (bool or integers of
    /// the same shape; nonzero is a wall). The cells are copied once, into
    /// the lattice's own memory.
    #[new]
    #[pyo3(signature = (mass, obstacle=None))]
    fn new(mass: &Bound<'_, PyAny>, obstacle: Option<&Bound<'_, PyAny>>) -> PyResult<Lattice> {
        let (dims, cells) = read_mass(mass)?;
        let flags = obstacle.map(|o| read_obstacle(o, &dims.numpy_shape())).transpose()?;
        let lattice = clay_core::Lattice::from_parts(dims, cells, flags).map_err(value_error)?;
        Ok(Lattice::from_scene(Scene::new(lattice)))
    }

    /// An empty lattice of NumPy shape `shape` (`(ny, nx)` or `(nz, ny, nx)`),
    /// of at most `max_cells` cells (checked before anything is allocated;
    /// the default is the CLI's `--max-cells`).
    #[staticmethod]
    #[pyo3(signature = (shape, max_cells=DEFAULT_MAX_CELLS), text_signature = "(shape, max_cells=268435456)")]
    fn empty(shape: &Bound<'_, PyAny>, max_cells: usize) -> PyResult<Lattice> {
        let sides: Vec<Bound<'_, PyAny>> = shape.try_iter()?.collect::<PyResult<_>>()?;
        let shape: Vec<usize> = sides.iter().map(|s| usize_arg("shape", s)).collect::<PyResult<_>>()?;
        let dims = Dims::from_numpy_shape(&shape).map_err(value_error)?;
        if dims.len() > max_cells {
            return Err(PyValueError::new_err(format!(
                "invalid lattice size: {} cells is more than max_cells = {max_cells}",
                dims.len()
            )));
        }
        Ok(Lattice::from_scene(Scene::new(clay_core::Lattice::new(dims))))
    }

    /// The masses: a writable `uint32` view of the lattice's cells.
    #[getter]
    fn mass<'py>(slf: Bound<'py, Self>) -> PyResult<Bound<'py, PyArrayDyn<u32>>> {
        let owner = slf.clone().into_any();
        let mut this = slf.try_borrow_mut()?;
        let shape = this.scene.lattice().dims().numpy_shape();
        let (cells, _) = this.scene.lattice_mut().parts_mut();
        views::mass_view(cells, &shape, owner)
    }

    /// Each cell's owner, read-only: 0 free, 1 wall, 2 + k tool k (nonzero
    /// is an obstacle).
    #[getter]
    fn obstacle<'py>(slf: Bound<'py, Self>) -> PyResult<Bound<'py, PyArrayDyn<u8>>> {
        let owner = slf.clone().into_any();
        let this = slf.try_borrow()?;
        let shape = this.scene.lattice().dims().numpy_shape();
        views::owner_view(this.scene.lattice().owner(), &shape, owner)
    }

    /// NumPy's shape: `(ny, nx)` or `(nz, ny, nx)`.
    #[getter]
    fn shape<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        PyTuple::new(py, self.scene.lattice().dims().numpy_shape())
    }

    #[getter]
    fn ndim(&self) -> usize {
        self.scene.lattice().dims().rank()
    }

    /// The total mass (checked: it fits a `uint32`).
    #[getter]
    fn total_mass(&self) -> PyResult<u32> {
        self.scene.lattice().validate().map_err(value_error)?;
        Ok(self.scene.lattice().total_mass())
    }

    /// The tools on the lattice: `{id: (shape, position)}`, the position
    /// being the shape's anchor `(x, y, z)`.
    #[getter]
    fn tools<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (id, tool) in self.scene.tools() {
            let [x, y, z] = tool.position();
            d.set_item(id.0, (crate::shapes::to_py(py, tool.shape())?, (x, y, z)))?;
        }
        Ok(d)
    }

    /// Runs steps `start_step .. start_step + steps` (as `clay step`).
    #[pyo3(signature = (rule=None, threshold=None, alpha=None, seed=None, steps=None, start_step=None, threads=None), text_signature = "($self, rule='prorata', threshold=100, alpha=0.5, seed=0, steps=1, start_step=0, threads=1)")]
    #[allow(clippy::too_many_arguments)]
    fn step(
        &mut self,
        py: Python<'_>,
        rule: Option<&Bound<'_, PyAny>>,
        threshold: Option<&Bound<'_, PyAny>>,
        alpha: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        steps: Option<&Bound<'_, PyAny>>,
        start_step: Option<&Bound<'_, PyAny>>,
        threads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let params = args::params(rule, threshold, alpha, seed)?;
        let start = args::opt(start_step, 0, |v| u64_arg("start_step", v))?;
        let count = args::opt(steps, 1, |v| u64_arg("steps", v))?;
        end_step(start, count, "steps")?;
        self.run(py, threads, RunRequest::steps(&params, start, count))?;
        Ok(())
    }

    /// Runs from `start_step` until the lattice is stable (two quiet steps)
    /// or `max_steps` have run (as `clay stabilize`): `(steps, stable)`.
    #[pyo3(signature = (rule=None, threshold=None, alpha=None, seed=None, max_steps=None, start_step=None, threads=None), text_signature = "($self, rule='prorata', threshold=100, alpha=0.5, seed=0, max_steps=100000, start_step=0, threads=1)")]
    #[allow(clippy::too_many_arguments)]
    fn stabilize(
        &mut self,
        py: Python<'_>,
        rule: Option<&Bound<'_, PyAny>>,
        threshold: Option<&Bound<'_, PyAny>>,
        alpha: Option<&Bound<'_, PyAny>>,
        seed: Option<&Bound<'_, PyAny>>,
        max_steps: Option<&Bound<'_, PyAny>>,
        start_step: Option<&Bound<'_, PyAny>>,
        threads: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<(u64, bool)> {
        let params = args::params(rule, threshold, alpha, seed)?;
        let start = args::opt(start_step, 0, |v| u64_arg("start_step", v))?;
        let max = args::opt(max_steps, clay_core::defaults::MAX_STEPS, |v| u64_arg("max_steps", v))?;
        end_step(start, max, "max-steps")?;
        let run = self.run(py, threads, RunRequest::until_stable(&params, start, max))?;
        Ok((run.steps, run.stable))
    }

    /// Places tool `tool` (0–253) of `shape` where the shape is; its cells
    /// must be free and empty. Returns the cells it covers.
    fn place(&mut self, tool: &Bound<'_, PyAny>, shape: &Bound<'_, PyAny>) -> PyResult<usize> {
        let (id, shape) = (tool_arg(tool)?, shape_arg(shape)?);
        match self.scene.place(id, shape).map_err(value_error)? {
            OpOutcome::Placed { cells } => Ok(cells),
            _ => Ok(0),
        }
    }

    /// Moves tool `tool` one cell along `axis` (0–2 or "x"/"y"/"z"), up
    /// (`positive`) or down, pushing clay ahead of it (SPEC §4). A refused
    /// move (the tool would leave the lattice or hit a wall) raises
    /// `ValueError` and changes nothing.
    #[pyo3(signature = (tool, axis, positive=true))]
    fn unit_move(&mut self, tool: &Bound<'_, PyAny>, axis: &Bound<'_, PyAny>, positive: bool) -> PyResult<()> {
        let (id, axis) = (tool_arg(tool)?, axis_arg(axis)?);
        self.scene.unit_move(id, Direction { axis, positive }).map_err(value_error)
    }

    /// Moves tool `tool`'s anchor through the points of `path` in turn, one
    /// unit move at a time: `(unit_moves, refused)`, `refused` being why it
    /// stopped early (or None).
    fn stroke(&mut self, tool: &Bound<'_, PyAny>, path: &Bound<'_, PyAny>) -> PyResult<(u64, Option<String>)> {
        let id = tool_arg(tool)?;
        let points: Vec<[i64; 3]> = path.try_iter()?.map(|p| args::point("path", &p?)).collect::<PyResult<_>>()?;
        match self.scene.stroke(id, &points).map_err(value_error)? {
            OpOutcome::Moved { unit_moves, refused } => Ok((unit_moves, refused)),
            _ => Ok((0, None)),
        }
    }

    /// Removes tool `tool` (its cells become free and empty).
    fn remove(&mut self, tool: &Bound<'_, PyAny>) -> PyResult<()> {
        let id = tool_arg(tool)?;
        self.scene.remove(id).map(|_| ()).map_err(value_error)
    }

    /// Adds `amount` to every free cell of `shape`: the mass added.
    fn deposit(&mut self, shape: &Bound<'_, PyAny>, amount: &Bound<'_, PyAny>) -> PyResult<u64> {
        let (shape, amount) = (shape_arg(shape)?, args::u32_arg("amount", amount)?);
        match self.scene.deposit(&shape, amount).map_err(value_error)? {
            OpOutcome::Deposited { added } => Ok(added),
            _ => Ok(0),
        }
    }

    /// Empties the free cells of `shape`: the mass removed.
    fn carve(&mut self, shape: &Bound<'_, PyAny>) -> PyResult<u64> {
        let shape = shape_arg(shape)?;
        match self.scene.carve(&shape).map_err(value_error)? {
            OpOutcome::Carved { removed } => Ok(removed),
            _ => Ok(0),
        }
    }

    /// A copy with its own cells and tools.
    fn copy(&self) -> Lattice {
        Lattice::from_scene(self.scene.clone())
    }
    fn __copy__(&self) -> Lattice {
        self.copy()
    }
    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Lattice {
        self.copy()
    }

    /// The `.npz` bytes `save_npz` writes.
    fn to_npz_bytes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
        let bytes = npz::scene_to_bytes(&self.scene).map_err(value_error)?;
        Ok(PyBytes::new(py, &bytes))
    }

    /// A lattice from `.npz` bytes (as `load_npz` reads a file).
    #[staticmethod]
    #[pyo3(signature = (data, max_cells=DEFAULT_MAX_CELLS), text_signature = "(data, max_cells=268435456)")]
    pub(crate) fn from_npz_bytes(data: &[u8], max_cells: usize) -> PyResult<Lattice> {
        scene_of(npz::from_bytes_limited(data, max_cells).map_err(value_error)?)
    }

    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (Bound<'py, PyBytes>,))> {
        let from = slf.get_type().getattr("from_npz_bytes")?;
        Ok((from, (slf.try_borrow()?.to_npz_bytes(slf.py())?,)))
    }

    /// Equal cells, owners and tools.
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Lattice>().ok().and_then(|o| o.try_borrow().ok()).is_some_and(|o| {
            self.scene.lattice() == o.scene.lattice()
                && self.scene.tools().map(|(i, t)| (i, t.clone())).eq(o.scene.tools().map(|(i, t)| (i, t.clone())))
        })
    }

    fn __repr__(&self) -> String {
        let l = self.scene.lattice();
        format!(
            "clay.Lattice(shape=({}), total_mass={}, tools={})",
            l.dims().numpy_shape().iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", "),
            l.mass().iter().map(|&m| m as u64).sum::<u64>(),
            self.scene.tools().count()
        )
    }
}

/// A tool id, 0 ..= 253.
fn tool_arg(v: &Bound<'_, PyAny>) -> PyResult<ToolId> {
    let max = clay_core::tool::MAX_TOOLS as i128 - 1;
    Ok(ToolId(args::int_in("tool", v, 0, max)? as u8))
}

fn scene_of(state: npz::StateFile) -> PyResult<Lattice> {
    Ok(Lattice::from_scene(state.into_scene().map_err(value_error)?))
}

/// Reads a state file (`mass`, optional `obstacle`, and the tools if the
/// writer recorded them), refusing one that declares more than `max_cells`
/// cells before reading its data (as the CLI's `--max-cells`).
#[pyfunction]
#[pyo3(signature = (path, max_cells=DEFAULT_MAX_CELLS), text_signature = "(path, max_cells=268435456)")]
pub fn load_npz(py: Python<'_>, path: PathBuf, max_cells: usize) -> PyResult<Lattice> {
    if !path.exists() {
        return Err(pyo3::exceptions::PyFileNotFoundError::new_err(format!("{}: no such file", path.display())));
    }
    let state = py.detach(|| npz::load_limited(&path, max_cells)).map_err(value_error)?;
    scene_of(state)
}

/// Writes `lattice` as a state file the CLI reads (with its tools).
#[pyfunction]
pub fn save_npz(path: PathBuf, lattice: &Lattice) -> PyResult<()> {
    npz::save_scene(&path, &lattice.scene).map_err(|e| pyo3::exceptions::PyOSError::new_err(e.to_string()))
}
