//! Commands to a ship's actuators: a constant, a schedule in time (steps,
//! ramps, a time series), a heading autopilot evaluated on the state, or
//! any user function of time and state.

use std::sync::Arc;

use crate::error::{finite, non_negative, Result};
pub use crate::numeric::schedule::{Interpolation, Schedule, MAX_SCHEDULE_POINTS};

/// The state of a ship with actuators: `(x, y, phi, u, v, r)` as
/// [`State`](crate::State), then the rudder angle `delta` (rad), the
/// propeller speed `n` (1/s), and `z`, the integral of the heading error
/// (rad s) that an [`Autopilot`] with `ki != 0` reads (0 otherwise).
pub type ShipState = nalgebra::SVector<f64, 9>;

/// The names of the [`ShipState`]'s components, in order.
pub const SHIP_STATE_NAMES: [&str; 9] = ["x", "y", "phi", "u", "v", "r", "delta", "n", "z"];

/// A user's command function `c(t, state)`.
pub type CommandFn = Arc<dyn Fn(f64, &ShipState) -> f64 + Send + Sync>;

/// A heading autopilot (PID with yaw-rate feedback), in the MMG axes (a
/// rudder to starboard, `delta > 0`, turns the ship to starboard, `r > 0`),
/// whose heading reference may turn at a constant `yaw_rate`:
///
/// ```text
/// phi_d(t) = heading + yaw_rate t,  e = wrap(phi_d - phi) in (-pi, pi],  zdot = e,
/// delta_c = kp e + kd (yaw_rate - r) + ki z        (held within the steering gear's range)
/// ```
///
/// `kp` (rad of rudder per rad of heading error), `kd` (s), `ki` (1/s).
/// The integral is the state's `z`; no anti-windup is applied. With
/// `yaw_rate = 0` it holds a course; with `yaw_rate != 0` it holds a
/// steady turn (the reverse spiral's controller).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autopilot {
    /// The heading reference at `t = 0` (rad).
    pub heading: f64,
    /// The rate at which the reference turns (rad/s; 0 to hold a course).
    pub yaw_rate: f64,
    /// Proportional gain.
    pub kp: f64,
    /// Yaw-rate gain (s).
    pub kd: f64,
    /// Integral gain (1/s).
    pub ki: f64,
}

impl Autopilot {
    /// An autopilot holding `heading` (rad) with gains `kp`, `kd` (s), `ki` (1/s).
    ///
    /// # Errors
    /// A non-finite heading, or a gain that is not finite and >= 0.
    pub fn new(heading: f64, kp: f64, kd: f64, ki: f64) -> Result<Self> {
        Ok(Self {
            heading: finite("heading", heading)?,
            yaw_rate: 0.0,
            kp: non_negative("kp", kp)?,
            kd: non_negative("kd", kd)?,
            ki: non_negative("ki", ki)?,
        })
    }

    /// The same autopilot with its reference turning at `yaw_rate` (rad/s).
    ///
    /// # Errors
    /// A non-finite `yaw_rate`.
    pub fn turning(mut self, yaw_rate: f64) -> Result<Self> {
        self.yaw_rate = finite("yaw_rate", yaw_rate)?;
        Ok(self)
    }

    /// The heading error `wrap(heading + yaw_rate t - phi)` (rad, in `(-pi, pi]`).
    #[inline]
    #[must_use]
    pub fn error(&self, t: f64, phi: f64) -> f64 {
        use std::f64::consts::{PI, TAU};
        let e = (self.heading + self.yaw_rate * t - phi).rem_euclid(TAU);
        if e > PI {
            e - TAU
        } else {
            e
        }
    }

    /// The rudder command `kp e + kd (yaw_rate - r) + ki z` (rad), before
    /// the gear's limits.
    #[inline]
    #[must_use]
    pub fn command(&self, t: f64, s: &ShipState) -> f64 {
        self.kp * self.error(t, s[2]) + self.kd * (self.yaw_rate - s[5]) + self.ki * s[8]
    }
}

/// The zig-zag logic as a rudder command: the rudder to `a` (rad) on the
/// side `sign` (+1 starboard), until the heading has gone past `b` (rad)
/// on that side (`sign phi >= b`); then to the other side. The switch is
/// located as an event by [`simulate_ship`](crate::marine::ship::simulate_ship),
/// which flips the side there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ZigZag {
    /// The rudder angle `a` (rad), > 0.
    pub a: f64,
    /// The heading change `b` (rad) at which the rudder is reversed, > 0.
    pub b: f64,
    /// The side the rudder is on: +1 (starboard) or -1 (port).
    pub sign: f64,
}

