//! What a run of a scenario comes to: the figures of a report.

use crate::error::{Error, Result};
use crate::integrate::{Counts, Status};
use crate::simulate::{work_of_forces, Trajectory};
use crate::state::State;
use crate::vessel::Vessel;

/// What a run of a scenario comes to, for a report.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// How the run ended.
    pub status: Status,
    /// The integrator's account.
    pub message: String,
    /// The last time reached (s).
    pub t_final: f64,
    /// The last state.
    pub final_state: State,
    /// Speed over ground `sqrt(u^2 + v^2)` at the end (m/s).
    pub speed: f64,
    /// Yaw rate at the end (rad/s).
    pub turning_rate: f64,
    /// Diameter of the steady turn `2 U / |r|` (m), when the last tenth of the
    /// run holds `U` and `r` within 0.1 % (`None` otherwise).
    pub turning_diameter: Option<f64>,
    /// Steps attempted, accepted, rejected; right-hand-side evaluations.
    pub counts: Counts,
    /// Energy at the start and at the end (J).
    pub energy: (f64, f64),
    /// Work of the non-conservative forces over the run (J).
    pub work: f64,
    /// `E(end) - E(start) - W` (J): zero up to the integration error.
    pub energy_residual: f64,
}

/// Summarises a run of `vessel` (made with dense output).
///
/// # Errors
/// [`Error::InvalidArgument`] for a trajectory with no points (a run with an
/// empty `t_eval`): there is nothing to summarise.
pub fn summarise(vessel: &Vessel, run: &Trajectory) -> Result<Summary> {
    let (Some(&last), Some(&t0), Some(&t_final)) = (run.last(), run.t.first(), run.t.last()) else {
        return Err(Error::InvalidArgument {
            field: "trajectory".into(),
            reason: "has no points (a run with an empty t_eval): nothing to summarise".into(),
        });
    };
    let speed = last[3].hypot(last[4]);
    let tail_start = t_final - 0.1 * (t_final - t0);
    let tail: Vec<&State> = run
        .t
        .iter()
        .zip(&run.y)
        .filter(|(t, _)| (**t - tail_start) * (t_final - t0).signum() >= 0.0)
        .map(|(_, s)| s)
        .collect();
    let steady = tail.len() >= 3
        && last[5] != 0.0
        && tail.iter().all(|s| {
            ((s[5] - last[5]) / last[5]).abs() < 1e-3
                && (s[3].hypot(s[4]) - speed).abs() < 1e-3 * speed.max(f64::MIN_POSITIVE)
        });
    let e0 = vessel.energy(&run.y[0]);
    let e1 = vessel.energy(&last);
    let work = run
        .dense
        .as_ref()
        .map_or(f64::NAN, |d| work_of_forces(vessel, d));
    Ok(Summary {
        status: run.status,
        message: run.message.clone(),
        t_final,
        final_state: last,
        speed,
        turning_rate: last[5],
        turning_diameter: steady.then(|| 2.0 * speed / last[5].abs()),
        counts: run.counts,
        energy: (e0, e1),
        work,
        energy_residual: e1 - e0 - work,
    })
}
