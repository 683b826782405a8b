//! Several trajectories advanced together, one per SIMD lane.
//!
//! A batch whose trajectories share their span and RK4 options (no dense
//! output) and carry built-in forces only (damping, constant body forces: no
//! user functions, springs or rudders) runs them in blocks of [`BLOCK`]:
//! the block is cut into groups of `L` trajectories, one per lane of a
//! vector register, and every RK4 step advances all the groups of the block
//! before the next step starts. Every operation of the right-hand side and
//! of the RK4 stages is applied to `L` numbers at once (the compiler turns
//! it into one vector instruction), and consecutive groups are independent,
//! so the processor overlaps one group's dependency chain with the next
//! one's, as it does for a hand-written structure-of-arrays loop.
//!
//! The lane width `L` is chosen at run time ([`widest`]): 8 with AVX-512,
//! 4 with AVX and FMA, 2 on aarch64 (NEON) and on baseline x86-64 (SSE2).
//! No build needs `target-cpu=native`.
//!
//! The code is the scalar code, written once over [`Real`] numbers, on the
//! same time grid, with `a b + c` evaluated as the scalar integrator
//! evaluates it on this processor: each lane ends exactly, bit for bit,
//! where its trajectory run alone ends, and keeps exactly its states at the
//! output times. A lane whose state turns non-finite, or a block that would
//! take more steps than allowed, is run again one trajectory at a time, which
//! reports the failure as a single run does.

use crate::integrate::{rk4_stages, Checked, Counts, Schedule, StageRhs};
use crate::lanes::{Lanes, Real};
use crate::mul_add::{Fused, MulAdd, Separate};
use crate::state::State;
use crate::vessel::Coefficients;

/// Trajectories per block: enough groups of lanes (4 to 16) for the
/// processor to overlap their chains, few enough that a block's states stay
/// in the first-level cache.
pub(crate) const BLOCK: usize = 32;

/// One block's run: the members' coefficients and initial states, the
/// shared checked options, and the output times to keep (`None`: the
/// final state only).
pub(crate) struct Block<'a> {
    /// One per member, at most [`BLOCK`].
    pub coefs: &'a [&'a Coefficients<f64>],
    /// One per member.
    pub y0: &'a [State],
    pub c: &'a Checked<6>,
    /// The output times RK4 steps onto (`t_eval`), if any.
    pub t_eval: Option<&'a [f64]>,
    /// The times whose states are kept, a subset of the step ends and the
    /// start (the shared grid of a full batch); `None` keeps the last state.
    pub keep: Option<&'a [f64]>,
}

/// What a block gives: for each member, its kept states (`None` for a
/// member whose state turned non-finite), the time reached and the counters
/// (the same for all members).
pub(crate) struct BlockOutcome {
    pub states: Vec<Option<Vec<State>>>,
    pub t: f64,
    pub counts: Counts,
}

/// Runs the block in the widest lanes this processor has; `None` when the
/// block would take more steps than allowed.
pub(crate) fn rk4_block(block: &Block<'_>) -> Option<BlockOutcome> {
    widest(block)
}

/// Runs `block` with the widest lanes and the arithmetic of this processor:
/// `L = 8` [`Fused`] in a copy compiled for AVX-512 where the processor has
/// it, `L = 4` [`Fused`] in the AVX and FMA copy, `L = 2` [`Fused`] on
/// aarch64, `L = 2` [`Separate`] elsewhere. The arithmetic is the one
/// [`fastest`](crate::mul_add::fastest) gives the scalar integrator, so the
/// lanes reproduce its runs.
fn widest(block: &Block<'_>) -> Option<BlockOutcome> {
    #[cfg(target_arch = "x86_64")]
    {
        if avx512_available() {
            // SAFETY: the processor has AVX-512F, AVX and FMA.
            return unsafe { lanes_avx512(block) };
        }
        if crate::mul_add::fused_available() {
            // SAFETY: the processor has AVX and FMA.
            return unsafe { lanes_avx(block) };
        }
    }
    #[cfg(target_arch = "aarch64")]
    return run_block::<Fused, 2>(block);
    #[allow(unreachable_code)]
    run_block::<Separate, 2>(block)
}

/// Whether the 8-lane AVX-512 copy runs here (with FMA, as the scalar
/// integrator then runs [`Fused`] too).
#[cfg(target_arch = "x86_64")]
fn avx512_available() -> bool {
    std::arch::is_x86_feature_detected!("avx512f") && crate::mul_add::fused_available()
}

/// The block in 8 lanes, compiled for AVX-512 (one `zmm` register a lane group).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,avx,fma")]
fn lanes_avx512(block: &Block<'_>) -> Option<BlockOutcome> {
    run_block::<Fused, 8>(block)
}

