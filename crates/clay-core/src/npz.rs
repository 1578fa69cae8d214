//! State files (SPEC §1): `.npz` archives holding `mass` (`uint32`) and
//! `obstacle` (`uint8` or `bool`, optional), shaped `(ny, nx)` or
//! `(nz, ny, nx)`. We also write `tool` (`uint8`, tool id + 1 on a tool's
//! cells, 0 elsewhere) when a scene has tools, so that pictures can tell tools
//! from walls; readers that only know the SPEC's two arrays ignore it.

use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Seek, Write};
use std::path::Path;

use ndarray::{ArrayD, IxDyn};
use ndarray_npy::{NpzReader, NpzWriter, ReadNpzError};

use crate::error::{ClayError, Result};
use crate::lattice::{Dims, Lattice, TOOL_BASE};

/// A state as read from a file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateFile {
    pub lattice: Lattice,
    /// Per cell: 0, or tool id + 1 where the writer had a tool.
    pub tools: Option<Vec<u8>>,
}

fn describe(e: ReadNpzError) -> String {
    e.to_string()
}

/// Reads a state from an `.npz` archive.
pub fn read_state<R: Read + Seek>(reader: R) -> Result<StateFile> {
    let mut npz =
        NpzReader::new(reader).map_err(|e| ClayError::StateFile(format!("not an .npz archive: {}", describe(e))))?;
    let names = npz.names().map_err(|e| ClayError::StateFile(describe(e)))?;
    if !names.iter().any(|n| n == "mass") {
        return Err(ClayError::StateArray { array: "mass", reason: format!("missing (the archive holds {names:?})") });
    }
    let mass: ArrayD<u32> = npz.by_name("mass").map_err(|e| ClayError::StateArray {
        array: "mass",
        reason: format!("must be a uint32 array of 2 or 3 dimensions ({})", describe(e)),
    })?;
    let dims = Dims::from_numpy_shape(mass.shape())
        .map_err(|e| ClayError::StateArray { array: "mass", reason: format!("shape {:?}: {e}", mass.shape()) })?;
    let obstacle = if names.iter().any(|n| n == "obstacle") {
        Some(read_flags(&mut npz, "obstacle", mass.shape())?)
    } else {
        None
    };
    let tools =
        if names.iter().any(|n| n == "tool") { Some(read_flags(&mut npz, "tool", mass.shape())?) } else { None };
    let lattice = Lattice::from_parts(dims, standard_vec(mass), obstacle)?;
    if let Some(tools) = &tools
        && let Some(i) = (0..tools.len()).find(|&i| tools[i] != 0 && !lattice.is_obstacle(i))
    {
        return Err(ClayError::StateArray {
            array: "tool",
            reason: format!("cell {:?} is a tool cell but not an obstacle", dims.coords(i)),
        });
    }
    Ok(StateFile { lattice, tools })
}

fn read_flags<R: Read + Seek>(npz: &mut NpzReader<R>, array: &'static str, shape: &[usize]) -> Result<Vec<u8>> {
    let values: ArrayD<u8> = match npz.by_name::<ndarray::OwnedRepr<u8>, IxDyn>(array) {
        Ok(a) => a,
        Err(first) => match npz.by_name::<ndarray::OwnedRepr<bool>, IxDyn>(array) {
            Ok(b) => b.mapv(u8::from),
            Err(_) => {
                return Err(ClayError::StateArray {
                    array,
                    reason: format!("must be a uint8 or bool array ({})", describe(first)),
                });
            }
        },
    };
    if values.shape() != shape {
        return Err(ClayError::StateArray {
            array,
            reason: format!("shape {:?} does not match mass shape {:?}", values.shape(), shape),
        });
    }
    Ok(standard_vec(values))
}

fn standard_vec<T: Clone>(a: ArrayD<T>) -> Vec<T> {
    if a.is_standard_layout() { a.into_raw_vec_and_offset().0 } else { a.iter().cloned().collect() }
}

/// Writes a lattice as an `.npz` archive (deflate-compressed).
pub fn write_state<W: Write + Seek>(writer: W, lattice: &Lattice) -> Result<W> {
    let dims = lattice.dims();
    let shape = IxDyn(&dims.numpy_shape());
    let io = |e: ndarray_npy::WriteNpzError| ClayError::StateFile(format!("writing: {e}"));
    let mut npz = NpzWriter::new_compressed(writer);
    let mass = ArrayD::from_shape_vec(shape.clone(), lattice.mass().to_vec()).expect("shape matches the lattice");
    npz.add_array("mass", &mass).map_err(io)?;
    let obstacle = ArrayD::from_shape_vec(shape.clone(), lattice.obstacle_flags()).expect("shape matches the lattice");
    npz.add_array("obstacle", &obstacle).map_err(io)?;
    if lattice.owner().iter().any(|&o| o >= TOOL_BASE) {
        let tools: Vec<u8> =
            lattice.owner().iter().map(|&o| if o >= TOOL_BASE { o - TOOL_BASE + 1 } else { 0 }).collect();
        npz.add_array("tool", &ArrayD::from_shape_vec(shape, tools).expect("shape matches the lattice")).map_err(io)?;
    }
    npz.finish().map_err(io)
}

/// Reads a state file from disk.
pub fn load(path: &Path) -> Result<StateFile> {
    let file = File::open(path).map_err(|e| ClayError::StateFile(format!("{}: {e}", path.display())))?;
    read_state(BufReader::new(file)).map_err(|e| match e {
        ClayError::StateFile(m) => ClayError::StateFile(format!("{}: {m}", path.display())),
        other => other,
    })
}

/// Writes a state file to disk.
pub fn save(path: &Path, lattice: &Lattice) -> Result<()> {
    let file = File::create(path).map_err(|e| ClayError::StateFile(format!("{}: {e}", path.display())))?;
    let mut w = write_state(BufWriter::new(file), lattice)?;
    w.flush().map_err(|e| ClayError::StateFile(format!("{}: {e}", path.display())))
}

/// Encodes a lattice as `.npz` bytes in memory.
pub fn to_bytes(lattice: &Lattice) -> Result<Vec<u8>> {
    Ok(write_state(std::io::Cursor::new(Vec::new()), lattice)?.into_inner())
}

/// Decodes `.npz` bytes.
pub fn from_bytes(bytes: &[u8]) -> Result<StateFile> {
    read_state(std::io::Cursor::new(bytes))
}

/// Room for an `.npy` header beside the data.
const NPY_HEADER_SLACK: u64 = 64 * 1024;

/// Decodes `.npz` bytes from an untrusted source: before anything is
/// decompressed, every array's uncompressed size (from the zip directory)
/// must fit a lattice of at most `max_cells` cells, so a small upload cannot
/// expand into a huge allocation.
pub fn from_bytes_limited(bytes: &[u8], max_cells: usize) -> Result<StateFile> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(bytes))
        .map_err(|e| ClayError::StateFile(format!("not an .npz archive: {e}")))?;
    let limit = 4 * max_cells as u64 + NPY_HEADER_SLACK;
    for i in 0..zip.len() {
        let entry = zip.by_index_raw(i).map_err(|e| ClayError::StateFile(format!("not an .npz archive: {e}")))?;
        if entry.size() > limit {
            return Err(ClayError::StateFile(format!(
                "array `{}` holds {} bytes, more than a lattice of {max_cells} cells needs",
                entry.name().trim_end_matches(".npy"),
                entry.size()
            )));
        }
    }
    read_state(std::io::Cursor::new(bytes))
}
