//! What a run of a scenario comes to: the figures of a report.

use crate::body::state::State;
use crate::error::{Error, Result};
use crate::ode::{Counts, Status};
use crate::vessel::trajectory::{work_of_forces, Trajectory};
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

impl Summary {
    /// The change of energy over the run, `E(end) - E(start)` (J).
    #[must_use]
    pub fn energy_change(&self) -> f64 {
        self.energy.1 - self.energy.0
    }

    /// The energy residual relative to the larger of `|E(end) - E(start)|`
    /// and `|W|` (the smallest positive normal number when both are 0).
    #[must_use]
    pub fn relative_energy_residual(&self) -> f64 {
        let scale = self
            .energy_change()
            .abs()
            .max(self.work.abs())
            .max(f64::MIN_POSITIVE);
        self.energy_residual / scale
    }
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
    // The last tenth of the run, in either direction of time.
    let tenth = 0.1 * (t_final - t0).abs();
    let tail: Vec<&State> = run
        .t
        .iter()
        .zip(&run.y)
        .filter(|&(&t, _)| (t_final - t).abs() <= tenth)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::added_mass::AddedMass;
    use crate::body::RigidBody;
    use crate::forces::LinearDamping;
    use crate::ode::Options;
    use crate::vessel::trajectory::simulate;

    /// A body with `M = diag(1100, 1800, 700)` (no offset centre of gravity,
    /// no coupling): `T = (1100 u^2 + 1800 v^2 + 700 r^2) / 2`.
    fn diagonal_vessel() -> Vessel {
        Vessel::new(
            RigidBody::new(1000.0, 0.0, 0.0, 500.0).unwrap(),
            AddedMass::symmetric_body(100.0, 800.0, 0.0, 200.0).unwrap(),
        )
        .unwrap()
    }

    /// A made-up run: 21 points `t0 + 0.5 k (t1 - t0) / 10`, the velocities
    /// `(u, v, r)` at each from `nu(t)`; no dense output.
    fn run_of(t0: f64, t1: f64, nu: impl Fn(f64) -> [f64; 3]) -> Trajectory {
        let t: Vec<f64> = (0..=20)
            .map(|k| t0 + f64::from(k) * (t1 - t0) / 20.0)
            .collect();
        let y = t
            .iter()
            .map(|&t| {
                let [u, v, r] = nu(t);
                State::from([t, 0.0, 0.0, u, v, r])
            })
            .collect();
        Trajectory {
            t,
            y,
            status: Status::MaxSteps,
            message: "made up".into(),
            counts: Counts {
                rhs_evaluations: 7,
                steps: 3,
                accepted: 2,
                rejected: 1,
            },
            events: Vec::new(),
            dense: None,
            stiffness_detected_at: None,
            warnings: Vec::new(),
        }
    }

    /// Steady at `(3, 4, r)` (U = 5 m/s) from `t_steady` on, turning slower
    /// before.
    fn turn_from(t_steady: f64, r: f64, forward: bool) -> impl Fn(f64) -> [f64; 3] {
        move |t| {
            let steady = if forward {
                t >= t_steady
            } else {
                t <= t_steady
            };
            if steady {
                [3.0, 4.0, r]
            } else {
                [2.0, 1.0, 0.5 * r]
            }
        }
    }

    #[test]
    fn a_run_with_no_points_is_refused() {
        let mut run = run_of(0.0, 1.0, |_| [1.0, 0.0, 0.0]);
        run.t.clear();
        run.y.clear();
        let e = summarise(&diagonal_vessel(), &run).expect_err("nothing to summarise");
        assert!(e.to_string().contains("trajectory"), "{e}");
    }

    /// Over (10, 20) the last tenth is t >= 19: 19, 19.5 and 20, exactly the
    /// three points a steady turn needs; the turn `2 U / |r|` = 1000 m.
    #[test]
    fn a_turn_steady_over_the_last_tenth_has_its_diameter() {
        let vessel = diagonal_vessel();
        let run = run_of(10.0, 20.0, turn_from(19.0, -0.01, true));
        let s = summarise(&vessel, &run).unwrap();
        assert_eq!((s.speed, s.turning_rate), (5.0, -0.01));
        assert!((s.turning_diameter.unwrap() - 1000.0).abs() < 1e-9, "{s:?}");
        assert_eq!((s.t_final, s.final_state), (20.0, run.y[20]));
        assert_eq!(
            (s.status, s.message.as_str(), s.counts),
            (Status::MaxSteps, "made up", run.counts)
        );
        // E = T: (1100 * 4 + 1800 * 1 + 700 * 0.005^2) / 2 at the start,
        // (1100 * 9 + 1800 * 16 + 700 * 1e-4) / 2 at the end.
        let (e0, e1) = (3100.0 + 0.00875, 19350.0 + 0.035);
        assert!(
            (s.energy.0 - e0).abs() < 1e-9 && (s.energy.1 - e1).abs() < 1e-9,
            "{s:?}"
        );
        // No dense output, so no work and no residual.
        assert!(s.work.is_nan() && s.energy_residual.is_nan());
    }

