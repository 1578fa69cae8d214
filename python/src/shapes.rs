//! Tool and deposit shapes (SPEC §4): `clay.Box`, `clay.Sphere`,
//! `clay.Cylinder`, the core's three, with 2D points taking `z` = 0.

use clay_core::{Axis, Shape};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::args::{point, sides, u32_arg, u64_arg, usize_arg};

/// An axis-aligned box from its low corner `min` and its `size`
/// (2 or 3 values each; a 2D size's depth is 1).
#[pyclass(module = "clay", frozen, eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub struct Box {
    pub(crate) shape: Shape,
}

#[pymethods]
impl Box {
    #[new]
    fn new(min: &Bound<'_, PyAny>, size: &Bound<'_, PyAny>) -> PyResult<Box> {
        Ok(Box { shape: Shape::Box { min: point("min", min)?, size: sides("size", size)? } })
    }
    fn __repr__(&self) -> String {
        repr(&self.shape)
    }
}

/// A ball of `radius` around `center`.
#[pyclass(module = "clay", frozen, eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub struct Sphere {
    pub(crate) shape: Shape,
}

#[pymethods]
impl Sphere {
    #[new]
    fn new(center: &Bound<'_, PyAny>, radius: &Bound<'_, PyAny>) -> PyResult<Sphere> {
        Ok(Sphere { shape: Shape::Sphere { center: point("center", center)?, radius: u32_arg("radius", radius)? } })
    }
    fn __repr__(&self) -> String {
        repr(&self.shape)
    }
}

/// A cylinder along lattice axis `axis` (0, 1, 2 or "x", "y", "z") of
/// `radius`, from `center` (on the axis) over `length` cells.
#[pyclass(module = "clay", frozen, eq, from_py_object)]
#[derive(Clone, PartialEq)]
pub struct Cylinder {
    pub(crate) shape: Shape,
}

#[pymethods]
impl Cylinder {
    #[new]
    fn new(
        axis: &Bound<'_, PyAny>,
        center: &Bound<'_, PyAny>,
        radius: &Bound<'_, PyAny>,
        length: &Bound<'_, PyAny>,
    ) -> PyResult<Cylinder> {
        Ok(Cylinder {
            shape: Shape::Cylinder {
                axis: axis_arg(axis)?,
                center: point("center", center)?,
                radius: u32_arg("radius", radius)?,
                length: u64_arg("length", length)?,
            },
        })
    }
    fn __repr__(&self) -> String {
        repr(&self.shape)
    }
}

/// A lattice axis: 0, 1, 2, or "x", "y", "z".
pub(crate) fn axis_arg(v: &Bound<'_, PyAny>) -> PyResult<Axis> {
    let i = match v.extract::<String>() {
        Ok(s) => match s.trim().to_ascii_lowercase().as_str() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            _ => 3,
        },
        Err(_) => usize_arg("axis", v)?,
    };
    Axis::from_index(i)
        .ok_or_else(|| PyValueError::new_err(format!("invalid parameter `axis`: {v} is not 0, 1, 2 (x, y, z)")))
}

/// The core's shape of a `clay.Box`, `clay.Sphere` or `clay.Cylinder`.
pub(crate) fn shape_arg(v: &Bound<'_, PyAny>) -> PyResult<Shape> {
    if let Ok(b) = v.cast::<Box>() {
        return Ok(b.get().shape.clone());
    }
    if let Ok(s) = v.cast::<Sphere>() {
        return Ok(s.get().shape.clone());
    }
    if let Ok(c) = v.cast::<Cylinder>() {
        return Ok(c.get().shape.clone());
    }
    Err(PyTypeError::new_err(format!(
        "invalid parameter `shape`: expected clay.Box, clay.Sphere or clay.Cylinder, not {}",
        crate::args::type_name(v)
    )))
}

/// A shape as Python would write it.
pub(crate) fn repr(s: &Shape) -> String {
    match s {
        Shape::Box { min, size } => format!("clay.Box(min={min:?}, size={size:?})"),
        Shape::Sphere { center, radius } => format!("clay.Sphere(center={center:?}, radius={radius})"),
        Shape::Cylinder { axis, center, radius, length } => {
            format!("clay.Cylinder(axis={}, center={center:?}, radius={radius}, length={length})", axis.index())
        }
    }
}

/// A shape as a Python object of its class.
pub(crate) fn to_py<'py>(py: Python<'py>, s: &Shape) -> PyResult<Bound<'py, PyAny>> {
    Ok(match s {
        Shape::Box { .. } => Bound::new(py, Box { shape: s.clone() })?.into_any(),
        Shape::Sphere { .. } => Bound::new(py, Sphere { shape: s.clone() })?.into_any(),
        Shape::Cylinder { .. } => Bound::new(py, Cylinder { shape: s.clone() })?.into_any(),
    })
}
