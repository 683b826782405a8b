//! # hydrobody
//!
//! Planar motion (surge, sway, yaw) of a rigid body in a fluid whose inertia
//! matters: ships, boats, underwater vehicles. The body's mass, its centre of
//! gravity off the reference point and its yaw inertia; the added-mass matrix;
//! the equations of motion in body axes (Kirchhoff/Fossen, Munk moment
//! included) and in inertial coordinates (Lagrange); conservative and
//! non-conservative force models; and RK4 and adaptive Dormand-Prince
//! integrators with dense output and events.
//!
//! ## Conventions
//! * Inertial frame O-XY, Z out of the plane; heading `phi` (rad) positive
//!   counter-clockwise about Z, not wrapped. NED users (X north, Y east, Z
//!   down, heading clockwise from above) use the same equations: only the
//!   picture is mirrored.
//! * Body frame A-xy fixed to the body at a reference point A; `nu = (u, v, r)`
//!   surge, sway, yaw rate (SNAME).
//! * The state is `(x, y, phi, u, v, r)`: inertial position of A, heading,
//!   body velocities. SI units throughout.
//! * Generalized forces `tau = (X, Y, N)` in body axes, `N` about A.
//! * Added mass `M_A` symmetric positive semi-definite, body axes, about A; in
//!   hydrodynamic derivatives `M_A = -[[X_udot, ..], ..]` (derivatives of a
//!   physical body are negative on the diagonal).
//!
//! ## Equations
//! With `M = M_RB + M_A` and `p = M nu`, body axes:
//! `M nudot + C(nu) nu = tau`, `C(nu) nu = (-r p_y, r p_x, u p_y - v p_x)`,
//! and `qdot = B(phi) nu` with `B` the rotation by `phi`. The third entry of
//! the added-mass part of `C(nu) nu`, `(m22 - m11) u v + m23 u r`, is the Munk
//! moment: it destabilises a slender body moving lengthwise. See [`vessel`]
//! for the inertial (Lagrange) form and [`AddedMassTerms`] for the added-mass
//! conventions (full, MMG without the Munk moment, none, and Taylor: no
//! `C(nu) nu` at all, for Abkowitz models, whose fitted mass matrix may be
//! non-symmetric: [`AddedMass::fitted`]).
//!
//! ## Modules
//! * [`body`], [`added_mass`], [`frame`]: the rigid body, the added mass (with
//!   its potential-flow shapes and hydrodynamic derivatives), the rotation
//!   and the reference-point shift.
//! * [`forces`]: the force-model trait and the built-ins (damping, constant
//!   and inertial forces, springs, rudders, the MMG hull-propeller-rudder
//!   model, Abkowitz Taylor-series models, wind, closures), each described once (see the module's recipe for
//!   adding one).
//! * [`ships`]: ships with published coefficients, each with its source
//!   (KVLCC2 at any scale, the Mariner), by name through [`ships::preset`];
//!   [`manoeuvre`]: standard trials (turning circle, zig-zag, initial
//!   turning, pull-out, spiral) and the IMO verdict.
//! * [`ship`]: a ship (MMG or Abkowitz) whose rudder angle and propeller speed are
//!   states, moved by [`actuator`]s (steering gear, shaft: range, rate
//!   limit, time constant) following [`command`]s (constants, schedules, a
//!   PID heading autopilot, user functions).
//! * [`vessel`]: the equations of motion, both forms, and the invariants.
//! * [`integrate`](mod@integrate): RK4 and Dormand-Prince for any system, with dense output
//!   and events; [`simulate`](fn@simulate) runs a vessel through them.
//! * [`state`]: the state `(x, y, phi, u, v, r)` and its component names.
//! * [`batch`]: many trajectories in parallel; [`scenario`]: TOML scenario
//!   files; [`reference`](mod@reference): the reference vessel V1 and workload W1.
//!
//! The integrators use fused multiply-add where the processor has it
//! (checked at run time; no `target-cpu=native` needed): on one machine
//! every run is reproducible bit for bit, and a processor without FMA
//! rounds `a b + c` twice, so its results differ in the last bits.
//!
//! ## Example
//! ```
//! use approx::assert_relative_eq;
//! use hydrobody::{AddedMass, RigidBody, State, Vessel};
//! use hydrobody::forces::Spring;
//!
//! // A 2 m x 1 m elliptic cylinder, 1 m deep, moored at its centre.
//! let body = RigidBody::new(1600.0, 0.0, 0.0, 330.0)?;
//! let added = AddedMass::ellipse(1.0, 0.5, 1025.0, 1.0)?;
//! let vessel = Vessel::new(body, added)?
//!     .with_force(Spring::new((0.0, 0.0), (0.0, 0.0), 5.0e3, 0.0)?);
//! let s = State::from([0.1, 0.0, 0.0, 0.0, 0.0, 0.0]);
//! // The spring pulls it back: xddot = -k x / (m + m11).
//! let d = vessel.derivative(0.0, &s);
//! assert_relative_eq!(d[3], -5.0e3 * 0.1 / (1600.0 + added.m11()));
//! // Body and inertial forms agree.
//! let qdd = vessel.inertial_acceleration(0.0, &s);
//! assert_relative_eq!(qdd[0], d[3], max_relative = 1e-12);
//! # Ok::<(), hydrobody::Error>(())
//! ```
#![warn(missing_docs)]
// `!(x > 0.0)` is how this crate rejects NaN along with the values a rule excludes.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod batch;
pub mod body;
pub mod environment;
pub mod error;
pub mod forces;
pub mod marine;
mod numeric;
pub mod ode;
mod record;
pub mod scenario;
pub mod vessel;

#[cfg(feature = "python")]
mod python;

pub use body::added_mass::{AddedMass, BemAddedMass, BemAxes, HydroDerivatives, SpheroidFactors};
pub use body::state::{State, STATE_NAMES};
pub use body::{RigidBody, RigidBodyParameters};
pub use error::{Error, Result};
pub use forces::{Force, ForceModel};
pub use marine::actuator::Actuator;
pub use marine::command::{Command, ShipState};
pub use marine::ship::{simulate_ship, Ship, ShipTrajectory};
pub use ode::{integrate, Options, Solution, Status};
pub use scenario::Scenario;
pub use vessel::trajectory::{simulate, Trajectory};
pub use vessel::{AddedMassTerms, Vessel};

/// The README's Rust example, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
