//! A uniform current: the water moving at a velocity `V_c` (m/s) in the
//! inertial axes, the same everywhere, constant or a function of time.
//!
//! The direction is the one the water flows **toward** (the oceanographic
//! convention; wind is given by where it comes from, see
//! [`Wind`](crate::forces::Wind)). The hydrodynamic forces and the
//! added-mass terms of a vessel in a current see the velocity relative to
//! the water (see [`Vessel::with_current`](crate::Vessel::with_current)):
//!
//! ```text
//! nu_c = (B(phi)^T V_c, 0),   nu_r = nu - nu_c
//! nudot_c = (r v_c, -r u_c, 0) + (B(phi)^T Vdot_c, 0)
//! ```

use std::fmt;
use std::sync::Arc;

use nalgebra::Vector3;

use crate::body::frame::sin_cos;
use crate::error::{finite, Error, Result};

/// The fastest current accepted (m/s): faster than any tidal race (the
/// fastest known, Saltstraumen, runs at about 10 m/s).
pub const MAX_CURRENT_SPEED: f64 = 20.0;

/// A user's current: `t -> (V_c, Vdot_c)` (m/s, m/s^2), inertial axes.
pub type CurrentFn = Arc<dyn Fn(f64) -> ([f64; 2], [f64; 2]) + Send + Sync>;

/// A uniform current.
#[derive(Clone)]
pub enum Current {
    /// A constant velocity `(V_cx, V_cy)` (m/s), inertial axes.
    Constant([f64; 2]),
    /// A velocity that changes in time, with its rate: `t -> (V_c, Vdot_c)`.
    /// The rate must be the velocity's derivative (it enters the added-mass
    /// inertia); a velocity faster than [`MAX_CURRENT_SPEED`] or not
    /// finite stops a run as unstable.
    Function(CurrentFn),
}

impl fmt::Debug for Current {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Constant(v) => f.debug_tuple("Constant").field(v).finish(),
            Self::Function(_) => f.write_str("Function(..)"),
        }
    }
}

