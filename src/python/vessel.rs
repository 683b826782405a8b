//! The Python `Vessel`: a rigid body, its added mass and its forces.

use std::sync::Arc;

use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use super::body::{PyAddedMass, PyRigidBody};
use super::convert::{matrix3_to_py, vec_to_py, vector, NewArgs};
use super::forces::{force_from_py, PyForce, PyForceFn};
use crate::body::added_mass::AddedMass;
use crate::body::state::State;
use crate::vessel::AddedMassTerms;
use crate::vessel::Vessel;

/// A rigid body with added mass and force models: the system hydrobody
/// integrates.
///
/// Args:
///     body: the RigidBody.
///     added_mass: the AddedMass (default: none).
///     forces: built-in force models and/or callables ``f(t, state) -> (X, Y, N)``
///         in body axes (N, N, N m), summed. A callable's exception stops a
///         simulation and is raised to the caller.
///     added_mass_terms: which added-mass inertial terms C_A(nu) nu the
///         equations carry: ``"full"`` (default: all of them, the Munk moment
///         among them; potential-flow coefficients, ROVs, AUVs), ``"mmg"``
///         (the surge and sway terms, no Munk moment: the MMG standard method,
///         whose fitted N'_v holds it), ``"none"`` (no C_A; the rigid
///         body's C_RB kept) or ``"taylor"`` (no C(nu) nu at all, the rigid
///         body's included, ``M nudot = tau``: Abkowitz / Taylor-series
///         models, whose expansions carry them all). Coefficients are valid
///         only in the convention they were fitted in; a non-symmetric
///         ``AddedMass.fitted`` needs ``"none"`` or ``"taylor"``.
///     current: a uniform current: its velocity ``(V_x, V_y)`` (m/s,
///         inertial axes, the way the water flows; at most 20 m/s), or a
///         callable ``t -> (V_x, V_y, Vdot_x, Vdot_y)`` (with its rate).
///         The hydrodynamic forces (damping, rudders, the MMG model, and
///         callables with a true ``sees_water`` attribute) then see the
///         velocity through the water, and so do the added-mass terms.
///
/// The state is (x, y, phi, u, v, r): position of the reference point A (m),
/// heading (rad, counter-clockwise), surge, sway (m/s) and yaw rate (rad/s).
#[pyclass(frozen, module = "hydrobody._hydrobody", name = "Vessel")]
pub struct PyVessel {
    pub vessel: Vessel,
    body: Py<PyRigidBody>,
    added_mass: Py<PyAddedMass>,
    forces: Py<PyTuple>,
    callables: Vec<Arc<PyForceFn>>,
    /// A current given as a Python callable, if any.
    current_fn: Option<Arc<PyCurrentFn>>,
}

/// A Python current `t -> (V_x, V_y, Vdot_x, Vdot_y)`; the first exception
/// it raises is kept and the run stopped (the current turns NaN).
pub struct PyCurrentFn(super::callback::PyCallback);

impl PyCurrentFn {
    fn call(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        self.0.call(([f64::NAN; 2], [f64::NAN; 2]), |func| {
            let out = func.call1((t,))?;
            let (vx, vy, ax, ay) = out.extract::<(f64, f64, f64, f64)>().map_err(|_| {
                pyo3::exceptions::PyTypeError::new_err(format!(
                    "a current function must return (V_x, V_y, Vdot_x, Vdot_y), got {}",
                    out.repr().map_or_else(|_| "?".into(), |r| r.to_string())
                ))
            })?;
            Ok(([vx, vy], [ax, ay]))
        })
    }
}

impl PyVessel {
    /// Whether any force is a Python callable (the integration then needs the interpreter).
    pub fn has_callables(&self) -> bool {
        !self.callables.is_empty() || self.current_fn.is_some()
    }

    /// Clears the errors kept by the callables (before a run).
    pub fn clear_errors(&self) {
        for c in &self.callables {
            let _ = c.take_error();
        }
        if let Some(c) = &self.current_fn {
            let _ = c.0.take_error();
        }
    }

    /// The first error a callable raised since the last check, if any.
    pub fn take_error(&self) -> Option<PyErr> {
        self.callables
            .iter()
            .find_map(|c| c.take_error())
            .or_else(|| self.current_fn.as_ref().and_then(|c| c.0.take_error()))
    }

    /// `f` of the state `state` (checked), or the error a callable raised in it.
    fn at<T>(&self, state: &Bound<'_, PyAny>, f: impl FnOnce(&State) -> T) -> PyResult<T> {
        let s: State = vector(state, "state")?;
        let value = f(&s);
        self.checked(value)
    }

