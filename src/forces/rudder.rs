//! A rudder: a lifting surface at a body point, set at a fixed angle.

use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;

use serde::{Deserialize, Serialize};

use super::{described, point_load, ForceModel};
use crate::body::state::State;
use crate::error::{finite, positive, radians, Error, Result};

macro_rules! doc_rudder {
    () => {
        "A rudder (or any lifting fin) at the body point point = (x_r, y_r) (m),
with area (m^2), in fluid of density rho (kg/m^3), with lift-curve slope
lift_slope (1/rad, about 2 pi AR / (AR + 2) for aspect ratio AR), set at
the angle delta (angle in rad or angle_deg in degrees; 0 when not given),
stalling at stall_angle (rad, or stall_angle_deg; 35 degrees when not
given). Quasi-steady lift, no drag:

```text
(u_r, v_r) = (u - r y_r, v + r x_r)     velocity of the rudder point, body axes
V = |(u_r, v_r)|,  beta = atan2(v_r, u_r),  alpha = delta - beta (wrapped to [-pi, pi])
C_L = lift_slope * clamp(alpha, -stall_angle, stall_angle)
F = 1/2 rho area C_L V^2 (-v_r, u_r) / V   lift, normal to the rudder's motion
tau = (F_x, F_y, x_r F_y - y_r F_x)
```

delta > 0 turns the rudder's leading edge towards +y: at a stern rudder
(x_r < 0) going ahead it pushes the stern towards +y, a clockwise yaw
moment. Lift is normal to the rudder's velocity, so it does no work: a
rudder alone neither adds nor removes energy. For a rudder commanded over
time (an autopilot), write the same force as a user function.

Keys: point, area, rho, lift_slope, angle | angle_deg,
stall_angle | stall_angle_deg."
    };
}

#[doc = doc_rudder!()]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "RudderParameters", into = "RudderParameters")]
pub struct Rudder {
    x_r: f64,
    y_r: f64,
    /// `1/2 rho area lift_slope` (kg/m/rad).
    gain: f64,
    angle: f64,
    stall_angle: f64,
    area: f64,
    rho: f64,
    lift_slope: f64,
}

/// The parameters of a [`Rudder`] (scenario keys, Python keywords). Each
/// angle is given in radians or, through its `_deg` key, in degrees.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RudderParameters {
    /// The rudder point `(x_r, y_r)` (m, body axes).
    pub point: (f64, f64),
    /// Area (m^2), > 0.
    pub area: f64,
    /// Fluid density (kg/m^3), > 0.
    pub rho: f64,
    /// Lift-curve slope (1/rad), > 0.
    pub lift_slope: f64,
    /// Rudder angle `delta` (rad); 0 when neither it nor `angle_deg` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle: Option<f64>,
    /// Rudder angle `delta` (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle_deg: Option<f64>,
    /// Stall angle of attack (rad) in `(0, pi/2]`; 35 degrees when neither it
    /// nor `stall_angle_deg` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stall_angle: Option<f64>,
    /// Stall angle of attack (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stall_angle_deg: Option<f64>,
}

impl TryFrom<RudderParameters> for Rudder {
    type Error = Error;
    fn try_from(p: RudderParameters) -> Result<Self> {
        let angle = radians("angle", p.angle, p.angle_deg)?.unwrap_or(0.0);
        let rudder = Self::new(p.point, p.area, p.rho, p.lift_slope, angle)?;
        match radians("stall_angle", p.stall_angle, p.stall_angle_deg)? {
            Some(stall) => rudder.with_stall_angle(stall),
            None => Ok(rudder),
        }
    }
}

impl From<Rudder> for RudderParameters {
    fn from(m: Rudder) -> Self {
        Self {
            point: m.point(),
            area: m.area,
            rho: m.rho,
            lift_slope: m.lift_slope,
            angle: Some(m.angle),
            angle_deg: None,
            stall_angle: Some(m.stall_angle),
            stall_angle_deg: None,
        }
    }
}

described!(Rudder, RudderParameters, doc_rudder!());

impl Rudder {
    /// A rudder at `point = (x_r, y_r)` (m) with `area` (m^2), fluid density
    /// `rho` (kg/m^3), `lift_slope` (1/rad) and `angle` (rad); stall at
    /// 35 degrees of angle of attack.
    ///
    /// # Errors
    /// A coordinate or the angle not finite; `area`, `rho` or `lift_slope`
    /// not finite and > 0.
    pub fn new(
        point: (f64, f64),
        area: f64,
        rho: f64,
        lift_slope: f64,
        angle: f64,
    ) -> Result<Self> {
        Ok(Self {
            x_r: finite("x_r", point.0)?,
            y_r: finite("y_r", point.1)?,
            gain: 0.5
                * positive("rho", rho)?
                * positive("area", area)?
                * positive("lift_slope", lift_slope)?,
            angle: finite("angle", angle)?,
            stall_angle: 35f64.to_radians(),
            area,
            rho,
            lift_slope,
        })
    }

