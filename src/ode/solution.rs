//! What an integration returns: times, states, status, counts, events, and
//! the dense output.

use nalgebra::SVector;

use super::tableau;

/// How an integration ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Status {
    /// Reached the end of the span.
    Success,
    /// Stopped by a terminal event.
    Event,
    /// Needed more than `max_steps` steps (rejected ones counted).
    MaxSteps,
    /// The step fell below the resolution of the time (`0.1 |h| <= |t| eps`).
    StepTooSmall,
    /// The state or its derivative stayed non-finite: the model blew up or a
    /// force returned NaN. The message names the time and the component.
    Unstable,
    /// Stiffness was detected and the options asked to stop.
    Stiff,
    /// An event function returned a non-finite value.
    EventFailed,
    /// A user force panicked (batch runs catch it; the other trajectories go on).
    Panicked,
    /// The batch was cancelled before this trajectory ran to its end.
    Cancelled,
    /// The run kept as many output points
    /// ([`MAX_OUTPUT_POINTS`](super::MAX_OUTPUT_POINTS)) or dense-output
    /// segments ([`MAX_DENSE_SEGMENTS`](super::MAX_DENSE_SEGMENTS)) as one
    /// run may, and stopped there with what it had.
    OutputLimit,
}

impl Status {
    /// Whether the run reached its end (the span, or a terminal event).
    #[must_use]
    pub fn is_success(self) -> bool {
        matches!(self, Self::Success | Self::Event)
    }

    /// Every status, in order.
    pub const ALL: [Status; 10] = [
        Self::Success,
        Self::Event,
        Self::MaxSteps,
        Self::StepTooSmall,
        Self::Unstable,
        Self::Stiff,
        Self::EventFailed,
        Self::Panicked,
        Self::Cancelled,
        Self::OutputLimit,
    ];

    /// The status of a [`Status::name`].
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|s| s.name() == name)
    }

    /// A short lower-case name (`"success"`, `"event"`, `"max_steps"`, ...).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Success => "success",
            Self::Event => "event",
            Self::MaxSteps => "max_steps",
            Self::StepTooSmall => "step_too_small",
            Self::Unstable => "unstable",
            Self::Stiff => "stiff",
            Self::EventFailed => "event_failed",
            Self::Panicked => "panicked",
            Self::Cancelled => "cancelled",
            Self::OutputLimit => "output_limit",
        }
    }
}

/// Work counters of a run.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Evaluations of the right-hand side.
    pub rhs_evaluations: usize,
    /// Steps attempted (accepted + rejected).
    pub steps: usize,
    /// Steps accepted.
    pub accepted: usize,
    /// Steps rejected by the error test, or for a non-finite result.
    pub rejected: usize,
}

impl std::ops::AddAssign for Counts {
    /// The counters of two runs, one after the other.
    fn add_assign(&mut self, other: Self) {
        self.rhs_evaluations += other.rhs_evaluations;
        self.steps += other.steps;
        self.accepted += other.accepted;
        self.rejected += other.rejected;
    }
}

/// The record of one event function over a run.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EventRecord<const N: usize> {
    /// Times of the roots found (in the order of integration).
    pub t: Vec<f64>,
    /// States at those times.
    pub y: Vec<SVector<f64, N>>,
}

/// One step's continuous extension.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Segment<const N: usize> {
    /// Dormand-Prince (Shampine 1986), 4th order: with `theta = (t - t_old)/h`,
    /// `y = r1 + theta (r2 + (1-theta) (r3 + theta (r4 + (1-theta) r5)))`.
    DormandPrince {
        t_old: f64,
        h: f64,
        r: [SVector<f64, N>; 5],
    },
    /// Cubic Hermite from the states and derivatives at both ends (for
    /// RK4): `ends = [y0, y1, f0, f1]`.
    Hermite {
        t_old: f64,
        h: f64,
        ends: [SVector<f64, N>; 4],
    },
}

