//! Density frames for viewers: a grid cut from the lattice (the 2D lattice,
//! a 3D plane, or the whole volume; optionally downsampled), sent as a
//! keyframe and then as deltas carrying only the row tiles that changed
//! since the frame before. Masses travel as little-endian `u32` bytes and
//! obstacles as one byte a cell: no per-cell message. A frame larger than
//! the message limit leaves as several messages, split between tiles
//! (`partial` on all but the last), each at most the limit encoded, its
//! envelope (header, tools, every tile's key and lengths) counted. Decoding
//! is `clay_proto::grid`.
//!
//! Cost follows change: a publication says which bands of layers changed
//! since which publication (`published::Frozen`), and an encoder refreshes
//! only the grid rows in those bands, compares only them, and sends only
//! the tiles that differ. Viewers of one view that saw the same frame get
//! the next one encoded once ([`SharedFrames`]): the others apply its tiles
//! to their grids instead of reading the lattice.

use std::collections::HashMap;
use std::sync::Arc;

use clay_core::Dims;
use clay_core::lattice::{FREE, WALL};
pub use clay_proto::grid::{Grid, apply_frame};
use clay_proto::size;
use clay_proto::v1 as pb;

use super::convert;
use crate::error::ServiceError;
use crate::session::{Frozen, Published};

/// Rows of the grid per tile (fewer where rows are so wide that a tile
/// would not fit a message).
pub const TILE_ROWS: usize = 4;
/// Bytes per cell on the wire: a `u32` mass and an obstacle byte.
const CELL_BYTES: usize = 5;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
enum Cut {
    Whole2d,
    Plane { normal: usize, index: usize },
    Volume,
}

/// What a viewer asked to see, validated against the lattice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct View {
    cut: Cut,
    step: usize,
    tile_rows: usize,
    /// The largest message, encoded: frames are cut under it.
    max_message: usize,
}

/// The most a frame's message takes without its tiles: every scalar field
/// at its widest and the most tools a scene holds, at the widest positions.
fn header_bound() -> usize {
    let p = pb::Point { x: i64::MIN, y: i64::MIN, z: i64::MIN };
    let tool = pb::ToolState { id: u32::MAX, position: Some(p) };
    let f = pb::Frame {
        step: u64::MAX,
        total_mass: u64::MAX,
        stable: true,
        keyframe: true,
        width: u32::MAX,
        height: u32::MAX,
        tiles: Vec::new(),
        tools: vec![tool; clay_core::tool::MAX_TOOLS],
        skipped: u64::MAX,
        published_us: u64::MAX,
        partial: true,
        state: i32::MAX,
    };
    size::encoded_len(&f)
}

/// The most a tile of `rows` rows of `width` cells adds to a message.
fn tile_bound(width: usize, rows: usize) -> usize {
    let cells = width * rows;
    let t = pb::Tile { row_start: u32::MAX, rows: rows as u32, mass: Vec::new(), obstacle: Vec::new() };
    // The empty tile's scalars, plus both byte fields at their lengths, in
    // the tile's own length prefix.
    let body = size::encoded_len(&t) + size::bytes_field_len(4 * cells) + size::bytes_field_len(cells);
    1 + varint_len(body) + body
}

fn varint_len(n: usize) -> usize {
    (64 - (n as u64 | 1).leading_zeros() as usize).div_ceil(7)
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
        // A message must hold the widest header and at least one tile.
        let room = max_message_bytes.saturating_sub(header_bound());
        let Some(tile_rows) = (1..=TILE_ROWS).rev().find(|&r| tile_bound(width, r) <= room) else {
            return Err(ServiceError::ResourceExhausted(format!(
                "a row of this view takes {} bytes encoded ({} cells of {CELL_BYTES} bytes and its envelope), \
                 more than the message limit of {max_message_bytes} leaves beside a frame's header; downsample it",
                tile_bound(width, 1),
                width
            )));
        };
        Ok(View { cut, step, tile_rows, max_message: max_message_bytes })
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
        // Tiles go into a message while it stays under the limit encoded,
        // its header included as it will be sent: the last message is not
        // `partial`, only the first may be a keyframe.
        let max = self.view.max_message;
        let head = |first: bool, partial: bool| size::encoded_len(&pb::Frame { partial, ..header(Vec::new(), first) });
        let mut tiles: Vec<(pb::Tile, usize)> = changed
            .iter()
            .map(|&t| {
                let tile = tile(&g, t, rows);
                let cost = size::field_len(&tile);
                (tile, cost)
            })
            .collect::<Vec<_>>();
        tiles.reverse();
        // How many of the next tiles fit after a header of `head` bytes
        // (one at least: a view guarantees the widest header and a tile fit).
        let fitting = |tiles: &[(pb::Tile, usize)], head: usize| {
            let mut used = head;
            let n = tiles.iter().rev().take_while(|(_, c)| {
                used += c;
                used <= max
            });
            n.count().max(1)
        };
        let mut parts: Vec<pb::Frame> = Vec::new();
        loop {
            let first = parts.is_empty();
            let n = fitting(&tiles, head(first, false));
            let (n, partial) =
                if n >= tiles.len() { (tiles.len(), false) } else { (fitting(&tiles, head(first, true)), true) };
            let batch: Vec<pb::Tile> = (0..n).filter_map(|_| tiles.pop()).map(|(t, _)| t).collect();
            parts.push(pb::Frame { partial, ..header(batch, first) });
            if !partial {
                break;
            }
        }
        self.last = Some(g);
        Some(parts)
    }
}

