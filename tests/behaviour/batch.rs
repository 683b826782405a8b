//! Batches: parallel equals serial bit for bit, failures stay with their
//! trajectory, and bad input is refused before any work.

use std::sync::atomic::Ordering;

use hydrobody::batch::{simulate_batch, Batch, Control, Keep, PerTrajectory};
use hydrobody::ode::{Options, Status};
use hydrobody::vessel::reference;
use hydrobody::{simulate, Force, State, Vessel};
use nalgebra::Vector3;

fn w2_like(n: usize) -> (Vec<Vessel>, Vec<State>) {
    // A deterministic spread of thrust, yaw moment and initial surge.
    let vessels = (0..n)
        .map(|i| {
            let f = i as f64 / n as f64;
            reference::v1_with_thrust(1e5 + 4e5 * f, -5e6 + 1e7 * (1.0 - f) * f * 4.0 - 1e6)
                .unwrap()
        })
        .collect();
    let states = (0..n)
        .map(|i| State::from([0.0, 0.0, 0.0, 3.0 * (i as f64 * 0.37).fract(), 0.0, 0.0]))
        .collect();
    (vessels, states)
}

fn run(batch: &Batch<'_>, threads: usize) -> hydrobody::batch::BatchResult {
    let control = Control {
        threads: Some(threads),
        ..Control::default()
    };
    simulate_batch(batch, &control).unwrap()
}

/// The span of the two lanes-against-solo tests: 600 RK4 steps, enough for
/// blocks, output times and step limits, and short enough for an
/// unoptimised build (mutation runs).
const SPAN: (f64, f64) = (0.0, 30.0);

#[test]
fn parallel_equals_serial_and_solo_runs_bit_for_bit() {
    let (vessels, states) = w2_like(24);
    for (opts, keep) in [
        (Options::rk4(0.05), Keep::Final),
        (Options::rk4(0.05), Keep::Full),
        // RK4 landing on output times short of the span's end, in lanes;
        // final states then are those at the last output time.
        (
            Options::rk4(0.05).with_t_eval(vec![0.0, 10.0, 16.5, 29.7]),
            Keep::Full,
        ),
        (
            Options::rk4(0.05).with_t_eval(vec![0.0, 10.0, 16.5, 29.7]),
            Keep::Final,
        ),
        (Options::rk45(1e-8, 1e-8), Keep::Final),
        // RK45 ignores a dt; it must not send the batch to the RK4 lanes.
        (
            Options {
                dt: Some(0.05),
                ..Options::rk45(1e-8, 1e-8)
            },
            Keep::Final,
        ),
        (
            Options::rk45(1e-8, 1e-8).with_t_eval(vec![0.0, 10.0, 16.5, 30.0]),
            Keep::Full,
        ),
    ] {
        let batch = Batch::each(&vessels, &states, &SPAN, &opts, keep);
        let one = run(&batch, 1);
        let two = run(&batch, 2);
        let three = run(&batch, 3);
        assert_eq!(one, two);
        assert_eq!(one, three);
        let per = one.states.len() / states.len();
        for i in 0..states.len() {
            let solo = simulate(&vessels[i], states[i], SPAN, &opts, &[]).unwrap();
            match keep {
                Keep::Final => assert_eq!(one.states[i], *solo.last().unwrap()),
                Keep::Full => assert_eq!(&one.states[i * per..(i + 1) * per], &solo.y[..]),
            }
            assert_eq!(one.counts[i], solo.counts);
            assert_eq!(one.status[i], Status::Success);
            assert_eq!(one.t_final[i], *solo.t.last().unwrap());
        }
        if keep == Keep::Full {
            assert_eq!(one.t.len(), per);
        }
    }
}

