//! Many independent trajectories in parallel (rayon).
//!
//! Each trajectory has its own vessel (parameters and forces) and initial
//! state; the span and the integrator options are shared or one per
//! trajectory. Every trajectory is computed exactly as a single
//! [`simulate`] would compute it, so the result does not depend on the
//! number of threads, bit for bit. One trajectory that fails (unstable, too
//! many steps, a panic inside a user force) gets its own status; the others
//! finish untouched.
//!
//! Batches that share their span and options (no dense output; RK4 final
//! states, or full trajectories on the RK4 grid or at shared output times;
//! Dormand-Prince final states or states at output times) run trajectories
//! whose vessels carry built-in forces only (damping and constant body
//! forces), or those and one MMG model ([`Mmg`](crate::forces::Mmg): a hull
//! at a fixed rudder angle and propeller speed), in SIMD lanes: blocks of 32
//! trajectories, cut into groups of one
//! vector register's width (chosen at run time: 8 with AVX-512, 4 with AVX
//! and FMA, 2 elsewhere), all groups of a block advanced step by step
//! together (by Dormand-Prince each lane with its own step size). It is the
//! scalar code applied to several numbers at once (on x86-64, 4 lanes as
//! AVX instructions and 2 as SSE2 ones, on aarch64 2 as NEON ones, each the
//! scalar IEEE operation in every lane), so each trajectory gets bit for
//! bit the states of its solo run. A trajectory whose state turns
//! non-finite in the lanes (an MMG model outside its validity among them),
//! every trajectory of a block that would pass the step limit, and every
//! block holding a vessel with another force model, or MMG models beside
//! vessels without one, run one by one (and report their failures as solo
//! runs do).
//!
//! Ships whose rudder and propeller are states ([`Ship`](crate::marine::ship::Ship))
//! batch through [`simulate_ship_batch`], each run as [`simulate_ship`](crate::marine::ship::simulate_ship)
//! runs it alone: with an MMG model and built-in forces, by RK4 or by
//! Dormand-Prince, in SIMD lanes too (4 with AVX and FMA, 2 on aarch64),
//! each lane sailing its own ship's voyage of stretches and events, bit
//! for bit as its solo run.

mod ships;
mod simd;
mod sweeps;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

use rayon::prelude::*;

use crate::body::state::State;
use crate::error::{Error, Result};
use crate::ode::{check, Checked, Counts, Method, Options, Status, REACHED_END};
use crate::vessel::trajectory::simulate;
use crate::vessel::Coefficients;
use crate::vessel::Vessel;
pub use ships::{simulate_ship_batch, ShipBatch};
use simd::vessels::BLOCK;
pub use sweeps::{turning_circle_sweep, TurningCase};

/// The most threads a batch may ask for: far more than any machine's cores,
/// and few enough that starting them costs no noticeable time.
pub const MAX_THREADS: usize = 256;

/// The most states a batch keeps with [`Keep::Full`] (trajectories times
/// output times): 50 million, about 2.4 GB.
pub const MAX_BATCH_STATES: usize = 50_000_000;

/// One value shared by every trajectory, or one per trajectory.
#[derive(Debug)]
pub enum PerTrajectory<'a, T> {
    /// The same for all.
    Shared(&'a T),
    /// One per trajectory (its length must equal the number of trajectories).
    Each(&'a [T]),
    /// One per trajectory, by reference: for values that live elsewhere
    /// (the Python objects' vessels), so that a batch copies none of them.
    EachRef(&'a [&'a T]),
}

impl<T> Clone for PerTrajectory<'_, T> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T> Copy for PerTrajectory<'_, T> {}

impl<'a, T> PerTrajectory<'a, T> {
    fn get(&self, i: usize) -> &'a T {
        match *self {
            Self::Shared(v) => v,
            Self::Each(v) => &v[i],
            Self::EachRef(v) => v[i],
        }
    }

    fn check_len(&self, field: &str, n: usize) -> Result<()> {
        match self {
            Self::Each(v) if v.len() != n => Err(wrong_length(field, n, v.len())),
            Self::EachRef(v) if v.len() != n => Err(wrong_length(field, n, v.len())),
            _ => Ok(()),
        }
    }
}

/// The error for `got` values of `field` where `n` are needed.
fn wrong_length(field: &str, n: usize, got: usize) -> Error {
    Error::WrongLength {
        field: field.into(),
        expected: format!("{n} (one per initial state)"),
        got,
    }
}

