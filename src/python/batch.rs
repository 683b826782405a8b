//! `simulate_batch`: many trajectories in parallel, from Python.

use std::time::Duration;

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{PyArray1, PyUntypedArrayMethods, ToPyArray};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{IntoPyDict, PyList, PyTuple};

use super::convert::array;
use super::errors::invalid;
use super::trajectory::options_from_keywords;
use super::vessel::PyVessel;
use crate::batch::{
    simulate_batch as run_batch, Batch, BatchResult, Control, Craft, Keep, PerTrajectory,
};
use crate::ode::Options;
use crate::vessel::Vessel;

/// The result of ``simulate_batch``.
///
/// Attributes:
///     t: the shared output times (s), shape (n_times,), with ``keep="full"``;
///         empty with ``keep="final"``.
///     state: ``keep="full"``: shape (n_traj, n_times, 6), rows past the end of a
///         failed trajectory NaN; ``keep="final"``: shape (n_traj, 6), the last
///         state each trajectory reached.
///     t_final: the time each trajectory reached (s), shape (n_traj,).
///     status: each trajectory's status, shape (n_traj,) (strings, as ``Trajectory.status``).
///     success: shape (n_traj,), bool.
///     message: list of each trajectory's message.
///     nfev, nsteps, naccepted, nrejected: work counters, shape (n_traj,).
#[pyclass(frozen, get_all, module = "hydrobody._hydrobody", name = "BatchResult")]
pub struct PyBatchResult {
    t: Py<PyArray1<f64>>,
    state: Py<PyAny>,
    t_final: Py<PyArray1<f64>>,
    status: Py<PyAny>,
    success: Py<PyArray1<bool>>,
    message: Py<PyList>,
    nfev: Py<PyArray1<u64>>,
    nsteps: Py<PyArray1<u64>>,
    naccepted: Py<PyArray1<u64>>,
    nrejected: Py<PyArray1<u64>>,
}

#[pymethods]
impl PyBatchResult {
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let py = slf.py();
        let b = slf.get();
        let parts = (
            b.t.clone_ref(py),
            b.state.clone_ref(py),
            b.t_final.clone_ref(py),
            b.status.clone_ref(py),
            b.success.clone_ref(py),
            b.message.clone_ref(py),
            b.nfev.clone_ref(py),
            b.nsteps.clone_ref(py),
            b.naccepted.clone_ref(py),
            b.nrejected.clone_ref(py),
        );
        let ctor = py
            .import("hydrobody._hydrobody")?
            .getattr("_batch_result_from_parts")?;
        Ok((ctor, parts.into_pyobject(py)?))
    }

    fn __eq__(&self, py: Python<'_>, other: PyRef<'_, Self>) -> PyResult<bool> {
        let np = py.import("numpy")?;
        // NaN rows (past a failure) compare equal to NaN rows.
        let same = |a: &Py<PyAny>, b: &Py<PyAny>| -> PyResult<bool> {
            np.call_method1("array_equal", (a, b, true))?.extract()
        };
        let same_exact = |a: &Py<PyAny>, b: &Py<PyAny>| -> PyResult<bool> {
            np.call_method1("array_equal", (a, b))?.extract()
        };
        Ok(same(
            &self.t.clone_ref(py).into_any(),
            &other.t.clone_ref(py).into_any(),
        )? && same(&self.state, &other.state)?
            && same(
                &self.t_final.clone_ref(py).into_any(),
                &other.t_final.clone_ref(py).into_any(),
            )?
            && same_exact(&self.status, &other.status)?
            && self.message.bind(py).eq(other.message.bind(py))?
            && same_exact(
                &self.nfev.clone_ref(py).into_any(),
                &other.nfev.clone_ref(py).into_any(),
            )?
            && same_exact(
                &self.nsteps.clone_ref(py).into_any(),
                &other.nsteps.clone_ref(py).into_any(),
            )?)
    }

    fn __len__(&self, py: Python<'_>) -> usize {
        self.t_final.bind(py).len()
    }
    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let n = self.__len__(py);
        let ok: usize = self.success.bind(py).call_method0("sum")?.extract()?;
        Ok(format!("<BatchResult n={n} succeeded={ok}>"))
    }
}

