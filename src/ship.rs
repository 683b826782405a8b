//! A ship whose rudder and propeller are states: a vessel with a
//! manoeuvring model ([`Steered`]: MMG or Abkowitz) and a steering gear and
//! a propeller shaft ([`Actuator`]s) following their [`Command`]s,
//! integrated with the body.
//!
//! The state is a [`ShipState`], `(x, y, phi, u, v, r, delta, n, z)`:
//!
//! ```text
//! (x, y, phi, u, v, r)'  = the vessel's derivative with the model's force at (delta, n)
//! delta' = the steering gear's law for the rudder command   (crate::actuator)
//! n'     = the shaft's law for the propeller command
//! z'     = the heading error, for an autopilot with integral action (else 0)
//! ```
//!
//! [`simulate_ship`] integrates it in stretches over which each actuator's
//! regime is fixed (a lag, at its rate limit, following its command): a
//! regime's end, where the right-hand side has a kink, is located as an
//! event on the dense output, and a schedule's points are stretch ends, so
//! that no step straddles a kink. The stretches are joined into one
//! trajectory; the user's events are carried across them.

use nalgebra::Vector3;

use crate::actuator::{Actuator, Regime};
use crate::command::{Command, ShipState, SHIP_STATE_NAMES};
use crate::error::{Error, Result};
use crate::forces::{Abkowitz, Force, Mmg};
use crate::integrate::{integrate_rhs, Event, OdeSystem, Options, Rhs, Solution, Status};
use crate::mul_add::{MulAdd, Separate};
use crate::state::State;
use crate::vessel::Vessel;

/// A ship's trajectory: times (s) and [`ShipState`]s.
pub type ShipTrajectory = Solution<9>;

/// The most stretches (regime changes and schedule points) one run may
/// take; a run that needs more stops with [`Status::MaxSteps`].
pub const MAX_STRETCHES: usize = 1_000_000;

/// Stretches in a row that may end where they began before a run stops.
const MAX_STALLED: usize = 100;

/// The manoeuvring model a ship's actuators drive: its force reads the
/// rudder angle and the propeller speed from the ship's state.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
// The MMG model is read in place by the right-hand side: not boxed.
#[allow(clippy::large_enum_variant)]
pub enum Steered {
    /// The MMG model: rudder and propeller.
    Mmg(Mmg),
    /// An Abkowitz (Taylor-series) model: the rudder only. Its expansion
    /// holds the propeller where it was when the model was fitted; the
    /// ship's `n` then stays at [`Steered::NOMINAL_PROPELLER`] (the
    /// nominal speed, as a fraction) and enters no force.
    Abkowitz(Abkowitz),
}

impl Steered {
    /// The propeller speed a ship with an Abkowitz model reports: 1, the
    /// nominal speed as a fraction.
    pub const NOMINAL_PROPELLER: f64 = 1.0;

    /// The vessel's manoeuvring model (the only one), if it has one.
    ///
    /// # Errors
    /// [`Error::InvalidArgument`] naming `vessel`: none, or more than one.
    pub fn of(vessel: &Vessel) -> Result<Self> {
        let mut found = vessel.forces().iter().filter_map(Self::from_force);
        let first = found.next().ok_or_else(|| Error::InvalidArgument {
            field: "vessel".into(),
            reason: "has no manoeuvring model (forces::Mmg or forces::Abkowitz)".into(),
        })?;
        if found.next().is_some() {
            return Err(Error::InvalidArgument {
                field: "vessel".into(),
                reason: "has more than one manoeuvring model (MMG, Abkowitz)".into(),
            });
        }
        Ok(first)
    }

    /// `force` as a manoeuvring model, if it is one.
    #[must_use]
    pub fn from_force(force: &Force) -> Option<Self> {
        match force {
            Force::Mmg(m) => Some(Self::Mmg(*m)),
            Force::Abkowitz(m) => Some(Self::Abkowitz(m.clone())),
            _ => None,
        }
    }

    /// The model as a force of a vessel.
    #[must_use]
    pub fn into_force(self) -> Force {
        match self {
            Self::Mmg(m) => m.into(),
            Self::Abkowitz(m) => m.into(),
        }
    }

    /// The model's own rudder angle (rad, positive to starboard).
    #[must_use]
    pub fn delta(&self) -> f64 {
        match self {
            Self::Mmg(m) => m.delta(),
            Self::Abkowitz(m) => m.delta(),
        }
    }

    /// The model's own propeller speed (1/s; an Abkowitz model's:
    /// [`Steered::NOMINAL_PROPELLER`]).
    #[must_use]
    pub fn propeller_speed(&self) -> f64 {
        match self {
            Self::Mmg(m) => crate::forces::Described::parameters(m).n,
            Self::Abkowitz(_) => Self::NOMINAL_PROPELLER,
        }
    }