/// What a batch keeps of each trajectory.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Keep {
    /// Only the final state (`n_traj x 6`).
    #[default]
    Final,
    /// The whole trajectory on a shared time grid (`n_traj x n_times x 6`);
    /// needs the same output times for every trajectory: a shared `t_eval`,
    /// or RK4 with a shared span and `dt`.
    Full,
}

impl Keep {
    /// What is kept of what a run recorded (its states, or their times):
    /// all of it, or the last entry (none if it recorded none).
    pub(crate) fn of<T>(self, mut recorded: Vec<T>) -> Vec<T> {
        if self == Keep::Final {
            let first_kept = recorded.len().saturating_sub(1);
            recorded.drain(..first_kept);
        }
        recorded
    }
}

/// What a batch runs: a [`Vessel`] (state [`State`]) or a
/// [`Ship`](crate::marine::ship::Ship) (state
/// [`ShipState`](crate::marine::command::ShipState)). A new kind of craft that
/// batches implements it and an `impl Batch<'_, ItsType>` with its runner.
pub trait Craft: Sync {
    /// The state a run of it starts from.
    type State: Copy + Send + Sync + std::fmt::Debug;
    /// What errors call a batch's craft (the name users give them).
    const PLURAL: &'static str;
}

impl Craft for Vessel {
    type State = State;
    const PLURAL: &'static str = "vessels";
}

impl Craft for crate::marine::ship::Ship {
    type State = crate::marine::command::ShipState;
    const PLURAL: &'static str = "ships";
}

/// A batch of runs of the craft `C` (vessels by default; [`ShipBatch`] for
/// ships): what each run sails, its initial state, its span and options,
/// and what to keep.
#[derive(Debug)]
pub struct Batch<'a, C: Craft = Vessel> {
    /// The craft run: one shared by all runs, or one per run.
    pub craft: PerTrajectory<'a, C>,
    /// The initial states, one per trajectory; their number is the batch's size.
    pub states0: &'a [C::State],
    /// The time spans (s).
    pub t_span: PerTrajectory<'a, (f64, f64)>,
    /// The integrator options.
    pub options: PerTrajectory<'a, Options>,
    /// What to keep: each run's final state, or its whole trajectory.
    pub keep: Keep,
}

impl<C: Craft> Clone for Batch<'_, C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C: Craft> Copy for Batch<'_, C> {}

impl<'a, C: Craft> Batch<'a, C> {
    /// One craft per initial state, with a shared span and shared options:
    /// the common sweep.
    #[must_use]
    pub fn each(
        craft: &'a [C],
        states0: &'a [C::State],
        t_span: &'a (f64, f64),
        options: &'a Options,
        keep: Keep,
    ) -> Self {
        Self {
            craft: PerTrajectory::Each(craft),
            states0,
            t_span: PerTrajectory::Shared(t_span),
            options: PerTrajectory::Shared(options),
            keep,
        }
    }

    /// Checks the lengths of what is given per run against the number of
    /// initial states.
    fn check_lengths(&self) -> Result<()> {
        let n = self.states0.len();
        self.craft.check_len(C::PLURAL, n)?;
        self.t_span.check_len("t_span", n)?;
        self.options.check_len("options", n)
    }
}

/// The outcome of a batch.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchResult {
    /// The shared output times, with [`Keep::Full`] (empty otherwise).
    pub t: Vec<f64>,
    /// With [`Keep::Full`]: `n_traj * n_times` states, trajectory-major; the
    /// rows past the end of a failed trajectory are NaN (its status says why).
    /// With [`Keep::Final`]: `n_traj` states, the last one each reached.
    pub states: Vec<State>,
    /// The time each trajectory reached (s).
    pub t_final: Vec<f64>,
    /// How each trajectory ended.
    pub status: Vec<Status>,
    /// Each trajectory's message.
    pub message: Vec<String>,
    /// Each trajectory's work counters.
    pub counts: Vec<Counts>,
}

/// Controls of a running batch: its thread count, a counter of finished
/// trajectories (for progress displays) and a cancellation flag.
#[derive(Debug, Default)]
pub struct Control {
    /// Threads to use, in `[1, MAX_THREADS]`; `None` for all cores (rayon's default).
    pub threads: Option<usize>,
    /// Incremented each time a trajectory finishes.
    pub finished: AtomicUsize,
    /// Set to stop the batch: trajectories not yet started are marked
    /// [`Status::Cancelled`].
    pub cancel: AtomicBool,
}

