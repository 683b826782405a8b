//! Python classes for the rigid body and the added mass.

use super::getters::getters;
use pyo3::prelude::*;

use pyo3::types::PyDict;

use super::convert::{matrix3, matrix3_to_py, new_args, record_from_keywords, NewArgs};
use crate::body::added_mass::AddedMass;
use crate::body::added_mass::HydroDerivatives;
use crate::body::RigidBody;

/// A rigid body moving in the plane.
///
/// Args:
///     mass: m (kg), finite and > 0.
///     j_g: yaw inertia about the centre of gravity, J_G (kg m^2), > 0.
///     x_g: longitudinal position of the CG from the reference point A (m, body axes).
///     y_g: transverse position of the CG (m, body axes, along +y).
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "RigidBody")]
#[derive(PartialEq)]
pub struct PyRigidBody(pub RigidBody);

#[pymethods]
impl PyRigidBody {
    #[new]
    #[pyo3(signature = (*, mass, j_g, x_g = 0.0, y_g = 0.0))]
    fn new(mass: f64, j_g: f64, x_g: f64, y_g: f64) -> PyResult<Self> {
        Ok(Self(RigidBody::new(mass, x_g, y_g, j_g)?))
    }

    /// The rigid-body mass matrix M_RB about A, shape (3, 3).
    #[getter]
    fn mass_matrix<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        matrix3_to_py(py, &self.0.mass_matrix())
    }

    fn __repr__(&self) -> String {
        let b = &self.0;
        format!(
            "RigidBody(mass={:?}, j_g={:?}, x_g={:?}, y_g={:?})",
            b.mass(),
            b.j_g(),
            b.x_g(),
            b.y_g()
        )
    }

    fn __getnewargs_ex__<'py>(&self, py: Python<'py>) -> PyResult<NewArgs<'py>> {
        let b = &self.0;
        new_args(
            py,
            &[
                ("mass", b.mass()),
                ("j_g", b.j_g()),
                ("x_g", b.x_g()),
                ("y_g", b.y_g()),
            ],
        )
    }
}

getters! { PyRigidBody: 0;
    mass(): f64 = "Mass m (kg).",
    x_g(): f64 = "x_G (m): longitudinal position of the CG in body axes.",
    y_g(): f64 = "y_G (m): transverse position of the CG in body axes.",
    j_g(): f64 = "J_G (kg m^2): yaw inertia about the CG.",
    j_a(): f64 = "J_A = J_G + m (x_G^2 + y_G^2) (kg m^2): yaw inertia about A.",
}

/// The added-mass matrix M_A (kg, kg m, kg m^2): symmetric, positive
/// semi-definite, body axes, about the reference point A.
///
/// ``AddedMass(m11=..., m22=..., ...)`` takes its six independent entries
/// (omitted ones are 0). The other constructors are class methods:
/// ``symmetric_body``, ``from_derivatives``, ``from_matrix``, ``ellipse``,
/// ``circle``, ``flat_plate``, ``prolate_spheroid``.
#[pyclass(frozen, eq, module = "hydrobody._hydrobody", name = "AddedMass")]
#[derive(PartialEq)]
pub struct PyAddedMass(pub AddedMass);

#[pymethods]
impl PyAddedMass {
    #[new]
    #[pyo3(signature = (*, m11 = 0.0, m12 = 0.0, m13 = 0.0, m22 = 0.0, m23 = 0.0, m33 = 0.0))]
    fn new(m11: f64, m12: f64, m13: f64, m22: f64, m23: f64, m33: f64) -> PyResult<Self> {
        Ok(Self(AddedMass::new(m11, m12, m13, m22, m23, m33)?))
    }

    /// A port-starboard symmetric body: m12 = m13 = 0.
    #[staticmethod]
    #[pyo3(signature = (*, m11, m22, m23 = 0.0, m33))]
    fn symmetric_body(m11: f64, m22: f64, m23: f64, m33: f64) -> PyResult<Self> {
        Ok(Self(AddedMass::symmetric_body(m11, m22, m23, m33)?))
    }

    /// From hydrodynamic derivatives (SNAME): M_A = -[[X_udot, X_vdot, X_rdot],
    /// [Y_udot, Y_vdot, Y_rdot], [N_udot, N_vdot, N_rdot]]. Derivatives of a
    /// physical body are negative on the diagonal. A set that is not
    /// symmetric (e.g. Y_rdot != N_vdot) is rejected, naming both values.
    /// Keywords ``x_udot``, ``x_vdot``, ``x_rdot``, ``y_udot``, ..., ``n_rdot``
    /// (kg, kg m, kg m^2); omitted ones are 0.
    #[staticmethod]
    #[pyo3(signature = (**derivatives))]
    fn from_derivatives(py: Python<'_>, derivatives: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let d = record_from_keywords(py, "AddedMass.from_derivatives", derivatives)?;
        Ok(Self(AddedMass::from_derivatives(&d)?))
    }

    /// From the acceleration derivatives of a fitted model (Abkowitz /
    /// Taylor series, system identification), kept exactly as fitted:
    /// M_A = -[derivatives], symmetric or not (the Mariner's Y_rdot !=
    /// N_vdot), never symmetrised. Only finiteness is checked. A Vessel
    /// takes a non-symmetric one only with ``added_mass_terms="taylor"``
    /// (no C(nu) nu at all, as Abkowitz models are fitted) or ``"none"``;
    /// it then has no energy invariant. Keywords as ``from_derivatives``.
    #[staticmethod]
    #[pyo3(signature = (**derivatives))]
    fn fitted(py: Python<'_>, derivatives: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let d = record_from_keywords(py, "AddedMass.fitted", derivatives)?;
        Ok(Self(AddedMass::fitted(&d)?))
    }

