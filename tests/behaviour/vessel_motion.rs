//! The vessel through the integrators: the stability of steady translation
//! (docs/src/physics.md, "Reference results"), energy conservation in force-free motion,
//! and failure statuses.

use hydrobody::ode::{Atol, Event, Options, Status};
use hydrobody::{simulate, AddedMass, Force, RigidBody, State, Vessel};
use nalgebra::Vector3;

use crate::common;

/// CG at A and a diagonal added mass, so that `M = diag(M11, M22, M33)`.
fn diagonal_vessel(m11: f64, m22: f64, m33: f64) -> Vessel {
    let m = 1000.0;
    let jg = 800.0;
    Vessel::new(
        RigidBody::new(m, 0.0, 0.0, jg).unwrap(),
        AddedMass::symmetric_body(m11 - m, m22 - m, 0.0, m33 - jg).unwrap(),
    )
    .unwrap()
}

/// Tolerances that resolve a disturbance of 1e-9 m/s.
fn tight() -> Options {
    Options {
        rtol: 1e-12,
        atol: Atol::PerComponent(vec![1e-12, 1e-18, 1e-18, 1e-12, 1e-20, 1e-20]),
        ..Options::default()
    }
}

#[test]
fn slender_body_translating_lengthwise_diverges_at_the_predicted_rate() {
    // M22 > M11: lambda2 = M11 (M22 - M11) U^2 / (M22 M33) > 0, v = v0 cosh(sigma t).
    let (m11, m22, m33, u) = (1100.0, 2500.0, 1500.0, 2.0);
    let v = diagonal_vessel(m11, m22, m33);
    let sigma = (m11 * (m22 - m11) * u * u / (m22 * m33)).sqrt();
    let (t1, t2) = (6.0 / sigma, 12.0 / sigma);
    let opts = Options {
        t_eval: Some(vec![t1, t2]),
        ..tight()
    };
    let run = simulate(
        &v,
        State::from([0.0, 0.0, 0.0, u, 1e-9, 0.0]),
        (0.0, t2),
        &opts,
        &[],
    )
    .unwrap();
    assert_eq!(run.status, Status::Success);
    // v = v0 cosh(sigma t): invert exactly at both times.
    let rate = ((run.y[1][4] / 1e-9).acosh() - (run.y[0][4] / 1e-9).acosh()) / (t2 - t1);
    assert!(
        ((rate - sigma) / sigma).abs() < 1e-3,
        "growth rate {rate} vs {sigma}"
    );
    // And from the ratio alone, as one would read it off a plot.
    let naive = (run.y[1][4] / run.y[0][4]).ln() / (t2 - t1);
    assert!(((naive - sigma) / sigma).abs() < 1e-3, "{naive} vs {sigma}");
}

#[test]
fn bluff_body_translating_oscillates_at_the_predicted_frequency() {
    // M22 < M11: omega^2 = -lambda2; v = v0 cos(omega t). Zero crossings of v
    // by events are half a period apart.
    let (m11, m22, m33, u) = (2500.0, 1100.0, 1500.0, 2.0);
    let v = diagonal_vessel(m11, m22, m33);
    let omega = (m11 * (m11 - m22) * u * u / (m22 * m33)).sqrt();
    let period = 2.0 * std::f64::consts::PI / omega;
    let ev = [Event::new(|_t, s: &State| s[4])];
    let run = simulate(
        &v,
        State::from([0.0, 0.0, 0.0, u, 1e-6, 0.0]),
        (0.0, 5.0 * period),
        &tight(),
        &ev,
    )
    .unwrap();
    let t = &run.events[0].t;
    assert!(t.len() >= 9, "{t:?}");
    let half = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
    let measured = std::f64::consts::PI / half;
    assert!(
        ((measured - omega) / omega).abs() < 1e-3,
        "{measured} vs {omega}"
    );
}

/// A body with everything coupled: CG off A both ways, a full added mass.
fn coupled_vessel() -> Vessel {
    Vessel::new(
        RigidBody::new(5.0e3, 1.2, -0.3, 8.0e3).unwrap(),
        AddedMass::new(900.0, 120.0, -300.0, 4.0e3, 1.5e3, 6.0e3).unwrap(),
    )
    .unwrap()
}

/// A bluff coupled body (surge added mass above sway): its force-free yaw
/// motion oscillates, hundreds of periods in 2000 s.
fn bluff_vessel() -> Vessel {
    common::vessel(
        [5.0e3, 0.4, -0.1, 8.0e3],
        [6.0e3, 120.0, -300.0, 1.0e3, 500.0, 6.0e3],
    )
}

#[test]
fn force_free_motion_conserves_energy_and_impulses() {
    let v = bluff_vessel();
    let s0 = State::from([0.0, 0.0, 0.0, 1.0, 0.2, 0.05]);
    let run = simulate(&v, s0, (0.0, 2000.0), &Options::rk45(1e-10, 1e-12), &[]).unwrap();
    assert_eq!(run.status, Status::Success);
    // Many periods of the yaw oscillation: count the sign changes of r.
    let half_periods = run.y.windows(2).filter(|w| w[0][5] * w[1][5] < 0.0).count();
    assert!(half_periods > 200, "{half_periods}");
    let e0 = v.energy(&s0);
    let (px0, py0) = v.linear_impulse(&s0);
    let h0 = v.angular_impulse(&s0);
    let p_scale = px0.hypot(py0);
    for s in &run.y {
        assert!(((v.energy(s) - e0) / e0).abs() < 1e-8);
        let (px, py) = v.linear_impulse(s);
        assert!((px - px0).abs() < 1e-7 * p_scale && (py - py0).abs() < 1e-7 * p_scale);
        // H_O = h + x P_Y - y P_X grows with the distance travelled: scale by it.
        let reach = 1.0 + s[0].abs() + s[1].abs();
        assert!((v.angular_impulse(s) - h0).abs() < 1e-7 * p_scale * reach);
    }
}

