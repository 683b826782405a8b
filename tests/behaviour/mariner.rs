//! The Mariner preset (an Abkowitz model with a non-symmetric mass matrix)
//! held to an independent re-derivation: the equations of Fossen's Marine
//! Systems Simulator (`mariner.m`, after Chislett & Strom-Tejsen 1965)
//! written out here from the source's own table, in the source's
//! convention (state perturbed about U_0, rudder positive to port, the
//! mass matrix solved by hand), against the kernel's vessel and ship.

use crate::common::sampler;

use hydrobody::marine::actuator::Actuator;
use hydrobody::marine::command::{Command, ShipState};
use hydrobody::marine::presets::{
    mariner, MARINER_MAX_RUDDER, MARINER_NOMINAL_SPEED, MARINER_RUDDER_RATE,
};
use hydrobody::marine::ship::{Ship, Steered};
use hydrobody::{AddedMassTerms, State};

/// `mariner.m`'s state derivative `(udot, vdot, rdot, xdot, ydot, psidot)`
/// for its state `(u - U_0, v, r, x, y, psi)` and rudder `delta` (rad,
/// positive to port), at `U_0` = 7.7175 m/s: the source's formulas, with
/// its coefficient table typed in again.
fn mss_mariner(x: [f64; 6], delta: f64) -> [f64; 6] {
    let l = 160.93;
    let u0 = 7.7175;
    let big_u = ((u0 + x[0]).powi(2) + x[1].powi(2)).sqrt();
    let (u, v, r, psi) = (x[0] / big_u, x[1] / big_u, x[2] * l / big_u, x[5]);
    let e = 1e-5;
    let (m, iz, xg) = (798.0 * e, 39.2 * e, -0.023);
    let (xudot, yvdot, nvdot, yrdot, nrdot) =
        (-42.0 * e, -748.0 * e, 4.646 * e, -9.354 * e, -43.8 * e);
    let (xu, xuu, xuuu, xvv, xrr, xdd, xudd, xrv, xvd, xuvd) = (
        -184.0 * e,
        -110.0 * e,
        -215.0 * e,
        -899.0 * e,
        18.0 * e,
        -95.0 * e,
        -190.0 * e,
        798.0 * e,
        93.0 * e,
        93.0 * e,
    );
    // Y and N have the same fifteen terms (`terms` below), in this order:
    // v, r, v^3, v^2 r, v u, r u, d, d^3, u d, u^2 d, v d^2, v^2 d, 1, u, u^2.
    let y_coef = [
        -1160.0 * e,
        -499.0 * e,
        -8078.0 * e,
        15356.0 * e,
        -1160.0 * e,
        -499.0 * e,
        278.0 * e,
        -90.0 * e,
        556.0 * e,
        278.0 * e,
        -4.0 * e,
        1190.0 * e,
        -4.0 * e,
        -8.0 * e,
        -4.0 * e,
    ];
    let n_coef = [
        -264.0 * e,
        -166.0 * e,
        1636.0 * e,
        -5483.0 * e,
        -264.0 * e,
        -166.0 * e,
        -139.0 * e,
        45.0 * e,
        -278.0 * e,
        -139.0 * e,
        13.0 * e,
        -489.0 * e,
        3.0 * e,
        6.0 * e,
        3.0 * e,
    ];
    let m11 = m - xudot;
    let m22 = m - yvdot;
    let m23 = m * xg - yrdot;
    let m32 = m * xg - nvdot;
    let m33 = iz - nrdot;
    let d = delta;
    let fx = xu * u
        + xuu * u * u
        + xuuu * u * u * u
        + xvv * v * v
        + xrr * r * r
        + xrv * r * v
        + xdd * d * d
        + xudd * u * d * d
        + xvd * v * d
        + xuvd * u * v * d;
    let terms = [
        v,
        r,
        v * v * v,
        v * v * r,
        v * u,
        r * u,
        d,
        d * d * d,
        u * d,
        u * u * d,
        v * d * d,
        v * v * d,
        1.0,
        u,
        u * u,
    ];
    let sum = |c: [f64; 15]| c.iter().zip(terms).map(|(c, t)| c * t).sum::<f64>();
    let (fy, fn_) = (sum(y_coef), sum(n_coef));
    let det = m22 * m33 - m23 * m32;
    [
        fx * (big_u * big_u / l) / m11,
        -(-m33 * fy + m23 * fn_) * (big_u * big_u / l) / det,
        (-m32 * fy + m22 * fn_) * (big_u * big_u / (l * l)) / det,
        (psi.cos() * (u0 / big_u + u) - psi.sin() * v) * big_u,
        (psi.sin() * (u0 / big_u + u) + psi.cos() * v) * big_u,
        r * (big_u / l),
    ]
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-12 * scale
}

