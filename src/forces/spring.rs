//! A linear spring (mooring line) from a body point to a fixed anchor.

use nalgebra::Vector3;

use serde::{Deserialize, Serialize};

use super::{described, point_load, ForceModel};
use crate::body::frame::{body_to_inertial, inertial_to_body};
use crate::body::state::State;
use crate::error::{finite, non_negative, Result};

macro_rules! doc_spring {
    () => {
        "A linear spring (mooring line) from the body point point = (x_p, y_p)
(m, body axes) to a fixed anchor = (x_a, y_a) (m, inertial axes), with
stiffness k (N/m) >= 0 and rest_length l0 (m) >= 0 (0 when not given).
Conservative, with potential V = 1/2 k (l - l0)^2, l the distance from the
point to the anchor.

The force on the body, in inertial axes, is -k (l - l0) d / l with d from
the anchor to the point; it acts at the point, so its moment about A is
x_p F_y - y_p F_x in body axes. With tension_only (a slack line; false when
not given) the spring pulls only: V = 1/2 k max(l - l0, 0)^2. Where l = 0
the direction is undefined and the force is taken as 0.

Keys: point, anchor, stiffness, rest_length, tension_only."
    };
}

#[doc = doc_spring!()]
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "SpringParameters", into = "SpringParameters")]
pub struct Spring {
    x_p: f64,
    y_p: f64,
    x_a: f64,
    y_a: f64,
    k: f64,
    l0: f64,
    tension_only: bool,
}

/// The parameters of a [`Spring`] (scenario keys, Python keywords).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringParameters {
    /// The body point `(x_p, y_p)` (m, body axes).
    pub point: (f64, f64),
    /// The anchor `(x_a, y_a)` (m, inertial axes).
    pub anchor: (f64, f64),
    /// Stiffness `k` (N/m), >= 0.
    pub stiffness: f64,
    /// Rest length `l0` (m), >= 0; 0 when not given.
    #[serde(default)]
    pub rest_length: f64,
    /// Whether the line goes slack when shorter than `l0`; false when not given.
    #[serde(default)]
    pub tension_only: bool,
}

crate::record::parameter_record! {
    Spring, SpringParameters,
    validate |p| Ok(Self::new(p.point, p.anchor, p.stiffness, p.rest_length)?
        .tension_only(p.tension_only)),
    record |m| Self {
        point: m.point(), anchor: m.anchor(), stiffness: m.k,
        rest_length: m.l0, tension_only: m.tension_only,
    },
}

described!(Spring, SpringParameters, doc_spring!());

impl Spring {
    /// A spring pulling and pushing (`tension_only = false`).
    ///
    /// # Errors
    /// A coordinate is not finite, `stiffness` or `rest_length` is negative or not finite.
    pub fn new(
        point: (f64, f64),
        anchor: (f64, f64),
        stiffness: f64,
        rest_length: f64,
    ) -> Result<Self> {
        Ok(Self {
            x_p: finite("x_p", point.0)?,
            y_p: finite("y_p", point.1)?,
            x_a: finite("x_a", anchor.0)?,
            y_a: finite("y_a", anchor.1)?,
            k: non_negative("stiffness", stiffness)?,
            l0: non_negative("rest_length", rest_length)?,
            tension_only: false,
        })
    }

    /// The same spring as a line that goes slack when shorter than its rest length.
    #[must_use]
    pub fn tension_only(mut self, yes: bool) -> Self {
        self.tension_only = yes;
        self
    }

    /// The body point `(x_p, y_p)` (m).
    #[must_use]
    pub fn point(&self) -> (f64, f64) {
        (self.x_p, self.y_p)
    }
    /// The anchor `(x_a, y_a)` (m, inertial).
    #[must_use]
    pub fn anchor(&self) -> (f64, f64) {
        (self.x_a, self.y_a)
    }
    /// Stiffness `k` (N/m).
    #[must_use]
    pub fn stiffness(&self) -> f64 {
        self.k
    }
    /// Rest length `l0` (m).
    #[must_use]
    pub fn rest_length(&self) -> f64 {
        self.l0
    }
    /// Whether the line goes slack under compression.
    #[must_use]
    pub fn is_tension_only(&self) -> bool {
        self.tension_only
    }

    /// The vector `d` from the anchor to the attachment point (inertial, m).
    fn offset(&self, state: &State) -> Vector3<f64> {
        let p = body_to_inertial(state[2], &Vector3::new(self.x_p, self.y_p, 0.0));
        Vector3::new(state[0] + p.x - self.x_a, state[1] + p.y - self.y_a, 0.0)
    }

