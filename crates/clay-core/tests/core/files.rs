//! State files (SPEC §1): round trips and every kind of bad file.

use std::fs::File;
use std::io::{Cursor, Read, Seek, SeekFrom};

use clay_core::npz::{self, load, save};
use clay_core::{ClayError, Dims, Direction, Lattice, OpOutcome, Operation, Params, Rule, Scene, Shape, ToolId};
use clay_core::{lattice, step};
use ndarray::{Array2, Array3, ArrayD, IxDyn};
use ndarray_npy::NpzWriter;

use crate::lattice as lattice_of;

fn write_npz(path: &std::path::Path, f: impl FnOnce(&mut NpzWriter<File>)) {
    let mut w = NpzWriter::new(File::create(path).unwrap());
    f(&mut w);
    w.finish().unwrap();
}

#[test]
fn round_trip_2d_and_3d() {
    let dir = tempfile::tempdir().unwrap();
    let l2 = lattice_of(&[3, 2], &[1, 2, 3, 0, 5, 6], Some(&[0, 0, 0, 1, 0, 0]));
    let l3 = lattice_of(&[2, 1, 3], &[1, 2, 3, 4, 5, 6], None);
    for l in [l2, l3] {
        let p = dir.path().join("s.npz");
        save(&p, &l).unwrap();
        assert_eq!(load(&p).unwrap().lattice, l);
        assert_eq!(npz::from_bytes(&npz::to_bytes(&l).unwrap()).unwrap().lattice, l);
    }
}

#[test]
fn numpy_layout_is_row_major_with_x_fastest() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("s.npz");
    // shape (ny=2, nx=3): mass[y][x] = 10*y + x
    let a = Array2::from_shape_fn((2, 3), |(y, x)| (10 * y + x) as u32);
    write_npz(&p, |w| w.add_array("mass", &a).unwrap());
    let l = load(&p).unwrap().lattice;
    assert_eq!(l.dims(), Dims::new2(3, 2).unwrap());
    assert_eq!(l.mass()[l.dims().index([2, 1, 0])], 12);
}

#[test]
fn obstacle_may_be_bool() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("s.npz");
    let m = Array3::<u32>::zeros((2, 2, 2));
    let o = Array3::from_shape_fn((2, 2, 2), |(z, _, _)| z == 1);
    write_npz(&p, |w| {
        w.add_array("mass", &m).unwrap();
        w.add_array("obstacle", &o).unwrap();
    });
    let l = load(&p).unwrap().lattice;
    assert_eq!(l.obstacle_flags(), vec![0, 0, 0, 0, 1, 1, 1, 1]);
}

fn load_err(f: impl FnOnce(&mut NpzWriter<File>)) -> ClayError {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.npz");
    write_npz(&p, f);
    load(&p).unwrap_err()
}

#[test]
fn bad_files_are_refused_with_the_array_named() {
    let e = load_err(|w| w.add_array("mass", &Array2::<f64>::zeros((2, 2))).unwrap());
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }), "{e}");
    let e = load_err(|w| w.add_array("mass", &Array2::<i32>::zeros((2, 2))).unwrap());
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }), "{e}");
    let e = load_err(|w| w.add_array("other", &Array2::<u32>::zeros((2, 2))).unwrap());
    assert!(e.to_string().contains("mass") && e.to_string().contains("missing"), "{e}");
    let e = load_err(|w| {
        w.add_array("mass", &Array2::<u32>::zeros((2, 2))).unwrap();
        w.add_array("obstacle", &Array2::<u8>::zeros((2, 3))).unwrap();
    });
    assert!(matches!(e, ClayError::StateArray { array: "obstacle", .. }) && e.to_string().contains("shape"), "{e}");
    let e = load_err(|w| {
        w.add_array("mass", &Array2::<u32>::zeros((2, 2))).unwrap();
        w.add_array("obstacle", &Array2::<i64>::zeros((2, 2))).unwrap();
    });
    assert!(matches!(e, ClayError::StateArray { array: "obstacle", .. }), "{e}");
    let e = load_err(|w| {
        w.add_array("mass", &Array2::<u32>::from_elem((2, 2), 7)).unwrap();
        w.add_array("obstacle", &Array2::<u8>::from_elem((2, 2), 1)).unwrap();
    });
    assert!(matches!(e, ClayError::ObstacleWithMass { mass: 7, .. }), "{e}");
    let e = load_err(|w| w.add_array("mass", &Array2::<u32>::from_elem((2, 2), u32::MAX / 2)).unwrap());
    assert!(matches!(e, ClayError::MassOverflow { .. }), "{e}");
    let e = load_err(|w| w.add_array("mass", &ndarray::Array1::<u32>::zeros(4)).unwrap());
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }), "{e}");
    let e = load_err(|w| w.add_array("mass", &Array2::<u32>::zeros((0, 2))).unwrap());
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }), "{e}");
}

