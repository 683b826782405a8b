//! The rigid body: mass, centre of gravity and yaw inertia.

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::error::{finite, positive, Result};

/// A rigid body moving in the plane.
///
/// * `mass` `m` (kg), finite and > 0;
/// * centre of gravity `(x_g, y_g)` (m) in body axes, measured from the
///   reference point A;
/// * yaw inertia `j_g` (kg m^2) about the CG, finite and > 0.
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// use hydrobody::RigidBody;
/// let body = RigidBody::new(6.0e6, 1.5, 0.2, 2.166e9)?;
/// // J_A = J_G + m (x_G^2 + y_G^2)
/// assert_relative_eq!(body.j_a(), 2.166e9 + 6.0e6 * (1.5f64.powi(2) + 0.2f64.powi(2)));
/// # Ok::<(), hydrobody::Error>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RigidBodyParameters", into = "RigidBodyParameters")]
pub struct RigidBody {
    mass: f64,
    x_g: f64,
    y_g: f64,
    j_g: f64,
}

/// The parameters of a [`RigidBody`] as a user writes them (a scenario's
/// `[body]` table), before validation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidBodyParameters {
    /// Mass `m` (kg), > 0.
    pub mass: f64,
    /// Longitudinal position of the CG from A, `x_G` (m); 0 when not given.
    #[serde(default)]
    pub x_g: f64,
    /// Transverse position of the CG from A, `y_G` (m); 0 when not given.
    #[serde(default)]
    pub y_g: f64,
    /// Yaw inertia about the CG, `J_G` (kg m^2), > 0.
    pub j_g: f64,
}

crate::record::parameter_record! {
    RigidBody, RigidBodyParameters,
    validate |p| Self::new(p.mass, p.x_g, p.y_g, p.j_g),
    record |m| Self { mass: m.mass, x_g: m.x_g, y_g: m.y_g, j_g: m.j_g },
}

impl RigidBody {
    /// A body of mass `mass` (kg) with its CG at `(x_g, y_g)` (m, body axes) and
    /// yaw inertia `j_g` (kg m^2) about the CG.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`](crate::Error::InvalidParameter) when `mass` or
    /// `j_g` is not finite and > 0, or `x_g`, `y_g` is not finite.
    pub fn new(mass: f64, x_g: f64, y_g: f64, j_g: f64) -> Result<Self> {
        Ok(Self {
            mass: positive("mass", mass)?,
            x_g: finite("x_g", x_g)?,
            y_g: finite("y_g", y_g)?,
            j_g: positive("j_g", j_g)?,
        })
    }

    /// Mass `m` (kg).
    #[must_use]
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Longitudinal position of the CG, `x_G` (m, body axes).
    #[must_use]
    pub fn x_g(&self) -> f64 {
        self.x_g
    }

    /// Transverse position of the CG, `y_G` (m, body axes).
    #[must_use]
    pub fn y_g(&self) -> f64 {
        self.y_g
    }

    /// Yaw inertia about the CG, `J_G` (kg m^2).
    #[must_use]
    pub fn j_g(&self) -> f64 {
        self.j_g
    }

    /// Yaw inertia about the reference point A: `J_A = J_G + m (x_G^2 + y_G^2)` (kg m^2).
    #[must_use]
    pub fn j_a(&self) -> f64 {
        self.j_g + self.mass * (self.x_g * self.x_g + self.y_g * self.y_g)
    }

    /// The rigid-body mass matrix about A (docs/src/physics.md, "Parameters"):
    ///
    /// ```text
    /// M_RB = [[ m,      0,     -m y_G ],
    ///         [ 0,      m,      m x_G ],
    ///         [-m y_G,  m x_G,  J_A   ]]
    /// ```
    #[must_use]
    pub fn mass_matrix(&self) -> Matrix3<f64> {
        let m = self.mass;
        Matrix3::new(
            m,
            0.0,
            -m * self.y_g,
            0.0,
            m,
            m * self.x_g,
            -m * self.y_g,
            m * self.x_g,
            self.j_a(),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::frame::shift_mass_matrix;
    use approx::assert_relative_eq;

    #[test]
    fn a_body_gives_back_what_it_was_built_from() {
        let b = RigidBody::new(5.0e3, 1.2, -0.3, 8.0e3).unwrap();
        assert_eq!(
            (b.mass(), b.x_g(), b.y_g(), b.j_g()),
            (5.0e3, 1.2, -0.3, 8.0e3)
        );
        // J_A = J_G + m (x_g^2 + y_g^2), by the parallel-axis theorem.
        assert_relative_eq!(b.j_a(), 8.0e3 + 5.0e3 * (1.44 + 0.09), max_relative = 1e-15);
    }

    #[test]
    fn mass_matrix_is_the_cg_matrix_shifted_to_a() {
        // docs/src/physics.md: M_RB = H^T diag(m, m, J_G) H with C = CG.
        let b = RigidBody::new(6.0e6, 1.5, 0.2, 2.166e9).unwrap();
        let about_cg = Matrix3::from_diagonal(&nalgebra::Vector3::new(6.0e6, 6.0e6, 2.166e9));
        let shifted = shift_mass_matrix(&about_cg, 1.5, 0.2);
        assert_relative_eq!(b.mass_matrix(), shifted, max_relative = 1e-15);
    }

    #[test]
    fn rejects_non_physical_parameters_naming_the_field() {
        for (args, field) in [
            ((0.0, 0.0, 0.0, 1.0), "mass"),
            ((f64::NAN, 0.0, 0.0, 1.0), "mass"),
            ((1.0, f64::INFINITY, 0.0, 1.0), "x_g"),
            ((1.0, 0.0, f64::NAN, 1.0), "y_g"),
            ((1.0, 0.0, 0.0, -1.0), "j_g"),
        ] {
            let e = RigidBody::new(args.0, args.1, args.2, args.3).unwrap_err();
            assert!(e.to_string().starts_with(field), "{e}");
        }
    }
}
