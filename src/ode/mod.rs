//! Integrators for any system `y' = f(t, y)` over a fixed-size state
//! `SVector<f64, N>`: fixed-step RK4 and adaptive Dormand-Prince 5(4) with
//! error control, dense output and events.
//!
//! The steppers know nothing of ships: they integrate any [`OdeSystem`]
//! (a [`Vessel`](crate::Vessel) is one; so is any closure
//! `Fn(f64, &SVector<f64, N>) -> SVector<f64, N>`).
//!
//! # Example
//! ```
//! use approx::assert_relative_eq;
//! use hydrobody::ode::{integrate, Options};
//! use nalgebra::SVector;
//! // y' = -y, y(0) = 1.
//! let f = |_t: f64, y: &SVector<f64, 1>| -y;
//! let sol = integrate(&f, (0.0, 2.0), SVector::<f64, 1>::new(1.0), &Options::rk45(1e-10, 1e-12), &[])?;
//! assert_relative_eq!(sol.last().unwrap()[0], (-2.0f64).exp(), max_relative = 1e-9);
//! # Ok::<(), hydrobody::Error>(())
//! ```

mod dopri;
mod events;
mod options;
mod output;
mod rk4;
mod solution;
pub mod tableau;

use nalgebra::SVector;

pub use dopri::dopri5_step;
pub(crate) use dopri::{
    dopri_stages, error_norm, h_lambda, stage_times as dopri_stage_times, start as dopri_start,
    stretch, too_small, Controller, Stiffness,
};
pub use events::{Direction, Event, EventFn};
pub(crate) use options::{check, Checked};
pub use options::{
    Atol, AtolRecord, Method, Options, OptionsRecord, MAX_DENSE_SEGMENTS, MAX_EVENT_SAMPLES,
    MAX_OUTPUT_POINTS, MAX_STEPS,
};
pub use rk4::rk4_step;
pub(crate) use rk4::{
    stages as rk4_stages, stages_at as rk4_stages_at, steps_hint, StageRhs, StepGrid,
};
pub(crate) use solution::Segment;
pub use solution::{Counts, DenseOutput, EventRecord, Solution, Status};

use crate::error::Result;
use crate::numeric::mul_add::MulAdd;
use output::Parts;
pub(crate) use output::Recorder;

/// A system of ordinary differential equations `y' = f(t, y)`.
pub trait OdeSystem<const N: usize> {
    /// The derivative `f(t, y)`.
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;

    /// A name for component `i` of the state, used in failure messages
    /// (default: none, the index alone is given).
    fn component_name(&self, _i: usize) -> Option<&'static str> {
        None
    }
}

/// What the steppers call: a right-hand side with `a b + c` evaluated by
/// `A` (see `mul_add`), and the components' names. A user's [`OdeSystem`]
/// is one through [`Plain`]; a [`Vessel`](crate::Vessel) is one with its
/// right-hand side written generic over `A`.
pub(crate) trait Rhs<const N: usize> {
    /// The derivative `f(t, y)`.
    fn eval<A: MulAdd>(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N>;
    /// A name for component `i`, as [`OdeSystem::component_name`].
    fn name(&self, i: usize) -> Option<&'static str>;
    /// Why a model in the right-hand side last answered outside its range
    /// of validity, taken (`"; why"`, or nothing): the end of the message of
    /// a run that turned non-finite. The integrator knows no model: it asks
    /// its right-hand side.
    fn validity_note(&self) -> String {
        String::new()
    }
}

/// A user's system as the steppers call it: its right-hand side as written.
pub(crate) struct Plain<'a, S>(pub &'a S);

impl<S: OdeSystem<N>, const N: usize> Rhs<N> for Plain<'_, S> {
    #[inline(always)]
    fn eval<A: MulAdd>(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        self.0.rhs(t, y)
    }
    fn name(&self, i: usize) -> Option<&'static str> {
        self.0.component_name(i)
    }
}

/// `component i` or `component i (name)`, for messages.
pub(crate) fn component<S: Rhs<N>, const N: usize>(sys: &S, i: usize) -> String {
    match sys.name(i) {
        Some(name) => format!("component {i} ({name})"),
        None => format!("component {i}"),
    }
}

