//! Several trajectories advanced together, one per SIMD lane.
//!
//! A batch whose trajectories share their span and RK4 options (no dense
//! output) and carry built-in forces only (damping, constant body forces: no
//! user functions, springs or rudders), or those and one MMG model in every
//! vessel of a block, runs them in blocks of [`BLOCK`]:
//! the block is cut into groups of `L` trajectories, one per lane of a
//! vector register, and every RK4 step advances all the groups of the block
//! before the next step starts. Every operation of the right-hand side and
//! of the RK4 stages is applied to `L` numbers at once (the compiler turns
//! it into one vector instruction), and consecutive groups are independent,
//! so the processor overlaps one group's dependency chain with the next
//! one's, as it does for a hand-written structure-of-arrays loop.
//!
//! Dormand-Prince batches (final states, or states at output times) run in
//! lanes too ([`dopri_block`]): each lane keeps its own time, step size and
//! controller, the stages of a step are computed for all lanes at once with
//! a step size per lane, and the error norm, the controller, the
//! stiffness test and the record of output times (interpolated inside the
//! steps) are the scalar integrator's own functions applied lane by
//! lane. A lane whose member ends takes the block's next member, so that
//! trajectories of different step counts never leave a group waiting for
//! its slowest member while others remain.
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

use super::lane_run::{lane, set_lane, LaneRun, Taken};
use crate::body::state::State;
use crate::numeric::lanes::{Arith, Lanes};
use crate::numeric::mul_add::{Fused, MulAdd, Separate};
use crate::ode::{
    dopri_stages, dopri_start, rk4_stages, Checked, Counts, Options, Recorder, Rhs, StageRhs,
    StepGrid,
};
use crate::vessel::Coefficients;

/// Trajectories per block: enough groups of lanes (4 to 16) for the
/// processor to overlap their chains, few enough that a block's states stay
/// in the first-level cache.
pub(crate) const BLOCK: usize = 32;

/// One block's run: the members' coefficients and initial states, the
/// shared options (checked, and as given: their output times `t_eval` and
/// stiffness-check interval), and for RK4 the times to keep (`None`: the
/// final state only).
pub(crate) struct Block<'a> {
    /// One per member, at most [`BLOCK`].
    pub coefs: &'a [&'a Coefficients<f64>],
    /// One per member.
    pub y0: &'a [State],
    pub c: &'a Checked<6>,
    pub options: &'a Options,
    /// RK4: the times whose states are kept, a subset of the step ends and
    /// the start (the shared grid of a full batch); `None` keeps the last
    /// state.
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
    widest(&Rk4(block))
}

/// A member's run by Dormand-Prince in a lane, as its solo run records it:
/// the times and states at the options' output times (`t_eval`), or the
/// final time and state only when there are none; and its counters.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Ended {
    pub t: Vec<f64>,
    pub states: Vec<State>,
    pub counts: Counts,
}

/// Runs the block by Dormand-Prince in the widest lanes this processor
/// has: for each member, its record, or `None` for a member to be run solo
/// (see [`dopri_lanes`]).
pub(crate) fn dopri_block(block: &Block<'_>) -> Vec<Option<Ended>> {
    widest(&Dopri(block))
}

/// Work over lanes of any width and either arithmetic, for [`widest`].
pub(super) trait LaneJob {
    type Output;
    fn run<A: MulAdd, const L: usize>(&self) -> Self::Output;
}

/// A block by RK4 ([`run_block`]).
struct Rk4<'a>(&'a Block<'a>);
impl LaneJob for Rk4<'_> {
    type Output = Option<BlockOutcome>;
    #[inline(always)]
    fn run<A: MulAdd, const L: usize>(&self) -> Self::Output {
        run_block::<A, L>(self.0)
    }
}

/// A block by Dormand-Prince ([`dopri_lanes`]).
struct Dopri<'a>(&'a Block<'a>);
impl LaneJob for Dopri<'_> {
    type Output = Vec<Option<Ended>>;
    #[inline(always)]
    fn run<A: MulAdd, const L: usize>(&self) -> Self::Output {
        dopri_lanes::<A, L>(self.0)
    }
}

