//! Criterion benchmarks of the kernel on the standard workloads (see
//! `benches/README.md`): one right-hand side (still water, in a current, in
//! a current and a wind), one RK4 step, one RK45 step,
//! W1 with RK4 and with RK45, the W2 batch on 1 and 2 threads, W2 by RK45 in
//! lanes and one by one, KVLCC2's
//! 35-degree turn (the MMG model) alone and as the whole trial, and
//! batches of KVLCC2 vessels and of KVLCC2 ships (steering gear and shaft)
//! in lanes and one by one.
//!
//!     cargo bench --bench kernel

use std::hint::black_box;
use std::sync::LazyLock;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

use hydrobody::batch::{simulate_batch, Batch, Control, Keep};
use hydrobody::ode::{dopri5_step, rk4_step, Options};
use hydrobody::vessel::reference::{v1, w1_initial_state, w2_spread, W1_SPAN};
use hydrobody::{simulate, State, Vessel};

/// W2's 10,000 vessels and initial states, built the first time a selected
/// benchmark uses them. Criterion calls every group's function whatever the
/// filter, and only a selected benchmark's closure: built in a group's
/// function, the spread (about 250 M instructions) was built twice in every
/// run, whichever benchmark it measured.
static W2_SPREAD: LazyLock<(Vec<Vessel>, Vec<State>)> = LazyLock::new(|| w2_spread(10_000));

fn w1_t_eval() -> Vec<f64> {
    (0..=600).map(f64::from).collect()
}

fn single_evaluations(c: &mut Criterion) {
    let vessel = v1();
    let s = State::from([12.0, -3.0, 0.7, 1.9, -0.2, 0.02]);
    let f = vessel.derivative(0.0, &s);
    c.bench_function("rhs/V1", |b| {
        b.iter(|| vessel.derivative(black_box(1.0), black_box(&s)))
    });
    // The same vessel in a uniform current, and in a current and a wind
    // (Blendermann's offshore supply vessel, 15 m/s on the quarter).
    let in_current =
        v1().with_current(hydrobody::environment::current::Current::velocity(0.6, -0.3).unwrap());
    c.bench_function("rhs/V1 in a current", |b| {
        b.iter(|| in_current.derivative(black_box(1.0), black_box(&s)))
    });
    let wind = hydrobody::forces::Wind::try_from(hydrobody::forces::WindParameters {
        speed: 15.0,
        coming_from: None,
        coming_from_deg: Some(135.0),
        frontal_area: 250.0,
        lateral_area: 900.0,
        length: 76.0,
        rho_air: None,
        gusts: None,
        coefficients: hydrobody::forces::WindCoefficients::Blendermann {
            ship: hydrobody::forces::BlendermannShip::OffshoreSupply,
            s_l: 3.0,
        },
    })
    .unwrap();
    let in_weather = in_current.clone().with_force(wind);
    c.bench_function("rhs/V1 in a current and a wind", |b| {
        b.iter(|| in_weather.derivative(black_box(1.0), black_box(&s)))
    });
    c.bench_function("step/rk4 V1 dt=0.05", |b| {
        b.iter(|| rk4_step(&vessel, black_box(1.0), black_box(&s), black_box(&f), 0.05))
    });
    c.bench_function("step/rk45 V1 h=5", |b| {
        b.iter(|| dopri5_step(&vessel, black_box(1.0), black_box(&s), black_box(&f), 5.0))
    });
}

fn w1(c: &mut Criterion) {
    let vessel = v1();
    let rk4 = Options::rk4(0.05).with_t_eval(w1_t_eval());
    let rk45 = Options::rk45(1e-8, 1e-8).with_t_eval(w1_t_eval());
    let mut g = c.benchmark_group("W1");
    g.bench_function("rk4 dt=0.05 (12000 steps, 601 outputs)", |b| {
        b.iter(|| simulate(&vessel, w1_initial_state(), W1_SPAN, &rk4, &[]).unwrap())
    });
    g.bench_function("rk45 rtol=atol=1e-8 (601 outputs)", |b| {
        b.iter(|| simulate(&vessel, w1_initial_state(), W1_SPAN, &rk45, &[]).unwrap())
    });
    g.finish();
}

fn w2(c: &mut Criterion) {
    let opts = Options::rk4(0.05);
    let span = (0.0, 100.0);
    let mut g = c.benchmark_group("W2");
    g.sample_size(10);
    for threads in [1, 2] {
        g.bench_function(
            format!("rk4 10000 x 2000 steps, {threads} thread(s)"),
            |b| {
                let (vessels, states) = &*W2_SPREAD;
                let batch = Batch::each(vessels, states, &span, &opts, Keep::Final);
                b.iter_batched(
                    || Control {
                        threads: Some(threads),
                        ..Control::default()
                    },
                    |control| simulate_batch(&batch, &control).unwrap(),
                    BatchSize::SmallInput,
                )
            },
        );
    }
    g.finish();
}

