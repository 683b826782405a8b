//! User-defined forces from Rust closures.

use std::fmt;

use nalgebra::Vector3;

use super::ForceModel;
use crate::body::state::State;

/// A non-conservative force from a closure `f(t, state) -> (X, Y, N)` in body
/// axes (N, N, N m). Use it for controllers, thrust maps, rudder models, waves.
///
/// A closure that returns a non-finite value stops an integration with the
/// `Unstable` status; it is never returned as a result.
pub struct FnForce<F> {
    f: F,
    in_water: bool,
}

impl<F> FnForce<F>
where
    F: Fn(f64, &State) -> Vector3<f64> + Send + Sync,
{
    /// Wraps `f`; in a current it is given the state over ground.
    pub fn new(f: F) -> Self {
        Self { f, in_water: false }
    }

    /// Wraps `f` as a hydrodynamic force: in a current it is given the
    /// state with the velocity relative to the water (see
    /// [`ForceModel::sees_water`]).
    pub fn in_water(f: F) -> Self {
        Self { f, in_water: true }
    }
}

impl<F> fmt::Debug for FnForce<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("FnForce(<closure>)")
    }
}

impl<F> ForceModel for FnForce<F>
where
    F: Fn(f64, &State) -> Vector3<f64> + Send + Sync,
{
    #[inline]
    fn force(&self, t: f64, state: &State) -> Vector3<f64> {
        (self.f)(t, state)
    }
    fn sees_water(&self) -> bool {
        self.in_water
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closure is called with the time and state as given; `new` and
    /// `in_water` differ only in what a current hands it.
    #[test]
    fn a_closure_force_is_the_closure() {
        let over_ground = FnForce::new(|t, s: &State| Vector3::new(t, s[3], -s[5]));
        let state = State::from([0.0, 0.0, 0.0, 3.0, 0.0, 4.0]);
        assert_eq!(over_ground.force(2.0, &state), Vector3::new(2.0, 3.0, -4.0));
        assert!(!over_ground.sees_water());
        let in_water = FnForce::in_water(|_, s: &State| Vector3::new(s[4], 0.0, 0.0));
        assert!(in_water.sees_water());
        assert_eq!(format!("{over_ground:?}"), "FnForce(<closure>)");
    }
}
