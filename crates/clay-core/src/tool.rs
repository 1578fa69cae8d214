//! Tools (SPEC §4): rigid shapes that become obstacle cells and push clay
//! ahead of them; deposit and carve.
//!
//! Every operation validates everything first and mutates only once it
//! knows it will succeed, so a refused operation leaves the scene untouched.

use std::collections::HashSet;

use crate::error::{ClayError, Result};
use crate::lattice::{Dims, FREE, Lattice, TOOL_BASE, WALL};

/// An axis of the lattice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    X = 0,
    Y = 1,
    Z = 2,
}

impl Axis {
    pub fn index(self) -> usize {
        self as usize
    }
    pub fn from_index(i: usize) -> Option<Axis> {
        [Axis::X, Axis::Y, Axis::Z].get(i).copied()
    }
}

/// A unit move: one cell along one axis, `+` or `-`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Direction {
    pub axis: Axis,
    pub positive: bool,
}

impl Direction {
    pub fn delta(self) -> [i64; 3] {
        let mut d = [0; 3];
        d[self.axis.index()] = if self.positive { 1 } else { -1 };
        d
    }
    pub const DOWN_2D: Direction = Direction { axis: Axis::Y, positive: false };
    pub const DOWN_3D: Direction = Direction { axis: Axis::Z, positive: false };
    pub const UP_3D: Direction = Direction { axis: Axis::Z, positive: true };
}

/// A set of cells, given by the cells whose centre lies inside a solid.
/// Coordinates are cell indices; integer centres are cell centres.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Shape {
    /// Cells `min[a] ≤ c[a] < min[a] + size[a]` (the paper's plate).
    Box { min: [i64; 3], size: [u64; 3] },
    /// Cells with `Σ (c − center)² ≤ radius²` (a disk in 2D).
    Sphere { center: [i64; 3], radius: u32 },
    /// A 3D cylinder along `axis`: the disk of `radius` around `center` in the
    /// two other axes, for `center[axis] ≤ c[axis] < center[axis] + length`.
    Cylinder { axis: Axis, center: [i64; 3], radius: u32, length: u64 },
}

/// The most cells one shape may have before clipping.
pub const MAX_SHAPE_CELLS: u64 = 1 << 26;

impl Shape {
    /// The reference point that a tool of this shape is positioned by.
    pub fn anchor(&self) -> [i64; 3] {
        match self {
            Shape::Box { min, .. } => *min,
            Shape::Sphere { center, .. } | Shape::Cylinder { center, .. } => *center,
        }
    }

    /// All cells of the shape (not clipped), for a lattice of `rank` axes.
    pub fn cells(&self, rank: usize) -> Result<Vec<[i64; 3]>> {
        let span = |c: i64, r: u32| (c - r as i64)..=(c + r as i64);
        let mut out = Vec::new();
        match *self {
            Shape::Box { min, size } => {
                let size = if rank == 2 { [size[0], size[1], 1] } else { size };
                if size.contains(&0) {
                    return Err(ClayError::param("shape.size", "every side of a box must be at least 1"));
                }
                let count = size.iter().try_fold(1u64, |a, &s| a.checked_mul(s));
                check_count(count)?;
                let z0 = if rank == 2 { 0 } else { min[2] };
                for z in z0..z0 + size[2] as i64 {
                    for y in min[1]..min[1] + size[1] as i64 {
                        for x in min[0]..min[0] + size[0] as i64 {
                            out.push([x, y, z]);
                        }
                    }
                }
            }
            Shape::Sphere { center, radius } => {
                let side = 2 * radius as u64 + 1;
                check_count(side.checked_pow(rank as u32))?;
                let r2 = (radius as i64).pow(2);
                let zs = if rank == 2 { 0..=0 } else { span(center[2], radius) };
                for z in zs {
                    for y in span(center[1], radius) {
                        for x in span(center[0], radius) {
                            let dz = if rank == 2 { 0 } else { z - center[2] };
                            if (x - center[0]).pow(2) + (y - center[1]).pow(2) + dz.pow(2) <= r2 {
                                out.push([x, y, z]);
                            }
                        }
                    }
                }
            }
            Shape::Cylinder { axis, center, radius, length } => {
                if rank != 3 {
                    return Err(ClayError::param("shape", "a cylinder needs a 3D lattice"));
                }
                if length == 0 {
                    return Err(ClayError::param("shape.length", "a cylinder's length must be at least 1"));
                }
                let side = 2 * radius as u64 + 1;
                check_count(side.checked_mul(side).and_then(|a| a.checked_mul(length)))?;
                let a = axis.index();
                let (u, v) = ((a + 1) % 3, (a + 2) % 3);
                let r2 = (radius as i64).pow(2);
                for along in center[a]..center[a] + length as i64 {
                    for cu in span(center[u], radius) {
                        for cv in span(center[v], radius) {
                            if (cu - center[u]).pow(2) + (cv - center[v]).pow(2) <= r2 {
                                let mut c = [0; 3];
                                c[a] = along;
                                c[u] = cu;
                                c[v] = cv;
                                out.push(c);
                            }
                        }
                    }
                }
            }
        }
        Ok(out)
    }
}

