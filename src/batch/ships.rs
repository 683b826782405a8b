//! Batches of ships with actuators ([`Ship`]): Monte Carlo over commands,
//! gear settings or perturbed coefficients, run in parallel.

use std::borrow::Cow;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::atomic::Ordering;

use rayon::prelude::*;

use super::simd::ships::{ship_block, Member};
use super::simd::vessels::BLOCK;
use super::{in_pool, panic_message, Control, Keep, MAX_BATCH_STATES};
use crate::error::{Error, Result};
use crate::marine::ship::{simulate_ship, Ship, ShipTrajectory};
use crate::ode::Options;

/// A batch of ships to run: what to keep of each run is its final state,
/// or its whole trajectory at the times of its options' `t_eval` (required
/// then, at most [`MAX_BATCH_STATES`] states in all).
pub type ShipBatch<'a> = super::Batch<'a, Ship>;

impl ShipBatch<'_> {
    /// Checks the batch's shape before any work: lengths, the state count,
    /// and `t_eval` for [`Keep::Full`]. Each run's own input is checked by
    /// [`simulate_ship`] and its error stays with it.
    ///
    /// # Errors
    /// The first problem found.
    pub fn validate(&self) -> Result<()> {
        let n = self.states0.len();
        self.check_lengths()?;
        let mut states = 0usize;
        for i in 0..n {
            states = states.saturating_add(match self.keep {
                Keep::Final => 1,
                Keep::Full => match &self.options.get(i).t_eval {
                    Some(t) => t.len(),
                    None => {
                        return Err(Error::InvalidArgument {
                            field: "keep".into(),
                            reason: format!(
                                "\"full\" needs t_eval in the options of every run (run {i} \
                                 has none): a ship's steps differ from run to run"
                            ),
                        })
                    }
                },
            });
        }
        if states > MAX_BATCH_STATES {
            return Err(Error::InvalidArgument {
                field: "keep".into(),
                reason: format!(
                    "the batch would keep {states} states, more than {MAX_BATCH_STATES} \
                     (hydrobody::batch::MAX_BATCH_STATES): keep final states, or split it"
                ),
            });
        }
        Ok(())
    }
}

/// Runs every ship of `batch` in parallel on `control.threads` threads,
/// each exactly as [`simulate_ship`] runs it alone (the results do not
/// depend on the thread count, nor on the lanes below). A run whose input
/// is bad gets its error, one that panics (a user's command, say) an error
/// saying so; the others are untouched. With [`Keep::Final`] each
/// trajectory holds its last state only (and its events).
///
/// Ships with an MMG model and built-in forces only (no current) sail in
/// blocks of 32 to 128 ships (`ships_per_block`), one ship per SIMD lane,
/// each lane on its own voyage (see `ship_lanes`): the RK4 runs of a block
/// in lanes of their own, the Dormand-Prince runs in theirs, each lane with
/// its own step size. That is on processors with AVX and FMA (4 lanes;
/// AVX-512 ones too) and on aarch64 (2 lanes); each lane ends bit for bit
/// where the ship's solo run ends. Any other ship, any the lanes leave,
/// and every ship on other processors, runs on its own.
///
/// # Errors
/// The batch's shape (see [`ShipBatch::validate`]) or `threads` outside
/// `[1, MAX_THREADS]`; nothing runs then.
pub fn simulate_ship_batch(
    batch: &ShipBatch<'_>,
    control: &Control,
) -> Result<Vec<Result<ShipTrajectory>>> {
    super::check_threads(control.threads)?;
    batch.validate()?;
    // A run's options: with only the final state kept, its steps are not
    // recorded (the same result, less memory).
    let options_of = |i: usize| -> Cow<'_, Options> {
        let opts = batch.options.get(i);
        if batch.keep == Keep::Final && opts.t_eval.is_none() && opts.keep_steps {
            let mut last_only = opts.clone();
            last_only.keep_steps = false;
            Cow::Owned(last_only)
        } else {
            Cow::Borrowed(opts)
        }
    };
    let kept = |mut run: ShipTrajectory| {
        run.t = batch.keep.of(run.t);
        run.y = batch.keep.of(run.y);
        run
    };
    let run_one = |i: usize| -> Result<ShipTrajectory> {
        let span = *batch.t_span.get(i);
        if control.cancel.load(Ordering::Relaxed) {
            return Err(Error::InvalidArgument {
                field: format!("run {i}"),
                reason: "cancelled".into(),
            });
        }
        let opts = options_of(i);
        let outcome = catch_unwind(AssertUnwindSafe(|| {
            simulate_ship(batch.craft.get(i), batch.states0[i], span, &opts, &[])
        }));
        control.finished.fetch_add(1, Ordering::Relaxed);
        let run = outcome.map_err(|panic| Error::InvalidArgument {
            field: format!("run {i}"),
            reason: format!("panicked: {}", panic_message(panic.as_ref())),
        })??;
        Ok(kept(run))
    };
    // A block of runs: those that may sail in lanes together, the others
    // (and any the lanes leave, or all of them if a command panicked in
    // the lanes) one by one.
    let n = batch.states0.len();
    let run_block = |b: usize, per: usize| -> Vec<Result<ShipTrajectory>> {
        let ids = b * per..((b + 1) * per).min(n);
        let opts: Vec<Cow<'_, Options>> = ids.clone().map(options_of).collect();
        let lane_ids: Vec<usize> = ids
            .clone()
            .filter(|&i| batch.craft.get(i).lane_terms().is_some())
            .collect();
        let mut sailed: Vec<Option<ShipTrajectory>> = Vec::new();
        if !lane_ids.is_empty() && !control.cancel.load(Ordering::Relaxed) {
            let members: Vec<Member<'_>> = lane_ids
                .iter()
                .map(|&i| Member {
                    ship: batch.craft.get(i),
                    state0: batch.states0[i],
                    span: *batch.t_span.get(i),
                    options: &opts[i - ids.start],
                })
                .collect();
            sailed = catch_unwind(AssertUnwindSafe(|| ship_block(&members))).unwrap_or_default();
        }
        let mut sailed = lane_ids.iter().copied().zip(sailed).peekable();
        ids.map(|i| match sailed.next_if(|(j, _)| *j == i) {
            Some((_, Some(run))) => {
                control.finished.fetch_add(1, Ordering::Relaxed);
                Ok(kept(run))
            }
            _ => run_one(i),
        })
        .collect()
    };
    in_pool(control.threads, || {
        let per = ships_per_block(n, rayon::current_num_threads());
        (0..n.div_ceil(per))
            .into_par_iter()
            .flat_map_iter(|b| run_block(b, per))
            .collect()
    })
}

