//! The exports at the crate's boundary: meshes closed, outward and holding
//! the clay's volume; mesh files parsed back by other crates' readers; `.vti`
//! read back exactly; pictures decoded.

use std::io::Cursor;

use clay_core::scenario::{ScenarioConfig, ScenarioKind, run_scenario};
use clay_core::{Dims, Lattice, Rule, Scene, Sequential, Shape, ToolId};
use clay_export::{ExportError, ExportOptions, Format, Mesh, State, export, mesh, vti};
use proptest::prelude::*;

fn cells_at_or_above(lattice: &Lattice, level: u32) -> u64 {
    lattice.mass().iter().filter(|&&m| m >= level).count() as u64
}

/// A box of clay at mass `m` in a lattice of `sides`.
fn block(sides: [usize; 3], min: [usize; 3], size: [usize; 3], m: u32) -> Lattice {
    let mut l = Lattice::new(Dims::new3(sides[0], sides[1], sides[2]).unwrap());
    for z in min[2]..min[2] + size[2] {
        for y in min[1]..min[1] + size[1] {
            for x in min[0]..min[0] + size[0] {
                l.set_mass([x, y, z], m).unwrap();
            }
        }
    }
    l
}

/// A scenario run to its end with one rule, at a small size.
fn pressed(kind: ScenarioKind, size: usize) -> Scene {
    let mut cfg = ScenarioConfig::new(kind, Rule::Bingham);
    cfg.size = size;
    let report = run_scenario(&cfg, &mut Sequential, |_, _| {}).unwrap();
    assert!(report.unit_moves > 0, "{kind:?} pressed nothing");
    report.final_scene
}

fn inside(lattice: &Lattice, level: u32, p: [f64; 3]) -> bool {
    let d = lattice.dims();
    let c = p.map(|v| v.floor() as i64);
    d.index_of(c).is_some_and(|i| lattice.mass()[i] >= level)
}

/// Fraction of triangles whose normal points from clay to no clay: the cell
/// a little behind the triangle's centre is clay, the one a little in front
/// is not.
fn outward_fraction(m: &Mesh, lattice: &Lattice, level: u32) -> f64 {
    let v = m.vertices();
    let good = m
        .triangles()
        .iter()
        .enumerate()
        .filter(|&(k, t)| {
            let n = m.triangle_normal(k);
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            let c = [0, 1, 2].map(|a| t.iter().map(|&i| v[i as usize][a] as f64).sum::<f64>() / 3.0);
            let at = |s: f64| [0, 1, 2].map(|a| c[a] + s * n[a] / len);
            inside(lattice, level, at(-0.3)) && !inside(lattice, level, at(0.3))
        })
        .count();
    good as f64 / m.triangles().len() as f64
}

/// The checks every surface must pass; returns the relative volume error.
fn assert_closed_outward(m: &Mesh, lattice: &Lattice, level: u32, what: &str) -> f64 {
    assert!(!m.is_empty(), "{what}: empty mesh");
    assert!(m.is_watertight(), "{what}: an edge is not shared by exactly two triangles");
    assert!(m.is_consistently_oriented(), "{what}: neighbouring triangles disagree on orientation");
    assert!(m.is_manifold(), "{what}: a vertex is not a single fan");
    let volume = m.signed_volume();
    assert!(volume > 0.0, "{what}: signed volume {volume} (normals point in)");
    let cells = cells_at_or_above(lattice, level);
    assert_eq!(m.cells(), cells, "{what}: cells counted");
    let error = (volume - cells as f64) / cells as f64;
    assert!(error.abs() < 0.04, "{what}: volume {volume:.1} vs {cells} cells ({:+.2}%)", 100.0 * error);
    let out = outward_fraction(m, lattice, level);
    assert!(out > 0.97, "{what}: only {:.1}% of the normals point out of the clay", 100.0 * out);
    error
}

