//! Tools (SPEC §4): rigid shapes that become obstacle cells and push clay
//! ahead of them; deposit and carve.
//!
//! Every operation validates everything first and mutates only once it
//! knows it will succeed, so a refused operation leaves the scene untouched.
//!
//! # Geometry a client cannot turn against the server
//! Every number in an operation comes from a client: points are any `i64`,
//! box sides any `u64`, radii any `u32`. The geometry is therefore done on
//! a resolved form of the shape, `Geom`, whose bounds are `i128`: a sum or
//! difference of two client numbers cannot overflow it, and a square is
//! taken only of a distance inside the bounding box (`≤ radius < 2^32`).
//! Two rules keep everything finite:
//! - a shape whose cells would have a coordinate outside `i64`, and a move
//!   that would take a tool there, are refused with a reason;
//! - cells are enumerated over the bounding box ∩ the lattice only (each row's
//!   span of a round shape is solved for exactly with an integer square
//!   root), so time and memory are proportional to the in-lattice cells,
//!   however large the shape.
//!
//! A stroke's segments are checked against the reach `4·(nx + ny + nz)`
//! (in `u128`) before any unit move, and unit moves are generated lazily.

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

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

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
///
/// Every cell of a shape must have `i64` coordinates: a box whose
/// `min + size − 1` or a sphere whose `center ± radius` leaves that range is
/// refused, whatever the lattice. Within it, a shape may be of any size: it
/// is clipped to the lattice before its cells are listed.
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

/// The most cells [`Shape::cells`] lists (it does not clip). Operations
/// clip first and have no such limit.
pub const MAX_SHAPE_CELLS: u64 = 1 << 26;

impl Shape {
    /// The reference point that a tool of this shape is positioned by.
    pub fn anchor(&self) -> [i64; 3] {
        match self {
            Shape::Box { min, .. } => *min,
            Shape::Sphere { center, .. } | Shape::Cylinder { center, .. } => *center,
        }
    }

    /// All cells of the shape (not clipped), for a lattice of `rank` axes;
    /// refused above [`MAX_SHAPE_CELLS`] cells in the bounding box. Boxes
    /// and spheres list their cells `z`, then `y`, then `x` (fastest);
    /// cylinders along their axis first, then the two other axes in cyclic
    /// order.
    pub fn cells(&self, rank: usize) -> Result<Vec<[i64; 3]>> {
        let g = Geom::new(self, rank)?;
        let count = (0..3).try_fold(1u128, |n, a| n.checked_mul((g.hi[a] - g.lo[a] + 1) as u128));
        if count.is_none_or(|c| c > MAX_SHAPE_CELLS as u128) {
            return Err(ClayError::param("shape", format!("a shape may have at most {MAX_SHAPE_CELLS} cells")));
        }
        let mut out = Vec::new();
        // In range: `Geom::new` checked every coordinate against i64.
        let narrow = |c: [i128; 3]| c.map(|v| v as i64);
        g.rows([0, 1, 2].map(|a| (g.lo[a], g.hi[a])), |mut c, lo, hi| {
            let inner = g.order[2];
            for v in lo..=hi {
                c[inner] = v;
                out.push(narrow(c));
            }
        });
        Ok(out)
    }

    /// The in-lattice cells of the shape, as linear indices in the order of
    /// [`Shape::cells`]; time and memory are proportional to their number
    /// (plus the rows of the clipped bounding box), not to the shape's size.
    pub fn cells_in(&self, dims: &Dims) -> Result<Vec<usize>> {
        Ok(Geom::new(self, dims.rank())?.cells_in(dims))
    }

    /// Whether the cell `p` belongs to the shape on a lattice of `rank` axes
    /// (exact for any numbers; a shape without meaning there, an empty box
    /// or a cylinder in 2D, contains nothing).
    pub fn contains(&self, rank: usize, p: [i64; 3]) -> bool {
        Geom::unchecked(self, rank).is_ok_and(|g| g.contains(p))
    }
}

/// A shape resolved for a lattice rank: the cells `c` with
/// `lo[a] ≤ c[a] ≤ hi[a]` on every axis and `Σ (c[a] − center[a])² ≤ r2`
/// over the `round` axes. In `i128`, so that sums of client numbers never
/// overflow; squares are only taken inside the bounding box, where a round
/// axis's distance is at most the radius (< 2^32).
///
/// In 2D the `z` bounds are `[0, 0]` whatever the shape's anchor says (as
/// the lattice's only `z`), and no move changes them (a 2D tool has no z move).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Geom {
    lo: [i128; 3],
    hi: [i128; 3],
    center: [i128; 3],
    round: [bool; 3],
    r2: i128,
    /// The axes from outermost to innermost in the listing order.
    order: [usize; 3],
}