#[test]
fn garbage_and_missing_files_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("junk.npz");
    std::fs::write(&p, b"not a zip").unwrap();
    assert!(matches!(load(&p).unwrap_err(), ClayError::StateFile(_)));
    assert!(matches!(load(&dir.path().join("none.npz")).unwrap_err(), ClayError::StateFile(_)));
}

#[test]
fn sizes_are_validated() {
    assert!(Dims::new2(0, 3).is_err());
    assert!(Dims::new3(3, 3, 0).is_err());
    assert!(Dims::new3(1 << 20, 1 << 20, 1 << 20).is_err());
    assert!(Lattice::from_parts(Dims::new2(2, 2).unwrap(), vec![0; 3], None).is_err());
}

#[test]
fn untrusted_uploads_are_checked_before_they_are_decompressed() {
    // 1000×1000 zeros compress to almost nothing, but decode to 4 MB.
    let l = Lattice::new(Dims::new2(1000, 1000).unwrap());
    let bytes = npz::to_bytes(&l).unwrap();
    assert!(bytes.len() < 100_000, "{} bytes", bytes.len());
    let e = npz::from_bytes_limited(&bytes, 10_000).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }) && e.to_string().contains("cells"), "{e}");
    assert!(matches!(e, ClayError::StateArray { over_limit: true, .. }), "told apart from a bad file: {e}");
    assert_eq!(npz::from_bytes_limited(&bytes, 1_000_000).unwrap().lattice, l);
    assert!(npz::from_bytes_limited(b"junk", 10).is_err());
}

// ---------------------------------------------------------------------------
// Hostile archives, built byte by byte: no writer would produce them.

fn crc32(data: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 { (c >> 1) ^ 0xEDB8_8320 } else { c >> 1 };
        }
    }
    !c
}

/// One zip entry: `data` as stored in the archive (already deflated when
/// `deflated`), with the CRC and uncompressed size the directory claims.
struct Entry {
    name: &'static str,
    deflated: bool,
    data: Vec<u8>,
    crc: u32,
    size: u32,
}

/// A stored (uncompressed) entry whose directory tells the truth.
fn stored(name: &'static str, data: Vec<u8>) -> Entry {
    Entry { name, deflated: false, crc: crc32(&data), size: data.len() as u32, data }
}

