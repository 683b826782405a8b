//! Standard manoeuvres of a ship with a manoeuvring model (MMG or
//! Abkowitz), and the IMO verdict
//! on them (ITTC 7.5-04-02-01; IMO MSC.137(76)).
//!
//! A manoeuvre starts from steady straight motion at the approach speed
//! through the water (`t = 0` is the "execute" instant). In a current
//! (see [`Vessel::with_current`]) the positions (advance, transfer, tactical
//! diameter, the track) are over ground, and drift with the water; the
//! steady turn's speed, drift angle and diameter are through the water. Every figure is measured at the
//! reference point (midship) and found by root-finding on the dense output
//! (the integrator's events), never by picking the nearest output sample.
//! Each manoeuvre runs the vessel as a [`Ship`] whose rudder angle is a
//! state, moved by a steering gear at its rate (or put over at once); where
//! the gear reaches its command, a kink in the right-hand side, the
//! integration is split ([`simulate_ship`]), so no step straddles it, and
//! the trajectory's `delta` column shows what the gear did.

use std::f64::consts::FRAC_PI_2;

use nalgebra::Vector3;

use crate::body::state::State;
use crate::error::{positive, Error, Result};
use crate::forces::Force;
use crate::marine::actuator::Actuator;
use crate::marine::command::{Command, ShipState};
use crate::marine::ship::{simulate_ship, Ship, ShipTrajectory, Steered};
use crate::ode::{Event, Options};
use crate::vessel::Vessel;

mod imo;
mod initial_turning;
mod pull_out;
mod spiral;
mod turning_circle;
mod zigzag;

pub use imo::{imo_verdict, Criterion, Verdict, NOT_JUDGED_STOPPING};
pub use initial_turning::initial_turning;
pub use pull_out::{pull_out, PullOut};
pub use spiral::{reverse_spiral, spiral, SteadyTurn};
pub use turning_circle::{turning_circle, TurningCircle};
pub use zigzag::{zigzag, ZigZagResult};

/// `vessel` with its manoeuvring model's rudder at `delta` (rad), the
/// propeller as it was.
///
/// # Errors
/// A vessel with no manoeuvring model; `delta` not finite.
pub fn with_rudder(vessel: &Vessel, delta: f64) -> Result<Vessel> {
    let n = Steered::of(vessel)?.propeller_speed();
    with_controls(vessel, delta, n)
}

/// `vessel` with its manoeuvring model's rudder at `delta` (rad) and its
/// propeller at `n` (1/s; not read by an Abkowitz model).
fn with_controls(vessel: &Vessel, delta: f64, n: f64) -> Result<Vessel> {
    Steered::of(vessel)?;
    let forces: Vec<Force> = vessel
        .forces()
        .iter()
        .map(|f| match Steered::from_force(f) {
            Some(m) => Ok(m.with_controls(delta, n)?.into_force()),
            None => Ok(f.clone()),
        })
        .collect::<Result<_>>()?;
    Ok(vessel.with_forces_replaced(forces))
}

/// The most surge acceleration a steady approach keeps, made
/// non-dimensional as `udot L / U^2`: every trial starts from a straight
/// run that holds its speed to this.
pub const APPROACH_TOLERANCE: f64 = 1e-9;

