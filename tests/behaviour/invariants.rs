//! The invariants held to independent values, not only to their constancy
//! (a constant would pass a constancy test): impulses and energies of
//! hand-worked states, and their known rates of change under a moment and
//! a spring. Also the public entry points a Rust user's own code calls:
//! `OdeSystem::rhs` of a vessel driven by `integrate`, `check_state`, and
//! the added-mass convention a vessel reports.

use approx::assert_relative_eq;
use hydrobody::forces::{BodyForce, Spring};
use hydrobody::ode::{integrate, OdeSystem, Options};
use hydrobody::{simulate, AddedMassTerms, State, Vessel};
use nalgebra::Vector3;

use crate::common;

/// A body with its CG off A both ways and a coupled added mass.
fn coupled() -> Vessel {
    common::vessel(
        [5.0e3, 1.2, -0.3, 8.0e3],
        [900.0, 120.0, -300.0, 4.0e3, 1.5e3, 6.0e3],
    )
}

#[test]
fn impulses_and_kinetic_energy_of_a_hand_worked_state() {
    let v = coupled();
    let s = State::from([3.0, -2.0, 0.5, 1.5, -0.4, 0.2]);
    let m = v.mass_matrix();
    let nu = Vector3::new(1.5, -0.4, 0.2);
    let p = m * nu;
    // By hand: P = B(phi) p (first two entries), H_O = h + x P_Y - y P_X.
    let (sn, c) = 0.5f64.sin_cos();
    let (px, py) = (c * p.x - sn * p.y, sn * p.x + c * p.y);
    let (gx, gy) = v.linear_impulse(&s);
    assert_relative_eq!(gx, px, max_relative = 1e-14);
    assert_relative_eq!(gy, py, max_relative = 1e-14);
    assert_relative_eq!(
        v.angular_impulse(&s),
        p.z + 3.0 * py - (-2.0) * px,
        max_relative = 1e-14
    );
    let t = 0.5 * nu.dot(&p);
    assert_relative_eq!(v.kinetic_energy(&s), t, max_relative = 1e-14);
    assert!(v.angular_impulse(&s) != 0.0 && t > 0.0);
}

#[test]
fn a_yaw_moment_changes_the_angular_impulse_at_its_rate() {
    // A constant body-axis moment N (no force): dH_O/dt = N, dP/dt = 0.
    let n = 250.0;
    let v = coupled().with_force(BodyForce::new(0.0, 0.0, n).unwrap());
    let s0 = State::from([1.0, 2.0, 0.3, 0.4, 0.1, -0.05]);
    let run = simulate(&v, s0, (0.0, 20.0), &Options::rk45(1e-11, 1e-13), &[]).unwrap();
    for (t, s) in run.t.iter().zip(&run.y) {
        let expected = v.angular_impulse(&s0) + n * t;
        assert!(
            (v.angular_impulse(s) - expected).abs() < 1e-7 * (1.0 + expected.abs()),
            "t {t}"
        );
        let (a, b) = (v.linear_impulse(s), v.linear_impulse(&s0));
        assert!((a.0 - b.0).abs() < 1e-7 && (a.1 - b.1).abs() < 1e-7);
    }
}

#[test]
fn a_spring_stores_half_k_stretch_squared_and_the_energy_is_their_sum() {
    let k = 40.0;
    let spring = Spring::new((2.0, 0.0), (30.0, 5.0), k, 10.0).unwrap();
    let v = coupled().with_force(spring);
    let s = State::from([0.0, 0.0, 0.0, 0.3, 0.0, 0.0]);
    // The point (2, 0) is at (2, 0) inertial: length |(28, 5)|, stretch l - 10.
    let stretch = 28f64.hypot(5.0) - 10.0;
    let expected_v = 0.5 * k * stretch * stretch;
    assert_relative_eq!(v.potential_energy(&s), expected_v, max_relative = 1e-14);
    assert_relative_eq!(
        v.energy(&s),
        v.kinetic_energy(&s) + expected_v,
        max_relative = 1e-14
    );
    // The spring does no work of its own: its power is not counted, and the
    // energy T + V of the free vessel on the spring is conserved.
    assert_eq!(v.power(0.0, &s), 0.0);
    let run = simulate(&v, s, (0.0, 30.0), &Options::rk45(1e-11, 1e-12), &[]).unwrap();
    // T = 1/2 M11 u^2 at the start (pure surge).
    let e0 = 0.5 * v.mass_matrix()[(0, 0)] * 0.3 * 0.3 + expected_v;
    let along = hydrobody::vessel::trajectory::energy_along(&v, &run);
    assert_eq!(along.len(), run.y.len());
    for e in along {
        assert!((e - e0).abs() < 1e-7 * e0, "{e} against {e0}");
    }
    // And it moved (the potential changed), so the check above had work to do.
    assert!((v.potential_energy(run.last().unwrap()) - expected_v).abs() > 1e-3 * expected_v);
}

#[test]
fn a_vessel_integrated_through_its_plain_rhs_follows_simulate() {
    // `integrate` calls OdeSystem::rhs as written (no fused arithmetic):
    // the same motion as `simulate`, to rounding.
    let v = hydrobody::vessel::reference::v1();
    let s0 = hydrobody::vessel::reference::w1_initial_state();
    let opts = Options::rk4(0.05);
    let plain = integrate(&v, (0.0, 100.0), s0, &opts, &[]).unwrap();
    let fused = simulate(&v, s0, (0.0, 100.0), &opts, &[]).unwrap();
    let (a, b) = (plain.last().unwrap(), fused.last().unwrap());
    assert!((a - b).abs().max() < 1e-9, "{a} vs {b}");
    assert!(a[0] > 100.0, "it moved: {a}");
    assert_eq!(v.rhs(0.0, &s0), v.derivative(0.0, &s0));
    assert_eq!(v.component_name(3), Some("u"));
}

#[test]
fn check_state_names_the_first_component_that_is_not_finite() {
    assert!(Vessel::check_state(&State::from([0.0, 1.0, 2.0, 3.0, 4.0, 5.0])).is_ok());
    for (i, bad) in [(0, f64::NAN), (3, f64::INFINITY), (5, f64::NEG_INFINITY)] {
        let mut s = State::zeros();
        s[i] = bad;
        if i < 5 {
            s[5] = f64::NAN;
        }
        let e = Vessel::check_state(&s).unwrap_err();
        assert!(e.to_string().starts_with(&format!("state[{i}] = ")), "{e}");
    }
}

#[test]
fn a_vessel_reports_the_added_mass_terms_it_was_given() {
    let v = coupled();
    assert_eq!(v.added_mass_terms(), AddedMassTerms::Full);
    for terms in [
        AddedMassTerms::Mmg,
        AddedMassTerms::None,
        AddedMassTerms::Taylor,
        AddedMassTerms::Full,
    ] {
        assert_eq!(
            v.clone()
                .with_added_mass_terms(terms)
                .unwrap()
                .added_mass_terms(),
            terms
        );
        assert_eq!(AddedMassTerms::from_name(terms.name()).unwrap(), terms);
    }
}