impl<const N: usize> Segment<N> {
    /// Dormand-Prince coefficients of a step from `(t, y)` with stages `k[0..7]`
    /// (`k[6]` the FSAL stage at the new point) to `y1`.
    pub(crate) fn dormand_prince(
        t_old: f64,
        h: f64,
        y: &SVector<f64, N>,
        y1: &SVector<f64, N>,
        k: &[SVector<f64, N>; 7],
    ) -> Self {
        let d = tableau::dopri5::D;
        let ydiff = y1 - y;
        let bspl = k[0] * h - ydiff;
        let r4 = ydiff - k[6] * h - bspl;
        let r5 =
            (k[0] * d[0] + k[2] * d[1] + k[3] * d[2] + k[4] * d[3] + k[5] * d[4] + k[6] * d[5]) * h;
        Self::DormandPrince {
            t_old,
            h,
            r: [*y, ydiff, bspl, r4, r5],
        }
    }

    pub(crate) fn t_old(&self) -> f64 {
        match self {
            Self::DormandPrince { t_old, .. } | Self::Hermite { t_old, .. } => *t_old,
        }
    }

    pub(crate) fn t_new(&self) -> f64 {
        match self {
            Self::DormandPrince { t_old, h, .. } | Self::Hermite { t_old, h, .. } => t_old + h,
        }
    }

    /// Whether component `i` of the interpolant is strictly monotone over
    /// the step, shown by its slope's Bernstein coefficients
    /// ([`slope_coefficients`](Self::slope_coefficients)) all having one
    /// sign, clear of zero by more than their rounding (a polynomial lies
    /// within the hull of its Bernstein coefficients). `false` where it
    /// cannot be shown (a slope that touches zero) and for `i` out of range.
    pub(crate) fn is_monotone(&self, i: usize) -> bool {
        if i >= N {
            return false;
        }
        let (c, n) = self.slope_coefficients(i);
        one_sign(&c[..n])
    }

    /// The Bernstein coefficients of component `i`'s slope `dy/dtheta` on
    /// `theta = (t - t_old) / h` in `[0, 1]`, and how many there are. For
    /// the cubic Hermite (`d = y1 - y0`, `m = h f` at each end), 3: `m0,
    /// 3 d - m0 - m1, m1`. For the quartic Dormand-Prince (with `u = 1 -
    /// theta`, `y = r0 + theta r1 + theta u r2 + theta^2 u r3 + theta^2 u^2
    /// r4`), 4: `r1 + r2`, `r1 + (r2 + 2 r3 + 2 r4) / 3`, `r1 - (r2 - r3 +
    /// 2 r4) / 3`, `r1 - r2 - r3`. (`i < N`.)
    fn slope_coefficients(&self, i: usize) -> ([f64; 4], usize) {
        match self {
            Self::Hermite { h, ends, .. } => {
                let [y0, y1, f0, f1] = ends;
                let (d, m0, m1) = (y1[i] - y0[i], f0[i] * h, f1[i] * h);
                ([m0, 3.0 * d - m0 - m1, m1, 0.0], 3)
            }
            Self::DormandPrince { r, .. } => {
                let [r1, r2, r3, r4] = [r[1][i], r[2][i], r[3][i], r[4][i]];
                let c = [
                    r1 + r2,
                    r1 + (r2 + 2.0 * r3 + 2.0 * r4) / 3.0,
                    r1 - (r2 - r3 + 2.0 * r4) / 3.0,
                    r1 - r2 - r3,
                ];
                (c, 4)
            }
        }
    }