const RANGE: std::ops::RangeInclusive<i128> = (i64::MIN as i128)..=(i64::MAX as i128);

impl Geom {
    /// The geometry of `shape`, or why it is refused (including coordinates
    /// outside `i64`).
    fn new(shape: &Shape, rank: usize) -> Result<Geom> {
        let g = Geom::unchecked(shape, rank)?;
        if let Some((a, v)) = g.out_of_range() {
            let name = match shape {
                Shape::Box { .. } => "shape.size",
                Shape::Cylinder { axis, .. } if axis.index() == a => "shape.length",
                Shape::Sphere { .. } | Shape::Cylinder { .. } => "shape.radius",
            };
            return Err(ClayError::param(
                name,
                format!("the shape would reach {} = {v}, outside the i64 coordinate range", AXIS_NAMES[a]),
            ));
        }
        Ok(g)
    }

    /// The geometry of `shape`, refusing only what has no meaning (empty
    /// sides, a cylinder in 2D), not the coordinate range.
    fn unchecked(shape: &Shape, rank: usize) -> Result<Geom> {
        let wide = |p: [i64; 3]| p.map(i128::from);
        Ok(match *shape {
            Shape::Box { min, size } => {
                let size = if rank == 2 { [size[0], size[1], 1] } else { size };
                if size.contains(&0) {
                    return Err(ClayError::param("shape.size", "every side of a box must be at least 1"));
                }
                let mut lo = wide(min);
                if rank == 2 {
                    lo[2] = 0;
                }
                let hi = [0, 1, 2].map(|a| lo[a] + i128::from(size[a]) - 1);
                Geom { lo, hi, center: lo, round: [false; 3], r2: 0, order: [2, 1, 0] }
            }
            Shape::Sphere { center, radius } => {
                let mut c = wide(center);
                let round = [true, true, rank == 3];
                if rank == 2 {
                    c[2] = 0;
                }
                let r = i128::from(radius);
                let lo = [0, 1, 2].map(|a| if round[a] { c[a] - r } else { c[a] });
                let hi = [0, 1, 2].map(|a| if round[a] { c[a] + r } else { c[a] });
                Geom { lo, hi, center: c, round, r2: r * r, order: [2, 1, 0] }
            }
            Shape::Cylinder { axis, center, radius, length } => {
                if rank != 3 {
                    return Err(ClayError::param("shape", "a cylinder needs a 3D lattice"));
                }
                if length == 0 {
                    return Err(ClayError::param("shape.length", "a cylinder's length must be at least 1"));
                }
                let a = axis.index();
                let (u, v) = ((a + 1) % 3, (a + 2) % 3);
                let c = wide(center);
                let r = i128::from(radius);
                let mut round = [true; 3];
                round[a] = false;
                let lo = [0, 1, 2].map(|b| if round[b] { c[b] - r } else { c[b] });
                let hi = [0, 1, 2].map(|b| if round[b] { c[b] + r } else { c[b] + i128::from(length) - 1 });
                Geom { lo, hi, center: c, round, r2: r * r, order: [a, u, v] }
            }
        })
    }

    /// The first axis whose bounds leave `i64`, with the offending bound.
    fn out_of_range(&self) -> Option<(usize, i128)> {
        (0..3).find_map(|a| [self.lo[a], self.hi[a]].into_iter().find(|v| !RANGE.contains(v)).map(|v| (a, v)))
    }

    /// The same shape moved by `d` (exact; check `out_of_range` after).
    fn translated(&self, d: [i64; 3]) -> Geom {
        let shift = |p: [i128; 3]| [0, 1, 2].map(|a| p[a] + i128::from(d[a]));
        Geom { lo: shift(self.lo), hi: shift(self.hi), center: shift(self.center), ..*self }
    }

    fn contains(&self, p: [i64; 3]) -> bool {
        let p = p.map(i128::from);
        (0..3).all(|a| self.lo[a] <= p[a] && p[a] <= self.hi[a])
            && (0..3).map(|a| self.square(a, p[a])).sum::<i128>() <= self.r2
    }

    /// `(c − center)²` on a round axis, 0 on others; `c` within the bounds.
    fn square(&self, a: usize, c: i128) -> i128 {
        if self.round[a] { (c - self.center[a]).pow(2) } else { 0 }
    }