fn check_count(count: Option<u64>) -> Result<()> {
    match count {
        Some(c) if c <= MAX_SHAPE_CELLS => Ok(()),
        _ => Err(ClayError::param("shape", format!("a shape may have at most {MAX_SHAPE_CELLS} cells"))),
    }
}

/// Identifies a tool within a scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ToolId(pub u8);

/// The most tools a scene holds at once.
pub const MAX_TOOLS: usize = (u8::MAX - TOOL_BASE) as usize + 1;

impl ToolId {
    fn owner_code(self) -> u8 {
        TOOL_BASE + self.0
    }
}

/// A rigid tool: its cells relative to its position.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tool {
    shape: Shape,
    offsets: Vec<[i64; 3]>,
    offset_set: HashSet<[i64; 3]>,
    position: [i64; 3],
}

impl Tool {
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
    /// Current position of the shape's anchor.
    pub fn position(&self) -> [i64; 3] {
        self.position
    }
    /// The in-lattice cells the tool covers at `position`.
    fn cells_at(&self, dims: &Dims, position: [i64; 3]) -> Vec<usize> {
        self.offsets.iter().filter_map(|o| dims.index_of(add(*o, position))).collect()
    }
    /// Whether the cell `p` belongs to the shape placed at `position`.
    fn covers_at(&self, position: [i64; 3], p: [i64; 3]) -> bool {
        self.offset_set.contains(&sub(p, position))
    }
}

fn add(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: [i64; 3], b: [i64; 3]) -> [i64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// A tool operation (SPEC §4); operations happen between steps.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Operation {
    Place {
        tool: ToolId,
        shape: Shape,
    },
    Move {
        tool: ToolId,
        direction: Direction,
    },
    /// Moves the tool's anchor through the points in turn, starting from where
    /// it is.
    Stroke {
        tool: ToolId,
        path: Vec<[i64; 3]>,
    },
    Remove {
        tool: ToolId,
    },
    Deposit {
        shape: Shape,
        amount: u32,
    },
    Carve {
        shape: Shape,
    },
}

/// What an operation did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OpOutcome {
    Placed {
        cells: usize,
    },
    /// Unit moves done; `refused` says why the stroke stopped early.
    Moved {
        unit_moves: u64,
        refused: Option<String>,
    },
    Removed,
    Deposited {
        added: u64,
    },
    Carved {
        removed: u64,
    },
}

/// A lattice with the tools on it: what a history's operations act on.
#[derive(Clone, Debug)]
pub struct Scene {
    lattice: Lattice,
    tools: Vec<Option<Tool>>,
    /// The span of linear indices written since the last `take_touched`.
    touched: Option<(usize, usize)>,
}