impl Batch<'_> {
    /// Checks every input before any work: lengths, finite initial states,
    /// options against their spans, and a shared grid for [`Keep::Full`].
    ///
    /// # Errors
    /// The first problem found, naming the input and the trajectory.
    pub fn validate(&self) -> Result<Option<Vec<f64>>> {
        let n = self.states0.len();
        self.check_lengths()?;
        // The field's name is formed only for a state that fails.
        if let Some(i) = self
            .states0
            .iter()
            .position(|s| !s.iter().all(|v| v.is_finite()))
        {
            crate::error::finite_entries(&format!("states0[{i}]"), self.states0[i].as_slice())?;
        }
        let each = !matches!(self.options, PerTrajectory::Shared(_))
            || !matches!(self.t_span, PerTrajectory::Shared(_));
        for i in 0..if each { n } else { n.min(1) } {
            self.options
                .get(i)
                .validate::<6>(*self.t_span.get(i))
                .map_err(|e| Error::InvalidArgument {
                    field: format!("trajectory {i}"),
                    reason: e.to_string(),
                })?;
        }
        if self.keep == Keep::Final || n == 0 {
            return Ok(None);
        }
        let too_many = |n_times: usize| Error::InvalidArgument {
            field: "keep".into(),
            reason: format!(
                "\"full\" would keep {n} trajectories x {n_times} output times, more than \
                 {MAX_BATCH_STATES} states (hydrobody::batch::MAX_BATCH_STATES); keep final \
                 states, or split the batch"
            ),
        };
        let grid_error = || Error::InvalidArgument {
            field: "keep".into(),
            reason: "full trajectories need the same output times for all: a shared t_eval, \
                     or RK4 with a shared span and dt"
                .into(),
        };
        let (PerTrajectory::Shared(opts), PerTrajectory::Shared(span)) =
            (self.options, self.t_span)
        else {
            return Err(grid_error());
        };
        if let Some(te) = &opts.t_eval {
            if n.saturating_mul(te.len()) > MAX_BATCH_STATES {
                return Err(too_many(te.len()));
            }
            return Ok(Some(te.clone()));
        }
        if opts.method != crate::ode::Method::Rk4 {
            return Err(grid_error());
        }
        // The RK4 grid: a run of a trivial system gives exactly its times.
        let zero = |_t: f64, _y: &nalgebra::SVector<f64, 1>| nalgebra::SVector::<f64, 1>::zeros();
        let steps = ((span.1 - span.0).abs() / opts.dt.unwrap_or(f64::NAN)).ceil();
        if !(steps + 1.0 <= (MAX_BATCH_STATES / n) as f64) {
            return Err(too_many(steps as usize + 1));
        }
        let grid = crate::ode::integrate(&zero, *span, nalgebra::SVector::zeros(), opts, &[])?;
        Ok(Some(grid.t))
    }
}

/// Checks a thread count: `None` (all cores) or in `[1, MAX_THREADS]`.
pub(crate) fn check_threads(threads: Option<usize>) -> Result<()> {
    match threads {
        Some(k) if k == 0 || k > MAX_THREADS => Err(Error::InvalidParameter {
            field: "threads".into(),
            value: k as f64,
            rule: "must be in [1, 256] (hydrobody::batch::MAX_THREADS)",
        }),
        _ => Ok(()),
    }
}

/// Runs `work` on `threads` threads (`None`: rayon's global pool, all
/// cores; the global pool too when it has the size asked for, so no
/// threads are spawned).
///
/// # Errors
/// `threads` outside `[1, MAX_THREADS]`, or a pool that does not start.
pub(crate) fn in_pool<R: Send>(
    threads: Option<usize>,
    work: impl FnOnce() -> R + Send,
) -> Result<R> {
    check_threads(threads)?;
    match threads {
        Some(k) if k != rayon::current_num_threads() => Ok(rayon::ThreadPoolBuilder::new()
            .num_threads(k)
            .build()
            .map_err(|e| Error::InvalidArgument {
                field: "threads".into(),
                reason: e.to_string(),
            })?
            .install(work)),
        _ => Ok(work()),
    }
}

/// What a caught panic says.
pub(crate) fn panic_message(panic: &(dyn std::any::Any + Send)) -> String {
    panic
        .downcast_ref::<&str>()
        .map(ToString::to_string)
        .or_else(|| panic.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "a panic".into())
}

