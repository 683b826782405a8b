//! The state of a planar body: `(x, y, phi, u, v, r)`.
//!
//! Kept in a module of its own, below every other, so that the vessel, the
//! simulation and the force models all read it from here and none of them
//! imports from the crate's face.

/// The state `(x, y, phi, u, v, r)`: position of the reference point A in
/// inertial axes (m), heading `phi` (rad, counter-clockwise, not wrapped), and
/// the body velocities surge `u`, sway `v` (m/s) and yaw rate `r` (rad/s).
pub type State = nalgebra::SVector<f64, 6>;

/// The names of the state's components, in order: `x, y, phi, u, v, r`.
pub const STATE_NAMES: [&str; 6] = ["x", "y", "phi", "u", "v", "r"];