    fn checked<T>(&self, value: T) -> PyResult<T> {
        match self.take_error() {
            Some(e) => Err(e),
            None => Ok(value),
        }
    }

    pub fn build(
        py: Python<'_>,
        body: Bound<'_, PyRigidBody>,
        added_mass: Option<Bound<'_, PyAddedMass>>,
        forces: &Bound<'_, PyAny>,
        added_mass_terms: AddedMassTerms,
        current: Option<crate::environment::current::Current>,
    ) -> PyResult<Self> {
        let added_mass = match added_mass {
            Some(a) => a,
            None => Bound::new(py, PyAddedMass(AddedMass::zero()))?,
        };
        let items = forces.try_iter().map_err(|_| {
            pyo3::exceptions::PyTypeError::new_err(format!(
                "forces: expected a sequence of force models and callables, got {}",
                forces
                    .get_type()
                    .name()
                    .map_or_else(|_| "?".into(), |n| n.to_string())
            ))
        })?;
        let forces = PyTuple::new(py, items.collect::<PyResult<Vec<_>>>()?)?;
        let mut vessel = Vessel::with_terms(body.get().0, added_mass.get().0, added_mass_terms)?;
        let mut callables = Vec::new();
        for (i, f) in forces.iter().enumerate() {
            match force_from_py(&f, i)? {
                PyForce::BuiltIn(f) => vessel = vessel.with_force(f),
                PyForce::Callable(c) => {
                    callables.push(Arc::clone(&c));
                    vessel = vessel.with_force(crate::forces::Force::Custom(c));
                }
            }
        }
        if let Some(c) = current {
            vessel = vessel.with_current(c);
        }
        Ok(Self {
            vessel,
            body: body.unbind(),
            added_mass: added_mass.unbind(),
            forces: forces.unbind(),
            callables,
            current_fn: None,
        })
    }
}

/// The vessel's functions of `(t, state)` that give a vector, as numpy arrays.
macro_rules! vector_queries {
    ($($name:ident: $doc:literal),* $(,)?) => {
        #[pymethods]
        impl PyVessel {$(
            #[doc = $doc]
            fn $name<'py>(
                &self,
                py: Python<'py>,
                t: f64,
                state: &Bound<'py, PyAny>,
            ) -> PyResult<Bound<'py, PyArray1<f64>>> {
                let v = self.at(state, |s| self.vessel.$name(t, s))?;
                Ok(vec_to_py(py, v.as_slice()))
            }
        )*}
    };
}
vector_queries! {
    derivative: "The time derivative of the state, body form: \
                 (B(phi) nu, M^-1 (tau - C(nu) nu)), shape (6,).",
    inertial_acceleration: "The inertial accelerations (xddot, yddot, phiddot) from \
                            Lagrange's equations in inertial coordinates, \
                            M_q qddot + G = B tau, shape (3,).",
    generalized_force: "The sum of the generalized forces tau = (X, Y, N) in body axes, \
                        shape (3,).",
}

