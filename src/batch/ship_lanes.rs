//! Ships with actuators ([`Ship`]) advanced together by RK4, one per SIMD
//! lane.
//!
//! A ship's run ([`simulate_ship`](crate::ship::simulate_ship)) is a
//! voyage of stretches, each integrated with the events that end it (an
//! actuator's regime switching, the zig-zag's reversal), each stretch on
//! an RK4 grid of its own from its start. Here every lane sails its own
//! voyage: the stages of a step are computed for all lanes at once, each
//! lane at its own time and with its own step (the hull, propeller and
//! rudder forces of the MMG model and the vessel's accelerations in vector
//! instructions; the actuators' rates lane by lane, from their laws where
//! the stretch fixes them ([`Stretch::laws`]: a held command, no
//! autopilot's integral), otherwise from the commands read on the lane's
//! time and state), and everything else a step does is the
//! scalar loop's own code applied lane by lane (its grid, its counters, its
//! record with the events located on the step's cubic Hermite
//! interpolant). A stretch that ends is handed to the voyage, which plans
//! the next one; the lane goes on with it from its first derivative, as a
//! refilled lane starts a new ship. A lane whose voyage ends takes the
//! block's next ship, so that ships of different spans and stretch counts
//! never leave a group waiting.
//!
//! Each lane therefore ends exactly, bit for bit, where its ship's solo run
//! ends, with the same events and counters. Anything out of the ordinary
//! (bad input, a non-finite state, the step limit, a stretch of no length)
//! leaves the ship to its solo run, which reports it exactly.
//!
//! The loop is compiled in one lane copy only ([`one_width`]: 4 lanes with
//! AVX and FMA, 2 on aarch64): each copy of it adds minutes to a release
//! build, and elsewhere ships run one by one.
//!
//! Dormand-Prince ships run one by one: in lanes (tried on 2026-12-18)
//! they ran no faster, their per-lane step control outweighing the shared
//! stages.

use super::lane_run::{lane, set_lane};
use super::lanes::{one_width, LaneJob, REFILLED_GROUPS};
use crate::actuator::Law;
use crate::command::ShipState;
use crate::forces::mmg::Terms;
use crate::integrate::{
    all_finite, check, rk4_stages_at, steps_hint, Checked, Counts, Finished, Options, Recorder,
    Rhs, Schedule, Segment, StageRhs, Status, REACHED_END,
};
use crate::lanes::{Lanes, Real};
use crate::mul_add::{MulAdd, Separate};
use crate::ship::{Leg, Ship, ShipTrajectory, Stretch, Voyage};
use crate::vessel::Coefficients;

/// One ship's run: the ship (with an MMG model and built-in forces only:
/// [`Ship::lane_terms`]), its initial state, span and options (by RK4).
#[derive(Clone, Copy)]
pub(crate) struct Member<'a> {
    pub ship: &'a Ship,
    pub state0: ShipState,
    pub span: (f64, f64),
    pub options: &'a Options,
}