    /// Backwards over (20, 10) the last tenth is t <= 11.
    #[test]
    fn a_backward_run_takes_its_last_tenth_at_the_low_end() {
        let run = run_of(20.0, 10.0, turn_from(11.0, 0.02, false));
        let s = summarise(&diagonal_vessel(), &run).unwrap();
        assert!((s.turning_diameter.unwrap() - 500.0).abs() < 1e-9, "{s:?}");
    }

    /// Two steady points are not enough; no yaw rate is no turn; the
    /// tolerances are 0.1 % of `r` and of `U`.
    #[test]
    fn a_turn_is_steady_only_on_three_points_within_a_tenth_of_a_percent() {
        let vessel = diagonal_vessel();
        let diameter = |run: &Trajectory| summarise(&vessel, run).unwrap().turning_diameter;
        assert_eq!(
            diameter(&run_of(10.0, 20.0, turn_from(19.25, 0.01, true))),
            None
        );
        assert_eq!(diameter(&run_of(10.0, 20.0, |_| [3.0, 4.0, 0.0])), None);
        // r within 0.09 % over the tail, then 0.11 %.
        for (dr, steady) in [(0.9e-3, true), (1.1e-3, false)] {
            let run = run_of(10.0, 20.0, |t| [3.0, 4.0, 0.01 * (1.0 + dr * (20.0 - t))]);
            assert_eq!(diameter(&run).is_some(), steady, "dr = {dr}");
        }
        // U within 0.09 % over the tail (dU = 4.5e-3 m/s of 5), then 0.11 %.
        for (du, steady) in [(0.9e-3, true), (1.1e-3, false)] {
            let run = run_of(10.0, 20.0, |t| {
                [
                    3.0 * (1.0 + du * (20.0 - t)),
                    4.0 * (1.0 + du * (20.0 - t)),
                    0.01,
                ]
            });
            assert_eq!(diameter(&run).is_some(), steady, "du = {du}");
        }
        // Exactly 0.1 % is not within it: 1 in 1000, in r and then in U.
        let r_edge = run_of(10.0, 20.0, |t| {
            [3.0, 4.0, if t < 20.0 { 1001.0 } else { 1000.0 }]
        });
        assert_eq!(diameter(&r_edge), None);
        let u_edge = run_of(10.0, 20.0, |t| {
            [if t < 20.0 { 1001.0 } else { 1000.0 }, 0.0, 0.01]
        });
        assert_eq!(diameter(&u_edge), None);
    }

    /// Pure surge under linear damping: `u = exp(-t / 10)`, so the damping's
    /// work over (0, 10) is `E(10) - E(0) = 550 (e^-2 - 1)` and the
    /// residual vanishes to the tolerance.
    #[test]
    fn the_work_of_damping_balances_the_energy_lost() {
        let vessel =
            diagonal_vessel().with_force(LinearDamping::diagonal(110.0, 400.0, 100.0).unwrap());
        let options = Options::rk45(1e-11, 1e-12).with_dense_output();
        let run = simulate(
            &vessel,
            State::from([0.0, 0.0, 0.0, 1.0, 0.0, 0.0]),
            (0.0, 10.0),
            &options,
            &[],
        )
        .unwrap();
        let s = summarise(&vessel, &run).unwrap();
        let lost = 550.0 * ((-2.0f64).exp() - 1.0);
        assert!((s.work - lost).abs() < 1e-8 * lost.abs(), "{s:?}");
        assert!((s.energy.0 - 550.0).abs() < 1e-9);
        // u = e^(-t/10) (d / (m + X_udot) = 110 / 1100): E(10) = 550 e^-2.
        assert!(
            (s.energy.1 - 550.0 * (-2.0f64).exp()).abs() < 1e-8 * 550.0,
            "{s:?}"
        );
        assert!(s.energy_residual.abs() < 1e-8 * lost.abs(), "{s:?}");
        assert_eq!(s.counts, run.counts);
        assert!(s.counts.accepted > 0);
    }

    #[test]
    fn the_relative_residual_is_over_the_larger_of_the_change_and_the_work() {
        let at = |energy: (f64, f64), work: f64| Summary {
            status: Status::Success,
            message: String::new(),
            t_final: 1.0,
            final_state: State::zeros(),
            speed: 0.0,
            turning_rate: 0.0,
            turning_diameter: None,
            counts: Counts::default(),
            energy,
            work,
            energy_residual: energy.1 - energy.0 - work,
        };
        // E from 1 J to 3 J with 1.5 J of work: residual 0.5 J over dE = 2 J.
        let s = at((1.0, 3.0), 1.5);
        assert_eq!(s.energy_change(), 2.0);
        assert_eq!(s.relative_energy_residual(), 0.25);
        // Work larger than the change: over |W| = 4 J, sign kept.
        assert_eq!(at((3.0, 2.0), -4.0).relative_energy_residual(), 0.75);
        // Nothing changed and nothing worked: 0, not NaN.
        assert_eq!(at((5.0, 5.0), 0.0).relative_energy_residual(), 0.0);
    }
}