#[test]
fn the_mariner_is_the_marine_systems_simulators_equations() {
    let vessel = mariner().unwrap();
    assert_eq!(vessel.added_mass_terms(), AddedMassTerms::Taylor);
    assert!(!vessel.added_mass().is_symmetric());
    let gear = Actuator::steering_gear(MARINER_MAX_RUDDER, MARINER_RUDDER_RATE, 0.0).unwrap();
    let shaft = Actuator::shaft(2.0, 1.0, 0.0).unwrap();
    let ship = Ship::new(&vessel, gear, shaft).unwrap();
    assert!(matches!(ship.model(), Steered::Abkowitz(_)));
    let mut next = sampler(0x9e37_79b9_7f4a_7c15);
    for _ in 0..200 {
        let (du, v, r) = (2.0 * next(), 1.5 * next(), 0.02 * next());
        let (x, y, psi) = (500.0 * next(), 500.0 * next(), 3.0 * next());
        let delta = 0.6 * next();
        // The source's rudder is positive to port, this library's to starboard.
        let want = mss_mariner([du, v, r, x, y, psi], -delta);
        let u = MARINER_NOMINAL_SPEED + du;
        // The ship, its rudder held where it is.
        let mut s = ShipState::zeros();
        s.fixed_rows_mut::<6>(0)
            .copy_from(&State::from([x, y, psi, u, v, r]));
        s[6] = delta;
        s[7] = Steered::NOMINAL_PROPELLER;
        let ship = ship
            .clone()
            .with_rudder_command(Command::Constant(delta))
            .unwrap();
        let d = ship.derivative(0.0, &s);
        let got = [d[3], d[4], d[5], d[0], d[1], d[2]];
        let acc = want[..3].iter().fold(0.0f64, |a, w| a.max(w.abs()));
        for i in 0..6 {
            let scale = if i < 3 { acc } else { u.abs() + v.abs() };
            assert!(
                close(got[i], want[i], scale),
                "{i}: {} vs {}",
                got[i],
                want[i]
            );
        }
        assert_eq!((d[6], d[7]), (0.0, 0.0), "the controls held");
        // And the plain vessel with its rudder there.
        let v_d = hydrobody::marine::trials::with_rudder(&vessel, delta)
            .unwrap()
            .derivative(0.0, &State::from([x, y, psi, u, v, r]));
        for i in 0..3 {
            assert!(
                close(v_d[3 + i], want[i], acc),
                "{i}: {} vs {}",
                v_d[3 + i],
                want[i]
            );
        }
    }
}

#[test]
fn at_its_nominal_speed_the_mariner_holds_its_speed_and_feels_its_propellers_asymmetry() {
    let vessel = mariner().unwrap();
    let d = vessel.derivative(
        0.0,
        &State::from([0.0, 0.0, 0.0, MARINER_NOMINAL_SPEED, 0.0, 0.0]),
    );
    // No X term without du', v', r' or delta: no surge acceleration.
    assert_eq!(d[3], 0.0);
    // Y'_0 = -4e-5, N'_0 = 3e-5: the single screw's side force, solved
    // here through the fitted mass matrix.
    let e = 1e-5;
    let (m22, m23, m32, m33) = (
        798.0 * e + 748.0 * e,
        798.0 * e * -0.023 + 9.354 * e,
        798.0 * e * -0.023 - 4.646 * e,
        39.2 * e + 43.8 * e,
    );
    let (fy, fn_) = (-4.0 * e, 3.0 * e);
    let det = m22 * m33 - m23 * m32;
    let (u, l) = (MARINER_NOMINAL_SPEED, 160.93);
    let vdot = (m33 * fy - m23 * fn_) / det * u * u / l;
    let rdot = (m22 * fn_ - m32 * fy) / det * u * u / (l * l);
    assert!((d[4] - vdot).abs() < 1e-13 * vdot.abs());
    assert!((d[5] - rdot).abs() < 1e-13 * rdot.abs());
}

