//! Adaptive Dormand-Prince 5(4) with the step control of Hairer's `DOPRI5`.
//!
//! The controller follows `DOPRI5` (Hairer, Norsett, Wanner, *Solving ODEs I*,
//! sec. II.4 and the code's `DOPCOR`) rule for rule, so that step counts match
//! the Fortran code:
//!
//! * error norm `err = sqrt(1/N sum (e_i / sk_i)^2)`, `sk_i = atol_i + rtol max(|y_i|, |y1_i|)`;
//! * `fac = err^(0.2 - 0.75 beta) / err_old^beta / safety`, clipped to
//!   `[1/10, 1/0.2]` (step ratio within `[0.2, 10]`), `h_new = h / fac`;
//!   `beta = 0.04` (Lund stabilisation, a PI controller), safety 0.9;
//! * accepted when `err <= 1`; then `err_old = max(err, 1e-4)`, and right after
//!   a rejection the step may not grow;
//! * rejected: `h_new = h / min(1/0.2, err^(0.2 - 0.75 beta) / safety)`;
//! * the last step is stretched to `t_end` when `t + 1.01 h` would pass it;
//! * initial step by `HINIT` (Hairer's algorithm, also scipy's
//!   `select_initial_step`, there with RMS norms);
//! * stiffness detection `h lambda > 3.25` on 15 checks.
//!
//! Beyond `DOPRI5`: a non-finite error estimate or state rejects the step
//! (`h *= 0.2`), and a run whose steps keep failing that way stops as
//! [`Status::Unstable`], naming the time and the component.

use nalgebra::SVector;

use super::options::Checked;
use super::output::Recorder;
use super::solution::{Counts, Segment, Status};
use super::tableau::dopri5 as tb;
use super::StageRhs;
use super::{
    all_finite, component, first_non_finite, max_steps_reached, Finished, OdeSystem, Plain, Rhs,
    Run, REACHED_END,
};
use crate::numeric::lanes::StateVector;
use crate::numeric::mul_add::{axpy, MulAdd, Separate};

const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const ORDER: i32 = 5;

/// `HINIT` of `DOPRI5`: `h0 = 0.01 |y|/|f|` (1e-6 if either is tiny), one
/// explicit Euler step to estimate the second derivative, and
/// `h = min(100 h0, (0.01 / max(|f'|, |f|))^(1/5), h_max)`, with the norms
/// `sqrt(sum (v_i/sk_i)^2)`, `sk_i = atol_i + rtol |y_i|`.
pub(crate) fn initial_step<A: MulAdd, S: Rhs<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    c: &Checked<N>,
    h_max: f64,
) -> f64 {
    let sk = |i: usize| c.atol[i] + c.rtol * y[i].abs();
    let (mut dnf, mut dny) = (0.0, 0.0);
    for i in 0..N {
        dnf += (f0[i] / sk(i)).powi(2);
        dny += (y[i] / sk(i)).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    h = h.min(h_max) * c.direction;
    let f1 = sys.eval::<A>(t + h, &axpy::<A, N>(h, f0, y));
    let mut der2 = 0.0;
    for i in 0..N {
        der2 += ((f1[i] - f0[i]) / sk(i)).powi(2);
    }
    let der2 = der2.sqrt() / h;
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h.abs() * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / f64::from(ORDER))
    };
    (100.0 * h.abs()).min(h1).min(h_max) * c.direction
}

/// `DOPRI5`'s stiffness test: `h lambda = h |k7 - k6| / |y1 - y_sti|`, an
/// estimate of `h` times the dominant eigenvalue, is checked every
/// `interval` accepted steps and, while a suspicion lasts, at every step;
/// the problem is stiff at the 15th check in a row above 3.25, and six
/// checks below it clear the suspicion.
pub(crate) struct Stiffness {
    interval: usize,
    /// Accepted steps until the next periodic check (`accepted % interval
    /// == 0`, counted down rather than divided).
    until_check: usize,
    /// Checks above 3.25 since the suspicion began (`IASTI` in `DOPRI5`).
    stiff_checks: usize,
    /// Checks below it since the last one above (`NONSTI`).
    calm_checks: usize,
}

