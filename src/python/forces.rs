//! Python classes for the built-in force models, and Python callables as
//! force models.

use std::sync::{Arc, Mutex};

use nalgebra::Vector3;
use numpy::PyArray1;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use super::convert::{matrix3, matrix3_to_py, new_args, vector, vector3_to_py, NewArgs};
use crate::forces::{
    BodyForce, Force, ForceModel, InertialForce, LinearDamping, QuadraticDamping, Rudder, Spring,
};
use crate::state::State;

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

/// Linear damping tau = -D nu, D a full (3, 3) matrix (body axes; kg/s, kg m/s,
/// kg m^2/s). D need not be symmetric.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "LinearDamping")]
#[derive(PartialEq)]
pub struct PyLinearDamping(pub LinearDamping);

#[pymethods]
impl PyLinearDamping {
    #[new]
    fn new(d: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self(LinearDamping::new(matrix3(d, "d")?)?))
    }
    /// D = diag(d11, d22, d33).
    #[staticmethod]
    fn diagonal(d11: f64, d22: f64, d33: f64) -> PyResult<Self> {
        Ok(Self(LinearDamping::diagonal(d11, d22, d33)?))
    }
    /// The matrix D, shape (3, 3).
    #[getter]
    fn d<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        matrix3_to_py(py, &self.0.matrix())
    }
    /// tau = -D nu at (t, state), shape (3,).
    fn force<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        force_at(py, &self.0, t, state)
    }
    fn __repr__(&self) -> String {
        let m = self.0.matrix();
        let rows: Vec<String> = (0..3)
            .map(|i| format!("[{:?}, {:?}, {:?}]", m[(i, 0)], m[(i, 1)], m[(i, 2)]))
            .collect();
        format!("LinearDamping([{}])", rows.join(", "))
    }
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let d = matrix3_to_py(py, &self.0.matrix());
        Ok((PyTuple::new(py, [d])?, PyDict::new(py)))
    }
}

/// Quadratic damping per axis: tau_i = -d_i |nu_i| nu_i (kg/m, kg/m, kg m^2),
/// each coefficient >= 0.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "QuadraticDamping")]
#[derive(PartialEq)]
pub struct PyQuadraticDamping(pub QuadraticDamping);

#[pymethods]
impl PyQuadraticDamping {
    #[new]
    #[pyo3(signature = (*, d_u = 0.0, d_v = 0.0, d_r = 0.0))]
    fn new(d_u: f64, d_v: f64, d_r: f64) -> PyResult<Self> {
        Ok(Self(QuadraticDamping::new(d_u, d_v, d_r)?))
    }
    /// The coefficients (d_u, d_v, d_r), shape (3,).
    #[getter]
    fn coefficients<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector3_to_py(py, &self.0.coefficients())
    }
    /// tau at (t, state), shape (3,).
    fn force<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        force_at(py, &self.0, t, state)
    }
    fn __repr__(&self) -> String {
        let c = self.0.coefficients();
        format!(
            "QuadraticDamping(d_u={:?}, d_v={:?}, d_r={:?})",
            c.x, c.y, c.z
        )
    }
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let c = self.0.coefficients();
        new_args(py, &[("d_u", c.x), ("d_v", c.y), ("d_r", c.z)])
    }
}

/// A constant force and moment in body axes: X, Y (N) and N (N m) about A.
/// Thrust, a steady rudder force, a constant moment.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "BodyForce")]
#[derive(PartialEq)]
pub struct PyBodyForce(pub BodyForce);

#[pymethods]
impl PyBodyForce {
    #[new]
    #[pyo3(signature = (*, x = 0.0, y = 0.0, n = 0.0))]
    fn new(x: f64, y: f64, n: f64) -> PyResult<Self> {
        Ok(Self(BodyForce::new(x, y, n)?))
    }
    /// (X, Y, N), shape (3,).
    #[getter]
    fn tau<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vector3_to_py(py, &self.0.tau())
    }
    /// tau at (t, state), shape (3,).
    fn force<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        force_at(py, &self.0, t, state)
    }
    fn __repr__(&self) -> String {
        let t = self.0.tau();
        format!("BodyForce(x={:?}, y={:?}, n={:?})", t.x, t.y, t.z)
    }
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let t = self.0.tau();
        new_args(py, &[("x", t.x), ("y", t.y), ("n", t.z)])
    }
}

