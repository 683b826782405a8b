//! Actuators with dynamics: a steering gear moving the rudder and a
//! propeller shaft changing its speed, each following its command within
//! its limits, at a bounded rate, with an optional first-order lag.
//!
//! An actuator at `x` with the command `c` first holds the command within
//! its range, `c* = clamp(c, min, max)`, then moves as
//!
//! ```text
//! T > 0:  xdot = clamp((c* - x) / T, -rate, rate)      (a lag whose speed is limited)
//! T = 0:  xdot = rate sign(c* - x)  until x = c*,       (a pure rate limit, the
//!         then x follows c* (at most at `rate`)          ITTC trials' steering gear)
//! ```
//!
//! Both laws have kinks: where a lag's speed stops being limited
//! (`|c* - x| = rate T`), and where a rate-limited actuator reaches its
//! command. [`simulate_ship`](crate::marine::ship::simulate_ship) locates each as
//! an event on the dense output and starts a new integration there, so no
//! step straddles one.

use crate::error::{positive, Error, Result};
use crate::ode::Direction;

/// An actuator: range `[min, max]`, speed limit `rate` (units of the
/// actuated quantity per second), time constant `time_constant` (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    min: f64,
    max: f64,
    rate: f64,
    time_constant: f64,
}

/// How an actuator moves over one stretch of integration: fixed at the
/// stretch's start, so that the right-hand side is smooth within it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Regime {
    /// `T > 0`, `|c* - x| <= rate T`: `xdot = (c* - x) / T`.
    Lag,
    /// `xdot = sign rate` (`sign` = +-1): a lag at its speed limit, or a
    /// rate-limited actuator on its way to the command.
    AtRate(f64),
    /// `T = 0` and `x = c*`: `xdot = dc*/dt`, the command's known slope.
    Following(f64),
}

/// An actuator's rate law over a stretch, once its regime and, for a lag,
/// its held command are known: what the rate is as a function of `x` alone.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Law {
    /// `xdot = k` (per second): at the speed limit, or following a command
    /// of known slope.
    Fixed(f64),
    /// `xdot = (c* - x) / T`: a lag toward the held command `c*`.
    Lag { command: f64, time_constant: f64 },
}

impl Law {
    /// The rate `xdot` at `x`.
    #[inline(always)]
    pub(crate) fn rate(self, x: f64) -> f64 {
        match self {
            Self::Fixed(k) => k,
            Self::Lag {
                command,
                time_constant,
            } => (command - x) / time_constant,
        }
    }
}

impl Actuator {
    /// An actuator over `[min, max]` moving at most at `rate` with the time
    /// constant `time_constant` (s; 0 for a pure rate limit).
    ///
    /// # Errors
    /// `min`, `max` not finite or `min >= max`; `rate` not > 0 (it may be
    /// `inf` when `time_constant > 0`: a plain first-order lag);
    /// `time_constant` not finite and >= 0.
    pub fn new(min: f64, max: f64, rate: f64, time_constant: f64) -> Result<Self> {
        crate::error::finite("min", min)?;
        crate::error::finite("max", max)?;
        if !(min < max) {
            return Err(Error::InvalidParameter {
                field: "max".into(),
                value: max,
                rule: "must be > min (the actuator's range)",
            });
        }
        let time_constant = crate::error::non_negative("time_constant", time_constant)?;
        let unlimited_lag = rate == f64::INFINITY && time_constant > 0.0;
        if !unlimited_lag {
            positive("rate", rate).map_err(|_| Error::InvalidParameter {
                field: "rate".into(),
                value: rate,
                rule: "must be > 0, and finite unless time_constant > 0",
            })?;
        }
        Ok(Self {
            min,
            max,
            rate,
            time_constant,
        })
    }

    /// A steering gear: rudder angles within `+-max_angle` (rad, in
    /// `(0, pi/2]`), moved at most at `rate` (rad/s), with the time
    /// constant `time_constant` (s; 0 for the trials' pure rate limit).
    /// IMO/ITTC trials assume 35 deg and at least 2.32 deg/s.
    ///
    /// # Errors
    /// As [`Actuator::new`], and `max_angle` not in `(0, pi/2]`.
    pub fn steering_gear(max_angle: f64, rate: f64, time_constant: f64) -> Result<Self> {
        if !(max_angle > 0.0 && max_angle <= std::f64::consts::FRAC_PI_2) {
            return Err(Error::InvalidParameter {
                field: "max_angle".into(),
                value: max_angle,
                rule: "must be in (0, pi/2] rad",
            });
        }
        Self::new(-max_angle, max_angle, rate, time_constant)
    }