impl ZigZag {
    /// The `a/b` zig-zag (rad), its first rudder to starboard or to port.
    ///
    /// # Errors
    /// `a` or `b` not finite and > 0.
    pub fn new(a: f64, b: f64, starboard_first: bool) -> Result<Self> {
        Ok(Self {
            a: crate::error::positive("a", a)?,
            b: crate::error::positive("b", b)?,
            sign: if starboard_first { 1.0 } else { -1.0 },
        })
    }

    /// The rudder command on the current side: `sign a` (rad).
    #[inline]
    #[must_use]
    pub fn rudder(&self) -> f64 {
        self.sign * self.a
    }

    /// The function whose rising root is the reversal: `sign phi - b`.
    #[inline]
    #[must_use]
    pub fn reversal(&self, s: &ShipState) -> f64 {
        self.sign * s[2] - self.b
    }

    /// The logic after a reversal: the rudder to the other side.
    #[must_use]
    pub fn reversed(self) -> Self {
        Self {
            sign: -self.sign,
            ..self
        }
    }
}

/// A command to one actuator.
#[derive(Clone)]
pub enum Command {
    /// A constant value.
    Constant(f64),
    /// A time series.
    Schedule(Schedule),
    /// A heading autopilot (rudder only).
    Autopilot(Autopilot),
    /// The zig-zag logic (rudder only): piecewise constant, switched on the
    /// heading.
    ZigZag(ZigZag),
    /// A user function of time and state, evaluated where a run reads the
    /// command: at every right-hand side while its actuator lags behind
    /// it (not while the actuator moves at its speed limit, whose rate does
    /// not read it), and where the actuator's regime is chosen and its
    /// switch located. It must be smooth in the state for the error control
    /// to work.
    Function(CommandFn),
}

impl std::fmt::Debug for Command {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Constant(c) => f.debug_tuple("Constant").field(c).finish(),
            Self::Schedule(s) => f.debug_tuple("Schedule").field(s).finish(),
            Self::Autopilot(a) => f.debug_tuple("Autopilot").field(a).finish(),
            Self::ZigZag(z) => f.debug_tuple("ZigZag").field(z).finish(),
            Self::Function(_) => f.write_str("Function(..)"),
        }
    }
}

impl Command {
    /// The command at `(t, s)`.
    #[inline]
    #[must_use]
    pub fn value(&self, t: f64, s: &ShipState) -> f64 {
        match self {
            Self::Constant(c) => *c,
            Self::Schedule(sc) => sc.value(t),
            Self::Autopilot(a) => a.command(t, s),
            Self::ZigZag(z) => z.rudder(),
            Self::Function(f) => f(t, s),
        }
    }

    /// The command at `(t, s)` as a stretch of a run that starts at
    /// `from <= t` sees it: [`value`](Self::value), except that a stepped
    /// schedule keeps the value it has at `from` up to the stretch's end,
    /// which is at most its next point ([`next_break`](Self::next_break)):
    /// there `value` already gives the next step, which belongs to the next
    /// stretch. (A linear schedule is continuous at its points: `value`.)
    #[inline]
    pub(crate) fn value_from(&self, from: f64, t: f64, s: &ShipState) -> f64 {
        self.held_from(from).unwrap_or_else(|| self.value(t, s))
    }

    /// The value a stretch that starts at `from` sees all along it
    /// ([`value_from`](Self::value_from)), where it is known there: a
    /// constant, the zig-zag's (whose reversal ends the stretch), a stepped
    /// schedule's at `from`; `None` for a command that changes along a
    /// stretch (a linear schedule, an autopilot, a function).
    #[inline]
    pub(crate) fn held_from(&self, from: f64) -> Option<f64> {
        match self {
            Self::Constant(c) => Some(*c),
            Self::ZigZag(z) => Some(z.rudder()),
            Self::Schedule(sc) if sc.interpolation() == Interpolation::Step => Some(sc.value(from)),
            _ => None,
        }
    }

    /// The command's slope at `t`, when it is known in advance (`None` for
    /// one evaluated on the state).
    #[must_use]
    pub fn slope(&self, t: f64) -> Option<f64> {
        match self {
            Self::Constant(_) | Self::ZigZag(_) => Some(0.0),
            Self::Schedule(sc) => Some(sc.slope(t)),
            Self::Autopilot(_) | Self::Function(_) => None,
        }
    }

    /// The next time after `t` at which the command jumps or bends.
    #[must_use]
    pub fn next_break(&self, t: f64) -> Option<f64> {
        match self {
            Self::Schedule(sc) => sc.next_break(t),
            _ => None,
        }
    }

