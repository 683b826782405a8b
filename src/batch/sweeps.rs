//! Sweeps of trials over many cases in parallel, above both the trials and
//! the thread pool.

use crate::error::Result;
use crate::vessel::Vessel;

use crate::marine::trials::{turning_circle, TurningCircle};

/// One case of a sweep: a ship, its approach speed (m/s) and its rudder
/// angle (rad).
#[derive(Debug, Clone)]
pub struct TurningCase {
    /// The ship (with a manoeuvring model).
    pub vessel: Vessel,
    /// The approach speed (m/s).
    pub approach_speed: f64,
    /// The rudder angle (rad, positive to starboard).
    pub rudder: f64,
}

/// Turning circles over a sweep of cases (rudder angles, speeds, perturbed
/// coefficients for an uncertainty study), in parallel on `threads` threads
/// (`None`: all cores; at most [`MAX_THREADS`](crate::batch::MAX_THREADS)),
/// each exactly as [`turning_circle`] computes it alone, so the result does
/// not depend on the thread count. A case that fails gets its error; the
/// others are untouched.
///
/// # Errors
/// `threads` outside `[1, MAX_THREADS]`, or the thread pool not starting.
pub fn turning_circle_sweep(
    cases: &[TurningCase],
    rudder_rate: Option<f64>,
    t_max: f64,
    threads: Option<usize>,
) -> Result<Vec<Result<TurningCircle>>> {
    use rayon::prelude::*;
    let run = || -> Vec<Result<TurningCircle>> {
        cases
            .par_iter()
            .map(|c| turning_circle(&c.vessel, c.approach_speed, c.rudder, rudder_rate, t_max))
            .collect()
    };
    super::in_pool(threads, run)
}