impl Stiffness {
    pub(crate) fn new(interval: usize) -> Self {
        Self {
            interval,
            until_check: interval,
            stiff_checks: 0,
            calm_checks: 0,
        }
    }

    /// After an accepted step of size `h` with stages `k7`, `k6`, solution
    /// `y1` and sixth-stage state `y_sti`: whether this check is the 15th
    /// in a row above 3.25 (true once per suspicion).
    #[inline(always)]
    fn is_stiff_after<const N: usize>(
        &mut self,
        h: f64,
        k7: &SVector<f64, N>,
        k6: &SVector<f64, N>,
        y1: &SVector<f64, N>,
        y_sti: &SVector<f64, N>,
    ) -> bool {
        self.advance() && self.check(h_lambda(h, k7, k6, y1, y_sti))
    }

    /// Counts an accepted step: whether it is to be checked (periodically,
    /// or at every step while a suspicion lasts).
    #[inline(always)]
    pub(crate) fn advance(&mut self) -> bool {
        self.until_check -= 1;
        let periodic = self.until_check == 0;
        if periodic {
            self.until_check = self.interval;
        }
        periodic || self.stiff_checks > 0
    }

    /// A check of `h lambda`: whether it is the 15th in a row above 3.25.
    #[inline(always)]
    pub(crate) fn check(&mut self, h_lambda: f64) -> bool {
        if h_lambda.abs() > 3.25 {
            self.calm_checks = 0;
            self.stiff_checks += 1;
            self.stiff_checks == 15
        } else {
            self.calm();
            false
        }
    }

    /// A calm check: the 6th in a row clears a suspicion.
    #[inline(always)]
    fn calm(&mut self) {
        self.calm_checks += 1;
        if self.calm_checks == 6 {
            self.stiff_checks = 0;
        }
    }
}

/// `h lambda = h |k7 - k6| / |y1 - y_sti|` (0 when `y1 = y_sti`).
#[inline(always)]
pub(crate) fn h_lambda<const N: usize>(
    h: f64,
    k7: &SVector<f64, N>,
    k6: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    y_sti: &SVector<f64, N>,
) -> f64 {
    let num = (k7 - k6).norm_squared();
    let den = (y1 - y_sti).norm_squared();
    if den > 0.0 {
        h * (num / den).sqrt()
    } else {
        0.0
    }
}

/// A run's start from `y0` at `t0`: the first derivative, the first step
/// size (the options' `first_step`, else `HINIT`) and the evaluations that
/// took. Shared by the solo loop and the batch lanes' members.
#[inline(always)]
pub(crate) fn start<A: MulAdd, S: Rhs<N>, const N: usize>(
    sys: &S,
    y0: &SVector<f64, N>,
    c: &Checked<N>,
    h_max: f64,
) -> (SVector<f64, N>, f64, usize) {
    let d = c.direction;
    let f0 = sys.eval::<A>(c.t0, y0);
    let mut evaluations = 1;
    let mut h = match c.first_step {
        Some(h) => h * d,
        None => {
            evaluations += 1;
            initial_step::<A, S, N>(sys, c.t0, y0, &f0, c, h_max)
        }
    };
    if !(h.abs() > 0.0) {
        // An infinite derivative at t0 makes HINIT's guess 0 (its norm is
        // infinite): start from `h_max` and let the run reject the
        // non-finite steps, so that it names the component (`Unstable`).
        h = h_max * d;
    }
    (f0, h, evaluations)
}

/// `DOPRI5`'s step controller between steps: `err_old^beta` of the last
/// accepted step and whether the last step was rejected. Shared by the
/// solo loop and the batch lanes, which keep one per lane.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Controller {
    /// `max(err_old, 1e-4)^beta`, formed once an accepted step.
    fac_old_beta: f64,
    reject: bool,
}

impl Controller {
    pub(crate) fn new() -> Self {
        let fac_old: f64 = 1e-4;
        Self {
            fac_old_beta: fac_old.powf(BETA),
            reject: false,
        }
    }

