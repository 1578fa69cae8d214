//! Whole frames out of a `Watch` stream. A stream starts with a keyframe
//! (the whole grid); later frames carry only the rows that changed, and a
//! frame larger than a message is split over several (`partial` on all but
//! the last). [`Assembler`] applies them in order and says when a frame is
//! whole.
//!
//! Decoding a message into a grid is [`clay_proto::grid::apply_frame`]:
//! it stays in `clay-proto` because the server uses the same [`Grid`] to
//! cut its frames and applies its own encoded parts with it to check them,
//! and the server does not depend on this crate. It is re-exported here.

pub use clay_proto::grid::{FrameError, Grid, MAX_GRID_CELLS, apply_frame};

use crate::pb;

/// What a whole frame says besides its grid.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameHead {
    pub step: u64,
    pub total_mass: u64,
    pub stable: bool,
    /// The session's state (`pb::SessionState`) when it was published.
    pub state: i32,
    /// The frame replaced the grid (the first of a stream, or a resize).
    pub keyframe: bool,
    /// Frames published since the one before that this viewer skipped.
    pub skipped: u64,
    pub published_us: u64,
    pub tools: Vec<pb::ToolState>,
    /// Tile bytes (masses and obstacle codes) of all its messages.
    pub bytes: usize,
}

impl FrameHead {
    /// The session was at rest (stable or capped) when this was published:
    /// no new frame comes until something changes.
    pub fn at_rest(&self) -> bool {
        crate::command::at_rest(self.state)
    }
}

/// A viewer's grid, rebuilt from the messages of one `Watch` stream.
#[derive(Default)]
pub struct Assembler {
    grid: Option<Grid>,
    /// Of the frame under way: its first message's flags, bytes so far.
    open: Option<(bool, u64, usize)>,
}

impl Assembler {
    pub fn new() -> Assembler {
        Assembler::default()
    }

    /// Applies one message; the frame's head once it is whole.
    pub fn push(&mut self, frame: &pb::Frame) -> Result<Option<FrameHead>, FrameError> {
        apply_frame(&mut self.grid, frame)?;
        let size: usize = frame.tiles.iter().map(|t| t.mass.len() + t.obstacle.len()).sum();
        let (keyframe, skipped, bytes) = self.open.take().unwrap_or((frame.keyframe, frame.skipped, 0));
        if frame.partial {
            self.open = Some((keyframe, skipped, bytes + size));
            return Ok(None);
        }
        Ok(Some(FrameHead {
            step: frame.step,
            total_mass: frame.total_mass,
            stable: frame.stable,
            state: frame.state,
            keyframe,
            skipped,
            published_us: frame.published_us,
            tools: frame.tools.clone(),
            bytes: bytes + size,
        }))
    }

    /// The grid as the last whole frame left it (or with the rows of the
    /// frame under way).
    pub fn grid(&self) -> Option<&Grid> {
        self.grid.as_ref()
    }

    /// Forgets the frame under way: a new stream starts with a keyframe.
    pub fn restart(&mut self) {
        self.open = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn message(keyframe: bool, partial: bool, row: u32, mass: u32, state: pb::SessionState) -> pb::Frame {
        pb::Frame {
            step: 4,
            keyframe,
            partial,
            width: 2,
            height: 2,
            state: state as i32,
            tiles: vec![pb::Tile {
                row_start: row,
                rows: 1,
                mass: [mass, mass].map(u32::to_le_bytes).concat(),
                obstacle: vec![0, 2],
            }],
            ..Default::default()
        }
    }

    #[test]
    fn a_split_keyframe_is_whole_at_its_last_message_and_deltas_overwrite_rows() {
        let mut a = Assembler::new();
        assert_eq!(a.push(&message(true, true, 0, 5, pb::SessionState::Running)).unwrap(), None);
        let head = a.push(&message(false, false, 1, 7, pb::SessionState::Running)).unwrap().unwrap();
        assert!(head.keyframe && !head.at_rest());
        assert_eq!(head.bytes, 2 * (8 + 2));
        assert_eq!(a.grid().unwrap().mass, vec![5, 5, 7, 7]);
        assert_eq!(a.grid().unwrap().obstacle, vec![0, 2, 0, 2]);
        let head = a.push(&message(false, false, 0, 1, pb::SessionState::Stable)).unwrap().unwrap();
        assert!(!head.keyframe && head.at_rest());
        assert_eq!(a.grid().unwrap().total_mass(), 16);
        // A tile past the grid is refused.
        assert!(a.push(&message(false, false, 2, 1, pb::SessionState::Stable)).is_err());
    }
}