/// Rebuilds a BatchResult from the parts `__reduce__` gave (pickling only):
/// `t, state, t_final, status, success, message, nfev, nsteps, naccepted,
/// nrejected`, each checked for what the result will rely on (n
/// trajectories of 6, or of len(t) x 6, float64 states, and n of every
/// per-trajectory field).
#[pyfunction]
#[pyo3(signature = (*parts))]
pub fn _batch_result_from_parts(parts: &Bound<'_, PyTuple>) -> PyResult<PyBatchResult> {
    const NAMES: [&str; 10] = [
        "t",
        "state",
        "t_final",
        "status",
        "success",
        "message",
        "nfev",
        "nsteps",
        "naccepted",
        "nrejected",
    ];
    if parts.len() != NAMES.len() {
        return Err(invalid(
            "parts",
            format!(
                "{} parts: a pickled BatchResult has {}",
                parts.len(),
                NAMES.len()
            ),
        ));
    }
    let part = |i: usize| parts.get_item(i);
    let wrong =
        |i: usize, what: &str| invalid(NAMES[i], format!("not {what}: not a pickled BatchResult"));
    let floats = |i: usize| -> PyResult<Py<PyArray1<f64>>> {
        Ok(part(i)?
            .cast_into::<PyArray1<f64>>()
            .map_err(|_| wrong(i, "a float64 array"))?
            .unbind())
    };
    let counts = |i: usize| -> PyResult<Py<PyArray1<u64>>> {
        Ok(part(i)?
            .cast_into::<PyArray1<u64>>()
            .map_err(|_| wrong(i, "a uint64 array"))?
            .unbind())
    };
    let state = part(1)?;
    let shape = state
        .cast::<numpy::PyArrayDyn<f64>>()
        .map_err(|_| wrong(1, "a float64 array"))?
        .shape()
        .to_vec();
    let result = PyBatchResult {
        t: floats(0)?,
        state: state.unbind(),
        t_final: floats(2)?,
        status: part(3)?.unbind(),
        success: part(4)?
            .cast_into::<PyArray1<bool>>()
            .map_err(|_| wrong(4, "a bool array"))?
            .unbind(),
        message: part(5)?
            .cast_into::<PyList>()
            .map_err(|_| wrong(5, "a list"))?
            .unbind(),
        nfev: counts(6)?,
        nsteps: counts(7)?,
        naccepted: counts(8)?,
        nrejected: counts(9)?,
    };
    let py = parts.py();
    let n_times = result.t.bind(py).len();
    let n = match shape[..] {
        [n, 6] => n,
        [n, m, 6] if m == n_times => n,
        _ => {
            return Err(invalid(
                "state",
                format!("shape {shape:?} is not (n, 6) or (n, len(t) = {n_times}, 6)"),
            ))
        }
    };
    for (i, name) in NAMES.iter().enumerate().skip(2) {
        let len = part(i)?.len()?;
        if len != n {
            return Err(invalid(name, format!("{len} entries for {n} trajectories")));
        }
    }
    Ok(result)
}

impl PyBatchResult {
    fn new(py: Python<'_>, r: BatchResult, keep: Keep) -> PyResult<Self> {
        let n = r.status.len();
        let flat: Vec<f64> = r.states.iter().flat_map(|s| s.iter().copied()).collect();
        let state = match keep {
            Keep::Full => {
                let n_times = r.t.len();
                Array3::from_shape_vec((n, n_times, 6), flat)
                    .map_err(|e| PyRuntimeError::new_err(e.to_string()))?
                    .to_pyarray(py)
                    .into_any()
            }
            Keep::Final => Array2::from_shape_vec((n, 6), flat)
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))?
                .to_pyarray(py)
                .into_any(),
        };
        let counts = |f: fn(&crate::ode::Counts) -> usize| {
            PyArray1::from_vec(py, r.counts.iter().map(|c| f(c) as u64).collect()).unbind()
        };
        // The status names as a numpy string array, built from the few
        // distinct names and one index a trajectory.
        let mut distinct: Vec<&str> = Vec::new();
        let codes: Vec<u64> = r
            .status
            .iter()
            .map(|s| {
                let name = s.name();
                let at = distinct.iter().position(|&d| d == name).unwrap_or_else(|| {
                    distinct.push(name);
                    distinct.len() - 1
                });
                at as u64
            })
            .collect();
        let status = py
            .import("numpy")?
            .call_method1("asarray", (distinct,))?
            .call_method1("take", (PyArray1::from_vec(py, codes),))?;
        let messages = interned(py, r.message.iter().map(String::as_str));
        Ok(Self {
            t: PyArray1::from_vec(py, r.t).unbind(),
            state: state.unbind(),
            t_final: PyArray1::from_vec(py, r.t_final).unbind(),
            status: status.unbind(),
            success: PyArray1::from_owned_array(
                py,
                Array1::from_iter(r.status.iter().map(|s| s.is_success())),
            )
            .unbind(),
            message: PyList::new(py, messages)?.unbind(),
            nfev: counts(|c| c.rhs_evaluations),
            nsteps: counts(|c| c.steps),
            naccepted: counts(|c| c.accepted),
            nrejected: counts(|c| c.rejected),
        })
    }
}

