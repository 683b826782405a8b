//! Integrator options and their validation.

use crate::error::{Error, Result};

/// The most output points (times and states) one run keeps: 10 million,
/// about 0.6 GB for a vessel's six components. A `t_eval` longer than this
/// is refused; a run that keeps its steps stops there with
/// [`Status::OutputLimit`](super::Status::OutputLimit).
pub const MAX_OUTPUT_POINTS: usize = 10_000_000;

/// The most dense-output segments one run keeps (`dense_output`): 2 million,
/// about 0.8 GB for a vessel. A run that would keep more stops there with
/// [`Status::OutputLimit`](super::Status::OutputLimit).
pub const MAX_DENSE_SEGMENTS: usize = 2_000_000;

/// The largest `max_steps` a run accepts: one billion steps (a minute or
/// two of RK4 for a vessel), so that no setting runs for days.
pub const MAX_STEPS: usize = 1_000_000_000;

/// The largest [`Options::event_samples`]: 1000 subintervals of a step, far
/// more than any event needs, so that no setting makes a step's scan
/// endless or its sample table huge.
pub const MAX_EVENT_SAMPLES: usize = 1000;

/// The smallest relative tolerance RK45 runs at, `100 eps` (about
/// 2.2e-14), as in scipy: a smaller `rtol` is raised to it with a warning.
const RTOL_FLOOR: f64 = 100.0 * f64::EPSILON;

/// The integration method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Classic fixed-step 4th-order Runge-Kutta with step [`Options::dt`].
    Rk4,
    /// Adaptive Dormand-Prince 5(4) with error control ([`Options::rtol`], [`Options::atol`]).
    #[default]
    Rk45,
}

impl Method {
    /// The method named `name`, in any case: `"rk45"` (or `"dopri5"`) and
    /// `"rk4"`; the one rule for Python keywords and scenario files.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `method` for any other name.
    pub fn from_name(name: &str) -> Result<Self> {
        match name.to_ascii_lowercase().as_str() {
            "rk45" | "dopri5" => Ok(Self::Rk45),
            "rk4" => Ok(Self::Rk4),
            _ => Err(Error::InvalidArgument {
                field: "method".into(),
                reason: format!(
                    "{name:?}: expected \"rk45\" (or \"dopri5\") or \"rk4\", in any case"
                ),
            }),
        }
    }
}

/// The absolute tolerance: one value for every component, or one per component.
#[derive(Debug, Clone, PartialEq)]
pub enum Atol {
    /// The same absolute tolerance for every component.
    Scalar(f64),
    /// One absolute tolerance per component (its length must equal the state's).
    PerComponent(Vec<f64>),
}

impl Default for Atol {
    fn default() -> Self {
        Self::Scalar(1e-9)
    }
}