/// A zip archive: local headers and data, the central directory, its end record.
fn zip(entries: &[Entry]) -> Vec<u8> {
    let u16le = |out: &mut Vec<u8>, v: u16| out.extend_from_slice(&v.to_le_bytes());
    let u32le = |out: &mut Vec<u8>, v: u32| out.extend_from_slice(&v.to_le_bytes());
    let mut out = Vec::new();
    let mut directory = Vec::new();
    for e in entries {
        let offset = out.len() as u32;
        let method = if e.deflated { 8 } else { 0 };
        for (w, central) in [(&mut out, false), (&mut directory, true)] {
            u32le(w, if central { 0x0201_4b50 } else { 0x0403_4b50 });
            if central {
                u16le(w, 20); // made by
            }
            u16le(w, 20); // needed
            u16le(w, 0); // flags
            u16le(w, method);
            u16le(w, 0); // time
            u16le(w, 0x21); // date: 1980-01-01
            u32le(w, e.crc);
            u32le(w, e.data.len() as u32);
            u32le(w, e.size);
            u16le(w, e.name.len() as u16);
            u16le(w, 0); // extra
            if central {
                u16le(w, 0); // comment
                u16le(w, 0); // disk
                u16le(w, 0); // internal attributes
                u32le(w, 0); // external attributes
                u32le(w, offset);
            }
            w.extend_from_slice(e.name.as_bytes());
        }
        out.extend_from_slice(&e.data);
    }
    let directory_offset = out.len() as u32;
    out.extend_from_slice(&directory);
    u32le(&mut out, 0x0605_4b50);
    u16le(&mut out, 0);
    u16le(&mut out, 0);
    u16le(&mut out, entries.len() as u16);
    u16le(&mut out, entries.len() as u16);
    u32le(&mut out, directory.len() as u32);
    u32le(&mut out, directory_offset);
    u16le(&mut out, 0);
    out
}

/// An `.npy` header (version 1.0) declaring `descr` and `shape`, padded as NumPy pads it.
fn npy_header(descr: &str, shape: &str) -> Vec<u8> {
    let mut dict = format!("{{'descr': '{descr}', 'fortran_order': False, 'shape': {shape}, }}");
    while (10 + dict.len() + 1) % 64 != 0 {
        dict.push(' ');
    }
    dict.push('\n');
    let mut out = b"\x93NUMPY\x01\x00".to_vec();
    out.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out
}

fn npy(descr: &str, shape: &str, data: &[u8]) -> Vec<u8> {
    let mut out = npy_header(descr, shape);
    out.extend_from_slice(data);
    out
}

/// A DEFLATE stream (one block of fixed Huffman codes) of `prefix` followed
/// by `zeros` more zero bytes, as matches of 258 at distance 1: 13 bits per
/// 258 bytes. `prefix` must end in a zero byte.
fn deflate_bomb(prefix: &[u8], zeros: u64) -> Vec<u8> {
    struct Bits {
        out: Vec<u8>,
        acc: u64,
        n: u32,
    }
    impl Bits {
        fn put(&mut self, v: u32, len: u32) {
            self.acc |= (v as u64) << self.n;
            self.n += len;
            while self.n >= 8 {
                self.out.push(self.acc as u8);
                self.acc >>= 8;
                self.n -= 8;
            }
        }
        /// A Huffman code goes most significant bit first.
        fn code(&mut self, code: u32, len: u32) {
            self.put(code.reverse_bits() >> (32 - len), len);
        }
    }
    assert_eq!(prefix.last(), Some(&0));
    let mut b = Bits { out: Vec::new(), acc: 0, n: 0 };
    b.put(1, 1); // final block
    b.put(1, 2); // fixed Huffman codes
    for &byte in prefix {
        if byte < 144 { b.code(0x30 + byte as u32, 8) } else { b.code(0x190 + byte as u32 - 144, 9) }
    }
    assert_eq!(zeros % 258, 0);
    for _ in 0..zeros / 258 {
        b.code(0xC5, 8); // length 258 (symbol 285)
        b.code(0, 5); // distance 1
    }
    b.code(0, 7); // end of block
    b.put(0, 7); // flush
    b.out
}

/// Counts the bytes read from an archive.
struct Counting<R> {
    inner: R,
    read: u64,
}
impl<R: Read> Read for Counting<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.read += n as u64;
        Ok(n)
    }
}
impl<R: Seek> Seek for Counting<R> {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        self.inner.seek(pos)
    }
}

fn mass_2x2() -> Entry {
    stored("mass.npy", npy("<u4", "(2, 2)", &[0; 16]))
}

