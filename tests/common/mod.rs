//! Vessels shared by the behaviour tests.

use hydrobody::{AddedMass, RigidBody, Vessel};

/// A vessel of `body = (mass, x_g, y_g, j_g)` and added mass
/// `(m11, m12, m13, m22, m23, m33)`, with no forces.
pub fn vessel(body: [f64; 4], added: [f64; 6]) -> Vessel {
    let [m, x_g, y_g, j_g] = body;
    let [m11, m12, m13, m22, m23, m33] = added;
    Vessel::new(
        RigidBody::new(m, x_g, y_g, j_g).unwrap(),
        AddedMass::new(m11, m12, m13, m22, m23, m33).unwrap(),
    )
    .unwrap()
}