/// The block in 4 lanes, compiled for AVX and FMA (one `ymm` register).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx,fma")]
fn lanes_avx(block: &Block<'_>) -> Option<BlockOutcome> {
    run_block::<Fused, 4>(block)
}

/// A group's state, one lane per member.
type Y<const L: usize> = [Lanes<L>; 6];

/// The vessels' right-hand side over lanes: the scalar one, lane by lane.
impl<const L: usize> StageRhs<Y<L>> for Coefficients<Lanes<L>> {
    #[inline(always)]
    fn at<A: MulAdd>(&self, _t: f64, y: &Y<L>) -> Y<L> {
        self.derivative::<A>(y, self.tau::<A>([y[3], y[4], y[5]]))
    }
}

/// The loop of the scalar RK4 integrator for a run with no events and no
/// interpolated output, over the block's groups: its steps are the scalar
/// steps ([`rk4::stages`](crate::integrate::rk4_stages)) of the vessel's
/// right-hand side ([`Coefficients::derivative`]), on the scalar grid
/// ([`Schedule`], landing on each output time).
#[inline(always)]
fn run_block<A: MulAdd, const L: usize>(b: &Block<'_>) -> Option<BlockOutcome> {
    let (c, m) = (b.c, b.coefs.len());
    debug_assert!(m > 0 && m <= BLOCK && b.y0.len() == m);
    // Member of lane l of group g (the last member repeated to fill).
    let member = |g: usize, l: usize| (g * L + l).min(m - 1);
    let groups = m.div_ceil(L);
    let coef: Vec<Coefficients<Lanes<L>>> = (0..groups)
        .map(|g| Coefficients::gather(std::array::from_fn(|l| b.coefs[member(g, l)])))
        .collect();
    let mut y: Vec<Y<L>> = (0..groups)
        .map(|g| std::array::from_fn(|i| Lanes::from_fn(|l| b.y0[member(g, l)][i])))
        .collect();
    let mut kept: Vec<Vec<State>> = match b.keep {
        Some(times) => (0..m).map(|_| Vec::with_capacity(times.len())).collect(),
        None => Vec::new(),
    };
    let mut next_kept = 0;
    let mut keep_if_due = |t: f64, y: &[Y<L>]| {
        if let Some(times) = b.keep {
            if times.get(next_kept) == Some(&t) {
                next_kept += 1;
                for (j, states) in kept.iter_mut().enumerate() {
                    let (g, l) = (j / L, j % L);
                    states.push(State::from_fn(|i, _| y[g][i].0[l]));
                }
            }
        }
    };
    let d = c.direction;
    let mut schedule = Schedule::new(c, b.t_eval);
    let mut t = c.t0;
    keep_if_due(t, &y);
    // A loop, not `map`: a closure left out of line would lose the FMA.
    let mut f: Vec<Y<L>> = Vec::with_capacity(groups);
    for (k, y) in coef.iter().zip(&y) {
        f.push(k.at::<A>(t, y));
    }
    // `bad + 0 x` over every state reached: NaN in a lane once any of its
    // states was not finite.
    let zero = Lanes::splat(0.0);
    let mut bad = vec![zero; groups];
    let mut counts = Counts {
        rhs_evaluations: 1,
        ..Counts::default()
    };
    while (c.t_end - t) * d > 0.0 {
        if counts.steps >= c.max_steps {
            return None;
        }
        let t_new = schedule.next();
        let more = (c.t_end - t_new) * d > 0.0;
        for g in 0..groups {
            let k = &coef[g];
            let y_new = rk4_stages::<A, Y<L>>(k, t, &y[g], &f[g], t_new - t, t_new).0;
            for x in &y_new {
                bad[g] = x.mul_add::<Separate>(zero, bad[g]);
            }
            if more {
                f[g] = k.at::<A>(t_new, &y_new);
            }
            y[g] = y_new;
        }
        counts.rhs_evaluations += if more { 4 } else { 3 };
        counts.steps += 1;
        counts.accepted += 1;
        t = t_new;
        keep_if_due(t, &y);
    }
    let finite = |j: usize| bad[j / L].0[j % L].is_finite();
    let states = match b.keep {
        Some(times) => {
            // Every kept time must have been a step end (else the scalar
            // run is the judge).
            if next_kept != times.len() {
                return None;
            }
            kept.into_iter()
                .enumerate()
                .map(|(j, s)| finite(j).then_some(s))
                .collect()
        }
        None => (0..m)
            .map(|j| finite(j).then(|| vec![State::from_fn(|i, _| y[j / L][i].0[j % L])]))
            .collect(),
    };
    Some(BlockOutcome { states, t, counts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{check, Options, Run};
    use crate::mul_add::Job;

    /// Every member of a block against the scalar integrator with the same
    /// arithmetic, for the lane widths the dispatch can choose and for both
    /// arithmetics (this machine's batches only ever take one), keeping the
    /// final state or every output time.
    fn block_equals_solo_runs<A: MulAdd, const L: usize>(m: usize, t_eval: Option<Vec<f64>>) {
        block_over_span_equals_solo_runs::<A, L>(m, t_eval, (0.0, 30.0));
    }

    fn block_over_span_equals_solo_runs<A: MulAdd, const L: usize>(
        m: usize,
        t_eval: Option<Vec<f64>>,
        span: (f64, f64),
    ) {
        let (vessels, states) = crate::reference::w2_spread(m);
        let options = Options {
            t_eval: t_eval.clone(),
            ..Options::rk4(0.05)
        };
        let c = check::<6>(&options, span, states[0].as_slice()).unwrap();
        let coefs: Vec<&Coefficients<f64>> =
            vessels.iter().map(|v| v.coefficients().unwrap()).collect();
        let solo = |j: usize| {
            Run {
                sys: &vessels[j],
                c: &c,
                y0: states[j],
                options: &options,
                events: &[],
            }
            .run::<A>()
        };
        let times = solo(0).parts.t.clone();
        // With output times a batch keeps them all (the batch's final-state
        // runs have none).
        let keeps = if t_eval.is_some() {
            vec![Some(times.as_slice())]
        } else {
            vec![None, Some(times.as_slice())]
        };
        for keep in keeps {
            let block = Block {
                coefs: &coefs,
                y0: &states,
                c: &c,
                t_eval: t_eval.as_deref(),
                keep,
            };
            let out = run_block::<A, L>(&block).unwrap();
            assert_eq!(out.states.len(), m);
            for (j, kept) in out.states.iter().enumerate() {
                let run = solo(j);
                let kept = kept.as_ref().unwrap();
                match keep {
                    None => assert_eq!(kept[..], run.parts.y[run.parts.y.len() - 1..]),
                    Some(_) => assert_eq!(kept, &run.parts.y, "member {j}, L = {L}"),
                }
                assert_eq!(out.t, span.1);
                assert_eq!(out.counts, run.counts);
            }
        }
    }

    #[test]
    fn every_member_ends_as_its_solo_run_at_every_width_and_arithmetic() {
        // 13 members: groups of 2, 4 and 8 with a padded last group.
        block_equals_solo_runs::<Separate, 2>(13, None);
        block_equals_solo_runs::<Fused, 4>(13, None);
        block_equals_solo_runs::<Separate, 4>(1, None);
        block_equals_solo_runs::<Fused, 8>(BLOCK, None);
        block_equals_solo_runs::<Separate, 8>(13, None);
    }

    #[test]
    fn output_times_are_landed_on_as_the_solo_run_lands_on_them() {
        let t_eval = vec![0.0, 0.03, 1.0, 7.777, 29.99];
        block_equals_solo_runs::<Fused, 4>(9, Some(t_eval.clone()));
        block_equals_solo_runs::<Separate, 2>(5, Some(t_eval));
        // A span that does not start at 0, with its start an output time,
        // forward and backward.
        let later = vec![5.0, 6.5, 29.0];
        block_over_span_equals_solo_runs::<Fused, 4>(6, Some(later), (5.0, 30.0));
        let back = vec![30.0, 12.25, 5.5];
        block_over_span_equals_solo_runs::<Fused, 4>(6, Some(back), (30.0, 5.0));
        block_over_span_equals_solo_runs::<Fused, 4>(6, None, (30.0, 5.0));
    }

    #[test]
    fn a_lane_turned_non_finite_is_left_to_its_solo_run_and_the_others_kept() {
        let (vessels, mut states) = crate::reference::w2_spread(6);
        // Lane 2's surge so large that |u| u overflows at once.
        states[2][3] = 1e200;
        let options = Options::rk4(0.05);
        let c = check::<6>(&options, (0.0, 2.0), states[0].as_slice()).unwrap();
        let coefs: Vec<&Coefficients<f64>> =
            vessels.iter().map(|v| v.coefficients().unwrap()).collect();
        let block = Block {
            coefs: &coefs,
            y0: &states,
            c: &c,
            t_eval: None,
            keep: None,
        };
        let out = run_block::<Fused, 4>(&block).unwrap();
        let none: Vec<usize> = (0..6).filter(|&j| out.states[j].is_none()).collect();
        assert_eq!(none, [2]);
        // A step limit the block would pass: no outcome at all.
        let limited = |max_steps: usize| Checked {
            max_steps,
            ..check::<6>(&options, (0.0, 2.0), states[0].as_slice()).unwrap()
        };
        let (tight, enough) = (limited(39), limited(40));
        assert!(run_block::<Fused, 4>(&Block { c: &tight, ..block }).is_none());
        assert!(run_block::<Fused, 4>(&Block {
            c: &enough,
            ..block
        })
        .is_some());
    }
}
