//! Density frames for viewers: a grid cut from the lattice (the 2D lattice,
//! a 3D plane, or the whole volume; optionally downsampled), sent as a
//! keyframe and then as deltas carrying only the row tiles that changed
//! since the frame before. Masses travel as little-endian `u32` bytes and
//! obstacles as one byte a cell: no per-cell message.

use clay_core::Lattice;
use clay_core::lattice::{FREE, WALL};
use clay_proto::v1 as pb;

use crate::convert;
use crate::error::ServiceError;
use crate::session::Published;

/// Rows of the grid per tile.
pub const TILE_ROWS: usize = 4;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Cut {
    Whole2d,
    Plane { normal: usize, index: usize },
    Volume,
}

/// What a viewer asked to see, validated against the lattice.
#[derive(Clone, Copy, Debug)]
pub struct View {
    cut: Cut,
    step: usize,
}

impl View {
    pub fn new(lattice: &Lattice, slice: Option<&pb::SliceSpec>, downsample: u32) -> Result<View, ServiceError> {
        let d = lattice.dims();
        let step = downsample.max(1) as usize;
        if step > 64 {
            return Err(ServiceError::invalid("downsample", format!("{step} is more than 64")));
        }
        let cut = if d.rank() == 2 {
            Cut::Whole2d
        } else {
            match slice {
                Some(s) if s.full_volume => Cut::Volume,
                Some(s) => {
                    let normal = convert::axis(s.axis, "slice.axis")?.index();
                    let side = d.sides()[normal];
                    let index = s.index.map(|i| i as usize).unwrap_or(side / 2);
                    if index >= side {
                        return Err(ServiceError::invalid("slice.index", format!("{index} is outside 0..{side}")));
                    }
                    Cut::Plane { normal, index }
                }
                None => Cut::Plane { normal: 1, index: d.ny() / 2 },
            }
        };
        Ok(View { cut, step })
    }
}

/// A frame's grid: `width × height` cells, row by row.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    pub width: usize,
    pub height: usize,
    pub mass: Vec<u32>,
    pub obstacle: Vec<u8>,
}

fn obstacle_code(owner: u8) -> u8 {
    match owner {
        FREE => 0,
        WALL => 1,
        _ => 2,
    }
}

/// Cuts the grid a view shows out of a lattice.
pub fn grid(lattice: &Lattice, view: &View) -> Grid {
    let d = lattice.dims();
    let [nx, ny, nz] = d.sides();
    let k = view.step;
    let take = |n: usize| (0..n).step_by(k);
    let mut cells = Vec::new();
    let (width, height);
    match view.cut {
        Cut::Whole2d => {
            width = nx.div_ceil(k);
            height = ny.div_ceil(k);
            for y in take(ny) {
                cells.extend(take(nx).map(|x| d.index([x, y, 0])));
            }
        }
        Cut::Volume => {
            width = nx.div_ceil(k);
            height = ny.div_ceil(k) * nz.div_ceil(k);
            for z in take(nz) {
                for y in take(ny) {
                    cells.extend(take(nx).map(|x| d.index([x, y, z])));
                }
            }
        }
        Cut::Plane { normal, index } => {
            let (u, v) = match normal {
                0 => (1, 2),
                1 => (0, 2),
                _ => (0, 1),
            };
            let sides = d.sides();
            width = sides[u].div_ceil(k);
            height = sides[v].div_ceil(k);
            for b in take(sides[v]) {
                for a in take(sides[u]) {
                    let mut c = [0; 3];
                    c[normal] = index;
                    c[u] = a;
                    c[v] = b;
                    cells.push(d.index(c));
                }
            }
        }
    }
    Grid {
        width,
        height,
        mass: cells.iter().map(|&i| lattice.mass()[i]).collect(),
        obstacle: cells.iter().map(|&i| obstacle_code(lattice.owner()[i])).collect(),
    }
}

fn tile(grid: &Grid, t: usize) -> pb::Tile {
    let r0 = t * TILE_ROWS;
    let r1 = (r0 + TILE_ROWS).min(grid.height);
    let cells = r0 * grid.width..r1 * grid.width;
    pb::Tile {
        row_start: r0 as u32,
        rows: (r1 - r0) as u32,
        mass: grid.mass[cells.clone()].iter().flat_map(|m| m.to_le_bytes()).collect(),
        obstacle: grid.obstacle[cells].to_vec(),
    }
}

/// Turns published states into the frames of one viewer.
pub struct FrameEncoder {
    view: View,
    last: Option<Grid>,
    last_seq: Option<u64>,
}

impl FrameEncoder {
    pub fn new(view: View) -> FrameEncoder {
        FrameEncoder { view, last: None, last_seq: None }
    }

    /// The next frame: a keyframe first, then the tiles that differ from the
    /// grid last sent. `None` when nothing changed (no frame is due).
    pub fn frame(&mut self, p: &Published) -> Option<pb::Frame> {
        let g = grid(&p.lattice, &self.view);
        let tiles = g.height.div_ceil(TILE_ROWS);
        let keyframe = self.last.is_none();
        let changed: Vec<usize> = match &self.last {
            None => (0..tiles).collect(),
            Some(prev) => (0..tiles)
                .filter(|&t| {
                    let cells = t * TILE_ROWS * g.width..((t + 1) * TILE_ROWS).min(g.height) * g.width;
                    prev.mass[cells.clone()] != g.mass[cells.clone()]
                        || prev.obstacle[cells.clone()] != g.obstacle[cells]
                })
                .collect(),
        };
        let skipped = self.last_seq.map_or(0, |s| p.seq.saturating_sub(s + 1));
        if !keyframe && changed.is_empty() && self.last_seq == Some(p.seq) {
            return None;
        }
        self.last_seq = Some(p.seq);
        let frame = pb::Frame {
            step: p.step,
            total_mass: p.lattice.total_mass() as u64,
            stable: p.stable,
            keyframe,
            width: g.width as u32,
            height: g.height as u32,
            tiles: changed.iter().map(|&t| tile(&g, t)).collect(),
            tools: p.tools.clone(),
            skipped,
            published_us: p.published_us,
        };
        self.last = Some(g);
        Some(frame)
    }
}

/// Applies a frame to a viewer's grid (a keyframe replaces it): what a
/// client does, here for tests and the `clay` client.
pub fn apply_frame(grid: &mut Option<Grid>, frame: &pb::Frame) -> Result<(), String> {
    let (w, h) = (frame.width as usize, frame.height as usize);
    if frame.keyframe || grid.is_none() {
        *grid = Some(Grid { width: w, height: h, mass: vec![0; w * h], obstacle: vec![0; w * h] });
    }
    let g = grid.as_mut().expect("set above");
    if (g.width, g.height) != (w, h) {
        return Err(format!("frame is {w}x{h}, the grid {}x{}", g.width, g.height));
    }
    for t in &frame.tiles {
        let r0 = t.row_start as usize;
        let rows = t.rows as usize;
        if r0 + rows > h || t.mass.len() != rows * w * 4 || t.obstacle.len() != rows * w {
            return Err(format!("tile at row {r0} does not fit"));
        }
        for (k, m) in t.mass.chunks_exact(4).enumerate() {
            g.mass[r0 * w + k] = u32::from_le_bytes([m[0], m[1], m[2], m[3]]);
        }
        g.obstacle[r0 * w..(r0 + rows) * w].copy_from_slice(&t.obstacle);
    }
    Ok(())
}