    /// A propeller shaft: speeds within `[0, max_speed]` (1/s), changed at
    /// most at `rate` (1/s^2), with the time constant `time_constant` (s).
    ///
    /// # Errors
    /// As [`Actuator::new`], and `max_speed` not finite and > 0.
    pub fn shaft(max_speed: f64, rate: f64, time_constant: f64) -> Result<Self> {
        Self::new(0.0, positive("max_speed", max_speed)?, rate, time_constant)
    }

    /// The lower end of the range.
    #[must_use]
    pub fn min(&self) -> f64 {
        self.min
    }
    /// The upper end of the range.
    #[must_use]
    pub fn max(&self) -> f64 {
        self.max
    }
    /// The speed limit (per second; `inf` for an unlimited lag).
    #[must_use]
    pub fn rate(&self) -> f64 {
        self.rate
    }
    /// The time constant (s; 0 for a pure rate limit).
    #[must_use]
    pub fn time_constant(&self) -> f64 {
        self.time_constant
    }

    /// The command held within the range, `c* = clamp(c, min, max)`.
    #[inline]
    #[must_use]
    pub fn limited(&self, command: f64) -> f64 {
        command.clamp(self.min, self.max)
    }

    /// Whether `x` is within the range.
    #[must_use]
    pub fn contains(&self, x: f64) -> bool {
        (self.min..=self.max).contains(&x)
    }

    /// The rate `xdot` the law gives at `x` for the held command `c` whose
    /// slope is `slope` (`None`: unknown, a command from a controller).
    #[inline]
    #[must_use]
    pub fn speed(&self, x: f64, c: f64, slope: Option<f64>) -> f64 {
        self.law(self.regime(x, c, slope), c).rate(x)
    }

    /// The law of `regime` with the held command `c` (read only by a lag):
    /// `xdot = (c* - x) / T` in a lag, `sign rate` at the speed limit,
    /// the command's slope when following it.
    #[inline]
    pub(crate) fn law(&self, regime: Regime, c: f64) -> Law {
        match regime {
            Regime::Lag => Law::Lag {
                command: c,
                time_constant: self.time_constant,
            },
            Regime::AtRate(sign) => Law::Fixed(sign * self.rate),
            Regime::Following(slope) => Law::Fixed(slope),
        }
    }

    /// The law of `regime` for the command `read` gives, held within the
    /// range: `read` is called only where the law reads the command (a
    /// lag), and where it fails there, so does this (a read that cannot
    /// fail has the error type [`Infallible`](std::convert::Infallible)).
    #[inline(always)]
    pub(crate) fn law_read<E>(
        &self,
        regime: Regime,
        read: impl FnOnce() -> std::result::Result<f64, E>,
    ) -> std::result::Result<Law, E> {
        let c = match regime {
            Regime::Lag => self.limited(read()?),
            Regime::AtRate(_) | Regime::Following(_) => 0.0,
        };
        Ok(self.law(regime, c))
    }

    /// The regime at `x` for the held command `c` (slope `slope`, if known).
    pub(crate) fn regime(&self, x: f64, c: f64, slope: Option<f64>) -> Regime {
        let e = c - x;
        if self.time_constant > 0.0 {
            if e.abs() <= self.rate * self.time_constant {
                Regime::Lag
            } else {
                Regime::AtRate(e.signum())
            }
        } else if e == 0.0 {
            match slope {
                Some(s) if s.abs() <= self.rate => Regime::Following(s),
                Some(s) => Regime::AtRate(s.signum()),
                None => Regime::Following(0.0),
            }
        } else {
            Regime::AtRate(e.signum())
        }
    }

    /// The regime after the switch of `regime` was located: a lag leaves
    /// or reaches its speed limit; a rate-limited actuator reaches its
    /// command, which it follows from then on.
    pub(crate) fn after_switch(
        &self,
        regime: Regime,
        x: f64,
        c: f64,
        slope: Option<f64>,
    ) -> Regime {
        match regime {
            Regime::Lag => Regime::AtRate((c - x).signum()),
            // At the command: a lag's regime there is the lag, a rate
            // limit's is to follow the command.
            _ => self.regime(c, c, slope),
        }
    }