/// W2's 10,000 vessels over 100 s by Dormand-Prince at rtol = atol = 1e-8,
/// one thread: in lanes (a shared span) and one trajectory at a time (the
/// same span given per trajectory, which keeps the batch out of the lanes).
/// The members take different numbers of steps. Final states, then the
/// states at 101 output times (every second, interpolated inside steps):
/// all of them kept, or the last (which records them all the same, so that
/// it can be compared with one by one).
fn w2_rk45(c: &mut Criterion) {
    use hydrobody::batch::PerTrajectory;
    let opts = Options::rk45(1e-8, 1e-8);
    let every_second = opts.clone().with_t_eval((0..=100).map(f64::from).collect());
    let span = (0.0, 100.0);
    let mut g = c.benchmark_group("W2 RK45");
    g.sample_size(10);
    // (name, options, what is kept, whether one by one)
    for (name, opts, keep, one_by_one) in [
        ("final states, lanes", &opts, Keep::Final, false),
        ("final states, one by one", &opts, Keep::Final, true),
        ("101 times kept, lanes", &every_second, Keep::Full, false),
        (
            "101 times, last kept, lanes",
            &every_second,
            Keep::Final,
            false,
        ),
        (
            "101 times, last kept, one by one",
            &every_second,
            Keep::Final,
            true,
        ),
    ] {
        g.bench_function(format!("rk45 1e-8 10000 x 100 s, 1 thread, {name}"), |b| {
            let (vessels, states) = &*W2_SPREAD;
            // Spans given one per trajectory make the batch run them one by
            // one (built only for those variants).
            let spans = if one_by_one {
                vec![span; states.len()]
            } else {
                Vec::new()
            };
            let shared = Batch::each(vessels, states, &span, opts, keep);
            let batch = if one_by_one {
                Batch {
                    t_span: PerTrajectory::Each(&spans),
                    ..shared
                }
            } else {
                shared
            };
            b.iter(|| one_thread(&batch))
        });
    }
    g.finish();
}

/// `batch` run on one thread.
fn one_thread(batch: &Batch<'_>) -> hydrobody::batch::BatchResult {
    let control = Control {
        threads: Some(1),
        ..Control::default()
    };
    simulate_batch(batch, &control).unwrap()
}

fn kvlcc2_turning(c: &mut Criterion) {
    use hydrobody::marine::presets::{kvlcc2, kvlcc2_rudder_rate, kvlcc2_service_speed};
    use hydrobody::marine::trials::{turning_circle, with_rudder};
    let ship = kvlcc2(1.0).unwrap();
    let u = kvlcc2_service_speed(1.0);
    let turn = with_rudder(&ship, 35f64.to_radians()).unwrap();
    let s0 = State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]);
    let mut g = c.benchmark_group("KVLCC2");
    for tol in [1e-6, 1e-8] {
        let opts = Options::rk45(tol, tol);
        g.bench_function(
            format!("35 deg turn, model scale, 200 s, rtol=atol={tol:e}"),
            |b| b.iter(|| simulate(&turn, s0, (0.0, 200.0), &opts, &[]).unwrap()),
        );
    }
    let rate = Some(kvlcc2_rudder_rate(1.0));
    g.bench_function(
        "turning circle trial to steady state (540 deg, steering gear)",
        |b| b.iter(|| turning_circle(&ship, u, 35f64.to_radians(), rate, 1.0e4).unwrap()),
    );
    g.finish();
}