    /// The interpolated state at `t`.
    pub(crate) fn eval(&self, t: f64) -> SVector<f64, N> {
        match self {
            Self::DormandPrince { t_old, h, r } => {
                let th = (t - t_old) / h;
                let th1 = 1.0 - th;
                r[0] + (r[1] + (r[2] + (r[3] + r[4] * th1) * th) * th1) * th
            }
            Self::Hermite { t_old, h, ends } => {
                let [y0, y1, f0, f1] = ends;
                let s = (t - t_old) / h;
                let s2 = s * s;
                let s3 = s2 * s;
                let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
                let h10 = s3 - 2.0 * s2 + s;
                let h01 = -2.0 * s3 + 3.0 * s2;
                let h11 = s3 - s2;
                y0 * h00 + f0 * (h10 * h) + y1 * h01 + f1 * (h11 * h)
            }
        }
    }
}

/// Whether the values `c` all have one sign, each clear of zero by more
/// than `16 eps` of their sum of magnitudes (the rounding of a few sums).
fn one_sign(c: &[f64]) -> bool {
    let tol = 16.0 * f64::EPSILON * c.iter().map(|x| x.abs()).sum::<f64>();
    c.iter().all(|&x| x > tol) || c.iter().all(|&x| x < -tol)
}

/// The continuous solution over a whole run: evaluate it anywhere in the span.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseOutput<const N: usize> {
    pub(crate) segments: Vec<Segment<N>>,
    pub(crate) direction: f64,
}

impl<const N: usize> DenseOutput<N> {
    /// The span covered, `(t_start, t_stop)`.
    #[must_use]
    pub fn span(&self) -> Option<(f64, f64)> {
        Some((
            self.segments.first()?.t_old(),
            self.segments.last()?.t_new(),
        ))
    }

    /// The dense output as flat numbers, for serialisation: per step a tag
    /// (0: Dormand-Prince, 1: Hermite), `t_old`, `h`, then the coefficients
    /// (`5 N` numbers for Dormand-Prince; `y0, y1, f0, f1` for Hermite).
    #[must_use]
    pub fn to_flat(&self) -> Vec<f64> {
        let mut out = vec![self.direction];
        for s in &self.segments {
            match s {
                Segment::DormandPrince { t_old, h, r } => {
                    out.extend([0.0, *t_old, *h]);
                    r.iter().for_each(|v| out.extend(v.iter()));
                }
                Segment::Hermite { t_old, h, ends } => {
                    out.extend([1.0, *t_old, *h]);
                    ends.iter().for_each(|v| out.extend(v.iter()));
                }
            }
        }
        out
    }

    /// The inverse of [`DenseOutput::to_flat`]; `None` if `flat` is not such a record.
    #[must_use]
    pub fn from_flat(flat: &[f64]) -> Option<Self> {
        let (&direction, mut rest) = flat.split_first()?;
        let mut segments = Vec::new();
        let take = |rest: &mut &[f64]| -> Option<SVector<f64, N>> {
            if rest.len() < N {
                return None;
            }
            let (a, b) = rest.split_at(N);
            *rest = b;
            Some(SVector::from_column_slice(a))
        };
        while !rest.is_empty() {
            let [tag, t_old, h] = *rest.get(..3)? else {
                return None;
            };
            rest = &rest[3..];
            let seg = if tag == 0.0 {
                let mut r = [SVector::zeros(); 5];
                for v in &mut r {
                    *v = take(&mut rest)?;
                }
                Segment::DormandPrince { t_old, h, r }
            } else {
                let mut ends = [SVector::zeros(); 4];
                for v in &mut ends {
                    *v = take(&mut rest)?;
                }
                Segment::Hermite { t_old, h, ends }
            };
            segments.push(seg);
        }
        Some(Self {
            segments,
            direction,
        })
    }

    /// The state at `t`, or `None` outside the span covered. Interpolation is
    /// 4th order for RK45 (Dormand-Prince's continuous extension) and 3rd order
    /// (cubic Hermite) for RK4.
    #[must_use]
    pub fn eval(&self, t: f64) -> Option<SVector<f64, N>> {
        let (a, b) = self.span()?;
        let d = self.direction;
        if !((t - a) * d >= 0.0 && (t - b) * d <= 0.0) {
            return None;
        }
        // First segment whose end is at or past t: there is one, the last
        // segment's end being the span's.
        let i = self.segments.partition_point(|s| (s.t_new() - t) * d < 0.0);
        Some(self.segments[i].eval(t))
    }
}