#[test]
fn the_mariner_turns_to_starboard_for_a_starboard_rudder_and_runs_the_trials() {
    use hydrobody::marine::trials::{turning_circle, zigzag};
    let vessel = mariner().unwrap();
    let u = MARINER_NOMINAL_SPEED;
    let turn = turning_circle(
        &vessel,
        u,
        35f64.to_radians(),
        Some(MARINER_RUDDER_RATE),
        3000.0,
    )
    .unwrap();
    let last = turn.trajectory.last().unwrap();
    assert!(last[5] > 0.0 && last[2] > 0.0, "a starboard turn: r > 0");
    // Its figures in lengths: a tactical diameter of the order of the steady
    // one, and a turn of a few lengths (plausibility, not a published value).
    let l = 160.93;
    assert!(turn.tactical_diameter > turn.steady_diameter * 0.9);
    let d_over_l = turn.steady_diameter / l;
    assert!((1.0..10.0).contains(&d_over_l), "D/L = {d_over_l}");
    let deg = 10f64.to_radians();
    let z = zigzag(&vessel, u, deg, deg, true, 4, Some(MARINER_RUDDER_RATE)).unwrap();
    assert!(z.overshoots.len() >= 2, "{:?}", z.overshoots);
}

#[test]
fn the_mariner_ship_in_a_current_feels_only_the_motion_through_the_water() {
    // Galilean invariance in a constant current: the ship (its Abkowitz
    // force added to the vessel's right-hand side at the rudder state) moving
    // at nu_r through the water accelerates through it as in still water;
    // over ground the body axes turn under the current: nudot = nudot_r +
    // (r v_c, -r u_c, 0), (u_c, v_c) the current in body axes.
    use hydrobody::environment::current::Current;
    let gear = Actuator::steering_gear(MARINER_MAX_RUDDER, MARINER_RUDDER_RATE, 0.0).unwrap();
    let shaft = Actuator::shaft(2.0, 1.0, 0.0).unwrap();
    let (vx, vy) = (0.8, -0.5);
    let still = Ship::new(&mariner().unwrap(), gear, shaft).unwrap();
    let moving = Ship::new(
        &mariner()
            .unwrap()
            .with_current(Current::velocity(vx, vy).unwrap()),
        gear,
        shaft,
    )
    .unwrap();
    let mut next = sampler(0x00c0_ffee_0000_0003);
    for _ in 0..50 {
        let (phi, r) = (3.0 * next(), 0.01 * next());
        let (u_r, v_r) = (MARINER_NOMINAL_SPEED + next(), 0.5 * next());
        let (s, c) = phi.sin_cos();
        let (u_c, v_c) = (c * vx + s * vy, -s * vx + c * vy);
        let delta = 0.5 * next();
        let mut water = ShipState::zeros();
        water
            .fixed_rows_mut::<6>(0)
            .copy_from(&State::from([0.0, 0.0, phi, u_r, v_r, r]));
        water[6] = delta;
        water[7] = Steered::NOMINAL_PROPELLER;
        let mut ground = water;
        ground[3] += u_c;
        ground[4] += v_c;
        let a = still.derivative(0.0, &water);
        let b = moving.derivative(0.0, &ground);
        let want = [a[3] + r * v_c, a[4] - r * u_c, a[5]];
        for i in 0..3 {
            assert!(
                (b[3 + i] - want[i]).abs() < 1e-12 * (1.0 + want[i].abs()),
                "{i}: {} vs {}",
                b[3 + i],
                want[i]
            );
        }
    }
}