#[test]
fn a_header_that_lies_about_its_shape_is_refused_before_anything_is_allocated() {
    // A few hundred bytes that claim 10^12 cells: decoding them as declared needs 4 TB.
    let bytes = zip(&[stored("mass.npy", npy_header("<u4", "(1000000, 1000000)"))]);
    assert!(bytes.len() < 320, "{}", bytes.len());
    for limit in [1 << 28, lattice::MAX_CELLS] {
        let e = npz::from_bytes_limited(&bytes, limit).unwrap_err();
        assert!(matches!(e, ClayError::StateArray { array: "mass", .. }), "{e}");
        assert!(e.to_string().contains("(1000000, 1000000) is 1000000000000 cells"), "{e}");
    }
    assert!(matches!(npz::from_bytes(&bytes).unwrap_err(), ClayError::StateArray { array: "mass", .. }));
    // Shapes whose product overflows 64 bits are refused the same way.
    let bytes = zip(&[stored("mass.npy", npy_header("<u4", "(4294967296, 4294967296, 4294967296)"))]);
    let e = npz::from_bytes_limited(&bytes, 1 << 28).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }) && e.to_string().contains("2^64"), "{e}");
    // A shape within the limit with its data missing: an error, not a half-read lattice.
    let bytes = zip(&[stored("mass.npy", npy_header("<u4", "(16384, 16384)"))]);
    let e = npz::from_bytes_limited(&bytes, 1 << 28).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }) && e.to_string().contains("ends early"), "{e}");
}

#[test]
fn an_oversized_obstacle_is_refused_before_anything_is_allocated() {
    for (descr, shape) in [("|u1", "(1000000, 1000000)"), ("|b1", "(2, 2, 1000000000000)"), ("|u1", "(2, 3)")] {
        let bytes = zip(&[mass_2x2(), stored("obstacle.npy", npy_header(descr, shape))]);
        let e = npz::from_bytes_limited(&bytes, 1 << 28).unwrap_err();
        assert!(matches!(e, ClayError::StateArray { array: "obstacle", .. }), "{e}");
        assert!(e.to_string().contains(&format!("shape {shape} does not match mass shape (2, 2)")), "{e}");
    }
    let bytes = zip(&[mass_2x2(), stored("tool.npy", npy_header("|u1", "(1000000, 1000000)"))]);
    let e = npz::from_bytes_limited(&bytes, 1 << 28).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "tool", .. }), "{e}");
    let bytes = zip(&[mass_2x2(), stored("obstacle.npy", npy("|u1", "(2, 2)", &[0; 5]))]);
    let e = npz::from_bytes_limited(&bytes, 1 << 28).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "obstacle", .. }) && e.to_string().contains("more data"), "{e}");
}

#[test]
fn a_deflate_bomb_is_refused_after_inflating_only_what_its_shape_needs() {
    // `mass` declares 2×2 cells and the directory claims the 144 bytes
    // that needs, but the stream inflates to 1 GiB.
    let real = npy("<u4", "(2, 2)", &[0; 16]);
    let data = deflate_bomb(&real, 258 << 22);
    assert!(data.len() > 6_000_000, "{}", data.len());
    let mass = Entry { name: "mass.npy", deflated: true, crc: crc32(&real), size: real.len() as u32, data };
    let bytes = zip(&[mass]);
    let mut archive = Counting { inner: Cursor::new(&bytes[..]), read: 0 };
    let e = npz::read_state_limited(&mut archive, 1 << 28).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "mass", .. }) && e.to_string().contains("more data"), "{e}");
    // The reader stopped one byte past the declared data: it read a few
    // kilobytes of the 6.8 MB stream (and the directory), no more.
    assert!(archive.read < 256 * 1024, "read {} of {} bytes", archive.read, bytes.len());
    assert!(npz::from_bytes_limited(&bytes, 1 << 28).unwrap_err().to_string().contains("mass"));
}