/// Options of [`integrate`](super::integrate). `Options::default()` is RK45 at
/// `rtol = 1e-6`, `atol = 1e-9`.
///
/// Defaults differ from `scipy.integrate.solve_ivp` (`rtol = 1e-3`,
/// `atol = 1e-6`) on purpose: a ship's position is hundreds of metres, and
/// scipy's defaults leave errors of metres over a manoeuvre.
#[derive(Debug, Clone, PartialEq)]
pub struct Options {
    /// The method (default RK45).
    pub method: Method,
    /// RK4 step (s in time units); required for RK4, ignored by RK45.
    pub dt: Option<f64>,
    /// Relative tolerance (RK45), default 1e-6. Below `100 eps` it is raised to
    /// `100 eps` with a warning in [`Solution::warnings`](super::Solution::warnings), as scipy does.
    pub rtol: f64,
    /// Absolute tolerance (RK45), default 1e-9, `>= 0`.
    pub atol: Atol,
    /// Largest step (RK45), default unbounded (the span), `> 0`.
    pub max_step: f64,
    /// First step (RK45); default chosen automatically (Hairer's algorithm). In `(0, |span|]`.
    pub first_step: Option<f64>,
    /// Largest number of steps, rejected ones included. Default 100000 for
    /// RK45 and 10 million for RK4 (a bound against runaway runs: a `dt` far
    /// too small would otherwise run for hours).
    pub max_steps: Option<usize>,
    /// Output times, sorted in the direction of integration and inside the span.
    /// `None`: every step is output. RK45 interpolates them on the dense
    /// output (they never shorten a step); RK4 shortens the step that would
    /// pass one, so each lands exactly.
    pub t_eval: Option<Vec<f64>>,
    /// Keep the dense output of every step, for [`Solution::sol`](super::Solution::sol).
    pub dense_output: bool,
    /// With `t_eval = None`: output every step (`true`, the default), or only
    /// the initial and the last state reached (`false`, what a batch that keeps
    /// final states uses; it saves the memory of the steps).
    pub keep_steps: bool,
    /// Stiffness detection (RK45), as in Hairer's DOPRI5: every
    /// `stiffness_check_interval` accepted steps (default 1000), and on each of
    /// the following steps while it keeps firing, the estimate `h lambda` is
    /// compared with 3.25; 15 positive checks declare the problem stiff.
    pub stiffness_check_interval: usize,
    /// Stop with [`Status::Stiff`](super::Status::Stiff) when stiffness is
    /// detected (default `false`: it is only reported).
    pub stop_on_stiffness: bool,
    /// Subintervals of each step on which event functions are sampled, so that
    /// two roots inside one step are both found (default 4, at most
    /// [`MAX_EVENT_SAMPLES`]). With 1 an event function is read at the
    /// step's ends alone: the cheapest scan, right for functions that cross
    /// zero at most once in a step (a sign change between the ends is
    /// found; a root and its return inside one step are not).
    pub event_samples: usize,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            method: Method::Rk45,
            dt: None,
            rtol: 1e-6,
            atol: Atol::default(),
            max_step: f64::INFINITY,
            first_step: None,
            max_steps: None,
            t_eval: None,
            dense_output: false,
            keep_steps: true,
            stiffness_check_interval: 1000,
            stop_on_stiffness: false,
            event_samples: 4,
        }
    }
}

impl Options {
    /// RK45 with the given tolerances.
    #[must_use]
    pub fn rk45(rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol: Atol::Scalar(atol),
            ..Self::default()
        }
    }

    /// RK4 with step `dt`.
    #[must_use]
    pub fn rk4(dt: f64) -> Self {
        Self {
            method: Method::Rk4,
            dt: Some(dt),
            ..Self::default()
        }
    }

    /// Output at these times (see [`Options::t_eval`]).
    #[must_use]
    pub fn with_t_eval(mut self, t_eval: Vec<f64>) -> Self {
        self.t_eval = Some(t_eval);
        self
    }

    /// Keep the dense output.
    #[must_use]
    pub fn with_dense_output(mut self) -> Self {
        self.dense_output = true;
        self
    }

    /// Checks these options against a span and a state size `N`, as an
    /// integration would before its first step.
    ///
    /// # Errors
    /// The error the integration would return.
    pub fn validate<const N: usize>(&self, t_span: (f64, f64)) -> Result<()> {
        check::<N>(self, t_span, &[0.0; N]).map(|_| ())
    }
}