/// The result of an integration.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution<const N: usize> {
    /// Output times.
    pub t: Vec<f64>,
    /// States at the output times.
    pub y: Vec<SVector<f64, N>>,
    /// How the run ended.
    pub status: Status,
    /// A readable account of the end; names the time and the component when
    /// the run failed.
    pub message: String,
    /// Work counters.
    pub counts: Counts,
    /// One record per event function, in the order given.
    pub events: Vec<EventRecord<N>>,
    /// The dense output, when asked for.
    pub dense: Option<DenseOutput<N>>,
    /// The time at which stiffness was detected, if it was.
    pub stiffness_detected_at: Option<f64>,
    /// Warnings (for example a tolerance raised to its floor).
    pub warnings: Vec<String>,
}

impl<const N: usize> Solution<N> {
    /// The states `y` at the times `t`, ended with `status`, and nothing
    /// else (no message, counts, events, dense output or warnings): a run's
    /// start before it is stepped, or a record of points to read figures off.
    #[must_use]
    pub fn of_points(t: Vec<f64>, y: Vec<SVector<f64, N>>, status: Status) -> Self {
        Self {
            t,
            y,
            status,
            message: String::new(),
            counts: Counts::default(),
            events: Vec::new(),
            dense: None,
            stiffness_detected_at: None,
            warnings: Vec::new(),
        }
    }

    /// Whether the run reached its end (the span or a terminal event).
    #[must_use]
    pub fn success(&self) -> bool {
        self.status.is_success()
    }

    /// The dense output at `t` (`None` if it was not asked for or `t` is outside).
    #[must_use]
    pub fn sol(&self, t: f64) -> Option<SVector<f64, N>> {
        self.dense.as_ref()?.eval(t)
    }

    /// The last output state.
    #[must_use]
    pub fn last(&self) -> Option<&SVector<f64, N>> {
        self.y.last()
    }