    /// The ship's length `L` (m) the model is made non-dimensional with.
    #[must_use]
    pub fn length(&self) -> f64 {
        match self {
            Self::Mmg(m) => crate::forces::Described::parameters(m).l,
            Self::Abkowitz(m) => m.length(),
        }
    }

    /// The same model with the rudder at `delta` (rad) and the propeller
    /// at `n` (1/s; not read by an Abkowitz model).
    ///
    /// # Errors
    /// `delta` not finite; an MMG `n` not finite and > 0.
    pub fn with_controls(&self, delta: f64, n: f64) -> Result<Self> {
        Ok(match self {
            Self::Mmg(m) => Self::Mmg(m.with_controls(delta, n)?),
            Self::Abkowitz(m) => Self::Abkowitz(m.with_delta(delta)?),
        })
    }

    /// The force (body axes) at the state through the water `water`, the
    /// rudder at `delta` and the propeller at `n`.
    #[inline]
    #[must_use]
    pub fn force_with_controls(&self, water: &State, delta: f64, n: f64) -> Vector3<f64> {
        match self {
            Self::Mmg(m) => m.force_with_controls(water, delta, n),
            Self::Abkowitz(m) => m.force_with_delta(water, delta),
        }
    }
}

/// A vessel with a manoeuvring model, a steering gear and a propeller shaft.
#[derive(Debug, Clone)]
pub struct Ship {
    /// The vessel without its manoeuvring model: the other forces, the masses.
    vessel: Vessel,
    model: Steered,
    steering: Actuator,
    shaft: Actuator,
    rudder: Command,
    propeller: Command,
}

impl Ship {
    /// `vessel` (with one manoeuvring model, [`Steered`]) whose rudder is
    /// moved by `steering` and whose propeller by `shaft`. The commands
    /// hold the model's rudder angle and propeller speed until others are
    /// given.
    ///
    /// # Errors
    /// No manoeuvring model or more than one; the model's rudder angle or
    /// propeller speed outside the actuator's range.
    pub fn new(vessel: &Vessel, steering: Actuator, shaft: Actuator) -> Result<Self> {
        let model = Steered::of(vessel)?;
        let others = vessel
            .forces()
            .iter()
            .filter(|f| Steered::from_force(f).is_none())
            .cloned();
        let (delta, n) = (model.delta(), model.propeller_speed());
        let ship = Self {
            vessel: vessel.with_forces_replaced(others),
            model,
            steering,
            shaft,
            rudder: Command::Constant(delta),
            propeller: Command::Constant(n),
        };
        ship.with_rudder_command(Command::Constant(delta))?
            .with_propeller_command(Command::Constant(n))
    }

    /// The same ship with the rudder commanded by `command` (rad).
    ///
    /// # Errors
    /// A command known in advance (constant, schedule) outside the steering
    /// gear's range; a command evaluated on the state (autopilot, function)
    /// with a gear that has no time constant (a pure rate limit cannot
    /// follow a command whose slope it does not know).
    pub fn with_rudder_command(mut self, command: Command) -> Result<Self> {
        check_command("rudder", &command, &self.steering)?;
        self.rudder = command;
        Ok(self)
    }

    /// The same ship with the propeller commanded by `command` (1/s).
    ///
    /// # Errors
    /// As [`with_rudder_command`](Self::with_rudder_command) for the shaft,
    /// and an autopilot (it commands rudders).
    pub fn with_propeller_command(mut self, command: Command) -> Result<Self> {
        if matches!(command, Command::Autopilot(_) | Command::ZigZag(_)) {
            return Err(Error::InvalidArgument {
                field: "propeller".into(),
                reason: "an autopilot or the zig-zag logic commands the rudder, not the propeller"
                    .into(),
            });
        }
        check_command("propeller", &command, &self.shaft)?;
        self.propeller = command;
        Ok(self)
    }

    /// The vessel without its manoeuvring model.
    #[must_use]
    pub fn vessel(&self) -> &Vessel {
        &self.vessel
    }
    /// The manoeuvring model (its own rudder angle and propeller speed are
    /// the initial ones of [`state`](Self::state)).
    #[must_use]
    pub fn model(&self) -> &Steered {
        &self.model
    }
    /// The steering gear.
    #[must_use]
    pub fn steering(&self) -> &Actuator {
        &self.steering
    }
    /// The propeller shaft.
    #[must_use]
    pub fn shaft(&self) -> &Actuator {
        &self.shaft
    }
    /// The rudder command.
    #[must_use]
    pub fn rudder_command(&self) -> &Command {
        &self.rudder
    }
    /// The propeller command.
    #[must_use]
    pub fn propeller_command(&self) -> &Command {
        &self.propeller
    }