/// A constant force (f_x, f_y) (N) fixed in inertial axes, acting at the body
/// point (x_p, y_p) (m): wind, a tow line, a current force. In body axes it
/// turns with the heading, and its moment about A is x_p F_y - y_p F_x.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "InertialForce")]
#[derive(PartialEq)]
pub struct PyInertialForce(pub InertialForce);

#[pymethods]
impl PyInertialForce {
    #[new]
    #[pyo3(signature = (*, f_x = 0.0, f_y = 0.0, x_p = 0.0, y_p = 0.0))]
    fn new(f_x: f64, f_y: f64, x_p: f64, y_p: f64) -> PyResult<Self> {
        Ok(Self(InertialForce::new(f_x, f_y, x_p, y_p)?))
    }
    /// F_X (N), inertial axes.
    #[getter]
    fn f_x(&self) -> f64 {
        self.0.inertial_force().0
    }
    /// F_Y (N), inertial axes.
    #[getter]
    fn f_y(&self) -> f64 {
        self.0.inertial_force().1
    }
    /// x_p (m): the point of application in body axes.
    #[getter]
    fn x_p(&self) -> f64 {
        self.0.point().0
    }
    /// y_p (m): the point of application in body axes.
    #[getter]
    fn y_p(&self) -> f64 {
        self.0.point().1
    }
    /// tau in body axes at (t, state), shape (3,).
    fn force<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        force_at(py, &self.0, t, state)
    }
    fn __repr__(&self) -> String {
        let (fx, fy) = self.0.inertial_force();
        let (xp, yp) = self.0.point();
        format!("InertialForce(f_x={fx:?}, f_y={fy:?}, x_p={xp:?}, y_p={yp:?})")
    }
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let (fx, fy) = self.0.inertial_force();
        let (xp, yp) = self.0.point();
        new_args(py, &[("f_x", fx), ("f_y", fy), ("x_p", xp), ("y_p", yp)])
    }
}

/// A linear spring (mooring line) from the body point ``point = (x_p, y_p)``
/// (m, body axes) to a fixed ``anchor = (x_a, y_a)`` (m, inertial), with
/// ``stiffness`` k (N/m) >= 0 and ``rest_length`` l0 (m) >= 0. Conservative:
/// V = 1/2 k (l - l0)^2. With ``tension_only`` the line goes slack when
/// shorter than l0.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "Spring")]
#[derive(PartialEq)]
pub struct PySpring(pub Spring);

