//! Clay states out of the automaton, as files other programs read.
//!
//! [`export`] turns a state — a [`Lattice`], a [`Scene`] or a state file read
//! with its `tool` array — into the bytes of one [`Format`]:
//!
//! | format | what | how |
//! |---|---|---|
//! | `npz` | the state file of SPEC §1 | [`clay_core::npz::scene_to_bytes`] for a scene (its tools' shapes kept), else [`clay_core::npz::to_bytes`] |
//! | `png` | the picture of `clay render` | [`picture`]: the density map of the lattice (2D) or of the middle slice `y = ny/2` (3D), and in 3D a shaded view of the clay's surface beside it |
//! | `vti` | VTK XML image data, for ParaView | [`vti`]: `mass`, `obstacle` (and `tool`) as **cell data**, raw appended binary |
//! | `stl`, `obj`, `ply` | the clay's surface (3D only) | [`mesh()`](mesh()) then [`encode_mesh`] |
//!
//! Everything here is synchronous, pure (bytes in memory, no file or
//! network), and bounded by the lattice: no buffer grows beyond a constant
//! times the number of cells (of the lattice padded for meshing), and a
//! picture's size is bounded whatever the lattice.
//!
//! # The surface
//! A cell counts as clay where `mass ≥ level`; the level defaults to `T / 2`
//! (at least 1). The lattice is padded with empty cells (one layer below it
//! on each axis, two above, as surface nets makes no face in its grid's last
//! plane), so the surface is closed, and meshed with Naive Surface Nets from the
//! `fast-surface-nets` crate over the binary field "clay or not": each vertex
//! is the centroid of the midpoints of the cell-centre edges that cross the
//! boundary, so a flat face lies exactly on the faces of the boundary cells,
//! and the enclosed volume is close to the number of clay cells: edges and
//! corners are chamfered (a box of side `s` loses about `3/s²` of its volume:
//! 1.2% at 16, 0.3% at 32), bumps and dents of one cell are smoothed. Surface nets gives an edge shared by four faces
//! where two clay cells touch only along an edge (a checkerboard 2×2 square),
//! and a vertex shared by two cones where two cells (or two holes) touch only
//! at a corner. Before meshing, such configurations are removed by filling one
//! empty cell of each (deterministically, the lower index), until none is
//! left; [`Mesh::filled_cells`] counts them (none in a compact shape). So every
//! mesh is a closed 2-manifold: each edge in exactly two triangles, traversed
//! in opposite directions, wound counter-clockwise seen from outside (normals
//! point out of the clay).
//!
//! Coordinates are lattice units: cell `(x, y, z)` is the unit cube
//! `[x, x+1] × [y, y+1] × [z, z+1]`, `z` (the vertical axis) up — the same
//! placement as the cells of the `.vti` export (origin 0, spacing 1).
//!
//! # Writers
//! - `stl`: binary STL by `stl_io` (maintained, no dependencies; its reader
//!   serves the tests). Facet normals are the unit normals of the triangles.
//! - `ply`: binary little-endian PLY written here: `vertex` (`float x y z`)
//!   and `face` (`list uchar int vertex_indices`). The maintained PLY crate
//!   (`ply-rs-bw`) builds a map of named properties per element, which for
//!   millions of vertices costs many times the mesh; a PLY header and two
//!   flat arrays are a dozen lines. The tests read it back with `ply-rs-bw`.
//! - `obj`: Wavefront OBJ text written here (`v x y z`, `f a b c`, 1-based);
//!   there is no maintained OBJ writer crate to speak of, and the format is
//!   two line kinds. The tests read it back with `tobj`.
//!
//! # Layout
//! - [`error`][mod@error] holds [`ExportError`].
//! - [`mesh`][mod@mesh] does the occupancy, topology repair, surface nets, [`Mesh`] and its checks.
//! - `meshfile` has the STL, OBJ and PLY writers.
//! - [`vti`] has the VTK image data writer and its reader.
//! - `canvas` has the RGB canvas pictures are drawn on and its PNG encoding
//!   (re-exported as [`picture::Canvas`]).
//! - [`picture`] has the density colours and state pictures; it draws with
//!   `shade`.
//! - `shade` is a small software rasterizer: a mesh, Lambert-shaded, seen from
//!   above at an angle, drawn on a canvas.
//!
//! The modules' imports run one way: `picture` → `shade` → `canvas`, `mesh`.

mod canvas;
pub mod error;
pub mod mesh;
mod meshfile;
pub mod picture;
mod shade;
pub mod vti;

use std::fmt;
use std::str::FromStr;

use clay_core::lattice::TOOL_BASE;
use clay_core::npz::StateFile;
use clay_core::{Lattice, Scene};

pub use error::{ExportError, Result};
pub use mesh::{Mesh, mesh};
pub use meshfile::encode_mesh;

/// The formats a state can be exported to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Format {
    Npz,
    Png,
    Vti,
    Stl,
    Obj,
    Ply,
}

impl Format {
    pub const ALL: [Format; 6] = [Format::Npz, Format::Png, Format::Vti, Format::Stl, Format::Obj, Format::Ply];