/// Two scenes are equal when their lattices and tools are (the touched span
/// is bookkeeping).
impl PartialEq for Scene {
    fn eq(&self, other: &Scene) -> bool {
        self.lattice == other.lattice && self.tools == other.tools
    }
}
impl Eq for Scene {}

impl Scene {
    pub fn new(lattice: Lattice) -> Scene {
        Scene { lattice, tools: Vec::new(), touched: None }
    }

    /// The span `(first, last)` of linear indices that operations wrote
    /// since the last call (conservative: everything between may be
    /// unchanged), and forgets it. What a caller needs to know which rows
    /// to show again, without comparing the whole lattice.
    pub fn take_touched(&mut self) -> Option<(usize, usize)> {
        self.touched.take()
    }

    fn touch(&mut self, i: usize) {
        self.touched = Some(match self.touched {
            None => (i, i),
            Some((lo, hi)) => (lo.min(i), hi.max(i)),
        });
    }

    fn set_owner(&mut self, i: usize, code: u8) {
        self.touch(i);
        self.lattice.owner_mut()[i] = code;
    }

    fn update_mass(&mut self, i: usize, f: impl FnOnce(u32) -> u32) {
        self.touch(i);
        let m = &mut self.lattice.mass_mut()[i];
        *m = f(*m);
    }
    pub fn lattice(&self) -> &Lattice {
        &self.lattice
    }
    pub fn lattice_mut(&mut self) -> &mut Lattice {
        &mut self.lattice
    }
    pub fn into_lattice(self) -> Lattice {
        self.lattice
    }
    pub fn tool(&self, id: ToolId) -> Option<&Tool> {
        self.tools.get(id.0 as usize).and_then(|t| t.as_ref())
    }
    /// The tools present, by id.
    pub fn tools(&self) -> impl Iterator<Item = (ToolId, &Tool)> {
        self.tools.iter().enumerate().filter_map(|(i, t)| t.as_ref().map(|t| (ToolId(i as u8), t)))
    }
    /// The first id no tool uses.
    pub fn free_tool_id(&self) -> Option<ToolId> {
        (0..MAX_TOOLS).map(|i| ToolId(i as u8)).find(|&id| self.tool(id).is_none())
    }

    /// Applies one operation, or refuses it and changes nothing. A stroke
    /// that is blocked part-way is not an error: it keeps the moves done and
    /// reports where it stopped.
    pub fn apply(&mut self, op: &Operation) -> Result<OpOutcome> {
        match op {
            Operation::Place { tool, shape } => self.place(*tool, shape.clone()),
            Operation::Move { tool, direction } => {
                self.unit_move(*tool, *direction)?;
                Ok(OpOutcome::Moved { unit_moves: 1, refused: None })
            }
            Operation::Stroke { tool, path } => self.stroke(*tool, path),
            Operation::Remove { tool } => self.remove(*tool),
            Operation::Deposit { shape, amount } => self.deposit(shape, *amount),
            Operation::Carve { shape } => self.carve(shape),
        }
    }

    pub fn place(&mut self, id: ToolId, shape: Shape) -> Result<OpOutcome> {
        if id.0 as usize >= MAX_TOOLS {
            return Err(ClayError::param("tool", format!("tool id {} is past the limit of {MAX_TOOLS} tools", id.0)));
        }
        if self.tool(id).is_some() {
            return Err(ClayError::tool(format!("tool {} is already placed", id.0)));
        }
        let dims = self.lattice.dims();
        let anchor = shape.anchor();
        let offsets: Vec<[i64; 3]> = shape.cells(dims.rank())?.into_iter().map(|c| sub(c, anchor)).collect();
        let offset_set = offsets.iter().copied().collect();
        let tool = Tool { shape, offsets, offset_set, position: anchor };
        let cells = tool.cells_at(&dims, anchor);
        if cells.is_empty() {
            return Err(ClayError::tool("no cell of the tool lies in the lattice"));
        }
        for &i in &cells {
            let c = dims.coords(i);
            match self.lattice.owner()[i] {
                FREE => {}
                WALL => return Err(ClayError::tool(format!("cell {c:?} is a static obstacle"))),
                o => {
                    return Err(ClayError::tool(format!("cell {c:?} belongs to tool {}", o - TOOL_BASE)));
                }
            }
            if self.lattice.mass()[i] != 0 {
                return Err(ClayError::tool(format!("cell {c:?} holds clay ({})", self.lattice.mass()[i])));
            }
        }
        for &i in &cells {
            self.set_owner(i, id.owner_code());
        }
        if self.tools.len() <= id.0 as usize {
            self.tools.resize(id.0 as usize + 1, None);
        }
        self.tools[id.0 as usize] = Some(tool);
        Ok(OpOutcome::Placed { cells: cells.len() })
    }