/// Runs the ships in lanes where this processor has the one lane copy
/// compiled for them ([`one_width`]: 4 lanes with AVX and FMA, 2 on
/// aarch64): for each, its trajectory as
/// [`simulate_ship`](crate::ship::simulate_ship) gives it with no events,
/// or `None` for a ship to be run on its own (every ship, on a processor
/// without that copy).
pub(crate) fn ship_block(members: &[Member<'_>]) -> Vec<Option<ShipTrajectory>> {
    one_width(&Ships(members)).unwrap_or_else(|| members.iter().map(|_| None).collect())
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

/// A ship's voyage in a lane: the voyage, its stretch under way, and that
/// stretch's RK4 run as the scalar loop keeps it (time, grid, counters,
/// record).
struct Sailing<'a, 'o> {
    member: usize,
    voyage: Voyage<'o>,
    leg: Leg,
    c: Checked<9>,
    t: f64,
    schedule: Schedule<'static>,
    record: Recorder<'a, 'static, 9>,
    /// Whether the steps need their interpolant (events, dense output).
    interpolate: bool,
    /// The actuators' laws over the stretch, where they need only the
    /// actuators' own states ([`Stretch::laws`]).
    laws: Option<[Law; 2]>,
    counts: Counts,
}

/// `L` lanes of ships: their vessels' and MMG models' numbers, states and
/// derivatives there (each the first stage of the lane's next step), and
/// each lane's voyage.
struct Fleet<'a, 'o, const L: usize> {
    coef: Coefficients<Lanes<L>>,
    mmg: Terms<Lanes<L>>,
    members: [usize; L],
    y: Y<L>,
    f: Y<L>,
    lanes: [Option<Sailing<'a, 'o>>; L],
}

/// The ships' right-hand side over lanes, each lane on its own stretch
/// (`None`: a lane whose actuators' rates are not wanted, left at zero):
/// the derivative of [`Ship::derivative`], the body's in vector
/// instructions, the actuators' lane by lane.
struct Stages<'s, const L: usize> {
    coef: &'s Coefficients<Lanes<L>>,
    mmg: &'s Terms<Lanes<L>>,
    rates: [Option<Rates<'s>>; L],
}

/// How a lane's actuators' rates are evaluated on its stretch: by their
/// laws, from the lane's rudder angle and propeller speed alone, or by the
/// stretch itself (commands read on the time and state).
enum Rates<'s> {
    Laws([Law; 2]),
    Stretch(Stretch<'s>),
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
        for (l, rates) in self.rates.iter().enumerate() {
            let rates = match rates {
                // (The heading error's rate is 0 where the laws hold.)
                Some(Rates::Laws([d, n])) => [d.rate(y[6].0[l]), n.rate(y[7].0[l]), 0.0],
                Some(Rates::Stretch(stretch)) => stretch.actuator_rates(t.0[l], &lane(y, l)),
                None => continue,
            };
            for (o, r) in out[6..].iter_mut().zip(rates) {
                o.0[l] = r;
            }
        }
        out
    }
}

/// How a lane's step ended its stretch: the status and message, and the
/// time and state the stretch's record finishes with.
type StretchEnd = ((Status, String), f64, ShipState);

/// The voyages of the block's ships over groups of `L` lanes (see the
/// [module docs](self)): the scalar RK4 loop of each stretch
/// ([`rk4::run`](crate::integrate)), its stages in lanes.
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
    let groups = m.div_ceil(L).min(REFILLED_GROUPS);
    let mut fleet: Vec<Fleet<L>> = (0..groups)
        .map(|g| {
            let members = std::array::from_fn(|l| (g * L + l).min(m - 1));
            let (coef, mmg) = gather(&members);
            Fleet {
                coef,
                mmg,
                members,
                y: [Lanes::splat(0.0); 9],
                f: [Lanes::splat(0.0); 9],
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
            // Each lane's step end on its grid, or its ship handed to a
            // solo run (the step limit) and the lane refilled.
            let mut ends: [Option<f64>; L] = [None; L];
            let mut refilled = false;
            for (l, end) in ends.iter_mut().enumerate() {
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
                            set_lane(&mut g.f, l, &f0);
                            g.lanes[l] = Some(sailing);
                        }
                        continue;
                    };
                    if sailing.counts.steps >= sailing.c.max_steps {
                        g.lanes[l] = None;
                        continue;
                    }
                    *end = Some(sailing.schedule.next());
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
            let t = Lanes(std::array::from_fn(|l| {
                g.lanes[l].as_ref().map_or(0.0, |s| s.t)
            }));
            let t_new = Lanes(ends.map(|e| e.unwrap_or(0.0)));
            let h = t_new - t;
            let y_new = {
                let stages = Stages {
                    coef: &g.coef,
                    mmg: &g.mmg,
                    rates: rates(&g.lanes, [true; L]),
                };
                rk4_stages_at::<A, Y<L>>(&stages, t, &g.y, &g.f, h, t_new).0
            };
            // The derivative at the step's end, for the lanes that go on
            // or interpolate (as the scalar loop evaluates it).
            let finite: [bool; L] = std::array::from_fn(|l| all_finite(&lane(&y_new, l)));
            let wanted: [bool; L] = std::array::from_fn(|l| {
                g.lanes[l].as_ref().is_some_and(|s| {
                    finite[l] && (s.interpolate || (s.c.t_end - t_new.0[l]) * s.c.direction > 0.0)
                })
            });
            // Not a closure (`then(|| ..)`): a closure is compiled apart,
            // without the lane copy's target features (AVX, FMA), and its
            // stage would call `fma` in software.
            let f_new = if wanted.contains(&true) {
                let stages = Stages {
                    coef: &g.coef,
                    mmg: &g.mmg,
                    rates: rates(&g.lanes, wanted),
                };
                Some(stages.at::<A>(t_new, &y_new))
            } else {
                None
            };
            for l in 0..L {
                let Some(sailing) = &mut g.lanes[l] else {
                    continue;
                };
                let counts = &mut sailing.counts;
                counts.rhs_evaluations += 3;
                counts.steps += 1;
                if !finite[l] {
                    // The solo run names the culprit.
                    g.lanes[l] = None;
                    continue;
                }
                counts.accepted += 1;
                let (y_l, y1, f_l) = (lane(&g.y, l), lane(&y_new, l), lane(&g.f, l));
                let f1 = match (&f_new, wanted[l]) {
                    (Some(f_new), true) => {
                        counts.rhs_evaluations += 1;
                        lane(f_new, l)
                    }
                    _ => f_l,
                };
                let (t0, t1) = (sailing.t, t_new.0[l]);
                let outcome = if sailing.interpolate {
                    let seg = Segment::Hermite {
                        t_old: t0,
                        h: h.0[l],
                        ends: [y_l, y1, f_l, f1],
                    };
                    sailing.record.step(t1, y1, Some(&seg))
                } else {
                    sailing.record.step(t1, y1, None)
                };
                let end: Option<StretchEnd> = match outcome.end() {
                    // The scalar loop stops before it moves to the step's end.
                    Some(end) => Some((end, t0, y_l)),
                    None => {
                        sailing.t = t1;
                        set_lane(&mut g.y, l, &y1);
                        set_lane(&mut g.f, l, &f1);
                        let done = (sailing.c.t_end - t1) * sailing.c.direction <= 0.0;
                        done.then(|| ((Status::Success, REACHED_END.to_string()), t1, y1))
                    }
                };
                let Some(((status, message), t_fin, y_fin)) = end else {
                    continue;
                };
                // The stretch ended: the voyage takes its run and plans the
                // next, which this lane sails on, or ends.
                let Some(Sailing {
                    member,
                    mut voyage,
                    leg,
                    c,
                    record,
                    counts,
                    ..
                }) = g.lanes[l].take()
                else {
                    unreachable!("the lane's step was taken above")
                };
                let stretch = Finished {
                    parts: record.finish(t_fin, y_fin),
                    status,
                    message,
                    counts,
                    stiffness_detected_at: None,
                }
                .into_solution(c.warnings);
                match voyage.end(leg, stretch) {
                    Some(done) => out[member] = Some(done),
                    None => {
                        if let Some((y0, f0, sailing)) = begin(member, voyage) {
                            set_lane(&mut g.y, l, &y0);
                            set_lane(&mut g.f, l, &f0);
                            g.lanes[l] = Some(sailing);
                        }
                    }
                }
            }
        }
    }
    out
}

