//! Python classes for the built-in force models, and Python callables as
//! force models.
//!
//! Every class is made by one macro from the kernel's list of models
//! ([`for_each_model`](crate::forces::for_each_model)): its keywords are the
//! fields of the model's parameter record, read and validated by the kernel
//! (serde through `pythonize`); its attributes, `repr`, pickling and equality
//! come from the same record. Nothing here names a parameter.

use std::sync::Arc;

use nalgebra::Vector3;
use numpy::PyArray1;
use pyo3::exceptions::{PyAttributeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString, PyTuple};

use super::convert::{plain, plain_keywords, record_from_dict, vector, vector3_to_py, NewArgs};
use crate::body::state::State;
use crate::forces::{Described, Force, ForceModel};

/// The model `M` from the arguments of its Python constructor: keywords
/// named as the fields of its parameter record (a model with a single
/// parameter takes it positionally too). Wrong keywords or types are a
/// `TypeError` naming the class and the key; values that break a rule, the
/// kernel's error.
fn from_arguments<M: Described>(
    class: &str,
    args: &Bound<'_, PyTuple>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<M> {
    let py = args.py();
    let fields = crate::record::fields::<M::Parameters>();
    let given = plain_keywords(py, class, kwargs)?;
    match (args.len(), fields) {
        (0, _) => {}
        (1, [only]) => {
            if given.contains(*only)? {
                return Err(PyTypeError::new_err(format!(
                    "{class}: {only} given twice, by position and by keyword"
                )));
            }
            let key = PyString::new(py, only);
            given.set_item(&key, plain(class, &key, &args.get_item(0)?)?)?;
        }
        (n, _) => {
            return Err(PyTypeError::new_err(format!(
                "{class}: takes keyword arguments only ({}), got {n} positional",
                fields.join(", ")
            )))
        }
    }
    let params: M::Parameters = record_from_dict(class, &given)?;
    Ok(M::try_from(params)?)
}

/// A model's parameter record as a Python dict.
fn parameters<'py, M: Described>(py: Python<'py>, m: &M) -> PyResult<Bound<'py, PyDict>> {
    super::convert::record_to_dict(py, &m.parameters())
}

/// `Class(key=value, ...)` from the parameter record.
fn repr<M: Described>(py: Python<'_>, class: &str, m: &M) -> PyResult<String> {
    let parts: Vec<String> = parameters(py, m)?
        .iter()
        .map(|(k, v)| Ok(format!("{k}={}", v.repr()?)))
        .collect::<PyResult<_>>()?;
    Ok(format!("{class}({})", parts.join(", ")))
}

/// The generalized force (X, Y, N) of a model at (t, state), as a (3,) array.
fn force_at<'py>(
    py: Python<'py>,
    model: &dyn ForceModel,
    t: f64,
    state: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let s: State = vector(state, "state")?;
    Ok(vector3_to_py(py, &model.force(t, &s)))
}

/// The Python classes, one per built-in model, named as the kernel types.
pub mod classes {
    use super::*;

    macro_rules! py_force_classes {
        ($($name:ident),* $(,)?) => {$(
            #[pyclass(frozen, eq, module = "hydrobody._hydrobody")]
            #[derive(PartialEq)]
            pub struct $name(pub crate::forces::$name);

            #[pymethods]
            impl $name {
                #[new]
                #[pyo3(signature = (*args, **kwargs))]
                fn new(args: &Bound<'_, PyTuple>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
                    from_arguments(stringify!($name), args, kwargs).map(Self)
                }

                #[classattr]
                fn __doc__() -> &'static str {
                    <crate::forces::$name as Described>::DOC
                }

                /// The parameters the model was built from, as a dict of its keywords.
                #[getter]
                fn parameters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
                    parameters(py, &self.0)
                }

                /// A parameter, by its keyword.
                fn __getattr__<'py>(&self, py: Python<'py>, name: &Bound<'py, PyString>) -> PyResult<Bound<'py, PyAny>> {
                    match parameters(py, &self.0)?.get_item(name)? {
                        Some(v) => Ok(v),
                        None => Err(PyAttributeError::new_err(format!(
                            "{} has no attribute {}", stringify!($name), name.repr()?
                        ))),
                    }
                }

                fn __dir__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyList>> {
                    let py = slf.py();
                    let names = PyList::new(py, crate::record::fields::<
                        <crate::forces::$name as Described>::Parameters>())?;
                    for n in slf.get_type().dir()? {
                        names.append(n)?;
                    }
                    Ok(names)
                }

                /// The generalized force (X, Y, N) in body axes (N, N, N m) at
                /// (t, state), shape (3,).
                fn force<'py>(&self, py: Python<'py>, t: f64, state: &Bound<'py, PyAny>)
                    -> PyResult<Bound<'py, PyArray1<f64>>> {
                    force_at(py, &self.0, t, state)
                }

                /// The potential V (J) at a state of a conservative model, None otherwise.
                fn potential(&self, state: &Bound<'_, PyAny>) -> PyResult<Option<f64>> {
                    let s: State = vector(state, "state")?;
                    Ok(self.0.potential(&s))
                }

                fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
                    repr(py, stringify!($name), &self.0)
                }

                fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
                    Ok((PyTuple::empty(py), parameters(py, &self.0)?))
                }
            }
        )*

            /// Adds every class to the module.
            pub fn add_all(m: &Bound<'_, PyModule>) -> PyResult<()> {
                $(m.add_class::<$name>()?;)*
                Ok(())
            }

            /// A built-in model given from Python, if `obj` is one.
            pub fn built_in(obj: &Bound<'_, PyAny>) -> Option<Force> {
                $(if let Ok(f) = obj.cast::<$name>() {
                    return Some(f.get().0.clone().into());
                })*
                None
            }

            /// The Python object of a built-in model (`None` for a user model).
            pub fn to_py<'py>(py: Python<'py>, f: &Force) -> PyResult<Option<Bound<'py, PyAny>>> {
                Ok(match f {
                    $(Force::$name(m) => Some(Bound::new(py, $name(m.clone()))?.into_any()),)*
                    _ => None,
                })
            }

            /// The class names, for messages.
            pub const NAMES: &[&str] = &[$(stringify!($name)),*];
        };
    }
    crate::forces::for_each_model!(py_force_classes);
}

///
/// The callable runs with the interpreter attached. An exception it raises,
/// or a result that is not three numbers, is kept and the force returns NaN,
/// which stops the integration; the caller then raises the kept exception.
pub struct PyForceFn {
    callback: super::callback::PyCallback,
    name: String,
    /// The callable's `sees_water` attribute: in a current it is given the
    /// state through the water.
    in_water: bool,
}

impl std::fmt::Debug for PyForceFn {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "PyForceFn({})", self.name)
    }
}

impl PyForceFn {
    pub fn new(func: &Bound<'_, PyAny>) -> Self {
        let name = func
            .repr()
            .map_or_else(|_| "<force function>".into(), |r| r.to_string());
        let in_water = func
            .getattr_opt("sees_water")
            .ok()
            .flatten()
            .is_some_and(|a| a.is_truthy().unwrap_or(false));
        Self {
            callback: super::callback::PyCallback::new(func),
            name,
            in_water,
        }
    }

    /// Takes the error kept by the last run, if any.
    pub fn take_error(&self) -> Option<PyErr> {
        self.callback.take_error()
    }

    fn call(&self, func: &Bound<'_, PyAny>, t: f64, state: &State) -> PyResult<Vector3<f64>> {
        let arr = PyArray1::from_slice(func.py(), state.as_slice());
        let out = func.call1((t, arr))?;
        let bad = || {
            PyTypeError::new_err(format!(
                "force function {} must return three numbers (X, Y, N), got {}",
                self.name,
                out.repr().map_or_else(|_| "?".into(), |r| r.to_string())
            ))
        };
        let v: Vec<f64> = out.extract().map_err(|_| bad())?;
        if v.len() != 3 {
            return Err(bad());
        }
        Ok(Vector3::new(v[0], v[1], v[2]))
    }
}

impl ForceModel for PyForceFn {
    fn sees_water(&self) -> bool {
        self.in_water
    }
    fn force(&self, t: f64, state: &State) -> Vector3<f64> {
        self.callback
            .call(Vector3::repeat(f64::NAN), |f| self.call(f, t, state))
    }
}

/// A force given from Python: a built-in model, or a callable.
#[allow(clippy::large_enum_variant)] // one per force given, while a vessel is built
pub enum PyForce {
    BuiltIn(Force),
    Callable(Arc<PyForceFn>),
}

/// Converts one entry of a vessel's `forces`.
pub fn force_from_py(obj: &Bound<'_, PyAny>, index: usize) -> PyResult<PyForce> {
    if let Some(f) = classes::built_in(obj) {
        return Ok(PyForce::BuiltIn(f));
    }
    if obj.is_callable() {
        return Ok(PyForce::Callable(Arc::new(PyForceFn::new(obj))));
    }
    Err(PyTypeError::new_err(format!(
        "forces[{index}]: expected a force model ({}) or a callable f(t, state) -> (X, Y, N), \
         got {}",
        classes::NAMES.join(", "),
        obj.get_type()
            .name()
            .map_or_else(|_| "?".into(), |n| n.to_string())
    )))
}

#[pymethods]
impl classes::LinearDamping {
    /// D = diag(d11, d22, d33) (kg/s, kg/s, kg m^2/s).
    #[staticmethod]
    fn diagonal(d11: f64, d22: f64, d33: f64) -> PyResult<Self> {
        Ok(Self(crate::forces::LinearDamping::diagonal(d11, d22, d33)?))
    }
}

#[pymethods]
impl classes::Mmg {
    /// The propeller speed n (1/s) that holds the surge speed ``u`` (m/s)
    /// steady in straight motion with the rudder amidships (X_H + X_P = 0).
    fn approach_propeller_speed(&self, u: f64) -> PyResult<f64> {
        Ok(self.0.approach_propeller_speed(u)?)
    }
    /// The same model with the rudder at ``delta`` (rad, positive to
    /// starboard) and the propeller at ``n`` (1/s).
    fn with_controls(&self, delta: f64, n: f64) -> PyResult<Self> {
        Ok(Self(self.0.with_controls(delta, n)?))
    }
}
