//! Hydrodynamic damping: linear `-D nu` and quadratic per axis.

use nalgebra::{Matrix3, Vector3};

use serde::{Deserialize, Serialize};

use super::{described, ForceModel};
use crate::body::state::State;
use crate::error::{finite, non_negative, Result};

macro_rules! doc_lineardamping {
    () => {
        "Linear damping tau = -D nu, with a full 3x3 matrix D (body axes; kg/s,
kg m/s, kg m^2/s), rows first. D need not be symmetric (manoeuvring
derivatives rarely are).

Keys: d (the matrix D)."
    };
}

#[doc = doc_lineardamping!()]
///
/// # Example
/// ```
/// use hydrobody::forces::{ForceModel, LinearDamping};
/// let d = LinearDamping::diagonal(10.0, 20.0, 30.0)?;
/// let tau = d.force(0.0, &hydrobody::State::from([0.0, 0.0, 0.0, 1.0, 0.5, 0.1]));
/// assert_eq!(tau, nalgebra::Vector3::new(-10.0, -10.0, -3.0));
/// # Ok::<(), hydrobody::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "LinearDampingParameters", into = "LinearDampingParameters")]
pub struct LinearDamping {
    d: Matrix3<f64>,
}

/// The parameters of a [`LinearDamping`] (scenario keys, Python keywords).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearDampingParameters {
    /// The matrix `D`, rows first (kg/s, kg m/s, kg m^2/s).
    pub d: [[f64; 3]; 3],
}

crate::record::parameter_record! {
    LinearDamping, LinearDampingParameters,
    validate |p| Self::new(Matrix3::from_fn(|i, j| p.d[i][j])),
    record |m| Self { d: std::array::from_fn(|i| std::array::from_fn(|j| m.d[(i, j)])) },
}

described!(LinearDamping, LinearDampingParameters, doc_lineardamping!());

impl LinearDamping {
    /// From the full matrix `D`.
    ///
    /// # Errors
    /// An entry is not finite; the error names it as `d[i][j]`.
    pub fn new(d: Matrix3<f64>) -> Result<Self> {
        for i in 0..3 {
            for j in 0..3 {
                finite(&format!("d[{i}][{j}]"), d[(i, j)])?;
            }
        }
        Ok(Self { d })
    }

    /// A diagonal `D = diag(d11, d22, d33)`.
    ///
    /// # Errors
    /// An entry is not finite.
    pub fn diagonal(d11: f64, d22: f64, d33: f64) -> Result<Self> {
        Self::new(Matrix3::from_diagonal(&Vector3::new(d11, d22, d33)))
    }

    /// The matrix `D`.
    #[must_use]
    pub fn matrix(&self) -> Matrix3<f64> {
        self.d
    }
}

impl ForceModel for LinearDamping {
    fn sees_water(&self) -> bool {
        true
    }
    #[inline]
    fn force(&self, _t: f64, state: &State) -> Vector3<f64> {
        let nu = state.fixed_rows::<3>(3);
        -(self.d * nu)
    }
}

macro_rules! doc_quadraticdamping {
    () => {
        "Quadratic damping per axis: tau_i = -d_i |nu_i| nu_i, with d_u, d_v (kg/m)
and d_r (kg m^2), each >= 0 and 0 when not given.

Keys: d_u, d_v, d_r."
    };
}

#[doc = doc_quadraticdamping!()]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(
    try_from = "QuadraticDampingParameters",
    into = "QuadraticDampingParameters"
)]
pub struct QuadraticDamping {
    d: Vector3<f64>,
}

/// The parameters of a [`QuadraticDamping`] (scenario keys, Python keywords);
/// each 0 when not given.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct QuadraticDampingParameters {
    /// Surge coefficient `d_u` (kg/m), >= 0.
    pub d_u: f64,
    /// Sway coefficient `d_v` (kg/m), >= 0.
    pub d_v: f64,
    /// Yaw coefficient `d_r` (kg m^2), >= 0.
    pub d_r: f64,
}

crate::record::parameter_record! {
    QuadraticDamping, QuadraticDampingParameters,
    validate |p| Self::new(p.d_u, p.d_v, p.d_r),
    record |m| Self { d_u: m.d.x, d_v: m.d.y, d_r: m.d.z },
}

described!(
    QuadraticDamping,
    QuadraticDampingParameters,
    doc_quadraticdamping!()
);

impl QuadraticDamping {
    /// Coefficients `(d_u, d_v, d_r)`, each finite and >= 0.
    ///
    /// # Errors
    /// A coefficient is negative or not finite; the error names it.
    pub fn new(d_u: f64, d_v: f64, d_r: f64) -> Result<Self> {
        Ok(Self {
            d: Vector3::new(
                non_negative("d_u", d_u)?,
                non_negative("d_v", d_v)?,
                non_negative("d_r", d_r)?,
            ),
        })
    }

    /// The coefficients `(d_u, d_v, d_r)`.
    #[must_use]
    pub fn coefficients(&self) -> Vector3<f64> {
        self.d
    }
}

impl ForceModel for QuadraticDamping {
    fn sees_water(&self) -> bool {
        true
    }
    #[inline]
    fn force(&self, _t: f64, state: &State) -> Vector3<f64> {
        let (u, v, r) = (state[3], state[4], state[5]);
        Vector3::new(
            -self.d.x * u.abs() * u,
            -self.d.y * v.abs() * v,
            -self.d.z * r.abs() * r,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damping_opposes_motion() {
        let q = QuadraticDamping::new(2.0, 3.0, 4.0).unwrap();
        // No speed of 1 (where |v| v = v / |v| too).
        let s = State::from([0.0, 0.0, 0.0, -2.0, 1.5, 0.5]);
        assert_eq!(q.force(0.0, &s), Vector3::new(8.0, -6.75, -1.0));
        let l =
            LinearDamping::new(Matrix3::new(1.0, 0.0, 0.0, 0.0, 2.0, 3.0, 0.0, 3.0, 4.0)).unwrap();
        assert_eq!(l.force(0.0, &s), Vector3::new(2.0, -4.5, -6.5));
        // Both damp the motion through the water.
        assert!(q.sees_water() && l.sees_water());
    }

    #[test]
    fn rejects_bad_coefficients() {
        let e = QuadraticDamping::new(1.0, -1.0, 0.0).unwrap_err();
        assert!(e.to_string().starts_with("d_v = -1"), "{e}");
        let mut m = Matrix3::identity();
        m[(1, 2)] = f64::NAN;
        let e = LinearDamping::new(m).unwrap_err();
        assert!(e.to_string().starts_with("d[1][2] = NaN"), "{e}");
    }
}
