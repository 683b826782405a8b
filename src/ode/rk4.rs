//! Fixed-step classic Runge-Kutta.

use nalgebra::SVector;

use super::options::Checked;
use super::output::Recorder;
use super::solution::{Counts, Segment, Status};
use super::tableau::rk4::B;
use super::{
    all_finite, component, first_non_finite, max_steps_reached, Finished, OdeSystem, Rhs, Run,
    REACHED_END,
};
use crate::numeric::lanes::{Arith, StateVector};
use crate::numeric::mul_add::{MulAdd, Separate};
use crate::numeric::Real;

/// Steps closer than this fraction of `dt` to an output time land on it
/// instead of leaving a sliver step.
const LANDING: f64 = 1e-9;

/// Integrates with RK4 on the grid `t0 + k dt` (in the direction of
/// integration), landing exactly on every output time and on `t_end`.
#[inline(always)]
pub(crate) fn run<A: MulAdd, S: Rhs<N>, const N: usize>(run: Run<'_, '_, S, N>) -> Finished<N> {
    let (sys, c, y0, options, events) = (run.sys, run.c, run.y0, run.options, run.events);
    let t_eval = options.t_eval.as_deref();
    let d = c.direction;
    let mut counts = Counts::default();
    let mut rec = match Recorder::new(c.t0, &y0, d, options, events, false, steps_hint(c)) {
        Ok(r) => r,
        Err(msg) => return Finished::early(c, y0, Status::EventFailed, msg),
    };
    let interpolate = rec.needs_interpolant();
    let (mut t, mut y) = (c.t0, y0);
    let mut f = sys.eval::<A>(t, &y);
    counts.rhs_evaluations += 1;
    let mut schedule = StepGrid::new(c, t_eval);
    let mut status = Status::Success;
    let mut message = String::from(REACHED_END);
    while (c.t_end - t) * d > 0.0 {
        if counts.steps >= c.max_steps {
            (status, message) = max_steps_reached(c.max_steps, t);
            break;
        }
        let t_new = schedule.next();
        let h = t_new - t;
        let y_new = stages::<A, _>(sys, t, &y, &f, h, t_new).0;
        counts.rhs_evaluations += 3;
        counts.steps += 1;
        // A non-finite stage propagates into y_new; only then are the stages
        // evaluated again, to name the culprit (this keeps them out of the
        // loop's registers).
        if !all_finite(&y_new) {
            // The first stage (the derivative at the step's start, computed at
            // the end of the step before) comes first: a force that returned
            // NaN there made it.
            let (y_bad, stages) = stages::<A, _>(sys, t, &y, &f, h, t_new);
            let i = stages
                .iter()
                .find_map(first_non_finite)
                .or_else(|| first_non_finite(&y_bad))
                .unwrap_or(0);
            counts.rejected += 1;
            status = Status::Unstable;
            message = format!(
                "{} of the state or its derivative turned non-finite in the step \
                 from t = {t} to t = {t_new}; \
                 the run stops at t = {t}{}",
                component(sys, i),
                sys.validity_note()
            );
            break;
        }
        counts.accepted += 1;
        let is_last = (c.t_end - t_new) * d <= 0.0;
        let f_new = if interpolate || !is_last {
            counts.rhs_evaluations += 1;
            sys.eval::<A>(t_new, &y_new)
        } else {
            f
        };
        let outcome = if interpolate {
            let seg = Segment::Hermite {
                t_old: t,
                h,
                ends: [y, y_new, f, f_new],
            };
            rec.step(t_new, y_new, Some(&seg))
        } else {
            rec.step(t_new, y_new, None)
        };
        if let Some(end) = outcome.end() {
            (status, message) = end;
            break;
        }
        (t, y, f) = (t_new, y_new, f_new);
    }
    Finished {
        parts: rec.finish(t, y),
        status,
        message,
        counts,
        stiffness_detected_at: None,
    }
}

/// The number of steps of the run's grid, `ceil(|t_end - t0| / dt)`, at
/// most `max_steps` and 2^22: what the recorder sizes its output for once
/// (bounded, in case `dt` is tiny).
#[inline]
pub(crate) fn steps_hint<const N: usize>(c: &Checked<N>) -> usize {
    let n_steps = ((c.t_end - c.t0).abs() / c.dt)
        .ceil()
        .min(c.max_steps as f64) as usize;
    n_steps.min(1 << 22)
}

/// The RK4 time grid `t0 + k dt` (in the direction of integration), landing
/// exactly on each target time that a grid point falls within
/// [`LANDING`]` dt` of.
struct Grid {
    t0: f64,
    step: f64,
    tol: f64,
    d: f64,
    /// The index of the last grid point reached, kept as a float (exact
    /// below 2^53): converting an integer each step costs.
    k: f64,
}

impl Grid {
    fn new(t0: f64, dt: f64, direction: f64) -> Self {
        Self {
            t0,
            step: dt * direction,
            tol: LANDING * dt,
            d: direction,
            k: 0.0,
        }
    }