/// Runs `job` with the widest lanes and the arithmetic of this processor:
/// `L = 8` [`Fused`] in a copy compiled for AVX-512 where the processor has
/// it, `L = 4` [`Fused`] in the AVX and FMA copy, `L = 2` [`Fused`] on
/// aarch64, `L = 2` [`Separate`] elsewhere. The arithmetic is the one
/// [`fastest`](crate::numeric::mul_add::fastest) gives the scalar integrator, so the
/// lanes reproduce its runs.
pub(super) fn widest<J: LaneJob>(job: &J) -> J::Output {
    #[cfg(target_arch = "x86_64")]
    {
        if avx512_available() {
            // SAFETY: the processor has AVX-512F, AVX and FMA.
            return unsafe { lanes_avx512(job) };
        }
        if crate::numeric::mul_add::fused_available() {
            // SAFETY: the processor has AVX and FMA.
            return unsafe { lanes_avx(job) };
        }
    }
    #[cfg(target_arch = "aarch64")]
    return job.run::<Fused, 2>();
    #[allow(unreachable_code)]
    job.run::<Separate, 2>()
}

/// Runs `job` in one lane copy only, for a job too large to compile at
/// every width (the ships' RK4, whose copies each add minutes to a release
/// build): `L = 4` [`Fused`] in the AVX and FMA copy on x86_64 (AVX-512
/// processors included), `L = 2` [`Fused`] on aarch64; `None` elsewhere,
/// where the job's members run one by one.
pub(super) fn one_width<J: LaneJob>(job: &J) -> Option<J::Output> {
    #[cfg(target_arch = "x86_64")]
    if crate::numeric::mul_add::fused_available() {
        // SAFETY: the processor has AVX and FMA.
        return Some(unsafe { lanes_avx(job) });
    }
    #[cfg(target_arch = "aarch64")]
    return Some(job.run::<Fused, 2>());
    #[allow(unreachable_code)]
    None
}

/// Whether the 8-lane AVX-512 copy runs here (with FMA, as the scalar
/// integrator then runs [`Fused`] too).
#[cfg(target_arch = "x86_64")]
fn avx512_available() -> bool {
    std::arch::is_x86_feature_detected!("avx512f") && crate::numeric::mul_add::fused_available()
}

/// The job in 8 lanes, compiled for AVX-512 (one `zmm` register a lane group).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2,avx,fma")]
fn lanes_avx512<J: LaneJob>(job: &J) -> J::Output {
    job.run::<Fused, 8>()
}

/// The job in 4 lanes, compiled for AVX and FMA (one `ymm` register).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx,fma")]
fn lanes_avx<J: LaneJob>(job: &J) -> J::Output {
    job.run::<Fused, 4>()
}

/// A group's state, one lane per member.
type Y<const L: usize> = [Lanes<L>; 6];

/// The vessels' right-hand side over lanes: the scalar one, lane by lane.
impl<const L: usize> StageRhs<Y<L>> for Coefficients<Lanes<L>> {
    #[inline(always)]
    fn at<A: MulAdd>(&self, _t: Lanes<L>, y: &Y<L>) -> Y<L> {
        self.rhs::<A>(y)
    }
}

/// The loop of the scalar RK4 integrator for a run with no events and no
/// interpolated output, over the block's groups: its steps are the scalar
/// steps ([`rk4::stages`](crate::ode::rk4_stages)) of the vessel's
/// right-hand side ([`Coefficients::derivative`]), on the scalar grid
/// ([`StepGrid`], landing on each output time).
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
    let mut schedule = StepGrid::new(c, b.options.t_eval.as_deref());
    let mut t = c.t0;
    keep_if_due(t, &y);
    // A loop, not `map`: a closure left out of line would lose the FMA.
    let mut f: Vec<Y<L>> = Vec::with_capacity(groups);
    for (k, y) in coef.iter().zip(&y) {
        f.push(k.at::<A>(Lanes::splat(t), y));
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
                f[g] = k.at::<A>(Lanes::splat(t_new), &y_new);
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

/// One member's right-hand side alone: a vessel with built-in forces only
/// is its coefficients, so this is the vessel's own scalar right-hand side
/// (for the first derivative and the initial step of a member's run).
struct Member<'a>(&'a Coefficients<f64>);

impl Rhs<6> for Member<'_> {
    #[inline(always)]
    fn eval<A: MulAdd>(&self, _t: f64, y: &State) -> State {
        let y6 = [y[0], y[1], y[2], y[3], y[4], y[5]];
        State::from(self.0.rhs::<A>(&y6))
    }
    fn name(&self, i: usize) -> Option<&'static str> {
        crate::body::state::STATE_NAMES.get(i).copied()
    }
}