    /// After a step of size `h` whose error norm `err` is finite: whether
    /// it is accepted (`err <= 1`) and the next step size,
    /// `h / clamp(err^(0.2 - 0.75 beta) / err_old^beta / safety, 1/10, 5)`
    /// capped at `h_max` and, right after a rejection, at `|h|`; for a
    /// rejected step `h / min(5, err^(0.2 - 0.75 beta) / safety)`.
    #[inline(always)]
    pub(crate) fn judge(&mut self, err: f64, h: f64, h_max: f64, d: f64) -> (bool, f64) {
        let expo1 = 0.2 - BETA * 0.75;
        let fac11 = err.powf(expo1);
        if err <= 1.0 {
            let fac = (fac11 / self.fac_old_beta / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
            let mut h_new = (h / fac).clamp(-h_max, h_max);
            self.fac_old_beta = err.max(1e-4).powf(BETA);
            if self.reject {
                h_new = d * h_new.abs().min(h.abs());
            }
            self.reject = false;
            (true, h_new)
        } else {
            self.reject = true;
            (false, h / (1.0 / FAC_MIN).min(fac11 / SAFETY))
        }
    }

    /// A step rejected for a non-finite result (its size is cut by the caller).
    pub(crate) fn reject_non_finite(&mut self) {
        self.reject = true;
    }
}

/// The step from `t` of size `h`, stretched to the span's end when
/// `t + 1.01 h` would pass it: its size, its end (`t_end` exactly for the
/// last step) and whether it is the last.
#[inline(always)]
pub(crate) fn stretch<const N: usize>(t: f64, h: f64, c: &Checked<N>) -> (f64, f64, bool) {
    if (t + 1.01 * h - c.t_end) * c.direction > 0.0 {
        (c.t_end - t, c.t_end, true)
    } else {
        (h, t + h, false)
    }
}

/// Whether a step of size `h` from `t` is too small to change `t`
/// (`0.1 |h| <= |t| eps`).
#[inline(always)]
pub(crate) fn too_small(t: f64, h: f64) -> bool {
    0.1 * h.abs() <= t.abs() * f64::EPSILON
}

/// The error norm `sqrt(1/N sum (e_i / sk_i)^2)`,
/// `sk_i = atol_i + rtol max(|y_i|, |y1_i|)`.
#[inline(always)]
pub(crate) fn error_norm<const N: usize>(
    c: &Checked<N>,
    y: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    e: &SVector<f64, N>,
) -> f64 {
    let mut err = 0.0;
    for i in 0..N {
        let sk = c.atol[i] + c.rtol * y[i].abs().max(y1[i].abs());
        err += (e[i] / sk).powi(2);
    }
    (err / N as f64).sqrt()
}

/// Integrates with Dormand-Prince 5(4).
#[inline(always)]
pub(crate) fn run<A: MulAdd, S: Rhs<N>, const N: usize>(run: Run<'_, '_, S, N>) -> Finished<N> {
    let (sys, c, y0, options, events) = (run.sys, run.c, run.y0, run.options, run.events);
    let stop_on_stiffness = options.stop_on_stiffness;
    let d = c.direction;
    let h_max = c.h_max();
    let mut counts = Counts::default();
    let mut rec = match Recorder::new(c.t0, &y0, d, options, events, true, 256) {
        Ok(r) => r,
        Err(msg) => return Finished::early(c, y0, Status::EventFailed, msg),
    };
    let (mut t, mut y) = (c.t0, y0);
    let mut k = [SVector::<f64, N>::zeros(); 7];
    let mut h;
    (k[0], h, counts.rhs_evaluations) = start::<A, S, N>(sys, &y, c, h_max);
    let mut control = Controller::new();
    // Consecutive rejections for a non-finite result, and where.
    let mut non_finite: Option<(f64, usize)> = None;
    let mut stiffness = Stiffness::new(options.stiffness_check_interval);
    let mut stiffness_detected_at = None;
    let mut status = Status::Success;
    let mut message = String::from(REACHED_END);
    if c.t_end == c.t0 {
        return Finished {
            parts: rec.finish(t, y),
            status,
            message,
            counts,
            stiffness_detected_at,
        };
    }
    loop {
        if counts.steps >= c.max_steps {
            (status, message) = max_steps_reached(c.max_steps, t);
            break;
        }
        if too_small(t, h) {
            (status, message) = match non_finite {
                Some((t_bad, i)) => (
                    Status::Unstable,
                    format!(
                        "{} of the state or its derivative is non-finite in every step \
                         beyond t = {t_bad}; \
                         the step size fell to {h:e}{}",
                        component(sys, i),
                        sys.validity_note()
                    ),
                ),
                None => (
                    Status::StepTooSmall,
                    format!("step size {h:e} too small at t = {t}"),
                ),
            };
            break;
        }
        let (h_step, t_ph, last) = stretch(t, h, c);
        h = h_step;
        counts.steps += 1;
        let (y1, ysti, err_vec) = stages::<A, S, N>(sys, t, &y, h, t_ph, &mut k);
        counts.rhs_evaluations += 6;
        let err = error_norm(c, &y, &y1, &err_vec);
        // Diagnose by the first stage whose derivative is non-finite (that is
        // where the model failed), else by the state.
        let bad = if all_finite(&y1) && all_finite(&k[6]) {
            None
        } else {
            k.iter()
                .find_map(first_non_finite)
                .or_else(|| first_non_finite(&y1))
        };
        if !err.is_finite() || bad.is_some() {
            // Reject and shrink as far as one step may.
            let i = bad.or_else(|| first_non_finite(&err_vec)).unwrap_or(0);
            // (Unreachable without a NaN somewhere; index 0 is a placeholder.)
            non_finite = Some((t, i));
            counts.rejected += 1;
            control.reject_non_finite();
            h *= FAC_MIN;
            continue;
        }
        let (accepted, h_new) = control.judge(err, h, h_max, d);
        if accepted {
            non_finite = None;
            counts.accepted += 1;
            if stiffness.is_stiff_after(h, &k[6], &k[5], &y1, &ysti)
                && stiffness_detected_at.is_none()
            {
                stiffness_detected_at = Some(t);
                if stop_on_stiffness {
                    status = Status::Stiff;
                    message = format!("the problem seems to become stiff at t = {t}");
                }
            }
            let seg = rec
                .needs_segment(t_ph)
                .then(|| Segment::dormand_prince(t, h, &y, &y1, &k));
            let outcome = rec.step(t_ph, y1, seg.as_ref());
            k[0] = k[6];
            y = y1;
            t = t_ph;
            if let Some(end) = outcome.end() {
                (status, message) = end;
                break;
            }
            if status == Status::Stiff || last {
                break;
            }
        } else {
            counts.rejected += 1;
        }
        h = h_new;
    }
    Finished {
        parts: rec.finish(t, y),
        status,
        message,
        counts,
        stiffness_detected_at,
    }
}

/// The six new stages of a Dormand-Prince step from `(t, y)` of size `h`
/// ending at `t_end` (`t + h`, or the span's end exactly), with `k[0] = f(t, y)`
/// given: fills `k[1..7]` (`k[6]` is the FSAL stage at the new point) and
/// returns the 5th-order solution, the 6th stage's state (for stiffness
/// detection) and the error estimate `h sum e_i k_i`.
#[inline(always)]
fn stages<A: MulAdd, S: Rhs<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    h: f64,
    t_end: f64,
    k: &mut [SVector<f64, N>; 7],
) -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
    dopri_stages::<A, SVector<f64, N>>(sys, stage_times(t, h, t_end), y, h, k)
}