    /// Calls `row(c, lo, hi)` for every row of the shape within `bounds` (a
    /// sub-box of the bounding box): the cells `c` with `c[inner]` in
    /// `lo..=hi`, `c`'s outer and middle coordinates set, in listing order.
    /// Work is proportional to the rows of `bounds` and nothing else.
    fn rows(&self, bounds: [(i128, i128); 3], mut row: impl FnMut([i128; 3], i128, i128)) {
        let [o, m, i] = self.order;
        let mut c = [0i128; 3];
        for co in bounds[o].0..=bounds[o].1 {
            let left_o = self.r2 - self.square(o, co);
            if left_o < 0 {
                continue;
            }
            c[o] = co;
            for cm in bounds[m].0..=bounds[m].1 {
                let left = left_o - self.square(m, cm);
                if left < 0 {
                    continue;
                }
                c[m] = cm;
                let (mut lo, mut hi) = bounds[i];
                if self.round[i] {
                    // (c − center)² ≤ left  ⟺  |c − center| ≤ ⌊√left⌋; left < 2^64.
                    let w = (left as u128).isqrt() as i128;
                    lo = lo.max(self.center[i] - w);
                    hi = hi.min(self.center[i] + w);
                }
                if lo <= hi {
                    row(c, lo, hi);
                }
            }
        }
    }

    /// The bounding box ∩ the lattice, or `None` if they do not meet.
    fn clipped(&self, dims: &Dims) -> Option<[(i128, i128); 3]> {
        let n = dims.sides();
        let b = [0, 1, 2].map(|a| (self.lo[a].max(0), self.hi[a].min(n[a] as i128 - 1)));
        b.iter().all(|(lo, hi)| lo <= hi).then_some(b)
    }

