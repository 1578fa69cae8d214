//! State files (SPEC §1): `.npz` archives holding `mass` (`uint32`) and
//! `obstacle` (`uint8` or `bool`, optional), shaped `(ny, nx)` or
//! `(nz, ny, nx)`.
//!
//! Beside the SPEC's two arrays, writers here add, when the state has
//! tools:
//! - `tool` (`uint8`, same shape): tool id + 1 on a tool's cells, 0
//!   elsewhere, so that pictures can tell tools from walls;
//! - `tool_shapes` (`int64`, shape `(tools, 11)`), one row per tool, so that
//!   re-reading a file gives back its tools and not walls
//!   ([`StateFile::into_scene`]). The row layout:
//!
//! | columns | meaning |
//! |---|---|
//! | 0 | tool id (0 ..= 253) |
//! | 1 | shape kind: 0 box, 1 sphere (a disk in 2D), 2 cylinder |
//! | 2, 3, 4 | the shape's anchor as placed, `x, y, z`: a box's `min`, a sphere's or cylinder's `center` |
//! | 5, 6, 7 | box: `size` in `x, y, z`; sphere: `radius, 0, 0`; cylinder: `radius, length, axis` (axis 0 = x, 1 = y, 2 = z). Sizes and lengths are `u64`s stored by their bit pattern (a value past `i64::MAX` reads as negative; `.view(np.uint64)` shows it) |
//! | 8, 9, 10 | the tool's current position (where its anchor is now), `x, y, z` |
//!
//! Every number is written as the scene holds it (in 2D too, where `z`
//! columns mean nothing to the cells); a row is checked for what it alone
//! can say, and the geometry where the tool is placed again.
//!
//! Readers that only know the SPEC's two arrays ignore both (to them a
//! tool's cells are obstacles). A file with a `tool` array but no
//! `tool_shapes` (written before it existed) reads as before: its tool
//! cells stay walls.
//!
//! # Reading untrusted files
//! Every reader here takes a cell limit, and nothing in a file can make it
//! allocate or inflate more than a lattice of that many cells needs. The
//! zip directory's sizes are not trusted: for each array it needs, the
//! reader parses the `.npy` header itself (`npy`), checks the dtype, the
//! rank, and the shape — its product with checked arithmetic against the
//! limit, and every other array's shape against `mass` — before anything
//! sized by it is allocated; then it inflates exactly the bytes that shape
//! declares, plus one to detect excess (an error). Arrays it does not know
//! are never inflated. Every refusal is a `ClayError::StateArray` naming
//! the array, or `ClayError::StateFile` for the archive itself.
//!
//! [`from_bytes_limited`], [`load_limited`] and [`read_state_limited`] are
//! for files from anyone. [`from_bytes`], [`load`] and [`read_state`], for
//! files the caller trusts, are the same reader with the limit at the
//! largest lattice there is ([`MAX_CELLS`]): one parser and one set of
//! checks for both, so a trusted file is refused for exactly what an
//! untrusted one would be, size apart.

mod npy;

use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Seek, Write};
use std::path::Path;

use ndarray::{Array2, ArrayD, IxDyn};
use ndarray_npy::NpzWriter;
use zip::ZipArchive;

use self::npy::Kind;
use crate::error::{ClayError, Result};
use crate::lattice::{Dims, FREE, Lattice, MAX_CELLS, TOOL_BASE};
use crate::tool::{Axis, MAX_TOOLS, Operation, Scene, Shape, ToolId};

/// Columns of one `tool_shapes` row (see the module docs for the layout).
pub const TOOL_ROW: usize = 11;

/// A state as read from a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateFile {
    /// The lattice; a tool's cells are obstacles (walls) here.
    pub lattice: Lattice,
    /// Per cell: 0, or tool id + 1 where the writer had a tool.
    pub tools: Option<Vec<u8>>,
    /// The tools' shapes and positions, when the writer recorded them.
    pub tool_shapes: Option<Vec<ToolRecord>>,
}