    fn existing(&self, id: ToolId) -> Result<&Tool> {
        self.tool(id).ok_or_else(|| ClayError::param("tool", format!("no tool {} in the scene", id.0)))
    }

    /// One unit move (SPEC §4), or an error saying why it is blocked.
    pub fn unit_move(&mut self, id: ToolId, dir: Direction) -> Result<()> {
        let dims = self.lattice.dims();
        if dims.rank() == 2 && dir.axis == Axis::Z {
            return Err(ClayError::param("direction", "a 2D lattice has no z axis"));
        }
        let tool = self.existing(id)?;
        let code = id.owner_code();
        let d = dir.delta();
        let before = tool.position;
        let after = add(before, d);
        let target_cells = tool.cells_at(&dims, after);
        if target_cells.is_empty() {
            return Err(ClayError::tool("the move would take the tool wholly out of the lattice"));
        }
        let owner = self.lattice.owner();
        let mass = self.lattice.mass();
        let mut transfers = Vec::new();
        for &i in &target_cells {
            let c = dims.coords(i);
            match owner[i] {
                o if o == code => continue, // in S ∩ S': already the tool's, empty
                FREE => {}
                WALL => {
                    return Err(ClayError::tool(format!("blocked: cell {c:?} is a static obstacle")));
                }
                o => {
                    return Err(ClayError::tool(format!("blocked: cell {c:?} belongs to tool {}", o - TOOL_BASE)));
                }
            }
            if mass[i] == 0 {
                continue;
            }
            let cp = [c[0] as i64, c[1] as i64, c[2] as i64];
            let mut t = add(cp, d);
            while dims.contains(t) && tool.covers_at(after, t) {
                t = add(t, d);
            }
            let Some(ti) = dims.index_of(t) else {
                return Err(ClayError::tool(format!("blocked: the clay at {c:?} would be pushed out of the lattice")));
            };
            match owner[ti] {
                FREE => {}
                WALL => {
                    return Err(ClayError::tool(format!(
                        "blocked: the clay at {c:?} would be pushed into a static obstacle"
                    )));
                }
                o if o == code => {} // a cell the tool leaves (possible only for shapes that are not line-convex)
                o => {
                    return Err(ClayError::tool(format!(
                        "blocked: the clay at {c:?} would be pushed into tool {}",
                        o - TOOL_BASE
                    )));
                }
            }
            transfers.push((i, ti, mass[i]));
        }
        // Validated: now mutate.
        let old_cells = tool.cells_at(&dims, before);
        for i in old_cells {
            self.set_owner(i, FREE);
        }
        for &i in &target_cells {
            self.set_owner(i, code);
        }
        for &(c, _, m) in &transfers {
            self.update_mass(c, |v| v - m);
        }
        for (_, t, m) in transfers {
            self.update_mass(t, |v| v + m);
        }
        self.tools[id.0 as usize].as_mut().expect("tool checked above").position = after;
        Ok(())
    }