/// What one trajectory gives.
struct Part {
    /// Its kept states (the last one, or all on the shared grid).
    states: Vec<State>,
    /// The time reached (s).
    t_final: f64,
    status: Status,
    message: String,
    counts: Counts,
}

impl Part {
    /// A trajectory that did not run past `y0` at `t`.
    fn stopped(y0: State, t: f64, status: Status, message: String) -> Self {
        Self {
            states: vec![y0],
            t_final: t,
            status,
            message,
            counts: Counts::default(),
        }
    }
}

/// The checked shared options when the batch's trajectories may run in
/// lanes: one span and one set of options for all, no dense output; by
/// RK4 with output times only when the batch keeps them all, by
/// Dormand-Prince for final states without output times (each member
/// takes steps of its own).
fn lane_plan(batch: &Batch<'_>) -> Option<Checked<6>> {
    let (PerTrajectory::Shared(opts), PerTrajectory::Shared(span)) = (batch.options, batch.t_span)
    else {
        return None;
    };
    let y0 = batch.states0.first()?;
    let outputs = match opts.method {
        Method::Rk4 => batch.keep == Keep::Full || opts.t_eval.is_none(),
        Method::Rk45 => true,
    };
    (!opts.dense_output && outputs)
        .then(|| check::<6>(opts, *span, y0.as_slice()).ok())
        .flatten()
}

/// The trajectories `ids` (at most [`BLOCK`](simd::vessels::BLOCK)) run together in
/// lanes: `None` when one of them has a force model other than the
/// built-ins and one MMG model, when some have an MMG model and others
/// not, or when the block would take too many steps; otherwise one part per
/// trajectory, `None` for those that turned non-finite (their solo run
/// reports it).
fn run_in_lanes(
    batch: &Batch<'_>,
    ids: std::ops::Range<usize>,
    c: &Checked<6>,
    grid: Option<&[f64]>,
) -> Option<Vec<Option<Part>>> {
    let coefs: Vec<&Coefficients<f64>> = ids
        .clone()
        .map(|i| batch.craft.get(i).coefficients())
        .collect::<Option<_>>()?;
    // Lanes carry an MMG model in all of them or in none.
    if coefs.iter().any(|c| c.has_mmg() != coefs[0].has_mmg()) {
        return None;
    }
    let options = batch.options.get(0);
    let block = simd::vessels::Block {
        coefs: &coefs,
        y0: &batch.states0[ids],
        c,
        options,
        keep: grid,
    };
    if options.method == Method::Rk45 {
        // As a solo run's result: every state recorded, or the last; the
        // time reached is the last recorded.
        let part = |run: simd::vessels::Ended| Part {
            t_final: run.t.last().copied().unwrap_or(c.t0),
            states: batch.keep.of(run.states),
            status: Status::Success,
            message: REACHED_END.to_string(),
            counts: run.counts,
        };
        return Some(
            simd::vessels::dopri_block(&block)
                .into_iter()
                .map(|r| r.map(part))
                .collect(),
        );
    }
    let out = simd::vessels::rk4_block(&block)?;
    // The time a trajectory reached is its last kept time, as for a solo run.
    let t_final = grid.map_or(out.t, |g| g.last().copied().unwrap_or(c.t0));
    Some(
        out.states
            .into_iter()
            .map(|states| {
                Some(Part {
                    states: states?,
                    t_final,
                    status: Status::Success,
                    message: REACHED_END.to_string(),
                    counts: out.counts,
                })
            })
            .collect(),
    )
}