#[test]
fn rk4_energy_drift_falls_with_order_4() {
    // RK4's energy error is a bounded O(h^4) oscillation plus a drift
    // O(t h^5) (seen here: over 200 s the drift dominates and the slope reads
    // 4.9). Over a short span, 5 s, the O(h^4) term is what shows.
    let v = coupled_vessel();
    let s0 = State::from([0.0, 0.0, 0.0, 1.0, 0.2, 0.05]);
    let e0 = v.energy(&s0);
    let drift: Vec<f64> = (1..6)
        .map(|k| {
            let dt = 5.0 / 8.0 / f64::from(1u32 << k);
            let run = simulate(&v, s0, (0.0, 5.0), &Options::rk4(dt), &[]).unwrap();
            ((v.energy(run.last().unwrap()) - e0) / e0).abs()
        })
        .collect();
    let slopes: Vec<f64> = drift.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    let mean = slopes.iter().sum::<f64>() / slopes.len() as f64;
    assert!(
        (mean - 4.0).abs() <= 0.2,
        "slopes {slopes:?}, drift {drift:?}"
    );
}

/// A run of `v` from a straight surge at `u0` (m/s) over `(0, t_end)`.
fn surging(v: &Vessel, u0: f64, t_end: f64, opts: &Options) -> hydrobody::Trajectory {
    let s0 = State::from([0.0, 0.0, 0.0, u0, 0.0, 0.0]);
    simulate(v, s0, (0.0, t_end), opts, &[]).unwrap()
}

/// Workload W1's start and span, with `opts`.
fn w1_run(v: &Vessel, opts: &Options) -> hydrobody::Trajectory {
    let s0 = hydrobody::vessel::reference::w1_initial_state();
    simulate(v, s0, hydrobody::vessel::reference::W1_SPAN, opts, &[]).unwrap()
}

#[test]
fn damped_run_balances_energy_with_the_work_of_the_forces() {
    let v = hydrobody::vessel::reference::v1();
    let opts = Options::rk45(1e-10, 1e-10).with_dense_output();
    let run = w1_run(&v, &opts);
    let dense = run.dense.as_ref().unwrap();
    let work = hydrobody::vessel::trajectory::work_of_forces(&v, dense);
    let de = v.energy(run.last().unwrap()) - v.energy(&run.y[0]);
    // Relative to the energy that flowed in and out.
    let scale = work.abs().max(de.abs());
    assert!(((de - work) / scale).abs() < 1e-8, "dE {de} work {work}");
}

#[test]
fn nan_force_at_t5_stops_the_vessel_as_unstable() {
    let v = coupled_vessel().with_force(Force::from_fn(|t, _| {
        if t >= 5.0 {
            Vector3::repeat(f64::NAN)
        } else {
            Vector3::new(10.0, 0.0, 0.0)
        }
    }));
    for opts in [Options::rk45(1e-8, 1e-10), Options::rk4(0.05)] {
        let run = surging(&v, 1.0, 60.0, &opts);
        assert_eq!(run.status, Status::Unstable);
        let t_last = *run.t.last().unwrap();
        assert!((4.9..=5.0).contains(&t_last), "{t_last}");
        assert!(run.counts.rhs_evaluations < 2000, "{:?}", run.counts);
        assert!(
            run.message.contains("(u)")
                || run.message.contains("(v)")
                || run.message.contains("(r)"),
            "{}",
            run.message
        );
    }
}

#[test]
fn max_steps_stops_the_vessel_with_its_partial_trajectory() {
    let v = hydrobody::vessel::reference::v1();
    let opts = Options {
        max_steps: Some(20),
        ..Options::rk45(1e-10, 1e-10)
    };
    let run = w1_run(&v, &opts);
    assert_eq!(run.status, Status::MaxSteps);
    assert_eq!(run.t.len(), run.counts.accepted + 1);
    assert!(*run.t.last().unwrap() < 600.0);
    assert!(run.y.iter().all(|s| s.iter().all(|x| x.is_finite())));
}

#[test]
fn a_nan_surge_force_is_named_as_the_surge_component() {
    // The force goes NaN at t > 1 in X alone: the first thing to go
    // non-finite is the surge acceleration, component 3 (u), for both
    // methods (RK4 used to name x, diagnosing from its second stage).
    let v = hydrobody::vessel::reference::v1().with_force(Force::from_fn(|t, _| {
        Vector3::new(if t > 1.0 { f64::NAN } else { 0.0 }, 0.0, 0.0)
    }));
    for opts in [Options::rk4(0.05), Options::rk45(1e-8, 1e-8)] {
        let run = surging(&v, 2.0, 10.0, &opts);
        assert_eq!(run.status, Status::Unstable);
        assert!(run.message.contains("component 3 (u)"), "{}", run.message);
    }
}