#[pymethods]
impl PyVessel {
    #[new]
    #[pyo3(signature = (*, body, added_mass = None, forces = None, added_mass_terms = "full",
                        current = None))]
    fn new(
        py: Python<'_>,
        body: Bound<'_, PyRigidBody>,
        added_mass: Option<Bound<'_, PyAddedMass>>,
        forces: Option<Bound<'_, PyAny>>,
        added_mass_terms: &str,
        current: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let forces = forces.unwrap_or_else(|| PyTuple::empty(py).into_any());
        let terms = AddedMassTerms::from_name(added_mass_terms)?;
        let mut current_fn = None;
        let current = match current {
            None => None,
            Some(c) if c.is_callable() => {
                let f = Arc::new(PyCurrentFn(super::callback::PyCallback::new(c)));
                current_fn = Some(Arc::clone(&f));
                Some(crate::environment::current::Current::Function(Arc::new(
                    move |t| f.call(t),
                )))
            }
            Some(c) => {
                let v: nalgebra::SVector<f64, 2> = vector(c, "current")?;
                Some(crate::environment::current::Current::velocity(v[0], v[1])?)
            }
        };
        let mut v = Self::build(py, body, added_mass, &forces, terms, current)?;
        v.current_fn = current_fn;
        Ok(v)
    }

    /// The current as given: its velocity (V_cx, V_cy) (m/s, inertial axes,
    /// the way the water flows), its callable, or None.
    #[getter]
    fn current(&self, py: Python<'_>) -> Option<Py<PyAny>> {
        if let Some(f) = &self.current_fn {
            return Some(f.0.func().clone_ref(py));
        }
        match self.vessel.current() {
            Some(crate::environment::current::Current::Constant([x, y])) => (*x, *y)
                .into_pyobject(py)
                .ok()
                .map(|t| t.into_any().unbind()),
            _ => None,
        }
    }

    /// The velocity through the water nu_r = nu - nu_c (u_r, v_r, r) at
    /// time ``t`` (s), shape (3,): nu itself with no current.
    fn water_velocity<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let v = self.vessel.water_velocity(t, &vector(state, "state")?);
        Ok(vec_to_py(py, v.as_slice()))
    }

    /// The rigid body.
    #[getter]
    fn body(&self, py: Python<'_>) -> Py<PyRigidBody> {
        self.body.clone_ref(py)
    }
    /// The added mass.
    #[getter]
    fn added_mass(&self, py: Python<'_>) -> Py<PyAddedMass> {
        self.added_mass.clone_ref(py)
    }
    /// The force models, as given.
    #[getter]
    fn forces(&self, py: Python<'_>) -> Py<PyTuple> {
        self.forces.clone_ref(py)
    }
    /// Which inertial terms of C(nu) nu are in the equations: "full", "mmg",
    /// "none" or "taylor".
    #[getter]
    fn added_mass_terms(&self) -> &'static str {
        self.vessel.added_mass_terms().name()
    }
    /// The total mass matrix M = M_RB + M_A in body axes, shape (3, 3).
    #[getter]
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        matrix3_to_py(py, &self.vessel.mass_matrix())
    }

    /// The mass matrix in inertial coordinates, M_q(phi) = B M B^T, shape (3, 3).
    fn inertial_mass_matrix<'py>(&self, py: Python<'py>, phi: f64) -> Bound<'py, PyArray2<f64>> {
        matrix3_to_py(py, &self.vessel.inertial_mass_matrix(phi))
    }

    /// Total energy E = 1/2 nu^T M nu + V(q) (J).
    fn energy(&self, state: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.vessel.energy(&vector(state, "state")?))
    }
    /// Kinetic energy of body and fluid, 1/2 nu^T M nu (J).
    fn kinetic_energy(&self, state: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.vessel.kinetic_energy(&vector(state, "state")?))
    }
    /// Potential energy V(q) of the conservative forces (J).
    fn potential_energy(&self, state: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.vessel.potential_energy(&vector(state, "state")?))
    }
    /// Power of the non-conservative forces, nu^T tau^nc (W): dE/dt.
    fn power(&self, t: f64, state: &Bound<'_, PyAny>) -> PyResult<f64> {
        let p = self.vessel.power(t, &vector(state, "state")?);
        self.checked(p)
    }
    /// Inertial linear impulse (P_X, P_Y) (kg m/s), shape (2,).
    fn linear_impulse<'py>(
        &self,
        py: Python<'py>,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (px, py_) = self.vessel.linear_impulse(&vector(state, "state")?);
        Ok(vec_to_py(py, &[px, py_]))
    }
    /// Angular impulse about O, H_O = h + x P_Y - y P_X (kg m^2/s).
    fn angular_impulse(&self, state: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.vessel.angular_impulse(&vector(state, "state")?))
    }

    fn __eq__(&self, py: Python<'_>, other: PyRef<'_, Self>) -> PyResult<bool> {
        Ok(self.body.get() == other.body.get()
            && self.added_mass.get() == other.added_mass.get()
            && self.added_mass_terms() == other.added_mass_terms()
            && match (&self.current_fn, &other.current_fn) {
                (Some(a), Some(b)) => a.0.func().bind(py).eq(b.0.func().bind(py))?,
                (None, None) => self.vessel.current() == other.vessel.current(),
                _ => false,
            }
            && self.forces.bind(py).eq(other.forces.bind(py))?)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let current = match self.current(py) {
            Some(c) => format!(", current={}", c.bind(py).repr()?),
            None => String::new(),
        };
        Ok(format!(
            "Vessel(body={}, added_mass={}, forces={}, added_mass_terms='{}'{current})",
            self.body.bind(py).repr()?,
            self.added_mass.bind(py).repr()?,
            PyList::new(py, self.forces.bind(py).iter())?.repr()?,
            self.added_mass_terms()
        ))
    }

    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let d = PyDict::new(py);
        d.set_item("body", self.body.clone_ref(py))?;
        d.set_item("added_mass", self.added_mass.clone_ref(py))?;
        d.set_item("forces", PyList::new(py, self.forces.bind(py).iter())?)?;
        d.set_item("added_mass_terms", self.added_mass_terms())?;
        d.set_item("current", self.current(py))?;
        Ok((PyTuple::empty(py), d))
    }
}