    /// The end of the next step towards `target`: the next grid point, or
    /// `target` when that is nearer than the grid point after it less the
    /// landing tolerance.
    #[inline(always)]
    fn next(&mut self, target: f64) -> f64 {
        let grid_next = self.t0 + (self.k + 1.0) * self.step;
        let gap = (target - grid_next) * self.d;
        if gap <= self.tol {
            if gap.abs() <= self.tol {
                self.k += 1.0;
            }
            target
        } else {
            self.k += 1.0;
            grid_next
        }
    }
}

/// The ends of an RK4 run's steps: the [`Grid`], landing on each output time
/// in turn and on `t_end`. Shared by the scalar loop and the batch lanes, so
/// that both take the same steps.
pub(crate) struct StepGrid<'a> {
    grid: Grid,
    t_eval: Option<&'a [f64]>,
    /// Index of the next output time.
    next_out: usize,
    t_end: f64,
    d: f64,
}

impl<'a> StepGrid<'a> {
    /// From `c.t0` (output times at or before it are behind already).
    pub(crate) fn new<const N: usize>(c: &Checked<N>, t_eval: Option<&'a [f64]>) -> Self {
        let d = c.direction;
        let next_out = t_eval.map_or(0, |te| {
            te.iter().take_while(|&&x| (x - c.t0) * d <= 0.0).count()
        });
        Self {
            grid: Grid::new(c.t0, c.dt, d),
            t_eval,
            next_out,
            t_end: c.t_end,
            d,
        }
    }

    /// The end of the next step.
    #[inline(always)]
    pub(crate) fn next(&mut self) -> f64 {
        let target = match self.t_eval {
            Some(te) if self.next_out < te.len() => te[self.next_out],
            _ => self.t_end,
        };
        let t_new = self.grid.next(target);
        if (t_new - target) * self.d >= 0.0 && target != self.t_end {
            self.next_out += 1;
        }
        t_new
    }
}

/// A right-hand side over the state vectors `V` the stages are written over,
/// at a time per lane for lanes. (A trait, not a closure: a closure is
/// compiled on its own, without the FMA of the copy of the loop that calls
/// it.)
pub(crate) trait StageRhs<V: StateVector> {
    /// The derivative at `(t, y)`, with `a b + c` evaluated by `A`.
    fn at<A: MulAdd>(&self, t: V::Step, y: &V) -> V;
}

impl<S: Rhs<N>, const N: usize> StageRhs<SVector<f64, N>> for S {
    #[inline(always)]
    fn at<A: MulAdd>(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        self.eval::<A>(t, y)
    }
}

/// One classic RK4 step from `(t, y)` with `f = f(t, y)` already known, to
/// `t_end = t + h`: the new state and the four stages. Written over any
/// [`StateVector`], so that a batch's lanes take exactly the scalar steps.
#[inline(always)]
pub(crate) fn stages<A: MulAdd, V: StateVector>(
    rhs: &impl StageRhs<V>,
    t: f64,
    y: &V,
    f: &V,
    h: f64,
    t_end: f64,
) -> (V, [V; 4])
where
    V::Step: Real,
{
    let step = V::step_of;
    stages_at::<A, V>(rhs, step(t), y, f, step(h), step(t_end))
}

/// [`stages`] with a time and a step size per lane (`V::Step`): lanes
/// whose trajectories are at different times on different grids (ships,
/// each on a stretch of its own), each lane the scalar step of its own.
#[inline(always)]
pub(crate) fn stages_at<A: MulAdd, V: StateVector>(
    rhs: &impl StageRhs<V>,
    t: V::Step,
    y: &V,
    f: &V,
    h: V::Step,
    t_end: V::Step,
) -> (V, [V; 4])
where
    V::Step: Real,
{
    let k1 = *f;
    let half = V::Step::splat(0.5) * h;
    // The weighted sum b1 k1 + .. + b4 k4 is accumulated as the stages come,
    // so that only y, the sum and the latest stage stay live.
    let t_half = t + half;
    let k2 = rhs.at::<A>(t_half, &V::axpy_step::<A>(half, &k1, y));
    let sum = V::axpy::<A>(B[1], &k2, &k1.scaled(B[0]));
    let k3 = rhs.at::<A>(t_half, &V::axpy_step::<A>(half, &k2, y));
    let sum = V::axpy::<A>(B[2], &k3, &sum);
    let k4 = rhs.at::<A>(t_end, &V::axpy_step::<A>(h, &k3, y));
    let sum = V::axpy::<A>(B[3], &k4, &sum);
    let y_new = V::axpy_step::<A>(h, &sum, y);
    (y_new, [k1, k2, k3, k4])
}

/// One classic RK4 step of size `h` from `(t, y)`, given `f = f(t, y)`: the
/// new state `y + h (k1 + 2 k2 + 2 k3 + k4) / 6`. Three evaluations of `sys`.
/// The building block of [`integrate`](super::integrate) with
/// [`Method::Rk4`](super::Method::Rk4), exposed for benchmarks and for users
/// who drive their own loop (a controller in the loop, say).
#[inline]
pub fn rk4_step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    f: &SVector<f64, N>,
    h: f64,
) -> SVector<f64, N> {
    stages::<Separate, _>(&super::Plain(sys), t, y, f, h, t + h).0
}

