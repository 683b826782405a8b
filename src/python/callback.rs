//! A Python callable the kernel calls during a run (a force, a command, a
//! current): the first exception it raises is kept, the call answers with
//! a fallback (NaN, which stops the run), and the caller raises the kept
//! exception once the run is over.

use std::sync::{Mutex, MutexGuard, PoisonError};

use pyo3::prelude::*;

/// A Python callable with the slot for the first exception it raised.
pub struct PyCallback {
    func: Py<PyAny>,
    error: Mutex<Option<PyErr>>,
}

impl PyCallback {
    /// Wraps `func`.
    pub fn new(func: &Bound<'_, PyAny>) -> Self {
        Self {
            func: func.clone().unbind(),
            error: Mutex::new(None),
        }
    }

    /// The callable.
    pub fn func(&self) -> &Py<PyAny> {
        &self.func
    }

    fn slot(&self) -> MutexGuard<'_, Option<PyErr>> {
        self.error.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// `f` of the callable with the interpreter attached, or `fallback`
    /// once an exception has been kept (this one's included). No lock is
    /// held while Python runs: the callable may do anything.
    pub fn call<T>(&self, fallback: T, f: impl FnOnce(&Bound<'_, PyAny>) -> PyResult<T>) -> T {
        if self.slot().is_some() {
            return fallback;
        }
        match Python::attach(|py| f(self.func.bind(py))) {
            Ok(v) => v,
            Err(e) => {
                self.slot().get_or_insert(e);
                fallback
            }
        }
    }

    /// Takes the exception kept by the last run, if any.
    pub fn take_error(&self) -> Option<PyErr> {
        self.slot().take()
    }
}
