//! Conversions between Python objects and kernel types. No physics here.

use nalgebra::{Matrix3, SVector, Vector3};
use numpy::ndarray::Array2;
use numpy::ndarray::Dimension;
use numpy::npyffi::{_PyArray_GET_ITEM_DATA, NPY_ARRAY_WRITEABLE};
use numpy::{
    AllowTypeChange, Element, PyArray, PyArray1, PyArray2, PyArrayLikeDyn, PyArrayMethods,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyOverflowError, PyTypeError};

use super::errors::invalid;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

use crate::error::Error;

/// `obj` as a float64 array: its values (C order) and shape.
/// A `TypeError` naming `name` when it is not numeric.
pub fn array(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<(Vec<f64>, Vec<usize>)> {
    if let Some(values) = flat_numbers(obj) {
        let shape = vec![values.len()];
        return Ok((values, shape));
    }
    if let Ok(arr) = obj.cast_exact::<PyArray1<f64>>() {
        if arr.is_contiguous() {
            // SAFETY: the values are copied at once, holding the interpreter
            // and calling nothing else, so neither Python nor Rust code can
            // write to the array while the slice lives.
            let values = unsafe { arr.as_slice() }
                .map_err(|e| PyTypeError::new_err(format!("{name}: {e}")))?
                .to_vec();
            let shape = vec![values.len()];
            return Ok((values, shape));
        }
    }
    let arr: PyArrayLikeDyn<'_, f64, AllowTypeChange> = obj.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "{name}: expected an array of numbers, got {}",
            type_name(obj)
        ))
    })?;
    let shape = arr.shape().to_vec();
    let values = arr.as_array().iter().copied().collect();
    Ok((values, shape))
}

/// The values of a flat list or tuple whose items are all Python floats or
/// ints, read without numpy (whose conversion of a short list costs about a
/// microsecond, much of a short run's fixed cost); `None` for anything else,
/// which goes through numpy. Both give the same values: a float is itself,
/// an int its nearest float.
fn flat_numbers(obj: &Bound<'_, PyAny>) -> Option<Vec<f64>> {
    let number = |item: Bound<'_, PyAny>| -> Option<f64> {
        if let Ok(x) = item.cast_exact::<PyFloat>() {
            Some(x.value())
        } else if item.is_exact_instance_of::<PyInt>() {
            item.extract::<f64>().ok()
        } else {
            None
        }
    };
    if let Ok(list) = obj.cast_exact::<PyList>() {
        list.iter().map(number).collect()
    } else if let Ok(tuple) = obj.cast_exact::<PyTuple>() {
        tuple.iter().map(number).collect()
    } else {
        None
    }
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map_or_else(|_| "an object".into(), |n| n.to_string())
}

fn shape_str(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// A vector of exactly `N` finite numbers.
pub fn vector<const N: usize>(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<SVector<f64, N>> {
    let (v, shape) = array(obj, name)?;
    if shape != [N] {
        return Err(invalid(
            name,
            format!("expected shape ({N},), got {}", shape_str(&shape)),
        ));
    }
    crate::error::finite_entries(name, &v)?;
    Ok(SVector::from_column_slice(&v))
}

/// A 3x3 matrix of finite numbers (rows first, as numpy writes it).
pub fn matrix3(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Matrix3<f64>> {
    let (v, shape) = array(obj, name)?;
    if shape != [3, 3] {
        return Err(invalid(
            name,
            format!("expected shape (3, 3), got {}", shape_str(&shape)),
        ));
    }
    for (k, x) in v.iter().enumerate() {
        if !x.is_finite() {
            return Err(Error::InvalidParameter {
                field: format!("{name}[{}][{}]", k / 3, k % 3),
                value: *x,
                rule: "must be finite",
            }
            .into());
        }
    }
    Ok(Matrix3::from_row_slice(&v))
}

/// A 1-D array of finite numbers (any length).
pub fn floats(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let (v, shape) = array(obj, name)?;
    if shape.len() > 1 {
        return Err(invalid(
            name,
            format!("expected a 1-D array, got shape {}", shape_str(&shape)),
        ));
    }
    crate::error::finite_entries(name, &v)?;
    Ok(v)
}

/// A 1-D numpy array.
pub fn vec_to_py<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// A 3-vector as a `(3,)` numpy array.
pub fn vector3_to_py<'py>(py: Python<'py>, v: &Vector3<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v.as_slice())
}

/// A 3x3 matrix as a C-ordered `(3, 3)` numpy array.
pub fn matrix3_to_py<'py>(py: Python<'py>, m: &Matrix3<f64>) -> Bound<'py, PyArray2<f64>> {
    let a = Array2::from_shape_fn((3, 3), |(i, j)| m[(i, j)]);
    PyArray2::from_owned_array(py, a)
}

