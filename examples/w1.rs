//! Workload W1: the reference vessel V1 turning for 600 s, by RK4 or RK45,
//! repeated so that profilers and timers have something to hold:
//!
//!     cargo run --release --example w1 -- rk45 1000
//!
//! Prints the final state and the best time of the runs.
use hydrobody::vessel::reference::{v1, w1_initial_state, W1_SPAN};
use hydrobody::{simulate, Options};

fn main() -> Result<(), hydrobody::Error> {
    let args: Vec<String> = std::env::args().collect();
    let method = args.get(1).map_or("rk4", String::as_str);
    let runs: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(100);
    let vessel = v1();
    let t_eval: Vec<f64> = (0..=600).map(f64::from).collect();
    let options = match method {
        "rk45" => Options::rk45(1e-8, 1e-8).with_t_eval(t_eval),
        _ => Options::rk4(0.05).with_t_eval(t_eval),
    };
    let mut best = std::time::Duration::MAX;
    let mut last = None;
    for _ in 0..runs.max(1) {
        let start = std::time::Instant::now();
        let run = simulate(&vessel, w1_initial_state(), W1_SPAN, &options, &[])?;
        best = best.min(start.elapsed());
        last = Some(run);
    }
    let run = last.expect("at least one run");
    let s = run.last().expect("a run has its initial state");
    println!(
        "W1 {method}: {} after {} steps; final x = {:.6} m, y = {:.6} m, heading = {:.6} rad",
        run.status.name(),
        run.counts.steps,
        s[0],
        s[1],
        s[2]
    );
    println!("best of {runs} runs: {best:?}");
    Ok(())
}