    /// The name used on the command line and in the API; also the file
    /// extension.
    pub fn name(self) -> &'static str {
        match self {
            Format::Npz => "npz",
            Format::Png => "png",
            Format::Vti => "vti",
            Format::Stl => "stl",
            Format::Obj => "obj",
            Format::Ply => "ply",
        }
    }

    /// Whether the format holds the clay's surface (3D states only).
    pub fn is_mesh(self) -> bool {
        matches!(self, Format::Stl | Format::Obj | Format::Ply)
    }
}

impl fmt::Display for Format {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Format {
    type Err = ExportError;
    fn from_str(s: &str) -> Result<Format> {
        Format::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| ExportError::UnknownFormat(s.to_string()))
    }
}

/// How to export: the threshold `T` (it centres the colour ramp and sets the
/// default level), the surface level, and a picture's title.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExportOptions {
    pub threshold: u32,
    /// Cells with `mass ≥ level` are clay; `None` means `T / 2` (at least 1).
    pub level: Option<u32>,
    /// Title of a `png` picture (empty: none).
    pub title: String,
}

impl ExportOptions {
    pub fn new(threshold: u32) -> ExportOptions {
        ExportOptions { threshold, level: None, title: String::new() }
    }

    pub fn with_level(mut self, level: u32) -> ExportOptions {
        self.level = Some(level);
        self
    }

    pub fn with_title(mut self, title: impl Into<String>) -> ExportOptions {
        self.title = title.into();
        self
    }

    /// The level in force: the one given (at least 1), or `max(T / 2, 1)`.
    pub fn surface_level(&self) -> Result<u32> {
        match self.level {
            Some(0) => Err(ExportError::Level),
            Some(l) => Ok(l),
            None => Ok(default_level(self.threshold)),
        }
    }
}

/// The default surface level for a threshold: half of it, at least 1.
pub fn default_level(threshold: u32) -> u32 {
    (threshold / 2).max(1)
}

/// A state to export: a lattice, and optionally the per-cell tool array of a
/// state file (0, or tool id + 1), for lattices read from files, whose owner
/// codes know only walls. A cell is a tool's where its owner code is a tool's
/// or the array says so.
#[derive(Clone, Copy, Debug)]
pub struct State<'a> {
    lattice: &'a Lattice,
    tools: Option<&'a [u8]>,
    /// The scene, when the state is one: its `npz` keeps the tools' shapes.
    scene: Option<&'a Scene>,
}

impl<'a> State<'a> {
    /// A lattice with a tool array of one entry per cell.
    pub fn new(lattice: &'a Lattice, tools: Option<&'a [u8]>) -> Result<State<'a>> {
        if let Some(t) = tools
            && t.len() != lattice.dims().len()
        {
            return Err(ExportError::ToolArray { len: t.len(), cells: lattice.dims().len() });
        }
        Ok(State { lattice, tools, scene: None })
    }

    pub fn lattice(&self) -> &'a Lattice {
        self.lattice
    }

    /// 0 for a cell no tool covers, else the tool's id + 1.
    pub fn tool_code(&self, i: usize) -> u8 {
        let o = self.lattice.owner()[i];
        if o >= TOOL_BASE { o - TOOL_BASE + 1 } else { self.tools.map_or(0, |t| t[i]) }
    }

    /// Whether any cell is a tool's.
    pub fn has_tools(&self) -> bool {
        self.lattice.owner().iter().any(|&o| o >= TOOL_BASE) || self.tools.is_some_and(|t| t.iter().any(|&v| v != 0))
    }
}

impl<'a> From<&'a Lattice> for State<'a> {
    fn from(lattice: &'a Lattice) -> State<'a> {
        State { lattice, tools: None, scene: None }
    }
}

impl<'a> From<&'a Scene> for State<'a> {
    fn from(scene: &'a Scene) -> State<'a> {
        State { lattice: scene.lattice(), tools: None, scene: Some(scene) }
    }
}

impl<'a> TryFrom<&'a StateFile> for State<'a> {
    type Error = ExportError;
    fn try_from(file: &'a StateFile) -> Result<State<'a>> {
        State::new(&file.lattice, file.tools.as_deref())
    }
}

/// Exports a state in a format. Mesh formats need a 3D state.
///
/// ```
/// use clay_core::{Dims, Lattice};
/// use clay_export::{ExportOptions, Format, export};
///
/// let mut lattice = Lattice::new(Dims::new3(4, 4, 4).unwrap());
/// lattice.set_mass([1, 1, 0], 100).unwrap();
/// let stl = export(&lattice, Format::Stl, &ExportOptions::new(100)).unwrap();
/// assert_eq!(&stl[..5], &[0; 5]); // binary STL: an 80-byte header
/// ```
pub fn export<'a>(state: impl Into<State<'a>>, format: Format, opts: &ExportOptions) -> Result<Vec<u8>> {
    let state = state.into();
    let level = opts.surface_level()?;
    match format {
        Format::Npz => Ok(match state.scene {
            Some(scene) => clay_core::npz::scene_to_bytes(scene)?,
            None => clay_core::npz::to_bytes(state.lattice)?,
        }),
        Format::Png => picture::state_png(state, opts.threshold, level, &opts.title),
        Format::Vti => vti::to_bytes(state),
        Format::Stl | Format::Obj | Format::Ply => encode_mesh(&mesh(state.lattice, level)?, format),
    }
}