/// Rows of `N` numbers as a C-ordered `(n, N)` numpy array.
pub fn rows_to_py<'py, const N: usize>(
    py: Python<'py>,
    rows: &[SVector<f64, N>],
) -> Bound<'py, PyArray2<f64>> {
    let a = Array2::from_shape_fn((rows.len(), N), |(i, j)| rows[i][j]);
    PyArray2::from_owned_array(py, a)
}

/// A numpy array made read-only (so that views handed out cannot change
/// it): its `WRITEABLE` flag cleared through rust-numpy, not by calling
/// `setflags` from Python (a third of a short run's fixed cost).
pub fn read_only<'py, T: Element, D: Dimension>(
    arr: Bound<'py, PyArray<T, D>>,
) -> Bound<'py, PyArray<T, D>> {
    // SAFETY: `arr` was made by the caller and not yet handed out, so no
    // other reference to it, Rust or Python, exists; clearing the flag of a
    // valid array object is what `PyReadwriteArray::make_nonwriteable` does,
    // without rust-numpy's borrow bookkeeping (which costs more than the
    // `setflags` call it replaces).
    unsafe {
        (*_PyArray_GET_ITEM_DATA(arr.as_array_ptr())).flags &= !NPY_ARRAY_WRITEABLE;
    }
    arr
}

/// What `__getnewargs_ex__` returns: positional and keyword arguments of `__new__`.
pub type NewArgs<'py> = (Bound<'py, PyTuple>, Bound<'py, PyDict>);

/// `__getnewargs_ex__` for a constructor of keyword-only arguments.
pub fn new_args<'py, V: IntoPyObject<'py> + Copy>(
    py: Python<'py>,
    kwargs: &[(&str, V)],
) -> PyResult<NewArgs<'py>> {
    let d = PyDict::new(py);
    for (k, v) in kwargs {
        d.set_item(k, *v)?;
    }
    Ok((PyTuple::empty(py), d))
}

/// An integer from Python for a count, of any size: one beyond `i64` is
/// kept as its value rounded to a float (for the message), so that a
/// count's range check refuses it with a `ValueError`, as it refuses any
/// count out of range, not with the `OverflowError` of an `i64` argument.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Count {
    /// The integer, `None` beyond `i64`.
    value: Option<i64>,
    /// The integer as a float (infinite beyond `f64`).
    shown: f64,
}

impl<'a, 'py> FromPyObject<'a, 'py> for Count {
    type Error = PyErr;
    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        match obj.extract::<i64>() {
            Ok(v) => Ok(Self {
                value: Some(v),
                shown: v as f64,
            }),
            Err(e) if e.is_instance_of::<PyOverflowError>(obj.py()) => {
                let far = if obj.lt(0)? {
                    f64::NEG_INFINITY
                } else {
                    f64::INFINITY
                };
                Ok(Self {
                    value: None,
                    shown: obj.extract::<f64>().unwrap_or(far),
                })
            }
            Err(e) => Err(e),
        }
    }
}