    /// The same rudder stalling at `stall_angle` (rad) of angle of attack,
    /// in `(0, pi/2]`.
    ///
    /// # Errors
    /// `stall_angle` outside `(0, pi/2]`.
    pub fn with_stall_angle(mut self, stall_angle: f64) -> Result<Self> {
        if !(stall_angle > 0.0 && stall_angle <= std::f64::consts::FRAC_PI_2) {
            return Err(Error::InvalidParameter {
                field: "stall_angle".into(),
                value: stall_angle,
                rule: "must be in (0, pi/2]",
            });
        }
        self.stall_angle = stall_angle;
        Ok(self)
    }

    /// The rudder point `(x_r, y_r)` (m).
    #[must_use]
    pub fn point(&self) -> (f64, f64) {
        (self.x_r, self.y_r)
    }
    /// Area (m^2).
    #[must_use]
    pub fn area(&self) -> f64 {
        self.area
    }
    /// Fluid density (kg/m^3).
    #[must_use]
    pub fn rho(&self) -> f64 {
        self.rho
    }
    /// Lift-curve slope (1/rad).
    #[must_use]
    pub fn lift_slope(&self) -> f64 {
        self.lift_slope
    }
    /// Rudder angle `delta` (rad).
    #[must_use]
    pub fn angle(&self) -> f64 {
        self.angle
    }
    /// Stall angle of attack (rad).
    #[must_use]
    pub fn stall_angle(&self) -> f64 {
        self.stall_angle
    }
}