/// One row of `tool_shapes`: a tool as the writer had it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ToolRecord {
    pub id: ToolId,
    /// The shape as it was placed (its anchor where it was placed).
    pub shape: Shape,
    /// Where the shape's anchor is now.
    pub position: [i64; 3],
}

impl StateFile {
    /// The scene the file describes. With `tool_shapes`, every tool comes
    /// back: its cells are freed, and the tool is placed again
    /// (`Operation::Place`, with every check a placement makes) with its
    /// shape translated so that its anchor is at the recorded position;
    /// the cells the restored tools cover must then be exactly the file's
    /// `tool` array, or the file is refused. The restored tool's
    /// [`shape`](crate::tool::Tool::shape) is that translated shape: the
    /// same cells, the same position, the anchor where the tool is now.
    ///
    /// Without `tool_shapes` the lattice is taken as it is and any tool
    /// cells stay walls (files written before `tool_shapes` existed).
    pub fn into_scene(self) -> Result<Scene> {
        let StateFile { mut lattice, tools, tool_shapes } = self;
        let Some(records) = tool_shapes else { return Ok(Scene::new(lattice)) };
        let tools = tools.ok_or_else(|| ClayError::StateArray {
            over_limit: false,
            array: "tool_shapes",
            reason: "given without a `tool` array".to_string(),
        })?;
        let dims = lattice.dims();
        for (i, &t) in tools.iter().enumerate() {
            if t != 0 {
                lattice.owner_mut()[i] = FREE;
            }
        }
        let mut scene = Scene::new(lattice);
        for r in &records {
            let shape = translated(&r.shape, r.position);
            scene.apply(&Operation::Place { tool: r.id, shape }).map_err(|e| ClayError::StateArray {
                over_limit: false,
                array: "tool_shapes",
                reason: format!("tool {} cannot be restored at {:?}: {e}", r.id.0, r.position),
            })?;
        }
        let owner = scene.lattice().owner();
        if let Some(i) = (0..tools.len()).find(|&i| owner_tool_value(owner[i]) != tools[i]) {
            let describe = |v: u8| if v == 0 { "no tool".to_string() } else { format!("tool {}", v - 1) };
            return Err(ClayError::StateArray {
                over_limit: false,
                array: "tool_shapes",
                reason: format!(
                    "the restored tools put {} at cell {:?}, where the `tool` array has {}",
                    describe(owner_tool_value(owner[i])),
                    dims.coords(i),
                    describe(tools[i])
                ),
            });
        }
        scene.take_touched();
        Ok(scene)
    }
}

/// The `tool` array's value for an owner code: tool id + 1, or 0.
fn owner_tool_value(o: u8) -> u8 {
    if o >= TOOL_BASE { o - TOOL_BASE + 1 } else { 0 }
}

/// `shape` moved so that its anchor is at `to`.
fn translated(shape: &Shape, to: [i64; 3]) -> Shape {
    match shape.clone() {
        Shape::Box { size, .. } => Shape::Box { min: to, size },
        Shape::Sphere { radius, .. } => Shape::Sphere { center: to, radius },
        Shape::Cylinder { axis, radius, length, .. } => Shape::Cylinder { axis, center: to, radius, length },
    }
}

fn bad(array: &'static str) -> impl Fn(String) -> ClayError {
    move |reason| ClayError::StateArray { over_limit: false, array, reason }
}

fn archive_error(e: zip::result::ZipError) -> ClayError {
    ClayError::StateFile(format!("not an .npz archive: {e}"))
}

