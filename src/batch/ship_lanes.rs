//! Ships with actuators ([`Ship`]) advanced together, one per SIMD lane.
//!
//! A ship's run ([`simulate_ship`](crate::ship::simulate_ship)) is a
//! voyage of stretches, each integrated by Dormand-Prince with the events
//! that end it (an actuator's regime switching, the zig-zag's reversal).
//! Here every lane sails its own voyage: the stages of a step are computed
//! for all lanes at once, each lane at its own times and with its own step
//! size (the hull, propeller and rudder forces of the MMG model and the
//! vessel's accelerations in vector instructions; the commands and the
//! actuators' laws, which branch on each lane's regime, lane by lane), and
//! everything a step decides is the scalar run's own code applied lane by
//! lane ([`LaneRun`]): the controller, the record with its events located
//! on the step's interpolant. A stretch that ends is handed to the
//! voyage, which plans the next one; the lane goes on with it from its
//! first derivative, as a refilled lane starts a new member. A lane whose
//! voyage ends takes the block's next ship, so trajectories of different
//! step and stretch counts never leave a group waiting.
//!
//! Each lane therefore ends exactly, bit for bit, where its ship's solo run
//! ends, with the same events and counters. Anything out of the ordinary
//! (bad input, a non-finite state or error, a step too small, the step
//! limit, stiffness detected) leaves the ship to its solo run, which
//! reports it exactly.

use super::lane_run::{lane, set_lane, LaneRun, Taken};
use super::lanes::{widest, LaneJob, DOPRI_GROUPS};
use crate::command::ShipState;
use crate::forces::mmg::Terms;
use crate::integrate::{
    check, dopri_stages, dopri_start, Checked, Finished, Options, Recorder, StageRhs, Status,
    REACHED_END,
};
use crate::lanes::{Lanes, Real};
use crate::mul_add::{MulAdd, Separate};
use crate::ship::{Leg, Ship, ShipTrajectory, Stretch, Voyage};
use crate::vessel::Coefficients;

/// One ship's run: the ship (with an MMG model and built-in forces only:
/// [`Ship::lane_terms`]), its initial state, span and options (by
/// Dormand-Prince).
#[derive(Clone, Copy)]
pub(crate) struct Member<'a> {
    pub ship: &'a Ship,
    pub state0: ShipState,
    pub span: (f64, f64),
    pub options: &'a Options,
}

/// Runs the ships in the widest lanes this processor has: for each, its
/// trajectory as [`simulate_ship`](crate::ship::simulate_ship) gives it
/// with no events, or `None` for a ship to be run on its own.
pub(crate) fn ship_block(members: &[Member<'_>]) -> Vec<Option<ShipTrajectory>> {
    widest(&Ships(members))
}

/// A block of ships ([`ship_lanes`]).
struct Ships<'a>(&'a [Member<'a>]);
impl LaneJob for Ships<'_> {
    type Output = Vec<Option<ShipTrajectory>>;
    #[inline(always)]
    fn run<A: MulAdd, const L: usize>(&self) -> Self::Output {
        ship_lanes::<A, L>(self.0)
    }
}

/// Lanes of ship states.
type Y<const L: usize> = [Lanes<L>; 9];

/// A ship's voyage in a lane: the voyage, its stretch under way and that
/// stretch's Dormand-Prince run.
struct Sailing<'a, 'o> {
    member: usize,
    voyage: Voyage<'o>,
    leg: Leg,
    c: Checked<9>,
    run: LaneRun<'a, 9>,
}

/// `L` lanes of ships: their vessels' and MMG models' numbers, states and
/// stages, and each lane's voyage.
struct Fleet<'a, 'o, const L: usize> {
    coef: Coefficients<Lanes<L>>,
    mmg: Terms<Lanes<L>>,
    members: [usize; L],
    y: Y<L>,
    k: [Y<L>; 7],
    lanes: [Option<Sailing<'a, 'o>>; L],
}

/// The ships' right-hand side over lanes, each lane on its own stretch
/// (`None`: an empty lane, left at zero): the derivative of
/// [`Ship::derivative`], the body's in vector instructions, the
/// actuators' lane by lane.
struct Stages<'s, const L: usize> {
    coef: &'s Coefficients<Lanes<L>>,
    mmg: &'s Terms<Lanes<L>>,
    stretches: [Option<Stretch<'s>>; L],
}

impl<const L: usize> StageRhs<Y<L>> for Stages<'_, L> {
    // Out of line in unoptimised builds, as `Coefficients::rhs` (inlined
    // into each stage, its temporaries made the frame overflow the stack).
    #[cfg_attr(not(debug_assertions), inline(always))]
    #[cfg_attr(debug_assertions, inline(never))]
    fn at<A: MulAdd>(&self, t: Lanes<L>, y: &Y<L>) -> Y<L> {
        let nu = [y[3], y[4], y[5]];
        // The vessel's built-in forces plus the MMG model's at the lane's
        // rudder angle and propeller speed (`tau + F`, as the vessel adds
        // the ship's force; `sin delta` as the scalar model forms it).
        let tau = self.coef.tau::<A>(nu);
        let (f, _) = self.mmg.force(nu, y[6].sin_cos::<Separate>(), y[7]);
        let tau = [tau[0] + f[0], tau[1] + f[1], tau[2] + f[2]];
        let body = self
            .coef
            .derivative::<A>(&[y[0], y[1], y[2], y[3], y[4], y[5]], tau);
        let mut out = [Lanes::splat(0.0); 9];
        out[..6].copy_from_slice(&body);
        for (l, stretch) in self.stretches.iter().enumerate() {
            if let Some(stretch) = stretch {
                let rates = stretch.actuator_rates(t.0[l], &lane(y, l));
                for (o, r) in out[6..].iter_mut().zip(rates) {
                    o.0[l] = r;
                }
            }
        }
        out
    }
}

