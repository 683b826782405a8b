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
use crate::error::{positive, Result};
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

pub use imo::{imo_verdict, Criterion, Verdict};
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
    Steered::of(vessel)?;
    let forces: Vec<Force> = vessel
        .forces()
        .iter()
        .map(|f| match Steered::from_force(f) {
            Some(m) => Ok(m.with_controls(delta, m.propeller_speed())?.into_force()),
            None => Ok(f.clone()),
        })
        .collect::<Result<_>>()?;
    Ok(vessel.with_forces_replaced(forces))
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
    let through = State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]);
    // nu = nu_r + nu_c: the current's body components, read off nu - nu_r.
    let nu_c = Vector3::new(u, 0.0, 0.0) - ship.vessel().water_velocity(0.0, &through);
    let over = State::from([0.0, 0.0, 0.0, u + nu_c.x, nu_c.y, 0.0]);
    ship_state(ship, &over, 0.0)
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
