//! What the vessel moves through: the [`current`] (uniform, or a field of
//! space and time). The wind acts as a force on the hull above water and
//! is a force model ([`Wind`](crate::forces::Wind)).

pub mod current;