/// Transitions kept, at most (a viewer can ask for many views one after
/// another, and lagging viewers start from older frames: the least
/// recently used goes).
const SHARED_ENTRIES: usize = 32;
/// Tile bytes of the transitions kept, at most (keyframes of large grids
/// are encoded by each viewer rather than kept).
const SHARED_BYTES: usize = 32 << 20;

/// The frames recently encoded for the viewers of one session, by view and
/// by the publications they lead from (`None`: a new viewer) and to, so
/// that viewers of a view that saw the same frame get the next one encoded
/// once.
#[derive(Default)]
pub struct SharedFrames {
    inner: parking_lot::Mutex<SharedInner>,
}

type TransitionKey = (View, Option<u64>, u64);

#[derive(Default)]
struct SharedInner {
    kept: HashMap<TransitionKey, Transition>,
    bytes: usize,
    clock: u64,
    /// Frames taken from here rather than encoded.
    hits: u64,
}

struct Transition {
    parts: Arc<Vec<pb::Frame>>,
    bytes: usize,
    used: u64,
}

fn tile_bytes(parts: &[pb::Frame]) -> usize {
    parts.iter().flat_map(|f| &f.tiles).map(|t| t.mass.len() + t.obstacle.len()).sum()
}

impl SharedFrames {
    fn get(&self, key: &TransitionKey) -> Option<Arc<Vec<pb::Frame>>> {
        let mut inner = self.inner.lock();
        inner.clock += 1;
        let now = inner.clock;
        let t = inner.kept.get_mut(key)?;
        t.used = now;
        let parts = t.parts.clone();
        inner.hits += 1;
        Some(parts)
    }

    fn put(&self, key: TransitionKey, parts: &[pb::Frame]) {
        let bytes = tile_bytes(parts);
        if bytes > SHARED_BYTES / 4 {
            return;
        }
        let mut inner = self.inner.lock();
        while !inner.kept.is_empty() && (inner.kept.len() >= SHARED_ENTRIES || inner.bytes + bytes > SHARED_BYTES) {
            let oldest = *inner.kept.iter().min_by_key(|(_, t)| t.used).map(|(k, _)| k).expect("not empty");
            let gone = inner.kept.remove(&oldest).expect("present");
            inner.bytes -= gone.bytes;
        }
        inner.clock += 1;
        let used = inner.clock;
        inner.bytes += bytes;
        if let Some(old) = inner.kept.insert(key, Transition { parts: Arc::new(parts.to_vec()), bytes, used }) {
            inner.bytes -= old.bytes;
        }
    }

    /// Frames taken from here rather than encoded, so far.
    pub fn hits(&self) -> u64 {
        self.inner.lock().hits
    }
}