/// How many of a batch's `n` ships a block holds on `threads` threads:
/// `ceil(n / (2 threads))` (two blocks a thread, for the threads to share
/// the work out), within `[BLOCK, 4 BLOCK]`. A block's lanes take its
/// next ship as each of theirs ends, and run partly empty only once the
/// block has none left: ships of different step and stretch counts (the
/// Dormand-Prince runs) leave fewer lanes idle in longer blocks.
fn ships_per_block(n: usize, threads: usize) -> usize {
    n.div_ceil(2 * threads.max(1)).clamp(BLOCK, 4 * BLOCK)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::batch::PerTrajectory;
    use crate::marine::command::ShipState;

    /// Two blocks a thread, each of 32 ships at least and 128 at most.
    #[test]
    fn a_block_holds_32_to_128_ships_two_blocks_a_thread() {
        assert_eq!(ships_per_block(256, 1), 128);
        assert_eq!(ships_per_block(256, 2), 64);
        assert_eq!(ships_per_block(200, 2), 50);
        assert_eq!(ships_per_block(10, 4), 32);
        assert_eq!(ships_per_block(0, 1), 32);
        assert_eq!(ships_per_block(100_000, 2), 128);
    }
    use crate::body::state::State;
    use crate::marine::actuator::Actuator;
    use crate::ode::MAX_OUTPUT_POINTS;

    /// `MAX_BATCH_STATES` states in all are kept (5 ships of
    /// `MAX_OUTPUT_POINTS` output times), one more run's worth is refused;
    /// keeping final states only counts one a run.
    #[test]
    fn a_full_batch_keeps_at_most_max_batch_states() {
        let gear = Actuator::steering_gear(0.6, 0.04, 0.5).unwrap();
        let shaft = Actuator::shaft(40.0, 1.0, 0.0).unwrap();
        let ship = Ship::new(&crate::marine::presets::kvlcc2(1.0).unwrap(), gear, shaft).unwrap();
        let span = (0.0, 1.0);
        let t_eval: Vec<f64> = (0..MAX_OUTPUT_POINTS)
            .map(|k| k as f64 / (MAX_OUTPUT_POINTS - 1) as f64)
            .collect();
        let options = Options::rk4(0.5).with_t_eval(t_eval);
        assert_eq!(5 * MAX_OUTPUT_POINTS, MAX_BATCH_STATES);
        let states: Vec<ShipState> = vec![ship.state(&State::zeros()); 6];
        let batch = |n: usize, keep| ShipBatch {
            craft: PerTrajectory::Shared(&ship),
            states0: &states[..n],
            t_span: PerTrajectory::Shared(&span),
            options: PerTrajectory::Shared(&options),
            keep,
        };
        assert!(batch(5, Keep::Full).validate().is_ok());
        let e = batch(6, Keep::Full)
            .validate()
            .expect_err("60 million states");
        assert!(e.to_string().contains("60000000 states"), "{e}");
        assert!(batch(6, Keep::Final).validate().is_ok());
    }
}
