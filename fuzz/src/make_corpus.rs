//! Writes the seed corpora: `cargo run --bin make_corpus` in `fuzz/`.
//! Small real state files for `npz_reader` (2D and 3D, walls, bool
//! obstacles, tools with and without `tool_shapes`), and a few byte strings
//! for `session_ops` (any bytes decode to some session).

use std::path::Path;

use clay_core::npz;
use clay_core::tool::{Axis, Operation, Scene, Shape, ToolId};
use clay_core::{Dims, Direction, Lattice};

fn write(dir: &Path, name: &str, bytes: &[u8]) {
    std::fs::create_dir_all(dir).expect("corpus folder");
    std::fs::write(dir.join(format!("seed-{name}")), bytes).expect("seed file");
}

/// The same archive with every entry stored uncompressed (as `np.savez`
/// writes), so that mutations reach the `.npy` headers directly.
fn stored(bytes: &[u8]) -> Vec<u8> {
    use std::io::{Cursor, Read, Write};
    let mut zip = zip::ZipArchive::new(Cursor::new(bytes)).expect("a zip");
    let mut out = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).expect("an entry");
        let mut data = Vec::new();
        entry.read_to_end(&mut data).expect("entry data");
        out.start_file(entry.name(), options).expect("entry");
        out.write_all(&data).expect("entry data");
    }
    out.finish().expect("a zip").into_inner()
}

fn write_both(dir: &Path, name: &str, bytes: &[u8]) {
    write(dir, &format!("{name}.npz"), bytes);
    write(dir, &format!("{name}-stored.npz"), &stored(bytes));
}

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let npz_dir = root.join("npz_reader");

    let mut l2 = Lattice::uniform(Dims::new2(5, 4).unwrap(), 200, 1);
    l2.set_mass([0, 0, 0], 0).unwrap();
    l2.set_wall([0, 0, 0]).unwrap();
    write_both(&npz_dir, "2d", &npz::to_bytes(&l2).unwrap());
    write_both(&npz_dir, "3d", &npz::to_bytes(&Lattice::uniform(Dims::new3(3, 2, 4).unwrap(), 90, 2)).unwrap());
    write(&npz_dir, "1x1.npz", &npz::to_bytes(&Lattice::new(Dims::new2(1, 1).unwrap())).unwrap());

    let mut scene = Scene::new(Lattice::uniform(Dims::new2(8, 6).unwrap(), 0, 3));
    scene.place(ToolId(0), Shape::Box { min: [1, 3, 0], size: [3, 2, 1] }).unwrap();
    scene.place(ToolId(2), Shape::Sphere { center: [6, 2, 0], radius: 1 }).unwrap();
    scene.apply(&Operation::Stroke { tool: ToolId(0), path: vec![[2, 2, 0]] }).unwrap();
    write_both(&npz_dir, "2d-tools", &npz::scene_to_bytes(&scene).unwrap());
    write(&npz_dir, "2d-tools-no-shapes.npz", &npz::to_bytes(scene.lattice()).unwrap());

    let mut scene = Scene::new(Lattice::new(Dims::new3(6, 5, 4).unwrap()));
    scene.lattice_mut().set_mass([2, 2, 0], 40).unwrap();
    scene.place(ToolId(1), Shape::Cylinder { axis: Axis::Y, center: [2, 0, 2], radius: 1, length: 5 }).unwrap();
    scene.unit_move(ToolId(1), Direction { axis: Axis::X, positive: true }).unwrap();
    write_both(&npz_dir, "3d-cylinder", &npz::scene_to_bytes(&scene).unwrap());

    let session_dir = root.join("session_ops");
    let mut z = 7u64;
    for (k, len) in [64usize, 200, 700, 2000].into_iter().enumerate() {
        let bytes: Vec<u8> = (0..len)
            .map(|_| {
                z = clay_core::rule::splitmix64(z);
                z as u8
            })
            .collect();
        write(&session_dir, &format!("random-{k}"), &bytes);
    }
    println!("wrote seeds under {}", root.display());
}
