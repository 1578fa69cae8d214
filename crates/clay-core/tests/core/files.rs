//! State files (SPEC §1): round trips and every kind of bad file.

use std::fs::File;

use clay_core::npz::{self, load, save};
use clay_core::{ClayError, Dims, Lattice};
use ndarray::{Array2, Array3};
use ndarray_npy::NpzWriter;

use crate::lattice;

fn write_npz(path: &std::path::Path, f: impl FnOnce(&mut NpzWriter<File>)) {
    let mut w = NpzWriter::new(File::create(path).unwrap());
    f(&mut w);
    w.finish().unwrap();
}

#[test]
fn round_trip_2d_and_3d() {
    let dir = tempfile::tempdir().unwrap();
    let l2 = lattice(&[3, 2], &[1, 2, 3, 0, 5, 6], Some(&[0, 0, 0, 1, 0, 0]));
    let l3 = lattice(&[2, 1, 3], &[1, 2, 3, 4, 5, 6], None);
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
    assert!(matches!(e, ClayError::StateFile(_)) && e.to_string().contains("mass"), "{e}");
    assert_eq!(npz::from_bytes_limited(&bytes, 1_000_000).unwrap().lattice, l);
    assert!(npz::from_bytes_limited(b"junk", 10).is_err());
}