#[pymethods]
impl PySpring {
    #[new]
    #[pyo3(signature = (*, point, anchor, stiffness, rest_length = 0.0, tension_only = false))]
    fn new(
        point: (f64, f64),
        anchor: (f64, f64),
        stiffness: f64,
        rest_length: f64,
        tension_only: bool,
    ) -> PyResult<Self> {
        Ok(Self(
            Spring::new(point, anchor, stiffness, rest_length)?.tension_only(tension_only),
        ))
    }
    /// The attachment point (x_p, y_p) (m, body axes).
    #[getter]
    fn point(&self) -> (f64, f64) {
        self.0.point()
    }
    /// The anchor (x_a, y_a) (m, inertial axes).
    #[getter]
    fn anchor(&self) -> (f64, f64) {
        self.0.anchor()
    }
    /// Stiffness k (N/m).
    #[getter]
    fn stiffness(&self) -> f64 {
        self.0.stiffness()
    }
    /// Rest length l0 (m).
    #[getter]
    fn rest_length(&self) -> f64 {
        self.0.rest_length()
    }
    /// Whether the line goes slack when shorter than its rest length.
    #[getter]
    fn tension_only(&self) -> bool {
        self.0.is_tension_only()
    }
    /// tau in body axes at (t, state), shape (3,).
    fn force<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        force_at(py, &self.0, t, state)
    }
    /// The potential V (J) at a state.
    fn potential(&self, state: &Bound<'_, PyAny>) -> PyResult<f64> {
        let s: State = vector(state, "state")?;
        Ok(self.0.potential(&s).unwrap_or(0.0))
    }
    fn __repr__(&self) -> String {
        let s = &self.0;
        format!(
            "Spring(point={:?}, anchor={:?}, stiffness={:?}, rest_length={:?}, tension_only={})",
            s.point(),
            s.anchor(),
            s.stiffness(),
            s.rest_length(),
            if s.is_tension_only() { "True" } else { "False" }
        )
    }
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let s = &self.0;
        let d = PyDict::new(py);
        d.set_item("point", s.point())?;
        d.set_item("anchor", s.anchor())?;
        d.set_item("stiffness", s.stiffness())?;
        d.set_item("rest_length", s.rest_length())?;
        d.set_item("tension_only", s.is_tension_only())?;
        Ok((PyTuple::empty(py), d))
    }
}

/// A rudder (lifting fin) at the body point ``point = (x_r, y_r)`` (m), with
/// ``area`` (m^2), fluid density ``rho`` (kg/m^3), lift-curve slope
/// ``lift_slope`` (1/rad) and rudder ``angle`` (rad; or ``angle_deg``), and
/// ``stall_angle`` (rad, default 35 degrees). Quasi-steady lift normal to the
/// rudder's velocity, ``1/2 rho area lift_slope alpha V^2``, no drag. A
/// positive angle turns the leading edge towards +y. For a rudder commanded
/// over time, write its force as a callable.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "Rudder")]
#[derive(PartialEq)]
pub struct PyRudder(pub Rudder);

#[pymethods]
impl PyRudder {
    #[new]
    #[pyo3(signature = (*, point, area, rho, lift_slope, angle = None, angle_deg = None,
                        stall_angle = None))]
    fn new(
        point: (f64, f64),
        area: f64,
        rho: f64,
        lift_slope: f64,
        angle: Option<f64>,
        angle_deg: Option<f64>,
        stall_angle: Option<f64>,
    ) -> PyResult<Self> {
        let angle = match (angle, angle_deg) {
            (Some(_), Some(_)) => {
                return Err(pyo3::exceptions::PyValueError::new_err(
                    "angle, angle_deg: give one of them, not both",
                ))
            }
            (a, d) => a.or(d.map(f64::to_radians)).unwrap_or(0.0),
        };
        let r = Rudder::new(point, area, rho, lift_slope, angle)?;
        Ok(Self(match stall_angle {
            Some(s) => r.with_stall_angle(s)?,
            None => r,
        }))
    }
    /// Rudder angle (rad).
    #[getter]
    fn angle(&self) -> f64 {
        self.0.angle()
    }
    /// The rudder point (x_r, y_r) (m, body axes).
    #[getter]
    fn point(&self) -> (f64, f64) {
        self.0.point()
    }
    /// Area (m^2).
    #[getter]
    fn area(&self) -> f64 {
        self.0.area()
    }
    /// Fluid density (kg/m^3).
    #[getter]
    fn rho(&self) -> f64 {
        self.0.rho()
    }
    /// Lift-curve slope (1/rad).
    #[getter]
    fn lift_slope(&self) -> f64 {
        self.0.lift_slope()
    }
    /// Stall angle of attack (rad).
    #[getter]
    fn stall_angle(&self) -> f64 {
        self.0.stall_angle()
    }
    /// tau in body axes at (t, state), shape (3,).
    fn force<'py>(
        &self,
        py: Python<'py>,
        t: f64,
        state: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        force_at(py, &self.0, t, state)
    }
    fn __repr__(&self) -> String {
        let r = &self.0;
        format!(
            "Rudder(point={:?}, area={:?}, rho={:?}, lift_slope={:?}, angle={:?}, stall_angle={:?})",
            r.point(),
            r.area(),
            r.rho(),
            r.lift_slope(),
            r.angle(),
            r.stall_angle()
        )
    }
    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let r = &self.0;
        let d = PyDict::new(py);
        d.set_item("point", r.point())?;
        d.set_item("area", r.area())?;
        d.set_item("rho", r.rho())?;
        d.set_item("lift_slope", r.lift_slope())?;
        d.set_item("angle", r.angle())?;
        d.set_item("stall_angle", r.stall_angle())?;
        Ok((PyTuple::empty(py), d))
    }
}

