//! Workload W2's shape: 10,000 V1 trajectories over 100 s by RK4 with
//! dt = 0.05 s, final states only, repeated so that profilers and timers have
//! something to hold:
//!
//!     cargo run --release --example w2 -- 2 5
//!
//! (threads, runs). The parameters are spread by `reference::w2_spread` (a
//! fixed low-discrepancy sequence, not W2's numpy draws). Prints the mean
//! final surge and the best time of the runs.
use hydrobody::batch::{simulate_batch, Batch, Control, Keep};
use hydrobody::vessel::reference::w2_spread;
use hydrobody::Options;

fn main() -> Result<(), hydrobody::Error> {
    let args: Vec<String> = std::env::args().collect();
    let threads: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(1);
    let runs: u32 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(3);
    let n = 10_000;
    let (vessels, states) = w2_spread(n);
    let options = Options::rk4(0.05);
    let batch = Batch::each(&vessels, &states, &(0.0, 100.0), &options, Keep::Final);
    let control = Control {
        threads: Some(threads),
        ..Control::default()
    };
    let mut best = std::time::Duration::MAX;
    let mut mean_u = 0.0;
    for _ in 0..runs.max(1) {
        let start = std::time::Instant::now();
        let result = simulate_batch(&batch, &control)?;
        best = best.min(start.elapsed());
        mean_u = result.states.iter().map(|s| s[3]).sum::<f64>() / n as f64;
    }
    println!("W2 shape, {threads} thread(s): mean final surge {mean_u:.6} m/s");
    println!(
        "best of {runs} runs: {best:?} ({:.1} ns a step)",
        best.as_secs_f64() / 2e7 * 1e9
    );
    Ok(())
}
