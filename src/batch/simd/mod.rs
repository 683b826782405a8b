//! Many trajectories stepped together in SIMD lanes, each lane bit for bit
//! its solo run: [`vessels`] for vessels (RK4 and Dormand-Prince), [`ships`]
//! for MMG ships with their actuators, both over [`lane_run`]'s per-lane
//! step control. The lane type itself ([`Lanes`](crate::numeric::lanes::Lanes))
//! is a numeric type and lives below, in `numeric`.

pub(crate) mod lane_run;
pub(crate) mod ships;
pub(crate) mod vessels;