/// Runs a batch.
///
/// # Errors
/// Invalid input (see [`Batch::validate`]); nothing runs then.
pub fn simulate_batch(batch: &Batch<'_>, control: &Control) -> Result<BatchResult> {
    check_threads(control.threads)?;
    let grid = batch.validate()?;
    let n = batch.states0.len();
    let run_one = |i: usize| -> Part {
        let y0 = batch.states0[i];
        if control.cancel.load(Ordering::Relaxed) {
            return Part::stopped(y0, f64::NAN, Status::Cancelled, "cancelled".into());
        }
        let span = *batch.t_span.get(i);
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            let opts = batch.options.get(i);
            if batch.keep == Keep::Final && opts.t_eval.is_none() && opts.keep_steps {
                // Only the final state is kept: not recording the steps
                // saves the memory and gives the same result (so no test
                // sees the difference; a struct expression's field here
                // was a mutant cargo-mutants 27.1 cannot be told to skip).
                let mut last_only = opts.clone();
                last_only.keep_steps = false;
                simulate(batch.craft.get(i), y0, span, &last_only, &[])
            } else {
                simulate(batch.craft.get(i), y0, span, opts, &[])
            }
        }));
        control.finished.fetch_add(1, Ordering::Relaxed);
        match outcome {
            Ok(Ok(sol)) => {
                let t_final = sol.t.last().copied().unwrap_or(span.0);
                Part {
                    states: batch.keep.of(sol.y),
                    t_final,
                    status: sol.status,
                    message: sol.message,
                    counts: sol.counts,
                }
            }
            Ok(Err(e)) => Part::stopped(y0, span.0, Status::Unstable, e.to_string()),
            Err(panic) => Part::stopped(
                y0,
                span.0,
                Status::Panicked,
                format!("a force panicked: {}", panic_message(panic.as_ref())),
            ),
        }
    };
    let lane_plan = lane_plan(batch);
    // Blocks of trajectories: in lanes when the batch allows it and every
    // vessel of the block has built-in forces only (and, in all or none,
    // one MMG model), one by one else (and
    // for any trajectory the lanes leave).
    let run_block = |b: usize| -> Vec<Part> {
        let ids = b * BLOCK..((b + 1) * BLOCK).min(n);
        if let Some(c) = &lane_plan {
            if !control.cancel.load(Ordering::Relaxed) {
                if let Some(parts) = run_in_lanes(batch, ids.clone(), c, grid.as_deref()) {
                    return ids
                        .zip(parts)
                        .map(|(i, part)| {
                            part.inspect(|_| {
                                control.finished.fetch_add(1, Ordering::Relaxed);
                            })
                            .unwrap_or_else(|| run_one(i))
                        })
                        .collect();
                }
            }
        }
        ids.map(run_one).collect()
    };
    let blocks = n.div_ceil(BLOCK);
    let run_all = || -> Vec<Part> {
        (0..blocks)
            .into_par_iter()
            .flat_map_iter(run_block)
            .collect()
    };
    let parts: Vec<Part> = in_pool(control.threads, run_all)?;
    let n_times = grid.as_ref().map_or(1, Vec::len);
    let mut out = BatchResult {
        t: grid.unwrap_or_default(),
        states: Vec::with_capacity(n * n_times),
        t_final: Vec::with_capacity(n),
        status: Vec::with_capacity(n),
        message: Vec::with_capacity(n),
        counts: Vec::with_capacity(n),
    };
    for mut part in parts {
        if batch.keep == Keep::Full {
            part.states.resize(n_times, State::repeat(f64::NAN));
        }
        out.states.extend(part.states);
        out.t_final.push(part.t_final);
        out.status.push(part.status);
        out.message.push(part.message);
        out.counts.push(part.counts);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` trajectories of one V1 vessel from rest.
    fn of<'a>(
        vessel: &'a Vessel,
        states0: &'a [State],
        t_span: PerTrajectory<'a, (f64, f64)>,
        options: &'a Options,
        keep: Keep,
    ) -> Batch<'a> {
        Batch {
            craft: PerTrajectory::Shared(vessel),
            states0,
            t_span,
            options: PerTrajectory::Shared(options),
            keep,
        }
    }

    fn field(e: Error) -> String {
        e.field().unwrap().to_owned()
    }

    #[test]
    fn validation_gives_the_shared_grid_of_a_full_batch() {
        let v1 = crate::vessel::reference::v1_with_thrust(1e5, 0.0).unwrap();
        let states = vec![State::zeros(); 3];
        let span = (0.0, 0.9);
        let shared = PerTrajectory::Shared(&span);
        let rk4 = Options::rk4(0.25);
        // Final states: no grid, even with a span per trajectory.
        let spans = [span; 3];
        let each = PerTrajectory::Each(&spans[..]);
        for t_span in [shared, each] {
            assert_eq!(
                of(&v1, &states, t_span, &rk4, Keep::Final).validate(),
                Ok(None)
            );
        }
        // Full: the RK4 grid, its last step short, or the shared output times.
        let grid = of(&v1, &states, shared, &rk4, Keep::Full).validate();
        assert_eq!(grid, Ok(Some(vec![0.0, 0.25, 0.5, 0.75, 0.9])));
        let outputs = Options::rk45(1e-8, 1e-8).with_t_eval(vec![0.0, 0.3, 0.9]);
        let grid = of(&v1, &states, shared, &outputs, Keep::Full).validate();
        assert_eq!(grid, Ok(Some(vec![0.0, 0.3, 0.9])));
        // An empty batch keeps nothing.
        assert_eq!(of(&v1, &[], shared, &rk4, Keep::Full).validate(), Ok(None));
        // No shared grid: Dormand-Prince without output times, or a span
        // per trajectory.
        let rk45 = Options::rk45(1e-8, 1e-8);
        let e = of(&v1, &states, shared, &rk45, Keep::Full).validate();
        assert_eq!(field(e.unwrap_err()), "keep");
        let e = of(&v1, &states, each, &rk4, Keep::Full).validate();
        assert_eq!(field(e.unwrap_err()), "keep");
    }

    #[test]
    fn validation_bounds_what_a_full_batch_keeps() {
        // 2,000 x 40,001 RK4 states (20,000 s at dt = 0.5) are past the
        // bound of 50 million, 2,000 x 10,001 states within it.
        let v1 = crate::vessel::reference::v1_with_thrust(1e5, 0.0).unwrap();
        let states = vec![State::zeros(); 2_000];
        let rk4 = Options::rk4(0.5);
        let long = (0.0, 2.0e4);
        let e = of(&v1, &states, PerTrajectory::Shared(&long), &rk4, Keep::Full).validate();
        let e = e.unwrap_err().to_string();
        assert!(e.contains("2000 trajectories x 40001 output times"), "{e}");
        let short = (0.0, 5.0e3);
        let grid = of(
            &v1,
            &states,
            PerTrajectory::Shared(&short),
            &rk4,
            Keep::Full,
        )
        .validate();
        assert_eq!(grid.unwrap().unwrap().len(), 10_001);
        // The bound counts the span's length, not where it starts: 10,001
        // states from 10,000 s to 15,000 s (from 15,000 s down to 10,000 s
        // as well) are within it, as from 0 s.
        for late in [(1.0e4, 1.5e4), (1.5e4, 1.0e4)] {
            let span = PerTrajectory::Shared(&late);
            let grid = of(&v1, &states, span, &rk4, Keep::Full).validate();
            let grid = grid.unwrap().unwrap();
            assert_eq!(
                (grid.len(), grid[0], grid[10_000]),
                (10_001, late.0, late.1)
            );
        }
        // Output times: 2,000 x 30,000 refused, 2,000 x 20,000 kept.
        let times =
            |k: usize| Options::rk4(0.5).with_t_eval((0..k).map(|i| i as f64 * 0.1).collect());
        let span = PerTrajectory::Shared(&long);
        let e = of(&v1, &states, span, &times(30_000), Keep::Full).validate();
        assert_eq!(field(e.unwrap_err()), "keep");
        let grid = of(&v1, &states, span, &times(20_000), Keep::Full).validate();
        assert_eq!(grid.unwrap().unwrap().len(), 20_000);
    }

    #[test]
    fn validation_names_the_input_that_fails() {
        let v1 = crate::vessel::reference::v1_with_thrust(1e5, 0.0).unwrap();
        let mut states = vec![State::zeros(); 3];
        let span = (0.0, 1.0);
        let rk4 = Options::rk4(0.25);
        let shared = PerTrajectory::Shared(&span);
        let spans = [span; 2];
        let e = of(
            &v1,
            &states,
            PerTrajectory::Each(&spans[..]),
            &rk4,
            Keep::Final,
        )
        .validate();
        assert_eq!(field(e.unwrap_err()), "t_span");
        let vessels = [v1.clone(), v1.clone()];
        let batch = Batch {
            craft: PerTrajectory::Each(&vessels[..]),
            ..of(&v1, &states, shared, &rk4, Keep::Final)
        };
        assert_eq!(field(batch.validate().unwrap_err()), "vessels");
        let bad_dt = Options::rk4(-0.25);
        let e = of(&v1, &states, shared, &bad_dt, Keep::Final).validate();
        assert_eq!(field(e.unwrap_err()), "trajectory 0");
        states[1][4] = f64::NAN;
        let e = of(&v1, &states, shared, &rk4, Keep::Final).validate();
        assert_eq!(field(e.unwrap_err()), "states0[1][4]");
    }
}