    /// The function whose root is where `regime` ends, and the direction
    /// in which it crosses zero there (`None`: the regime lasts):
    /// `|c* - x| - rate T` rising for a lag; `sign (c* - x) - rate T`
    /// falling for a lag at its limit `sign rate`; `c* - x` toward zero for
    /// a rate-limited actuator on its way (`sign` is +-1, never 0). The
    /// direction keeps a root located a few ulp early from being found
    /// again at the start of the next regime.
    ///
    /// At its limit the gap is signed, not `|c* - x|`: an actuator that
    /// moved past `c* - sign rate T` in a long step and on past the command
    /// would have `|c* - x| - rate T` positive at both ends of the step, a
    /// root no scan can find (the gear then ran on at its rate past its
    /// command). The signed gap only falls while the regime lasts.
    #[inline]
    pub(crate) fn switch(&self, regime: Regime, x: f64, c: f64) -> Option<(f64, Direction)> {
        let direction = self.switch_direction(regime)?;
        let gap = match regime {
            Regime::Lag => (c - x).abs() - self.rate * self.time_constant,
            Regime::AtRate(sign) if self.time_constant > 0.0 => {
                sign * (c - x) - self.rate * self.time_constant
            }
            _ => c - x,
        };
        Some((gap, direction))
    }

    /// The direction of [`switch`](Self::switch) alone: whether `regime`
    /// ends, and how its function crosses zero there (what a stretch's
    /// event is made of, before any state is known).
    #[inline]
    pub(crate) fn switch_direction(&self, regime: Regime) -> Option<Direction> {
        match regime {
            Regime::Following(_) => None,
            Regime::Lag => self.rate.is_finite().then_some(Direction::Rising),
            Regime::AtRate(_) if self.time_constant > 0.0 => Some(Direction::Falling),
            Regime::AtRate(sign) if sign.is_sign_positive() => Some(Direction::Falling),
            Regime::AtRate(_) => Some(Direction::Rising),
        }
    }

    /// Whether the law can follow a command from a controller (whose slope
    /// is unknown): only with a lag (`T > 0`).
    #[must_use]
    pub fn follows_controllers(&self) -> bool {
        self.time_constant > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A law reads its command only in a lag, and holds it within the
    /// range there; a command it cannot read (`Err`) leaves no law.
    #[test]
    fn a_law_reads_its_command_only_in_a_lag_held_in_range() {
        let a = Actuator::new(-1.0, 1.0, 0.5, 2.0).unwrap();
        let calls = std::cell::Cell::new(0);
        let read = |c: std::result::Result<f64, &'static str>| {
            let calls = &calls;
            move || {
                calls.set(calls.get() + 1);
                c
            }
        };
        assert_eq!(
            a.law_read(Regime::AtRate(-1.0), read(Err("unread"))),
            Ok(Law::Fixed(-0.5))
        );
        assert_eq!(
            a.law_read(Regime::Following(0.25), read(Err("unread"))),
            Ok(Law::Fixed(0.25))
        );
        assert_eq!(calls.get(), 0);
        let lag = |command| {
            Ok(Law::Lag {
                command,
                time_constant: 2.0,
            })
        };
        assert_eq!(a.law_read(Regime::Lag, read(Ok(3.0))), lag(1.0));
        assert_eq!(a.law_read(Regime::Lag, read(Ok(-0.25))), lag(-0.25));
        assert_eq!(a.law_read(Regime::Lag, read(Err("moves"))), Err("moves"));
        assert_eq!(calls.get(), 3);
    }

    #[test]
    fn a_lag_is_limited_by_its_rate_and_otherwise_linear() {
        let a = Actuator::new(-1.0, 1.0, 0.5, 2.0).unwrap();
        // Within rate T = 1 of the command: (c - x) / T.
        assert_eq!(a.speed(0.0, 0.8, None), 0.4);
        assert_eq!(a.speed(0.0, -0.8, None), -0.4);
        // Away from 0: the gap to the command, (0.75 - 0.25) / 2 and
        // (-0.75 + 0.25) / 2 (not the sum: the mutation run's timeout).
        assert_eq!(a.speed(0.25, 0.75, None), 0.25);
        assert_eq!(a.speed(-0.25, -0.75, None), -0.25);
        // Beyond it: the rate.
        assert_eq!(a.speed(-0.9, 0.9, None), 0.5);
        assert_eq!(a.speed(0.9, -0.9, None), -0.5);
        // The command is held within the range first.
        assert_eq!(a.limited(3.0), 1.0);
        assert_eq!(a.limited(-3.0), -1.0);
        assert_eq!(
            a.switch(Regime::Lag, 0.0, 0.8),
            Some((0.8 - 1.0, Direction::Rising))
        );
        // The gap, not the sum, away from 0: |0.75 - 0.25| - rate T.
        assert_eq!(
            a.switch(Regime::Lag, 0.25, 0.75),
            Some((0.5 - 1.0, Direction::Rising))
        );
        assert_eq!(
            a.switch(Regime::AtRate(1.0), -0.9, 0.9),
            Some((1.8 - 1.0, Direction::Falling))
        );
        // Past its command the gap at the limit is negative (the regime is
        // over), on either side: not |c - x| - rate T, positive again.
        assert_eq!(
            a.switch(Regime::AtRate(1.0), 0.9, -0.9),
            Some((-1.8 - 1.0, Direction::Falling))
        );
        assert_eq!(
            a.switch(Regime::AtRate(-1.0), -0.9, 0.9),
            Some((-1.8 - 1.0, Direction::Falling))
        );
        assert_eq!(
            a.switch(Regime::AtRate(-1.0), 0.9, -0.9),
            Some((1.8 - 1.0, Direction::Falling))
        );
    }