#[cfg(test)]
mod tests {
    use crate::ode::Options;
    use nalgebra::Vector1;

    /// RK4 evaluates `f` four times a step: its first stage is the last
    /// step's `f` at its end, then three stages and `f` at the new point.
    /// The last step skips that one unless an interpolant needs it (dense
    /// output): `4 n`, or `4 n + 1`, the calls the system really saw.
    #[test]
    fn rk4_evaluates_f_four_times_a_step_and_counts_them() {
        let calls = std::cell::Cell::new(0usize);
        let f = |_t: f64, y: &Vector1<f64>| {
            calls.set(calls.get() + 1);
            -y
        };
        for (options, expected) in [
            (Options::rk4(0.1), 40),
            (Options::rk4(0.1).with_dense_output(), 41),
        ] {
            calls.set(0);
            let run = crate::integrate(&f, (0.0, 1.0), Vector1::new(1.0), &options, &[]).unwrap();
            assert_eq!(run.counts.steps, 10);
            assert_eq!((run.counts.accepted, run.counts.rejected), (10, 0));
            assert_eq!(
                (run.counts.rhs_evaluations, calls.get()),
                (expected, expected)
            );
        }
    }

    /// A step whose state turns non-finite is the run's last, counted as
    /// rejected: `f` NaN from t = 0.55 on fails the 6th step of 0.1.
    #[test]
    fn a_non_finite_step_is_counted_as_rejected() {
        let f = |t: f64, y: &Vector1<f64>| if t > 0.55 { Vector1::new(f64::NAN) } else { -y };
        let run =
            crate::integrate(&f, (0.0, 1.0), Vector1::new(1.0), &Options::rk4(0.1), &[]).unwrap();
        assert_eq!(run.status, crate::Status::Unstable);
        let n = run.counts;
        assert_eq!((n.steps, n.accepted, n.rejected), (6, 5, 1), "{n:?}");
        assert!((run.t.last().unwrap() - 0.5).abs() < 1e-15);
    }

    /// On `y' = 4 t^3` RK4 is Simpson's rule (its stages at `t`, `t + h/2`
    /// twice and `t + h`), exact for cubics: `y = t^4` to rounding, here
    /// from t = 1 to 3 in steps of 0.25.
    #[test]
    fn on_a_cubic_in_t_rk4_is_simpsons_rule() {
        let f = |t: f64, _y: &Vector1<f64>| Vector1::new(4.0 * t.powi(3));
        let run =
            crate::integrate(&f, (1.0, 3.0), Vector1::new(1.0), &Options::rk4(0.25), &[]).unwrap();
        for (t, y) in run.t.iter().zip(&run.y) {
            assert!((y[0] - t.powi(4)).abs() < 1e-13, "{t}: {}", y[0]);
        }
        assert_eq!(run.t.len(), 9);
    }

    /// Output times that end before the span's end: the run goes on to its
    /// end (the state there is its last), recording the output times only.
    #[test]
    fn output_times_may_end_before_the_span() {
        let f = |_t: f64, y: &Vector1<f64>| -y;
        let options = Options::rk4(0.1).with_t_eval(vec![0.0, 0.5]);
        let run = crate::integrate(&f, (0.0, 1.0), Vector1::new(1.0), &options, &[]).unwrap();
        assert_eq!(run.t, vec![0.0, 0.5]);
        assert_eq!(run.counts.steps, 10);
        assert!((run.y[1][0] - (-0.5f64).exp()).abs() < 1e-6, "{:?}", run.y);
    }

    /// `rk4_step`, the step a user's own loop takes: on `y' = -y` it is the
    /// Taylor polynomial `1 - h + h^2/2 - h^3/6 + h^4/24` (RK4 on a linear
    /// system), and on `y' = 4 t^3` from t = 1 Simpson's rule, exact:
    /// `1 + 1.5^4 - 1`.
    #[test]
    fn one_rk4_step_is_the_taylor_polynomial_or_simpsons_rule() {
        let decay = |_t: f64, y: &Vector1<f64>| -y;
        let (y, h) = (Vector1::new(1.0), 0.5);
        let y1 = super::rk4_step(&decay, 0.0, &y, &decay(0.0, &y), h);
        let taylor = 1.0 - h + h * h / 2.0 - h.powi(3) / 6.0 + h.powi(4) / 24.0;
        assert!((y1[0] - taylor).abs() < 1e-15, "{y1}");
        let cubic = |t: f64, _y: &Vector1<f64>| Vector1::new(4.0 * t.powi(3));
        let y1 = super::rk4_step(&cubic, 1.0, &y, &cubic(1.0, &y), h);
        assert!((y1[0] - 1.5f64.powi(4)).abs() < 1e-14, "{y1}");
    }
}