    /// Follows a path of anchor positions (SPEC §4), stopping at the first
    /// refused unit move.
    pub fn stroke(&mut self, id: ToolId, path: &[[i64; 3]]) -> Result<OpOutcome> {
        let dims = self.lattice.dims();
        let mut from = self.existing(id)?.position;
        if dims.rank() == 2
            && let Some(p) = path.iter().find(|p| p[2] != 0)
        {
            return Err(ClayError::param("path", format!("point {p:?} has z ≠ 0 on a 2D lattice")));
        }
        // A tool never needs to travel further than across the lattice and
        // back out; longer segments are refused before they are rasterized.
        let reach = 4 * (dims.nx() + dims.ny() + dims.nz()) as u64;
        let mut at = from;
        for &to in path {
            let d = sub(to, at);
            let len: u64 = d.iter().map(|v| v.unsigned_abs()).sum();
            if len > reach {
                return Err(ClayError::param(
                    "path",
                    format!("segment to {to:?} is {len} cells long, more than {reach}"),
                ));
            }
            at = to;
        }
        let mut done = 0u64;
        for &to in path {
            for dir in rasterize(sub(to, from)) {
                if let Err(e) = self.unit_move(id, dir) {
                    return Ok(OpOutcome::Moved { unit_moves: done, refused: Some(e.to_string()) });
                }
                done += 1;
            }
            from = to;
        }
        Ok(OpOutcome::Moved { unit_moves: done, refused: None })
    }

    pub fn remove(&mut self, id: ToolId) -> Result<OpOutcome> {
        let dims = self.lattice.dims();
        let tool = self.existing(id)?;
        for i in tool.cells_at(&dims, tool.position) {
            self.set_owner(i, FREE);
        }
        self.tools[id.0 as usize] = None;
        Ok(OpOutcome::Removed)
    }

    fn free_cells(&self, shape: &Shape) -> Result<Vec<usize>> {
        let dims = self.lattice.dims();
        let cells: Vec<usize> = shape.cells(dims.rank())?.into_iter().filter_map(|c| dims.index_of(c)).collect();
        Ok(cells.into_iter().filter(|&i| self.lattice.owner()[i] == FREE).collect())
    }

    pub fn deposit(&mut self, shape: &Shape, amount: u32) -> Result<OpOutcome> {
        let cells = self.free_cells(shape)?;
        let added = cells.len() as u64 * amount as u64;
        let total = self.lattice.total_mass() as u64 + added;
        if total > u32::MAX as u64 {
            return Err(ClayError::MassOverflow { total });
        }
        for i in cells {
            self.update_mass(i, |v| v + amount);
        }
        Ok(OpOutcome::Deposited { added })
    }

    pub fn carve(&mut self, shape: &Shape) -> Result<OpOutcome> {
        let cells = self.free_cells(shape)?;
        let mut removed = 0u64;
        for i in cells {
            removed += self.lattice.mass()[i] as u64;
            self.update_mass(i, |_| 0);
        }
        Ok(OpOutcome::Carved { removed })
    }
}

/// The unit moves of one segment (SPEC §4): the `k`-th move along axis `a`
/// happens at time `(2k − 1) / (2·|d_a|)`; moves sorted by time, exactly,
/// ties in axis order.
pub fn rasterize(d: [i64; 3]) -> Vec<Direction> {
    let mut moves: Vec<(u64, u64, usize)> = Vec::new(); // (numerator, denominator, axis)
    for (a, &da) in d.iter().enumerate() {
        let n = da.unsigned_abs();
        for k in 1..=n {
            moves.push((2 * k - 1, 2 * n, a));
        }
    }
    moves.sort_by(|x, y| {
        let lhs = x.0 as u128 * y.1 as u128;
        let rhs = y.0 as u128 * x.1 as u128;
        lhs.cmp(&rhs).then(x.2.cmp(&y.2))
    });
    moves
        .into_iter()
        .map(|(_, _, a)| Direction { axis: Axis::from_index(a).expect("axis < 3"), positive: d[a] > 0 })
        .collect()
}