#[test]
fn a_cube_is_closed_outward_and_holds_its_cells() {
    // One cube away from the sides, one on the floor against two walls.
    for (min, what) in [([4, 5, 3], "floating"), ([0, 0, 0], "in a corner")] {
        let l = block([24, 24, 24], min, [16, 16, 16], 100);
        let m = mesh(&l, 50).unwrap();
        let error = assert_closed_outward(&m, &l, 50, what);
        assert!(error < 0.0 && error > -0.02, "{what}: chamfered edges lose a little ({error})");
        assert_eq!(m.filled_cells(), 0);
        // Flat faces lie on the faces of the boundary cells.
        let lo = m.vertices().iter().fold([f32::MAX; 3], |a, v| [0, 1, 2].map(|i| a[i].min(v[i])));
        let hi = m.vertices().iter().fold([f32::MIN; 3], |a, v| [0, 1, 2].map(|i| a[i].max(v[i])));
        assert_eq!(lo, min.map(|c| c as f32), "{what}");
        assert_eq!(hi, min.map(|c| c as f32 + 16.0), "{what}");
    }
    // The level decides: at 101 nothing is clay.
    let l = block([8, 8, 8], [2, 2, 2], [4, 4, 4], 100);
    let m = mesh(&l, 101).unwrap();
    assert!(m.is_empty() && m.is_watertight() && m.cells() == 0);
}

#[test]
fn pressed_cubes_are_closed_outward_and_hold_their_cells() {
    // N = 48: a cube of 16³ cells, compacted by the press to about half.
    // Chamfered edges and corners cost about 2% of so small a shape.
    for kind in [ScenarioKind::CubeBigPlate, ScenarioKind::CubeSmallPlate, ScenarioKind::CubeTwoPlates] {
        let scene = pressed(kind, 48);
        let l = scene.lattice();
        let levels: &[u32] = if kind == ScenarioKind::CubeSmallPlate { &[50] } else { &[50, 100] };
        for &level in levels {
            let m = mesh(l, level).unwrap();
            assert_closed_outward(&m, l, level, &format!("{} N=48 level {level}", kind.name()));
        }
    }
}

#[test]
fn touching_cells_are_filled_into_a_manifold() {
    // Two cells touching along an edge, two at a corner, and a hole at a
    // corner of two blocks: surface nets alone meshes each non-manifold.
    let mut l = Lattice::new(Dims::new3(9, 9, 9).unwrap());
    for c in [[1, 1, 1], [2, 2, 1], [5, 5, 5], [6, 6, 6]] {
        l.set_mass(c, 100).unwrap();
    }
    let m = mesh(&l, 50).unwrap();
    assert!(m.is_manifold(), "repaired mesh is a manifold");
    assert!(m.filled_cells() > 0 && m.filled_cells() <= 4, "filled {}", m.filled_cells());
    assert!(m.signed_volume() > 0.0);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    /// Any pattern of clay, however ragged, meshes as a closed outward
    /// manifold.
    #[test]
    fn random_clay_meshes_as_a_closed_manifold(
        sides in [1usize..7, 1usize..7, 1usize..7],
        fill in 0u64..100,
        seed in any::<u64>(),
    ) {
        let dims = Dims::new3(sides[0], sides[1], sides[2]).unwrap();
        let mut z = seed;
        let mass = (0..dims.len()).map(|_| {
            z = clay_core::rule::splitmix64(z);
            if z % 100 < fill { 100 } else { (z >> 32) as u32 % 50 }
        }).collect();
        let l = Lattice::from_parts(dims, mass, None).unwrap();
        let m = mesh(&l, 50).unwrap();
        prop_assert!(m.is_manifold());
        prop_assert_eq!(m.cells(), cells_at_or_above(&l, 50));
        if m.cells() > 0 {
            prop_assert!(m.signed_volume() > 0.0);
        } else {
            prop_assert!(m.is_empty());
        }
    }
}

fn stl_triangles(bytes: &[u8]) -> stl_io::IndexedMesh {
    stl_io::read_stl(&mut Cursor::new(bytes)).unwrap()
}

