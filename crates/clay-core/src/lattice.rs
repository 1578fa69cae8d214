//! Lattice geometry (SPEC §1) and the cell arrays.

use crate::error::{ClayError, Result};

/// The largest number of cells a lattice may have. Keeps every linear index
/// and every count comfortably inside `u64`/`usize` arithmetic and keeps a
/// lattice's memory (5 bytes a cell) bounded.
pub const MAX_CELLS: usize = 1 << 32;

/// Owner code of a free cell.
pub const FREE: u8 = 0;
/// Owner code of a static obstacle (a wall).
pub const WALL: u8 = 1;
/// Owner codes from this value up are tools: tool `k` is `TOOL_BASE + k`.
pub const TOOL_BASE: u8 = 2;

/// The extent of a 2D (`nx × ny`) or 3D (`nx × ny × nz`) lattice. A 2D lattice
/// is stored with `nz = 1`; `rank` tells which it is, and with it which axis is
/// vertical (the last one).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Dims {
    rank: u8,
    n: [usize; 3],
}

impl Dims {
    pub fn new2(nx: usize, ny: usize) -> Result<Dims> {
        Self::build(2, [nx, ny, 1])
    }

    pub fn new3(nx: usize, ny: usize, nz: usize) -> Result<Dims> {
        Self::build(3, [nx, ny, nz])
    }

    /// From sides listed `x, y[, z]`.
    pub fn from_sides(sides: &[usize]) -> Result<Dims> {
        match *sides {
            [nx, ny] => Self::new2(nx, ny),
            [nx, ny, nz] => Self::new3(nx, ny, nz),
            _ => Err(ClayError::Size(format!("a lattice has 2 or 3 sides, got {}", sides.len()))),
        }
    }

    /// From a NumPy shape, `(ny, nx)` or `(nz, ny, nx)`.
    pub fn from_numpy_shape(shape: &[usize]) -> Result<Dims> {
        let mut sides = shape.to_vec();
        sides.reverse();
        Self::from_sides(&sides)
    }

    fn build(rank: u8, n: [usize; 3]) -> Result<Dims> {
        let names = ["nx", "ny", "nz"];
        for a in 0..rank as usize {
            if n[a] == 0 {
                return Err(ClayError::Size(format!("{} must be at least 1", names[a])));
            }
        }
        let cells =
            n[0].checked_mul(n[1]).and_then(|c| c.checked_mul(n[2])).filter(|&c| c <= MAX_CELLS).ok_or_else(|| {
                ClayError::Size(format!("{}x{}x{} cells is more than the limit of {MAX_CELLS}", n[0], n[1], n[2]))
            })?;
        debug_assert!(cells >= 1);
        Ok(Dims { rank, n })
    }

    pub fn rank(&self) -> usize {
        self.rank as usize
    }
    pub fn nx(&self) -> usize {
        self.n[0]
    }
    pub fn ny(&self) -> usize {
        self.n[1]
    }
    pub fn nz(&self) -> usize {
        self.n[2]
    }
    /// Sides as `[nx, ny, nz]` (`nz = 1` in 2D).
    pub fn sides(&self) -> [usize; 3] {
        self.n
    }
    /// Number of cells.
    pub fn len(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Index of the vertical axis: 1 (`y`) in 2D, 2 (`z`) in 3D.
    pub fn vertical_axis(&self) -> usize {
        self.rank() - 1
    }
    /// Extent of the vertical axis: the number of horizontal layers of cells.
    pub fn layers(&self) -> usize {
        self.n[self.vertical_axis()]
    }
    /// Cells in one horizontal layer (one row in 2D, one slab in 3D); a range
    /// of layers is a contiguous range of linear indices.
    pub fn layer_len(&self) -> usize {
        self.len() / self.layers()
    }
    /// NumPy shape, `(ny, nx)` or `(nz, ny, nx)`.
    pub fn numpy_shape(&self) -> Vec<usize> {
        let mut s: Vec<usize> = self.n[..self.rank()].to_vec();
        s.reverse();
        s
    }
    /// Linear index `x + nx·(y + ny·z)`.
    #[inline]
    pub fn index(&self, c: [usize; 3]) -> usize {
        c[0] + self.n[0] * (c[1] + self.n[1] * c[2])
    }
    #[inline]
    pub fn coords(&self, i: usize) -> [usize; 3] {
        let x = i % self.n[0];
        let r = i / self.n[0];
        [x, r % self.n[1], r / self.n[1]]
    }
    /// Whether a signed point lies in the lattice (in 2D, `z` must be 0).
    #[inline]
    pub fn contains(&self, p: [i64; 3]) -> bool {
        (0..3).all(|a| p[a] >= 0 && (p[a] as u64) < self.n[a] as u64)
    }
    /// Linear index of a signed point, if in the lattice.
    #[inline]
    pub fn index_of(&self, p: [i64; 3]) -> Option<usize> {
        self.contains(p).then(|| self.index([p[0] as usize, p[1] as usize, p[2] as usize]))
    }
}

impl std::fmt::Display for Dims {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.rank == 2 {
            write!(f, "{}x{}", self.n[0], self.n[1])
        } else {
            write!(f, "{}x{}x{}", self.n[0], self.n[1], self.n[2])
        }
    }
}

