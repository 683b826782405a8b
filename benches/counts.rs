//! The workloads that the instruction-count guard counts (`.ci/counts`),
//! one per run of this program, each once:
//!
//!     cargo bench --bench counts --no-run
//!     valgrind --tool=callgrind --collect-atstart=no \
//!         --toggle-collect='*counted*' <binary> w1_rk4
//!
//! Each workload's setup (vessels, spreads, options) runs outside its
//! `counted` call, so callgrind counts only the run itself. Under valgrind
//! the processor it emulates has AVX2 and FMA at most, so the kernel takes
//! the same paths on any x86_64 host that has them: the counts repeat.
//! Without an argument it lists the workloads.

use std::hint::black_box;

use hydrobody::batch::{simulate_batch, Batch, Control, Keep};
use hydrobody::vessel::reference::{v1, w1_initial_state, w2_spread, W1_SPAN};
use hydrobody::{simulate, Options, State};

/// The workloads, by name: what each runs is in its function's doc.
const WORKLOADS: [(&str, fn()); 5] = [
    ("w1_rk4", w1_rk4),
    ("w1_rk45", w1_rk45),
    ("w2_block", w2_block),
    ("kvlcc2_turn", kvlcc2_turn),
    ("kvlcc2_zigzag", kvlcc2_zigzag),
];

/// The measured call: callgrind collects from its entry to its return
/// (`--toggle-collect`), so it must stay a call of its own.
#[inline(never)]
fn counted<T>(run: impl FnOnce() -> T) -> T {
    black_box(run())
}

/// W1 by RK4: V1 turning for 600 s, dt = 0.05 s (12,000 steps), every
/// second kept (601 outputs).
fn w1_rk4() {
    let vessel = v1();
    let options = Options::rk4(0.05).with_t_eval((0..=600).map(f64::from).collect());
    counted(|| simulate(&vessel, w1_initial_state(), W1_SPAN, &options, &[]).unwrap());
}

/// W1 by Dormand-Prince, rtol = atol = 1e-8, every second kept.
fn w1_rk45() {
    let vessel = v1();
    let options = Options::rk45(1e-8, 1e-8).with_t_eval((0..=600).map(f64::from).collect());
    counted(|| simulate(&vessel, w1_initial_state(), W1_SPAN, &options, &[]).unwrap());
}

/// One block of W2: 64 members of its spread in SIMD lanes, RK4 dt = 0.05 s
/// over 100 s (2,000 steps each), final states, one thread. Run inside a
/// pool of one thread, so that the batch runs on the thread that entered
/// `counted` (callgrind's toggle is a thread's own).
fn w2_block() {
    let (vessels, states) = w2_spread(64);
    let options = Options::rk4(0.05);
    let span = (0.0, 100.0);
    let batch = Batch::each(&vessels, &states, &span, &options, Keep::Final);
    let control = Control {
        threads: Some(1),
        ..Control::default()
    };
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    pool.install(|| counted(|| simulate_batch(&batch, &control).unwrap()));
}

/// KVLCC2 (model scale, MMG) with its rudder at 35 degrees from the start,
/// 200 s by Dormand-Prince at rtol = atol = 1e-6, read at 2001 times
/// (shipmmg's output grid in `benches/compare.py`).
fn kvlcc2_turn() {
    use hydrobody::marine::presets::{kvlcc2, kvlcc2_service_speed};
    use hydrobody::marine::trials::with_rudder;
    let ship = kvlcc2(1.0).unwrap();
    let u = kvlcc2_service_speed(1.0);
    let turn = with_rudder(&ship, 35f64.to_radians()).unwrap();
    let s0 = State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]);
    let t_eval = (0..=2000).map(|i| f64::from(i) * 0.1).collect();
    let options = Options::rk45(1e-6, 1e-6).with_t_eval(t_eval);
    counted(|| simulate(&turn, s0, (0.0, 200.0), &options, &[]).unwrap());
}

/// KVLCC2's 10/10 zig-zag trial at model scale, four reversals, its
/// steering gear at the model's rudder rate: the events (reversals, heading
/// extremes) and the gear's ramps.
fn kvlcc2_zigzag() {
    use hydrobody::marine::presets::{kvlcc2, kvlcc2_rudder_rate, kvlcc2_service_speed};
    use hydrobody::marine::trials::zigzag;
    let ship = kvlcc2(1.0).unwrap();
    let u = kvlcc2_service_speed(1.0);
    let a = 10f64.to_radians();
    let rate = Some(kvlcc2_rudder_rate(1.0));
    counted(|| zigzag(&ship, u, a, a, true, 4, rate).unwrap());
}

fn main() {
    // `cargo bench` passes `--bench`; the workload is the first other word.
    let name = std::env::args().skip(1).find(|a| !a.starts_with("--"));
    match name.and_then(|n| WORKLOADS.iter().find(|(w, _)| *w == n)) {
        Some((_, run)) => run(),
        None => {
            for (w, _) in WORKLOADS {
                println!("{w}");
            }
        }
    }
}
