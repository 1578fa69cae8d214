//! The client side of `Watch`: a viewer's grid, rebuilt from a keyframe and
//! the delta frames after it. Clients (the `clay` CLI, tests, anyone) need
//! only this crate to decode frames, nothing of the server.

use crate::v1 as pb;

/// A frame's grid: `width × height` cells, row by row. Obstacle codes: 0
/// free, 1 wall, 2 tool.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    pub width: usize,
    pub height: usize,
    pub mass: Vec<u32>,
    pub obstacle: Vec<u8>,
}

/// Why a frame does not fit the grid it is applied to.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrameError(pub String);

impl std::fmt::Display for FrameError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FrameError {}

/// Cells a decoded grid may have: a frame that claims more is refused
/// before anything is allocated.
pub const MAX_GRID_CELLS: usize = 1 << 28;

/// Applies one frame message to a viewer's grid. A keyframe (its first
/// message) replaces the grid; every message's tiles overwrite their rows.
/// A frame split into several messages (`partial` on all but the last) is
/// whole once its last message is applied.
pub fn apply_frame(grid: &mut Option<Grid>, frame: &pb::Frame) -> Result<(), FrameError> {
    let (w, h) = (frame.width as usize, frame.height as usize);
    let cells = w
        .checked_mul(h)
        .filter(|&c| c <= MAX_GRID_CELLS)
        .ok_or_else(|| FrameError(format!("frame is {w}x{h}, more than {MAX_GRID_CELLS} cells")))?;
    if frame.keyframe || grid.is_none() {
        *grid = Some(Grid { width: w, height: h, mass: vec![0; cells], obstacle: vec![0; cells] });
    }
    let g = grid.as_mut().expect("set above");
    if (g.width, g.height) != (w, h) {
        return Err(FrameError(format!("frame is {w}x{h}, the grid {}x{}", g.width, g.height)));
    }
    for t in &frame.tiles {
        let r0 = t.row_start as usize;
        let rows = t.rows as usize;
        if r0.checked_add(rows).is_none_or(|end| end > h)
            || t.mass.len() != rows * w * 4
            || t.obstacle.len() != rows * w
        {
            return Err(FrameError(format!("tile at row {r0} does not fit the {w}x{h} grid")));
        }
        for (k, m) in t.mass.chunks_exact(4).enumerate() {
            g.mass[r0 * w + k] = u32::from_le_bytes([m[0], m[1], m[2], m[3]]);
        }
        g.obstacle[r0 * w..(r0 + rows) * w].copy_from_slice(&t.obstacle);
    }
    Ok(())
}

impl Grid {
    /// Total mass of the grid's cells.
    pub fn total_mass(&self) -> u64 {
        self.mass.iter().map(|&m| m as u64).sum()
    }
}
