//! Behaviour tests of the integrators on textbook problems with known
//! solutions, and against the reference code DOPRI5.
//!
//! Sources: the rational problem and the error bar of scipy's own tests
//! (`scipy/integrate/_ivp/tests/test_ivp.py`); the Arenstorf orbit of Hairer,
//! Norsett, Wanner, *Solving ODEs I*, eq. (0.1); the Kepler problems of DETEST
//! class D (Hull, Enright, Fellen, Sedgwick 1972).

use std::f64::consts::PI;

use nalgebra::{SVector, Vector1, Vector2, Vector4};

use hydrobody::ode::{integrate, Atol, Direction, Event, Method, Options, Solution, Status};
use hydrobody::Error;

type V2 = SVector<f64, 2>;
type V4 = SVector<f64, 4>;

/// y'' = -y as a system: exact (cos t, -sin t) from (1, 0).
fn oscillator(_t: f64, y: &V2) -> V2 {
    Vector2::new(y[1], -y[0])
}

/// scipy's `fun_rational`, exact `(t/(t+10), 10 t/(t+10)^2)`.
fn rational(t: f64, y: &V2) -> V2 {
    Vector2::new(
        y[1] / t,
        y[1] * (y[0] + 2.0 * y[1] - 1.0) / (t * (y[0] - 1.0)),
    )
}
fn rational_exact(t: f64) -> V2 {
    Vector2::new(t / (t + 10.0), 10.0 * t / (t + 10.0).powi(2))
}

const MU: f64 = 0.012277471;
// The published digits, kept as printed in Hairer, Norsett, Wanner.
#[allow(clippy::excessive_precision)]
const ARENSTORF_Y0: [f64; 4] = [0.994, 0.0, 0.0, -2.00158510637908252240537862224];
#[allow(clippy::excessive_precision)]
const ARENSTORF_T: f64 = 17.0652165601579625588917206249;

fn arenstorf(_t: f64, y: &V4) -> V4 {
    let mu1 = 1.0 - MU;
    let d1 = ((y[0] + MU).powi(2) + y[1].powi(2)).powf(1.5);
    let d2 = ((y[0] - mu1).powi(2) + y[1].powi(2)).powf(1.5);
    Vector4::new(
        y[2],
        y[3],
        y[0] + 2.0 * y[3] - mu1 * (y[0] + MU) / d1 - MU * (y[0] - mu1) / d2,
        y[1] - 2.0 * y[2] - mu1 * y[1] / d1 - MU * y[1] / d2,
    )
}

fn kepler(_t: f64, y: &V4) -> V4 {
    let r3 = (y[0] * y[0] + y[1] * y[1]).powf(1.5);
    Vector4::new(y[2], y[3], -y[0] / r3, -y[1] / r3)
}

