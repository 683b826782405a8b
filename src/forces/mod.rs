//! Generalized forces `tau = (X, Y, N)` in body axes: force along x and y (N)
//! and moment about the reference point A (N m).
//!
//! Every model implements [`ForceModel`]: given the time and the state it
//! returns `tau`; a conservative model also gives its potential `V(q)`, with
//! `tau^c = B^T Q^c`, `Q^c = -dV/dq` (physics.md, "Generalized forces").
//! [`Force`] holds one model, built-in or user-defined; a
//! [`Vessel`](crate::Vessel) sums any number of them.

mod constant;
mod custom;
mod damping;
mod rudder;
mod spring;

use std::fmt;
use std::sync::Arc;

use nalgebra::Vector3;

pub use constant::{BodyForce, InertialForce};
pub use custom::FnForce;
pub use damping::{LinearDamping, QuadraticDamping};
pub use rudder::Rudder;
pub use spring::Spring;

use crate::state::State;

/// A generalized-force model: `tau(t, state)` in body axes.
pub trait ForceModel: Send + Sync + fmt::Debug {
    /// The generalized force `tau = (X, Y, N)` (N, N, N m), body axes, at time
    /// `t` (s) and state `(x, y, phi, u, v, r)`.
    fn force(&self, t: f64, state: &State) -> Vector3<f64>;

    /// The potential `V(q)` (J) of a conservative model, `None` otherwise.
    fn potential(&self, _state: &State) -> Option<f64> {
        None
    }

    /// Whether the model is conservative (its force is `-dV/dq` rotated to body
    /// axes). Its power is then not counted in
    /// [`Vessel::power`](crate::Vessel::power).
    fn is_conservative(&self) -> bool {
        false
    }
}

/// One force model of a vessel: a built-in, or any user [`ForceModel`].
#[derive(Debug, Clone)]
#[non_exhaustive]
pub enum Force {
    /// `tau = -D nu`.
    LinearDamping(LinearDamping),
    /// `tau_i = -d_i |nu_i| nu_i`.
    QuadraticDamping(QuadraticDamping),
    /// A constant force and moment in body axes (thrust, a steady rudder force).
    Body(BodyForce),
    /// A constant force fixed in inertial axes acting at a body point (wind,
    /// current drag, a tow).
    Inertial(InertialForce),
    /// A linear spring (mooring line) from a body point to a fixed anchor.
    Spring(Spring),
    /// A rudder (lifting fin) at a fixed angle.
    Rudder(Rudder),
    /// A user model (a Rust closure through [`FnForce`], or any type).
    Custom(Arc<dyn ForceModel>),
}

impl Force {
    /// Wraps a closure `f(t, state) -> tau` as a non-conservative force.
    pub fn from_fn<F>(f: F) -> Self
    where
        F: Fn(f64, &State) -> Vector3<f64> + Send + Sync + 'static,
    {
        Self::Custom(Arc::new(FnForce::new(f)))
    }

    fn model(&self) -> &dyn ForceModel {
        match self {
            Self::LinearDamping(m) => m,
            Self::QuadraticDamping(m) => m,
            Self::Body(m) => m,
            Self::Inertial(m) => m,
            Self::Spring(m) => m,
            Self::Rudder(m) => m,
            Self::Custom(m) => m.as_ref(),
        }
    }
}

impl ForceModel for Force {
    #[inline]
    fn force(&self, t: f64, state: &State) -> Vector3<f64> {
        // Static dispatch for the built-ins keeps the right-hand side inlined.
        match self {
            Self::LinearDamping(m) => m.force(t, state),
            Self::QuadraticDamping(m) => m.force(t, state),
            Self::Body(m) => m.force(t, state),
            Self::Inertial(m) => m.force(t, state),
            Self::Spring(m) => m.force(t, state),
            Self::Rudder(m) => m.force(t, state),
            Self::Custom(m) => m.force(t, state),
        }
    }
    fn potential(&self, state: &State) -> Option<f64> {
        self.model().potential(state)
    }
    fn is_conservative(&self) -> bool {
        self.model().is_conservative()
    }
}

/// Equality of the built-ins by value; two `Custom` forces are equal when they
/// are the same object.
impl PartialEq for Force {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Self::LinearDamping(a), Self::LinearDamping(b)) => a == b,
            (Self::QuadraticDamping(a), Self::QuadraticDamping(b)) => a == b,
            (Self::Body(a), Self::Body(b)) => a == b,
            (Self::Inertial(a), Self::Inertial(b)) => a == b,
            (Self::Spring(a), Self::Spring(b)) => a == b,
            (Self::Rudder(a), Self::Rudder(b)) => a == b,
            (Self::Custom(a), Self::Custom(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

macro_rules! impl_from {
    ($($t:ident => $v:ident),*) => {$(
        impl From<$t> for Force {
            fn from(m: $t) -> Self {
                Self::$v(m)
            }
        }
    )*};
}
impl_from!(LinearDamping => LinearDamping, QuadraticDamping => QuadraticDamping,
           BodyForce => Body, InertialForce => Inertial, Spring => Spring, Rudder => Rudder);

/// A force `f_body = (F_x, F_y)` (N, body axes) acting at the body point
/// `(x_p, y_p)` (m) as a generalized force about A:
/// `(F_x, F_y, x_p F_y - y_p F_x)` (physics.md, "Generalized forces").
#[inline]
#[must_use]
pub fn point_load(x_p: f64, y_p: f64, fx: f64, fy: f64) -> Vector3<f64> {
    Vector3::new(fx, fy, x_p * fy - y_p * fx)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_load_moment_is_the_cross_product() {
        // r x F for r = (2, 1), F = (3, -4): 2*(-4) - 1*3 = -11.
        assert_eq!(
            point_load(2.0, 1.0, 3.0, -4.0),
            Vector3::new(3.0, -4.0, -11.0)
        );
    }

    #[test]
    fn custom_forces_compare_by_identity() {
        let a = Force::from_fn(|_, _| Vector3::zeros());
        let b = Force::from_fn(|_, _| Vector3::zeros());
        assert_eq!(a, a.clone());
        assert_ne!(a, b);
        assert!(!a.is_conservative());
        assert_eq!(a.potential(&State::zeros()), None);
    }
}
