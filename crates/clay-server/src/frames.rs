//! Density frames for viewers: a grid cut from the lattice (the 2D lattice,
//! a 3D plane, or the whole volume; optionally downsampled), sent as a
//! keyframe and then as deltas carrying only the row tiles that changed
//! since the frame before. Masses travel as little-endian `u32` bytes and
//! obstacles as one byte a cell: no per-cell message. A frame larger than
//! the message limit leaves as several messages, split between tiles
//! (`partial` on all but the last). Decoding is `clay_proto::grid`.
//!
//! Cost follows change: a publication says which bands of layers changed
//! since which publication (`published::Frozen`), and an encoder refreshes
//! only the grid rows in those bands, compares only them, and sends only
//! the tiles that differ.

use clay_core::Dims;
use clay_core::lattice::{FREE, WALL};
pub use clay_proto::grid::{Grid, apply_frame};
use clay_proto::v1 as pb;

use crate::convert;
use crate::error::ServiceError;
use crate::published::Frozen;
use crate::session::Published;

/// Rows of the grid per tile (fewer where rows are so wide that a tile
/// would not fit a message).
pub const TILE_ROWS: usize = 4;
/// Bytes per cell on the wire: a `u32` mass and an obstacle byte.
const CELL_BYTES: usize = 5;
/// Room in a message for everything but the tiles' cells.
const FRAME_SLACK: usize = 16 * 1024;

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
    tile_rows: usize,
    /// Bytes of tiles one message may carry.
    budget: usize,
}

impl View {
    /// A view of `lattice` whose frames go out in messages of at most
    /// `max_message_bytes`.
    pub fn new(
        lattice: &Frozen,
        slice: Option<&pb::SliceSpec>,
        downsample: u32,
        max_message_bytes: usize,
    ) -> Result<View, ServiceError> {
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
        let width = match cut {
            Cut::Plane { normal: 0, .. } => d.ny(),
            _ => d.nx(),
        }
        .div_ceil(step);
        let budget = max_message_bytes.saturating_sub(FRAME_SLACK).max(1024);
        let row_bytes = width * CELL_BYTES;
        if row_bytes > budget {
            return Err(ServiceError::ResourceExhausted(format!(
                "a row of this view holds {row_bytes} bytes, more than the message limit of {max_message_bytes}; \
                 downsample it"
            )));
        }
        Ok(View { cut, step, tile_rows: (budget / row_bytes).clamp(1, TILE_ROWS), budget })
    }
}

fn obstacle_code(owner: u8) -> u8 {
    match owner {
        FREE => 0,
        WALL => 1,
        _ => 2,
    }
}

impl View {
    /// The grid's width and height for a lattice of `d`.
    fn shape(&self, d: Dims) -> (usize, usize) {
        let [nx, ny, nz] = d.sides();
        let k = self.step;
        match self.cut {
            Cut::Whole2d => (nx.div_ceil(k), ny.div_ceil(k)),
            Cut::Volume => (nx.div_ceil(k), ny.div_ceil(k) * nz.div_ceil(k)),
            Cut::Plane { normal, .. } => {
                let (u, v) = plane_axes(normal);
                (d.sides()[u].div_ceil(k), d.sides()[v].div_ceil(k))
            }
        }
    }

    /// The lattice layer (index along the vertical axis) of grid row `r`.
    fn row_layer(&self, d: Dims, r: usize) -> usize {
        let k = self.step;
        match self.cut {
            Cut::Whole2d => r * k,
            Cut::Volume => (r / d.ny().div_ceil(k)) * k,
            Cut::Plane { normal, index } => {
                if normal == d.vertical_axis() {
                    index
                } else {
                    r * k
                }
            }
        }
    }

    /// The linear indices of grid row `r`'s cells, left to right.
    fn row_cells(&self, d: Dims, r: usize) -> impl Iterator<Item = usize> + '_ {
        let k = self.step;
        let [nx, ny, _] = d.sides();
        let (u, fixed) = match self.cut {
            Cut::Whole2d => (0, [0, r * k, 0]),
            Cut::Volume => {
                let rows_per_z = ny.div_ceil(k);
                (0, [0, (r % rows_per_z) * k, (r / rows_per_z) * k])
            }
            Cut::Plane { normal, index } => {
                let (u, v) = plane_axes(normal);
                let mut c = [0; 3];
                c[normal] = index;
                c[v] = r * k;
                (u, c)
            }
        };
        let side = if u == 0 { nx } else { d.sides()[u] };
        (0..side).step_by(k).map(move |a| {
            let mut c = fixed;
            c[u] = a;
            d.index(c)
        })
    }
}