#[test]
fn arrays_the_reader_does_not_know_are_never_inflated() {
    let mut l = Lattice::new(Dims::new2(2, 2).unwrap());
    l.set_mass([1, 1, 0], 9).unwrap();
    let mut mass = 0u32.to_le_bytes().repeat(3);
    mass.extend_from_slice(&9u32.to_le_bytes());
    // Not a deflate stream at all, and a bomb: either would fail if inflated.
    let junk = Entry { name: "junk.npy", deflated: true, crc: 0, size: 10, data: vec![0xff; 1000] };
    let bomb = deflate_bomb(&npy("<u4", "(2, 2)", &[0; 16]), 258 << 16);
    let bomb = Entry { name: "notes.npy", deflated: true, crc: 0, size: 10, data: bomb };
    let bytes = zip(&[junk, stored("mass.npy", npy("<u4", "(2, 2)", &mass)), bomb]);
    let mut archive = Counting { inner: Cursor::new(&bytes[..]), read: 0 };
    assert_eq!(npz::read_state_limited(&mut archive, 4).unwrap().lattice, l);
    assert!(archive.read < 64 * 1024, "read {} of {} bytes", archive.read, bytes.len());
}

#[test]
fn headers_are_parsed_strictly() {
    let load = |entries: &[Entry]| npz::from_bytes_limited(&zip(entries), 1 << 20);
    // Big-endian masses and Fortran order are NumPy's too.
    let be: Vec<u8> = [1u32, 2, 3, 4, 5, 6].iter().flat_map(|v| v.to_be_bytes()).collect();
    let l = load(&[stored("mass.npy", npy(">u4", "(2, 3)", &be))]).unwrap().lattice;
    assert_eq!(l.mass(), &[1, 2, 3, 4, 5, 6]);
    let mut fortran = npy_header("<u4", "(2, 3)");
    let dict = fortran.iter().position(|&b| b == b'F').unwrap();
    fortran[dict..dict + 5].copy_from_slice(b"True ");
    fortran.extend([1u32, 4, 2, 5, 3, 6].iter().flat_map(|v| v.to_le_bytes()));
    assert_eq!(load(&[stored("mass.npy", fortran)]).unwrap().lattice, l);
    // A header length past the bound, an unknown version, a bad magic, junk.
    let mut long = b"\x93NUMPY\x02\x00".to_vec();
    long.extend_from_slice(&u32::MAX.to_le_bytes());
    for (data, says) in [
        (long, "header claims 4294967295 bytes"),
        (b"\x93NUMPY\x04\x00\x10\x00".to_vec(), "version 4.0"),
        (b"PK\x03\x04".to_vec(), "not an .npy array"),
        (npy("<u4", "(2, 2", &[0; 16]), "malformed"),
        (npy("<u4", "(2, 2), 'extra': 1", &[0; 16]), "unknown key"),
        (npy("<u4", "(4,)", &[0; 16]), "2 or 3 dimensions"),
        (npy("<i4", "(2, 2)", &[0; 16]), "'<i4'"),
    ] {
        let e = load(&[stored("mass.npy", data)]).unwrap_err();
        assert!(matches!(e, ClayError::StateArray { array: "mass", .. }) && e.to_string().contains(says), "{e}");
    }
    let e = load(&[mass_2x2(), stored("obstacle.npy", npy("|b1", "(2, 2)", &[0, 1, 2, 0]))]).unwrap_err();
    assert!(matches!(e, ClayError::StateArray { array: "obstacle", .. }) && e.to_string().contains("byte 2"), "{e}");
}

// ---------------------------------------------------------------------------
// Tools survive a round trip through a file.