/// The times at which a Dormand-Prince step from `t` of size `h`, ending
/// at `t_end` (`t + h`, or the span's end exactly), evaluates its new
/// stages: `t + c_i h` for stages 2 to 5, then `t_end` for stages 6 and 7
/// ([`dopri_stages`]' `times`).
#[inline(always)]
pub(crate) fn stage_times(t: f64, h: f64, t_end: f64) -> [f64; 5] {
    [
        t + tb::C2 * h,
        t + tb::C3 * h,
        t + tb::C4 * h,
        t + tb::C5 * h,
        t_end,
    ]
}

/// The six new stages of a Dormand-Prince step of size `h` from `y`, with
/// `k[0] = f(t, y)` given, the right-hand side evaluated at `times` (the
/// nodes `t + c_i h` of stages 2 to 5, then the step's end for stages 6
/// and 7): fills `k[1..7]` and returns the 5th-order solution, the sixth
/// stage's state and the error estimate. Written over any [`StateVector`],
/// with a step size and times per lane for lanes, so that a batch's lanes
/// take exactly the scalar steps.
///
/// The stages are locals, stored into the caller's array at the end: a
/// derivative stored into the array and read back by the next stage made
/// the compiler write it as scalars and copy it as vectors, a
/// store-forwarding stall on every evaluation's critical path.
#[inline(always)]
pub(crate) fn dopri_stages<A: MulAdd, V: StateVector>(
    rhs: &impl StageRhs<V>,
    times: [V::Step; 5],
    y: &V,
    h: V::Step,
    k: &mut [V; 7],
) -> (V, V, V) {
    let k0 = k[0];
    let (a3, a4, a5, a6) = (tb::A3, tb::A4, tb::A5, tb::A6);
    let k1 = rhs.at::<A>(times[0], &stage::<A, V>(y, h, &[(tb::A21, &k0)]));
    let k2 = rhs.at::<A>(
        times[1],
        &stage::<A, V>(y, h, &[(a3[0], &k0), (a3[1], &k1)]),
    );
    let k3 = rhs.at::<A>(
        times[2],
        &stage::<A, V>(y, h, &[(a4[0], &k0), (a4[1], &k1), (a4[2], &k2)]),
    );
    let k4 = rhs.at::<A>(
        times[3],
        &stage::<A, V>(
            y,
            h,
            &[(a5[0], &k0), (a5[1], &k1), (a5[2], &k2), (a5[3], &k3)],
        ),
    );
    let y_sti = stage::<A, V>(
        y,
        h,
        &[
            (a6[0], &k0),
            (a6[1], &k1),
            (a6[2], &k2),
            (a6[3], &k3),
            (a6[4], &k4),
        ],
    );
    let k5 = rhs.at::<A>(times[4], &y_sti);
    let a7 = tb::A7;
    let sum7 = weighted::<A, V>(&[
        (a7[0], &k0),
        (a7[1], &k2),
        (a7[2], &k3),
        (a7[3], &k4),
        (a7[4], &k5),
    ]);
    let y1 = V::axpy_step::<A>(h, &sum7, y);
    let k6 = rhs.at::<A>(times[4], &y1);
    let e = tb::E;
    let err = weighted::<A, V>(&[
        (e[0], &k0),
        (e[1], &k2),
        (e[2], &k3),
        (e[3], &k4),
        (e[4], &k5),
        (e[5], &k6),
    ])
    .scaled_step(h);
    (k[1], k[2], k[3], k[4], k[5], k[6]) = (k1, k2, k3, k4, k5, k6);
    (y1, y_sti, err)
}