/// Least-squares slope of log2(error) against log2(1/dt).
fn slope(errors: &[f64]) -> f64 {
    let n = errors.len() as f64;
    let xs: Vec<f64> = (0..errors.len()).map(|k| k as f64).collect();
    let ys: Vec<f64> = errors.iter().map(|e| -e.log2()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let num: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let den: f64 = xs.iter().map(|x| (x - mx).powi(2)).sum();
    num / den
}

fn oscillator_error_fixed(method: Method, dt: f64, t_end: f64) -> f64 {
    let opts = match method {
        Method::Rk4 => Options::rk4(dt),
        // Dormand-Prince's 5th-order solution with fixed steps: a tolerance
        // that accepts everything and a step pinned by first_step = max_step.
        Method::Rk45 => Options {
            rtol: 1e10,
            atol: Atol::Scalar(1e10),
            first_step: Some(dt),
            max_step: dt,
            ..Options::default()
        },
    };
    let sol = cosine((0.0, t_end), &opts, &[]).unwrap();
    assert_eq!(sol.status, Status::Success);
    assert_eq!(*sol.t.last().unwrap(), t_end);
    let y = sol.last().unwrap();
    (y - Vector2::new(t_end.cos(), -t_end.sin())).amax()
}

#[test]
fn rk4_and_dopri5_converge_with_orders_4_and_5() {
    let t_end = 8.0;
    for (method, order, steps) in [(Method::Rk4, 4.0, 4..=8), (Method::Rk45, 5.0, 2..=6)] {
        let errs: Vec<f64> = steps
            .map(|k| oscillator_error_fixed(method, t_end / f64::from(1u32 << k), t_end))
            .collect();
        let p = slope(&errs);
        assert!(
            (p - order).abs() <= 0.2,
            "{method:?}: slope {p}, errors {errs:?}"
        );
    }
}

#[test]
fn rk4_lands_on_t_eval_and_t_end_exactly() {
    let t_eval = vec![0.0, 0.3, 1.0, 1.05, 2.5];
    let opts = Options::rk4(0.1).with_t_eval(t_eval.clone());
    let sol = integrate(&oscillator, (0.0, 2.5), Vector2::new(1.0, 0.0), &opts, &[]).unwrap();
    assert_eq!(sol.t, t_eval);
    // Each output is a real step end, not an interpolation: 25 grid steps plus
    // one extra step for 1.05, which is off the grid.
    assert_eq!(sol.counts.steps, 26);
    for (t, y) in sol.t.iter().zip(&sol.y) {
        assert!((y[0] - t.cos()).abs() < 1e-5, "{t}: {}", y[0] - t.cos());
    }
    // Every step, and a span that is not a multiple of dt: the last step is shortened.
    let sol = cosine((0.0, 1.05), &Options::rk4(0.1), &[]).unwrap();
    assert_eq!(sol.t.len(), 12);
    assert_eq!(*sol.t.last().unwrap(), 1.05);
    assert!((sol.t[10] - 1.0).abs() < 1e-15);
}

/// Normalised RMS error per output time, as in scipy's `compute_error`.
fn normalised_errors(t: &[f64], y: &[V2], rtol: f64, atol: f64) -> Vec<f64> {
    t.iter()
        .zip(y)
        .map(|(&t, y)| {
            let exact = rational_exact(t);
            let e = (y - exact).component_div(&exact.map(|v| atol + rtol * v.abs()));
            (e.norm_squared() / 2.0).sqrt()
        })
        .collect()
}

#[test]
fn tolerance_is_met_at_steps_and_dense_points_both_ways() {
    let (rtol, atol) = (1e-3, 1e-6);
    for span in [(5.0, 9.0), (9.0, 5.0)] {
        let y0 = rational_exact(span.0);
        let opts = Options::rk45(rtol, atol).with_dense_output();
        let sol = integrate(&rational, span, y0, &opts, &[]).unwrap();
        assert_eq!(sol.status, Status::Success);
        let e = normalised_errors(&sol.t, &sol.y, rtol, atol);
        assert!(e.iter().all(|&e| e < 5.0), "steps {span:?}: {e:?}");
        let tt: Vec<f64> = (0..=100)
            .map(|i| span.0 + (span.1 - span.0) * f64::from(i) / 100.0)
            .collect();
        let yy: Vec<V2> = tt.iter().map(|&t| sol.sol(t).unwrap()).collect();
        let e = normalised_errors(&tt, &yy, rtol, atol);
        assert!(e.iter().all(|&e| e < 5.0), "dense {span:?}: {e:?}");
        // t_eval is served by the same dense output.
        let opts = Options::rk45(rtol, atol).with_t_eval(tt.clone());
        let sol2 = integrate(&rational, span, y0, &opts, &[]).unwrap();
        assert_eq!(sol2.t, tt);
        let e = normalised_errors(&sol2.t, &sol2.y, rtol, atol);
        assert!(e.iter().all(|&e| e < 5.0), "t_eval {span:?}: {e:?}");
    }
}

#[test]
fn error_falls_monotonically_with_rtol() {
    // The oscillator over about three periods, rtol = atol from 1e-3 to 1e-10.
    let t_end = 20.0f64;
    let exact = Vector2::new(t_end.cos(), -t_end.sin());
    let mut previous = f64::INFINITY;
    for k in 3..=10 {
        let tol = 10f64.powi(-k);
        let opts = Options::rk45(tol, tol);
        let sol = cosine((0.0, t_end), &opts, &[]).unwrap();
        let err = (sol.last().unwrap() - exact).amax();
        assert!(
            err < previous,
            "tol {tol}: error {err} not below {previous}"
        );
        // And the error is within a small multiple of the tolerance asked for.
        assert!(err < 10.0 * tol, "tol {tol}: error {err}");
        previous = err;
    }
}

#[test]
fn arenstorf_orbit_closes_after_one_period() {
    let y0 = V4::from(ARENSTORF_Y0);
    let sol = integrate(
        &arenstorf,
        (0.0, ARENSTORF_T),
        y0,
        &Options::rk45(1e-10, 1e-10),
        &[],
    )
    .unwrap();
    assert_eq!(sol.status, Status::Success);
    let y = sol.last().unwrap();
    let pos = ((y[0] - y0[0]).powi(2) + (y[1] - y0[1]).powi(2)).sqrt();
    assert!(pos < 1e-7, "position off by {pos}");
    assert!((y - y0).amax() < 1e-5, "{y:?}");
}

#[test]
fn kepler_detest_d_keeps_energy_and_angular_momentum() {
    let tol = 1e-10;
    for e in [0.1f64, 0.3, 0.5, 0.7, 0.9] {
        let y0 = Vector4::new(1.0 - e, 0.0, 0.0, ((1.0 + e) / (1.0 - e)).sqrt());
        let sol = integrate(&kepler, (0.0, 20.0), y0, &Options::rk45(tol, tol), &[]).unwrap();
        assert_eq!(sol.status, Status::Success);
        // Exact invariants: H = -1/2, L = sqrt(1 - e^2).
        let (mut dh, mut dl) = (0.0f64, 0.0f64);
        for y in &sol.y {
            let h = 0.5 * (y[2] * y[2] + y[3] * y[3]) - 1.0 / (y[0] * y[0] + y[1] * y[1]).sqrt();
            let l = y[0] * y[3] - y[1] * y[2];
            dh = dh.max((h + 0.5).abs());
            dl = dl.max((l - (1.0 - e * e).sqrt()).abs());
        }
        // Three orbits at tol 1e-10: within a thousand tolerances.
        assert!(
            dh < 1e3 * tol && dl < 1e3 * tol,
            "e = {e}: dH {dh:e}, dL {dl:e}"
        );
    }
}

/// One `[[run]]` of `tests/data/arenstorf_dopri5.toml`.
#[derive(serde::Deserialize)]
struct Reference {
    tol: f64,
    rhs_evaluations: usize,
    steps: usize,
    accepted: usize,
    rejected: usize,
    final_state: [f64; 4],
}

#[derive(serde::Deserialize)]
struct ReferenceFile {
    run: Vec<Reference>,
}

#[test]
fn step_counts_equal_hairers_dopri5() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/arenstorf_dopri5.toml"
    ))
    .unwrap();
    let file: ReferenceFile = toml::from_str(&text).unwrap();
    assert!(file.run.iter().any(|r| r.tol == 1e-7));
    for r in &file.run {
        let sol = integrate(
            &arenstorf,
            (0.0, ARENSTORF_T),
            V4::from(ARENSTORF_Y0),
            &Options::rk45(r.tol, r.tol),
            &[],
        )
        .unwrap();
        let c = sol.counts;
        assert_eq!(c.rhs_evaluations, r.rhs_evaluations, "tol {}", r.tol);
        assert_eq!(c.steps, r.steps, "tol {}", r.tol);
        assert_eq!(c.accepted, r.accepted, "tol {}", r.tol);
        // One rule differs, in counting only: DOPRI5 does not count the
        // rejections that come before the first accepted step (its NREJCT is
        // raised only once NACCPT >= 1); hydrobody counts every rejection, so
        // that steps = accepted + rejected. Both codes reject the same steps:
        assert_eq!(c.rejected, r.steps - r.accepted, "tol {}", r.tol);
        assert!(c.rejected >= r.rejected);
        let y = sol.last().unwrap();
        for i in 0..4 {
            assert!(
                (y[i] - r.final_state[i]).abs() <= 1e-9,
                "tol {}: component {i}: {} vs DOPRI5 {}",
                r.tol,
                y[i],
                r.final_state[i]
            );
        }
    }
}