/// Groups of lanes a block whose members end at different steps
/// (Dormand-Prince runs, ships) runs at once: enough for the processor to
/// overlap their chains, fewer than a block holds, so that a lane whose
/// member ends has the block's next member to take.
pub(crate) const REFILLED_GROUPS: usize = 4;

/// A member's run in a lane: the scalar loop's, one per lane
/// ([`LaneRun`]), with the solo run's recorder when there are output times
/// (it interpolates them inside each step).
struct Running<'a> {
    member: usize,
    run: LaneRun<'a, 6>,
}

/// A group of `L` lanes of a Dormand-Prince block: each lane runs its own
/// member with its own step size; a lane whose member ends takes the
/// block's next member.
struct Group<'a, const L: usize> {
    coef: Coefficients<Lanes<L>>,
    members: [usize; L],
    y: Y<L>,
    k: [Y<L>; 7],
    lanes: [Option<Running<'a>>; L],
}

/// The Dormand-Prince loop of the scalar integrator (no events, no dense
/// output) over the block's groups. The stages of a step
/// are computed for all `L` lanes at once, each with its own step size
/// ([`dopri_stages`]); everything else a step decides (the error norm, the
/// controller, the stiffness test, the last step's stretch) is the scalar
/// loop's own code applied lane by lane ([`LaneRun`]). A lane's member
/// therefore takes exactly the steps of its solo run and ends on the same
/// bits. Output times are recorded by the solo run's own recorder, one per
/// lane, fed each accepted step's interpolant built from the lane's stages:
/// the same numbers at the same times.
///
/// Members differ in their number of steps. A lane whose member reaches
/// the end is refilled with the block's next member (its first derivative
/// and initial step computed by the scalar code), so that a group runs
/// full until the block runs out of members: a group never waits for its
/// slowest member while others are left. Anything out of the ordinary (a
/// non-finite state or error, a step too small, the step limit, stiffness
/// detected) leaves the member to its solo run (`None`), which reports it
/// exactly.
#[inline(always)]
fn dopri_lanes<A: MulAdd, const L: usize>(b: &Block<'_>) -> Vec<Option<Ended>> {
    let (c, m) = (b.c, b.coefs.len());
    let mut out: Vec<Option<Ended>> = vec![None; m];
    let d = c.direction;
    let h_max = c.h_max();
    // A member's start: its lane state, first derivative and run.
    let start = |j: usize| -> Option<(State, State, Running<'_>)> {
        let y0 = b.y0[j];
        let record = match b.options.t_eval {
            Some(_) => Some(Recorder::new(c.t0, &y0, d, b.options, Vec::new(), true, 0).ok()?),
            None => None,
        };
        let (f0, h, evaluations) = dopri_start::<A, _, 6>(&Member(b.coefs[j]), &y0, c, h_max);
        let interval = b.options.stiffness_check_interval;
        let run = LaneRun::new(c, h, evaluations, interval, record);
        Some((y0, f0, Running { member: j, run }))
    };
    let groups = m.div_ceil(L).min(REFILLED_GROUPS);
    let mut group: Vec<Group<L>> = (0..groups)
        .map(|g| {
            // The last member repeated to fill the last group.
            let members = std::array::from_fn(|l| (g * L + l).min(m - 1));
            Group {
                coef: Coefficients::gather(members.map(|j| b.coefs[j])),
                members,
                y: [Lanes::splat(0.0); 6],
                k: [[Lanes::splat(0.0); 6]; 7],
                lanes: std::array::from_fn(|_| None),
            }
        })
        .collect();
    // Lanes past the last member (in the last group) stay empty.
    let mut taken = vec![false; m];
    for g in &mut group {
        for l in 0..L {
            let j = g.members[l];
            if !taken[j] {
                taken[j] = true;
                if let Some((y0, f0, run)) = start(j) {
                    set_lane(&mut g.y, l, &y0);
                    set_lane(&mut g.k[0], l, &f0);
                    g.lanes[l] = Some(run);
                }
            }
        }
    }
    let mut next = groups * L;
    let mut active = groups;
    while active > 0 {
        active = 0;
        for g in &mut group {
            // Each lane's step: its stretch to the end, or its member
            // handed to a solo run and the lane refilled.
            let (plans, refilled) = super::plan_lanes(
                g,
                |g, l| &mut g.lanes[l],
                |g, l| {
                    if next >= m {
                        return false;
                    }
                    g.members[l] = next;
                    next += 1;
                    if let Some((y0, f0, run)) = start(g.members[l]) {
                        set_lane(&mut g.y, l, &y0);
                        set_lane(&mut g.k[0], l, &f0);
                        g.lanes[l] = Some(run);
                    }
                    true
                },
                |running| running.run.plan(c),
            );
            if refilled {
                g.coef = Coefficients::gather(g.members.map(|j| b.coefs[j]));
            }
            if g.lanes.iter().all(Option::is_none) {
                continue;
            }
            active += 1;
            let h = Lanes(plans.map(|p| p.map_or(0.0, |p| p.h)));
            // (The lanes' right-hand side is autonomous.)
            let times = [Lanes::splat(f64::NAN); 5];
            let (y1, y_sti, err) = dopri_stages::<A, Y<L>>(&g.coef, times, &g.y, h, &mut g.k);
            for (l, plan) in plans.iter().enumerate() {
                let (Some(running), Some(plan)) = (&mut g.lanes[l], plan) else {
                    continue;
                };
                let (y, y1_l) = (lane(&g.y, l), lane(&y1, l));
                let stages = (&y, y1_l, &lane(&y_sti, l));
                let k = |i: usize| lane(&g.k[i], l);
                match running.run.judge(c, plan, stages, &lane(&err, l), k) {
                    Taken::Rejected => continue,
                    Taken::Accepted => {}
                    Taken::Ended(None) => {}
                    Taken::Ended(Some(_)) | Taken::Solo => {
                        g.lanes[l] = None;
                        continue;
                    }
                }
                let k7 = lane(&g.k[6], l);
                set_lane(&mut g.y, l, &y1_l);
                set_lane(&mut g.k[0], l, &k7);
                if plan.last {
                    let Some(Running { member, run }) = g.lanes[l].take() else {
                        unreachable!("the lane's run was judged above")
                    };
                    let (counts, t_end) = (run.counts, run.t);
                    out[member] = Some(match run.record {
                        Some(record) => {
                            let parts = record.finish(t_end, y1_l);
                            Ended {
                                t: parts.t,
                                states: parts.y,
                                counts,
                            }
                        }
                        None => Ended {
                            t: vec![t_end],
                            states: vec![y1_l],
                            counts,
                        },
                    });
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::mul_add::Job;
    use crate::ode::{check, Options, Run};

    /// Vessels and their initial states for a block of `m` members.
    type Spread = fn(usize) -> (Vec<crate::vessel::Vessel>, Vec<State>);

    /// W2's spread of V1 vessels ([`w2_spread`](crate::vessel::reference::w2_spread)).
    const W2: Spread = crate::vessel::reference::w2_spread;

    /// KVLCC2 models (MMG) with rudder angles across +-35 deg and
    /// propeller speeds across +-20 %, from about the service speed, some
    /// drifting and turning: members that turn both ways, with both signs
    /// of the propeller's and rudder's drift angles.
    fn kvlcc2_spread(m: usize) -> (Vec<crate::vessel::Vessel>, Vec<State>) {
        use crate::forces::{Described, Force};
        let ship = crate::marine::presets::kvlcc2(1.0).unwrap();
        let [Force::Mmg(model)] = ship.forces() else {
            panic!("KVLCC2 is one MMG model")
        };
        let u = crate::marine::presets::kvlcc2_service_speed(1.0);
        let frac = |i: usize, a: f64| (0.5 + a * i as f64).fract();
        let vessels = (0..m)
            .map(|i| {
                let delta = 35f64.to_radians() * (2.0 * frac(i, 0.754_877_666) - 1.0);
                let n = model.parameters().n * (0.8 + 0.4 * frac(i, 0.569_840_29));
                let model = model.with_controls(delta, n).unwrap();
                ship.with_forces_replaced([Force::Mmg(model)])
            })
            .collect();
        let states = (0..m)
            .map(|i| {
                let f = 2.0 * frac(i, 0.430_159_709) - 1.0;
                State::from([0.0, 0.0, 0.0, u * (1.0 + 0.1 * f), 0.05 * u * f, -0.01 * f])
            })
            .collect();
        (vessels, states)
    }

    /// The coefficients of vessels with built-in forces only (and one MMG
    /// model).
    fn coefficients_of(vessels: &[crate::vessel::Vessel]) -> Vec<&Coefficients<f64>> {
        vessels.iter().map(|v| v.coefficients().unwrap()).collect()
    }

    /// A block that keeps no RK4 grid (final states, or a Dormand-Prince
    /// run's output times).
    fn final_block<'a>(
        coefs: &'a [&'a Coefficients<f64>],
        y0: &'a [State],
        c: &'a Checked<6>,
        options: &'a Options,
    ) -> Block<'a> {
        Block {
            coefs,
            y0,
            c,
            options,
            keep: None,
        }
    }

    /// Every member of a block against the scalar integrator with the same
    /// arithmetic, for the lane widths the dispatch can choose and for both
    /// arithmetics (this machine's batches only ever take one), keeping the
    /// final state or every output time.
    fn block_equals_solo_runs<A: MulAdd, const L: usize>(m: usize, t_eval: Option<Vec<f64>>) {
        block_over_span_equals_solo_runs::<A, L>(W2, m, t_eval, (0.0, 30.0));
    }

    fn block_over_span_equals_solo_runs<A: MulAdd, const L: usize>(
        spread: Spread,
        m: usize,
        t_eval: Option<Vec<f64>>,
        span: (f64, f64),
    ) {
        let (vessels, states) = spread(m);
        let options = Options {
            t_eval: t_eval.clone(),
            ..Options::rk4(0.05)
        };
        let c = check::<6>(&options, span, states[0].as_slice()).unwrap();
        let coefs = coefficients_of(&vessels);
        let solo = |j: usize| {
            Run {
                sys: &vessels[j],
                c: &c,
                y0: states[j],
                options: &options,
                events: Vec::new(),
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
                options: &options,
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
        if crate::numeric::lanes::testing::eight_lanes_run() {
            block_equals_solo_runs::<Fused, 8>(BLOCK, None);
            block_equals_solo_runs::<Separate, 8>(13, None);
        }
    }

    #[test]
    fn output_times_are_landed_on_as_the_solo_run_lands_on_them() {
        let t_eval = vec![0.0, 0.03, 1.0, 7.777, 29.99];
        block_equals_solo_runs::<Fused, 4>(9, Some(t_eval.clone()));
        block_equals_solo_runs::<Separate, 2>(5, Some(t_eval));
        // A span that does not start at 0, with its start an output time,
        // forward and backward.
        let later = vec![5.0, 6.5, 29.0];
        block_over_span_equals_solo_runs::<Fused, 4>(W2, 6, Some(later), (5.0, 30.0));
        let back = vec![30.0, 12.25, 5.5];
        block_over_span_equals_solo_runs::<Fused, 4>(W2, 6, Some(back), (30.0, 5.0));
        block_over_span_equals_solo_runs::<Fused, 4>(W2, 6, None, (30.0, 5.0));
    }

    #[test]
    fn a_lane_turned_non_finite_is_left_to_its_solo_run_and_the_others_kept() {
        let (vessels, mut states) = crate::vessel::reference::w2_spread(6);
        // Lane 2's surge so large that |u| u overflows at once.
        states[2][3] = 1e200;
        let options = Options::rk4(0.05);
        let c = check::<6>(&options, (0.0, 2.0), states[0].as_slice()).unwrap();
        let coefs = coefficients_of(&vessels);
        let block = final_block(&coefs, &states, &c, &options);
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

    /// Every member of a Dormand-Prince block against the scalar integrator
    /// with the same arithmetic: every time and state it records (the final
    /// one, or those at the output times) and every counter.
    fn dopri_block_equals_solo_runs<A: MulAdd, const L: usize>(
        spread: Spread,
        m: usize,
        options: &Options,
        span: (f64, f64),
    ) -> Vec<Option<Ended>> {
        let (vessels, states) = spread(m);
        let c = check::<6>(options, span, states[0].as_slice()).unwrap();
        let coefs = coefficients_of(&vessels);
        // The batch's final-state runs keep no steps.
        let last_only = Options {
            keep_steps: false,
            ..options.clone()
        };
        let block = final_block(&coefs, &states, &c, &last_only);
        let out = dopri_lanes::<A, L>(&block);
        assert_eq!(out.len(), m);
        for (j, got) in out.iter().enumerate() {
            let solo = Run {
                sys: &vessels[j],
                c: &c,
                y0: states[j],
                options: &last_only,
                events: Vec::new(),
            }
            .run::<A>();
            if let Some(run) = got {
                // (Without output times the solo run records its start too.)
                let from = if options.t_eval.is_some() {
                    0
                } else {
                    solo.parts.t.len() - 1
                };
                assert_eq!(run.t, solo.parts.t[from..], "member {j}, L = {L}");
                assert_eq!(run.states, solo.parts.y[from..], "member {j}, L = {L}");
                assert_eq!(run.counts, solo.counts, "member {j}, L = {L}");
            }
        }
        out
    }

    #[test]
    fn dormand_prince_lanes_end_every_member_as_its_solo_run() {
        // W2's spread of thrusts, moments and initial surges: members take
        // from a few to many steps, so lanes are refilled at different
        // times; 13 and 37 members leave groups part-empty at the end.
        let tight = Options::rk45(1e-10, 1e-10);
        let steps = |out: &[Option<Ended>]| -> Vec<usize> {
            out.iter()
                .map(|r| r.as_ref().unwrap().counts.steps)
                .collect()
        };
        let out = dopri_block_equals_solo_runs::<Fused, 4>(W2, BLOCK, &tight, (0.0, 60.0));
        let s = steps(&out);
        assert!(
            s.iter().max() > Some(&(s.iter().min().unwrap() + 5)),
            "{s:?}"
        );
        steps(&dopri_block_equals_solo_runs::<Separate, 2>(
            W2,
            13,
            &tight,
            (0.0, 60.0),
        ));
        if crate::numeric::lanes::testing::eight_lanes_run() {
            steps(&dopri_block_equals_solo_runs::<Fused, 8>(
                W2,
                37,
                &tight,
                (0.0, 60.0),
            ));
            steps(&dopri_block_equals_solo_runs::<Separate, 8>(
                W2,
                3,
                &tight,
                (0.0, 60.0),
            ));
        }
        // Backward, from a start other than 0, with a step cap and a first
        // step given (one evaluation fewer).
        let capped = Options {
            max_step: 0.7,
            first_step: Some(0.01),
            ..Options::rk45(1e-8, 1e-9)
        };
        steps(&dopri_block_equals_solo_runs::<Fused, 4>(
            W2,
            9,
            &capped,
            (40.0, 5.0),
        ));
    }

    #[test]
    fn dormand_prince_lanes_record_the_output_times_as_the_solo_run() {
        // Output times inside steps (interpolated), the span's start and
        // end, and a last output time short of the end; forward at two
        // widths, then backward from a start other than 0.
        let t_eval = vec![0.0, 0.001, 2.5, 17.25, 33.3, 59.0, 60.0];
        let short = vec![1.0, 2.0, 40.0];
        for (te, span) in [
            (t_eval.clone(), (0.0, 60.0)),
            (short, (0.0, 60.0)),
            (vec![40.0, 39.99, 12.0, 5.5], (40.0, 5.0)),
        ] {
            let options = Options {
                t_eval: Some(te.clone()),
                ..Options::rk45(1e-9, 1e-9)
            };
            let mut outs = vec![dopri_block_equals_solo_runs::<Fused, 4>(
                W2, BLOCK, &options, span,
            )];
            if crate::numeric::lanes::testing::eight_lanes_run() {
                outs.push(dopri_block_equals_solo_runs::<Separate, 8>(
                    W2, 11, &options, span,
                ));
            }
            for out in outs {
                for run in &out {
                    let run = run.as_ref().expect("every member ends in its lane");
                    assert_eq!(run.t, te);
                    assert_eq!(run.states.len(), te.len());
                }
            }
        }
    }

    #[test]
    fn mmg_ships_end_every_member_as_their_solo_runs() {
        // KVLCC2 models turning both ways: RK4 final states and every step,
        // output times, and Dormand-Prince, at the three widths.
        let spread: Spread = kvlcc2_spread;
        block_over_span_equals_solo_runs::<Fused, 4>(spread, 13, None, (0.0, 30.0));
        block_over_span_equals_solo_runs::<Separate, 2>(spread, 5, None, (0.0, 30.0));
        let t_eval = Some(vec![0.0, 7.5, 30.0]);
        if crate::numeric::lanes::testing::eight_lanes_run() {
            block_over_span_equals_solo_runs::<Fused, 8>(spread, 11, t_eval, (0.0, 30.0));
        }
        let t_eval = Some(vec![0.0, 2.5, 44.0, 60.0]);
        for options in [
            Options::rk45(1e-9, 1e-9),
            Options {
                t_eval,
                ..Options::rk45(1e-8, 1e-8)
            },
        ] {
            let mut outs = vec![dopri_block_equals_solo_runs::<Fused, 4>(
                spread,
                13,
                &options,
                (0.0, 60.0),
            )];
            if crate::numeric::lanes::testing::eight_lanes_run() {
                outs.push(dopri_block_equals_solo_runs::<Separate, 8>(
                    spread,
                    9,
                    &options,
                    (0.0, 60.0),
                ));
            }
            for out in outs {
                assert!(out.iter().all(Option::is_some));
            }
        }
        // The members turned both ways.
        let (vessels, states) = kvlcc2_spread(13);
        let r: Vec<f64> = vessels
            .iter()
            .zip(&states)
            .map(|(v, s)| {
                let run = crate::vessel::trajectory::simulate(
                    v,
                    *s,
                    (0.0, 30.0),
                    &Options::rk4(0.05),
                    &[],
                );
                run.unwrap().y.last().unwrap()[5]
            })
            .collect();
        assert!(
            r.iter().any(|&r| r > 1e-3) && r.iter().any(|&r| r < -1e-3),
            "{r:?}"
        );
    }

    #[test]
    fn a_lane_outside_the_mmg_models_validity_leaves_its_group_to_solo_runs() {
        // Member 5 starts astern (u < 0), outside the MMG model's validity:
        // its lane turns NaN and is left to its solo run (which reports
        // why); the others end in lanes, RK4 and Dormand-Prince.
        let (vessels, mut states) = kvlcc2_spread(8);
        states[5][3] = -0.1;
        let coefs = coefficients_of(&vessels);
        let options = Options::rk4(0.05);
        let c = check::<6>(&options, (0.0, 5.0), states[0].as_slice()).unwrap();
        let out = run_block::<Fused, 4>(&final_block(&coefs, &states, &c, &options)).unwrap();
        let none: Vec<usize> = (0..8).filter(|&j| out.states[j].is_none()).collect();
        assert_eq!(none, [5]);
        let options = Options::rk45(1e-8, 1e-8);
        let c = check::<6>(&options, (0.0, 5.0), states[0].as_slice()).unwrap();
        let out = dopri_lanes::<Fused, 4>(&final_block(&coefs, &states, &c, &options));
        let none: Vec<usize> = (0..8).filter(|&j| out[j].is_none()).collect();
        assert_eq!(none, [5]);
        // Its solo run says why it stopped.
        let solo =
            crate::vessel::trajectory::simulate(&vessels[5], states[5], (0.0, 5.0), &options, &[])
                .unwrap();
        assert!(
            solo.message.contains("valid ahead only"),
            "{}",
            solo.message
        );
    }

    #[test]
    fn dormand_prince_lanes_leave_the_unusual_to_solo_runs() {
        // A step limit: the members that need more steps are left to their
        // solo runs (which report it), the others end in lanes.
        let limited = Options {
            max_steps: Some(60),
            ..Options::rk45(1e-10, 1e-10)
        };
        let out = dopri_block_equals_solo_runs::<Fused, 4>(W2, 12, &limited, (0.0, 60.0));
        assert!(out.iter().any(Option::is_none) && out.iter().any(Option::is_some));
        // A member that overflows at once, and a zero span (too small a step).
        let (vessels, mut states) = crate::vessel::reference::w2_spread(6);
        states[2][3] = 1e200;
        let options = Options::rk45(1e-8, 1e-8);
        let coefs = coefficients_of(&vessels);
        for (span, left) in [((0.0, 20.0), vec![2]), ((3.0, 3.0), (0..6).collect())] {
            let c = check::<6>(&options, span, states[0].as_slice()).unwrap();
            let block = final_block(&coefs, &states, &c, &options);
            let out = dopri_lanes::<Fused, 4>(&block);
            let none: Vec<usize> = (0..6).filter(|&j| out[j].is_none()).collect();
            assert_eq!(none, left);
        }
    }
}