/// A 3D scene with clay on the floor, a box and a sphere tool moved about
/// and the automaton run between the moves.
fn pressed_scene() -> (Scene, Params) {
    let dims = Dims::new3(14, 12, 10).unwrap();
    let mut l = Lattice::new(dims);
    for z in 0..3 {
        for y in 2..10 {
            for x in 2..12 {
                l.set_mass([x, y, z], 60 + (x * 7 + y * 3 + z) as u32 % 40).unwrap();
            }
        }
    }
    l.set_wall([0, 0, 0]).unwrap();
    let params = Params::new(Rule::Prorata, 100).with_seed(5);
    let mut scene = Scene::new(l);
    scene.place(ToolId(3), Shape::Box { min: [3, 3, 6], size: [4, 3, 2] }).unwrap();
    scene.place(ToolId(0), Shape::Sphere { center: [11, 9, 7], radius: 2 }).unwrap();
    let mut s = 0;
    for (tool, path) in [
        (ToolId(3), vec![[3, 3, 3], [5, 4, 2]]),
        (ToolId(0), vec![[11, 9, 4], [10, 9, 3]]),
        (ToolId(3), vec![[6, 4, 2]]),
    ] {
        let out = scene.apply(&Operation::Stroke { tool, path }).unwrap();
        assert!(matches!(out, OpOutcome::Moved { refused: None, .. }), "{out:?}");
        step::run(scene.lattice_mut(), &params, s, 7);
        s += 7;
    }
    (scene, params)
}

/// A shape moved so that its anchor is at `to`.
fn at(shape: &Shape, to: [i64; 3]) -> Shape {
    match shape.clone() {
        Shape::Box { size, .. } => Shape::Box { min: to, size },
        Shape::Sphere { radius, .. } => Shape::Sphere { center: to, radius },
        Shape::Cylinder { axis, radius, length, .. } => Shape::Cylinder { axis, center: to, radius, length },
    }
}

/// The tools of a scene as (id, position, shape at its position).
fn tools_of(scene: &Scene) -> Vec<(ToolId, [i64; 3], Shape)> {
    scene.tools().map(|(id, t)| (id, t.position(), at(t.shape(), t.position()))).collect()
}

#[test]
fn exports_keep_their_tools() {
    let (scene, params) = pressed_scene();
    assert_eq!(tools_of(&scene).len(), 2);
    assert!(scene.tools().all(|(_, t)| t.position() != t.shape().anchor()), "the tools have moved");
    let bytes = npz::scene_to_bytes(&scene).unwrap();
    let file = npz::from_bytes_limited(&bytes, 1 << 20).unwrap();
    assert_eq!(file.tool_shapes.as_ref().map(Vec::len), Some(2));
    let mut restored = file.into_scene().unwrap();
    assert_eq!(restored.lattice(), scene.lattice());
    assert_eq!(tools_of(&restored), tools_of(&scene));
    // Restoring again from the restored scene's export gives the same scene.
    let again = npz::from_bytes(&npz::scene_to_bytes(&restored).unwrap()).unwrap().into_scene().unwrap();
    assert_eq!(again, restored);
    // Pushing on gives the same bits as on the original.
    let mut original = scene;
    let mut outcomes = Vec::new();
    for scene in [&mut original, &mut restored] {
        let mut s = 21;
        let mut done = Vec::new();
        for (tool, path) in [(ToolId(3), vec![[6, 4, 1], [7, 4, 1]]), (ToolId(0), vec![[9, 9, 3], [8, 9, 3]])] {
            done.push(scene.apply(&Operation::Stroke { tool, path }).unwrap());
            step::run(scene.lattice_mut(), &params, s, 9);
            s += 9;
        }
        done.push(
            scene
                .apply(&Operation::Move { tool: ToolId(3), direction: Direction::DOWN_3D })
                .unwrap_or_else(|e| OpOutcome::Moved { unit_moves: 0, refused: Some(e.to_string()) }),
        );
        outcomes.push(done);
    }
    assert_eq!(outcomes[0], outcomes[1]);
    assert!(outcomes[0][..2].iter().all(|o| matches!(o, OpOutcome::Moved { unit_moves: 2.., .. })), "{outcomes:?}");
    assert_eq!(restored.lattice(), original.lattice());
    assert_eq!(tools_of(&restored), tools_of(&original));
    // Through a file on disk too.
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("scene.npz");
    npz::save_scene(&p, &original).unwrap();
    let back = npz::load_limited(&p, 1 << 20).unwrap().into_scene().unwrap();
    assert_eq!((back.lattice(), tools_of(&back)), (original.lattice(), tools_of(&original)));
}