    /// The ship's state for the body state `body`, the rudder and the
    /// propeller as the manoeuvring model has them, and `z = 0`.
    #[must_use]
    pub fn state(&self, body: &State) -> ShipState {
        let mut s = ShipState::zeros();
        s.fixed_rows_mut::<6>(0).copy_from(body);
        s[6] = self.model.delta();
        s[7] = self.model.propeller_speed();
        s
    }

    /// The derivative of the state, each actuator in the regime its state
    /// and command give (see the [module docs](self)).
    #[must_use]
    pub fn derivative(&self, t: f64, s: &ShipState) -> ShipState {
        self.eval::<Separate>(t, s, None)
    }

    /// The held commands `[delta_c*, n_c*]` at `(t, s)` as a stretch that
    /// starts at `from` sees them ([`Command::value_from`]; `from = t` at a
    /// stretch's start, or outside one).
    #[inline]
    fn commands(&self, from: f64, t: f64, s: &ShipState) -> [f64; 2] {
        [
            self.steering.limited(self.rudder.value_from(from, t, s)),
            self.shaft.limited(self.propeller.value_from(from, t, s)),
        ]
    }

    /// The regimes of both actuators at `(t, s)`.
    fn regimes(&self, t: f64, s: &ShipState) -> [Regime; 2] {
        let [cd, cn] = self.commands(t, t, s);
        [
            self.steering.regime(s[6], cd, self.rudder.slope(t)),
            self.shaft.regime(s[7], cn, self.propeller.slope(t)),
        ]
    }

    /// The derivative; on a stretch `(regimes, from)`, in its actuators'
    /// `regimes` with the commands as the stretch that starts at `from`
    /// sees them.
    #[inline(always)]
    fn eval<A: MulAdd>(
        &self,
        t: f64,
        s: &ShipState,
        stretch: Option<([Regime; 2], f64)>,
    ) -> ShipState {
        let body = State::from(s.fixed_rows::<6>(0));
        // (In a current the model sees the velocity through the water.)
        let water = self.vessel.water_state(t, &body);
        let extra: Vector3<f64> = self.model.force_with_controls(&water, s[6], s[7]);
        let d = self.vessel.derivative_with::<A>(t, &body, &extra);
        let [cd, cn] = self.commands(stretch.map_or(t, |(_, from)| from), t, s);
        let [rd, rn] = stretch.map_or_else(|| self.regimes(t, s), |(r, _)| r);
        let mut out = ShipState::zeros();
        out.fixed_rows_mut::<6>(0).copy_from(&d);
        out[6] = self.steering.speed_in(rd, s[6], cd);
        out[7] = self.shaft.speed_in(rn, s[7], cn);
        out[8] = self.rudder.integrand(t, s);
        out
    }
}

/// Checks `command` against `actuator`: a command known in advance within
/// its range, one evaluated on the state only with a lag.
fn check_command(field: &str, command: &Command, actuator: &Actuator) -> Result<()> {
    match command.range() {
        Some((lo, hi)) => {
            for v in [lo, hi] {
                if !(v.is_finite() && actuator.contains(v)) {
                    return Err(Error::InvalidParameter {
                        field: field.into(),
                        value: v,
                        rule: "must be within the actuator's range [min, max]",
                    });
                }
            }
        }
        None if !actuator.follows_controllers() => {
            return Err(Error::InvalidArgument {
                field: field.into(),
                reason: "a command evaluated on the state needs an actuator with \
                         time_constant > 0 (a pure rate limit cannot follow a command \
                         whose slope it does not know)"
                    .into(),
            })
        }
        None => {}
    }
    Ok(())
}

impl OdeSystem<9> for Ship {
    fn rhs(&self, t: f64, y: &ShipState) -> ShipState {
        self.derivative(t, y)
    }
    fn component_name(&self, i: usize) -> Option<&'static str> {
        SHIP_STATE_NAMES.get(i).copied()
    }
}

/// The ship with its actuators' regimes fixed, from `from` on: what one
/// stretch integrates.
struct Stretch<'a> {
    ship: &'a Ship,
    regimes: [Regime; 2],
    from: f64,
}

impl Rhs<9> for Stretch<'_> {
    #[inline(always)]
    fn eval<A: MulAdd>(&self, t: f64, y: &ShipState) -> ShipState {
        self.ship.eval::<A>(t, y, Some((self.regimes, self.from)))
    }
    fn name(&self, i: usize) -> Option<&'static str> {
        SHIP_STATE_NAMES.get(i).copied()
    }
}