/// Reads a state from an `.npz` archive, refusing any file whose arrays
/// are larger than a lattice of `max_cells` cells (see the module docs).
/// Reads only the archive's directory and the arrays it needs.
pub fn read_state_limited<R: Read + Seek>(reader: R, max_cells: usize) -> Result<StateFile> {
    let mut zip = ZipArchive::new(reader).map_err(archive_error)?;
    let (dims, mass) = {
        let Some(mut entry) = open(&mut zip, "mass")? else {
            let names: Vec<&str> = zip.file_names().take(16).collect();
            return Err(ClayError::StateArray {
                over_limit: false,
                array: "mass",
                reason: format!("missing (the archive holds {names:?})"),
            });
        };
        read_mass(&mut entry, max_cells)?
    };
    let shape = dims.numpy_shape();
    let obstacle = read_flags(&mut zip, "obstacle", &shape)?;
    let tools = read_flags(&mut zip, "tool", &shape)?;
    let tool_shapes = match open(&mut zip, "tool_shapes")? {
        Some(mut entry) => Some(read_tool_shapes(&mut entry)?),
        None => None,
    };
    if tool_shapes.is_some() && tools.is_none() {
        return Err(ClayError::StateArray {
            over_limit: false,
            array: "tool_shapes",
            reason: "given without a `tool` array".to_string(),
        });
    }
    let lattice = Lattice::from_parts(dims, mass, obstacle)?;
    if let Some(tools) = &tools
        && let Some(i) = (0..tools.len()).find(|&i| tools[i] != 0 && !lattice.is_obstacle(i))
    {
        return Err(ClayError::StateArray {
            over_limit: false,
            array: "tool",
            reason: format!("cell {:?} is a tool cell but not an obstacle", dims.coords(i)),
        });
    }
    Ok(StateFile { lattice, tools, tool_shapes })
}

/// Reads a state from a trusted `.npz` archive: [`read_state_limited`] with
/// the largest lattice there is ([`MAX_CELLS`]). There is one reader, with
/// every check, for trusted and untrusted files alike; the limit only
/// bounds how much a file may make it allocate, and no real file of a
/// legal lattice comes near it.
pub fn read_state<R: Read + Seek>(reader: R) -> Result<StateFile> {
    read_state_limited(reader, MAX_CELLS)
}

/// The entry holding `array` (`array.npy`, or plain `array`), opened for
/// reading (nothing is inflated yet).
fn open<'a, R: Read + Seek>(
    zip: &'a mut ZipArchive<R>,
    array: &'static str,
) -> Result<Option<zip::read::ZipFile<'a, R>>> {
    let Some(i) = zip.index_for_name(&format!("{array}.npy")).or_else(|| zip.index_for_name(array)) else {
        return Ok(None);
    };
    zip.by_index(i).map(Some).map_err(|e| ClayError::StateArray {
        over_limit: false,
        array,
        reason: format!("cannot be read: {e}"),
    })
}

/// A header's shape as a lattice's, checked before anything is allocated:
/// rank 2 or 3, every side at least 1, at most `max_cells` cells.
fn lattice_shape(h: &npy::Header, max_cells: usize) -> Result<Dims> {
    if !(2..=3).contains(&h.shape.len()) {
        return Err(bad("mass")(format!("must have 2 or 3 dimensions, not shape {}", h.shape_text())));
    }
    let cells = h.shape.iter().try_fold(1u64, |a, &d| a.checked_mul(d));
    let limit = max_cells.min(MAX_CELLS) as u64;
    match cells {
        Some(c) if c <= limit => {}
        _ => {
            return Err(ClayError::StateArray {
                array: "mass",
                over_limit: true,
                reason: format!(
                    "shape {} is {} cells, more than the limit of {limit}",
                    h.shape_text(),
                    cells.map_or_else(|| "more than 2^64".to_string(), |c| c.to_string())
                ),
            });
        }
    }
    let shape: Vec<usize> = h.shape.iter().map(|&d| d as usize).collect();
    Dims::from_numpy_shape(&shape).map_err(|e| bad("mass")(format!("shape {}: {e}", h.shape_text())))
}