/// `vessel` in a steady straight approach at `u` (m/s through the water),
/// rudder amidships, and the propeller speed `n_0` (1/s) that holds it: the
/// self-propulsion point, where the surge acceleration of the straight run
/// over all of the vessel's forces is zero (manoeuvring.md section 6).
///
/// For an MMG model `n_0` starts from the model's own root of
/// `X_H(u, 0, 0) + X_P(n) = 0` ([`Mmg::approach_propeller_speed`]) and is
/// refined by secant steps on the vessel's whole surge acceleration (wind,
/// a current or other forces change it) until `|udot| L / U^2 <=`
/// [`APPROACH_TOLERANCE`]. An Abkowitz model has no propeller: its
/// expansion holds one speed, `u0`, and another approach speed is refused.
///
/// # Errors
/// No manoeuvring model; `u` not finite and > 0; an MMG propeller that
/// cannot hold `u` (no positive root, or no convergence in 50 steps); an
/// Abkowitz model at a speed it does not hold.
///
/// [`Mmg::approach_propeller_speed`]: crate::forces::Mmg::approach_propeller_speed
pub fn steady_approach(vessel: &Vessel, u: f64) -> Result<(Vessel, f64)> {
    let u = positive("approach_speed", u)?;
    let model = Steered::of(vessel)?;
    let l = model.length();
    let scale = l / (u * u);
    // The surge acceleration of the straight approach with the propeller at
    // `n`, non-dimensional.
    let surge = |n: f64| -> Result<(Vessel, f64)> {
        let v = with_controls(vessel, 0.0, n)?;
        let s = approach_state(&v, u);
        let a = v.derivative(0.0, &s)[3] * scale;
        Ok((v, a))
    };
    match model {
        Steered::Abkowitz(ref m) => {
            let n = Steered::NOMINAL_PROPELLER;
            let (v, a) = surge(n)?;
            if a.abs() <= APPROACH_TOLERANCE {
                return Ok((v, n));
            }
            Err(Error::InvalidArgument {
                field: "approach_speed".into(),
                reason: format!(
                    "approach_speed = {u} m/s: the Abkowitz model has no propeller and holds \
                     only its expansion speed u0 = {} m/s; at {u} m/s its straight run \
                     accelerates at udot L / U^2 = {a:.3e} (at most {APPROACH_TOLERANCE:e} \
                     is steady)",
                    crate::forces::Described::parameters(m).u0
                ),
            })
        }
        Steered::Mmg(ref m) => {
            let mut n0 = m.approach_propeller_speed(u)?;
            let (v, mut a0) = surge(n0)?;
            if a0.abs() <= APPROACH_TOLERANCE {
                return Ok((v, n0));
            }
            // Secant steps from the hull-and-propeller root, 1 % apart.
            let mut n1 = 1.01 * n0;
            for _ in 0..50 {
                let (v1, a1) = surge(n1)?;
                if a1.abs() <= APPROACH_TOLERANCE {
                    return Ok((v1, n1));
                }
                let next = n1 - a1 * (n1 - n0) / (a1 - a0);
                (n0, a0, n1) = (n1, a1, next);
                if !(n1.is_finite() && n1 > 0.0) {
                    break;
                }
            }
            Err(Error::InvalidArgument {
                field: "approach_speed".into(),
                reason: format!(
                    "approach_speed = {u} m/s: no propeller speed holds a steady straight \
                     approach with the vessel's forces (the search ended at n = {n0} 1/s, \
                     udot L / U^2 = {a0:.3e})"
                ),
            })
        }
    }
}

/// The ship a manoeuvre runs: `vessel` with a steering gear of `rate`
/// (rad/s, a pure rate limit, over +-90 deg; `None`: a
/// rudder put over at once, which each order sets in the state), the
/// propeller held at its speed.
fn ship_of(vessel: &Vessel, rate: Option<f64>) -> Result<Ship> {
    let n = Steered::of(vessel)?.propeller_speed();
    let rate = rate.map(|r| positive("rudder_rate", r)).transpose()?;
    Ship::new(
        vessel,
        Actuator::steering_gear(FRAC_PI_2, rate.unwrap_or(1.0), 0.0)?,
        Actuator::shaft(2.0 * n, 1.0, 0.0)?,
    )
}

/// The ship's state of the body state `body` with the rudder at `delta`.
fn ship_state(ship: &Ship, body: &State, delta: f64) -> ShipState {
    let mut s = ship.state(body);
    s[6] = delta;
    s
}

/// The straight approach at `u` (m/s) through the water (over ground as
/// well, with no current), heading 0, rudder amidships.
fn approach(ship: &Ship, u: f64) -> ShipState {
    ship_state(ship, &approach_state(ship.vessel(), u), 0.0)
}

/// The body state of the straight approach of `vessel` at `u` (m/s)
/// through the water, heading 0, at the origin.
fn approach_state(vessel: &Vessel, u: f64) -> State {
    let through = State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]);
    // nu = nu_r + nu_c: the current's body components, read off nu - nu_r.
    let nu_c = Vector3::new(u, 0.0, 0.0) - vessel.water_velocity(0.0, &through);
    State::from([0.0, 0.0, 0.0, u + nu_c.x, nu_c.y, 0.0])
}

/// One order of a manoeuvre: from `(t0, s)`, the rudder commanded to `to`
/// (rad), put over by the ship's gear (or at once, `at_once`), run to
/// `t_end` locating `events`.
#[allow(clippy::too_many_arguments)]
fn run_leg(
    ship: &Ship,
    at_once: bool,
    (t0, s): (f64, ShipState),
    to: f64,
    t_end: f64,
    options: &Options,
    events: &[Event<'_, 9>],
) -> Result<ShipTrajectory> {
    let ship = ship.clone().with_rudder_command(Command::Constant(to))?;
    let s = if at_once {
        ship_state(&ship, &body_of(&s), to)
    } else {
        s
    };
    simulate_ship(&ship, s, (t0, t_end), options, events)
}

/// The body part `(x, y, phi, u, v, r)` of a ship's state.
fn body_of(s: &ShipState) -> State {
    State::from(s.fixed_rows::<6>(0))
}

/// The length `L` of the vessel's manoeuvring model (m).
pub(crate) fn length(vessel: &Vessel) -> Result<f64> {
    Ok(Steered::of(vessel)?.length())
}
