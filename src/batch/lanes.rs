//! Several trajectories advanced together, one per SIMD lane.
//!
//! A batch whose trajectories share their span and RK4 step, keep only their
//! final states and carry built-in forces only (damping, constant body
//! forces: no user functions, springs or rudders) runs them [`LANES`] at a
//! time: every operation of the right-hand side and of the RK4 stages is
//! applied to [`LANES`] numbers at once, which the compiler turns into
//! vector instructions. The code is the scalar code, written once over
//! [`Real`](crate::lanes::Real) numbers, on the same time grid, so each lane
//! ends exactly, bit for bit, where its trajectory run alone ends. A group
//! in which any trajectory would not end in success (a non-finite state, too
//! many steps) is run again one trajectory at a time, which reports each
//! failure as a single run does.

use crate::integrate::{rk4_stages, Checked, Counts, Grid, StageRhs};
use crate::lanes::Lanes;
use crate::mul_add::{Job, MulAdd};
use crate::state::State;
use crate::vessel::Coefficients;

/// Trajectories per group: four `f64` fill a 256-bit register.
pub(crate) const LANES: usize = 4;

type Y = [Lanes<LANES>; 6];

/// The final states of the group's RK4 runs from `y0` (lane `l` with lane
/// `l`'s coefficients), the time reached and the counters (the same for
/// every lane); `None` when a lane would not end in success.
pub(crate) fn rk4_final(
    coef: &Coefficients<Lanes<LANES>>,
    y0: &[State; LANES],
    c: &Checked<6>,
) -> Option<([State; LANES], f64, Counts)> {
    crate::mul_add::fastest(Group { coef, y0, c })
}

/// One group's run, for [`fastest`](crate::mul_add::fastest).
struct Group<'a> {
    coef: &'a Coefficients<Lanes<LANES>>,
    y0: &'a [State; LANES],
    c: &'a Checked<6>,
}

impl Job for Group<'_> {
    type Output = Option<([State; LANES], f64, Counts)>;
    #[inline(always)]
    fn run<A: MulAdd>(self) -> Self::Output {
        rk4_final_with::<A>(self.coef, self.y0, self.c)
    }
}

/// The vessels' right-hand side over lanes: the scalar one, lane by lane.
impl StageRhs<Y> for Coefficients<Lanes<LANES>> {
    #[inline(always)]
    fn at<A: MulAdd>(&self, _t: f64, y: &Y) -> Y {
        self.derivative::<A>(y, self.tau::<A>([y[3], y[4], y[5]]))
    }
}

/// The loop of the scalar RK4 integrator for a run with no output times and
/// no events, over lanes: its steps are the scalar steps
/// ([`rk4::stages`](crate::integrate::rk4_stages)) of the vessel's
/// right-hand side ([`Coefficients::derivative`]).
#[inline(always)]
fn rk4_final_with<A: MulAdd>(
    coef: &Coefficients<Lanes<LANES>>,
    y0: &[State; LANES],
    c: &Checked<6>,
) -> Option<([State; LANES], f64, Counts)> {
    let d = c.direction;
    let mut grid = Grid::new(c.t0, c.dt, d);
    let mut t = c.t0;
    let mut y: Y = std::array::from_fn(|i| Lanes::from_fn(|l| y0[l][i]));
    let mut f = coef.at::<A>(t, &y);
    let mut counts = Counts {
        rhs_evaluations: 1,
        ..Counts::default()
    };
    while (c.t_end - t) * d > 0.0 {
        if counts.steps >= c.max_steps {
            return None;
        }
        let t_new = grid.next(c.t_end);
        let y_new = rk4_stages::<A, Y>(coef, t, &y, &f, t_new - t, t_new).0;
        counts.rhs_evaluations += 3;
        counts.steps += 1;
        if !y_new.iter().all(|x| x.0.iter().all(|v| v.is_finite())) {
            return None;
        }
        counts.accepted += 1;
        if (c.t_end - t_new) * d > 0.0 {
            counts.rhs_evaluations += 1;
            f = coef.at::<A>(t_new, &y_new);
        }
        (t, y) = (t_new, y_new);
    }
    let states = std::array::from_fn(|l| State::from_fn(|i, _| y[i].0[l]));
    Some((states, t, counts))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::{check, Options, Run};
    use crate::mul_add::{Fused, Separate};

    /// Each lane against the scalar integrator with the same arithmetic,
    /// for both arithmetics (this machine's batches only ever take one).
    fn lanes_equal_solo_runs<A: MulAdd>() {
        let (vessels, states) = crate::reference::w2_spread(LANES);
        let options = Options::rk4(0.05);
        let c = check::<6>(&options, (0.0, 30.0), states[0].as_slice()).unwrap();
        let each: [&Coefficients<f64>; LANES] =
            std::array::from_fn(|l| vessels[l].coefficients().unwrap());
        let y0: [State; LANES] = std::array::from_fn(|l| states[l]);
        let (finals, t, counts) =
            rk4_final_with::<A>(&Coefficients::gather(each), &y0, &c).unwrap();
        for l in 0..LANES {
            let run = Run {
                sys: &vessels[l],
                c: &c,
                y0: y0[l],
                options: &options,
                events: &[],
            };
            let solo = run.run::<A>();
            assert_eq!(finals[l], *solo.parts.y.last().unwrap(), "lane {l}");
            assert_eq!(t, *solo.parts.t.last().unwrap());
            assert_eq!(counts, solo.counts);
        }
    }

    #[test]
    fn every_lane_ends_as_its_solo_run_with_either_arithmetic() {
        lanes_equal_solo_runs::<Separate>();
        lanes_equal_solo_runs::<Fused>();
    }
}