impl PartialEq for Current {
    /// Constants by value; two functions when they are the same one.
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Self::Constant(a), Self::Constant(b)) => a == b,
            (Self::Function(a), Self::Function(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl Current {
    /// A constant current of `speed` (m/s, >= 0) flowing toward `toward`
    /// (rad, measured in the inertial axes as the heading is).
    ///
    /// # Errors
    /// `speed` not finite, < 0 or above [`MAX_CURRENT_SPEED`]; `toward`
    /// not finite.
    pub fn toward(speed: f64, toward: f64) -> Result<Self> {
        let toward = finite("toward", toward)?;
        if !(0.0..=MAX_CURRENT_SPEED).contains(&speed) {
            return Err(Error::InvalidParameter {
                field: "speed".into(),
                value: speed,
                rule: "must be in [0, 20] m/s (hydrobody::environment::current::MAX_CURRENT_SPEED)",
            });
        }
        let (s, c) = toward.sin_cos();
        Ok(Self::Constant([speed * c, speed * s]))
    }

    /// A constant current of velocity `(v_x, v_y)` (m/s, inertial axes).
    ///
    /// # Errors
    /// A component not finite, or a speed above [`MAX_CURRENT_SPEED`].
    pub fn velocity(v_x: f64, v_y: f64) -> Result<Self> {
        let (v_x, v_y) = (finite("v_x", v_x)?, finite("v_y", v_y)?);
        let speed = v_x.hypot(v_y);
        if speed > MAX_CURRENT_SPEED {
            return Err(Error::InvalidParameter {
                field: "speed".into(),
                value: speed,
                rule: "must be at most 20 m/s (hydrobody::environment::current::MAX_CURRENT_SPEED)",
            });
        }
        Ok(Self::Constant([v_x, v_y]))
    }

    /// The velocity and its rate at `t`, inertial axes; NaN for a user's
    /// current beyond [`MAX_CURRENT_SPEED`] or not finite (the run stops).
    #[inline]
    #[must_use]
    pub fn at(&self, t: f64) -> ([f64; 2], [f64; 2]) {
        match self {
            Self::Constant(v) => (*v, [0.0, 0.0]),
            Self::Function(f) => {
                let (v, a) = f(t);
                let ok = v[0].hypot(v[1]) <= MAX_CURRENT_SPEED && a.iter().all(|x| x.is_finite());
                if ok {
                    (v, a)
                } else {
                    ([f64::NAN; 2], [f64::NAN; 2])
                }
            }
        }
    }

    /// `nu_c` and `nudot_c` in body axes at heading `phi` and yaw rate `r`
    /// (m/s, m/s^2; their yaw entries are 0).
    #[inline]
    #[must_use]
    pub fn in_body_axes(&self, t: f64, phi: f64, r: f64) -> (Vector3<f64>, Vector3<f64>) {
        let ([vx, vy], [ax, ay]) = self.at(t);
        let (s, c) = sin_cos(phi);
        let (u_c, v_c) = (c * vx + s * vy, -s * vx + c * vy);
        let (au, av) = (c * ax + s * ay, -s * ax + c * ay);
        (
            Vector3::new(u_c, v_c, 0.0),
            Vector3::new(r * v_c + au, -r * u_c + av, 0.0),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_current_toward_a_direction_has_its_components() {
        let c = Current::toward(2.0, std::f64::consts::FRAC_PI_2).unwrap();
        let ([vx, vy], a) = c.at(5.0);
        assert!(vx.abs() < 1e-15 && (vy - 2.0).abs() < 1e-15 && a == [0.0, 0.0]);
        // Seen from a ship heading the same way, it is all surge; turning at
        // r, its body components turn the other way: nudot_c = (r v_c, -r u_c).
        let (nu_c, dot) = c.in_body_axes(0.0, std::f64::consts::FRAC_PI_2, 0.1);
        assert!((nu_c.x - 2.0).abs() < 1e-15 && nu_c.y.abs() < 1e-15);
        assert!(dot.x.abs() < 1e-15 && (dot.y + 0.2).abs() < 1e-15);
    }

    #[test]
    fn currents_compare_by_value_or_by_identity_and_print_their_kind() {
        let f: CurrentFn = Arc::new(|_| ([0.1, 0.0], [0.0, 0.0]));
        let (a, b) = (Current::Function(f.clone()), Current::Function(f));
        let other = Current::Function(Arc::new(|_| ([0.1, 0.0], [0.0, 0.0])));
        assert_eq!(a, b);
        assert_ne!(a, other);
        assert_eq!(
            Current::velocity(0.1, 0.0).unwrap(),
            Current::Constant([0.1, 0.0])
        );
        assert_ne!(Current::Constant([0.1, 0.0]), Current::Constant([0.2, 0.0]));
        assert_ne!(Current::Constant([0.1, 0.0]), a);
        assert_eq!(format!("{a:?}"), "Function(..)");
        assert_eq!(
            format!("{:?}", Current::Constant([0.5, -1.0])),
            "Constant([0.5, -1.0])"
        );
        // The limit itself is allowed.
        assert!(Current::velocity(MAX_CURRENT_SPEED, 0.0).is_ok());
        assert!(Current::toward(MAX_CURRENT_SPEED, 1.0).is_ok());
    }

    #[test]
    fn currents_beyond_nature_are_refused() {
        assert_eq!(
            Current::toward(25.0, 0.0).unwrap_err().field(),
            Some("speed")
        );
        assert_eq!(
            Current::toward(-1.0, 0.0).unwrap_err().field(),
            Some("speed")
        );
        assert_eq!(
            Current::toward(1.0, f64::NAN).unwrap_err().field(),
            Some("toward")
        );
        assert_eq!(
            Current::velocity(15.0, 15.0).unwrap_err().field(),
            Some("speed")
        );
        assert_eq!(
            Current::velocity(f64::INFINITY, 0.0).unwrap_err().field(),
            Some("v_x")
        );
        let wild = Current::Function(Arc::new(|_| ([30.0, 0.0], [0.0, 0.0])));
        assert!(wild.at(0.0).0[0].is_nan());
    }
}