/// The oscillator from `(1, 0)`: `y0 = cos t`, `y1 = -sin t`.
fn cosine(
    span: (f64, f64),
    opts: &Options,
    events: &[Event<'_, 2>],
) -> hydrobody::Result<Solution<2>> {
    integrate(&oscillator, span, Vector2::new(1.0, 0.0), opts, events)
}

#[test]
fn first_root_of_cosine_to_1e_12() {
    let ev = [Event::new(|_t, y: &V2| y[0]).terminal(1)];
    let sol = cosine((0.0, 10.0), &Options::rk45(1e-12, 1e-14), &ev).unwrap();
    assert_eq!(sol.status, Status::Event);
    let t = sol.events[0].t[0];
    assert!((t - PI / 2.0).abs() < 1e-12, "{t}");
    assert_eq!(*sol.t.last().unwrap(), t);
    assert!(sol.events[0].y[0][0].abs() < 1e-12);
}

#[test]
fn direction_filter_and_terminal_after_n() {
    // cos t: falling at pi/2 + 2k pi, rising at 3pi/2 + 2k pi.
    let events = [
        Event::new(|_t, y: &V2| y[0]).direction(Direction::Rising),
        Event::new(|_t, y: &V2| y[0]).direction(Direction::Falling),
        Event::new(|_t, y: &V2| y[0]).terminal(3),
    ];
    let sol = cosine((0.0, 100.0), &Options::rk45(1e-10, 1e-12), &events).unwrap();
    assert_eq!(sol.status, Status::Event);
    // The third root of cos is 5 pi/2: the run stops there.
    let stop = *sol.t.last().unwrap();
    assert!((stop - 2.5 * PI).abs() < 1e-9, "{stop}");
    assert_eq!(sol.events[0].t.len(), 1);
    assert!((sol.events[0].t[0] - 1.5 * PI).abs() < 1e-9);
    assert_eq!(sol.events[1].t.len(), 2);
    assert!((sol.events[1].t[1] - 2.5 * PI).abs() < 1e-9);
    assert_eq!(sol.events[2].t.len(), 3);
}

#[test]
fn two_roots_inside_one_step_are_both_found() {
    // y' = 1 is integrated exactly, so Dormand-Prince takes one step over [0, 10];
    // g = (t - 1)(t - 4) is positive at both ends of it.
    let f = |_t: f64, _y: &SVector<f64, 1>| Vector1::new(1.0);
    let ev = [Event::new(|_t, y: &SVector<f64, 1>| {
        (y[0] - 1.0) * (y[0] - 4.0)
    })];
    let opts = Options {
        first_step: Some(10.0),
        ..Options::default()
    };
    let sol = integrate(&f, (0.0, 10.0), Vector1::new(0.0), &opts, &ev).unwrap();
    assert_eq!(sol.counts.accepted, 1);
    let t = &sol.events[0].t;
    assert_eq!(t.len(), 2, "{t:?}");
    assert!(
        (t[0] - 1.0).abs() < 1e-14 && (t[1] - 4.0).abs() < 1e-14,
        "{t:?}"
    );
}

#[test]
fn a_root_on_a_step_end_is_reported_once() {
    // RK4 with dt = 0.5 on y' = 1 lands exactly on y = 1 at t = 1; so does
    // RK45 pinned to steps of 0.5.
    let f = |_t: f64, _y: &SVector<f64, 1>| Vector1::new(1.0);
    let pinned = Options {
        first_step: Some(0.5),
        max_step: 0.5,
        ..Options::default()
    };
    for opts in [Options::rk4(0.5), pinned] {
        // On time itself, so that the value at the step end is exactly 0.
        let ev = [Event::new(|t, _y: &SVector<f64, 1>| t - 1.0)];
        let sol = integrate(&f, (0.0, 3.0), Vector1::new(0.0), &opts, &ev).unwrap();
        assert_eq!(sol.events[0].t, vec![1.0], "{:?}", opts.method);
        assert_eq!(sol.status, Status::Success);
    }
}

#[test]
fn backward_integration_works_for_both_methods() {
    for opts in [Options::rk4(0.01), Options::rk45(1e-10, 1e-12)] {
        let sol = integrate(
            &oscillator,
            (3.0, -1.0),
            Vector2::new(3f64.cos(), -3f64.sin()),
            &opts,
            &[],
        )
        .unwrap();
        assert_eq!(sol.status, Status::Success);
        assert_eq!(*sol.t.last().unwrap(), -1.0);
        let y = sol.last().unwrap();
        assert!(
            (y[0] - (-1f64).cos()).abs() < 1e-8,
            "{:?}: {y:?}",
            opts.method
        );
        assert!(sol.t.windows(2).all(|w| w[1] < w[0]));
    }
}

#[test]
fn nan_force_stops_as_unstable_promptly() {
    let f = |t: f64, y: &V2| {
        if t >= 5.0 {
            Vector2::repeat(f64::NAN)
        } else {
            oscillator(t, y)
        }
    };
    for opts in [Options::rk4(0.05), Options::rk45(1e-8, 1e-10)] {
        let sol = integrate(&f, (0.0, 10.0), Vector2::new(1.0, 0.0), &opts, &[]).unwrap();
        assert_eq!(
            sol.status,
            Status::Unstable,
            "{:?}: {}",
            opts.method,
            sol.message
        );
        let t_last = *sol.t.last().unwrap();
        assert!(t_last <= 5.0 && t_last > 4.9, "{:?}: {t_last}", opts.method);
        assert!(sol.y.iter().all(|y| y.iter().all(|v| v.is_finite())));
        assert!(sol.counts.rhs_evaluations < 2000, "{:?}", sol.counts);
        assert!(sol.message.contains("component"), "{}", sol.message);
    }
}

#[test]
fn max_steps_stops_with_a_partial_trajectory() {
    let opts = Options {
        max_steps: Some(50),
        ..Options::rk45(1e-10, 1e-12)
    };
    let sol = cosine((0.0, 100.0), &opts, &[]).unwrap();
    assert_eq!(sol.status, Status::MaxSteps);
    assert_eq!(sol.counts.steps, 50);
    assert!(sol.t.len() > 10 && *sol.t.last().unwrap() < 100.0);
    let opts = Options {
        max_steps: Some(10),
        ..Options::rk4(0.1)
    };
    let sol = cosine((0.0, 100.0), &opts, &[]).unwrap();
    assert_eq!(sol.status, Status::MaxSteps);
    assert_eq!(sol.t.len(), 11);
}

#[test]
fn stiffness_is_detected_and_optionally_stops() {
    // y' = -1e5 (y - cos t): stiff once the transient has died (after ~1e-4).
    let f = |t: f64, y: &SVector<f64, 1>| Vector1::new(-1e5 * (y[0] - t.cos()));
    let mut opts = Options::rk45(1e-6, 1e-9);
    opts.stiffness_check_interval = 10;
    let sol = integrate(&f, (0.0, 0.1), Vector1::new(0.0), &opts, &[]).unwrap();
    assert_eq!(sol.status, Status::Success);
    assert!(sol.stiffness_detected_at.is_some());
    opts.stop_on_stiffness = true;
    let sol = integrate(&f, (0.0, 0.1), Vector1::new(0.0), &opts, &[]).unwrap();
    assert_eq!(sol.status, Status::Stiff);
    assert!(*sol.t.last().unwrap() < 0.1);
    // A non-stiff problem is not flagged.
    let mut opts = Options::rk45(1e-6, 1e-9);
    opts.stiffness_check_interval = 1;
    let sol = integrate(&oscillator, (0.0, 20.0), Vector2::new(1.0, 0.0), &opts, &[]).unwrap();
    assert_eq!(sol.stiffness_detected_at, None);
}

fn field_of(e: &Error) -> String {
    e.to_string()
}

#[test]
fn bad_options_are_clear_errors() {
    let y0 = Vector2::new(1.0, 0.0);
    let run =
        |opts: Options, span: (f64, f64), y0: V2| integrate(&oscillator, span, y0, &opts, &[]);
    let cases: Vec<(Options, (f64, f64), V2, &str)> = vec![
        (Options::rk4(0.0), (0.0, 1.0), y0, "dt = 0"),
        (Options::rk4(f64::NAN), (0.0, 1.0), y0, "dt = NaN"),
        (
            Options {
                method: Method::Rk4,
                ..Options::default()
            },
            (0.0, 1.0),
            y0,
            "dt: required",
        ),
        (Options::rk45(-1.0, 1e-6), (0.0, 1.0), y0, "rtol = -1"),
        (Options::rk45(1e-6, -1.0), (0.0, 1.0), y0, "atol = -1"),
        (
            Options {
                atol: Atol::PerComponent(vec![1e-6; 3]),
                ..Options::default()
            },
            (0.0, 1.0),
            y0,
            "atol: expected",
        ),
        (
            Options {
                atol: Atol::PerComponent(vec![1e-6, f64::NAN]),
                ..Options::default()
            },
            (0.0, 1.0),
            y0,
            "atol[1] = NaN",
        ),
        (
            Options {
                max_step: 0.0,
                ..Options::default()
            },
            (0.0, 1.0),
            y0,
            "max_step = 0",
        ),
        (
            Options {
                first_step: Some(2.0),
                ..Options::default()
            },
            (0.0, 1.0),
            y0,
            "first_step = 2",
        ),
        (
            Options {
                first_step: Some(-0.1),
                ..Options::default()
            },
            (0.0, 1.0),
            y0,
            "first_step = -0.1",
        ),
        (
            Options::default().with_t_eval(vec![0.5, 0.2]),
            (0.0, 1.0),
            y0,
            "t_eval[1] = 0.2",
        ),
        (
            Options::default().with_t_eval(vec![0.5, 2.0]),
            (0.0, 1.0),
            y0,
            "t_eval[1] = 2",
        ),
        (
            Options::default().with_t_eval(vec![0.2, 0.5]),
            (1.0, 0.0),
            y0,
            "t_eval[1] = 0.5",
        ),
        (
            Options::default(),
            (0.0, f64::INFINITY),
            y0,
            "t_span[1] = inf",
        ),
        (Options::default(), (f64::NAN, 1.0), y0, "t_span[0] = NaN"),
        (
            Options::default(),
            (0.0, 1.0),
            Vector2::new(f64::NAN, 0.0),
            "state0[0] = NaN",
        ),
    ];
    for (opts, span, y0, expected) in cases {
        let e = run(opts, span, y0).unwrap_err();
        assert!(
            field_of(&e).starts_with(expected),
            "expected {expected:?}, got {e}"
        );
    }
    // rtol below 100 eps is raised, with a warning, as scipy does.
    let sol = run(Options::rk45(1e-20, 1e-12), (0.0, 1.0), y0).unwrap();
    assert_eq!(sol.warnings.len(), 1);
    assert!(sol.warnings[0].contains("rtol"));
    // A zero-length span returns the initial state.
    let sol = run(Options::default(), (1.0, 1.0), y0).unwrap();
    assert_eq!(sol.t, vec![1.0]);
    assert_eq!(sol.status, Status::Success);
}

#[test]
fn a_users_system_names_its_components_by_index_unless_it_says() {
    // The default names nothing: a failure message gives the index alone.
    struct Blows;
    impl hydrobody::ode::OdeSystem<2> for Blows {
        fn rhs(&self, t: f64, _y: &nalgebra::SVector<f64, 2>) -> nalgebra::SVector<f64, 2> {
            nalgebra::SVector::<f64, 2>::new(0.0, if t > 0.5 { f64::NAN } else { 1.0 })
        }
    }
    use hydrobody::ode::OdeSystem;
    fn over_two_seconds(sys: &impl OdeSystem<2>) -> hydrobody::ode::Solution<2> {
        let y0 = nalgebra::SVector::<f64, 2>::new(0.0, 1.0);
        hydrobody::integrate(
            sys,
            (0.0, 2.0),
            y0,
            &hydrobody::Options::rk45(1e-8, 1e-8),
            &[],
        )
        .unwrap()
    }
    assert_eq!(Blows.component_name(0), None);
    let run = over_two_seconds(&Blows);
    assert!(!run.success());
    assert!(run.message.contains("component 1 "), "{}", run.message);
    // A system that names its components is named in the message.
    struct Named;
    impl hydrobody::ode::OdeSystem<2> for Named {
        fn rhs(&self, t: f64, y: &nalgebra::SVector<f64, 2>) -> nalgebra::SVector<f64, 2> {
            Blows.rhs(t, y)
        }
        fn component_name(&self, i: usize) -> Option<&'static str> {
            ["depth", "pressure"].get(i).copied()
        }
    }
    let run = over_two_seconds(&Named);
    assert!(
        run.message.contains("component 1 (pressure)"),
        "{}",
        run.message
    );
}