/// Every trajectory of `batch` (a vessel each, one span and one set of
/// options) has in
/// `res` what its solo run gives: the final state, or every kept state (a
/// failed run's rows past its end NaN); its status, message, counters and
/// final time.
fn each_ends_as_its_solo_run(batch: &Batch<'_>, res: &hydrobody::batch::BatchResult) {
    let (PerTrajectory::Each(vessels), PerTrajectory::Shared(span), PerTrajectory::Shared(opts)) =
        (batch.craft, batch.t_span, batch.options)
    else {
        panic!("a vessel per trajectory, one span and one set of options")
    };
    let per = res.states.len() / batch.states0.len();
    for (i, (vessel, state0)) in vessels.iter().zip(batch.states0).enumerate() {
        let solo = simulate(vessel, *state0, *span, opts, &[]).unwrap();
        let rows = &res.states[i * per..(i + 1) * per];
        match batch.keep {
            Keep::Final => assert_eq!(rows, [*solo.last().unwrap()], "trajectory {i}"),
            Keep::Full => {
                assert_eq!(&rows[..solo.y.len()], &solo.y[..], "trajectory {i}");
                assert!(rows[solo.y.len()..].iter().all(|s| s[0].is_nan()));
            }
        }
        assert_eq!(res.status[i], solo.status, "trajectory {i}");
        assert_eq!(res.message[i], solo.message, "trajectory {i}");
        assert_eq!(res.counts[i], solo.counts, "trajectory {i}");
        assert_eq!(res.t_final[i], *solo.t.last().unwrap(), "trajectory {i}");
    }
}

#[test]
fn every_trajectory_ends_as_its_solo_run_whether_in_lanes_or_not() {
    // RK4 runs over one span go in blocks of 32 through SIMD lanes when the
    // block's vessels have built-in forces only. Here block 0..32 holds a
    // trajectory that overflows at once (|u| u = inf), which alone is run
    // again by itself, block 32..64 a vessel with a user force (the whole
    // block runs one by one), and 64..70 is a short last block.
    let (mut vessels, mut states) = w2_like(70);
    states[5][3] = 1e200;
    vessels[40] = vessels[40]
        .clone()
        .with_force(Force::from_fn(|_, _| Vector3::zeros()));
    let few_steps = Options {
        max_steps: Some(450),
        ..Options::rk4(0.05)
    };
    // Dormand-Prince batches run in lanes too, each lane with its own
    // steps, output times interpolated as a solo run does (the last one
    // short of the span's end); a member past the step limit is left to
    // its solo run.
    let few_adaptive = Options {
        max_steps: Some(10),
        ..Options::rk45(1e-8, 1e-8)
    };
    let outputs = Options::rk45(1e-8, 1e-8).with_t_eval(vec![0.0, 0.5, 10.0, 16.5, 29.7]);
    let cases = [
        (Options::rk4(0.05), Keep::Final),
        (few_steps.clone(), Keep::Final),
        (Options::rk4(0.05), Keep::Full),
        (few_steps, Keep::Full),
        (Options::rk45(1e-8, 1e-8), Keep::Final),
        (few_adaptive, Keep::Final),
        (outputs.clone(), Keep::Full),
        (outputs, Keep::Final),
    ];
    for (opts, keep) in cases {
        let batch = Batch::each(&vessels, &states, &SPAN, &opts, keep);
        let res = run(&batch, 2);
        each_ends_as_its_solo_run(&batch, &res);
        // (Ten adaptive steps end before the overflowing run is judged
        // unstable, as they do alone.)
        let overflow = if opts.max_steps == Some(10) {
            Status::MaxSteps
        } else {
            Status::Unstable
        };
        assert_eq!(res.status[5], overflow);
        let expected = if opts.max_steps.is_some() {
            Status::MaxSteps
        } else {
            Status::Success
        };
        assert_eq!(res.status[0], expected);
    }
}

