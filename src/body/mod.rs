//! The body: its [`state`] `(x, y, phi, u, v, r)`, the [`frame`]s (the
//! rotation by the heading, the shift of the reference point), the
//! [`rigid`] body (mass, centre of gravity, yaw inertia) and its
//! [`added_mass`] (shapes, hydrodynamic derivatives, BEM tables).

pub mod added_mass;
pub mod frame;
pub mod rigid;
pub mod state;

pub use rigid::{RigidBody, RigidBodyParameters};