/// A lattice of clay: a mass and an owner code per cell. Owner `FREE` is a
/// free cell; any other owner (a wall or a tool) makes the cell an obstacle,
/// which always holds mass 0.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lattice {
    dims: Dims,
    mass: Vec<u32>,
    owner: Vec<u8>,
}

impl Lattice {
    /// What its cells hold on the heap: the masses and the obstacle flags.
    pub fn heap_bytes(&self) -> usize {
        self.mass.capacity() * std::mem::size_of::<u32>() + self.owner.capacity()
    }

    /// An empty lattice with no obstacle.
    pub fn new(dims: Dims) -> Lattice {
        Lattice { dims, mass: vec![0; dims.len()], owner: vec![FREE; dims.len()] }
    }

    /// From masses and per-cell obstacle flags (nonzero = wall), validated:
    /// lengths match, obstacles are empty, the total fits in a `u32`.
    pub fn from_parts(dims: Dims, mass: Vec<u32>, obstacle: Option<Vec<u8>>) -> Result<Lattice> {
        if mass.len() != dims.len() {
            return Err(ClayError::StateArray {
                over_limit: false,
                array: "mass",
                reason: format!("{} values for a {dims} lattice of {} cells", mass.len(), dims.len()),
            });
        }
        let owner = match obstacle {
            None => vec![FREE; dims.len()],
            Some(o) => {
                if o.len() != dims.len() {
                    return Err(ClayError::StateArray {
                        over_limit: false,
                        array: "obstacle",
                        reason: format!("{} values for a {dims} lattice of {} cells", o.len(), dims.len()),
                    });
                }
                o.into_iter().map(|v| if v != 0 { WALL } else { FREE }).collect()
            }
        };
        let lattice = Lattice { dims, mass, owner };
        lattice.validate()?;
        Ok(lattice)
    }

    /// Deterministic benchmark and test data: every cell's mass uniform in
    /// `0..=max` (by `splitmix64` from `seed`), no obstacle. Panics if the
    /// total would pass the `u32` limit.
    pub fn uniform(dims: Dims, max: u32, seed: u64) -> Lattice {
        let mut z = seed;
        let mass = (0..dims.len())
            .map(|_| {
                z = z.wrapping_add(1);
                (crate::rule::splitmix64(z) % (max as u64 + 1)) as u32
            })
            .collect();
        Lattice::from_parts(dims, mass, None).expect("uniform masses within the u32 total")
    }

    /// Checks SPEC §1: obstacles empty, total within `u32`.
    pub fn validate(&self) -> Result<()> {
        if let Some(i) = (0..self.mass.len()).find(|&i| self.owner[i] != FREE && self.mass[i] != 0) {
            return Err(ClayError::ObstacleWithMass { coords: self.dims.coords(i), mass: self.mass[i] });
        }
        let total = self.total_mass_u64();
        if total > u32::MAX as u64 {
            return Err(ClayError::MassOverflow { total });
        }
        Ok(())
    }

    pub fn dims(&self) -> Dims {
        self.dims
    }
    pub fn mass(&self) -> &[u32] {
        &self.mass
    }
    pub fn owner(&self) -> &[u8] {
        &self.owner
    }
    /// Both arrays, mutably: the automaton writes masses and reads owners.
    pub fn parts_mut(&mut self) -> (&mut [u32], &[u8]) {
        (&mut self.mass, &self.owner)
    }
    pub(crate) fn mass_mut(&mut self) -> &mut [u32] {
        &mut self.mass
    }
    pub(crate) fn owner_mut(&mut self) -> &mut [u8] {
        &mut self.owner
    }
    /// `1` for an obstacle cell (wall or tool), `0` for a free one.
    pub fn obstacle_flags(&self) -> Vec<u8> {
        self.owner.iter().map(|&o| (o != FREE) as u8).collect()
    }
    pub fn is_obstacle(&self, i: usize) -> bool {
        self.owner[i] != FREE
    }
    /// Total mass; by the invariant of SPEC §1 it fits in a `u32`.
    pub fn total_mass(&self) -> u32 {
        self.total_mass_u64() as u32
    }
    fn total_mass_u64(&self) -> u64 {
        self.mass.iter().map(|&m| m as u64).sum()
    }

    /// Sets the mass of a free cell, keeping the total within `u32`.
    pub fn set_mass(&mut self, c: [usize; 3], m: u32) -> Result<()> {
        let i = self.dims.index(c);
        if self.owner[i] != FREE && m != 0 {
            return Err(ClayError::ObstacleWithMass { coords: c, mass: m });
        }
        let total = self.total_mass_u64() - self.mass[i] as u64 + m as u64;
        if total > u32::MAX as u64 {
            return Err(ClayError::MassOverflow { total });
        }
        self.mass[i] = m;
        Ok(())
    }

    /// Makes an empty free cell a wall.
    pub fn set_wall(&mut self, c: [usize; 3]) -> Result<()> {
        let i = self.dims.index(c);
        if self.mass[i] != 0 {
            return Err(ClayError::ObstacleWithMass { coords: c, mass: self.mass[i] });
        }
        self.owner[i] = WALL;
        Ok(())
    }
}