/// The voyages of the block's ships over groups of `L` lanes (see the
/// [module docs](self)).
#[inline(always)]
fn ship_lanes<'m, A: MulAdd, const L: usize>(
    members: &[Member<'m>],
) -> Vec<Option<ShipTrajectory>> {
    let m = members.len();
    let mut out: Vec<Option<ShipTrajectory>> = (0..m).map(|_| None).collect();
    let terms: Vec<_> = members
        .iter()
        .map(|s| s.ship.lane_terms().expect("lane ships have MMG terms"))
        .collect();
    // Each ship's voyage, checked (a bad one is left to its solo run, which
    // reports it), and the options its stretches record with.
    let mut voyages: Vec<Option<Voyage<'m>>> = members
        .iter()
        .map(|s| Voyage::new(s.ship, s.state0, s.span, s.options, &[]).ok())
        .collect();
    let recording: Vec<Option<Options>> = voyages
        .iter()
        .map(|v| v.as_ref().map(|v| v.stretch_options.clone()))
        .collect();
    // A voyage's next stretch in a lane (`None`: left to the solo run).
    let begin = |j: usize, voyage: Voyage<'m>| begin::<A>(j, voyage, recording[j].as_ref()?);
    let gather = |members: &[usize; L]| {
        (
            Coefficients::gather(members.map(|j| terms[j].0)),
            Terms::gather(members.map(|j| terms[j].1)),
        )
    };
    let groups = m.div_ceil(L).min(DOPRI_GROUPS);
    let mut fleet: Vec<Fleet<L>> = (0..groups)
        .map(|g| {
            let members = std::array::from_fn(|l| (g * L + l).min(m - 1));
            let (coef, mmg) = gather(&members);
            Fleet {
                coef,
                mmg,
                members,
                y: [Lanes::splat(0.0); 9],
                k: [[Lanes::splat(0.0); 9]; 7],
                lanes: std::array::from_fn(|_| None),
            }
        })
        .collect();
    // Lanes past the last ship (in the last group) stay empty; a lane is
    // filled with the block's next ship when its own ends.
    let mut next = 0;
    let mut active = groups;
    while active > 0 {
        active = 0;
        for g in &mut fleet {
            let mut plans = [None; L];
            let mut refilled = false;
            for (l, plan) in plans.iter_mut().enumerate() {
                loop {
                    let Some(sailing) = &mut g.lanes[l] else {
                        // The next ship with a voyage to sail.
                        let Some(j) = (next..m).find(|&j| voyages[j].is_some()) else {
                            next = m;
                            break;
                        };
                        next = j + 1;
                        g.members[l] = j;
                        refilled = true;
                        let voyage = voyages[j].take().expect("found above");
                        if let Some((y0, f0, sailing)) = begin(j, voyage) {
                            set_lane(&mut g.y, l, &y0);
                            set_lane(&mut g.k[0], l, &f0);
                            g.lanes[l] = Some(sailing);
                        }
                        continue;
                    };
                    *plan = sailing.run.plan(&sailing.c);
                    if plan.is_none() {
                        g.lanes[l] = None;
                        continue;
                    }
                    break;
                }
            }
            if refilled {
                (g.coef, g.mmg) = gather(&g.members);
            }
            if g.lanes.iter().all(Option::is_none) {
                continue;
            }
            active += 1;
            let h = Lanes(plans.map(|p| p.map_or(0.0, |p| p.h)));
            let times: [Lanes<L>; 5] =
                std::array::from_fn(|i| Lanes(plans.map(|p| p.map_or(0.0, |p| p.times[i]))));
            let (y1, y_sti, err) = {
                let stages = Stages {
                    coef: &g.coef,
                    mmg: &g.mmg,
                    stretches: std::array::from_fn(|l| {
                        let s = g.lanes[l].as_ref().filter(|_| plans[l].is_some())?;
                        Some(s.voyage.stretch(&s.leg))
                    }),
                };
                dopri_stages::<A, Y<L>>(&stages, times, &g.y, h, &mut g.k)
            };
            for (l, plan) in plans.iter().enumerate() {
                let (Some(sailing), Some(plan)) = (&mut g.lanes[l], plan) else {
                    continue;
                };
                let (y, y1_l) = (lane(&g.y, l), lane(&y1, l));
                let stages = (&y, y1_l, &lane(&y_sti, l));
                let k = |i: usize| lane(&g.k[i], l);
                let end = match sailing
                    .run
                    .judge(&sailing.c, plan, stages, &lane(&err, l), k)
                {
                    Taken::Rejected => continue,
                    Taken::Accepted => None,
                    Taken::Ended(end) => {
                        Some(end.unwrap_or_else(|| (Status::Success, REACHED_END.to_string())))
                    }
                    Taken::Solo => {
                        g.lanes[l] = None;
                        continue;
                    }
                };
                let k7 = lane(&g.k[6], l);
                set_lane(&mut g.y, l, &y1_l);
                set_lane(&mut g.k[0], l, &k7);
                let Some((status, message)) = end else {
                    continue;
                };
                // The stretch ended: the voyage takes its run and plans the
                // next, which this lane sails on, or ends.
                let Some(Sailing {
                    member,
                    mut voyage,
                    leg,
                    c,
                    run,
                }) = g.lanes[l].take()
                else {
                    unreachable!("the lane's run was judged above")
                };
                let record = run.record.expect("a ship's stretch is recorded");
                let stretch = Finished {
                    parts: record.finish(run.t, y1_l),
                    status,
                    message,
                    counts: run.counts,
                    stiffness_detected_at: None,
                }
                .into_solution(c.warnings);
                match voyage.end(leg, stretch) {
                    Some(done) => out[member] = Some(done),
                    None => {
                        if let Some((y0, f0, sailing)) = begin(member, voyage) {
                            set_lane(&mut g.y, l, &y0);
                            set_lane(&mut g.k[0], l, &f0);
                            g.lanes[l] = Some(sailing);
                        }
                    }
                }
            }
        }
    }
    out
}

