//! VTK XML image data (`.vti`), for ParaView and VTK, and a reader of exactly
//! what [`to_bytes`] writes.
//!
//! The lattice is one image: whole extent `0 nx 0 ny 0 nz` (points; `0 nx 0
//! ny 0 0` for a 2D lattice), origin 0, spacing 1, so that cell `(x, y, z)`
//! is the unit cube `[x, x+1] × [y, y+1] × [z, z+1]` — where the surface
//! meshes put it. The per-cell values are **cell data**, because a mass
//! belongs to a cell, not to a corner:
//!
//! - `mass`: `UInt32`, the cell's mass;
//! - `obstacle`: `UInt8`, 1 for a wall or a tool's cell, 0 for a free one;
//! - `tool`: `UInt8`, tool id + 1 on a tool's cells, 0 elsewhere (only when
//!   the state has tools).
//!
//! Arrays are in the linear order of SPEC §1 (`x` fastest), which is VTK's
//! order too. They are stored raw in one `<AppendedData encoding="raw">`
//! block, each behind a `UInt64` byte count (`header_type="UInt64"`,
//! little endian): about 5 bytes a cell, and no base64 pass. In ParaView,
//! `Threshold` works on the cell data directly; `Contour` wants point data,
//! so put `Cell Data to Point Data` before it.

use clay_core::{Dims, Lattice};

use crate::State;
use crate::error::{ExportError, Result};

/// A state read back from a `.vti` file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VtiState {
    /// The lattice; a tool's cells are obstacles (walls) here.
    pub lattice: Lattice,
    /// Per cell: 0, or tool id + 1, when the file has a `tool` array.
    pub tools: Option<Vec<u8>>,
}

/// Encodes a state as `.vti` bytes.
pub fn to_bytes<'a>(state: impl Into<State<'a>>) -> Result<Vec<u8>> {
    let state = state.into();
    let lattice = state.lattice();
    let dims = lattice.dims();
    let n = dims.len();
    let [nx, ny, nz] = dims.sides();
    let ez = if dims.rank() == 2 { 0 } else { nz };
    let extent = format!("0 {nx} 0 {ny} 0 {ez}");
    let tools = state.has_tools();
    let mut arrays = vec![("UInt32", "mass", 4 * n), ("UInt8", "obstacle", n)];
    if tools {
        arrays.push(("UInt8", "tool", n));
    }
    let mut header = String::new();
    header.push_str("<?xml version=\"1.0\"?>\n");
    header
        .push_str("<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n");
    header.push_str(&format!("  <ImageData WholeExtent=\"{extent}\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"));
    header.push_str(&format!("    <Piece Extent=\"{extent}\">\n"));
    header.push_str("      <CellData Scalars=\"mass\">\n");
    let mut offset = 0usize;
    for (ty, name, bytes) in &arrays {
        header.push_str(&format!(
            "        <DataArray type=\"{ty}\" Name=\"{name}\" NumberOfComponents=\"1\" format=\"appended\" offset=\"{offset}\"/>\n"
        ));
        offset += 8 + bytes;
    }
    header.push_str("      </CellData>\n    </Piece>\n  </ImageData>\n  <AppendedData encoding=\"raw\">\n   _");
    let mut out = Vec::with_capacity(header.len() + offset + 32);
    out.extend_from_slice(header.as_bytes());
    out.extend_from_slice(&(4 * n as u64).to_le_bytes());
    for m in lattice.mass() {
        out.extend_from_slice(&m.to_le_bytes());
    }
    out.extend_from_slice(&(n as u64).to_le_bytes());
    out.extend(lattice.owner().iter().map(|&o| (o != clay_core::lattice::FREE) as u8));
    if tools {
        out.extend_from_slice(&(n as u64).to_le_bytes());
        out.extend((0..n).map(|i| state.tool_code(i)));
    }
    out.extend_from_slice(b"\n  </AppendedData>\n</VTKFile>\n");
    Ok(out)
}

const APPENDED: &str = "<AppendedData encoding=\"raw\">";

fn bad(reason: impl Into<String>) -> ExportError {
    ExportError::Vti(reason.into())
}

/// The value of attribute `name` in a tag's text.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// The text of the first tag `<name ...>` in `xml`.
fn tag<'a>(xml: &'a str, name: &str) -> Option<&'a str> {
    let open = format!("<{name} ");
    let start = xml.find(&open)?;
    let len = xml[start..].find('>')?;
    Some(&xml[start..start + len])
}