impl ForceModel for Rudder {
    fn sees_water(&self) -> bool {
        true
    }
    fn force(&self, _t: f64, state: &State) -> Vector3<f64> {
        let (u, v, r) = (state[3], state[4], state[5]);
        let (ur, vr) = (u - r * self.y_r, v + r * self.x_r);
        // At rest the inflow has no angle (atan2(0, 0) = 0) and the load is
        // zero through `speed`.
        let speed = ur.hypot(vr);
        let beta = vr.atan2(ur);
        // delta - beta wrapped to [-pi, pi) (pi first: with the wrap's
        // period 2 pi, `x + pi` and `x - pi` would wrap alike).
        let alpha = (PI + (self.angle - beta)).rem_euclid(TAU) - PI;
        // The angle of attack that produces lift, held at stall beyond it:
        // C_L = lift_slope * alpha_lift, and |F| = gain alpha_lift V^2
        // along (-v_r, u_r) / V.
        let alpha_lift = alpha.clamp(-self.stall_angle, self.stall_angle);
        let k = self.gain * alpha_lift * speed;
        point_load(self.x_r, self.y_r, -k * vr, k * ur)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn stern_rudder(angle: f64) -> Rudder {
        Rudder::new((-30.0, 0.0), 10.0, 1025.0, 3.0, angle).unwrap()
    }

    #[test]
    fn small_angle_lift_and_its_moment() {
        // Straight ahead at 5 m/s, delta = 0.1: L = 1/2 rho A C_La delta U^2 along +y.
        let rud = stern_rudder(0.1);
        let tau = rud.force(0.0, &State::from([0.0, 0.0, 0.0, 5.0, 0.0, 0.0]));
        let lift = 0.5 * 1025.0 * 10.0 * 3.0 * 0.1 * 25.0;
        assert_relative_eq!(
            tau,
            Vector3::new(0.0, lift, -30.0 * lift),
            max_relative = 1e-12
        );
        // A rudder at zero angle in a straight run gives nothing; at rest, nothing.
        assert_eq!(
            stern_rudder(0.0).force(0.0, &State::from([0.0, 0.0, 0.0, 5.0, 0.0, 0.0])),
            Vector3::zeros()
        );
        assert_eq!(rud.force(0.0, &State::zeros()), Vector3::zeros());
    }

    #[test]
    fn lift_does_no_work_and_stalls() {
        let rud = stern_rudder(0.3);
        for s in [
            State::from([0.0, 0.0, 0.0, 5.0, 0.7, 0.02]),
            State::from([0.0, 0.0, 1.0, -2.0, 0.3, -0.1]),
            State::from([0.0, 0.0, 0.0, 0.1, 3.0, 0.5]),
        ] {
            let tau = rud.force(0.0, &s);
            let power = tau.dot(&Vector3::new(s[3], s[4], s[5]));
            assert!(power.abs() <= 1e-9 * tau.norm() * 5.0, "power {power}");
        }
        // Beyond stall the lift stops growing.
        let a = stern_rudder(0.7).force(0.0, &State::from([0.0, 0.0, 0.0, 5.0, 0.0, 0.0]));
        let b = stern_rudder(1.2).force(0.0, &State::from([0.0, 0.0, 0.0, 5.0, 0.0, 0.0]));
        assert_relative_eq!(a, b, max_relative = 1e-12);
    }

    /// Off the centreline with a yaw rate and a drift: the inflow at the
    /// rudder is `(u - r y_r, v + r x_r)` = (4.96, -0.1) m/s, its angle
    /// `beta` = -0.0201586 rad, the angle of attack `delta - beta`, the lift
    /// `1/2 rho A C_La alpha V^2` across the inflow. The figures were worked
    /// apart from the code (in Python).
    #[test]
    fn lift_takes_the_inflow_at_the_rudder() {
        let rud = Rudder::new((-30.0, 2.0), 10.0, 1025.0, 3.0, 0.1).unwrap();
        let tau = rud.force(0.0, &State::from([0.0, 0.0, 0.0, 5.0, 0.5, 0.02]));
        let want = Vector3::new(
            916.515_387_833_781_6,
            45_459.163_236_555_57,
            -1_365_607.927_872_334_8,
        );
        assert_relative_eq!(tau, want, max_relative = 1e-12);
        // Astern, at delta = -0.3: delta - beta = -3.2927 rad is the angle
        // of attack 2.9905 rad, past stall, so held at +35 deg.
        let rud = Rudder::new((-30.0, 2.0), 10.0, 1025.0, 3.0, -0.3).unwrap();
        let tau = rud.force(0.0, &State::from([0.0, 0.0, 0.0, -2.0, 0.3, 0.0]));
        let want = Vector3::new(
            -5_698.275_532_123_318,
            -37_988.503_547_488_785,
            1_151_051.657_488_91,
        );
        assert_relative_eq!(tau, want, max_relative = 1e-12);
    }

    /// A rudder gives back what it was built from; its stall angle is in
    /// `(0, pi/2]`, both ends tested.
    #[test]
    fn a_rudder_gives_back_its_parameters_and_bounds_its_stall() {
        let rud = Rudder::new((-30.0, 1.5), 10.0, 1025.0, 3.0, 0.1).unwrap();
        assert_eq!(rud.point(), (-30.0, 1.5));
        assert!(
            rud.sees_water(),
            "its lift takes the flow through the water"
        );
        assert_eq!(
            (rud.area(), rud.rho(), rud.lift_slope()),
            (10.0, 1025.0, 3.0)
        );
        assert_eq!((rud.angle(), rud.stall_angle()), (0.1, 35f64.to_radians()));
        let half_turn = std::f64::consts::FRAC_PI_2;
        assert_eq!(
            rud.with_stall_angle(half_turn).unwrap().stall_angle(),
            half_turn
        );
        for bad in [0.0, -0.1, half_turn + 1e-12, f64::NAN] {
            let e = rud.with_stall_angle(bad).unwrap_err();
            assert!(e.to_string().starts_with("stall_angle = "), "{e}");
        }
    }

    #[test]
    fn rejects_bad_parameters() {
        assert!(Rudder::new((0.0, 0.0), 0.0, 1025.0, 3.0, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("area = 0"));
        assert!(Rudder::new((0.0, 0.0), 1.0, -1.0, 3.0, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("rho = -1"));
        assert!(Rudder::new((0.0, 0.0), 1.0, 1.0, f64::NAN, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("lift_slope"));
        assert!(Rudder::new((f64::NAN, 0.0), 1.0, 1.0, 1.0, 0.0)
            .unwrap_err()
            .to_string()
            .starts_with("x_r"));
        assert!(Rudder::new((0.0, 0.0), 1.0, 1.0, 1.0, f64::INFINITY)
            .unwrap_err()
            .to_string()
            .starts_with("angle"));
        assert!(stern_rudder(0.0)
            .with_stall_angle(2.0)
            .unwrap_err()
            .to_string()
            .starts_with("stall_angle = 2"));
    }
}