#[test]
fn one_dormand_prince_step_is_fifth_order_on_a_time_dependent_problem() {
    // y' = t y, exact y = exp((t^2 - t0^2) / 2): each stage's time enters
    // through the state (a problem without that coupling would hide the
    // second stage's node, whose weight b_2 is 0). One step's error is
    // C h^6 to leading order (here C is below 1e-3), and the embedded
    // estimate y5 - y4 is of order h^5: halving h divides it by 32 once h
    // is small.
    struct Growth;
    impl hydrobody::ode::OdeSystem<1> for Growth {
        fn rhs(&self, t: f64, y: &Vector1<f64>) -> Vector1<f64> {
            Vector1::new(t * y[0])
        }
    }
    let (t0, y0) = (1.0, Vector1::new(1.0));
    let f0 = Vector1::new(t0 * y0[0]);
    let step = |h: f64| {
        let (y1, k7, est) = hydrobody::ode::dopri5_step(&Growth, t0, &y0, &f0, h);
        let exact = ((((t0 + h) * (t0 + h)) - t0 * t0) / 2.0f64).exp();
        // The FSAL stage is f at the new point.
        assert_eq!(k7[0], (t0 + h) * y1[0]);
        ((y1[0] - exact).abs(), est[0].abs())
    };
    for h in [0.2, 0.1, 0.05] {
        let (e, _) = step(h);
        assert!(e <= 1e-3 * h.powi(6), "h {h}: error {e:e}");
    }
    for h in [0.05, 0.025] {
        let ratio = step(h).1 / step(h / 2.0).1;
        assert!(
            (30.0..40.0).contains(&ratio),
            "h {h}: estimate ratio {ratio}"
        );
    }
}