/// How the actuators' rates of the stretch under way in each lane where
/// `wanted` are evaluated. (A function, not a closure: it runs at every
/// step, and a closure is compiled apart.)
#[inline(always)]
fn rates<'s, const L: usize>(
    lanes: &'s [Option<Sailing<'_, '_>>; L],
    wanted: [bool; L],
) -> [Option<Rates<'s>>; L] {
    let mut out = [const { None }; L];
    for ((o, s), w) in out.iter_mut().zip(lanes).zip(wanted) {
        if let Some(s) = s.as_ref().filter(|_| w) {
            *o = Some(match s.laws {
                Some(laws) => Rates::Laws(laws),
                None => Rates::Stretch(s.voyage.stretch(&s.leg)),
            });
        }
    }
    out
}

/// The next stretch of ship `j`'s `voyage` in a lane, its record kept with
/// `options` (the voyage's stretch options): its start, first derivative
/// and run, as the scalar RK4 loop starts them; `None` for a stretch left
/// to the solo run (bad options, a failed event, no length).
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
    let record = Recorder::new(
        c.t0,
        &leg.y0,
        c.direction,
        options,
        events,
        false,
        steps_hint(&c),
    )
    .ok()?;
    let stretch = voyage.stretch(&leg);
    let (f0, laws) = (stretch.eval::<A>(c.t0, &leg.y0), stretch.laws());
    let y0 = leg.y0;
    let sailing = Sailing {
        member: j,
        interpolate: record.needs_interpolant(),
        laws,
        schedule: Schedule::new(&c, None),
        t: c.t0,
        record,
        counts: Counts {
            rhs_evaluations: 1,
            ..Counts::default()
        },
        voyage,
        leg,
        c,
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
    /// a lag; and options that differ (step sizes, output times, dense
    /// output).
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
        let dt = [0.05, 0.1, 0.02][i % 3];
        let mut options = Options {
            keep_steps: !i.is_multiple_of(7),
            dense_output: i % 8 == 3,
            ..Options::rk4(dt)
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