/// One Dormand-Prince 5(4) step of size `h` from `(t, y)`, given
/// `f0 = f(t, y)`: the 5th-order solution, the derivative there (the next
/// step's first stage, FSAL) and the local error estimate `y5 - y4`. Six
/// evaluations of `sys`. The building block of
/// [`integrate`](super::integrate), exposed for benchmarks and custom loops;
/// it does no error control.
#[inline]
pub fn dopri5_step<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    h: f64,
) -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
    let mut k = [SVector::<f64, N>::zeros(); 7];
    k[0] = *f0;
    let (y1, _, err) = stages::<Separate, _, N>(&Plain(sys), t, y, h, t + h, &mut k);
    (y1, k[6], err)
}

/// `y + h sum_j a_j k_j` over the stages given.
#[inline(always)]
fn stage<A: MulAdd, V: StateVector>(y: &V, h: V::Step, terms: &[(f64, &V)]) -> V {
    V::axpy_step::<A>(h, &weighted::<A, V>(terms), y)
}

/// `sum_j w_j x_j` over the pairs given (at least one), accumulated in
/// their order.
///
/// A loop, not `Iterator::fold` with a closure: in the ships' lanes the
/// compiler left the fold out of line, compiled without the lane copy's
/// target features (AVX, FMA), so each multiply-add called `fma` in
/// software.
#[inline(always)]
fn weighted<A: MulAdd, V: StateVector>(terms: &[(f64, &V)]) -> V {
    let (w0, x0) = terms[0];
    let mut acc = x0.scaled(w0);
    for &(w, x) in &terms[1..] {
        acc = V::axpy::<A>(w, x, &acc);
    }
    acc
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ode::{options, Options};
    use nalgebra::Vector1;

    /// `HINIT` worked by hand for `y' = -10 y + 5 t`, `y0 = 1` at `t = 0`,
    /// with `sk = atol + rtol |y0|`: `h0 = 0.01 |y|/|f| = 1e-3`; the Euler
    /// step to `h0` gives `f1 - f0 = 100 h0 + 5 h0`, so `|f'| = 105 / sk`
    /// above `|f| = 10 / sk`, and `h = min(100 h0, (0.01 sk / 105)^(1/5),
    /// h_max)`, which is the root here (0.039): both directions (backward,
    /// `y` rises as `t` falls: `105 / sk` again), and `h_max` when smaller.
    #[test]
    fn the_first_step_is_hinits() {
        let f = |t: f64, y: &Vector1<f64>| -10.0 * y + Vector1::new(5.0 * t);
        let sys = Plain(&f);
        let (rtol, atol) = (1e-3, 1e-6);
        let sk: f64 = atol + rtol;
        let root = |der: f64| (0.01 * sk / der).powf(0.2);
        for (t_end, h_max, expected) in [
            (10.0, 10.0, root(105.0)),
            (-10.0, 10.0, -root(105.0)),
            (10.0, 0.01, 0.01),
            (-10.0, 0.01, -0.01),
        ] {
            let y = Vector1::new(1.0);
            let c = options::check::<1>(&Options::rk45(rtol, atol), (0.0, t_end), y.as_slice())
                .unwrap();
            let h = initial_step::<Separate, _, 1>(&sys, 0.0, &y, &f(0.0, &y), &c, h_max);
            assert!(
                (h - expected).abs() < 1e-12 * expected.abs(),
                "{h} vs {expected}"
            );
        }
        // y' = -1000 y: h0 = 1e-5, and 100 h0 = 1e-3 binds, below the root
        // (0.01 sk / 1e6)^(1/5) = 0.0063.
        let stiff = |_t: f64, y: &Vector1<f64>| -1000.0 * y;
        for t_end in [1.0, -1.0] {
            let y = Vector1::new(1.0);
            let c = options::check::<1>(&Options::rk45(rtol, atol), (0.0, t_end), y.as_slice())
                .unwrap();
            let h =
                initial_step::<Separate, _, 1>(&Plain(&stiff), 0.0, &y, &stiff(0.0, &y), &c, 1.0);
            assert!((h - 1e-3 * t_end).abs() < 1e-15, "{h}");
        }
        // y' = 1 from y0 = 0: h0 = 1e-6, no second derivative, and the
        // root (0.01 atol)^(1/5) = 0.025 is above 100 h0.
        let one = |_t: f64, _y: &Vector1<f64>| Vector1::new(1.0);
        let y = Vector1::new(0.0);
        let c = options::check::<1>(&Options::rk45(rtol, atol), (0.0, 1.0), y.as_slice()).unwrap();
        let h = initial_step::<Separate, _, 1>(&Plain(&one), 0.0, &y, &one(0.0, &y), &c, 10.0);
        assert!((h - 1e-4).abs() < 1e-18, "{h}");
        // At rest (y' = 0): no derivative at all, h = max(1e-3 h0, 1e-6).
        let rest = |_t: f64, _y: &Vector1<f64>| Vector1::new(0.0);
        let h = initial_step::<Separate, _, 1>(&Plain(&rest), 0.0, &y, &rest(0.0, &y), &c, 10.0);
        assert_eq!(h, 1e-6);
    }

    /// `DOPRI5`'s counting: a check every `interval` accepted steps, and at
    /// every step while a suspicion lasts; stiff at the 15th check above
    /// 3.25 (`IASTI`), with fewer than 6 calm checks (`NONSTI`) between
    /// them; 6 calm checks clear the suspicion and the periodic checks
    /// resume on their schedule.
    #[test]
    fn stiffness_is_checked_periodically_and_at_every_step_while_suspected() {
        let mut s = Stiffness::new(10);
        let checked: Vec<usize> = (1..=30).filter(|_| s.advance()).collect();
        assert_eq!(checked, [10, 20, 30]);
        assert!(!s.check(4.0), "one check above begins a suspicion");
        assert!((0..5).all(|_| s.advance()), "checked at every step");
        // 9 more above, 5 calm (the suspicion lasts), then 5 above: the 15th.
        assert!((0..9).all(|_| !s.check(-3.3)));
        assert!((0..5).all(|_| !s.check(3.25)));
        assert!(s.advance());
        assert!((0..4).all(|_| !s.check(3.3)));
        assert!(s.check(3.3), "the 15th above");
        assert!(!s.check(3.3), "reported once");
        // Six calm checks clear it: back to every 10th step, 6 steps having
        // passed since the last periodic check (at 30).
        assert!((0..6).all(|_| !s.check(0.0)));
        let checked: Vec<usize> = (1..=20).filter(|_| s.advance()).collect();
        assert_eq!(checked, [4, 14]);
        // A check above restarts the count of calm ones: 5 calm, one above,
        // one calm, and the suspicion lasts; 5 more calm (6 in a row) clear
        // it (the steps here are not periodic ones).
        assert!(!s.check(4.0));
        assert!((0..5).all(|_| !s.check(1.0)));
        assert!(!s.check(4.0) && !s.check(1.0));
        assert!(s.advance(), "still suspected");
        assert!((0..5).all(|_| !s.check(1.0)));
        assert!(!s.advance(), "cleared");
    }

    /// `h lambda = h |k7 - k6| / |y1 - y_sti|`, and 0 when the states agree.
    #[test]
    fn h_lambda_is_the_step_times_the_stages_difference_over_the_states() {
        let (k7, k6) = (Vector1::new(3.0), Vector1::new(-1.0));
        let (y1, y_sti) = (Vector1::new(0.5), Vector1::new(0.3));
        assert!((h_lambda(0.1, &k7, &k6, &y1, &y_sti) - 0.1 * 4.0 / 0.2).abs() < 1e-14);
        assert_eq!(h_lambda(0.1, &k7, &k6, &y1, &y1), 0.0);
    }

    /// The step controller worked by hand: a tiny error grows the step by
    /// the most (10x), within `h_max` (either direction); a rejection
    /// shrinks it by `err^0.17 / 0.9`; the step after a rejection, for an
    /// error or a non-finite result, does not grow.
    #[test]
    fn the_controller_grows_steps_within_limits_and_not_after_a_rejection() {
        let mut c = Controller::new();
        assert_eq!(c.judge(1e-10, 0.1, 10.0, 1.0), (true, 0.1 / 0.1));
        assert_eq!(c.judge(1e-10, -5.0, 10.0, -1.0), (true, -10.0));
        let (accepted, h) = c.judge(2.0, 1.0, 10.0, 1.0);
        assert!(
            !accepted && (h - 0.9 / 2f64.powf(0.17)).abs() < 1e-15,
            "{h}"
        );
        assert_eq!(c.judge(1e-10, 0.8, 10.0, 1.0), (true, 0.8));
        assert_eq!(c.judge(1e-10, 0.8, 10.0, 1.0), (true, 8.0), "grows again");
        let mut c = Controller::new();
        c.reject_non_finite();
        assert_eq!(c.judge(1e-10, -0.1, 10.0, -1.0), (true, -0.1));
    }

    /// An infinite derivative at t0: HINIT's first guess is `0.01 |y| /
    /// |f| = 0` and its root `(0.01 / |f|)^(1/5)` is 0 too, so `start`
    /// falls back on `h_max` in the run's direction (two evaluations: f0
    /// and HINIT's Euler step). The run then rejects the non-finite steps
    /// down to the smallest and names the component, where a zero first
    /// step would have stopped it at once as a step too small.
    #[test]
    fn an_infinite_derivative_at_t0_starts_from_h_max_and_is_reported() {
        let f = |_t: f64, _y: &Vector1<f64>| Vector1::new(f64::INFINITY);
        let y = Vector1::new(1.0);
        for t_end in [10.0, -10.0] {
            let c = options::check::<1>(&Options::rk45(1e-6, 1e-9), (1.0, t_end), y.as_slice())
                .unwrap();
            let f0 = f(1.0, &y);
            assert_eq!(
                initial_step::<Separate, _, 1>(&Plain(&f), 1.0, &y, &f0, &c, 2.0),
                0.0
            );
            let (k0, h, evaluations) = start::<Separate, _, 1>(&Plain(&f), &y, &c, 2.0);
            assert_eq!(
                (k0[0], h, evaluations),
                (f64::INFINITY, 2.0 * t_end / 10.0, 2)
            );
            let run =
                crate::integrate(&f, (1.0, t_end), y, &Options::rk45(1e-6, 1e-9), &[]).unwrap();
            assert_eq!(run.status, crate::Status::Unstable, "{}", run.message);
            assert!(run.message.contains("component 0 "), "{}", run.message);
        }
    }

    /// A state that overflows while every derivative stays finite: `y' =
    /// 1e308` from `y0 = 1e308` passes the largest double (1.797e308) at
    /// `t = (MAX - 1e308) / 1e308 = 0.797693`. The error test alone cannot
    /// see it (its scale `atol + rtol |y1|` is infinite too, so the error
    /// is 0): the step is rejected for its state, the run stops there as
    /// unstable, naming the component, and no infinite state is returned.
    /// Every step tried is counted as accepted or rejected.
    #[test]
    fn an_overflowing_state_is_rejected_and_reported() {
        let f = |_t: f64, _y: &Vector1<f64>| Vector1::new(1e308);
        let options = Options::rk45(1e-6, 1e-9);
        let run = crate::integrate(&f, (0.0, 1.0), Vector1::new(1e308), &options, &[]).unwrap();
        assert_eq!(run.status, crate::Status::Unstable, "{}", run.message);
        assert!(run.message.contains("component 0 "), "{}", run.message);
        assert!(run.y.iter().all(|y| y[0].is_finite()), "{:?}", run.y.last());
        let t_blow = (f64::MAX - 1e308) / 1e308;
        assert!(
            (run.t.last().unwrap() - t_blow).abs() < 1e-9,
            "{:?}",
            run.t.last()
        );
        let n = run.counts;
        assert!(
            n.rejected > 0 && n.steps == n.accepted + n.rejected,
            "{n:?}"
        );
    }

    /// A step is stretched to the span's end when it would leave less than
    /// 1 % of itself (at exactly 1 % it is not) and cut to the end when it
    /// passes it, in either direction.
    #[test]
    fn a_step_is_stretched_or_cut_to_the_spans_end() {
        let c = |t_end: f64| {
            options::check::<1>(&Options::rk45(1e-6, 1e-9), (0.0, t_end), &[1.0]).unwrap()
        };
        for d in [1.0, -1.0] {
            assert_eq!(stretch(0.0, d, &c(3.0 * d)), (d, d, false));
            assert_eq!(stretch(0.0, d, &c(1.005 * d)), (1.005 * d, 1.005 * d, true));
            assert_eq!(stretch(0.0, d, &c(1.01 * d)), (d, d, false), "1 % left");
            assert_eq!(
                stretch(0.0, 2.0 * d, &c(2.01 * d)),
                (2.01 * d, 2.01 * d, true)
            );
            assert_eq!(stretch(0.0, d, &c(0.5 * d)), (0.5 * d, 0.5 * d, true));
            assert!(stretch(1.0, d, &c(1.0 + 1.005 * d)).2);
        }
    }
}
