//! A function of time given by points `(t_i, c_i)`, linear or stepped
//! between them: a [`Schedule`]. Below the layers that read one (a ship's
//! command, a wind's speed and direction), so that none of them imports
//! another.

use crate::error::{finite, finite_entries, Error, Result};

/// The most points a [`Schedule`] may hold.
pub const MAX_SCHEDULE_POINTS: usize = 10_000_000;

/// How a [`Schedule`] fills the time between its points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// Straight lines between points (ramps).
    Linear,
    /// Each value held until the next point (steps).
    Step,
}

/// A command given as a time series `(t_i, c_i)`: before `t_0` it is `c_0`,
/// after the last point the last value, in between linear or stepped.
#[derive(Debug, Clone, PartialEq)]
pub struct Schedule {
    t: Vec<f64>,
    c: Vec<f64>,
    interpolation: Interpolation,
}

impl Schedule {
    /// A schedule through the points `(times[i], values[i])`.
    ///
    /// # Errors
    /// No points, more than [`MAX_SCHEDULE_POINTS`], lengths that differ,
    /// non-finite entries, or times not strictly increasing.
    pub fn new(times: Vec<f64>, values: Vec<f64>, interpolation: Interpolation) -> Result<Self> {
        if times.is_empty() || times.len() > MAX_SCHEDULE_POINTS {
            return Err(Error::WrongLength {
                field: "times".into(),
                expected: format!("1 to {MAX_SCHEDULE_POINTS} points"),
                got: times.len(),
            });
        }
        if values.len() != times.len() {
            return Err(Error::WrongLength {
                field: "values".into(),
                expected: format!("{} values, one per time", times.len()),
                got: values.len(),
            });
        }
        finite_entries("times", &times)?;
        finite_entries("values", &values)?;
        if let Some(i) = times.windows(2).position(|w| !(w[1] > w[0])) {
            return Err(Error::InvalidParameter {
                field: format!("times[{}]", i + 1),
                value: times[i + 1],
                rule: "must be > the time before it (times strictly increasing)",
            });
        }
        Ok(Self {
            t: times,
            c: values,
            interpolation,
        })
    }

    /// A ramp: `from` until `t0`, then at `rate` (> 0, per second) to `to`,
    /// held there.
    ///
    /// # Errors
    /// Non-finite `t0`, `from`, `to`; `rate` not finite and > 0.
    pub fn ramp(t0: f64, from: f64, to: f64, rate: f64) -> Result<Self> {
        let rate = crate::error::positive("rate", rate)?;
        let t0 = finite("t0", t0)?;
        let duration = (finite("to", to)? - finite("from", from)?).abs() / rate;
        if duration == 0.0 {
            return Self::new(vec![t0], vec![to], Interpolation::Step);
        }
        Self::new(
            vec![t0, t0 + duration],
            vec![from, to],
            Interpolation::Linear,
        )
    }

    /// The times.
    #[must_use]
    pub fn times(&self) -> &[f64] {
        &self.t
    }
    /// The values.
    #[must_use]
    pub fn values(&self) -> &[f64] {
        &self.c
    }
    /// The interpolation.
    #[must_use]
    pub fn interpolation(&self) -> Interpolation {
        self.interpolation
    }

    /// The index of the stretch holding `t`: the last `i` with `t_i <= t`
    /// (`None` before the first point).
    fn stretch(&self, t: f64) -> Option<usize> {
        self.t.partition_point(|&ti| ti <= t).checked_sub(1)
    }

    /// The value at `t`.
    #[must_use]
    pub fn value(&self, t: f64) -> f64 {
        let Some(i) = self.stretch(t) else {
            return self.c[0];
        };
        match (self.interpolation, self.t.get(i + 1)) {
            (Interpolation::Linear, Some(&t1)) => {
                let w = (t - self.t[i]) / (t1 - self.t[i]);
                self.c[i] + w * (self.c[i + 1] - self.c[i])
            }
            _ => self.c[i],
        }
    }

    /// The slope on the stretch that starts at or before `t` (0 outside the
    /// points and for steps).
    #[must_use]
    pub fn slope(&self, t: f64) -> f64 {
        match (self.interpolation, self.stretch(t)) {
            (Interpolation::Linear, Some(i)) if i + 1 < self.t.len() => {
                (self.c[i + 1] - self.c[i]) / (self.t[i + 1] - self.t[i])
            }
            _ => 0.0,
        }
    }

    /// The first point after `t` (where the slope or the value may jump).
    #[must_use]
    pub fn next_break(&self, t: f64) -> Option<f64> {
        self.t.get(self.t.partition_point(|&ti| ti <= t)).copied()
    }

    /// The least and the greatest value.
    pub(crate) fn range(&self) -> (f64, f64) {
        self.c
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &c| {
                (lo.min(c), hi.max(c))
            })
    }
}