#[test]
fn mesh_files_parse_back_to_the_same_mesh() {
    let scene = pressed(ScenarioKind::CubeBigPlate, 16);
    let l = scene.lattice();
    let opts = ExportOptions::new(100);
    let m = mesh(l, 50).unwrap();
    let (nv, nt) = (m.vertices().len(), m.triangles().len());

    let stl = export(&scene, Format::Stl, &opts).unwrap();
    assert_eq!(stl.len(), 84 + 50 * nt);
    let read = stl_triangles(&stl);
    assert_eq!(read.faces.len(), nt);
    assert_eq!(read.vertices.len(), nv, "STL corners merge back into the mesh's vertices");
    for (face, t) in read.faces.iter().zip(m.triangles()) {
        let corners: Vec<[f32; 3]> = face.vertices.iter().map(|&i| read.vertices[i].into()).collect();
        let want: Vec<[f32; 3]> = t.iter().map(|&i| m.vertices()[i as usize]).collect();
        assert_eq!(corners, want);
        let n: [f32; 3] = face.normal.into();
        let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        assert!((len - 1.0).abs() < 1e-4, "unit facet normal");
    }

    let obj = export(&scene, Format::Obj, &opts).unwrap();
    let options = tobj::LoadOptions { triangulate: false, ..Default::default() };
    let (models, _) =
        tobj::load_obj_buf(&mut Cursor::new(&obj), &options, |_| Err(tobj::LoadError::OpenFileFailed)).unwrap();
    assert_eq!(models.len(), 1);
    let obj_mesh = &models[0].mesh;
    assert_eq!(obj_mesh.indices.len(), 3 * nt);
    assert_eq!(obj_mesh.positions.len(), 3 * nv);
    // tobj numbers vertices in the order faces first use them: compare the
    // corners' positions, which OBJ's decimal numbers carry exactly.
    let corner = |i: u32| {
        let i = 3 * i as usize;
        [obj_mesh.positions[i], obj_mesh.positions[i + 1], obj_mesh.positions[i + 2]]
    };
    for (face, t) in obj_mesh.indices.chunks_exact(3).zip(m.triangles()) {
        assert_eq!(face.iter().map(|&i| corner(i)).collect::<Vec<_>>(), t.map(|i| m.vertices()[i as usize]).to_vec());
    }

    use ply_rs_bw::parser::Parser;
    use ply_rs_bw::ply::{DefaultElement, Property};
    let ply = export(&scene, Format::Ply, &opts).unwrap();
    let parsed = Parser::<DefaultElement>::new().read_ply(&mut Cursor::new(&ply)).unwrap();
    assert_eq!(parsed.header.encoding, ply_rs_bw::ply::Encoding::BinaryLittleEndian);
    let vertices = &parsed.payload["vertex"];
    let faces = &parsed.payload["face"];
    assert_eq!((vertices.len(), faces.len()), (nv, nt));
    for (e, v) in vertices.iter().zip(m.vertices()) {
        let got = ["x", "y", "z"].map(|k| match e[k] {
            Property::Float(f) => f,
            ref other => panic!("vertex {k} is {other:?}"),
        });
        assert_eq!(&got, v);
    }
    for (e, t) in faces.iter().zip(m.triangles()) {
        match &e["vertex_indices"] {
            Property::ListInt(l) => assert_eq!(l.iter().map(|&i| i as u32).collect::<Vec<_>>(), t.to_vec()),
            other => panic!("vertex_indices is {other:?}"),
        }
    }
}

#[test]
fn mesh_formats_need_a_3d_state_and_a_level() {
    let flat = Lattice::new(Dims::new2(8, 8).unwrap());
    for f in [Format::Stl, Format::Obj, Format::Ply] {
        let e = export(&flat, f, &ExportOptions::new(100)).unwrap_err();
        assert!(matches!(e, ExportError::NotThreeD { .. }), "{e}");
        assert!(e.to_string().contains("3D"), "{e}");
    }
    let cube = block([4, 4, 4], [1, 1, 1], [2, 2, 2], 100);
    let e = export(&cube, Format::Stl, &ExportOptions::new(100).with_level(0)).unwrap_err();
    assert!(e.to_string().contains("level"), "{e}");
    assert_eq!(ExportOptions::new(100).surface_level().unwrap(), 50);
    assert_eq!(ExportOptions::new(1).surface_level().unwrap(), 1, "the default level is at least 1");
    // Nothing at or above the level: an empty but valid mesh.
    let stl = export(&cube, Format::Stl, &ExportOptions::new(100).with_level(1000)).unwrap();
    assert_eq!(stl_triangles(&stl).faces.len(), 0);
}

#[test]
fn formats_have_their_command_line_names() {
    for f in Format::ALL {
        assert_eq!(f.to_string().parse::<Format>().unwrap(), f);
        assert_eq!(f.to_string().to_uppercase().parse::<Format>().unwrap(), f);
    }
    assert_eq!(Format::ALL.map(|f| f.name()), ["npz", "png", "vti", "stl", "obj", "ply"]);
    let e = "gltf".parse::<Format>().unwrap_err();
    assert!(e.to_string().contains("gltf") && e.to_string().contains("vti"), "{e}");
}

