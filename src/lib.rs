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
//! ## A map of the crate
//!
//! The modules are layers, bottom first. Data flow one way: a vessel (body,
//! added mass, force models, environment), with actuators and commands for a
//! ship, goes to a stepper, which gives a trajectory, from which the trials
//! take their figures and the IMO verdict.
//!
//! | layer | module | what it holds | where a new one goes |
//! | --- | --- | --- | --- |
//! | 0 | [`error`] | [`Error`], every input's check | a variant with its field, value and rule |
//! | 1 | `numeric` (private) | `Real` over one `f64` or SIMD lanes (SSE2, AVX, NEON), fused multiply-add chosen at run time, `sin`/`cos`, `atan`, `exp`, [`Schedule`](marine::command::Schedule)'s interpolation | a lane operation: one method of `Arith`, in each backend |
//! | 2 | [`ode`] | RK4 and Dormand-Prince for any system, [`Options`], events, dense output, [`Solution`] | a stepper: beside `rk4.rs` and `dopri.rs`, its tableau in `tableau.rs` |
//! | 3 | [`body`] | the [`State`], frames and the reference-point shift, the [`RigidBody`], the [`AddedMass`] (shapes, derivatives, BEM) | a potential-flow shape: a constructor of `AddedMass` |
//! | 4 | [`forces`], [`environment`] | the force-model trait and its registry, one file per model; the current | a force model: the recipe in [`forces`] |
//! | 5 | [`vessel`] | the [`Vessel`], its body-axes and inertial forms, invariants, [`simulate`], the reference vessel V1 | |
//! | 6 | [`marine`] | [`Ship`] (a vessel with actuators), actuators, commands, [`presets`](marine::presets) (one file per ship), [`trials`](marine::trials) (one file per trial, the IMO criteria in `imo.rs`), estimators | a preset or a trial: the recipes in their modules |
//! | 7 | [`batch`] | many trajectories in parallel, SIMD lanes of vessels and ships, sweeps of trials | |
//! | 8 | [`scenario`] | TOML scenario files, trials in them, summaries | a key: its serde record |
//!
//! The rules, which `tests/behaviour/layers.rs` checks on the source: a
//! module's code names only modules of its own layer or below, by their
//! paths (not through this root's re-exports); two modules of one layer name
//! each other only where that test allows it. So the integrator knows no
//! force model (it asks its right-hand side, [`ode`]'s `Rhs`, why a value
//! turned non-finite), a force model knows no ship or command, the vessel
//! knows no ship, and the marine layer knows no batch engine and no file
//! format. The Python bindings (`src/python/`, behind the `python` feature)
//! sit on top and convert only: no formula lives there.
//!
//! The root re-exports the types a user starts from: [`Vessel`],
//! [`State`], [`simulate`], [`Options`], [`Ship`], [`simulate_ship`],
//! [`Actuator`], [`Command`], and the body's parts.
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

/// The user guide's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../docs/src/rust.md")]
pub struct GuideRustDoctests;