/// KVLCC2 models at rudder angles across +-35 deg, from about the service
/// speed (the rudder angle and propeller speed of each model its own).
fn kvlcc2_turning(n: usize) -> (Vec<Vessel>, Vec<State>) {
    let ship = hydrobody::marine::presets::kvlcc2(1.0).unwrap();
    let [Force::Mmg(model)] = ship.forces() else {
        panic!("KVLCC2 is one MMG model")
    };
    let u = hydrobody::marine::presets::kvlcc2_service_speed(1.0);
    let vessels = (0..n)
        .map(|i| {
            let delta = 35f64.to_radians() * ((i as f64 * 0.618).fract() * 2.0 - 1.0);
            ship.with_forces_replaced([Force::Mmg(model.with_controls(delta, 10.0).unwrap())])
        })
        .collect();
    let states = (0..n)
        .map(|i| {
            State::from([
                0.0,
                0.0,
                0.0,
                u * (0.9 + 0.2 * (i as f64 * 0.37).fract()),
                0.0,
                0.0,
            ])
        })
        .collect();
    (vessels, states)
}

#[test]
fn mmg_ships_in_a_batch_end_as_their_solo_runs() {
    // Blocks of MMG models run in lanes. Member 3 starts astern, outside
    // the model's validity: its run stops as its solo run does, with the
    // reason. Block 32..64 mixes MMG models with a V1 vessel (run one by
    // one), and 64..70 is a short last block.
    let (mut vessels, mut states) = kvlcc2_turning(70);
    states[3][3] = -0.2;
    let (v1, s1) = w2_like(1);
    vessels[45] = v1[0].clone();
    states[45] = s1[0];
    let outputs = Options::rk45(1e-8, 1e-8).with_t_eval(vec![0.0, 7.5, 29.0]);
    let cases = [
        (Options::rk4(0.05), Keep::Final),
        (Options::rk4(0.05), Keep::Full),
        (Options::rk45(1e-8, 1e-8), Keep::Final),
        (outputs, Keep::Full),
    ];
    for (opts, keep) in cases {
        let batch = Batch::each(&vessels, &states, &SPAN, &opts, keep);
        let res = run(&batch, 2);
        each_ends_as_its_solo_run(&batch, &res);
        assert_eq!(res.status[3], Status::Unstable);
        assert!(
            res.message[3].contains("valid ahead only"),
            "{}",
            res.message[3]
        );
        assert!(res.status.iter().filter(|&&s| s == Status::Success).count() == 69);
    }
}

#[test]
fn a_failing_trajectory_leaves_the_others_untouched() {
    let (mut vessels, states) = w2_like(9);
    let opts = Options::rk4(0.05);
    let reference_run = run(
        &Batch::each(&vessels, &states, &(0.0, 100.0), &opts, Keep::Full),
        2,
    );
    vessels[3] = reference::v1().with_force(Force::from_fn(|t, _| {
        if t > 40.0 {
            Vector3::repeat(f64::NAN)
        } else {
            Vector3::zeros()
        }
    }));
    vessels[5] = reference::v1().with_force(Force::from_fn(|t, _| {
        assert!(t < 20.0, "thruster model out of its table at t = {t}");
        Vector3::zeros()
    }));
    let opts = Options::rk4(0.05);
    let batch = Batch::each(&vessels, &states, &(0.0, 100.0), &opts, Keep::Full);
    let res = run(&batch, 2);
    assert_eq!(res.status[3], Status::Unstable);
    assert_eq!(res.status[5], Status::Panicked);
    assert!(
        res.message[5].contains("out of its table"),
        "{}",
        res.message[5]
    );
    assert!(res.t_final[3] <= 40.0 + 1e-9 && res.t_final[3] > 39.9);
    let per = res.t.len();
    // Rows past the failure are NaN; those before are finite.
    let failed = &res.states[3 * per..4 * per];
    assert!(failed[..700]
        .iter()
        .all(|s| s.iter().all(|v| v.is_finite())));
    assert!(failed[900..].iter().all(|s| s.iter().all(|v| v.is_nan())));
    for i in [0, 1, 2, 4, 6, 7, 8] {
        assert_eq!(res.status[i], Status::Success);
        assert_eq!(
            &res.states[i * per..(i + 1) * per],
            &reference_run.states[i * per..(i + 1) * per]
        );
    }
}

