//! Frames and their transforms: the rotation `B(phi)`, body <-> inertial
//! for vectors and matrices, the kinematics `qdot = B(phi) nu`, and the
//! reference-point shift `H`.
//!
//! Conventions (docs/src/physics.md, "Frames, coordinates, state"): the inertial frame
//! O-XY is right-handed with Z out of the plane; the heading `phi` (rad) is
//! positive counter-clockwise about Z. Generalized coordinates
//! `q = (x, y, phi)`, body velocities `nu = (u, v, r)`. For NED users
//! (X north, Y east, Z down, heading clockwise seen from above) the equations
//! are the same; only the picture is mirrored.

use nalgebra::{Matrix3, Vector3};

use crate::body::state::State;

/// `(sin phi, cos phi)` with one shared argument reduction (fdlibm's
/// algorithm, within 1 ulp): the right-hand side's one transcendental.
#[inline(always)]
#[must_use]
pub fn sin_cos(phi: f64) -> (f64, f64) {
    crate::numeric::trig::sin_cos(phi)
}

/// The rotation `B(phi) = [[c, -s, 0], [s, c, 0], [0, 0, 1]]` with `c = cos phi`,
/// `s = sin phi` (docs/src/physics.md, "Frames, coordinates, state"). It maps body components to inertial
/// components: `v_inertial = B(phi) v_body`. `phi` in rad.
///
/// # Example
/// ```
/// use approx::assert_relative_eq;
/// let b = hydrobody::body::frame::rotation(std::f64::consts::FRAC_PI_2);
/// // Body x points along inertial Y after a quarter turn.
/// let x_body = nalgebra::Vector3::new(1.0, 0.0, 0.0);
/// assert_relative_eq!(b * x_body, nalgebra::Vector3::new(0.0, 1.0, 0.0), epsilon = 1e-15);
/// ```
#[must_use]
pub fn rotation(phi: f64) -> Matrix3<f64> {
    let (s, c) = sin_cos(phi);
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Body components to inertial components: `B(phi) v` (velocities in m/s and
/// rad/s, forces in N and N m). The third component (yaw) is unchanged.
#[inline(always)]
#[must_use]
pub fn body_to_inertial(phi: f64, v: &Vector3<f64>) -> Vector3<f64> {
    let (s, c) = sin_cos(phi);
    Vector3::new(c * v.x - s * v.y, s * v.x + c * v.y, v.z)
}

/// Inertial components to body components: `B(phi)^T v`.
#[inline]
#[must_use]
pub fn inertial_to_body(phi: f64, v: &Vector3<f64>) -> Vector3<f64> {
    let (s, c) = sin_cos(phi);
    Vector3::new(c * v.x + s * v.y, -s * v.x + c * v.y, v.z)
}

/// A 3x3 matrix of the body frame seen in inertial coordinates:
/// `B(phi) M B(phi)^T` (docs/src/physics.md, "Equations of motion": `M_q = B M B^T`).
#[must_use]
pub fn matrix_to_inertial(phi: f64, m: &Matrix3<f64>) -> Matrix3<f64> {
    let b = rotation(phi);
    b * m * b.transpose()
}

/// The inverse of [`matrix_to_inertial`]: `B(phi)^T M_q B(phi)`.
#[must_use]
pub fn matrix_to_body(phi: f64, m: &Matrix3<f64>) -> Matrix3<f64> {
    let b = rotation(phi);
    b.transpose() * m * b
}

/// The kinematics `qdot = B(phi) nu`: `xdot = u c - v s`, `ydot = u s + v c`,
/// `phidot = r` (m/s, m/s, rad/s).
#[inline(always)]
#[must_use]
pub fn kinematics(phi: f64, nu: &Vector3<f64>) -> Vector3<f64> {
    body_to_inertial(phi, nu)
}

/// A state `(x, y, phi, u, v, r)` (body velocities) converted to
/// `(x, y, phi, xdot, ydot, phidot)` (inertial velocities), by `qdot = B nu`.
#[must_use]
pub fn state_to_inertial(state: &State) -> State {
    let qdot = kinematics(state[2], &Vector3::new(state[3], state[4], state[5]));
    State::from([state[0], state[1], state[2], qdot.x, qdot.y, qdot.z])
}

/// A state `(x, y, phi, xdot, ydot, phidot)` converted to `(x, y, phi, u, v, r)`,
/// by `nu = B^T qdot`. The inverse of [`state_to_inertial`].
#[must_use]
pub fn state_to_body(inertial: &State) -> State {
    let nu = inertial_to_body(
        inertial[2],
        &Vector3::new(inertial[3], inertial[4], inertial[5]),
    );
    State::from([inertial[0], inertial[1], inertial[2], nu.x, nu.y, nu.z])
}

/// The reference-point shift matrix `H = [[1, 0, -y_c], [0, 1, x_c], [0, 0, 1]]`
/// for a point C at body coordinates `(x_c, y_c)` (m) (docs/src/physics.md, "Moving the
/// reference point"). It maps the velocity of A to the velocity of C:
/// `nu_C = H nu_A`.
#[must_use]
pub fn shift(x_c: f64, y_c: f64) -> Matrix3<f64> {
    Matrix3::new(1.0, 0.0, -y_c, 0.0, 1.0, x_c, 0.0, 0.0, 1.0)
}

/// A mass matrix known about point C at `(x_c, y_c)` moved to the reference
/// point A: `H^T M_C H` (same units as `m_c`: kg, kg m, kg m^2).
#[must_use]
pub fn shift_mass_matrix(m_c: &Matrix3<f64>, x_c: f64, y_c: f64) -> Matrix3<f64> {
    let h = shift(x_c, y_c);
    h.transpose() * m_c * h
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn rotation_is_orthogonal_with_unit_determinant() {
        for k in 0..50 {
            let phi = -7.0 + 0.3 * f64::from(k);
            let b = rotation(phi);
            assert_relative_eq!(b * b.transpose(), Matrix3::identity(), epsilon = 1e-15);
            assert_relative_eq!(b.determinant(), 1.0, epsilon = 1e-15);
        }
    }

    #[test]
    fn vector_and_matrix_round_trips_are_identities() {
        let v = Vector3::new(1.5, -2.0, 0.3);
        let m = Matrix3::new(3.0, 0.1, 0.2, 0.1, 4.0, 0.5, 0.2, 0.5, 6.0);
        for phi in [-3.0, -0.4, 0.0, 0.7, 2.5, 10.0] {
            assert_relative_eq!(
                inertial_to_body(phi, &body_to_inertial(phi, &v)),
                v,
                epsilon = 1e-14
            );
            assert_relative_eq!(
                body_to_inertial(phi, &v),
                rotation(phi) * v,
                epsilon = 1e-15
            );
            assert_relative_eq!(
                matrix_to_body(phi, &matrix_to_inertial(phi, &m)),
                m,
                epsilon = 1e-13
            );
            let s = State::from([1.0, 2.0, phi, 0.5, -0.2, 0.05]);
            assert_relative_eq!(state_to_body(&state_to_inertial(&s)), s, epsilon = 1e-15);
        }
    }

    #[test]
    fn inertial_matrix_of_symmetric_added_mass_matches_physics_md() {
        // docs/src/physics.md, "Rotated to the inertial frame": the closed form.
        let (m11, m22, m23, m33) = (2.0, 5.0, 0.7, 3.0);
        let m = Matrix3::new(m11, 0.0, 0.0, 0.0, m22, m23, 0.0, m23, m33);
        let phi: f64 = 0.6;
        let (s, c) = sin_cos(phi);
        let expected = Matrix3::new(
            m11 * c * c + m22 * s * s,
            (m11 - m22) * s * c,
            -m23 * s,
            (m11 - m22) * s * c,
            m11 * s * s + m22 * c * c,
            m23 * c,
            -m23 * s,
            m23 * c,
            m33,
        );
        assert_relative_eq!(matrix_to_inertial(phi, &m), expected, epsilon = 1e-14);
    }

    #[test]
    fn shift_maps_velocity_of_a_to_velocity_of_c() {
        // Velocity of a point at (x_c, y_c) of a body moving with (u, v, r):
        // (u - r y_c, v + r x_c, r), the rigid-body velocity field.
        let (xc, yc) = (1.2, -0.4);
        let nu = Vector3::new(0.3, 0.1, 0.5);
        let expected = Vector3::new(nu.x - nu.z * yc, nu.y + nu.z * xc, nu.z);
        assert_relative_eq!(shift(xc, yc) * nu, expected, epsilon = 1e-15);
    }
}