/// A Python callable `f(t, state) -> (X, Y, N)` as a force model.
///
/// The callable runs with the interpreter attached. An exception it raises,
/// or a result that is not three numbers, is kept and the force returns NaN,
/// which stops the integration; the caller then raises the kept exception.
pub struct PyForceFn {
    func: Py<PyAny>,
    name: String,
    error: Mutex<Option<PyErr>>,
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
        Self {
            func: func.clone().unbind(),
            name,
            error: Mutex::new(None),
        }
    }

    /// Takes the error kept by the last run, if any.
    pub fn take_error(&self) -> Option<PyErr> {
        self.error.lock().map_or(None, |mut e| e.take())
    }

    fn keep(&self, e: PyErr) {
        if let Ok(mut slot) = self.error.lock() {
            slot.get_or_insert(e);
        }
    }

    fn call(&self, py: Python<'_>, t: f64, state: &State) -> PyResult<Vector3<f64>> {
        let arr = PyArray1::from_slice(py, state.as_slice());
        let out = self.func.bind(py).call1((t, arr))?;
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
    fn force(&self, t: f64, state: &State) -> Vector3<f64> {
        if self.error.lock().map_or(true, |e| e.is_some()) {
            return Vector3::repeat(f64::NAN);
        }
        Python::attach(|py| match self.call(py, t, state) {
            Ok(v) => v,
            Err(e) => {
                self.keep(e);
                Vector3::repeat(f64::NAN)
            }
        })
    }
}

/// A force given from Python: a built-in model, or a callable.
pub enum PyForce {
    BuiltIn(Force),
    Callable(Arc<PyForceFn>),
}

/// Converts one entry of a vessel's `forces`.
pub fn force_from_py(obj: &Bound<'_, PyAny>, index: usize) -> PyResult<PyForce> {
    if let Ok(f) = obj.cast::<PyLinearDamping>() {
        return Ok(PyForce::BuiltIn(f.get().0.into()));
    }
    if let Ok(f) = obj.cast::<PyQuadraticDamping>() {
        return Ok(PyForce::BuiltIn(f.get().0.into()));
    }
    if let Ok(f) = obj.cast::<PyBodyForce>() {
        return Ok(PyForce::BuiltIn(f.get().0.into()));
    }
    if let Ok(f) = obj.cast::<PyInertialForce>() {
        return Ok(PyForce::BuiltIn(f.get().0.into()));
    }
    if let Ok(f) = obj.cast::<PySpring>() {
        return Ok(PyForce::BuiltIn(f.get().0.into()));
    }
    if let Ok(f) = obj.cast::<PyRudder>() {
        return Ok(PyForce::BuiltIn(f.get().0.into()));
    }
    if obj.is_callable() {
        return Ok(PyForce::Callable(Arc::new(PyForceFn::new(obj))));
    }
    Err(PyTypeError::new_err(format!(
        "forces[{index}]: expected a force model (LinearDamping, QuadraticDamping, BodyForce, \
         InertialForce, Spring, Rudder) or a callable f(t, state) -> (X, Y, N), got {}",
        obj.get_type()
            .name()
            .map_or_else(|_| "?".into(), |n| n.to_string())
    )))
}