    /// The stretch `l - l0` that carries load (0 when slack).
    fn stretch(&self, l: f64) -> f64 {
        let s = l - self.l0;
        if self.tension_only && s < 0.0 {
            0.0
        } else {
            s
        }
    }
}

impl ForceModel for Spring {
    fn force(&self, _t: f64, state: &State) -> Vector3<f64> {
        let d = self.offset(state);
        let l = d.norm();
        let f_inertial = if self.l0 == 0.0 {
            -self.k * d
        } else if l > 0.0 {
            d * (-self.k * self.stretch(l) / l)
        } else {
            Vector3::zeros()
        };
        let fb = inertial_to_body(state[2], &f_inertial);
        point_load(self.x_p, self.y_p, fb.x, fb.y)
    }

    fn potential(&self, state: &State) -> Option<f64> {
        let s = self.stretch(self.offset(state).norm());
        Some(0.5 * self.k * s * s)
    }

    fn is_conservative(&self) -> bool {
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn pulls_towards_the_anchor_when_stretched() {
        let s = Spring::new((0.0, 0.0), (0.0, 0.0), 10.0, 1.0).unwrap();
        let st = State::from([3.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_relative_eq!(s.force(0.0, &st), Vector3::new(-20.0, 0.0, 0.0));
        assert_relative_eq!(s.potential(&st).unwrap(), 20.0);
        let slack = s.tension_only(true);
        let near = State::from([0.5, 0.0, 0.0, 0.0, 0.0, 0.0]);
        assert_eq!(slack.force(0.0, &near), Vector3::zeros());
        assert_eq!(slack.potential(&near), Some(0.0));
        assert_relative_eq!(s.force(0.0, &near), Vector3::new(5.0, 0.0, 0.0));
    }

    /// Worked by hand: the point (2, 1) of a body at (4, 3) heading 90 deg
    /// is at (3, 5); the anchor (10, 5) is 7 m ahead of it along X. With
    /// `k = 10`, `l0 = 2`: 50 N toward +X, which is the body's -y, at a
    /// lever of 2 m: `(0, -50, -100)`, and `V = 1/2 k 5^2 = 125` J.
    #[test]
    fn an_off_centre_spring_at_a_heading_worked_by_hand() {
        let s = Spring::new((2.0, 1.0), (10.0, 5.0), 10.0, 2.0).unwrap();
        assert_eq!((s.point(), s.anchor()), ((2.0, 1.0), (10.0, 5.0)));
        assert_eq!((s.stiffness(), s.rest_length()), (10.0, 2.0));
        assert!(!s.is_tension_only() && s.tension_only(true).is_tension_only());
        let st = State::from([4.0, 3.0, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0]);
        assert_relative_eq!(
            s.force(0.0, &st),
            Vector3::new(0.0, -50.0, -100.0),
            epsilon = 1e-12
        );
        assert_relative_eq!(s.potential(&st).unwrap(), 125.0, epsilon = 1e-12);
        assert!(s.is_conservative());
        // With no rest length, F = -k d: 70 N toward the anchor.
        let taut = Spring::new((2.0, 1.0), (10.0, 5.0), 10.0, 0.0).unwrap();
        assert_relative_eq!(
            taut.force(0.0, &st),
            Vector3::new(0.0, -70.0, -140.0),
            epsilon = 1e-12
        );
        // On its anchor a spring with a rest length has no direction to
        // push along: no force (and not NaN).
        let on_anchor = State::from([3.0, 5.0, 0.0, 0.0, 0.0, 0.0]);
        let pushed = Spring::new((7.0, 0.0), (10.0, 5.0), 10.0, 2.0).unwrap();
        assert_eq!(pushed.force(0.0, &on_anchor), Vector3::zeros());
    }

    #[test]
    fn rejects_negative_stiffness_and_rest_length() {
        let e = Spring::new((0.0, 0.0), (0.0, 0.0), -1.0, 0.0).unwrap_err();
        assert!(e.to_string().starts_with("stiffness = -1"), "{e}");
        let e = Spring::new((0.0, 0.0), (0.0, 0.0), 1.0, f64::NAN).unwrap_err();
        assert!(e.to_string().starts_with("rest_length = NaN"), "{e}");
        let e = Spring::new((0.0, f64::NAN), (0.0, 0.0), 1.0, 0.0).unwrap_err();
        assert!(e.to_string().starts_with("y_p"), "{e}");
        let e = Spring::new((0.0, 0.0), (f64::INFINITY, 0.0), 1.0, 0.0).unwrap_err();
        assert!(e.to_string().starts_with("x_a"), "{e}");
    }
}
