use super::*;
use crate::body::state::State;
use crate::marine::actuator::Actuator;
use crate::marine::command::{Autopilot, Command, Interpolation, Schedule, ZigZag};
use crate::marine::presets::{kvlcc2, kvlcc2_service_speed};
use crate::marine::ship::simulate_ship;
use crate::numeric::mul_add::Fused;
use crate::ode::Method;

/// `i`-th of a spread of KVLCC2 models under every kind of command:
/// turns held at a constant angle, zig-zags, linear and stepped rudder
/// schedules, autopilots, propeller schedules; gears with and without
/// a lag; and options by `method` that differ (step sizes or tolerances,
/// output times, dense output).
fn ship(method: Method, i: usize) -> (Ship, ShipState, (f64, f64), Options) {
    let deg = f64::to_radians;
    let frac = |a: f64| (0.5 + a * i as f64).fract();
    let lag = if i.is_multiple_of(3) {
        0.0
    } else {
        0.3 + frac(0.37)
    };
    let gear = Actuator::steering_gear(deg(35.0), deg(2.32 + 3.0 * frac(0.61)), lag).unwrap();
    let shaft = Actuator::shaft(
        40.0,
        0.5 + frac(0.29),
        if i.is_multiple_of(2) { 0.0 } else { 1.0 },
    )
    .unwrap();
    let mut ship = Ship::new(&kvlcc2(1.0).unwrap(), gear, shaft).unwrap();
    let angle = deg(35.0 * (2.0 * frac(0.754_877_666) - 1.0));
    let rudder = match i % 5 {
        0 => Command::Constant(angle),
        1 => Command::ZigZag(ZigZag::new(deg(10.0), deg(10.0), i.is_multiple_of(2)).unwrap()),
        2 => {
            let interpolation = if i.is_multiple_of(2) {
                Interpolation::Linear
            } else {
                Interpolation::Step
            };
            let times = vec![2.0, 7.5 + frac(0.43), 15.0];
            let values = vec![angle, -0.5 * angle, deg(5.0)];
            Command::Schedule(Schedule::new(times, values, interpolation).unwrap())
        }
        3 if lag > 0.0 => {
            Command::Autopilot(Autopilot::new(deg(20.0) * frac(0.3), 2.0, 10.0, 0.01).unwrap())
        }
        _ => Command::Constant(-angle),
    };
    ship = ship.with_rudder_command(rudder).unwrap();
    let n = ship.model().propeller_speed();
    if i % 4 == 1 {
        let propeller = Schedule::new(vec![3.0, 12.0], vec![n, 0.8 * n], Interpolation::Linear);
        ship = ship
            .with_propeller_command(Command::Schedule(propeller.unwrap()))
            .unwrap();
    }
    let u = kvlcc2_service_speed(1.0) * (0.9 + 0.2 * frac(0.43));
    let s0 = ship.state(&State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]));
    let mut options = Options {
        keep_steps: !i.is_multiple_of(7),
        dense_output: i % 8 == 3,
        ..match method {
            Method::Rk4 => Options::rk4([0.05, 0.1, 0.02][i % 3]),
            Method::Rk45 => {
                let tol = [1e-6, 1e-8, 1e-10][i % 3];
                Options::rk45(tol, tol)
            }
        }
    };
    if i % 6 == 5 {
        options.t_eval = Some(vec![0.0, 1.5, 9.25, 20.0]);
    }
    (ship, s0, (0.0, 20.0 + 10.0 * frac(0.17)), options)
}

/// The block's members for `runs` of the spread ([`ship`]).
fn members(runs: &[(Ship, ShipState, (f64, f64), Options)]) -> Vec<Member<'_>> {
    runs.iter()
        .map(|(ship, state0, span, options)| Member {
            ship,
            state0: *state0,
            span: *span,
            options,
        })
        .collect()
}

/// Every ship of the spread by `method` in lanes of width `L` with this
/// machine's arithmetic, against its solo run: the same trajectory,
/// events, counters, status and message, to the bit.
fn lanes_equal_solo_runs<const L: usize>(method: Method, m: usize) {
    let runs: Vec<_> = (0..m).map(|i| ship(method, i)).collect();
    let members = members(&runs);
    let out = if crate::numeric::mul_add::fused_available() {
        ship_lanes::<Fused, L>(&members, method)
    } else {
        ship_lanes::<Separate, L>(&members, method)
    };
    assert_eq!(out.len(), m);
    for (j, (got, (ship, s0, span, options))) in out.iter().zip(&runs).enumerate() {
        let solo = simulate_ship(ship, *s0, *span, options, &[]).unwrap();
        let got = got
            .as_ref()
            .unwrap_or_else(|| panic!("ship {j} left its lane"));
        assert_eq!(got.counts, solo.counts, "ship {j}, L = {L}");
        assert!(
            got == &solo,
            "ship {j}, L = {L}: another run than its solo run"
        );
        assert_eq!(solo.status, Status::Success, "ship {j}: {}", solo.message);
    }
}

#[test]
fn every_ship_in_a_lane_sails_as_its_solo_run_at_every_width_by_either_method() {
    for method in [Method::Rk4, Method::Rk45] {
        lanes_equal_solo_runs::<4>(method, 23);
        lanes_equal_solo_runs::<2>(method, 7);
        if crate::numeric::lanes::testing::eight_lanes_run() {
            lanes_equal_solo_runs::<8>(method, 37);
        }
    }
}

/// Through the block's entry point, RK4 and Dormand-Prince ships mixed:
/// where this processor has the lane copy (AVX and FMA, or aarch64) every
/// ship sails in a lane, as its solo run to the bit; elsewhere every ship
/// is left to its solo run.
#[test]
fn a_mixed_block_sails_every_ship_in_its_methods_lanes() {
    let runs: Vec<_> = (0..11)
        .map(|i| ship([Method::Rk4, Method::Rk45][i % 2], i))
        .collect();
    let members = members(&runs);
    let lanes_here = cfg!(target_arch = "aarch64")
        || (cfg!(target_arch = "x86_64") && crate::numeric::mul_add::fused_available());
    let out = ship_block(&members);
    assert_eq!(out.len(), runs.len());
    for (j, (got, (ship, s0, span, options))) in out.iter().zip(&runs).enumerate() {
        assert_eq!(got.is_some(), lanes_here, "ship {j}");
        if let Some(got) = got {
            let solo = simulate_ship(ship, *s0, *span, options, &[]).unwrap();
            assert!(got == &solo, "ship {j}: another run than its solo run");
        }
    }
}