/// Simulates `ship` from `state0` over `t_span` (s, forward) with
/// `options`, locating the roots of `events` (carried across the
/// stretches: a terminal count counts over the whole run). The kinks of
/// the actuators' laws and a schedule's points end stretches (see the
/// [module docs](self)); `t_eval`, if given, is sampled on the joined dense
/// output.
///
/// # Errors
/// A span that does not run forward; a `state0` whose `delta` or `n` is
/// outside its actuator's range; as [`integrate`](crate::integrate()).
///
/// # Example
/// ```
/// use hydrobody::actuator::Actuator;
/// use hydrobody::command::Command;
/// use hydrobody::ship::{simulate_ship, Ship};
/// use hydrobody::ships::{kvlcc2, kvlcc2_service_speed};
/// use hydrobody::{Options, State};
/// let deg = f64::to_radians;
/// let gear = Actuator::steering_gear(deg(35.0), deg(2.32), 0.0)?;
/// let shaft = Actuator::shaft(20.0, 1.0, 0.0)?;
/// let ship = Ship::new(&kvlcc2(1.0)?, gear, shaft)?
///     .with_rudder_command(Command::Constant(deg(35.0)))?;
/// let u = kvlcc2_service_speed(1.0);
/// let s0 = ship.state(&State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]));
/// let run = simulate_ship(&ship, s0, (0.0, 60.0), &Options::rk45(1e-8, 1e-8), &[])?;
/// // The gear reached 35 deg after 35 / 2.32 s (a step end) and held it.
/// assert!(run.t.iter().any(|&t| (t - 35.0 / 2.32).abs() < 1e-9));
/// assert_eq!(run.last().unwrap()[6], deg(35.0));
/// # Ok::<(), hydrobody::Error>(())
/// ```
pub fn simulate_ship(
    ship: &Ship,
    state0: ShipState,
    t_span: (f64, f64),
    options: &Options,
    events: &[Event<'_, 9>],
) -> Result<ShipTrajectory> {
    let (t0, t_end) = t_span;
    if !(t_end > t0) {
        return Err(Error::InvalidArgument {
            field: "t_span".into(),
            reason: format!("({t0}, {t_end}): a ship is simulated forward, t_end > t0"),
        });
    }
    for (i, actuator) in [(6, &ship.steering), (7, &ship.shaft)] {
        if !actuator.contains(state0[i]) {
            return Err(Error::InvalidParameter {
                field: format!("state0[{i}]"),
                value: state0[i],
                rule: "must be within its actuator's range [min, max]",
            });
        }
    }
    crate::integrate::check_options(options, t_span, &state0)?;
    // The ship as it runs: the zig-zag logic flips its rudder command.
    let mut now = ship.clone();
    let mut stretch_options = options.clone();
    stretch_options.t_eval = None;
    stretch_options.dense_output |= options.t_eval.is_some();
    let mut fired = vec![0usize; events.len()];
    let (mut t, mut y) = (t0, state0);
    let mut regimes = ship.regimes(t, &y);
    let mut out: Option<ShipTrajectory> = None;
    let mut stalled = 0;
    for _ in 0..MAX_STRETCHES {
        let ship: &Ship = &now;
        snap(ship, t, &mut y, &regimes);
        let stop = [ship.rudder.next_break(t), ship.propeller.next_break(t)]
            .into_iter()
            .flatten()
            .fold(t_end, f64::min);
        // The user's events with what is left of their terminal counts,
        // then the end of each actuator's regime.
        let mut list: Vec<Event<'_, 9>> = events
            .iter()
            .zip(&fired)
            .map(|(e, &k)| e.borrowed(e.terminal_count().map(|c| c - k)))
            .collect();
        let mut switches = [None; 2];
        let c = ship.commands(t, t, &y);
        let from = t;
        for (a, actuator) in [&ship.steering, &ship.shaft].into_iter().enumerate() {
            let regime = regimes[a];
            if let Some((_, direction)) = actuator.switch(regime, y[6 + a], c[a]) {
                switches[a] = Some(list.len());
                list.push(
                    Event::new(move |t, y: &ShipState| {
                        let c = ship.commands(from, t, y)[a];
                        actuator.switch(regime, y[6 + a], c).map_or(1.0, |s| s.0)
                    })
                    .direction(direction)
                    .terminal(1),
                );
            }
        }
        // The zig-zag's next reversal.
        let reversal = match ship.rudder {
            Command::ZigZag(z) => {
                list.push(
                    Event::new(move |_t, y: &ShipState| z.reversal(y))
                        .direction(crate::integrate::Direction::Rising)
                        .terminal(1),
                );
                Some(list.len() - 1)
            }
            _ => None,
        };
        if let (Some(max), Some(o)) = (options.max_steps, &out) {
            stretch_options.max_steps = Some(max.saturating_sub(o.counts.steps).max(1));
        }
        let mut run = integrate_rhs(
            &Stretch {
                ship,
                regimes,
                from,
            },
            ((t, stop), y),
            &stretch_options,
            &list,
        )?;
        let (t1, y1) = (*run.t.last().unwrap_or(&t), *run.y.last().unwrap_or(&y));
        let fired_now =
            |i: usize| run.status == Status::Event && run.events[i].t.last() == Some(&t1);
        let switched = switches.map(|i| i.is_some_and(fired_now));
        let reversed = reversal.is_some_and(fired_now);
        let mut user_stop = false;
        for ((k, e), rec) in fired.iter_mut().zip(events).zip(&run.events) {
            *k += rec.t.len();
            user_stop |= e.terminal_count().is_some_and(|c| *k >= c);
        }
        run.events.truncate(events.len());
        let status = run.status;
        match &mut out {
            None => out = Some(run),
            Some(o) => o.append(run),
        }
        let out = out.as_mut().expect("set above");
        stalled = if t1 > t { 0 } else { stalled + 1 };
        if stalled > MAX_STALLED {
            out.status = Status::StepTooSmall;
            out.message = format!(
                "the actuators' regimes switched {MAX_STALLED} times at t = {t1} without the \
                 run advancing"
            );
            return Ok(sampled(out.clone(), options));
        }
        let go_on =
            if user_stop || !(status == Status::Success || switched.contains(&true) || reversed) {
                false
            } else if t1 >= t_end {
                out.status = Status::Success;
                out.message = crate::integrate::REACHED_END.into();
                false
            } else {
                true
            };
        if !go_on {
            return Ok(sampled(out.clone(), options));
        }
        (t, y) = (t1, y1);
        let fresh = ship.regimes(t, &y);
        let c = ship.commands(t, t, &y);
        let slopes = [ship.rudder.slope(t), ship.propeller.slope(t)];
        for (a, actuator) in [&ship.steering, &ship.shaft].into_iter().enumerate() {
            regimes[a] = if switched[a] {
                actuator.after_switch(regimes[a], y[6 + a], c[a], slopes[a])
            } else if status == Status::Success {
                // A schedule's point: the command's slope or value changed.
                near_command(actuator, y[6 + a], c[a], slopes[a]).unwrap_or(fresh[a])
            } else {
                regimes[a]
            };
        }
        drop(list);
        if reversed {
            if let Command::ZigZag(z) = now.rudder {
                now.rudder = Command::ZigZag(z.reversed());
            }
            // The command jumped: the gear's regime toward the new side.
            regimes[0] = now.regimes(t, &y)[0];
        }
    }
    let mut out = out.expect("MAX_STRETCHES > 0");
    out.status = Status::MaxSteps;
    out.message = format!(
        "more than {MAX_STRETCHES} stretches (actuator regime changes and schedule points) \
         needed; stopped at t = {t}"
    );
    Ok(sampled(out, options))
}

/// A rate-limited actuator that follows its command at a schedule's point
/// keeps following it (at the new slope, if it can): its state and the
/// command differ there only by rounding.
fn near_command(actuator: &Actuator, x: f64, c: f64, slope: Option<f64>) -> Option<Regime> {
    let close = (c - x).abs() <= 1e-12 * (1.0 + c.abs());
    (close && !actuator.follows_controllers()).then(|| actuator.regime(c, c, slope))
}

/// An actuator that follows its command is put exactly on it.
fn snap(ship: &Ship, t: f64, y: &mut ShipState, regimes: &[Regime; 2]) {
    let c = ship.commands(t, t, y);
    for (a, c) in c.into_iter().enumerate() {
        if matches!(regimes[a], Regime::Following(_)) {
            y[6 + a] = c;
        }
    }
}

/// The joined run at `options.t_eval`, if given (from its dense output).
fn sampled(mut run: ShipTrajectory, options: &Options) -> ShipTrajectory {
    if let Some(times) = &options.t_eval {
        let keep: Vec<(f64, ShipState)> = times
            .iter()
            .filter_map(|&t| Some((t, run.sol(t)?)))
            .collect();
        (run.t, run.y) = keep.into_iter().unzip();
        if !options.dense_output {
            run.dense = None;
        }
    }
    run
}