/// Decodes `.vti` bytes written by [`to_bytes`] into the state they hold.
/// Anything else — another layout, encoding or type, arrays missing, short
/// or out of place — is refused with the reason; nothing is allocated beyond
/// what the input itself holds.
pub fn from_bytes(bytes: &[u8]) -> Result<VtiState> {
    let at = bytes
        .windows(APPENDED.len())
        .position(|w| w == APPENDED.as_bytes())
        .ok_or_else(|| bad("no raw <AppendedData> block (only the files clay writes are read: raw appended binary)"))?;
    let xml = std::str::from_utf8(&bytes[..at]).map_err(|_| bad("the XML header is not UTF-8"))?;
    let rest = &bytes[at + APPENDED.len()..];
    let underscore = rest.iter().position(|&b| b == b'_').ok_or_else(|| bad("appended data has no `_` marker"))?;
    if !rest[..underscore].iter().all(u8::is_ascii_whitespace) {
        return Err(bad("unexpected text before the appended data's `_` marker"));
    }
    let data = &rest[underscore + 1..];

    let file = tag(xml, "VTKFile").ok_or_else(|| bad("no <VTKFile> element"))?;
    for (name, want) in [("type", "ImageData"), ("byte_order", "LittleEndian"), ("header_type", "UInt64")] {
        if attr(file, name) != Some(want) {
            return Err(bad(format!("VTKFile {name} must be \"{want}\", found {:?}", attr(file, name))));
        }
    }
    let image = tag(xml, "ImageData").ok_or_else(|| bad("no <ImageData> element"))?;
    let extent: Vec<usize> = attr(image, "WholeExtent")
        .ok_or_else(|| bad("ImageData has no WholeExtent"))?
        .split_whitespace()
        .map(|v| v.parse().map_err(|_| bad(format!("WholeExtent value `{v}` is not a count"))))
        .collect::<Result<_>>()?;
    let [0, nx, 0, ny, 0, ez] = extent[..] else {
        return Err(bad(format!("WholeExtent must be `0 nx 0 ny 0 nz`, found {extent:?}")));
    };
    for (name, want) in [("Origin", "0 0 0"), ("Spacing", "1 1 1")] {
        if attr(image, name) != Some(want) {
            return Err(bad(format!("ImageData {name} must be \"{want}\", found {:?}", attr(image, name))));
        }
    }
    let dims = if ez == 0 { Dims::new2(nx, ny) } else { Dims::new3(nx, ny, ez) }?;
    let n = dims.len();

    let cell_data = xml.find("<CellData").ok_or_else(|| bad("no <CellData> element"))?;
    let mut mass = None;
    let mut obstacle = None;
    let mut tools = None;
    let mut search = &xml[cell_data..];
    while let Some(start) = search.find("<DataArray ") {
        let len = search[start..].find('>').ok_or_else(|| bad("unterminated <DataArray>"))?;
        let array = &search[start..start + len];
        search = &search[start + len..];
        let name = attr(array, "Name").ok_or_else(|| bad("a DataArray has no Name"))?;
        let ty = attr(array, "type").ok_or_else(|| bad(format!("array `{name}` has no type")))?;
        if attr(array, "format") != Some("appended") {
            return Err(bad(format!("array `{name}` is not in the appended block")));
        }
        let offset: usize = attr(array, "offset")
            .and_then(|o| o.parse().ok())
            .ok_or_else(|| bad(format!("array `{name}` has no valid offset")))?;
        let (width, slot) = match (name, ty) {
            ("mass", "UInt32") => (4, &mut mass),
            ("obstacle", "UInt8") => (1, &mut obstacle),
            ("tool", "UInt8") => (1, &mut tools),
            ("mass" | "obstacle" | "tool", _) => return Err(bad(format!("array `{name}` has type {ty}"))),
            _ => return Err(bad(format!("unknown array `{name}`"))),
        };
        if slot.is_some() {
            return Err(bad(format!("array `{name}` appears twice")));
        }
        *slot = Some(block(data, offset, width * n, name)?);
    }
    let mass = mass.ok_or_else(|| bad("array `mass` is missing"))?;
    let obstacle = obstacle.ok_or_else(|| bad("array `obstacle` is missing"))?;
    let mass = mass.chunks_exact(4).map(|c| u32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    if let Some(i) = obstacle.iter().position(|&o| o > 1) {
        return Err(bad(format!(
            "array `obstacle` holds {} at cell {:?}; expected 0 or 1",
            obstacle[i],
            dims.coords(i)
        )));
    }
    let lattice = Lattice::from_parts(dims, mass, Some(obstacle.to_vec()))?;
    let tools = tools.map(<[u8]>::to_vec);
    if let Some(t) = &tools
        && let Some(i) = (0..n).find(|&i| t[i] != 0 && !lattice.is_obstacle(i))
    {
        return Err(bad(format!("array `tool`: cell {:?} is a tool cell but not an obstacle", dims.coords(i))));
    }
    Ok(VtiState { lattice, tools })
}

/// The `len` bytes of the appended block at `offset`, checked against its
/// `UInt64` byte count.
fn block<'a>(data: &'a [u8], offset: usize, len: usize, name: &str) -> Result<&'a [u8]> {
    let short = || bad(format!("array `{name}` runs past the end of the appended data"));
    let count = data.get(offset..offset.checked_add(8).ok_or_else(short)?).ok_or_else(short)?;
    let count = u64::from_le_bytes(count.try_into().expect("8 bytes"));
    if count != len as u64 {
        return Err(bad(format!("array `{name}` holds {count} bytes; the extent needs {len}")));
    }
    let start = offset + 8;
    data.get(start..start.checked_add(len).ok_or_else(short)?).ok_or_else(short)
}