impl FrameEncoder {
    /// [`FrameEncoder::frame`], taking the frame from `shared` when another
    /// viewer of the same view already encoded it from the publication this
    /// one saw last (its tiles are then applied to this encoder's grid:
    /// what encoding would have left there), else encoding it and leaving
    /// it there for the others.
    pub fn frame_shared(&mut self, p: &Published, shared: &SharedFrames) -> Option<Vec<pb::Frame>> {
        let from = self.last_seq;
        if from == Some(p.seq) {
            return self.frame(p);
        }
        if let Some(parts) = shared.get(&(self.view, from, p.seq)) {
            let applied = parts.iter().try_for_each(|f| apply_frame(&mut self.last, f));
            if applied.is_ok() {
                self.last_seq = Some(p.seq);
                return Some(parts.as_ref().clone());
            }
            // Cannot happen for frames of this view; start over cleanly.
            tracing::warn!("a shared frame did not fit this viewer's grid; sending a keyframe");
            self.last = None;
            self.last_seq = None;
            return self.frame(p);
        }
        let parts = self.frame(p)?;
        shared.put((self.view, from, p.seq), &parts);
        Some(parts)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use clay_core::{Dims, Lattice};

    fn published(
        lattice: &Lattice,
        prev: Option<&Published>,
        seq: u64,
        changed: &[std::ops::Range<usize>],
    ) -> Published {
        let frozen = match prev {
            Some(p) => p.lattice.update(lattice, changed, seq),
            None => Frozen::capture(lattice, seq),
        };
        Published {
            seq,
            version: seq,
            step: seq * 3,
            state: crate::session::RunState::Running,
            total_mass: lattice.total_mass() as u64,
            lattice: frozen,
            tools: Vec::new(),
            published_us: 0,
        }
    }

    /// A keyframe that fits the limit exactly goes as one message; one byte
    /// less and it goes as two, each under the limit, together the same grid.
    #[test]
    fn frames_are_cut_by_their_encoded_size_at_the_limit_and_one_byte_under() {
        let mut lattice = Lattice::new(Dims::new2(200, 90).unwrap());
        let mut z = 3u64;
        for y in 0..90 {
            for x in 0..200 {
                z = clay_core::rule::splitmix64(z);
                lattice.set_mass([x, y, 0], (z % 100_000) as u32).unwrap();
            }
        }
        let p = published(&lattice, None, 1, &[]);
        let whole = FrameEncoder::new(View::new(&p.lattice, None, 1, 64 << 20).unwrap()).frame(&p).unwrap();
        assert_eq!(whole.len(), 1);
        let exact = size::encoded_len(&whole[0]);
        for (limit, messages) in [(exact, 1), (exact - 1, 2)] {
            let view = View::new(&p.lattice, None, 1, limit).unwrap();
            assert_eq!(view.tile_rows, TILE_ROWS, "the same tiles at {limit}");
            let parts = FrameEncoder::new(view).frame(&p).unwrap();
            assert_eq!(parts.len(), messages, "at {limit}");
            let mut grid = None;
            for (k, part) in parts.iter().enumerate() {
                assert!(size::encoded_len(part) <= limit, "part {k} at {limit}");
                assert_eq!(part.partial, k + 1 < parts.len());
                assert_eq!(part.keyframe, k == 0);
                apply_frame(&mut grid, part).unwrap();
            }
            let grid = grid.unwrap();
            assert_eq!(grid.mass, lattice.mass());
        }
        // Below what a header and one row need, the view is refused, saying why.
        let err = View::new(&p.lattice, None, 1, header_bound() + 100).unwrap_err();
        assert!(err.to_string().contains("downsample"), "{err}");
        assert!(View::new(&p.lattice, None, 4, header_bound() + 400).is_ok());
    }

    /// Viewers sharing encodings send exactly what viewers encoding on
    /// their own send, whether they keep up, lag (skip publications) or
    /// join late, and end with the same grids.
    #[test]
    fn shared_frames_equal_frames_encoded_alone() {
        let mut lattice = Lattice::new(Dims::new2(70, 45).unwrap());
        let shared = SharedFrames::default();
        let mut p = published(&lattice, None, 0, &[]);
        let view = View::new(&p.lattice, None, 1, header_bound() + 6000).unwrap();
        // (alone, shared) pairs: keeping up, lagging every other frame, joining at 5.
        let mut pairs: Vec<(FrameEncoder, FrameEncoder)> =
            (0..3).map(|_| (FrameEncoder::new(view), FrameEncoder::new(view))).collect();
        let mut extra_shared = FrameEncoder::new(view);
        let mut z = 7u64;
        for seq in 1..40u64 {
            let mut layers = Vec::new();
            for _ in 0..3 {
                z = clay_core::rule::splitmix64(z);
                let (x, y) = ((z % 70) as usize, ((z >> 8) % 45) as usize);
                lattice.set_mass([x, y, 0], 1 + (z >> 40) as u32 % 300).unwrap();
                layers.push(y..y + 1);
            }
            p = published(&lattice, Some(&p), seq, &layers);
            let mut first = None;
            for (k, (alone, with)) in pairs.iter_mut().enumerate() {
                let due = match k {
                    0 => true,
                    1 => seq % 2 == 0,
                    _ => seq >= 5,
                };
                if due {
                    let expected = alone.frame(&p);
                    assert_eq!(with.frame_shared(&p, &shared), expected, "viewer {k} at {seq}");
                    if k == 0 {
                        first = expected;
                    }
                }
            }
            // A second viewer keeping up takes what the first encoded.
            let hits = shared.hits();
            assert_eq!(extra_shared.frame_shared(&p, &shared), first);
            assert_eq!(shared.hits(), hits + 1, "taken, not encoded, at {seq}");
            assert_eq!(extra_shared.last, pairs[0].0.last, "the same grid at {seq}");
        }
        // The late viewer, once caught up, took every frame too (from its
        // 2nd on); the lagging one leads from frames no one else saw.
        assert_eq!(shared.hits(), 39 + 34);
        for (alone, with) in &pairs {
            assert_eq!(alone.last, with.last);
        }
    }
}