/// The strings as Python strings, one object for each distinct value: a
/// batch's messages are mostly the same few.
fn interned<'py, 'a>(
    py: Python<'py>,
    values: impl Iterator<Item = &'a str>,
) -> Vec<Bound<'py, pyo3::types::PyString>> {
    let mut seen = std::collections::HashMap::new();
    values
        .map(|v| {
            seen.entry(v)
                .or_insert_with(|| pyo3::types::PyString::new(py, v))
                .clone()
        })
        .collect()
}

/// Initial states of shape (n, N).
pub fn parse_states<const N: usize>(
    obj: &Bound<'_, PyAny>,
) -> PyResult<Vec<nalgebra::SVector<f64, N>>> {
    let (v, shape) = array(obj, "states0")?;
    if shape.len() != 2 || shape[1] != N {
        return Err(invalid(
            "states0",
            format!("expected shape (n, {N}), got {shape:?}"),
        ));
    }
    Ok(v.chunks_exact(N)
        .map(nalgebra::SVector::<f64, N>::from_column_slice)
        .collect())
}

/// One instance of the class `T` (named `class`) or a sequence of them:
/// `name`'s entries.
pub fn one_or_many<'py, T: pyo3::PyClass>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    class: &str,
) -> PyResult<Vec<Bound<'py, T>>> {
    if let Ok(one) = obj.cast::<T>() {
        return Ok(vec![one.clone()]);
    }
    obj.try_iter()
        .map_err(|_| {
            PyTypeError::new_err(format!(
                "{name}: expected a {class} or a sequence of {class}s"
            ))
        })?
        .enumerate()
        .map(|(i, v)| {
            v?.cast_into::<T>().map_err(|e| {
                PyTypeError::new_err(format!(
                    "{name}[{i}]: expected a {class}, got {}",
                    e.into_inner().get_type()
                ))
            })
        })
        .collect()
}

/// The batch of Python's `simulate_batch` and `simulate_ship_batch`: the
/// craft one for all (`shared`: one object was given) or one per run, the
/// span and the options shared.
pub fn batch_of<'a, C: Craft>(
    shared: bool,
    models: &'a [&'a C],
    states0: &'a [C::State],
    t_span: &'a (f64, f64),
    options: &'a Options,
    keep: Keep,
) -> Batch<'a, C> {
    Batch {
        craft: if shared {
            PerTrajectory::Shared(models[0])
        } else {
            PerTrajectory::EachRef(models)
        },
        states0,
        t_span: PerTrajectory::Shared(t_span),
        options: PerTrajectory::Shared(options),
        keep,
    }
}

/// `keep="final"` or `"full"`.
pub fn keep_from(keep: &str) -> PyResult<Keep> {
    match keep {
        "final" => Ok(Keep::Final),
        "full" => Ok(Keep::Full),
        other => Err(invalid(
            "keep",
            format!("{other:?}: expected \"final\" or \"full\""),
        )),
    }
}

