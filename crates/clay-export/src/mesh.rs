//! The clay's surface as a closed triangle mesh (see the crate docs for the
//! method): occupancy, topology repair, Naive Surface Nets, and the checks
//! that tests and tools run on the result.

use clay_core::{Dims, Lattice};
use fast_surface_nets::ndshape::RuntimeShape;
use fast_surface_nets::{SignedDistance, SurfaceNetsBuffer, surface_nets};

use crate::error::{ExportError, Result};

/// One sample of the padded grid: clay or not. Surface nets reads it as a
/// signed distance of -1 (inside) or +1 (outside), so every crossing lies at
/// the midpoint of its edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Occupancy(bool);

impl From<Occupancy> for f32 {
    fn from(o: Occupancy) -> f32 {
        if o.0 { -1.0 } else { 1.0 }
    }
}

impl SignedDistance for Occupancy {
    fn is_negative(self) -> bool {
        self.0
    }
}

/// A triangle mesh in lattice units, `z` up.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    vertices: Vec<[f32; 3]>,
    triangles: Vec<[u32; 3]>,
    cells: u64,
    filled: u64,
}

/// The surface of the cells with `mass ≥ level` of a 3D lattice.
pub fn mesh(lattice: &Lattice, level: u32) -> Result<Mesh> {
    if level == 0 {
        return Err(ExportError::Level);
    }
    let mass = lattice.mass();
    Mesh::of_cells(lattice.dims(), |i| mass[i] >= level)
}

/// Padding of the grid below and above the lattice on each axis. Surface
/// nets makes no face on the last plane of cubes of its grid (so that chunks
/// can be joined), hence two layers above.
const PAD_LOW: usize = 1;
const PAD_HIGH: usize = 2;

impl Mesh {
    /// The surface of the cells of a 3D lattice for which `inside(i)` holds
    /// (`i` the linear index).
    pub fn of_cells(dims: Dims, inside: impl Fn(usize) -> bool) -> Result<Mesh> {
        if dims.rank() != 3 {
            return Err(ExportError::NotThreeD { dims: dims.to_string() });
        }
        let n = dims.sides();
        let p = n.map(|s| s + PAD_LOW + PAD_HIGH);
        let samples = p.iter().try_fold(1u64, |acc, &s| acc.checked_mul(s as u64)).unwrap_or(u64::MAX);
        if samples > u32::MAX as u64 {
            return Err(ExportError::TooLarge {
                what: "lattice for a surface",
                detail: format!("{dims} padded to {}x{}x{} is more than {} samples", p[0], p[1], p[2], u32::MAX),
            });
        }
        let mut grid = vec![Occupancy(false); samples as usize];
        let mut cells = 0u64;
        for z in 0..n[2] {
            for y in 0..n[1] {
                let row = dims.index([0, y, z]);
                let base = PAD_LOW + p[0] * ((y + PAD_LOW) + p[1] * (z + PAD_LOW));
                for x in 0..n[0] {
                    if inside(row + x) {
                        grid[base + x] = Occupancy(true);
                        cells += 1;
                    }
                }
            }
        }
        let filled = repair(&mut grid, p);
        let shape = RuntimeShape::<u32, 3>::new(p.map(|s| s as u32));
        let mut buffer = SurfaceNetsBuffer::default();
        surface_nets(&grid, &shape, [0; 3], p.map(|s| s as u32 - 1), &mut buffer);
        drop(grid);
        let offset = PAD_LOW as f32 - 0.5; // sample `s` is the centre of cell `s - PAD_LOW`
        let vertices = buffer.positions.iter().map(|v| v.map(|c| c - offset)).collect();
        // Surface nets winds its triangles counter-clockwise seen from the
        // negative side's outside — the clay's: normals point out.
        let triangles = buffer.indices.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect();
        Ok(Mesh { vertices, triangles, cells, filled })
    }

    pub fn vertices(&self) -> &[[f32; 3]] {
        &self.vertices
    }