    /// `next`, a run that starts where this one ends, appended to it: its
    /// points after the first, its event records (index by index), its
    /// dense output, counters, status and message. The junction keeps
    /// `next`'s first state, the one the run went on from (where a ship's
    /// actuator was put exactly on its command, this one's last state
    /// differs from it by rounding).
    pub(crate) fn append(&mut self, mut next: Self) {
        if let (Some(junction), Some(&first)) = (self.y.last_mut(), next.y.first()) {
            *junction = first;
        }
        self.t.extend(next.t.drain(1..));
        self.y.extend(next.y.drain(1..));
        for (a, b) in self.events.iter_mut().zip(next.events) {
            a.t.extend(b.t);
            a.y.extend(b.y);
        }
        match (&mut self.dense, next.dense) {
            (Some(a), Some(b)) => a.segments.extend(b.segments),
            (none @ None, b) => *none = b,
            (Some(_), None) => {}
        }
        self.counts += next.counts;
        self.status = next.status;
        self.message = next.message;
        for w in next.warnings {
            if !self.warnings.contains(&w) {
                self.warnings.push(w);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `sum_k P_k C(n, k) theta^k (1 - theta)^(n - k)`: a polynomial of
    /// degree `n` in Bernstein form.
    fn bernstein(p: &[f64], theta: f64) -> f64 {
        let n = p.len() - 1;
        let choose = |k: usize| (0..k).fold(1.0, |c, j| c * (n - j) as f64 / (j + 1) as f64);
        p.iter()
            .enumerate()
            .map(|(k, pk)| {
                pk * choose(k) * theta.powi(k as i32) * (1.0 - theta).powi((n - k) as i32)
            })
            .sum()
    }

    proptest::proptest! {
        /// Segments built from their slope's Bernstein coefficients `D`
        /// (control points `P_(k+1) = P_k + D_k / n` for degree `n`): a
        /// cubic Hermite from `D0..D2` (`m0 = D0`, `m1 = D2`, `y1 - y0 =
        /// (D0 + D1 + D2) / 3`), a quartic Dormand-Prince from `D0..D3`
        /// (`r1 = P4 - P0`, `r2 = 4 (P1 - P0) - r1`, `r3 = 4 (P3 - P0) - 3
        /// r1 - r2`, `r4 = 6 (P2 - P0) - 3 r1 - 2 r2 - r3`, from the
        /// expansion of `r0 + theta r1 + theta u r2 + theta^2 u r3 +
        /// theta^2 u^2 r4`). Each takes its Bernstein form's values and
        /// gives back its `D` as its slope's coefficients; each
        /// is shown monotone where its `D` are of one sign and clear of
        /// zero (by a thousandth of the largest), and never where its
        /// slope (the Bernstein form of `D`, at 65 points) takes both
        /// signs.
        #[test]
        fn a_segment_from_its_slopes_bernstein_coefficients_is_judged_by_them(
            d in proptest::array::uniform4(-1.0f64..1.0),
            y0 in -10.0f64..10.0,
            h in 0.01f64..2.0,
            backwards: bool,
        ) {
            let v = |x: f64| SVector::<f64, 1>::new(x);
            let h = if backwards { -h } else { h };
            let hp: Vec<f64> = std::iter::once(y0)
                .chain(d[..3].iter().scan(y0, |p, dk| { *p += dk / 3.0; Some(*p) }))
                .collect();
            let hermite = Segment::Hermite {
                t_old: 1.0,
                h,
                ends: [v(hp[0]), v(hp[3]), v(d[0] / h), v(d[2] / h)],
            };
            let p: Vec<f64> = std::iter::once(y0)
                .chain(d.iter().scan(y0, |p, dk| { *p += dk / 4.0; Some(*p) }))
                .collect();
            let r1 = p[4] - p[0];
            let r2 = 4.0 * (p[1] - p[0]) - r1;
            let r3 = 4.0 * (p[3] - p[0]) - 3.0 * r1 - r2;
            let r4 = 6.0 * (p[2] - p[0]) - 3.0 * r1 - 2.0 * r2 - r3;
            let quartic = Segment::DormandPrince {
                t_old: 1.0,
                h,
                r: [v(y0), v(r1), v(r2), v(r3), v(r4)],
            };
            for (seg, coef, control) in [(&hermite, &d[..3], &hp), (&quartic, &d[..], &p)] {
                let (c, n) = seg.slope_coefficients(0);
                proptest::prop_assert_eq!(n, coef.len());
                for (ck, dk) in c.iter().zip(coef) {
                    proptest::prop_assert!((ck - dk).abs() < 1e-12, "{c:?} against {coef:?}");
                }
                for theta in [0.0, 0.2, 0.5, 0.7, 1.0] {
                    let y = seg.eval(1.0 + theta * h)[0];
                    proptest::prop_assert!((y - bernstein(control, theta)).abs() < 1e-12 * (1.0 + y0.abs()));
                }
                let big = coef.iter().fold(0.0f64, |m, c| m.max(c.abs()));
                let clear = |sign: f64| coef.iter().all(|c| c * sign > 1e-3 * big);
                if clear(1.0) || clear(-1.0) {
                    proptest::prop_assert!(seg.is_monotone(0), "{coef:?}");
                }
                // The slope is the Bernstein form of `D`: where it takes
                // both signs on the step, the step is not monotone.
                let slope: Vec<f64> = (0..=64).map(|j| bernstein(coef, j as f64 / 64.0)).collect();
                let takes = |sign: f64| slope.iter().any(|x| x * sign > 1e-9);
                if takes(1.0) && takes(-1.0) {
                    proptest::prop_assert!(!seg.is_monotone(0), "{coef:?}");
                }
            }
        }
    }

    /// A segment's component is shown monotone where its slope keeps one
    /// sign: on a Hermite segment a line and `theta + theta^2 / 4` are,
    /// forward and backward in time. Not shown: `3 theta^2 - 2 theta^3`
    /// (its slope `6 theta (1 - theta)` is 0 at the ends), `theta -
    /// theta^2` (a maximum at 1/2), a slope of 1 at both ends and -0.35 at
    /// its vertex, a component out of range. On a Dormand-Prince segment:
    /// a step of `y' = 1` is a line, shown; `theta + theta u / 2` (slope
    /// `1.5 - theta`) is shown, `theta u` (slope `1 - 2 theta`) is not.
    #[test]
    fn a_component_is_monotone_where_its_slopes_bernstein_coefficients_keep_one_sign() {
        let v = |x: f64| SVector::<f64, 1>::new(x);
        let hermite = |h: f64, y0: f64, y1: f64, m0: f64, m1: f64| Segment::Hermite {
            t_old: 0.0,
            h,
            ends: [v(y0), v(y1), v(m0 / h), v(m1 / h)],
        };
        assert!(hermite(0.5, 1.0, 3.0, 2.0, 2.0).is_monotone(0));
        assert!(hermite(0.5, 1.0, -1.0, -2.0, -2.0).is_monotone(0));
        assert!(hermite(0.5, 0.0, 1.25, 1.0, 1.5).is_monotone(0));
        assert!(hermite(-0.5, 0.0, 1.25, 1.0, 1.5).is_monotone(0));
        assert!(!hermite(0.5, 0.0, 1.0, 0.0, 0.0).is_monotone(0));
        assert!(!hermite(0.5, 0.0, 0.0, 1.0, -1.0).is_monotone(0));
        // Slopes of one sign at both ends, and of the other at the vertex:
        // `theta - 3 theta^2 + 2.1 theta^3`-like, 1 at both ends.
        assert!(!hermite(0.5, 0.0, 0.1, 1.0, 1.0).is_monotone(0));
        assert!(!hermite(0.5, 1.0, 3.0, 2.0, 2.0).is_monotone(1));
        // Clear of zero by more than rounding: a constant is not shown, nor
        // `-theta - theta^2 + 2 theta^3 / 3`-like slopes `-1, 0, -1`, nor
        // a middle coefficient of 1e-12 beside ends of 1e6 (within 16 eps
        // of their sum); 1e-3 there is.
        assert!(!hermite(0.5, 2.0, 2.0, 0.0, 0.0).is_monotone(0));
        assert!(!hermite(0.5, 0.0, -2.0 / 3.0, -1.0, -1.0).is_monotone(0));
        let mid = |c: f64| hermite(1.0, 0.0, (2e6 + c) / 3.0, 1e6, 1e6);
        assert!(!mid(1e-12).is_monotone(0));
        assert!(mid(1e-3).is_monotone(0));
        let k = [SVector::<f64, 1>::new(1.0); 7];
        let line = Segment::dormand_prince(0.0, 0.5, &v(0.0), &v(0.5), &k);
        assert!(line.is_monotone(0));
        assert!(!line.is_monotone(1));
        let quartic = |r1: f64, r2: f64| Segment::DormandPrince {
            t_old: 0.0,
            h: 1.0,
            r: [v(0.0), v(r1), v(r2), v(0.0), v(0.0)],
        };
        assert!(quartic(1.0, 0.5).is_monotone(0));
        assert!(quartic(-1.0, -0.5).is_monotone(0));
        assert!(!quartic(0.0, 1.0).is_monotone(0));
    }

    #[test]
    fn status_names_round_trip() {
        for s in Status::ALL {
            assert_eq!(Status::from_name(s.name()), Some(s));
        }
        assert_eq!(Status::from_name("nope"), None);
    }

    #[test]
    fn dense_output_round_trips_through_flat_numbers() {
        let v = |a: f64| SVector::<f64, 2>::new(a, -a);
        let d = DenseOutput {
            segments: vec![
                Segment::DormandPrince {
                    t_old: 0.0,
                    h: 0.5,
                    r: [v(1.0), v(2.0), v(3.0), v(4.0), v(5.0)],
                },
                Segment::Hermite {
                    t_old: 0.5,
                    h: 0.25,
                    ends: [v(1.0), v(2.0), v(3.0), v(4.0)],
                },
            ],
            direction: 1.0,
        };
        assert_eq!(DenseOutput::from_flat(&d.to_flat()), Some(d.clone()));
        assert_eq!(DenseOutput::<2>::from_flat(&d.to_flat()[..7]), None);
    }

    /// A run of two components through the points `(t_i, (t_i, -t_i))`.
    fn run(t: &[f64], counts: Counts, status: Status, warnings: &[&str]) -> Solution<2> {
        let at = |t: f64| SVector::<f64, 2>::new(t, -t);
        Solution {
            t: t.to_vec(),
            y: t.iter().map(|&t| at(t)).collect(),
            status,
            message: status.name().to_string(),
            counts,
            events: vec![EventRecord {
                t: vec![t[0] + 0.5],
                y: vec![at(t[0] + 0.5)],
            }],
            dense: None,
            stiffness_detected_at: None,
            warnings: warnings.iter().map(|w| (*w).to_string()).collect(),
        }
    }

    /// A run succeeds when it reached its span's end or a terminal event,
    /// and only then; its last state and dense output are what it holds.
    #[test]
    fn a_run_succeeds_only_at_its_end_or_a_terminal_event() {
        for status in Status::ALL {
            let r = run(&[0.0, 1.0], Counts::default(), status, &[]);
            let want = matches!(status, Status::Success | Status::Event);
            assert_eq!(r.success(), want, "{status:?}");
            assert_eq!(r.last(), Some(&SVector::<f64, 2>::new(1.0, -1.0)));
            assert_eq!(r.sol(0.5), None, "no dense output kept");
        }
        let mut empty = run(&[0.0], Counts::default(), Status::Success, &[]);
        empty.y.clear();
        assert_eq!(empty.last(), None);
    }

    #[test]
    fn a_run_appended_adds_its_points_events_counters_and_new_warnings() {
        let counts = |rhs_evaluations, steps, accepted, rejected| Counts {
            rhs_evaluations,
            steps,
            accepted,
            rejected,
        };
        let mut first = run(&[0.0, 1.0], counts(7, 2, 2, 0), Status::Success, &["w1"]);
        let mut next = run(
            &[1.0, 2.0, 3.0],
            counts(13, 4, 3, 1),
            Status::MaxSteps,
            &["w1", "w2"],
        );
        // The junction: the run went on from a state a rounding away.
        next.y[0].x += 1e-15;
        let junction = next.y[0];
        first.append(next);
        assert_eq!(first.t, [0.0, 1.0, 2.0, 3.0]);
        assert_eq!(first.y[1], junction);
        assert_eq!(first.y[3], SVector::<f64, 2>::new(3.0, -3.0));
        assert_eq!(first.events[0].t, [0.5, 1.5]);
        assert_eq!(first.counts, counts(20, 6, 5, 1));
        assert_eq!(
            (first.status, first.message.as_str()),
            (Status::MaxSteps, Status::MaxSteps.name())
        );
        assert_eq!(first.warnings, ["w1", "w2"]);
    }

    #[test]
    fn a_hermite_segment_of_a_cubic_is_that_cubic() {
        // y(t) = 1 - 2 t + 3 t^2 + 4 t^3 and its negative, over (0.5, 0.75):
        // a cubic Hermite interpolant of its ends' values and slopes is the
        // cubic itself, inside the step and at both ends.
        let y = |t: f64| 1.0 - 2.0 * t + 3.0 * t * t + 4.0 * t * t * t;
        let dy = |t: f64| -2.0 + 6.0 * t + 12.0 * t * t;
        let v = |a: f64| SVector::<f64, 2>::new(a, -a);
        let (t0, h) = (0.5, 0.25);
        let seg = Segment::Hermite {
            t_old: t0,
            h,
            ends: [v(y(t0)), v(y(t0 + h)), v(dy(t0)), v(dy(t0 + h))],
        };
        assert_eq!((seg.t_old(), seg.t_new()), (0.5, 0.75));
        for t in [0.5, 0.55, 0.6, 0.625, 0.7, 0.75] {
            let got = seg.eval(t);
            assert!(
                (got - v(y(t))).abs().max() < 1e-14,
                "at {t}: {got} against {}",
                y(t)
            );
        }
    }

    /// Two Hermite segments of a broken line, `y = 2 t` over (0.5, 1) and
    /// `y = 2 + 3 (t - 1)` over (1, 2), forwards and the same span
    /// backwards: the dense output is the line on its span, ends included
    /// (each segment continued past its own end would be off it), and `None`
    /// on either side of the span.
    #[test]
    fn dense_output_is_the_segments_on_their_span_and_none_outside() {
        let v = |a: f64| SVector::<f64, 2>::new(a, -a);
        let y = |t: f64| {
            if t <= 1.0 {
                2.0 * t
            } else {
                2.0 + 3.0 * (t - 1.0)
            }
        };
        let piece = |t0: f64, h: f64| {
            let slope = if t0.min(t0 + h) < 1.0 { 2.0 } else { 3.0 };
            Segment::Hermite {
                t_old: t0,
                h,
                ends: [v(y(t0)), v(y(t0 + h)), v(slope), v(slope)],
            }
        };
        let forward = DenseOutput {
            segments: vec![piece(0.5, 0.5), piece(1.0, 1.0)],
            direction: 1.0,
        };
        let backward = DenseOutput {
            segments: vec![piece(2.0, -1.0), piece(1.0, -0.5)],
            direction: -1.0,
        };
        assert_eq!(forward.span(), Some((0.5, 2.0)));
        assert_eq!(backward.span(), Some((2.0, 0.5)));
        for d in [&forward, &backward] {
            for t in [0.5, 0.75, 1.0, 1.5, 2.0] {
                let got = d.eval(t).expect("inside the span");
                assert!((got - v(y(t))).abs().max() < 1e-14, "{t}: {got}");
            }
            for t in [0.25, 0.4999, 2.0001, 3.0] {
                assert_eq!(d.eval(t), None, "{t} is outside");
            }
        }
        // At a junction, the segment ending there: made-up segments that
        // disagree there (y jumps to 5 + 3 (t - 1) at t = 1) show which.
        let jump = |t0: f64, h: f64, y0: f64| Segment::Hermite {
            t_old: t0,
            h,
            ends: [v(y0), v(y0 + 3.0 * h), v(3.0), v(3.0)],
        };
        let forward = DenseOutput {
            segments: vec![piece(0.5, 0.5), jump(1.0, 1.0, 5.0)],
            direction: 1.0,
        };
        assert_eq!(forward.eval(1.0), Some(v(2.0)));
        let backward = DenseOutput {
            segments: vec![jump(2.0, -1.0, 8.0), piece(1.0, -0.5)],
            direction: -1.0,
        };
        assert_eq!(backward.eval(1.0), Some(v(5.0)));
        let empty = DenseOutput::<2> {
            segments: Vec::new(),
            direction: 1.0,
        };
        assert_eq!(empty.eval(0.0), None);
    }
}