#[test]
fn bad_input_is_refused_before_any_work() {
    let (vessels, mut states) = w2_like(4);
    let control = Control::default();
    let refuse = |vessels: &[Vessel], states: &[State], opts: &Options, keep: Keep| {
        let batch = Batch::each(vessels, states, &(0.0, 1.0), opts, keep);
        simulate_batch(&batch, &control).unwrap_err().to_string()
    };
    let rk4 = Options::rk4(0.05);
    let e = refuse(&vessels[..3], &states, &rk4, Keep::Final);
    assert!(e.starts_with("vessels: expected 4"), "{e}");
    states[2][4] = f64::NAN;
    let e = refuse(&vessels, &states, &rk4, Keep::Final);
    assert!(e.starts_with("states0[2][4] = NaN"), "{e}");
    states[2][4] = 0.0;
    let e = refuse(&vessels, &states, &Options::rk4(-1.0), Keep::Final);
    assert!(e.contains("dt = -1"), "{e}");
    let e = refuse(&vessels, &states, &Options::default(), Keep::Full);
    assert!(e.contains("t_eval"), "{e}");
    assert_eq!(control.finished.load(Ordering::Relaxed), 0);
}

#[test]
fn per_trajectory_spans_and_options() {
    let (vessels, states) = w2_like(3);
    let spans = [(0.0, 10.0), (0.0, 20.0), (5.0, 0.0)];
    let opts = [
        Options::rk4(0.1),
        Options::rk45(1e-9, 1e-9),
        Options::rk4(0.05),
    ];
    let res = run(
        &Batch {
            craft: PerTrajectory::Each(&vessels),
            states0: &states,
            t_span: PerTrajectory::Each(&spans),
            options: PerTrajectory::Each(&opts),
            keep: Keep::Final,
        },
        2,
    );
    assert_eq!(res.t_final, vec![10.0, 20.0, 0.0]);
    for i in 0..3 {
        let solo = simulate(&vessels[i], states[i], spans[i], &opts[i], &[]).unwrap();
        assert_eq!(res.states[i], *solo.last().unwrap());
    }
}

#[test]
fn a_cancelled_batch_marks_what_did_not_run() {
    let (vessels, states) = w2_like(5);
    let control = Control::default();
    control.cancel.store(true, Ordering::Relaxed);
    let opts = Options::rk4(0.1);
    let res = simulate_batch(
        &Batch::each(&vessels, &states, &(0.0, 10.0), &opts, Keep::Final),
        &control,
    )
    .unwrap();
    assert!(res.status.iter().all(|s| *s == Status::Cancelled));
}

#[test]
fn counts_beyond_their_limits_are_refused_before_any_work() {
    let (vessels, states) = reference::w2_spread(3);
    let opts = Options::rk4(0.05);
    let batch = Batch::each(&vessels, &states, &(0.0, 1.0), &opts, Keep::Final);
    for threads in [0, hydrobody::batch::MAX_THREADS + 1, usize::MAX] {
        let control = Control {
            threads: Some(threads),
            ..Control::default()
        };
        let e = simulate_batch(&batch, &control).unwrap_err();
        assert!(e.to_string().starts_with("threads = "), "{e}");
        assert_eq!(control.finished.load(Ordering::Relaxed), 0);
    }
    // Full trajectories of a tiny step over a long span: refused, not allocated.
    let tiny = Options::rk4(1e-9);
    let batch = Batch::each(&vessels, &states, &(0.0, 1.0e3), &tiny, Keep::Full);
    let e = simulate_batch(&batch, &Control::default()).unwrap_err();
    assert!(e.to_string().contains("MAX_BATCH_STATES"), "{e}");
    // max_steps beyond MAX_STEPS.
    let greedy = Options {
        max_steps: Some(hydrobody::ode::MAX_STEPS + 1),
        ..Options::rk4(0.05)
    };
    let e = simulate(&vessels[0], states[0], (0.0, 1.0), &greedy, &[]).unwrap_err();
    assert!(e.to_string().starts_with("max_steps = "), "{e}");
}

