//! NumPy arrays that look into a [`crate::lattice::Lattice`]'s own cells,
//! without a copy. This is the crate's only `unsafe`.
//!
//! # Why it is sound
//!
//! A view is a NumPy array over memory that Rust owns: the lattice's mass
//! (`u32`) and owner (`u8`) vectors. Its `base` is the Python `Lattice`
//! object, so the object (and with it the vectors) lives at least as long
//! as any view. The invariant that makes the pointers stay valid:
//!
//! > **A `Lattice` never reallocates or replaces its cell vectors.** Its
//! > shape is fixed when it is made; every method writes cells in place
//! > (the engine's runs, tool operations, `set_state`), none builds a new
//! > `clay_core::Lattice` into an existing object.
//!
//! `tests/test_lattice.py::test_views_keep_their_memory` checks it: it
//! takes views, runs every mutating method, and checks that the views'
//! data pointers are those of fresh ones and show the new cells.
//!
//! Rust touches the cells only inside `Lattice` methods, each holding the
//! object's exclusive PyO3 borrow, so no two Rust borrows alias. NumPy code
//! writing a view from another thread while a run (which releases the GIL)
//! is going on races with that run: the contract of every NumPy array
//! shared with native code that releases the GIL, and a documented rule of
//! `Lattice` (its docstring). The owner view is read-only: NumPy cannot
//! make it writable again, since its base exposes no writable buffer.

use ndarray::{ArrayView, ArrayViewMut, IxDyn};
use numpy::{PyArray, PyArrayDyn};
use pyo3::prelude::*;

/// A writable view of `cells` (C order, `shape`) owned by `owner`.
///
/// `cells` must be the lattice's own mass vector, borrowed mutably from the
/// object `owner` (module invariant above).
pub(crate) fn mass_view<'py>(
    cells: &mut [u32],
    shape: &[usize],
    owner: Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<u32>>> {
    assert_eq!(shape.iter().product::<usize>(), cells.len(), "a view covers the whole vector");
    // SAFETY: the pointer comes from a live `&mut [u32]` of `shape`'s
    // length; the memory belongs to `owner`, kept alive by the array's base
    // and never reallocated while it lives (module invariant).
    let view: ArrayViewMut<'_, u32, IxDyn> = unsafe { ArrayViewMut::from_shape_ptr(IxDyn(shape), cells.as_mut_ptr()) };
    // SAFETY: as above: `owner` owns the memory and outlives the array.
    Ok(unsafe { PyArray::borrow_from_array(&view, owner) })
}

/// A read-only view of `cells` (C order, `shape`) owned by `owner`.
pub(crate) fn owner_view<'py>(
    cells: &[u8],
    shape: &[usize],
    owner: Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArrayDyn<u8>>> {
    assert_eq!(shape.iter().product::<usize>(), cells.len(), "a view covers the whole vector");
    // SAFETY: as for `mass_view`; the array is made read-only before it is
    // returned, so nothing writes through this shared borrow.
    let view: ArrayView<'_, u8, IxDyn> = unsafe { ArrayView::from_shape_ptr(IxDyn(shape), cells.as_ptr()) };
    // SAFETY: `owner` owns the memory and outlives the array.
    let array = unsafe { PyArray::borrow_from_array(&view, owner) };
    array.call_method1("setflags", (false,))?;
    Ok(array)
}