#[test]
fn two_dimensional_tools_come_back_too() {
    let mut l = Lattice::new(Dims::new2(12, 9).unwrap());
    for x in 3..9 {
        l.set_mass([x, 0, 0], 80).unwrap();
    }
    let mut scene = Scene::new(l);
    scene.place(ToolId(1), Shape::Box { min: [2, 4, 0], size: [8, 2, 1] }).unwrap();
    scene.place(ToolId(2), Shape::Sphere { center: [10, 7, 0], radius: 1 }).unwrap();
    scene.apply(&Operation::Stroke { tool: ToolId(1), path: vec![[2, 1, 0]] }).unwrap();
    scene.apply(&Operation::Stroke { tool: ToolId(2), path: vec![[9, 6, 0]] }).unwrap();
    let restored = npz::from_bytes(&npz::scene_to_bytes(&scene).unwrap()).unwrap().into_scene().unwrap();
    assert_eq!((restored.lattice(), tools_of(&restored)), (scene.lattice(), tools_of(&scene)));
}

#[test]
fn files_without_tool_shapes_keep_tools_as_walls() {
    let (scene, _) = pressed_scene();
    // `to_bytes` of a lattice writes the `tool` array but no shapes.
    let file = npz::from_bytes(&npz::to_bytes(scene.lattice()).unwrap()).unwrap();
    assert!(file.tools.is_some() && file.tool_shapes.is_none());
    let walls = file.into_scene().unwrap();
    assert_eq!(walls.tools().count(), 0);
    assert_eq!(walls.lattice().obstacle_flags(), scene.lattice().obstacle_flags());
    assert!(walls.lattice().owner().iter().all(|&o| o <= lattice::WALL));
}

/// A scene's file with its `tool_shapes` replaced by `rows`.
fn with_rows(scene: &Scene, rows: &[[i64; npz::TOOL_ROW]]) -> Vec<u8> {
    let l = scene.lattice();
    let shape = IxDyn(&l.dims().numpy_shape());
    let mut w = NpzWriter::new(Cursor::new(Vec::new()));
    w.add_array("mass", &ArrayD::from_shape_vec(shape.clone(), l.mass().to_vec()).unwrap()).unwrap();
    w.add_array("obstacle", &ArrayD::from_shape_vec(shape.clone(), l.obstacle_flags()).unwrap()).unwrap();
    let tools: Vec<u8> = l.owner().iter().map(|&o| o.saturating_sub(lattice::TOOL_BASE - 1)).collect();
    w.add_array("tool", &ArrayD::from_shape_vec(shape, tools).unwrap()).unwrap();
    let flat: Vec<i64> = rows.iter().flatten().copied().collect();
    w.add_array("tool_shapes", &Array2::from_shape_vec((rows.len(), npz::TOOL_ROW), flat).unwrap()).unwrap();
    w.finish().unwrap().into_inner()
}