    /// The contribution to `zdot`: the heading error of an autopilot.
    #[inline]
    pub(crate) fn integrand(&self, t: f64, s: &ShipState) -> f64 {
        match self {
            Self::Autopilot(a) if self.integrates() => a.error(t, s[2]),
            _ => 0.0,
        }
    }

    /// Whether [`integrand`](Self::integrand) can be other than 0 (an
    /// autopilot with integral action).
    #[inline]
    pub(crate) fn integrates(&self) -> bool {
        matches!(self, Self::Autopilot(a) if a.ki != 0.0)
    }

    /// The least and the greatest value of a command known in advance.
    pub(crate) fn range(&self) -> Option<(f64, f64)> {
        match self {
            Self::Constant(c) => Some((*c, *c)),
            Self::ZigZag(z) => Some((-z.a, z.a)),
            Self::Schedule(s) => Some(s.range()),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 10/5 zig-zag puts the rudder at +10 deg (starboard first) or -10
    /// deg, each held as the command all along a leg, and a reversal puts
    /// it on the other side; its reversal function is 0 at 5 deg of heading
    /// change toward that side.
    #[test]
    fn a_zigzag_holds_its_rudder_on_one_side_until_reversed() {
        let deg = f64::to_radians;
        let starboard = ZigZag::new(deg(10.0), deg(5.0), true).unwrap();
        let port = ZigZag::new(deg(10.0), deg(5.0), false).unwrap();
        assert_eq!([starboard.rudder(), port.rudder()], [deg(10.0), -deg(10.0)]);
        assert_eq!(starboard.reversed().rudder(), -deg(10.0));
        let (c, s) = (Command::ZigZag(port), ShipState::zeros());
        assert_eq!(
            [c.value(3.0, &s), c.held_from(1.0).unwrap()],
            [-deg(10.0); 2]
        );
        let mut turned = ShipState::zeros();
        turned[2] = -deg(5.0);
        assert_eq!(port.reversal(&turned), 0.0);
        assert!(starboard.reversal(&turned) < 0.0);
    }

    #[test]
    fn a_linear_schedule_interpolates_and_holds_its_ends() {
        let s = Schedule::new(
            vec![1.0, 3.0, 4.0],
            vec![0.0, 2.0, -1.0],
            Interpolation::Linear,
        )
        .unwrap();
        assert_eq!(s.value(0.0), 0.0);
        assert_eq!(s.value(2.0), 1.0);
        assert_eq!(s.value(3.5), 0.5);
        assert_eq!(s.value(9.0), -1.0);
        assert_eq!(s.slope(0.5), 0.0);
        assert_eq!(s.slope(1.0), 1.0);
        assert_eq!(s.slope(3.0), -3.0);
        assert_eq!(s.slope(4.0), 0.0);
        assert_eq!(s.next_break(0.0), Some(1.0));
        assert_eq!(s.next_break(1.0), Some(3.0));
        assert_eq!(s.next_break(4.0), None);
        assert_eq!(s.range(), (-1.0, 2.0));
    }

    #[test]
    fn a_step_schedule_holds_each_value() {
        let s = Schedule::new(vec![0.0, 10.0], vec![0.3, -0.3], Interpolation::Step).unwrap();
        assert_eq!(s.value(9.999), 0.3);
        assert_eq!(s.value(10.0), -0.3);
        assert_eq!(s.slope(5.0), 0.0);
        // A stretch from 2 s to the step at 10 s sees 0.3 up to its end;
        // the next stretch, from 10 s, sees -0.3.
        let c = Command::Schedule(s);
        let y = ShipState::zeros();
        assert_eq!(c.value_from(2.0, 10.0, &y), 0.3);
        assert_eq!(c.value_from(10.0, 10.0, &y), -0.3);
        // A ramp is continuous at its points: its value at t.
        let ramp = Command::Schedule(Schedule::ramp(0.0, 0.0, 1.0, 0.5).unwrap());
        assert_eq!(ramp.value_from(0.0, 1.0, &y), 0.5);
    }

    #[test]
    fn a_ramp_reaches_its_value_in_distance_over_rate() {
        let s = Schedule::ramp(2.0, 0.0, 0.6, 0.04).unwrap();
        assert_eq!(s.times(), &[2.0, 17.0]);
        assert!((s.value(9.5) - 0.3).abs() < 1e-15);
        assert_eq!(Schedule::ramp(2.0, 0.5, 0.5, 1.0).unwrap().value(0.0), 0.5);
        // From 0.2 down to -0.4 at 0.04 /s: 15 s, whatever the signs.
        let down = Schedule::ramp(1.0, 0.2, -0.4, 0.04).unwrap();
        assert_eq!(down.times(), &[1.0, 16.0]);
        assert_eq!(down.values(), &[0.2, -0.4]);
        assert_eq!(down.interpolation(), Interpolation::Linear);
    }

    #[test]
    fn only_an_autopilot_with_integral_action_integrates_its_error() {
        let mut s = ShipState::zeros();
        s[2] = -0.2;
        let pi = Command::Autopilot(Autopilot::new(0.1, 1.0, 0.0, 0.5).unwrap());
        let p = Command::Autopilot(Autopilot::new(0.1, 1.0, 0.0, 0.0).unwrap());
        assert!((pi.integrand(0.0, &s) - 0.3).abs() < 1e-15);
        assert_eq!(p.integrand(0.0, &s), 0.0);
        assert_eq!(Command::Constant(1.0).integrand(0.0, &s), 0.0);
        assert_eq!(format!("{:?}", Command::Constant(1.0)), "Constant(1.0)");
        assert_eq!(
            format!("{:?}", Command::Function(Arc::new(|_, _| 0.0))),
            "Function(..)"
        );
        assert!(format!("{pi:?}").starts_with("Autopilot(Autopilot {"));
    }

    #[test]
    fn bad_schedules_are_refused_by_name() {
        let field = |r: Result<Schedule>| r.unwrap_err().field().map(str::to_owned);
        let lin = Interpolation::Linear;
        assert_eq!(
            field(Schedule::new(vec![], vec![], lin)).as_deref(),
            Some("times")
        );
        assert_eq!(
            field(Schedule::new(vec![0.0], vec![], lin)).as_deref(),
            Some("values")
        );
        assert_eq!(
            field(Schedule::new(vec![0.0, 0.0], vec![1.0, 2.0], lin)).as_deref(),
            Some("times[1]")
        );
        assert_eq!(
            field(Schedule::new(vec![0.0, f64::NAN], vec![1.0, 2.0], lin)).as_deref(),
            Some("times[1]")
        );
        assert_eq!(
            field(Schedule::ramp(0.0, 0.0, 1.0, 0.0)).as_deref(),
            Some("rate")
        );
        assert_eq!(
            Autopilot::new(0.0, -1.0, 0.0, 0.0).unwrap_err().field(),
            Some("kp")
        );
    }

    #[test]
    fn the_autopilot_steers_toward_its_heading_the_short_way() {
        let a = Autopilot::new(0.1, 2.0, 10.0, 0.5).unwrap();
        let mut s = ShipState::zeros();
        // Heading 0, wanted 0.1: rudder to starboard, 2 * 0.1.
        assert!((a.command(0.0, &s) - 0.2).abs() < 1e-15);
        // Turning to starboard at r = 0.01: the yaw-rate feedback eases it.
        s[5] = 0.01;
        assert!((a.command(0.0, &s) - (0.2 - 0.1)).abs() < 1e-15);
        s[8] = 0.4;
        assert!((a.command(0.0, &s) - (0.1 + 0.2)).abs() < 1e-15);
        // 350 deg from a wanted 10 deg: 20 deg to starboard, not 340 to port.
        let a = Autopilot::new(10f64.to_radians(), 1.0, 0.0, 0.0).unwrap();
        assert!((a.error(0.0, 350f64.to_radians()) - 20f64.to_radians()).abs() < 1e-12);
        assert!((a.error(0.0, 10f64.to_radians() + 7.0 * std::f64::consts::TAU)).abs() < 1e-12);
        assert_eq!(
            Autopilot::new(0.0, 1.0, 0.0, 0.0)
                .unwrap()
                .error(0.0, std::f64::consts::PI),
            std::f64::consts::PI
        );
        // A turning reference: at t = 10 s and 0.01 rad/s it is 0.1 rad
        // ahead; on it at r = 0.01, only the integral acts.
        let a = Autopilot::new(0.0, 2.0, 10.0, 0.5)
            .unwrap()
            .turning(0.01)
            .unwrap();
        let mut s = ShipState::zeros();
        s[2] = 0.1;
        s[5] = 0.01;
        s[8] = 0.4;
        assert!(a.error(10.0, 0.1).abs() < 1e-15);
        assert!((a.command(10.0, &s) - 0.2).abs() < 1e-15);
        // Turning slower than the reference: the yaw-rate term adds rudder.
        s[5] = 0.0;
        assert!((a.command(10.0, &s) - 0.3).abs() < 1e-15);
        assert_eq!(a.turning(f64::NAN).unwrap_err().field(), Some("yaw_rate"));
    }
}