/// Runs many independent trajectories in parallel.
///
/// Args:
///     vessels: one Vessel for all, or a sequence of Vessels, one per trajectory.
///     states0: initial states, shape (n_traj, 6).
///     t_span: the shared span (t0, t_end) (s).
///     keep: ``"final"`` (default): the final states, shape (n_traj, 6);
///         ``"full"``: whole trajectories, shape (n_traj, n_times, 6), on a
///         shared grid (give ``t_eval``, or use ``method="rk4"``); at most
///         50 million states in all.
///     threads: worker threads (default: all cores; at most 256).
///     progress: show a tqdm progress bar if tqdm is installed (updated as
///         trajectories finish, at most 20 times a second).
///     method, t_eval, dt, rtol, atol, max_step, first_step, max_steps: as
///         in ``simulate``, shared by every trajectory.
///
/// Every trajectory is computed exactly as ``simulate`` computes it: the
/// result is the same, bit for bit, whatever the number of threads. A
/// trajectory that fails gets its own status; the others are untouched. All
/// input is checked before any work starts. The interpreter is released
/// while the batch runs; with Python force functions it still works, their
/// calls serialised on the interpreter, and an exception one raises is raised
/// here. Ctrl-C stops the batch promptly with ``KeyboardInterrupt``.
///
/// Speed: with one span and one set of options for all (``method="rk4"``:
/// final states, or ``keep="full"`` on the RK4 grid or a shared ``t_eval``;
/// ``method="rk45"``: final states or a shared ``t_eval``, each trajectory
/// taking its own steps), vessels with built-in forces only (damping,
/// constant forces), or those and one MMG model, run in SIMD lanes as wide
/// as the processor's registers
/// (8, 4 or 2 trajectories, chosen at run time), with the same results bit
/// for bit. The vessels are read where they are, not copied.
#[pyfunction]
#[pyo3(signature = (vessels, states0, t_span, *, keep = "final", threads = None, progress = false,
                    **options))]
#[allow(clippy::too_many_arguments)]
pub fn simulate_batch(
    py: Python<'_>,
    vessels: &Bound<'_, PyAny>,
    states0: &Bound<'_, PyAny>,
    t_span: &Bound<'_, PyAny>,
    keep: &str,
    threads: Option<super::convert::Count>,
    progress: bool,
    options: Option<&Bound<'_, pyo3::types::PyDict>>,
) -> PyResult<PyBatchResult> {
    let states = parse_states::<6>(states0)?;
    // A batch of vessels has no events and keeps no dense output.
    let (options, span) = options_from_keywords(
        "simulate_batch",
        t_span,
        options,
        &["dense_output", "event_samples"],
    )?;
    let keep = keep_from(keep)?;
    let threads = super::convert::count("threads", threads)?;
    // The vessels: one shared, or one per trajectory.
    let py_vessels: Vec<Bound<'_, PyVessel>> = one_or_many(vessels, "vessels", "Vessel")?;
    let shared = vessels.cast::<PyVessel>().is_ok();
    // Borrowed, not copied: the Python objects outlive the batch.
    let models: Vec<&Vessel> = py_vessels.iter().map(|v| &v.get().vessel).collect();
    for v in &py_vessels {
        v.get().clear_errors();
    }
    let batch = batch_of(shared, &models, &states, &span, &options, keep);
    batch.validate()?;
    let bar = if progress {
        match py.import("tqdm.auto") {
            Ok(m) => Some(
                m.getattr("tqdm")?
                    .call((), Some(&[("total", states.len())].into_py_dict(py)?))?,
            ),
            Err(_) => None,
        }
    } else {
        None
    };
    let control = Control {
        threads,
        ..Control::default()
    };
    let done = (std::sync::Mutex::new(false), std::sync::Condvar::new());
    let result = std::thread::scope(|s| -> PyResult<BatchResult> {
        let handle = s.spawn(|| {
            let r = run_batch(&batch, &control);
            if let Ok(mut d) = done.0.lock() {
                *d = true;
            }
            done.1.notify_all();
            r
        });
        let mut shown = 0usize;
        loop {
            // Sleep until the batch ends, waking every 50 ms (at most) for the
            // progress bar and for Ctrl-C.
            let finished = py.detach(|| match done.0.lock() {
                Ok(guard) => done
                    .1
                    .wait_timeout_while(guard, Duration::from_millis(50), |d| !*d)
                    .map_or(true, |(d, _)| *d),
                Err(_) => true,
            });
            if let Some(bar) = &bar {
                let done = control.finished.load(std::sync::atomic::Ordering::Relaxed);
                if done > shown {
                    bar.call_method1("update", (done - shown,))?;
                    shown = done;
                }
            }
            if let Err(e) = py.check_signals() {
                control
                    .cancel
                    .store(true, std::sync::atomic::Ordering::Relaxed);
                let _ = handle.join();
                return Err(e);
            }
            if finished {
                break;
            }
        }
        handle
            .join()
            .map_err(|_| PyRuntimeError::new_err("the batch thread panicked"))?
            .map_err(PyErr::from)
    });
    if let Some(bar) = &bar {
        bar.call_method0("close")?;
    }
    let result = result?;
    for v in &py_vessels {
        if let Some(e) = v.get().take_error() {
            return Err(e);
        }
    }
    PyBatchResult::new(py, result, keep)
}