#[test]
fn validation_reads_every_trajectorys_options_and_the_limits_at_their_edge() {
    use hydrobody::batch::MAX_BATCH_STATES;
    let v = reference::v1();
    let s = State::from([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    // Per-trajectory options with a shared span: the second one is bad, and
    // it is the second one that is named.
    let opts = [Options::rk4(0.1), Options::rk4(-1.0)];
    let states = [s, s];
    let batch = Batch {
        craft: PerTrajectory::Shared(&v),
        states0: &states,
        t_span: PerTrajectory::Shared(&(0.0, 1.0)),
        options: PerTrajectory::Each(&opts),
        keep: Keep::Final,
    };
    let e = batch.validate().unwrap_err();
    assert_eq!(e.field(), Some("trajectory 1"), "{e}");
    // Shared options, per-trajectory spans: the second span is bad.
    let spans = [(0.0, 1.0), (0.0, f64::NAN)];
    let batch = Batch {
        t_span: PerTrajectory::Each(&spans),
        options: PerTrajectory::Shared(&opts[0]),
        ..batch
    };
    let e = batch.validate().unwrap_err();
    assert_eq!(e.field(), Some("trajectory 1"), "{e}");
    // keep = full: exactly MAX_BATCH_STATES states is allowed, one more is not.
    let n = 50;
    let states = vec![s; n];
    let per = MAX_BATCH_STATES / n;
    let full = |opts: &Options, span: &(f64, f64)| {
        Batch {
            craft: PerTrajectory::Shared(&v),
            states0: &states,
            t_span: PerTrajectory::Shared(span),
            options: PerTrajectory::Shared(opts),
            keep: Keep::Full,
        }
        .validate()
    };
    let t_eval =
        |k: usize| Options::rk45(1e-6, 1e-6).with_t_eval((0..k).map(|i| i as f64).collect());
    let span = (0.0, per as f64);
    assert_eq!(full(&t_eval(per), &span).unwrap().unwrap().len(), per);
    assert_eq!(
        full(&t_eval(per + 1), &span).unwrap_err().field(),
        Some("keep")
    );
    // An RK4 grid of `per` times over a span that does not start at 0.
    let dt = 0.5;
    let span = (10.0, 10.0 + dt * (per - 1) as f64);
    assert_eq!(full(&Options::rk4(dt), &span).unwrap().unwrap().len(), per);
    let longer = (10.0, 10.0 + dt * per as f64);
    let e = full(&Options::rk4(dt), &longer).unwrap_err();
    assert_eq!(e.field(), Some("keep"));
    // The message counts what the grid would have kept: per + 1 times.
    let counted = format!("{n} trajectories x {} output times", per + 1);
    assert!(e.to_string().contains(&counted), "{e}");
}

mod ships {
    use hydrobody::batch::{simulate_ship_batch, Control, Keep, PerTrajectory, ShipBatch};
    use hydrobody::marine::actuator::Actuator;
    use hydrobody::marine::command::{Command, ShipState};
    use hydrobody::marine::presets::{kvlcc2, kvlcc2_service_speed};
    use hydrobody::marine::ship::{simulate_ship, Ship};
    use hydrobody::ode::Options;
    use hydrobody::State;
    use std::sync::Arc;

    fn fleet() -> (Vec<Ship>, Vec<ShipState>) {
        let gear = Actuator::steering_gear(35f64.to_radians(), 2.32f64.to_radians(), 0.5).unwrap();
        let shaft = Actuator::shaft(40.0, 1.0, 0.0).unwrap();
        let base = Ship::new(&kvlcc2(1.0).unwrap(), gear, shaft).unwrap();
        let ships: Vec<Ship> = (0..7)
            .map(|i| {
                let delta = (-15.0 + 5.0 * i as f64).to_radians();
                base.clone()
                    .with_rudder_command(Command::Constant(delta))
                    .unwrap()
            })
            .collect();
        let u = kvlcc2_service_speed(1.0);
        let states = ships
            .iter()
            .map(|s| s.state(&State::from([0.0, 0.0, 0.0, u, 0.0, 0.0])))
            .collect();
        (ships, states)
    }

    #[test]
    fn a_batch_of_ships_is_each_ship_alone_whatever_the_threads() {
        let (ships, states) = fleet();
        // Both methods sail in SIMD lanes (on processors with them).
        for method in [Options::rk45(1e-8, 1e-8), Options::rk4(0.05)] {
            let opts = method.clone().with_t_eval(vec![0.0, 10.0, 60.0]);
            let batch = ShipBatch::each(&ships, &states, &(0.0, 60.0), &opts, Keep::Full);
            let with = |k| {
                let c = Control {
                    threads: Some(k),
                    ..Control::default()
                };
                simulate_ship_batch(&batch, &c).unwrap()
            };
            let (one, two) = (with(1), with(2));
            for (i, (a, b)) in one.iter().zip(&two).enumerate() {
                let solo = simulate_ship(&ships[i], states[i], (0.0, 60.0), &opts, &[]).unwrap();
                assert_eq!(a.as_ref().unwrap(), &solo);
                assert_eq!(b.as_ref().unwrap(), &solo);
            }
            // Final states only: the last state of the same runs.
            let finals = simulate_ship_batch(
                &ShipBatch {
                    keep: Keep::Final,
                    options: PerTrajectory::Shared(&method),
                    ..batch
                },
                &Control::default(),
            )
            .unwrap();
            for (i, f) in finals.iter().enumerate() {
                let f = f.as_ref().unwrap();
                let solo = simulate_ship(&ships[i], states[i], (0.0, 60.0), &method, &[]).unwrap();
                assert_eq!(f.y, vec![*solo.last().unwrap()]);
            }
        }
    }

    /// More ships than a block of lanes holds, of every kind: MMG ships
    /// (which sail in lanes) turning, zig-zagging and under an autopilot,
    /// by RK4 with step sizes of their own and by Dormand-Prince with
    /// tolerances of their own; an Abkowitz ship (the Mariner) and a ship
    /// in a current (which run on their own); and MMG ships the lanes hand
    /// back (a step limit by either method, a bad initial state). Each run
    /// is its solo run, to the bit.
    #[test]
    fn a_mixed_batch_of_ships_is_each_ship_alone_to_the_bit() {
        use hydrobody::environment::current::Current;
        use hydrobody::marine::command::{Autopilot, ZigZag};
        use hydrobody::ode::Status;
        let deg = f64::to_radians;
        let gear = |lag| Actuator::steering_gear(deg(35.0), deg(2.32), lag).unwrap();
        let shaft = Actuator::shaft(40.0, 1.0, 0.0).unwrap();
        let u = kvlcc2_service_speed(1.0);
        let mmg = kvlcc2(1.0).unwrap();
        let n = 41;
        let mut ships = Vec::new();
        let mut options = Vec::new();
        for i in 0..n {
            let lag = if i % 2 == 0 { 0.0 } else { 0.5 };
            let vessel = match i {
                5 => hydrobody::marine::presets::mariner().unwrap(),
                6 => mmg
                    .clone()
                    .with_current(Current::velocity(0.2, -0.1).unwrap()),
                _ => mmg.clone(),
            };
            let rudder = match i % 3 {
                0 => Command::Constant(deg(-35.0 + 1.7 * i as f64)),
                1 => Command::ZigZag(ZigZag::new(deg(10.0), deg(5.0), i % 4 == 1).unwrap()),
                _ if lag > 0.0 => Command::Autopilot(
                    Autopilot::new(deg(i as f64 - 20.0), 2.0, 10.0, 0.0).unwrap(),
                ),
                _ => Command::Constant(deg(20.0)),
            };
            let ship = Ship::new(&vessel, gear(lag), shaft)
                .unwrap()
                .with_rudder_command(rudder)
                .unwrap();
            ships.push(ship);
            let dt = [0.05, 0.1, 0.03][i % 3];
            let tol = [1e-6, 1e-8, 1e-10][i % 3];
            options.push(match i {
                7 | 8 | 20..=33 => Options::rk45(tol, tol),
                9 => Options {
                    max_steps: Some(300),
                    ..Options::rk4(dt)
                },
                11 => Options {
                    max_steps: Some(40),
                    ..Options::rk45(tol, tol)
                },
                _ => Options::rk4(dt),
            });
        }
        let mut states: Vec<ShipState> = ships
            .iter()
            .map(|s| s.state(&State::from([0.0, 0.0, 0.0, u, 0.0, 0.0])))
            .collect();
        states[5][3] = 7.0; // the Mariner at its own speed
        states[10][6] = 1.0; // beyond the gear's range
        let spans: Vec<(f64, f64)> = (0..n).map(|i| (0.0, 30.0 + i as f64)).collect();
        let batch = ShipBatch {
            craft: PerTrajectory::Each(&ships),
            states0: &states,
            t_span: PerTrajectory::Each(&spans),
            options: PerTrajectory::Each(&options),
            keep: Keep::Final,
        };
        let runs = simulate_ship_batch(&batch, &Control::default()).unwrap();
        for (i, run) in runs.iter().enumerate() {
            let last_only = Options {
                keep_steps: false,
                ..options[i].clone()
            };
            let solo = simulate_ship(&ships[i], states[i], spans[i], &last_only, &[]);
            match (run, solo) {
                (Ok(run), Ok(mut solo)) => {
                    // (The batch keeps the final state.)
                    solo.t.drain(..solo.t.len() - 1);
                    solo.y.drain(..solo.y.len() - 1);
                    assert_eq!(run.counts, solo.counts, "ship {i}");
                    assert!(run == &solo, "ship {i}: {run:?} against {solo:?}");
                    let want = if i == 9 || i == 11 {
                        Status::MaxSteps
                    } else {
                        Status::Success
                    };
                    assert_eq!(run.status, want, "ship {i}: {}", run.message);
                }
                (Err(e), Err(solo)) => {
                    assert_eq!(i, 10);
                    assert_eq!(e.to_string(), solo.to_string());
                }
                (run, solo) => panic!("ship {i}: {run:?} against {solo:?}"),
            }
        }
    }

    #[test]
    fn a_ship_batch_keeps_up_to_its_state_limit_and_not_one_more() {
        use hydrobody::batch::MAX_BATCH_STATES;
        let (ships, states) = fleet();
        let n = states.len();
        let per = MAX_BATCH_STATES / n;
        let at =
            |k: usize| Options::rk45(1e-6, 1e-6).with_t_eval((0..k).map(|i| i as f64).collect());
        let check = |opts: &Options| {
            ShipBatch::each(&ships, &states, &(0.0, 1.0e9), opts, Keep::Full).validate()
        };
        assert!(check(&at(per)).is_ok());
        assert_eq!(check(&at(per + 1)).unwrap_err().field(), Some("keep"));
    }

    #[test]
    fn a_bad_or_panicking_run_keeps_its_error_and_a_bad_batch_runs_nothing() {
        let (mut ships, mut states) = fleet();
        states[2][6] = 1.0; // a rudder beyond the gear's range
        ships[4] = ships[4]
            .clone()
            .with_rudder_command(Command::Function(Arc::new(|t, _| {
                assert!(t < 5.0, "the user's command gave up");
                0.1
            })))
            .unwrap();
        // By RK4 the ships sail in SIMD lanes, where the panic comes first
        // (the block is then run again ship by ship); by Dormand-Prince one
        // by one.
        for opts in [Options::rk4(0.05), Options::rk45(1e-8, 1e-8)] {
            let batch = ShipBatch::each(&ships, &states, &(0.0, 20.0), &opts, Keep::Final);
            let runs = simulate_ship_batch(&batch, &Control::default()).unwrap();
            assert_eq!(runs[2].as_ref().unwrap_err().field(), Some("state0[6]"));
            let e = runs[4].as_ref().unwrap_err().to_string();
            assert!(e.contains("panicked") && e.contains("gave up"), "{e}");
            for (i, run) in runs.iter().enumerate() {
                if i != 2 && i != 4 {
                    let solo = simulate_ship(&ships[i], states[i], (0.0, 20.0), &opts, &[]);
                    assert_eq!(run.as_ref().unwrap().y.last(), solo.unwrap().y.last());
                }
            }
        }
        let opts = Options::rk45(1e-8, 1e-8);
        let batch = ShipBatch::each(&ships, &states, &(0.0, 20.0), &opts, Keep::Final);
        let field = |b: ShipBatch<'_>| {
            simulate_ship_batch(&b, &Control::default())
                .unwrap_err()
                .field()
                .map(str::to_owned)
        };
        assert_eq!(
            field(ShipBatch {
                keep: Keep::Full,
                ..batch
            })
            .as_deref(),
            Some("keep")
        );
        assert_eq!(
            field(ShipBatch {
                craft: PerTrajectory::Each(&ships[..3]),
                ..batch
            })
            .as_deref(),
            Some("ships")
        );
        let c = Control {
            threads: Some(0),
            ..Control::default()
        };
        assert_eq!(
            simulate_ship_batch(&batch, &c).unwrap_err().field(),
            Some("threads")
        );
    }
}

#[test]
fn the_thread_count_is_allowed_up_to_its_limit_and_not_beyond() {
    use hydrobody::batch::MAX_THREADS;
    let (vessels, states) = w2_like(3);
    let opts = Options::rk4(0.5);
    let batch = Batch::each(&vessels, &states, &(0.0, 2.0), &opts, Keep::Final);
    let with = |k| {
        simulate_batch(
            &batch,
            &Control {
                threads: Some(k),
                ..Control::default()
            },
        )
    };
    assert_eq!(with(MAX_THREADS).unwrap(), with(1).unwrap());
    assert_eq!(with(MAX_THREADS + 1).unwrap_err().field(), Some("threads"));
    assert_eq!(with(0).unwrap_err().field(), Some("threads"));
}

#[test]
fn vessels_by_reference_run_as_vessels_by_value_and_their_count_is_checked() {
    let (vessels, states) = w2_like(40);
    let refs: Vec<&Vessel> = vessels.iter().collect();
    let opts = Options::rk4(0.05);
    let span = (0.0, 20.0);
    fn by<'a>(
        v: PerTrajectory<'a, Vessel>,
        states: &'a [State],
        span: &'a (f64, f64),
        opts: &'a Options,
    ) -> Batch<'a> {
        Batch {
            craft: v,
            states0: states,
            t_span: PerTrajectory::Shared(span),
            options: PerTrajectory::Shared(opts),
            keep: Keep::Final,
        }
    }
    let owned = run(&by(PerTrajectory::Each(&vessels), &states, &span, &opts), 2);
    let borrowed = run(&by(PerTrajectory::EachRef(&refs), &states, &span, &opts), 2);
    assert_eq!(owned, borrowed);
    // Each trajectory its own vessel: not all the same.
    assert_ne!(owned.states[0], owned.states[1]);
    let short = by(PerTrajectory::EachRef(&refs[..39]), &states, &span, &opts);
    let e = simulate_batch(&short, &Control::default())
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("vessels: expected 40"), "{e}");
}