/// 256 KVLCC2 models (MMG) at rudder angles across +-35 deg from the
/// service speed, 100 s, final states, one thread: in SIMD lanes (a shared
/// span) and one trajectory at a time (the same span given per
/// trajectory, which keeps the batch out of the lanes), by RK4 (dt = 0.05 s,
/// 2,000 steps) and by Dormand-Prince (rtol = atol = 1e-8).
fn kvlcc2_batch(c: &mut Criterion) {
    use hydrobody::batch::PerTrajectory;
    use hydrobody::marine::presets::{kvlcc2, kvlcc2_service_speed};
    use hydrobody::marine::trials::with_rudder;
    let ship = kvlcc2(1.0).unwrap();
    let u = kvlcc2_service_speed(1.0);
    let m = 256;
    let vessels: Vec<_> = (0..m)
        .map(|i| {
            let delta = 35f64.to_radians() * (2.0 * i as f64 / (m - 1) as f64 - 1.0);
            with_rudder(&ship, delta).unwrap()
        })
        .collect();
    let states = vec![State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]); m];
    let span = (0.0, 100.0);
    let spans = vec![span; m];
    let mut g = c.benchmark_group("KVLCC2 batch");
    g.sample_size(10);
    for (method, opts) in [
        ("rk4 dt=0.05", Options::rk4(0.05)),
        ("rk45 1e-8", Options::rk45(1e-8, 1e-8)),
    ] {
        let lanes = Batch::each(&vessels, &states, &span, &opts, Keep::Final);
        let one_by_one = Batch {
            t_span: PerTrajectory::Each(&spans),
            ..lanes
        };
        for (name, batch) in [("lanes", lanes), ("one by one", one_by_one)] {
            g.bench_function(format!("{method}, 256 x 100 s, 1 thread, {name}"), |b| {
                b.iter(|| one_thread(&batch))
            });
        }
    }
    g.finish();
}

/// 256 KVLCC2 ships (MMG model, a rate-limited steering gear and a shaft,
/// the rudder and propeller speed states) from the service speed, 100 s
/// by RK4 (dt = 0.05 s) and by Dormand-Prince (rtol = atol = 1e-8), final
/// states, one thread: half of them turning
/// (rudder commands across +-35 deg), half zig-zagging (10/10 to 20/20
/// deg), each stretch between the gear's switches ended at a located
/// event. In SIMD lanes (`simulate_ship_batch`) and one ship at a time
/// (`simulate_ship` in a loop, what the batch did before the lanes).
fn kvlcc2_ship_batch(c: &mut Criterion) {
    use hydrobody::batch::{simulate_ship_batch, ShipBatch};
    use hydrobody::marine::actuator::Actuator;
    use hydrobody::marine::command::{Command, ZigZag};
    use hydrobody::marine::presets::{kvlcc2, kvlcc2_rudder_rate, kvlcc2_service_speed};
    use hydrobody::marine::ship::{simulate_ship, Ship};
    let deg = f64::to_radians;
    let vessel = kvlcc2(1.0).unwrap();
    let u = kvlcc2_service_speed(1.0);
    let gear = Actuator::steering_gear(deg(35.0), kvlcc2_rudder_rate(1.0), 0.0).unwrap();
    let shaft = Actuator::shaft(40.0, 1.0, 0.0).unwrap();
    let m = 256;
    let ships: Vec<Ship> = (0..m)
        .map(|i| {
            let x = i as f64 / (m - 1) as f64;
            let rudder = if i % 2 == 0 {
                Command::Constant(deg(35.0) * (2.0 * x - 1.0))
            } else {
                let a = deg(10.0 + 10.0 * x);
                Command::ZigZag(ZigZag::new(a, a, i % 4 == 1).unwrap())
            };
            Ship::new(&vessel, gear, shaft)
                .unwrap()
                .with_rudder_command(rudder)
                .unwrap()
        })
        .collect();
    let states: Vec<_> = ships
        .iter()
        .map(|s| s.state(&State::from([0.0, 0.0, 0.0, u, 0.0, 0.0])))
        .collect();
    let span = (0.0, 100.0);
    let control = Control {
        threads: Some(1),
        ..Control::default()
    };
    let mut g = c.benchmark_group("KVLCC2 ship batch");
    g.sample_size(10);
    for (name, method) in [
        ("rk4 dt=0.05", Options::rk4(0.05)),
        ("rk45 rtol=atol=1e-8", Options::rk45(1e-8, 1e-8)),
    ] {
        let options = Options {
            keep_steps: false,
            ..method
        };
        let batch = ShipBatch::each(&ships, &states, &span, &options, Keep::Final);
        g.bench_function(format!("{name}, 256 x 100 s, 1 thread, lanes"), |b| {
            b.iter(|| simulate_ship_batch(&batch, &control).unwrap())
        });
        g.bench_function(format!("{name}, 256 x 100 s, 1 thread, one by one"), |b| {
            b.iter(|| {
                ships
                    .iter()
                    .zip(&states)
                    .map(|(s, s0)| simulate_ship(s, *s0, span, &options, &[]).unwrap())
                    .collect::<Vec<_>>()
            })
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    single_evaluations,
    w1,
    w2,
    w2_rk45,
    kvlcc2_turning,
    kvlcc2_batch,
    kvlcc2_ship_batch
);
criterion_main!(benches);