    /// Triangles as vertex indices, counter-clockwise seen from outside.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    pub fn is_empty(&self) -> bool {
        self.triangles.is_empty()
    }

    /// Cells that counted as inside.
    pub fn cells(&self) -> u64 {
        self.cells
    }

    /// Empty cells filled to remove the configurations surface nets cannot
    /// mesh as a manifold (cells touching only along an edge or at a corner).
    pub fn filled_cells(&self) -> u64 {
        self.filled
    }

    fn edges(&self) -> impl Iterator<Item = (u32, u32)> + '_ {
        self.triangles.iter().flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
    }

    /// Every edge is shared by exactly two triangles (and no triangle
    /// repeats a vertex): the mesh is closed.
    pub fn is_watertight(&self) -> bool {
        if self.triangles.iter().any(|t| t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
            return false;
        }
        let mut edges: Vec<(u32, u32)> = self.edges().map(|(a, b)| (a.min(b), a.max(b))).collect();
        edges.sort_unstable();
        edges.chunk_by(|a, b| a == b).all(|run| run.len() == 2)
    }

    /// Each directed edge is used once and its reverse once: neighbouring
    /// triangles agree on the orientation (with [`Mesh::is_watertight`]).
    pub fn is_consistently_oriented(&self) -> bool {
        let mut directed: Vec<(u32, u32)> = self.edges().collect();
        directed.sort_unstable();
        directed.windows(2).all(|w| w[0] != w[1])
            && directed.iter().all(|&(a, b)| directed.binary_search(&(b, a)).is_ok())
    }

    /// Watertight, consistently oriented, and the triangles around each
    /// vertex form a single fan: a closed 2-manifold.
    pub fn is_manifold(&self) -> bool {
        if !self.is_watertight() || !self.is_consistently_oriented() {
            return false;
        }
        // (vertex, link edge a → b) for every corner of every triangle.
        let mut corners: Vec<(u32, u32, u32)> =
            self.triangles.iter().flat_map(|&[a, b, c]| [(a, b, c), (b, c, a), (c, a, b)]).collect();
        corners.sort_unstable();
        corners.chunk_by(|x, y| x.0 == y.0).all(|fan| {
            // Follow the link from its first edge; it must come back after
            // visiting every edge of the fan.
            let (start, mut at) = (fan[0].1, fan[0].2);
            let mut steps = 1;
            while at != start {
                match fan.iter().find(|e| e.1 == at) {
                    Some(e) if steps < fan.len() => {
                        at = e.2;
                        steps += 1;
                    }
                    _ => return false,
                }
            }
            steps == fan.len()
        })
    }

    fn corners(&self, t: &[u32; 3]) -> [[f64; 3]; 3] {
        t.map(|v| self.vertices[v as usize].map(f64::from))
    }

    /// Twice the area vector of a triangle (its normal, not normalised).
    pub fn triangle_normal(&self, t: usize) -> [f64; 3] {
        let [a, b, c] = self.corners(&self.triangles[t]);
        cross(sub(b, a), sub(c, a))
    }

    /// The volume enclosed, positive when the triangles are wound
    /// counter-clockwise seen from outside.
    pub fn signed_volume(&self) -> f64 {
        let Some(r) = self.vertices.first().map(|v| v.map(f64::from)) else { return 0.0 };
        self.triangles
            .iter()
            .map(|t| {
                let [a, b, c] = self.corners(t).map(|p| sub(p, r));
                dot(a, cross(b, c))
            })
            .sum::<f64>()
            / 6.0
    }

    pub fn area(&self) -> f64 {
        (0..self.triangles.len()).map(|t| norm(self.triangle_normal(t))).sum::<f64>() / 2.0
    }

    /// Unit normals at the vertices: the area-weighted mean of the normals of
    /// the triangles around each.
    pub fn vertex_normals(&self) -> Vec<[f32; 3]> {
        let mut sum = vec![[0f64; 3]; self.vertices.len()];
        for (k, t) in self.triangles.iter().enumerate() {
            let n = self.triangle_normal(k);
            for &v in t {
                sum[v as usize] = add(sum[v as usize], n);
            }
        }
        sum.into_iter().map(|n| unit(n).map(|c| c as f32)).collect()
    }
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
pub(crate) fn add(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}
/// `a` scaled to length 1 (zero stays zero).
pub(crate) fn unit(a: [f64; 3]) -> [f64; 3] {
    let l = norm(a);
    if l > 0.0 { a.map(|c| c / l) } else { a }
}

/// For each of the 256 patterns of a 2×2×2 window of samples (bit `k` set
/// where corner `k = dx + 2·dy + 4·dz` is inside), the corner to fill to move
/// towards a pattern surface nets meshes as a disk, or `NONE` when it
/// already does.
const NONE: u8 = u8::MAX;
const FILL: [u8; 256] = fill_table();