    #[test]
    fn a_rate_limit_moves_at_its_rate_and_then_follows() {
        let a = Actuator::steering_gear(0.6, 0.04, 0.0).unwrap();
        assert_eq!(a.regime(0.0, 0.5, Some(0.0)), Regime::AtRate(1.0));
        assert_eq!(a.speed(0.0, -0.5, Some(0.0)), -0.04);
        assert_eq!(a.regime(0.5, 0.5, Some(0.01)), Regime::Following(0.01));
        // A command moving faster than the gear leaves it behind.
        assert_eq!(a.regime(0.5, 0.5, Some(-0.1)), Regime::AtRate(-1.0));
        assert_eq!(
            a.switch(Regime::AtRate(1.0), 0.1, 0.5),
            Some((0.4, Direction::Falling))
        );
        assert_eq!(
            a.switch(Regime::AtRate(-1.0), 0.1, -0.5),
            Some((-0.6, Direction::Rising))
        );
        assert_eq!(a.switch(Regime::Following(0.0), 0.5, 0.5), None);
        assert_eq!(
            a.after_switch(Regime::AtRate(1.0), 0.5, 0.5, Some(0.0)),
            Regime::Following(0.0)
        );
        assert!(!a.follows_controllers());
    }

    #[test]
    fn an_unlimited_lag_has_no_switch() {
        let a = Actuator::shaft(20.0, f64::INFINITY, 3.0).unwrap();
        assert_eq!(a.regime(0.0, 20.0, None), Regime::Lag);
        assert_eq!(a.switch(Regime::Lag, 0.0, 20.0), None);
        assert!(a.follows_controllers());
        let a = Actuator::new(0.0, 1.0, 1.0, 1.0).unwrap();
        assert_eq!(
            a.after_switch(Regime::Lag, 0.0, 1.0, None),
            Regime::AtRate(1.0)
        );
        assert_eq!(
            a.after_switch(Regime::AtRate(1.0), 0.0, 1.0, None),
            Regime::Lag
        );
    }

    #[test]
    fn an_actuator_gives_back_what_it_was_built_from() {
        let a = Actuator::new(-0.5, 2.0, 0.25, 3.0).unwrap();
        assert_eq!(
            (a.min(), a.max(), a.rate(), a.time_constant()),
            (-0.5, 2.0, 0.25, 3.0)
        );
        let g = Actuator::steering_gear(std::f64::consts::FRAC_PI_2, 0.1, 0.0).unwrap();
        assert_eq!(
            (g.min(), g.max()),
            (-std::f64::consts::FRAC_PI_2, std::f64::consts::FRAC_PI_2)
        );
        let s = Actuator::shaft(12.0, 0.5, 1.0).unwrap();
        assert_eq!((s.min(), s.max()), (0.0, 12.0));
        assert!(a.contains(-0.5) && a.contains(2.0) && !a.contains(2.0 + 1e-12));
    }

    #[test]
    fn bad_actuators_are_refused_by_name() {
        let field = |r: Result<Actuator>| r.unwrap_err().field().map(str::to_owned);
        assert_eq!(
            field(Actuator::new(1.0, 1.0, 1.0, 0.0)).as_deref(),
            Some("max")
        );
        assert_eq!(
            field(Actuator::new(f64::NAN, 1.0, 1.0, 0.0)).as_deref(),
            Some("min")
        );
        assert_eq!(
            field(Actuator::new(0.0, 1.0, f64::INFINITY, 0.0)).as_deref(),
            Some("rate")
        );
        assert_eq!(
            field(Actuator::new(0.0, 1.0, 0.0, 1.0)).as_deref(),
            Some("rate")
        );
        assert_eq!(
            field(Actuator::new(0.0, 1.0, 1.0, -1.0)).as_deref(),
            Some("time_constant")
        );
        assert_eq!(
            field(Actuator::steering_gear(2.0, 1.0, 0.0)).as_deref(),
            Some("max_angle")
        );
        assert_eq!(
            field(Actuator::steering_gear(0.0, 1.0, 0.0)).as_deref(),
            Some("max_angle")
        );
        assert_eq!(
            field(Actuator::shaft(-2.0, 1.0, 0.0)).as_deref(),
            Some("max_speed")
        );
    }
}