/// The integrator's options as a user writes them: the `[integrator]` table
/// of a scenario file and the keywords of Python's `simulate`,
/// `simulate_batch`, `simulate_ship` and `simulate_ship_batch` are read by
/// serde into this one record (a key it does not hold is refused by name),
/// and [`Options::try_from`] makes it the kernel's options. A field left out
/// (or `None`) keeps the default of [`Options::default`]; every value is
/// checked where the kernel checks it (the run's first step, or
/// [`Options::validate`]), so the two front ends cannot disagree on a rule.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptionsRecord {
    /// `"rk45"` (or `"dopri5"`) or `"rk4"`, in any case ([`Method::from_name`]).
    pub method: Option<String>,
    /// Output times (s), [`Options::t_eval`].
    pub t_eval: Option<Vec<f64>>,
    /// RK4 step (s), [`Options::dt`].
    pub dt: Option<f64>,
    /// Relative tolerance, [`Options::rtol`].
    pub rtol: Option<f64>,
    /// Absolute tolerance, one number or one per component, [`Options::atol`].
    pub atol: Option<AtolRecord>,
    /// Largest step (s), [`Options::max_step`]; unbounded when left out.
    pub max_step: Option<f64>,
    /// First step (s), [`Options::first_step`].
    pub first_step: Option<f64>,
    /// Largest number of steps, [`Options::max_steps`] (at most [`MAX_STEPS`]).
    pub max_steps: Option<u64>,
    /// Keep the dense output, [`Options::dense_output`].
    pub dense_output: Option<bool>,
    /// Subintervals of a step the events are read at, [`Options::event_samples`]
    /// (1 to [`MAX_EVENT_SAMPLES`]).
    pub event_samples: Option<u64>,
}

/// [`Atol`] as written: one number, or a list of one per component.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(untagged)]
pub enum AtolRecord {
    /// The same for every component.
    Scalar(f64),
    /// One per component.
    PerComponent(Vec<f64>),
}

impl From<Atol> for AtolRecord {
    fn from(a: Atol) -> Self {
        match a {
            Atol::Scalar(a) => Self::Scalar(a),
            Atol::PerComponent(v) => Self::PerComponent(v),
        }
    }
}

impl OptionsRecord {
    /// The names of the record's fields, in order (for help texts and for
    /// refusing a field a front end does not take).
    #[must_use]
    pub fn fields() -> &'static [&'static str] {
        crate::record::fields::<Self>()
    }

    /// The fields given (not `None`), by name.
    #[must_use]
    pub fn given(&self) -> Vec<&'static str> {
        let set = [
            self.method.is_some(),
            self.t_eval.is_some(),
            self.dt.is_some(),
            self.rtol.is_some(),
            self.atol.is_some(),
            self.max_step.is_some(),
            self.first_step.is_some(),
            self.max_steps.is_some(),
            self.dense_output.is_some(),
            self.event_samples.is_some(),
        ];
        Self::fields()
            .iter()
            .zip(set)
            .filter_map(|(&name, on)| on.then_some(name))
            .collect()
    }
}

impl TryFrom<OptionsRecord> for Options {
    type Error = Error;

    /// The kernel's options from the record: the method by name, the rest
    /// as given, defaults where left out (the values are checked by the run).
    fn try_from(r: OptionsRecord) -> Result<Self> {
        let d = Self::default();
        // Saturated where usize is narrower: the bounds below refuse it.
        let count = |n: u64| usize::try_from(n).unwrap_or(usize::MAX);
        Ok(Self {
            method: match &r.method {
                Some(name) => Method::from_name(name)?,
                None => d.method,
            },
            t_eval: r.t_eval,
            dt: r.dt,
            rtol: r.rtol.unwrap_or(d.rtol),
            atol: match r.atol {
                None => d.atol.clone(),
                Some(AtolRecord::Scalar(a)) => Atol::Scalar(a),
                Some(AtolRecord::PerComponent(v)) => Atol::PerComponent(v),
            },
            max_step: r.max_step.unwrap_or(d.max_step),
            first_step: r.first_step,
            max_steps: r.max_steps.map(count),
            dense_output: r.dense_output.unwrap_or(d.dense_output),
            event_samples: r.event_samples.map_or(d.event_samples, count),
            ..d
        })
    }
}