const fn inside(mask: u8, k: u8) -> bool {
    mask >> k & 1 == 1
}

const fn fill_choice(mask: u8) -> u8 {
    // A checkerboard face: two diagonal corners inside, two outside.
    let mut axis = 0;
    while axis < 3 {
        let (b, c) = ((axis + 1) % 3, (axis + 2) % 3);
        let (b, c) = if b < c { (b, c) } else { (c, b) };
        let mut side = 0;
        while side < 2 {
            let k0 = (side << axis) as u8;
            let (k1, k2, k3) = (k0 | 1 << b, k0 | 1 << c, k0 | 1 << b | 1 << c);
            if inside(mask, k0) && inside(mask, k3) && !inside(mask, k1) && !inside(mask, k2) {
                return k1;
            }
            if inside(mask, k1) && inside(mask, k2) && !inside(mask, k0) && !inside(mask, k3) {
                return k0;
            }
            side += 1;
        }
        axis += 1;
    }
    // Two opposite corners inside (or outside), alone.
    let count = mask.count_ones();
    let mut k = 0u8;
    while k < 4 {
        let pair = (1u8 << k) | (1u8 << (7 - k));
        if count == 2 && mask == pair {
            return k ^ 1;
        }
        if count == 6 && !mask == pair {
            return k;
        }
        k += 1;
    }
    NONE
}

const fn fill_table() -> [u8; 256] {
    let mut t = [NONE; 256];
    let mut m = 0;
    while m < 256 {
        t[m] = fill_choice(m as u8);
        m += 1;
    }
    t
}

/// Fills empty samples until no 2×2×2 window needs it (see [`FILL`]); returns
/// how many. Every fill lies inside the lattice (a pattern that needs one has
/// two inside samples spanning the window, and padding is never inside), so
/// the padding stays empty and the surface closed. Each fill re-examines the
/// eight windows around it: the work is linear in the grid plus the fills.
fn repair(grid: &mut [Occupancy], p: [usize; 3]) -> u64 {
    let stride = [1, p[0], p[0] * p[1]];
    let corner = |w: usize, k: u8| {
        w + (k as usize & 1) * stride[0] + (k as usize >> 1 & 1) * stride[1] + (k as usize >> 2) * stride[2]
    };
    let mask = |grid: &[Occupancy], w: usize| (0..8u8).fold(0u8, |m, k| m | (grid[corner(w, k)].0 as u8) << k);
    let mut filled = 0;
    let mut pending: Vec<usize> = Vec::new();
    let mut fix = |grid: &mut [Occupancy], w: usize, pending: &mut Vec<usize>| {
        loop {
            let k = FILL[mask(grid, w) as usize];
            if k == NONE {
                return;
            }
            let s = corner(w, k);
            grid[s] = Occupancy(true);
            filled += 1;
            for d in 0..8u8 {
                // `s` is a lattice sample, so all eight windows around it exist.
                pending.push(s - corner(0, d));
            }
        }
    };
    for z in 0..p[2] - 1 {
        for y in 0..p[1] - 1 {
            for x in 0..p[0] - 1 {
                fix(grid, x + stride[1] * y + stride[2] * z, &mut pending);
            }
        }
    }
    while let Some(w) = pending.pop() {
        fix(grid, w, &mut pending);
    }
    filled
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Repeated fills turn every window pattern into one without a
    /// checkerboard face or a lone opposite pair, only ever adding corners.
    #[test]
    fn every_pattern_repairs_in_a_few_fills() {
        for m in 0..=255u8 {
            let mut mask = m;
            let mut fills = 0;
            while FILL[mask as usize] != NONE {
                let k = FILL[mask as usize];
                assert_eq!(mask >> k & 1, 0, "pattern {m:#010b}: fills an inside corner");
                mask |= 1 << k;
                fills += 1;
                assert!(fills <= 4, "pattern {m:#010b} needs more than 4 fills");
            }
        }
        assert_eq!(FILL[0b0000_0000], NONE);
        assert_eq!(FILL[0b1111_1111], NONE);
        assert_eq!(FILL[0b1000_0001], 1); // opposite corners 0 and 7
        assert_eq!(FILL[0b0000_1001], 1); // checkerboard face z = 0
    }
}