fn read_mass(entry: &mut impl Read, max_cells: usize) -> Result<(Dims, Vec<u32>)> {
    let h = npy::read_header(entry).map_err(bad("mass"))?;
    if h.kind != Some(Kind::U32) {
        return Err(ClayError::StateArray {
            over_limit: false,
            array: "mass",
            reason: format!("must be a uint32 array of 2 or 3 dimensions, not dtype '{}'", h.descr),
        });
    }
    let dims = lattice_shape(&h, max_cells)?;
    let little = h.little_endian;
    let decode = move |b: &[u8]| {
        let b: [u8; 4] = b.try_into().expect("chunks of 4");
        if little { u32::from_le_bytes(b) } else { u32::from_be_bytes(b) }
    };
    let mut mass = npy::read_values(entry, dims.len(), 4, decode).map_err(bad("mass"))?;
    if h.fortran_order {
        mass = npy::fortran_to_c(mass, &dims.numpy_shape());
    }
    Ok((dims, mass))
}

/// Reads a `uint8` or `bool` array that must have the mass's `shape`.
fn read_flags<R: Read + Seek>(
    zip: &mut ZipArchive<R>,
    array: &'static str,
    shape: &[usize],
) -> Result<Option<Vec<u8>>> {
    let Some(mut entry) = open(zip, array)? else { return Ok(None) };
    let h = npy::read_header(&mut entry).map_err(bad(array))?;
    let kind = match h.kind {
        Some(k @ (Kind::U8 | Kind::Bool)) => k,
        _ => {
            return Err(ClayError::StateArray {
                over_limit: false,
                array,
                reason: format!("must be a uint8 or bool array, not dtype '{}'", h.descr),
            });
        }
    };
    if h.shape.len() != shape.len() || h.shape.iter().zip(shape).any(|(&a, &b)| a != b as u64) {
        let mass_shape: Vec<u64> = shape.iter().map(|&d| d as u64).collect();
        return Err(ClayError::StateArray {
            over_limit: false,
            array,
            reason: format!("shape {} does not match mass shape {}", h.shape_text(), npy::shape_text(&mass_shape)),
        });
    }
    let cells = shape.iter().product();
    let mut values = npy::read_values(&mut entry, cells, 1, |b| b[0]).map_err(bad(array))?;
    if kind == Kind::Bool
        && let Some(v) = values.iter().find(|&&v| v > 1)
    {
        return Err(ClayError::StateArray {
            over_limit: false,
            array,
            reason: format!("a bool array holds the byte {v}"),
        });
    }
    if h.fortran_order {
        values = npy::fortran_to_c(values, shape);
    }
    Ok(Some(values))
}

fn read_tool_shapes(entry: &mut impl Read) -> Result<Vec<ToolRecord>> {
    let array = "tool_shapes";
    let h = npy::read_header(entry).map_err(bad(array))?;
    if h.kind != Some(Kind::I64) {
        return Err(ClayError::StateArray {
            over_limit: false,
            array,
            reason: format!("must be an int64 array, not dtype '{}'", h.descr),
        });
    }
    let rows = match h.shape[..] {
        [rows, cols] if cols == TOOL_ROW as u64 && rows <= MAX_TOOLS as u64 => rows as usize,
        _ => {
            return Err(ClayError::StateArray {
                over_limit: false,
                array,
                reason: format!(
                    "must have shape (tools, {TOOL_ROW}) with at most {MAX_TOOLS} tools, not {}",
                    h.shape_text()
                ),
            });
        }
    };
    let little = h.little_endian;
    let decode = move |b: &[u8]| {
        let b: [u8; 8] = b.try_into().expect("chunks of 8");
        if little { i64::from_le_bytes(b) } else { i64::from_be_bytes(b) }
    };
    let mut values = npy::read_values(entry, rows * TOOL_ROW, 8, decode).map_err(bad(array))?;
    if h.fortran_order {
        values = npy::fortran_to_c(values, &[rows, TOOL_ROW]);
    }
    let mut seen = [false; MAX_TOOLS];
    values
        .chunks_exact(TOOL_ROW)
        .enumerate()
        .map(|(k, row)| {
            let r = tool_record(row.try_into().expect("rows of TOOL_ROW")).map_err(|reason| ClayError::StateArray {
                over_limit: false,
                array,
                reason: format!("row {k}: {reason}"),
            })?;
            if std::mem::replace(&mut seen[r.id.0 as usize], true) {
                return Err(ClayError::StateArray {
                    over_limit: false,
                    array,
                    reason: format!("row {k}: tool {} is listed twice", r.id.0),
                });
            }
            Ok(r)
        })
        .collect()
}