#[test]
fn tool_shapes_that_disagree_with_the_file_are_refused() {
    let mut l = Lattice::new(Dims::new2(8, 8).unwrap());
    l.set_mass([5, 1, 0], 5).unwrap();
    let mut scene = Scene::new(l);
    scene.place(ToolId(0), Shape::Box { min: [4, 4, 0], size: [2, 2, 1] }).unwrap();
    scene.unit_move(ToolId(0), Direction { axis: clay_core::Axis::X, positive: true }).unwrap();
    // id, kind, anchor, params, position
    let good = [0, 0, 4, 4, 0, 2, 2, 1, 5, 4, 0];
    assert_eq!(npz::from_bytes(&with_rows(&scene, &[good])).unwrap().into_scene().unwrap().tools().count(), 1);
    let restore = |rows: &[[i64; npz::TOOL_ROW]]| {
        npz::from_bytes_limited(&with_rows(&scene, rows), 64).and_then(|f| f.into_scene()).unwrap_err()
    };
    let mut cases: Vec<([i64; npz::TOOL_ROW], &str)> = Vec::new();
    let mut row = |col: usize, v: i64, says: &'static str| {
        let mut r = good;
        r[col] = v;
        cases.push((r, says));
    };
    row(8, 4, "where the `tool` array has no tool"); // the wrong position
    row(9, 0, "holds clay"); // a position over clay
    row(5, 3, "where the `tool` array has no tool"); // the wrong size
    row(0, 1, "where the `tool` array has tool 0"); // the wrong id
    row(0, 254, "tool id 254");
    row(0, -1, "tool id -1");
    row(1, 7, "shape kind 7");
    row(5, 0, "every side of a box must be at least 1");
    row(5, -1, "outside the i64 coordinate range"); // a side of 2^64 - 1
    row(8, i64::MIN, "no cell of the tool lies in the lattice");
    row(6, 3, "where the `tool` array has no tool"); // one row higher than the tool is
    row(1, 1, "columns 6 and 7 must be 0");
    row(1, 2, "needs a 3D lattice"); // a cylinder (radius 2, length 2, axis y) on a 2D lattice
    cases.push(([0, 1, 4, 4, 0, 1 << 40, 0, 0, 5, 4, 0], "radius 1099511627776 is not in"));
    for (r, says) in cases {
        let e = restore(&[r]);
        assert!(matches!(e, ClayError::StateArray { array: "tool_shapes", .. }), "{e}");
        assert!(e.to_string().contains(says), "{says}: {e}");
    }
    // In 2D a box's z side and the z of its anchor mean nothing.
    for (col, v) in [(7, -5), (4, i64::MIN), (10, 0)] {
        let mut r = good;
        r[col] = v;
        assert!(npz::from_bytes(&with_rows(&scene, &[r])).unwrap().into_scene().is_ok(), "{r:?}");
    }
    let e = restore(&[good, good]);
    assert!(e.to_string().contains("listed twice"), "{e}");
    let e = restore(&[]);
    assert!(e.to_string().contains("where the `tool` array has tool 0"), "{e}");
}

#[test]
fn absurd_but_legal_tools_come_back_too() {
    // Shapes any size and anywhere in i64, as long as a cell is in the lattice.
    let mut l = Lattice::new(Dims::new2(8, 8).unwrap());
    l.set_mass([6, 0, 0], 30).unwrap();
    let mut scene = Scene::new(l);
    let tall = (i64::MAX - 5) as u64 + 1; // from y = 5 to y = i64::MAX
    scene.place(ToolId(7), Shape::Box { min: [2, 5, i64::MIN], size: [3, tall, u64::MAX] }).unwrap();
    scene.place(ToolId(9), Shape::Sphere { center: [-3, 1, 99], radius: 4 }).unwrap();
    scene.unit_move(ToolId(9), Direction { axis: clay_core::Axis::X, positive: true }).unwrap();
    let mut restored = npz::from_bytes(&npz::scene_to_bytes(&scene).unwrap()).unwrap().into_scene().unwrap();
    assert_eq!((restored.lattice(), tools_of(&restored)), (scene.lattice(), tools_of(&scene)));
    // The same moves are allowed and refused on both.
    let up = Direction { axis: clay_core::Axis::Y, positive: true };
    let mut outcomes = Vec::new();
    for s in [&mut scene, &mut restored] {
        assert!(s.unit_move(ToolId(7), Direction::DOWN_2D).is_ok());
        assert!(s.unit_move(ToolId(7), up).is_ok());
        assert!(s.unit_move(ToolId(7), up).unwrap_err().to_string().contains("i64"));
        // The sphere sits at z = 99 of a 2D lattice: its strokes fail alike.
        outcomes.push(format!("{:?}", s.apply(&Operation::Stroke { tool: ToolId(9), path: vec![[-1, 1, 0]] })));
    }
    assert_eq!(outcomes[0], outcomes[1]);
    assert_eq!((restored.lattice(), tools_of(&restored)), (scene.lattice(), tools_of(&scene)));
}
