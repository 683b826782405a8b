//! Many trajectories stepped together in SIMD lanes, each lane bit for bit
//! its solo run: [`vessels`] for vessels (RK4 and Dormand-Prince), [`ships`]
//! for MMG ships with their actuators, both over [`lane_run`]'s per-lane
//! step control. The lane type itself ([`Lanes`](crate::numeric::lanes::Lanes))
//! is a numeric type and lives below, in `numeric`.

pub(crate) mod lane_run;
pub(crate) mod ships;
pub(crate) mod vessels;

/// Each lane's next plan, for a group of `L` lanes `g`: a lane whose run
/// has no next step (`plan` gives `None`) is emptied, and an empty lane is
/// refilled (`refill` starts the next member in it, or gives `false` when
/// none is left), until every lane has a plan or stays empty. Returns the
/// plans and whether any lane was refilled (the group's coefficients are
/// gathered again then).
#[inline(always)]
pub(crate) fn plan_lanes<G, R, P: Copy, const L: usize>(
    g: &mut G,
    lane: impl Fn(&mut G, usize) -> &mut Option<R>,
    mut refill: impl FnMut(&mut G, usize) -> bool,
    mut plan: impl FnMut(&mut R) -> Option<P>,
) -> ([Option<P>; L], bool) {
    let mut plans = [None; L];
    let mut refilled = false;
    for (l, next) in plans.iter_mut().enumerate() {
        loop {
            let Some(run) = lane(g, l) else {
                if !refill(g, l) {
                    break;
                }
                refilled = true;
                continue;
            };
            *next = plan(run);
            if next.is_none() {
                *lane(g, l) = None;
                continue;
            }
            break;
        }
    }
    (plans, refilled)
}