/// Options checked against the span and the state size, ready for a stepper.
#[derive(Debug, Clone)]
pub(crate) struct Checked<const N: usize> {
    pub t0: f64,
    pub t_end: f64,
    /// `+1` forward, `-1` backward.
    pub direction: f64,
    pub rtol: f64,
    pub atol: [f64; N],
    pub max_step: f64,
    pub first_step: Option<f64>,
    pub max_steps: usize,
    pub dt: f64,
    pub warnings: Vec<String>,
}

impl<const N: usize> Checked<N> {
    /// The largest step the adaptive loops take (s): `max_step`, but never
    /// more than the span, `min(max_step, |t_end - t0|)`.
    pub(crate) fn h_max(&self) -> f64 {
        self.max_step.min((self.t_end - self.t0).abs())
    }
}

fn invalid(field: &str, value: f64, rule: &'static str) -> Error {
    Error::InvalidParameter {
        field: field.into(),
        value,
        rule,
    }
}

pub(crate) fn check<const N: usize>(
    options: &Options,
    t_span: (f64, f64),
    y0: &[f64],
) -> Result<Checked<N>> {
    let (t0, t_end) = t_span;
    if !t0.is_finite() {
        return Err(invalid("t_span[0]", t0, "must be finite"));
    }
    if !t_end.is_finite() {
        return Err(invalid("t_span[1]", t_end, "must be finite"));
    }
    crate::error::finite_entries("state0", y0)?;
    let direction = if t_end >= t0 { 1.0 } else { -1.0 };
    let span = (t_end - t0).abs();
    if !span.is_finite() {
        return Err(Error::InvalidArgument {
            field: "t_span".into(),
            reason: format!(
                "({t0:e}, {t_end:e}): its length t_span[1] - t_span[0] overflows (beyond {:e})",
                f64::MAX
            ),
        });
    }
    let mut warnings = Vec::new();

    let mut rtol = options.rtol;
    if !(rtol.is_finite() && rtol >= 0.0) {
        return Err(invalid("rtol", rtol, "must be finite and >= 0"));
    }
    if options.method == Method::Rk45 && rtol < RTOL_FLOOR {
        warnings.push(format!(
            "rtol = {rtol} is below 100 eps; raised to {RTOL_FLOOR:e} (as scipy does)"
        ));
        rtol = RTOL_FLOOR;
    }
    let atol: [f64; N] = match &options.atol {
        Atol::Scalar(a) => {
            if !(a.is_finite() && *a >= 0.0) {
                return Err(invalid("atol", *a, "must be finite and >= 0"));
            }
            [*a; N]
        }
        Atol::PerComponent(v) => {
            if v.len() != N {
                return Err(Error::WrongLength {
                    field: "atol".into(),
                    expected: format!("one value or {N} (one per component)"),
                    got: v.len(),
                });
            }
            let mut a = [0.0; N];
            for (i, &x) in v.iter().enumerate() {
                if !(x.is_finite() && x >= 0.0) {
                    return Err(invalid(&format!("atol[{i}]"), x, "must be finite and >= 0"));
                }
                a[i] = x;
            }
            a
        }
    };
    if !(options.max_step > 0.0) {
        return Err(invalid("max_step", options.max_step, "must be > 0"));
    }
    if let Some(h) = options.first_step {
        if !(h > 0.0 && h <= span) {
            return Err(invalid(
                "first_step",
                h,
                "must be in (0, |t_span[1] - t_span[0]|]",
            ));
        }
    }
    let dt = match (options.method, options.dt) {
        (Method::Rk4, None) => {
            return Err(Error::InvalidArgument {
                field: "dt".into(),
                reason: "required for method rk4".into(),
            })
        }
        (Method::Rk4, Some(dt)) if !(dt.is_finite() && dt > 0.0) => {
            return Err(invalid("dt", dt, "must be finite and > 0"))
        }
        // A step lost in the rounding of the span's ends: the first (or the
        // last) step would not move the time.
        (Method::Rk4, Some(dt)) if t0 + dt * direction == t0 || t_end - dt * direction == t_end => {
            return Err(Error::InvalidArgument {
                field: "dt".into(),
                reason: format!(
                    "{dt} s is below the rounding of the times of t_span = ({t0:e}, {t_end:e}): \
                     a step would not move the time"
                ),
            })
        }
        (_, dt) => dt.unwrap_or(f64::NAN),
    };
    if let Some(te) = &options.t_eval {
        if te.len() > MAX_OUTPUT_POINTS {
            return Err(Error::InvalidArgument {
                field: "t_eval".into(),
                reason: format!(
                    "{} output times; a run keeps at most {MAX_OUTPUT_POINTS} \
                     (hydrobody::ode::MAX_OUTPUT_POINTS)",
                    te.len()
                ),
            });
        }
        // A valid grid in one pass over it without branches (the common
        // case): a grid strictly sorted in the direction of integration
        // whose ends are finite and inside the span has every point so (a
        // NaN or an infinity inside breaks the order). Only a grid that
        // fails it is walked again, by the same two rules, to name its
        // first bad point.
        let inside =
            |t: f64| t.is_finite() && (t - t0) * direction >= 0.0 && (t - t_end) * direction <= 0.0;
        let after = |prev: f64, t: f64| (t - prev) * direction > 0.0;
        let valid = te
            .windows(2)
            .fold(true, |sorted, w| sorted & after(w[0], w[1]))
            && te.first().is_none_or(|&t| inside(t))
            && te.last().is_none_or(|&t| inside(t));
        if !valid {
            for (i, &t) in te.iter().enumerate() {
                let rule = if !t.is_finite() {
                    "must be finite"
                } else if !inside(t) {
                    "must lie within t_span"
                } else if i > 0 && !after(te[i - 1], t) {
                    "t_eval must be strictly sorted in the direction of integration"
                } else {
                    continue;
                };
                return Err(invalid(&format!("t_eval[{i}]"), t, rule));
            }
        }
    }
    if options.event_samples == 0 {
        return Err(invalid("event_samples", 0.0, "must be >= 1"));
    }
    if options.event_samples > MAX_EVENT_SAMPLES {
        return Err(invalid(
            "event_samples",
            options.event_samples as f64,
            "must be <= 1000 (hydrobody::ode::MAX_EVENT_SAMPLES)",
        ));
    }
    if options.stiffness_check_interval == 0 {
        return Err(invalid("stiffness_check_interval", 0.0, "must be >= 1"));
    }
    if options.max_steps == Some(0) {
        return Err(invalid("max_steps", 0.0, "must be >= 1"));
    }
    if let Some(n) = options.max_steps.filter(|&n| n > MAX_STEPS) {
        return Err(invalid(
            "max_steps",
            n as f64,
            "must be <= 1e9 (hydrobody::ode::MAX_STEPS)",
        ));
    }
    let max_steps = options.max_steps.unwrap_or(match options.method {
        Method::Rk45 => 100_000,
        Method::Rk4 => 10_000_000,
    });
    Ok(Checked {
        t0,
        t_end,
        direction,
        rtol,
        atol,
        max_step: options.max_step,
        first_step: options.first_step,
        max_steps,
        dt,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Output times just outside spans that do not start at 0, each side:
    /// refused, naming the point (the cases a span from 0 cannot tell
    /// apart: `t - t_end` from `t + t_end`, say).
    #[test]
    fn an_output_time_outside_a_span_away_from_zero_is_refused() {
        for (span, te) in [
            ((-3.0, -1.0), vec![0.5]),
            ((-3.0, -1.0), vec![-3.5, -2.0]),
            ((1.0, 3.0), vec![0.5]),
            ((1.0, 3.0), vec![2.0, 3.5]),
            ((-1.0, -3.0), vec![-0.5]),
            ((-1.0, -3.0), vec![-2.0, -3.5]),
            ((3.0, 1.0), vec![3.5, 2.0]),
            ((3.0, 1.0), vec![0.5]),
        ] {
            let opts = Options::rk45(1e-6, 1e-6).with_t_eval(te.clone());
            let err = check::<1>(&opts, span, &[0.0]).unwrap_err().to_string();
            assert!(
                err.contains("must lie within t_span"),
                "{span:?} {te:?}: {err}"
            );
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(4096))]
        /// `t_eval` is accepted exactly when each point is finite, inside
        /// the span and past the one before in the direction of
        /// integration (the rule walked point by point here): the one-pass
        /// test for a valid grid agrees with it on grids of points drawn
        /// from inside, outside, the ends, repeats, NaN and infinities, over
        /// spans forward and backward, from and to negative, zero and
        /// positive times (a span from 0 would not tell `t - t0` from
        /// `t + t0`).
        #[test]
        fn t_eval_is_accepted_exactly_when_each_point_keeps_the_rule(
            picks in proptest::collection::vec(0usize..13, 0..8),
            ends in (0usize..6, 0usize..6),
        ) {
            const POINTS: [f64; 13] = [
                -5.0, -3.0, -2.5, -1.0, 0.0, 0.5, 1.0, 2.0, 3.0, 3.5,
                f64::NAN, f64::INFINITY, f64::NEG_INFINITY,
            ];
            const ENDS: [f64; 6] = [-3.0, -1.0, 0.0, 1.0, 2.0, 3.0];
            let te: Vec<f64> = picks.iter().map(|&i| POINTS[i]).collect();
            let span = (ENDS[ends.0], ENDS[ends.1]);
            let d = if span.1 >= span.0 { 1.0 } else { -1.0 };
            let rule = te.iter().enumerate().all(|(i, &t)| {
                t.is_finite()
                    && (t - span.0) * d >= 0.0
                    && (t - span.1) * d <= 0.0
                    && (i == 0 || (t - te[i - 1]) * d > 0.0)
            });
            let opts = Options::rk45(1e-6, 1e-6).with_t_eval(te.clone());
            let got = check::<1>(&opts, span, &[0.0]);
            proptest::prop_assert_eq!(got.is_ok(), rule, "{:?}", te);
        }
    }

    /// An empty record is the default options; each field given lands in
    /// its option (the method by name, in any case), and the record lists
    /// the fields it was given.
    #[test]
    fn the_options_record_fills_each_option_and_defaults_the_rest() {
        let empty = Options::try_from(OptionsRecord::default()).unwrap();
        assert_eq!(format!("{empty:?}"), format!("{:?}", Options::default()));
        let r = OptionsRecord {
            method: Some("RK4".into()),
            t_eval: Some(vec![0.0, 0.5]),
            dt: Some(0.25),
            rtol: Some(1e-7),
            atol: Some(AtolRecord::PerComponent(vec![1e-3, 2e-3])),
            max_step: Some(2.0),
            first_step: Some(0.01),
            max_steps: Some(77),
            dense_output: Some(true),
            event_samples: Some(9),
        };
        assert_eq!(r.given(), OptionsRecord::fields());
        let o = Options::try_from(r).unwrap();
        assert_eq!(
            (o.method, o.dt, o.rtol, o.max_step),
            (Method::Rk4, Some(0.25), 1e-7, 2.0)
        );
        assert_eq!(o.atol, Atol::PerComponent(vec![1e-3, 2e-3]));
        assert_eq!(
            (o.first_step, o.max_steps, o.event_samples),
            (Some(0.01), Some(77), 9)
        );
        assert!(o.dense_output && o.keep_steps);
        assert_eq!(o.t_eval, Some(vec![0.0, 0.5]));
        let scalar = OptionsRecord {
            atol: Some(AtolRecord::Scalar(3e-9)),
            ..OptionsRecord::default()
        };
        assert_eq!(scalar.given(), ["atol"]);
        // The binding hands an Atol it read back as the record's.
        assert_eq!(AtolRecord::from(Atol::Scalar(2.0)), AtolRecord::Scalar(2.0));
        assert_eq!(
            AtolRecord::from(Atol::PerComponent(vec![1.0, 3.0])),
            AtolRecord::PerComponent(vec![1.0, 3.0])
        );
        assert_eq!(Options::try_from(scalar).unwrap().atol, Atol::Scalar(3e-9));
        let bad = OptionsRecord {
            method: Some("euler".into()),
            ..OptionsRecord::default()
        };
        assert!(Options::try_from(bad)
            .unwrap_err()
            .to_string()
            .contains("method"));
    }

    /// The record is read from TOML by name, an unknown key refused by name,
    /// `atol` as a number or a list.
    #[test]
    fn the_options_record_reads_toml_and_refuses_unknown_keys() {
        let r: OptionsRecord =
            toml::from_str("rtol = 1e-8\natol = [1.0, 2.0]\nmax_steps = 5").unwrap();
        assert_eq!(r.rtol, Some(1e-8));
        assert_eq!(r.atol, Some(AtolRecord::PerComponent(vec![1.0, 2.0])));
        assert_eq!(r.max_steps, Some(5));
        let e = toml::from_str::<OptionsRecord>("rtl = 1e-8")
            .unwrap_err()
            .to_string();
        assert!(e.contains("rtl") && e.contains("rtol"), "{e}");
    }

    /// `check` of a 2-component run over `span` from (1, 0).
    fn checked(options: &Options, span: (f64, f64)) -> Result<Checked<2>> {
        check::<2>(options, span, &[1.0, 0.0])
    }

    /// The message of `check`'s refusal.
    fn refusal(options: &Options, span: (f64, f64)) -> String {
        checked(options, span).expect_err("refused").to_string()
    }

    /// A span whose length overflows, and an RK4 step the times' rounding
    /// swallows, are refused by name: neither could be run.
    #[test]
    fn a_span_too_long_to_measure_and_a_step_too_small_to_move_are_refused() {
        let e = refusal(&Options::rk4(0.05), (-1e308, 1e308));
        assert!(e.starts_with("t_span: (-1e308, 1e308): its length"), "{e}");
        let e = refusal(&Options::rk45(1e-6, 1e-6), (-f64::MAX, f64::MAX));
        assert!(e.starts_with("t_span:"), "{e}");
        // 1e17 + 1 == 1e17 in f64: a step of 1 s there does not move.
        let e = refusal(&Options::rk4(1.0), (1e17, 2e17));
        assert!(e.starts_with("dt: 1 s is below the rounding"), "{e}");
        let e = refusal(&Options::rk4(1.0), (0.0, 1e17));
        assert!(e.starts_with("dt: 1 s is below the rounding"), "{e}");
        // Only the start's rounding swallows the step (backward from 1e17
        // to 0); a backward run of the same step from small times is fine.
        let e = refusal(&Options::rk4(1.0), (1e17, 0.0));
        assert!(e.starts_with("dt: 1 s is below the rounding"), "{e}");
        assert!(checked(&Options::rk4(1.0), (10.0, 0.0)).is_ok());
        assert!(checked(&Options::rk4(64.0), (1e17, 2e17)).is_ok());
        assert!(checked(&Options::rk4(1.0), (-1e15, 1e15)).is_ok());
    }

    #[test]
    fn a_first_step_is_in_the_open_closed_span_length_wherever_the_span_starts() {
        let with = |h: f64| Options {
            first_step: Some(h),
            ..Options::default()
        };
        // The span (10, 11) is 1 long: 1 is the largest first step, ...
        assert!(checked(&with(1.0), (10.0, 11.0)).is_ok());
        assert!(checked(&with(1.0), (11.0, 10.0)).is_ok());
        // ... 1.5 too long (not measured from t = 0), and 0 too short.
        assert!(refusal(&with(1.5), (10.0, 11.0)).starts_with("first_step = 1.5"));
        assert!(refusal(&with(1.5), (-10.0, -11.0)).starts_with("first_step = 1.5"));
        assert!(refusal(&with(0.0), (10.0, 11.0)).starts_with("first_step = 0"));
    }

    #[test]
    fn rtol_at_100_eps_stands_and_below_it_is_raised_with_a_warning() {
        let floor = 100.0 * f64::EPSILON;
        let at = checked(&Options::rk45(floor, 1e-9), (0.0, 1.0)).unwrap();
        assert_eq!((at.rtol, at.warnings.len()), (floor, 0));
        let below = checked(&Options::rk45(0.5 * floor, 1e-9), (0.0, 1.0)).unwrap();
        assert_eq!((below.rtol, below.warnings.len()), (floor, 1));
        // RK4 has no tolerance to raise.
        let mut rk4 = Options::rk4(0.1);
        rk4.rtol = 0.0;
        assert!(checked(&rk4, (0.0, 1.0)).unwrap().warnings.is_empty());
    }

    #[test]
    fn each_tolerance_of_a_component_is_finite_and_not_negative() {
        let per = |a: Vec<f64>| Options {
            atol: Atol::PerComponent(a),
            ..Options::default()
        };
        assert_eq!(
            checked(&per(vec![0.0, 1e-3]), (0.0, 1.0)).unwrap().atol,
            [0.0, 1e-3]
        );
        assert!(refusal(&per(vec![1e-9, f64::INFINITY]), (0.0, 1.0)).starts_with("atol[1] = inf"));
        assert!(refusal(&per(vec![-1e-9, 1e-9]), (0.0, 1.0)).starts_with("atol[0] = -0.000000001"));
        assert!(refusal(&Options::rk45(1e-6, f64::INFINITY), (0.0, 1.0)).starts_with("atol = inf"));
    }

    #[test]
    fn t_eval_may_hold_max_output_points_and_not_one_more() {
        let n = MAX_OUTPUT_POINTS;
        let times: Vec<f64> = (0..n).map(|i| i as f64 / n as f64).collect();
        let opts = Options::default().with_t_eval(times);
        assert!(checked(&opts, (0.0, 1.0)).is_ok());
        let mut more = opts;
        more.t_eval.as_mut().unwrap().push(1.0);
        let e = refusal(&more, (0.0, 1.0));
        assert!(e.contains("10000001 output times"), "{e}");
    }

    #[test]
    fn max_steps_runs_from_1_to_max_steps() {
        let with = |n: usize| Options {
            max_steps: Some(n),
            ..Options::default()
        };
        assert_eq!(checked(&with(1), (0.0, 1.0)).unwrap().max_steps, 1);
        assert_eq!(
            checked(&with(MAX_STEPS), (0.0, 1.0)).unwrap().max_steps,
            MAX_STEPS
        );
        assert!(refusal(&with(MAX_STEPS + 1), (0.0, 1.0)).starts_with("max_steps = 1000000001"));
        assert!(refusal(&with(0), (0.0, 1.0)).starts_with("max_steps = 0"));
    }

    #[test]
    fn event_samples_run_from_1_to_max_event_samples() {
        let with = |n: usize| Options {
            event_samples: n,
            ..Options::default()
        };
        assert!(checked(&with(1), (0.0, 1.0)).is_ok());
        assert!(checked(&with(MAX_EVENT_SAMPLES), (0.0, 1.0)).is_ok());
        assert_eq!(
            refusal(&with(MAX_EVENT_SAMPLES + 1), (0.0, 1.0)),
            "event_samples = 1001: must be <= 1000 (hydrobody::ode::MAX_EVENT_SAMPLES)"
        );
        assert!(refusal(&with(0), (0.0, 1.0)).starts_with("event_samples = 0: must be >= 1"));
        assert!(refusal(&with(usize::MAX), (0.0, 1.0))
            .starts_with("event_samples = 18446744073709552000"));
    }
}