fn random_lattice(dims: Dims, seed: u64, walls: bool) -> Lattice {
    let mut z = seed;
    let mut next = || {
        z = clay_core::rule::splitmix64(z);
        z
    };
    let mut mass = Vec::with_capacity(dims.len());
    let mut obstacle = Vec::with_capacity(dims.len());
    for _ in 0..dims.len() {
        let r = next();
        let wall = walls && r % 7 == 0;
        obstacle.push(wall as u8);
        mass.push(if wall { 0 } else { (r >> 20) as u32 % 100_000 });
    }
    Lattice::from_parts(dims, mass, Some(obstacle)).unwrap()
}

#[test]
fn vti_reads_back_the_lattice_exactly() {
    for dims in [Dims::new2(17, 9).unwrap(), Dims::new3(5, 7, 3).unwrap(), Dims::new3(1, 1, 1).unwrap()] {
        let l = random_lattice(dims, 7, true);
        let bytes = export(&l, Format::Vti, &ExportOptions::new(100)).unwrap();
        let back = vti::from_bytes(&bytes).unwrap();
        assert_eq!(back.lattice, l, "{dims}");
        assert_eq!(back.tools, None, "{dims}: no tool array without tools");
        let text = String::from_utf8_lossy(&bytes[..200]);
        let ez = if dims.rank() == 2 { 0 } else { dims.nz() };
        assert!(text.contains(&format!("WholeExtent=\"0 {} 0 {} 0 {ez}\"", dims.nx(), dims.ny())), "{text}");
    }
    // A scene's tools come back as obstacles plus the tool array.
    let mut scene = Scene::new(block([10, 10, 10], [2, 2, 0], [6, 6, 4], 50));
    scene.place(ToolId(3), Shape::Box { min: [1, 1, 4], size: [8, 8, 2] }).unwrap();
    let bytes = export(&scene, Format::Vti, &ExportOptions::new(100)).unwrap();
    let back = vti::from_bytes(&bytes).unwrap();
    assert_eq!(back.lattice.mass(), scene.lattice().mass());
    assert_eq!(back.lattice.obstacle_flags(), scene.lattice().obstacle_flags());
    let tools = back.tools.unwrap();
    assert_eq!(tools.iter().filter(|&&t| t == 4).count(), 8 * 8 * 2);
    assert!(tools.iter().all(|&t| t == 0 || t == 4));
    // ... and a state read with a tool array writes it again.
    let state = State::new(&back.lattice, Some(&tools)).unwrap();
    assert_eq!(vti::from_bytes(&vti::to_bytes(state).unwrap()).unwrap().tools.unwrap(), tools);
}

#[test]
fn vti_reader_refuses_what_it_did_not_write() {
    let l = random_lattice(Dims::new3(4, 3, 2).unwrap(), 1, true);
    let good = vti::to_bytes(&l).unwrap();
    let refused = |bytes: &[u8], needle: &str| {
        let e = vti::from_bytes(bytes).unwrap_err().to_string();
        assert!(e.contains(needle), "expected `{needle}` in: {e}");
    };
    refused(&good[..good.len() - 60], "past the end");
    refused(b"<VTKFile type=\"ImageData\">", "AppendedData");
    let marker = b"<AppendedData encoding=\"raw\">\n   _";
    let data = good.windows(marker.len()).position(|w| w == marker).unwrap() + marker.len();
    let edit = |from: &str, to: &str| {
        [String::from_utf8_lossy(&good[..data]).replace(from, to).as_bytes(), &good[data..]].concat()
    };
    refused(&edit("type=\"UInt32\"", "type=\"Float32\""), "mass");
    refused(&edit("0 4 0 3 0 2", "0 4 0 3 0 9"), "bytes");
    refused(&edit("header_type=\"UInt64\"", "header_type=\"UInt32\""), "header_type");
    refused(&edit("Name=\"obstacle\"", "Name=\"walls\""), "walls");
    // An obstacle holding clay is refused by the lattice's own check.
    let mut bad = good.clone();
    let (mass_at, obstacle_at) = (data + 8, data + 8 + 4 * 24 + 8);
    let free = (0..24).find(|&i| bad[obstacle_at + i] == 0).unwrap();
    bad[obstacle_at + free] = 1;
    bad[mass_at + 4 * free..mass_at + 4 * free + 4].copy_from_slice(&7u32.to_le_bytes());
    assert!(vti::from_bytes(&good).is_ok());
    assert!(vti::from_bytes(&bad).is_err());
}

