//! Python values into the core's parameters. A value of the wrong kind is a
//! `TypeError`, one out of range a `ValueError`, and both name the
//! parameter as the CLI does (`invalid parameter `threshold`: …`); the
//! core's own refusals keep the CLI's words.

use clay_core::{AlphaQ16, ClayError, Params, Rule};
use pyo3::exceptions::{PyOverflowError, PyTypeError, PyValueError};
use pyo3::prelude::*;

/// The core's refusal as Python sees it: the CLI's message, as a `ValueError`.
pub(crate) fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The engine's refusal: bad parameters are `ValueError`s; a worker that
/// failed is a `RuntimeError` (the lattice keeps its last consistent state).
pub(crate) fn engine_error(e: clay_engine::EngineError) -> PyErr {
    match e {
        clay_engine::EngineError::Param { .. } | clay_engine::EngineError::Clay(_) => value_error(e),
        other => pyo3::exceptions::PyRuntimeError::new_err(other.to_string()),
    }
}

fn param(name: &str, reason: impl std::fmt::Display) -> String {
    format!("invalid parameter `{name}`: {reason}")
}

/// An integer in `lo..=hi` (anything with `__index__`: Python and NumPy
/// integers, not floats).
pub(crate) fn int_in(name: &str, v: &Bound<'_, PyAny>, lo: i128, hi: i128) -> PyResult<i128> {
    match v.extract::<i128>() {
        Ok(n) if (lo..=hi).contains(&n) => Ok(n),
        Ok(n) => Err(PyValueError::new_err(param(name, format!("{n} is not in {lo}..={hi}")))),
        Err(e) if e.is_instance_of::<PyOverflowError>(v.py()) => {
            Err(PyValueError::new_err(param(name, format!("{v} is not in {lo}..={hi}"))))
        }
        Err(_) => Err(PyTypeError::new_err(param(
            name,
            format!("expected an integer, not {}", v.get_type().name().map(|n| n.to_string()).unwrap_or_default()),
        ))),
    }
}

pub(crate) fn u32_arg(name: &str, v: &Bound<'_, PyAny>) -> PyResult<u32> {
    Ok(int_in(name, v, 0, u32::MAX as i128)? as u32)
}
pub(crate) fn u64_arg(name: &str, v: &Bound<'_, PyAny>) -> PyResult<u64> {
    Ok(int_in(name, v, 0, u64::MAX as i128)? as u64)
}
pub(crate) fn i64_arg(name: &str, v: &Bound<'_, PyAny>) -> PyResult<i64> {
    Ok(int_in(name, v, i64::MIN as i128, i64::MAX as i128)? as i64)
}
pub(crate) fn usize_arg(name: &str, v: &Bound<'_, PyAny>) -> PyResult<usize> {
    Ok(int_in(name, v, 0, usize::MAX as i128)? as usize)
}

/// A rule by name (`"arata"`, `"bingham"`, `"sorted"`, `"prorata"`) or by
/// number (0–3).
pub(crate) fn rule(v: &Bound<'_, PyAny>) -> PyResult<Rule> {
    let text = if let Ok(s) = v.extract::<String>() {
        s
    } else if v.extract::<i128>().is_ok() {
        v.to_string()
    } else {
        return Err(PyTypeError::new_err(param("rule", "expected a rule name or number (0-3)")));
    };
    text.parse().map_err(|e: ClayError| value_error(e))
}

/// A real alpha in Q16, as `--alpha` takes it.
pub(crate) fn alpha(v: &Bound<'_, PyAny>) -> PyResult<AlphaQ16> {
    let a: f64 = v.extract().map_err(|_| PyTypeError::new_err(param("alpha", "expected a real number")))?;
    AlphaQ16::from_real(a).map_err(value_error)
}

/// An optional argument: `default` when not given (or None).
pub(crate) fn opt<T>(
    v: Option<&Bound<'_, PyAny>>,
    default: T,
    f: impl Fn(&Bound<'_, PyAny>) -> PyResult<T>,
) -> PyResult<T> {
    match v {
        Some(v) if !v.is_none() => f(v),
        _ => Ok(default),
    }
}

/// The automaton's parameters, as `--rule --threshold --alpha --seed` give
/// them; the defaults are the CLI's (and SPEC §6's): prorata, T = 100,
/// alpha 0.5, seed 0.
pub(crate) fn params(
    rule_v: Option<&Bound<'_, PyAny>>,
    threshold: Option<&Bound<'_, PyAny>>,
    alpha_v: Option<&Bound<'_, PyAny>>,
    seed: Option<&Bound<'_, PyAny>>,
) -> PyResult<Params> {
    use clay_core::defaults;
    let alpha_default = AlphaQ16::from_real(defaults::ALPHA).map_err(value_error)?;
    Ok(Params::new(
        opt(rule_v, Rule::Prorata, rule)?,
        opt(threshold, defaults::THRESHOLD, |v| u32_arg("threshold", v))?,
    )
    .with_alpha(opt(alpha_v, alpha_default, alpha)?)
    .with_seed(opt(seed, defaults::SEED, |v| u64_arg("seed", v))?))
}

/// A point of 2 or 3 integers (`z` = 0 when two are given).
pub(crate) fn point(name: &str, v: &Bound<'_, PyAny>) -> PyResult<[i64; 3]> {
    let items: Vec<Bound<'_, PyAny>> = v
        .try_iter()
        .map_err(|_| PyTypeError::new_err(param(name, "expected a point: 2 or 3 integers")))?
        .collect::<PyResult<_>>()?;
    let mut p = [0i64; 3];
    match items.len() {
        2 | 3 => {
            for (k, item) in items.iter().enumerate() {
                p[k] = i64_arg(name, item)?;
            }
            Ok(p)
        }
        n => Err(PyValueError::new_err(param(name, format!("a point has 2 or 3 coordinates, not {n}")))),
    }
}

/// Sides of 2 or 3 non-negative integers.
pub(crate) fn sides(name: &str, v: &Bound<'_, PyAny>) -> PyResult<[u64; 3]> {
    let p = point(name, v)?;
    let n = v.len().unwrap_or(3);
    let mut s = [1u64; 3];
    for k in 0..n.min(3) {
        s[k] = u64::try_from(p[k]).map_err(|_| PyValueError::new_err(param(name, format!("{} is negative", p[k]))))?;
    }
    Ok(s)
}

/// The one-line name of a Python value's type, for messages.
pub(crate) fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type().name().map(|n| n.to_string()).unwrap_or_default()
}
