//! Mesh files: binary STL (by `stl_io`), Wavefront OBJ and binary
//! little-endian PLY (written here; the crate docs say why).

use std::io::Write;

use crate::Format;
use crate::error::{ExportError, Result};
use crate::mesh::{Mesh, unit};

/// Encodes a mesh as `stl`, `obj` or `ply`.
pub fn encode_mesh(mesh: &Mesh, format: Format) -> Result<Vec<u8>> {
    match format {
        Format::Stl => stl(mesh),
        Format::Obj => obj(mesh),
        Format::Ply => ply(mesh),
        other => Err(ExportError::NotAMesh(other)),
    }
}

fn stl(mesh: &Mesh) -> Result<Vec<u8>> {
    let count = mesh.triangles().len();
    if count > u32::MAX as usize {
        return Err(ExportError::TooLarge { what: "mesh for stl", detail: format!("{count} triangles") });
    }
    let v = mesh.vertices();
    let triangles = mesh.triangles().iter().enumerate().map(|(k, t)| stl_io::Triangle {
        normal: stl_io::Normal::new(unit(mesh.triangle_normal(k)).map(|c| c as f32)),
        vertices: t.map(|i| stl_io::Vertex::new(v[i as usize])),
    });
    let mut out = Vec::with_capacity(84 + 50 * count);
    stl_io::write_stl(&mut out, triangles)?;
    Ok(out)
}

fn obj(mesh: &Mesh) -> Result<Vec<u8>> {
    let mut out = Vec::with_capacity(32 * (mesh.vertices().len() + mesh.triangles().len()) + 256);
    writeln!(out, "# clay surface: {} vertices, {} triangles", mesh.vertices().len(), mesh.triangles().len())?;
    writeln!(out, "# lattice units (cell (x, y, z) is [x, x+1] x [y, y+1] x [z, z+1]), z up, faces counter-clockwise")?;
    writeln!(out, "o clay")?;
    for [x, y, z] in mesh.vertices() {
        writeln!(out, "v {x} {y} {z}")?;
    }
    for [a, b, c] in mesh.triangles() {
        writeln!(out, "f {} {} {}", a + 1, b + 1, c + 1)?;
    }
    Ok(out)
}

fn ply(mesh: &Mesh) -> Result<Vec<u8>> {
    let (nv, nt) = (mesh.vertices().len(), mesh.triangles().len());
    if nv > i32::MAX as usize {
        return Err(ExportError::TooLarge { what: "mesh for ply", detail: format!("{nv} vertices") });
    }
    let mut out = Vec::with_capacity(512 + 12 * nv + 13 * nt);
    write!(
        out,
        "ply\nformat binary_little_endian 1.0\ncomment clay surface, lattice units, z up\n\
         element vertex {nv}\nproperty float x\nproperty float y\nproperty float z\n\
         element face {nt}\nproperty list uchar int vertex_indices\nend_header\n"
    )?;
    for v in mesh.vertices() {
        for c in v {
            out.extend_from_slice(&c.to_le_bytes());
        }
    }
    for t in mesh.triangles() {
        out.push(3);
        for &i in t {
            out.extend_from_slice(&(i as i32).to_le_bytes());
        }
    }
    Ok(out)
}
