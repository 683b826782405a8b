//! Constant forces: fixed in body axes, or fixed in inertial axes at a body point.

use nalgebra::Vector3;

use serde::{Deserialize, Serialize};

use super::{described, point_load, ForceModel};
use crate::body::frame::inertial_to_body;
use crate::body::state::State;
use crate::error::{finite, Result};

macro_rules! doc_bodyforce {
    () => {
        "A constant generalized force in body axes, tau = (X, Y, N): x and y (N)
and the moment n (N m) about the reference point A, each 0 when not given.
Thrust, a steady rudder force, a constant moment.

Keys: x, y, n."
    };
}

#[doc = doc_bodyforce!()]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BodyForceParameters", into = "BodyForceParameters")]
pub struct BodyForce {
    tau: Vector3<f64>,
}

/// The parameters of a [`BodyForce`] (scenario keys, Python keywords); each
/// 0 when not given.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BodyForceParameters {
    /// Surge force `X` (N).
    pub x: f64,
    /// Sway force `Y` (N).
    pub y: f64,
    /// Yaw moment `N` about A (N m).
    pub n: f64,
}

crate::record::parameter_record! {
    BodyForce, BodyForceParameters,
    validate |p| Self::new(p.x, p.y, p.n),
    record |m| Self { x: m.tau.x, y: m.tau.y, n: m.tau.z },
}

described!(BodyForce, BodyForceParameters, doc_bodyforce!());

impl BodyForce {
    /// `X`, `Y` (N) and `N` (N m) about A, body axes.
    ///
    /// # Errors
    /// A component is not finite.
    pub fn new(x: f64, y: f64, n: f64) -> Result<Self> {
        Ok(Self {
            tau: Vector3::new(finite("X", x)?, finite("Y", y)?, finite("N", n)?),
        })
    }

    /// `(X, Y, N)`.
    #[must_use]
    pub fn tau(&self) -> Vector3<f64> {
        self.tau
    }
}

impl ForceModel for BodyForce {
    #[inline]
    fn force(&self, _t: f64, _state: &State) -> Vector3<f64> {
        self.tau
    }
}

macro_rules! doc_inertialforce {
    () => {
        "A constant force (f_x, f_y) (N) fixed in inertial axes, acting at the body
point (x_p, y_p) (m): wind, a tow line, a current force. In body axes it
turns with the heading, F_b = B(phi)^T F, and its moment about A is
x_p F_by - y_p F_bx. Each key is 0 when not given.

Keys: f_x, f_y, x_p, y_p."
    };
}

#[doc = doc_inertialforce!()]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "InertialForceParameters", into = "InertialForceParameters")]
pub struct InertialForce {
    f: Vector3<f64>,
    x_p: f64,
    y_p: f64,
}

/// The parameters of an [`InertialForce`] (scenario keys, Python keywords);
/// each 0 when not given.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InertialForceParameters {
    /// Force along inertial X, `F_X` (N).
    pub f_x: f64,
    /// Force along inertial Y, `F_Y` (N).
    pub f_y: f64,
    /// Body x of the point of application (m).
    pub x_p: f64,
    /// Body y of the point of application (m).
    pub y_p: f64,
}

crate::record::parameter_record! {
    InertialForce, InertialForceParameters,
    validate |p| Self::new(p.f_x, p.f_y, p.x_p, p.y_p),
    record |m| Self { f_x: m.f.x, f_y: m.f.y, x_p: m.x_p, y_p: m.y_p },
}

described!(InertialForce, InertialForceParameters, doc_inertialforce!());

impl InertialForce {
    /// Force `(f_x, f_y)` (N, inertial axes) at body point `(x_p, y_p)` (m).
    ///
    /// # Errors
    /// A component is not finite.
    pub fn new(f_x: f64, f_y: f64, x_p: f64, y_p: f64) -> Result<Self> {
        Ok(Self {
            f: Vector3::new(finite("F_X", f_x)?, finite("F_Y", f_y)?, 0.0),
            x_p: finite("x_p", x_p)?,
            y_p: finite("y_p", y_p)?,
        })
    }

    /// The force `(F_X, F_Y)` in inertial axes (N).
    #[must_use]
    pub fn inertial_force(&self) -> (f64, f64) {
        (self.f.x, self.f.y)
    }

    /// The point of application `(x_p, y_p)` in body axes (m).
    #[must_use]
    pub fn point(&self) -> (f64, f64) {
        (self.x_p, self.y_p)
    }
}

impl ForceModel for InertialForce {
    #[inline]
    fn force(&self, _t: f64, state: &State) -> Vector3<f64> {
        let fb = inertial_to_body(state[2], &self.f);
        point_load(self.x_p, self.y_p, fb.x, fb.y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn inertial_force_gives_the_moment_of_its_lever_arm() {
        // Heading 90 deg: body x is inertial Y. A force along inertial +X at the
        // bow (x_p = 10) pushes the body's -y side: in body axes F_b = (0, -F),
        // moment 10 * (-F).
        let f = InertialForce::new(100.0, 0.0, 10.0, 0.0).unwrap();
        let s = State::from([3.0, 4.0, std::f64::consts::FRAC_PI_2, 1.0, 0.0, 0.0]);
        assert_relative_eq!(
            f.force(0.0, &s),
            Vector3::new(0.0, -100.0, -1000.0),
            epsilon = 1e-12
        );
        // The moment about A equals the inertial cross product (R p) x F.
        let phi: f64 = 0.7;
        let g = InertialForce::new(30.0, -20.0, 4.0, -1.5).unwrap();
        let tau = g.force(0.0, &State::from([0.0, 0.0, phi, 0.0, 0.0, 0.0]));
        let (s_, c_) = phi.sin_cos();
        let (px, py) = (c_ * 4.0 - s_ * -1.5, s_ * 4.0 + c_ * -1.5);
        assert_relative_eq!(tau.z, px * -20.0 - py * 30.0, epsilon = 1e-12);
    }

    #[test]
    fn an_inertial_force_gives_back_its_force_and_point() {
        let f = InertialForce::new(100.0, -20.0, 10.0, 3.0).unwrap();
        assert_eq!(
            (f.inertial_force(), f.point()),
            ((100.0, -20.0), (10.0, 3.0))
        );
    }

    #[test]
    fn rejects_non_finite() {
        assert!(BodyForce::new(f64::NAN, 0.0, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("X = NaN"));
        assert!(InertialForce::new(0.0, 0.0, 0.0, f64::INFINITY)
            .unwrap_err()
            .to_string()
            .starts_with("y_p = inf"));
    }
}