impl<F, const N: usize> OdeSystem<N> for F
where
    F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
{
    #[inline]
    fn rhs(&self, t: f64, y: &SVector<f64, N>) -> SVector<f64, N> {
        self(t, y)
    }
}

/// Integrates `sys` from `y0` over `t_span = (t0, t_end)` (backward when
/// `t_end < t0`) with the method and settings of `options`, locating the
/// roots of `events`.
///
/// A run that fails (too many steps, a step too small, a state that stays
/// non-finite) still returns `Ok`: its [`Solution::status`] says why, and its
/// trajectory holds what was computed before, never a non-finite state.
///
/// # Errors
/// Invalid options or a non-finite `y0`: [`Error`](crate::Error) naming the
/// argument, its value and the rule.
pub fn integrate<S: OdeSystem<N>, const N: usize>(
    sys: &S,
    t_span: (f64, f64),
    y0: SVector<f64, N>,
    options: &Options,
    events: &[Event<'_, N>],
) -> Result<Solution<N>> {
    integrate_rhs(&Plain(sys), (t_span, y0), options, borrow_all(events))
}

/// The user's `events`, borrowed, as a run owns its events.
pub(crate) fn borrow_all<'a, const N: usize>(events: &'a [Event<'_, N>]) -> Vec<Event<'a, N>> {
    events
        .iter()
        .map(|e| e.borrowed(e.terminal_count()))
        .collect()
}

/// [`integrate`] for any [`Rhs`]: what [`simulate`](crate::simulate()) calls
/// with a vessel.
/// `problem` is the span and the initial state.
pub(crate) fn integrate_rhs<S: Rhs<N>, const N: usize>(
    sys: &S,
    (t_span, y0): ((f64, f64), SVector<f64, N>),
    options: &Options,
    events: Vec<Event<'_, N>>,
) -> Result<Solution<N>> {
    let c: Checked<N> = options::check(options, t_span, y0.as_slice())?;
    // A note left by an earlier run on this thread is not this run's.
    let _ = sys.validity_note();
    let job = Run {
        sys,
        c: &c,
        y0,
        options,
        events,
    };
    Ok(crate::numeric::mul_add::fastest(job).into_solution(c.warnings))
}

/// Checks `options` for a run over `t_span` from `y0`, as a run would.
pub(crate) fn check_options<const N: usize>(
    options: &Options,
    t_span: (f64, f64),
    y0: &SVector<f64, N>,
) -> Result<()> {
    options::check::<N>(options, t_span, y0.as_slice()).map(|_| ())
}

/// One run: the system, the checked options, the initial state, the options
/// and the events (the run's own); what [`fastest`](crate::numeric::mul_add::fastest)
/// runs and the steppers take.
pub(crate) struct Run<'a, 'e, S, const N: usize> {
    pub sys: &'a S,
    pub c: &'a Checked<N>,
    pub y0: SVector<f64, N>,
    pub options: &'a Options,
    pub events: Vec<Event<'e, N>>,
}

impl<S: Rhs<N>, const N: usize> crate::numeric::mul_add::Job for Run<'_, '_, S, N> {
    type Output = Finished<N>;
    /// Runs the method of `options` with `a b + c` evaluated by `A`.
    #[inline(always)]
    fn run<A: MulAdd>(self) -> Finished<N> {
        // A note left by an earlier run on this thread (a stage outside a
        // model's validity, in a run that went on) is not this run's.
        let _ = self.sys.validity_note();
        match self.options.method {
            Method::Rk4 => rk4::run::<A, S, N>(self),
            Method::Rk45 => dopri::run::<A, S, N>(self),
        }
    }
}

/// How a run that needed more than `max_steps` steps ends, at `t`.
#[cold]
pub(crate) fn max_steps_reached(max_steps: usize, t: f64) -> (Status, String) {
    (
        Status::MaxSteps,
        format!("more than max_steps = {max_steps} steps needed; stopped at t = {t}"),
    )
}

/// The message of a run that reached the end of its span.
pub(crate) const REACHED_END: &str = "reached the end of the span";

/// What a stepper hands back.
pub(crate) struct Finished<const N: usize> {
    pub parts: Parts<N>,
    pub status: Status,
    pub message: String,
    pub counts: Counts,
    pub stiffness_detected_at: Option<f64>,
}

impl<const N: usize> Finished<N> {
    /// A run that stopped before its first step.
    pub fn early(c: &Checked<N>, y0: SVector<f64, N>, status: Status, message: String) -> Self {
        Self {
            parts: Parts {
                t: vec![c.t0],
                y: vec![y0],
                events: Vec::new(),
                dense: None,
            },
            status,
            message,
            counts: Counts::default(),
            stiffness_detected_at: None,
        }
    }

    /// The run as a [`Solution`], with the options' `warnings`.
    pub(crate) fn into_solution(self, warnings: Vec<String>) -> Solution<N> {
        Solution {
            t: self.parts.t,
            y: self.parts.y,
            status: self.status,
            message: self.message,
            counts: self.counts,
            events: self.parts.events,
            dense: self.parts.dense,
            stiffness_detected_at: self.stiffness_detected_at,
            warnings,
        }
    }
}

/// The index of the first non-finite component, if any.
#[inline]
pub(crate) fn first_non_finite<const N: usize>(v: &SVector<f64, N>) -> Option<usize> {
    if all_finite(v) {
        return None;
    }
    v.iter().position(|x| !x.is_finite())
}

/// Whether every component of a state is finite (a bool, for the hot loop;
/// [`crate::error::finite_entries`] is the input check that names the
/// culprit), without a branch per component:
/// `0 x` is 0 for a finite `x` and NaN for an infinite or NaN one.
#[inline(always)]
pub(crate) fn all_finite<const N: usize>(v: &SVector<f64, N>) -> bool {
    v.iter().fold(0.0, |acc, &x| acc + 0.0 * x) == 0.0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::mul_add::{Fused, Separate};
    use crate::vessel::reference::{v1, w1_initial_state, W1_SPAN};

    fn w1_with<A: MulAdd>(options: &Options) -> Solution<6> {
        let c = options::check(options, W1_SPAN, w1_initial_state().as_slice()).unwrap();
        let vessel = v1();
        let run = Run {
            sys: &vessel,
            c: &c,
            y0: w1_initial_state(),
            options,
            events: Vec::new(),
        };
        crate::numeric::mul_add::Job::run::<A>(run).into_solution(vec![])
    }

    /// The rule, stated apart from the code that applies it: fused on
    /// x86_64 with AVX and FMA, and on aarch64 (FMA is part of it).
    fn processor_has_fma() -> bool {
        #[cfg(target_arch = "x86_64")]
        return std::arch::is_x86_feature_detected!("avx")
            && std::arch::is_x86_feature_detected!("fma");
        #[cfg(target_arch = "aarch64")]
        return true;
        #[allow(unreachable_code)]
        false
    }

    #[test]
    fn simulate_runs_fused_exactly_where_the_processor_has_fma() {
        for options in [Options::rk4(0.05), Options::rk45(1e-8, 1e-8)] {
            let sol = crate::vessel::trajectory::simulate(
                &v1(),
                w1_initial_state(),
                W1_SPAN,
                &options,
                &[],
            )
            .unwrap();
            let fused = w1_with::<Fused>(&options);
            let separate = w1_with::<Separate>(&options);
            let expected = if processor_has_fma() {
                &fused
            } else {
                &separate
            };
            assert_eq!(sol.y, expected.y);
            // (The paths differ, so the comparison above tells them apart.)
            assert_ne!(fused.y, separate.y);
            // The two differ in rounding only: W1's final states (positions
            // near 140 m) agree within 1e-11 (seen: 2e-13 and 7e-13), far below
            // the methods' own error (about 1e-6 m for RK45).
            let (a, b) = (fused.last().unwrap(), separate.last().unwrap());
            assert!((a - b).abs().max() < 1e-11, "{a} vs {b}");
            assert_eq!(fused.t.len(), separate.t.len());
        }
    }
}