/// An optional count from Python: `None`, or an integer `>= 1` (0,
/// negative values and values from 2^63 are errors naming `name`).
pub fn count(name: &str, value: Option<Count>) -> PyResult<Option<usize>> {
    value
        .map(|n| {
            let rule = if n.shown > 0.0 {
                "must be < 2^63 (a 64-bit count)"
            } else {
                "must be >= 1"
            };
            count_within(name, n, usize::MAX, rule)
        })
        .transpose()
}

/// A count from Python in `[1, max]`; outside it, an error naming `name`,
/// the value and `rule` (which states the range).
pub fn count_within(name: &str, value: Count, max: usize, rule: &'static str) -> PyResult<usize> {
    value
        .value
        .and_then(|v| usize::try_from(v).ok())
        .filter(|n| (1..=max).contains(n))
        .ok_or_else(|| {
            Error::InvalidParameter {
                field: name.into(),
                value: value.shown,
                rule,
            }
            .into()
        })
}

/// A number, or a 1-D array of finite numbers: the values (one for a number).
pub fn floats_or_scalar(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    if let Ok(x) = obj.extract::<f64>() {
        crate::error::finite(name, x)?;
        return Ok(vec![x]);
    }
    floats(obj, name)
}

/// An instance of the typed record `class` of `hydrobody.results` (a frozen
/// dataclass), built from its fields: the trials' results reach Python as
/// these, with attributes, rather than as bare dicts.
pub fn record<'py>(
    py: Python<'py>,
    class: &str,
    fields: &Bound<'py, PyDict>,
) -> PyResult<Bound<'py, PyAny>> {
    py.import("hydrobody.results")?
        .getattr(class)?
        .call((), Some(fields))
}

/// The serde record `T` read from the keywords `given` of `class`'s
/// constructor (the parameter records of the force models, the added mass's
/// derivatives): an unknown key, a missing one or a wrong type is a
/// `TypeError` naming `class` and the key.
pub fn record_from_dict<T: serde::de::DeserializeOwned>(
    class: &str,
    given: &Bound<'_, PyDict>,
) -> PyResult<T> {
    let mut de = pythonize::Depythonizer::from_object(given.as_any());
    serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if path == "." {
            PyTypeError::new_err(format!("{class}: {inner}"))
        } else {
            PyTypeError::new_err(format!("{class}: {path}: {inner}"))
        }
    })
}

/// [`record_from_dict`] over optional `**kwargs`.
pub fn record_from_keywords<T: serde::de::DeserializeOwned>(
    py: Python<'_>,
    class: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<T> {
    record_from_dict(class, &plain_keywords(py, class, kwargs)?)
}

/// Optional `**kwargs` of `class` as a new dict, each value made [`plain`].
pub fn plain_keywords<'py>(
    py: Python<'py>,
    class: &str,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let given = PyDict::new(py);
    for (k, v) in kwargs.into_iter().flat_map(|kw| kw.iter()) {
        given.set_item(&k, plain(class, &k, &v)?)?;
    }
    Ok(given)
}

/// A kernel record (any `serde` record of named fields) as a Python dict.
pub fn record_to_dict<'py, T: serde::Serialize>(
    py: Python<'py>,
    record: &T,
) -> PyResult<Bound<'py, PyDict>> {
    let obj = pythonize::pythonize(py, record).map_err(|e| PyTypeError::new_err(e.to_string()))?;
    Ok(obj.cast_into()?)
}

/// A keyword's value as serde reads it: numpy arrays as nested lists (serde
/// reads sequences, not buffers). No parameter is text, and a string would
/// pass for a sequence of characters: it is refused by name.
pub fn plain<'py>(
    class: &str,
    key: &Bound<'py, PyAny>,
    v: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyAny>> {
    if v.cast::<PyUntypedArray>().is_ok() {
        v.call_method0("tolist")
    } else if v.cast::<PyString>().is_ok() {
        Err(PyTypeError::new_err(format!(
            "{class}: {key}: expected an array or a number, got str {}",
            v.repr()?
        )))
    } else {
        Ok(v.clone())
    }
}
