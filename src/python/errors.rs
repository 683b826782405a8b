//! Kernel errors as Python exceptions, keeping their structure: the classes
//! of `hydrobody.errors` (`InvalidInputError`, a `ValueError` naming its
//! `field`; `ScenarioError` with the key `path` and its `cause`).

use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyType;

use crate::error::Error;

/// The class `name` of `hydrobody.errors`.
fn class<'py>(py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyType>> {
    Ok(py.import("hydrobody.errors")?.getattr(name)?.cast_into()?)
}

/// The exception instance for `e` (an error while making it is raised instead).
fn instance<'py>(py: Python<'py>, e: &Error) -> PyResult<Bound<'py, PyAny>> {
    let message = e.to_string();
    match e {
        Error::Scenario { path, source, .. } => {
            let cause = match source {
                Some(inner) => Some(instance(py, inner)?),
                None => None,
            };
            class(py, "ScenarioError")?.call1((message, path.as_str(), cause))
        }
        Error::InvalidParameter { field, value, rule } => {
            class(py, "InvalidInputError")?.call1((message, field.as_str(), *value, *rule))
        }
        Error::NotPositiveDefinite {
            matrix,
            rule,
            min_eigenvalue,
        } => class(py, "InvalidInputError")?.call1((message, *matrix, *min_eigenvalue, *rule)),
        other => {
            let field = other.field().map(str::to_string);
            class(py, "InvalidInputError")?.call1((message, field))
        }
    }
}

impl From<Error> for PyErr {
    /// An [`Error`] as the `hydrobody.errors` exception of its kind (a
    /// `ValueError` subclass): the input had the right type but broke a rule.
    fn from(e: Error) -> Self {
        Python::attach(|py| match instance(py, &e) {
            Ok(exc) => PyErr::from_value(exc),
            Err(_) => PyValueError::new_err(e.to_string()),
        })
    }
}

/// An [`InvalidInputError`](Error::InvalidArgument) naming `field`.
pub fn invalid(field: &str, reason: impl Into<String>) -> PyErr {
    Error::InvalidArgument {
        field: field.into(),
        reason: reason.into(),
    }
    .into()
}
