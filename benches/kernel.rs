//! Criterion benchmarks of the kernel on the standard workloads (see
//! `benches/README.md`): one right-hand side, one RK4 step, one RK45 step,
//! W1 with RK4 and with RK45, and the W2 batch on 1 and 2 threads.
//!
//!     cargo bench --bench kernel

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};

use hydrobody::batch::{simulate_batch, Batch, Control, Keep};
use hydrobody::integrate::{dopri5_step, rk4_step, Options};
use hydrobody::reference::{v1, w1_initial_state, w2_spread, W1_SPAN};
use hydrobody::{simulate, State};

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
    let (vessels, states) = w2_spread(10_000);
    let opts = Options::rk4(0.05);
    let batch = Batch::each(&vessels, &states, &(0.0, 100.0), &opts, Keep::Final);
    let mut g = c.benchmark_group("W2");
    g.sample_size(10);
    for threads in [1, 2] {
        g.bench_function(
            format!("rk4 10000 x 2000 steps, {threads} thread(s)"),
            |b| {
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

criterion_group!(benches, single_evaluations, w1, w2);
criterion_main!(benches);