fn plane_axes(normal: usize) -> (usize, usize) {
    match normal {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// Grid row `r`'s masses and obstacle codes, left to right.
fn row_values<'a>(cells: &'a Frozen, view: &'a View, r: usize) -> impl Iterator<Item = (u32, u8)> + 'a {
    view.row_cells(cells.dims(), r).map(|i| (cells.mass_at(i), obstacle_code(cells.owner_at(i))))
}

/// Cuts the grid a view shows out of a published state.
pub fn grid(cells: &Frozen, view: &View) -> Grid {
    let d = cells.dims();
    let (width, height) = view.shape(d);
    let mut g =
        Grid { width, height, mass: Vec::with_capacity(width * height), obstacle: Vec::with_capacity(width * height) };
    for r in 0..height {
        for (m, o) in row_values(cells, view, r) {
            g.mass.push(m);
            g.obstacle.push(o);
        }
    }
    g
}

fn tile(grid: &Grid, t: usize, tile_rows: usize) -> pb::Tile {
    let r0 = t * tile_rows;
    let r1 = (r0 + tile_rows).min(grid.height);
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

    /// The next frame as one or more messages: a keyframe first, then the
    /// tiles that differ from the grid last sent. `None` when nothing
    /// changed (no frame is due).
    pub fn frame(&mut self, p: &Published) -> Option<Vec<pb::Frame>> {
        let rows = self.view.tile_rows;
        let keyframe = self.last.is_none();
        let (g, changed) = match (self.last.take(), self.last_seq) {
            (Some(mut g), Some(seen)) => {
                // Only the rows in bands changed since the frame last sent
                // are read again, and only they are compared.
                let d = p.lattice.dims();
                let mut changed = Vec::new();
                let mut row = vec![(0u32, 0u8); g.width];
                for r in 0..g.height {
                    if p.lattice.layer_changed_at(self.view.row_layer(d, r)) <= seen {
                        continue;
                    }
                    for (slot, v) in row.iter_mut().zip(row_values(&p.lattice, &self.view, r)) {
                        *slot = v;
                    }
                    let cells = r * g.width..(r + 1) * g.width;
                    let differs = g.mass[cells.clone()]
                        .iter()
                        .zip(&g.obstacle[cells.clone()])
                        .ne(row.iter().map(|(m, o)| (m, o)));
                    if differs {
                        for ((m, o), (nm, no)) in g.mass[cells.clone()].iter_mut().zip(&mut g.obstacle[cells]).zip(&row)
                        {
                            *m = *nm;
                            *o = *no;
                        }
                        if changed.last() != Some(&(r / rows)) {
                            changed.push(r / rows);
                        }
                    }
                }
                (g, changed)
            }
            _ => {
                let g = grid(&p.lattice, &self.view);
                let tiles = g.height.div_ceil(rows);
                (g, (0..tiles).collect())
            }
        };
        let skipped = self.last_seq.map_or(0, |s| p.seq.saturating_sub(s + 1));
        if !keyframe && changed.is_empty() && self.last_seq == Some(p.seq) {
            self.last = Some(g);
            return None;
        }
        self.last_seq = Some(p.seq);
        let header = |tiles: Vec<pb::Tile>, first: bool| pb::Frame {
            step: p.step,
            total_mass: p.total_mass,
            stable: p.state == crate::session::RunState::Stable,
            keyframe: keyframe && first,
            width: g.width as u32,
            height: g.height as u32,
            tiles,
            tools: convert::tool_states(&p.tools),
            skipped,
            published_us: p.published_us,
            partial: false,
            state: convert::state_to_pb(p.state) as i32,
        };
        let tile_bytes = rows * g.width * CELL_BYTES;
        let per_message = (self.view.budget / tile_bytes.max(1)).max(1);
        let mut parts: Vec<pb::Frame> = changed
            .chunks(per_message)
            .enumerate()
            .map(|(k, ts)| header(ts.iter().map(|&t| tile(&g, t, rows)).collect(), k == 0))
            .collect();
        if parts.is_empty() {
            parts.push(header(Vec::new(), true));
        }
        let last = parts.len() - 1;
        for f in &mut parts[..last] {
            f.partial = true;
        }
        self.last = Some(g);
        Some(parts)
    }
}
