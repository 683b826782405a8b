//! One lane's Dormand-Prince run: the scalar integrator's decisions (the
//! step's stretch to the span's end, the error norm, the controller, the
//! stiffness test, the record) for the member a lane runs, its stages having
//! been computed with the other lanes' ([`dopri_block`](super::vessels::dopri_block)),
//! so that a member in a lane takes exactly the steps of its solo run.
//! Written apart from the lanes that use it, for any state size, so that
//! other lanes (of ships, say) take the same decisions.

use nalgebra::SVector;

use crate::numeric::lanes::Lanes;
use crate::ode::{
    all_finite, error_norm, h_lambda, stretch, too_small, Checked, Controller, Counts, Recorder,
    Segment, Status, Stiffness,
};

/// Lane `l` of lanes of states as one state.
#[inline(always)]
pub(crate) fn lane<const L: usize, const N: usize>(y: &[Lanes<L>; N], l: usize) -> SVector<f64, N> {
    SVector::from_fn(|i, _| y[i].0[l])
}

/// Writes `x` into lane `l` of lanes of states.
#[inline(always)]
pub(crate) fn set_lane<const L: usize, const N: usize>(
    y: &mut [Lanes<L>; N],
    l: usize,
    x: &SVector<f64, N>,
) {
    for i in 0..N {
        y[i].0[l] = x[i];
    }
}

/// A member's Dormand-Prince run in a lane: its time, next step size,
/// controller, stiffness test, counters and record (the scalar loop's,
/// one per lane; `None` without output times or events: the last state
/// only).
pub(crate) struct LaneRun<'a, const N: usize> {
    pub t: f64,
    h: f64,
    /// The largest step, `min(max_step, |t_end - t0|)`.
    h_max: f64,
    control: Controller,
    stiffness: Stiffness,
    pub counts: Counts,
    pub record: Option<Recorder<'a, 'static, N>>,
}

/// The step a lane takes next: its size, its end (the span's end exactly
/// for the last step) and whether it is the last.
#[derive(Clone, Copy)]
pub(crate) struct Planned {
    pub h: f64,
    pub t_end: f64,
    pub last: bool,
}

/// What a lane's step concluded.
pub(crate) enum Taken {
    /// Rejected: the same step again, smaller.
    Rejected,
    /// Accepted; the run goes on.
    Accepted,
    /// Accepted, and the run ends here: at the span's end (`None`) or as
    /// its record says (a terminal event, a failed event, a full record).
    Ended(Option<(Status, String)>),
    /// Something the lanes leave to the member's solo run, which reports
    /// it exactly: a non-finite state or error, or stiffness detected.
    Solo,
}

impl<'a, const N: usize> LaneRun<'a, N> {
    /// A run from `c.t0` whose first step is `h`, after the `evaluations`
    /// its start took ([`dopri_start`](crate::ode::dopri_start)),
    /// checking stiffness every `stiffness_interval` accepted steps.
    pub(crate) fn new(
        c: &Checked<N>,
        h: f64,
        evaluations: usize,
        stiffness_interval: usize,
        record: Option<Recorder<'a, 'static, N>>,
    ) -> Self {
        Self {
            t: c.t0,
            h,
            h_max: c.h_max(),
            control: Controller::new(),
            stiffness: Stiffness::new(stiffness_interval),
            counts: Counts {
                rhs_evaluations: evaluations,
                ..Counts::default()
            },
            record,
        }
    }

    /// The next step (stretched to the span's end when it nearly reaches
    /// it), counted; `None` when the run may take no more (the step limit,
    /// or a step too small to change `t`: left to the solo run).
    #[inline(always)]
    pub(crate) fn plan(&mut self, c: &Checked<N>) -> Option<Planned> {
        if self.counts.steps >= c.max_steps || too_small(self.t, self.h) {
            return None;
        }
        let (h, t_end, last) = stretch(self.t, self.h, c);
        self.h = h;
        self.counts.steps += 1;
        Some(Planned { h, t_end, last })
    }

    /// Judges the planned step `p` from `y` to `y1`, with its sixth stage's
    /// state `y_sti`, its error estimate `err` and its stages `k` (`k[6]`
    /// at `y1`): the scalar loop's decisions, in its order. An accepted
    /// step moves the run to the step's end (the caller moves the lane's
    /// state and first stage).
    #[inline(always)]
    pub(crate) fn judge(
        &mut self,
        c: &Checked<N>,
        p: &Planned,
        (y, y1, y_sti): (&SVector<f64, N>, SVector<f64, N>, &SVector<f64, N>),
        err: &SVector<f64, N>,
        k: impl Fn(usize) -> SVector<f64, N>,
    ) -> Taken {
        self.counts.rhs_evaluations += 6;
        let e = error_norm(c, y, &y1, err);
        let k7 = k(6);
        if !e.is_finite() || !all_finite(&y1) || !all_finite(&k7) {
            return Taken::Solo;
        }
        let (accepted, h_new) = self.control.judge(e, self.h, self.h_max, c.direction);
        if !accepted {
            self.counts.rejected += 1;
            self.h = h_new;
            return Taken::Rejected;
        }
        self.counts.accepted += 1;
        if self.stiffness.advance() {
            let stiff = h_lambda(self.h, &k7, &k(5), &y1, y_sti);
            if self.stiffness.check(stiff) {
                return Taken::Solo;
            }
        }
        let t_end = p.t_end;
        if let Some(record) = &mut self.record {
            let seg = record.needs_segment(t_end).then(|| {
                let k = std::array::from_fn(&k);
                Segment::dormand_prince(self.t, self.h, y, &y1, &k)
            });
            if let Some(end) = record.step(t_end, y1, seg.as_ref()).end() {
                self.t = t_end;
                return Taken::Ended(Some(end));
            }
        }
        self.t = t_end;
        self.h = h_new;
        if p.last {
            Taken::Ended(None)
        } else {
            Taken::Accepted
        }
    }
}