fn png_size(bytes: &[u8]) -> (u32, u32) {
    let reader = png::Decoder::new(Cursor::new(bytes)).read_info().unwrap();
    let info = reader.info();
    (info.width, info.height)
}

#[test]
fn pictures_decode_to_the_expected_size() {
    // 2D: the slice alone, 10 pixels a cell (640 / 64), at least 360 wide.
    let flat = random_lattice(Dims::new2(64, 32).unwrap(), 3, false);
    let (w, h) = png_size(&export(&flat, Format::Png, &ExportOptions::new(100)).unwrap());
    assert_eq!((w, h), (2 * 16 + 640, 30 + 320 + 56));
    // A long lattice is sampled down: the picture's size is bounded.
    let long = random_lattice(Dims::new2(20_000, 3).unwrap(), 5, true);
    let (w, h) = png_size(&export(&long, Format::Png, &ExportOptions::new(100)).unwrap());
    assert_eq!((w, h), (2 * 16 + 640, 30 + 1 + 56));
    let tall = random_lattice(Dims::new3(2, 2, 3000).unwrap(), 5, false);
    let (w, h) = png_size(&export(&tall, Format::Png, &ExportOptions::new(100)).unwrap());
    assert_eq!((w, h), (2 * 16 + 360 + 24 + 600, 30 + 480 + 56));
    // 3D: the slice (16 pixels a cell at most) and the surface beside it.
    let scene = pressed(ScenarioKind::CubeBigPlate, 24);
    let png = export(&scene, Format::Png, &ExportOptions::new(100).with_title("cube")).unwrap();
    if let Ok(dir) = std::env::var("CLAY_EXPORT_PICTURES") {
        std::fs::write(std::path::Path::new(&dir).join("pressed-cube.png"), &png).unwrap();
    }
    let (w, h) = png_size(&png);
    assert_eq!((w, h), (2 * 16 + 384 + 24 + 480, 30 + 384 + 56));
    // The surface panel shows clay: some pixels there have the clay's hue.
    let mut reader = png::Decoder::new(Cursor::new(&png)).read_info().unwrap();
    let mut rgb = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut rgb).unwrap();
    let clayish = (30..30 + 384)
        .flat_map(|y| (16 + 384 + 24..w).map(move |x| (x, y)))
        .filter(|&(x, y)| {
            let i = 3 * (y * w + x) as usize;
            let (r, g, b) = (rgb[i] as i32, rgb[i + 1] as i32, rgb[i + 2] as i32);
            r > g + 25 && g > b + 15
        })
        .count();
    assert!(clayish > 2000, "{clayish} clay-coloured pixels in the surface view");
}

#[test]
fn npz_export_is_the_core_state_file() {
    let l = random_lattice(Dims::new3(6, 5, 4).unwrap(), 9, true);
    let bytes = export(&l, Format::Npz, &ExportOptions::new(100)).unwrap();
    assert_eq!(clay_core::npz::from_bytes(&bytes).unwrap().lattice, l);
    // A scene's file keeps its tools: read back, it is the same scene.
    let mut scene = Scene::new(block([10, 10, 10], [2, 2, 0], [6, 6, 4], 50));
    scene.place(ToolId(1), Shape::Box { min: [1, 1, 4], size: [8, 8, 2] }).unwrap();
    let bytes = export(&scene, Format::Npz, &ExportOptions::new(100)).unwrap();
    let back = clay_core::npz::from_bytes(&bytes).unwrap().into_scene().unwrap();
    assert_eq!(back.lattice(), scene.lattice());
    assert_eq!(back.tool(ToolId(1)).unwrap().position(), scene.tool(ToolId(1)).unwrap().position());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]
    #[test]
    fn vti_round_trips_any_lattice(
        sides in proptest::collection::vec(1usize..9, 2..=3),
        seed in any::<u64>(),
        walls in any::<bool>(),
    ) {
        let l = random_lattice(Dims::from_sides(&sides).unwrap(), seed, walls);
        prop_assert_eq!(vti::from_bytes(&vti::to_bytes(&l).unwrap()).unwrap().lattice, l);
    }
}