    /// Whether M_A is symmetric (always, but for a ``fitted`` one).
    #[getter]
    fn symmetric(&self) -> bool {
        self.0.is_symmetric()
    }

    /// From a symmetric (3, 3) array.
    #[staticmethod]
    fn from_matrix(matrix: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self(AddedMass::from_matrix(&matrix3(matrix, "matrix")?)?))
    }

    /// 2D potential flow about an ellipse (semi-axes a along x, b along y, m),
    /// about its centre, density rho (kg/m^3), times span (m):
    /// m11 = rho pi b^2, m22 = rho pi a^2, m33 = rho pi (a^2 - b^2)^2 / 8 per metre.
    #[staticmethod]
    #[pyo3(signature = (*, a, b, rho, span = 1.0))]
    fn ellipse(a: f64, b: f64, rho: f64, span: f64) -> PyResult<Self> {
        Ok(Self(AddedMass::ellipse(a, b, rho, span)?))
    }

    /// 2D potential flow about a circle: m11 = m22 = rho pi R^2 per metre, m33 = 0.
    #[staticmethod]
    #[pyo3(signature = (*, radius, rho, span = 1.0))]
    fn circle(radius: f64, rho: f64, span: f64) -> PyResult<Self> {
        Ok(Self(AddedMass::circle(radius, rho, span)?))
    }

    /// 2D potential flow about a flat plate of chord 2 half_chord along x:
    /// m11 = 0, m22 = rho pi a^2, m33 = rho pi a^4 / 8 per metre.
    #[staticmethod]
    #[pyo3(signature = (*, half_chord, rho, span = 1.0))]
    fn flat_plate(half_chord: f64, rho: f64, span: f64) -> PyResult<Self> {
        Ok(Self(AddedMass::flat_plate(half_chord, rho, span)?))
    }

    /// A prolate spheroid (semi-axes a > b, m) in its horizontal plane, from
    /// Lamb's k-factors: m11 = k1 m_f, m22 = k2 m_f, m33 = k' I_f with
    /// m_f = rho 4/3 pi a b^2 and I_f = m_f (a^2 + b^2)/5.
    #[staticmethod]
    #[pyo3(signature = (*, a, b, rho))]
    fn prolate_spheroid(a: f64, b: f64, rho: f64) -> PyResult<Self> {
        Ok(Self(AddedMass::prolate_spheroid(a, b, rho)?))
    }

    /// This matrix, known about a point C at body coordinates (x_c, y_c) (m),
    /// moved to the reference point A: H^T M_A H.
    #[pyo3(signature = (*, x_c, y_c))]
    fn shifted(&self, x_c: f64, y_c: f64) -> PyResult<Self> {
        Ok(Self(self.0.shifted(x_c, y_c)?))
    }

    /// The matrix M_A, shape (3, 3).
    #[getter]
    fn matrix<'py>(&self, py: Python<'py>) -> Bound<'py, numpy::PyArray2<f64>> {
        matrix3_to_py(py, &self.0.matrix())
    }

    fn __repr__(&self) -> String {
        let a = &self.0;
        if !a.is_symmetric() {
            let d = a.derivatives();
            return format!(
                "AddedMass.fitted(x_udot={:?}, x_vdot={:?}, x_rdot={:?}, y_udot={:?}, \
                 y_vdot={:?}, y_rdot={:?}, n_udot={:?}, n_vdot={:?}, n_rdot={:?})",
                d.x_udot,
                d.x_vdot,
                d.x_rdot,
                d.y_udot,
                d.y_vdot,
                d.y_rdot,
                d.n_udot,
                d.n_vdot,
                d.n_rdot
            );
        }
        format!(
            "AddedMass(m11={:?}, m12={:?}, m13={:?}, m22={:?}, m23={:?}, m33={:?})",
            a.m11(),
            a.m12(),
            a.m13(),
            a.m22(),
            a.m23(),
            a.m33()
        )
    }

    /// Pickles as its rows (a fitted one's asymmetry kept).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Reduced<'py>> {
        let f = py
            .import("hydrobody._hydrobody")?
            .getattr("_added_mass_from_rows")?;
        let m = self.0.matrix();
        Ok((
            f,
            (std::array::from_fn(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]),),
        ))
    }
}

getters! { PyAddedMass: 0;
    m11(): f64 = "m11 (kg).",
    m12(): f64 = "m12 (kg).",
    m13(): f64 = "m13 (kg m).",
    m22(): f64 = "m22 (kg).",
    m23(): f64 = "m23 (kg m).",
    m33(): f64 = "m33 (kg m^2).",
}

/// What `AddedMass.__reduce__` returns: the unpickling function and the rows.
type Reduced<'py> = (Bound<'py, PyAny>, ([[f64; 3]; 3],));

/// Unpickles an AddedMass from its rows: a symmetric matrix as
/// ``AddedMass.from_matrix``, any other as the fitted matrix it was.
#[pyfunction]
pub fn _added_mass_from_rows(rows: [[f64; 3]; 3]) -> PyResult<PyAddedMass> {
    let m = nalgebra::Matrix3::from_fn(|i, j| rows[i][j]);
    if m == m.transpose() {
        return Ok(PyAddedMass(AddedMass::from_matrix(&m)?));
    }
    Ok(PyAddedMass(AddedMass::fitted(
        &HydroDerivatives::of_matrix(&m),
    )?))
}