    /// The in-lattice cells, as linear indices in listing order.
    fn cells_in(&self, dims: &Dims) -> Vec<usize> {
        let mut out = Vec::new();
        let Some(bounds) = self.clipped(dims) else { return out };
        // Within the lattice from here on: every coordinate fits a usize.
        let at = |c: [i128; 3]| dims.index(c.map(|v| v as usize));
        let inner = self.order[2];
        self.rows(bounds, |mut c, lo, hi| {
            if inner == 0 {
                c[0] = lo;
                let first = at(c);
                out.extend(first..=first + (hi - lo) as usize);
            } else {
                for v in lo..=hi {
                    c[inner] = v;
                    out.push(at(c));
                }
            }
        });
        out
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

/// A rigid tool: a shape and the position of its anchor. Its cells at any
/// position are computed from the two (clipped to the lattice), never
/// stored.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Tool {
    shape: Shape,
    position: [i64; 3],
    /// The shape's geometry moved to `position`.
    geom: Geom,
}

impl Tool {
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
    /// Current position of the shape's anchor.
    pub fn position(&self) -> [i64; 3] {
        self.position
    }
    /// The in-lattice cells the tool covers, as linear indices.
    pub fn cells_in(&self, dims: &Dims) -> Vec<usize> {
        self.geom.cells_in(dims)
    }
    /// Whether the tool's shape, where it is, covers the point `p` (in the
    /// lattice or not).
    pub fn covers(&self, p: [i64; 3]) -> bool {
        self.geom.contains(p)
    }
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
    /// What it holds on the heap: its lattice and its tool table (a tool's
    /// shape is a few numbers).
    pub fn heap_bytes(&self) -> usize {
        self.lattice.heap_bytes() + self.tools.capacity() * std::mem::size_of::<Option<Tool>>()
    }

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
        let geom = Geom::new(&shape, dims.rank())?;
        let cells = geom.cells_in(&dims);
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
        let position = shape.anchor();
        self.tools[id.0 as usize] = Some(Tool { shape, position, geom });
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
        let moved = tool.geom.translated(d);
        let after = [0, 1, 2].map(|a| tool.position[a].checked_add(d[a]));
        let (None, [Some(x), Some(y), Some(z)]) = (moved.out_of_range(), after) else {
            return Err(ClayError::tool(format!(
                "the move would take tool {} past the i64 coordinate range (it is at {:?})",
                id.0, tool.position
            )));
        };
        let after = [x, y, z];
        let target_cells = moved.cells_in(&dims);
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
            // In the lattice, so these coordinates and their neighbours fit an i64.
            let step = |p: [i64; 3]| [0, 1, 2].map(|a| p[a] + d[a]);
            let mut t = step(c.map(|v| v as i64));
            while dims.contains(t) && moved.contains(t) {
                t = step(t);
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
        let old_cells = tool.cells_in(&dims);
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
        let tool = self.tools[id.0 as usize].as_mut().expect("tool checked above");
        tool.position = after;
        tool.geom = moved;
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
        // back out; longer segments are refused before any move is made.
        // Lengths in u128: each axis's |to − at| is below 2^64.
        let reach = 4 * dims.sides().iter().map(|&n| n as u128).sum::<u128>();
        let mut at = from;
        for &to in path {
            let len: u128 = (0..3).map(|a| (i128::from(to[a]) - i128::from(at[a])).unsigned_abs()).sum();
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
            // Within the reach checked above, so the difference fits an i64.
            let d = [0, 1, 2].map(|a| (i128::from(to[a]) - i128::from(from[a])) as i64);
            for dir in UnitMoves::new(d) {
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
        for i in tool.cells_in(&dims) {
            self.set_owner(i, FREE);
        }
        self.tools[id.0 as usize] = None;
        Ok(OpOutcome::Removed)
    }

    fn free_cells(&self, shape: &Shape) -> Result<Vec<usize>> {
        let mut cells = shape.cells_in(&self.lattice.dims())?;
        cells.retain(|&i| self.lattice.owner()[i] == FREE);
        Ok(cells)
    }

    pub fn deposit(&mut self, shape: &Shape, amount: u32) -> Result<OpOutcome> {
        let cells = self.free_cells(shape)?;
        let added = (cells.len() as u64).checked_mul(u64::from(amount));
        let total = added.and_then(|a| a.checked_add(u64::from(self.lattice.total_mass())));
        let (Some(added), Some(total)) = (added, total) else {
            return Err(ClayError::MassOverflow { total: u64::MAX });
        };
        if total > u64::from(u32::MAX) {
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
            removed += u64::from(self.lattice.mass()[i]);
            self.update_mass(i, |_| 0);
        }
        Ok(OpOutcome::Carved { removed })
    }
}

/// The unit moves of one segment (SPEC §4), generated one at a time: the
/// `k`-th move along axis `a` happens at time `(2k − 1) / (2·|d_a|)`; moves
/// in order of time, compared exactly, ties in axis order. Each axis's
/// times increase with `k`, so always taking the earliest next move of the
/// three axes gives the sorted order without storing it.
#[derive(Clone, Debug)]
pub struct UnitMoves {
    dirs: [Direction; 3],
    len: [u64; 3],
    done: [u64; 3],
}

impl UnitMoves {
    pub fn new(d: [i64; 3]) -> UnitMoves {
        let dirs = [0, 1, 2].map(|a| Direction { axis: Axis::from_index(a).expect("axis < 3"), positive: d[a] > 0 });
        UnitMoves { dirs, len: d.map(i64::unsigned_abs), done: [0; 3] }
    }

    /// The time of axis `a`'s next move as `(numerator, denominator)`; both
    /// below 2^64 + 1, so a cross product fits a u128.
    fn next_time(&self, a: usize) -> (u128, u128) {
        (2 * u128::from(self.done[a]) + 1, 2 * u128::from(self.len[a]))
    }
}

impl Iterator for UnitMoves {
    type Item = Direction;

    fn next(&mut self) -> Option<Direction> {
        let mut best: Option<usize> = None;
        for a in (0..3).filter(|&a| self.done[a] < self.len[a]) {
            let earlier = best.is_none_or(|b| {
                let ((na, da), (nb, db)) = (self.next_time(a), self.next_time(b));
                na * db < nb * da
            });
            if earlier {
                best = Some(a);
            }
        }
        let a = best?;
        self.done[a] += 1;
        Some(self.dirs[a])
    }

    fn size_hint(&self) -> (usize, Option<usize>) {
        let left: u128 = (0..3).map(|a| u128::from(self.len[a] - self.done[a])).sum();
        let left = usize::try_from(left);
        (left.unwrap_or(usize::MAX), left.ok())
    }
}

/// The unit moves of one segment, collected: `|dx| + |dy| + |dz|` of them,
/// so the caller bounds `d` first ([`Scene::stroke`] checks the reach;
/// [`UnitMoves`] makes them one at a time).
pub fn rasterize(d: [i64; 3]) -> Vec<Direction> {
    UnitMoves::new(d).collect()
}