/// Decodes one `tool_shapes` row, checking what a row alone can say (the
/// id, the kind, the unused columns, the axis, the radius); the geometry is
/// checked where the tool is placed again ([`StateFile::into_scene`]).
fn tool_record(row: &[i64; TOOL_ROW]) -> std::result::Result<ToolRecord, String> {
    let id = u8::try_from(row[0])
        .ok()
        .filter(|&id| (id as usize) < MAX_TOOLS)
        .ok_or_else(|| format!("tool id {} is not in 0..{MAX_TOOLS}", row[0]))?;
    let anchor = [row[2], row[3], row[4]];
    let position = [row[8], row[9], row[10]];
    let p = [row[5], row[6], row[7]];
    // Extents are `u64`s stored by their bit pattern.
    let extent = |v: i64| v as u64;
    let radius = |v: i64| u32::try_from(v).map_err(|_| format!("radius {v} is not in 0..={}", u32::MAX));
    let shape = match row[1] {
        0 => Shape::Box { min: anchor, size: p.map(extent) },
        1 if p[1] == 0 && p[2] == 0 => Shape::Sphere { center: anchor, radius: radius(p[0])? },
        1 => return Err(format!("a sphere's columns 6 and 7 must be 0, not {} and {}", p[1], p[2])),
        2 => {
            let axis = usize::try_from(p[2])
                .ok()
                .and_then(Axis::from_index)
                .ok_or_else(|| format!("cylinder axis {} is not 0, 1 or 2", p[2]))?;
            Shape::Cylinder { axis, center: anchor, radius: radius(p[0])?, length: extent(p[1]) }
        }
        k => return Err(format!("shape kind {k} is not 0 (box), 1 (sphere) or 2 (cylinder)")),
    };
    Ok(ToolRecord { id: ToolId(id), shape, position })
}

/// One `tool_shapes` row for a tool.
fn tool_row(id: ToolId, shape: &Shape, position: [i64; 3]) -> [i64; TOOL_ROW] {
    // A `u64` extent goes in by its bit pattern: exact for every value.
    let extent = |v: u64| v as i64;
    let (kind, anchor, params) = match *shape {
        Shape::Box { min, size } => (0, min, size.map(extent)),
        Shape::Sphere { center, radius } => (1, center, [radius as i64, 0, 0]),
        Shape::Cylinder { axis, center, radius, length } => {
            (2, center, [radius as i64, extent(length), axis.index() as i64])
        }
    };
    let mut row = [0i64; TOOL_ROW];
    row[0] = id.0 as i64;
    row[1] = kind;
    row[2..5].copy_from_slice(&anchor);
    row[5..8].copy_from_slice(&params);
    row[8..11].copy_from_slice(&position);
    row
}

/// Writes a lattice as an `.npz` archive (deflate-compressed).
pub fn write_state<W: Write + Seek>(writer: W, lattice: &Lattice) -> Result<W> {
    write_arrays(writer, lattice, None)
}

/// Writes a scene as an `.npz` archive: its lattice, and with tools the
/// `tool` and `tool_shapes` arrays.
pub fn write_scene<W: Write + Seek>(writer: W, scene: &Scene) -> Result<W> {
    let rows: Vec<_> = scene.tools().map(|(id, t)| tool_row(id, t.shape(), t.position())).collect();
    write_arrays(writer, scene.lattice(), (!rows.is_empty()).then_some(rows))
}

