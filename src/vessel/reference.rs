//! Reference cases, shared by the examples, the benchmarks and the tests, so
//! that figures can be set side by side.

use nalgebra::Matrix3;

use crate::body::added_mass::AddedMass;
use crate::body::state::State;
use crate::body::RigidBody;
use crate::forces::{BodyForce, LinearDamping, QuadraticDamping};
use crate::vessel::Vessel;

/// The reference vessel "V1": a supply vessel about 76 m long.
///
/// | quantity | value |
/// | --- | --- |
/// | `m` | 6.0e6 kg |
/// | `x_G, y_G` | 1.5 m, 0.2 m |
/// | `J_G` | 2.166e9 kg m^2 |
/// | `m11, m22, m23, m33` (`m12 = m13 = 0`) | 3.0e5 kg, 4.8e6 kg, 9.12e6 kg m, 1.386e9 kg m^2 |
/// | linear damping `D` | `[[6.3e4, 0, 0], [0, 5.4e5, 1.0e6], [0, 1.0e6, 1.78e8]]` |
/// | quadratic surge damping | `X = -2.0e4 |u| u` |
/// | constant body force `(X, Y, N)` | (3.0e5 N, 2.0e4 N, 3.0e6 N m) |
///
/// With the constant force it settles into a steady turn.
#[must_use]
pub fn v1() -> Vessel {
    v1_with_thrust(3.0e5, 3.0e6).expect("V1's own thrust is finite")
}

/// V1 with its constant surge force `X` (N) and yaw moment `N` (N m) replaced
/// (the sway force stays 2.0e4 N): the parameters the batch workload W2 varies.
///
/// # Errors
/// `x` or `n` not finite.
pub fn v1_with_thrust(x: f64, n: f64) -> crate::error::Result<Vessel> {
    let body = RigidBody::new(6.0e6, 1.5, 0.2, 2.166e9).expect("V1 body is valid");
    let added = AddedMass::symmetric_body(3.0e5, 4.8e6, 9.12e6, 1.386e9).expect("V1 added mass");
    let d = Matrix3::new(6.3e4, 0.0, 0.0, 0.0, 5.4e5, 1.0e6, 0.0, 1.0e6, 1.78e8);
    crate::error::finite("x", x)?;
    crate::error::finite("n", n)?;
    let thrust = BodyForce::new(x, 2.0e4, n)?;
    Ok(Vessel::new(body, added)
        .expect("V1 mass matrix is positive definite")
        .with_force(LinearDamping::new(d).expect("finite"))
        .with_force(QuadraticDamping::new(2.0e4, 0.0, 0.0).expect("valid"))
        .with_force(thrust))
}

/// The initial state of workload W1: at rest at the origin, heading 0,
/// surging at 2 m/s.
#[must_use]
pub fn w1_initial_state() -> State {
    State::from([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
}

/// The span of workload W1 (s).
pub const W1_SPAN: (f64, f64) = (0.0, 600.0);

/// `n` trajectories of workload W2's shape without numpy: V1 with thrust
/// `X` in [1e5, 5e5] N, yaw moment `N` in [-5e6, 5e6] N m and initial surge
/// in [0, 3] m/s (at rest otherwise), spread by a fixed low-discrepancy
/// (golden-ratio) sequence instead of W2's `default_rng(42)` draws. For Rust
/// benchmarks and examples.
#[must_use]
pub fn w2_spread(n: usize) -> (Vec<Vessel>, Vec<State>) {
    let golden = [
        0.754_877_666_246_693,
        0.569_840_290_998_053,
        0.430_159_709_001_947,
    ];
    let frac = |i: usize, a: f64| (0.5 + a * i as f64).fract();
    let vessels = (0..n)
        .map(|i| {
            v1_with_thrust(
                1e5 + 4e5 * frac(i, golden[0]),
                -5e6 + 1e7 * frac(i, golden[1]),
            )
            .expect("finite thrust")
        })
        .collect();
    let states = (0..n)
        .map(|i| State::from([0.0, 0.0, 0.0, 3.0 * frac(i, golden[2]), 0.0, 0.0]))
        .collect();
    (vessels, states)
}

#[cfg(test)]
mod tests {
    use crate::body::state::State;

    /// W2's spread stays inside its documented ranges, starts mid-range
    /// (`frac(0.5 + 0 a) = 0.5`), and covers each quarter of every range in
    /// 64 members (a low-discrepancy sequence). The thrust is read back from
    /// the generalized force at rest, where the damping is zero.
    #[test]
    fn w2_spread_fills_its_ranges() {
        let (vessels, states) = super::w2_spread(64);
        assert_eq!((vessels.len(), states.len()), (64, 64));
        let mut bins = [[false; 4]; 3];
        for (i, (vessel, state)) in vessels.iter().zip(&states).enumerate() {
            let tau = vessel.generalized_force(0.0, &State::from([0.0; 6]));
            let (x, y, n, u) = (tau[0], tau[1], tau[2], state[3]);
            assert_eq!(y, 2.0e4, "member {i}: V1's sway force");
            assert!((1e5..=5e5).contains(&x), "member {i}: X = {x}");
            assert!((-5e6..=5e6).contains(&n), "member {i}: N = {n}");
            assert!((0.0..=3.0).contains(&u), "member {i}: u0 = {u}");
            assert_eq!(&state.as_slice()[..3], &[0.0; 3]);
            assert_eq!(&state.as_slice()[4..], &[0.0; 2]);
            if i == 0 {
                assert_eq!((x, n, u), (3e5, 0.0, 1.5), "the first member is mid-range");
            }
            let unit = [(x - 1e5) / 4e5, (n + 5e6) / 1e7, u / 3.0];
            for (bin, f) in bins.iter_mut().zip(unit) {
                bin[((4.0 * f) as usize).min(3)] = true;
            }
        }
        assert_eq!(bins, [[true; 4]; 3], "every quarter of every range is hit");
    }

    #[test]
    fn non_finite_thrust_is_an_error_not_a_panic() {
        let e = super::v1_with_thrust(f64::NAN, 0.0).unwrap_err();
        assert!(e.to_string().starts_with("x = NaN"), "{e}");
        assert!(super::v1_with_thrust(1e5, f64::INFINITY).is_err());
    }
}