/// The next stretch of ship `j`'s `voyage` in a lane, its record kept with
/// `options` (the voyage's stretch options): its start, first derivative
/// and run; `None` for a stretch left to the solo run.
#[inline(always)]
fn begin<'a, 'o, A: MulAdd>(
    j: usize,
    mut voyage: Voyage<'o>,
    options: &'a Options,
) -> Option<(ShipState, ShipState, Sailing<'a, 'o>)> {
    let (leg, events) = voyage.leg(&[]);
    let c = check::<9>(&voyage.stretch_options, leg.span, leg.y0.as_slice()).ok()?;
    if c.t_end == c.t0 {
        return None;
    }
    let record = Recorder::new(c.t0, &leg.y0, c.direction, options, events, true, 256).ok()?;
    let h_max = c.max_step.min((c.t_end - c.t0).abs());
    let (f0, h, evaluations) = dopri_start::<A, _, 9>(&voyage.stretch(&leg), &leg.y0, &c, h_max);
    let run = LaneRun::new(
        &c,
        h,
        evaluations,
        options.stiffness_check_interval,
        Some(record),
    );
    let y0 = leg.y0;
    let sailing = Sailing {
        member: j,
        voyage,
        leg,
        c,
        run,
    };
    Some((y0, f0, sailing))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuator::Actuator;
    use crate::command::{Autopilot, Command, Interpolation, Schedule, ZigZagLogic};
    use crate::mul_add::Fused;
    use crate::ship::simulate_ship;
    use crate::ships::{kvlcc2, kvlcc2_service_speed};
    use crate::State;

    /// `i`-th of a spread of KVLCC2 models under every kind of command:
    /// turns held at a constant angle, zig-zags, linear and stepped rudder
    /// schedules, autopilots, propeller schedules; gears with and without
    /// a lag; and options that differ (tolerances, output times).
    fn ship(i: usize) -> (Ship, ShipState, (f64, f64), Options) {
        let deg = f64::to_radians;
        let frac = |a: f64| (0.5 + a * i as f64).fract();
        let lag = if i.is_multiple_of(3) {
            0.0
        } else {
            0.3 + frac(0.37)
        };
        let gear = Actuator::steering_gear(deg(35.0), deg(2.32 + 3.0 * frac(0.61)), lag).unwrap();
        let shaft = Actuator::shaft(
            40.0,
            0.5 + frac(0.29),
            if i.is_multiple_of(2) { 0.0 } else { 1.0 },
        )
        .unwrap();
        let mut ship = Ship::new(&kvlcc2(1.0).unwrap(), gear, shaft).unwrap();
        let angle = deg(35.0 * (2.0 * frac(0.754_877_666) - 1.0));
        let rudder = match i % 5 {
            0 => Command::Constant(angle),
            1 => Command::ZigZag(
                ZigZagLogic::new(deg(10.0), deg(10.0), i.is_multiple_of(2)).unwrap(),
            ),
            2 => {
                let interpolation = if i.is_multiple_of(2) {
                    Interpolation::Linear
                } else {
                    Interpolation::Step
                };
                let times = vec![2.0, 7.5 + frac(0.43), 15.0];
                let values = vec![angle, -0.5 * angle, deg(5.0)];
                Command::Schedule(Schedule::new(times, values, interpolation).unwrap())
            }
            3 if lag > 0.0 => {
                Command::Autopilot(Autopilot::new(deg(20.0) * frac(0.3), 2.0, 10.0, 0.01).unwrap())
            }
            _ => Command::Constant(-angle),
        };
        ship = ship.with_rudder_command(rudder).unwrap();
        let n = ship.model().propeller_speed();
        if i % 4 == 1 {
            let propeller = Schedule::new(vec![3.0, 12.0], vec![n, 0.8 * n], Interpolation::Linear);
            ship = ship
                .with_propeller_command(Command::Schedule(propeller.unwrap()))
                .unwrap();
        }
        let u = kvlcc2_service_speed(1.0) * (0.9 + 0.2 * frac(0.43));
        let s0 = ship.state(&State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]));
        let tol = [1e-6, 1e-8, 1e-10][i % 3];
        let mut options = Options {
            keep_steps: !i.is_multiple_of(7),
            ..Options::rk45(tol, tol)
        };
        if i % 6 == 5 {
            options.t_eval = Some(vec![0.0, 1.5, 9.25, 20.0]);
        }
        (ship, s0, (0.0, 20.0 + 10.0 * frac(0.17)), options)
    }

    /// Every ship of the spread in lanes of width `L` with this machine's
    /// arithmetic, against its solo run: the same trajectory, events,
    /// counters, status and message, to the bit.
    fn lanes_equal_solo_runs<const L: usize>(m: usize) {
        let runs: Vec<_> = (0..m).map(ship).collect();
        let members: Vec<Member<'_>> = runs
            .iter()
            .map(|(ship, state0, span, options)| Member {
                ship,
                state0: *state0,
                span: *span,
                options,
            })
            .collect();
        let out = if crate::mul_add::fused_available() {
            ship_lanes::<Fused, L>(&members)
        } else {
            ship_lanes::<Separate, L>(&members)
        };
        assert_eq!(out.len(), m);
        for (j, (got, (ship, s0, span, options))) in out.iter().zip(&runs).enumerate() {
            let solo = simulate_ship(ship, *s0, *span, options, &[]).unwrap();
            let got = got
                .as_ref()
                .unwrap_or_else(|| panic!("ship {j} left its lane"));
            assert_eq!(got.counts, solo.counts, "ship {j}, L = {L}");
            assert!(
                got == &solo,
                "ship {j}, L = {L}: another run than its solo run"
            );
            assert_eq!(solo.status, Status::Success, "ship {j}: {}", solo.message);
        }
    }

    #[test]
    fn every_ship_in_a_lane_sails_as_its_solo_run_at_every_width() {
        lanes_equal_solo_runs::<4>(23);
        lanes_equal_solo_runs::<2>(7);
        lanes_equal_solo_runs::<8>(37);
    }
}