fn write_arrays<W: Write + Seek>(writer: W, lattice: &Lattice, tool_rows: Option<Vec<[i64; TOOL_ROW]>>) -> Result<W> {
    let dims = lattice.dims();
    let shape = IxDyn(&dims.numpy_shape());
    let io = |e: ndarray_npy::WriteNpzError| ClayError::StateFile(format!("writing: {e}"));
    let mut npz = NpzWriter::new_compressed(writer);
    let mass = ArrayD::from_shape_vec(shape.clone(), lattice.mass().to_vec()).expect("shape matches the lattice");
    npz.add_array("mass", &mass).map_err(io)?;
    let obstacle = ArrayD::from_shape_vec(shape.clone(), lattice.obstacle_flags()).expect("shape matches the lattice");
    npz.add_array("obstacle", &obstacle).map_err(io)?;
    if lattice.owner().iter().any(|&o| o >= TOOL_BASE) {
        let tools: Vec<u8> = lattice.owner().iter().map(|&o| owner_tool_value(o)).collect();
        npz.add_array("tool", &ArrayD::from_shape_vec(shape, tools).expect("shape matches the lattice")).map_err(io)?;
    }
    if let Some(rows) = tool_rows {
        let flat: Vec<i64> = rows.iter().flatten().copied().collect();
        let table = Array2::from_shape_vec((rows.len(), TOOL_ROW), flat).expect("rows of TOOL_ROW");
        npz.add_array("tool_shapes", &table).map_err(io)?;
    }
    npz.finish().map_err(io)
}

fn with_path(path: &Path) -> impl Fn(ClayError) -> ClayError + '_ {
    move |e| match e {
        ClayError::StateFile(m) => ClayError::StateFile(format!("{}: {m}", path.display())),
        other => other,
    }
}

/// Reads a state file from disk, refusing arrays larger than a lattice of
/// `max_cells` cells: the reader for files from anyone.
pub fn load_limited(path: &Path, max_cells: usize) -> Result<StateFile> {
    let file = File::open(path).map_err(|e| ClayError::StateFile(format!("{}: {e}", path.display())))?;
    read_state_limited(BufReader::new(file), max_cells).map_err(with_path(path))
}

/// Reads a trusted state file from disk: [`load_limited`] with
/// [`MAX_CELLS`] (see [`read_state`]).
pub fn load(path: &Path) -> Result<StateFile> {
    load_limited(path, MAX_CELLS)
}

fn save_with(path: &Path, write: impl FnOnce(BufWriter<File>) -> Result<BufWriter<File>>) -> Result<()> {
    let file = File::create(path).map_err(|e| ClayError::StateFile(format!("{}: {e}", path.display())))?;
    let mut w = write(BufWriter::new(file))?;
    w.flush().map_err(|e| ClayError::StateFile(format!("{}: {e}", path.display())))
}

/// Writes a state file to disk.
pub fn save(path: &Path, lattice: &Lattice) -> Result<()> {
    save_with(path, |w| write_state(w, lattice))
}

/// Writes a scene to disk, with its tools' shapes and positions.
pub fn save_scene(path: &Path, scene: &Scene) -> Result<()> {
    save_with(path, |w| write_scene(w, scene))
}

/// Encodes a lattice as `.npz` bytes in memory.
pub fn to_bytes(lattice: &Lattice) -> Result<Vec<u8>> {
    Ok(write_state(std::io::Cursor::new(Vec::new()), lattice)?.into_inner())
}

/// Encodes a scene as `.npz` bytes in memory, with its tools' shapes and
/// positions (what [`StateFile::into_scene`] restores).
pub fn scene_to_bytes(scene: &Scene) -> Result<Vec<u8>> {
    Ok(write_scene(std::io::Cursor::new(Vec::new()), scene)?.into_inner())
}

/// Decodes trusted `.npz` bytes ([`from_bytes_limited`] with [`MAX_CELLS`]).
pub fn from_bytes(bytes: &[u8]) -> Result<StateFile> {
    read_state(std::io::Cursor::new(bytes))
}

/// Decodes `.npz` bytes from an untrusted source, refusing arrays larger
/// than a lattice of `max_cells` cells: at most that lattice's arrays are
/// ever allocated or inflated, whatever the archive's directory or the
/// arrays' headers claim (see the module docs).
pub fn from_bytes_limited(bytes: &[u8], max_cells: usize) -> Result<StateFile> {
    read_state_limited(std::io::Cursor::new(bytes), max_cells)
}
