//! Wind loads on the hull and superstructure above water, from the wind
//! relative to the ship: coefficients from Blendermann's (1994) ship-type
//! table, or a table of the user's own over the full circle.

#[cfg(test)]
use std::f64::consts::FRAC_PI_4;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::{described, ForceModel};
use crate::body::state::State;
use crate::error::{finite, finite_entries, non_negative, positive, radians, Error, Result};

macro_rules! doc_wind {
    () => {
        "Wind loads from the relative wind (Fossen, Handbook of Marine Craft
Hydrodynamics and Motion Control, 2nd ed., 2021, ch. 10.1). The true wind
blows at speed (m/s) coming from the direction coming_from (rad, or
coming_from_deg in degrees; the meteorological convention: where the wind
comes from, not where it goes), measured in the inertial axes as the
heading is: coming_from = 0 is a wind from the x axis' direction, blowing
toward -x. With the
ship's velocity over ground (u, v) and heading phi:

```text
(u_w, v_w) = -speed (cos(coming_from - phi), sin(coming_from - phi))   the air's velocity, body axes
u_rw = u - u_w,  v_rw = v - v_w,  V_rw^2 = u_rw^2 + v_rw^2
gamma = -atan2(v_rw, u_rw)     relative wind angle: 0 from ahead, pi/2 on the -y side
X = 1/2 rho_air V_rw^2 C_X(gamma) frontal_area
Y = 1/2 rho_air V_rw^2 C_Y(gamma) lateral_area
N = 1/2 rho_air V_rw^2 C_N(gamma) lateral_area length
```

coefficients = { kind = \"blendermann\", ship = ..., s_l = ... } takes
the coefficients of W. Blendermann, Parameter identification of wind
loads on ships, J. Wind Eng. Ind. Aerodyn. 51 (1994) 339-351, as in
Fossen (2021) ch. 10.1.2, with the ship type's CD_t, CD_l,AF (bow, |gamma|
<= pi/2; stern otherwise) and delta; s_l is the centroid of the lateral
area ahead of midship (m):

```text
CD_l = CD_l,AF frontal_area / lateral_area
den  = 1 - delta/2 (1 - CD_l / CD_t) sin^2(2 gamma)
C_X  = -CD_l,AF cos(gamma) / den,   C_Y = CD_t sin(gamma) / den
C_N  = (s_l / length - 0.18 (|gamma| - pi/2)) C_Y
```

(Blendermann's C_N is written for gamma in [0, pi]; |gamma| extends it to
the other side as the mirror image.) The -y side is port in the NED (and
MMG) picture, y to starboard, in which Blendermann and Fossen write
gamma (a wind from starboard has gamma < 0 there); in the kernel's own
plane (y to port, counter-clockwise positive) it is starboard: the
numbers are the same, the picture is mirrored. Ship types: car_carrier,
cargo_loaded, cargo_container_on_deck, container_ship_loaded, destroyer,
diving_support, drilling, ferry, fishing, lng_tanker, offshore_supply,
passenger_liner, research, speed_boat, tanker_loaded, tanker_ballast,
tender.

coefficients = { kind = \"table\", angles_deg = [...], c_x = [...], c_y
= [...], c_n = [...] } takes measured coefficients at angles covering the
full circle (at least 4, strictly increasing, spanning less than 360
degrees), interpolated periodically by cubic Hermite segments with
centred slopes (continuous, with continuous slope).

rho_air (kg/m^3) is 1.224 (air at 15 C, sea level) when not given. The relative wind
sees the velocity over ground, current or not. gusts = { times = [...],
speeds = [...] } makes the speed change in time (linear between the times,
held outside them); from Rust, Wind::with_wind_fn takes any function of
time for the speed and the direction.

Keys: speed, coming_from | coming_from_deg, frontal_area, lateral_area, length,
rho_air, coefficients, gusts."
    };
}

/// Blendermann's (1994) ship types, with his `CD_t`, `CD_l,AF` at the bow
/// and the stern, and `delta` (Fossen 2021, table in ch. 10.1.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum BlendermannShip {
    CarCarrier,
    CargoLoaded,
    CargoContainerOnDeck,
    ContainerShipLoaded,
    Destroyer,
    DivingSupport,
    Drilling,
    Ferry,
    Fishing,
    LngTanker,
    OffshoreSupply,
    PassengerLiner,
    Research,
    SpeedBoat,
    TankerLoaded,
    TankerBallast,
    Tender,
}

impl BlendermannShip {
    /// `(CD_t, CD_l,AF bow, CD_l,AF stern, delta)`. The drilling vessel's
    /// `CD_l,AF` are the middles of Blendermann's ranges (0.70-1.00,
    /// 0.75-1.10).
    #[must_use]
    pub fn coefficients(self) -> (f64, f64, f64, f64) {
        use BlendermannShip::*;
        match self {
            CarCarrier => (0.95, 0.55, 0.60, 0.80),
            CargoLoaded => (0.85, 0.65, 0.55, 0.40),
            CargoContainerOnDeck => (0.85, 0.55, 0.50, 0.40),
            ContainerShipLoaded => (0.90, 0.55, 0.55, 0.40),
            Destroyer => (0.85, 0.60, 0.65, 0.65),
            DivingSupport => (0.90, 0.60, 0.80, 0.55),
            Drilling => (1.00, 0.85, 0.925, 0.10),
            Ferry => (0.90, 0.45, 0.50, 0.80),
            Fishing => (0.95, 0.70, 0.70, 0.40),
            LngTanker => (0.70, 0.60, 0.65, 0.50),
            OffshoreSupply => (0.90, 0.55, 0.80, 0.55),
            PassengerLiner => (0.90, 0.40, 0.40, 0.80),
            Research => (0.85, 0.55, 0.65, 0.60),
            SpeedBoat => (0.90, 0.55, 0.60, 0.60),
            TankerLoaded => (0.70, 0.90, 0.55, 0.40),
            TankerBallast => (0.70, 0.75, 0.55, 0.40),
            Tender => (0.85, 0.55, 0.55, 0.65),
        }
    }
}

/// Where a [`Wind`] model's coefficients come from.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum WindCoefficients {
    /// Blendermann's parametric model for a ship type.
    Blendermann {
        /// The ship type.
        ship: BlendermannShip,
        /// Centroid of the lateral area ahead of midship (m).
        s_l: f64,
    },
    /// A table over the full circle.
    Table {
        /// Relative wind angles (degrees), strictly increasing, spanning
        /// less than 360 degrees.
        angles_deg: Vec<f64>,
        /// `C_X` at each angle.
        c_x: Vec<f64>,
        /// `C_Y` at each angle.
        c_y: Vec<f64>,
        /// `C_N` at each angle.
        c_n: Vec<f64>,
    },
}

/// The most points a coefficient table may hold.
pub const MAX_TABLE_POINTS: usize = 100_000;

/// The parameters of a [`Wind`] model (scenario keys, Python keywords).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindParameters {
    /// True wind speed (m/s), >= 0.
    pub speed: f64,
    /// Direction the wind comes from (rad), as the heading is measured; 0
    /// when neither it nor `coming_from_deg` is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coming_from: Option<f64>,
    /// Direction the wind comes from (degrees).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coming_from_deg: Option<f64>,
    /// Frontal projected area `A_F` (m^2), > 0.
    pub frontal_area: f64,
    /// Lateral projected area `A_L` (m^2), > 0.
    pub lateral_area: f64,
    /// Length overall `L_oa` (m), > 0.
    pub length: f64,
    /// Air density (kg/m^3); 1.224 when not given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rho_air: Option<f64>,
    /// The coefficients.
    pub coefficients: WindCoefficients,
    /// Gusts: the wind's speed at times (s) in place of `speed`, linear
    /// in between, held before the first and after the last time.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gusts: Option<Gusts>,
}

/// A wind speed that changes in time: `speeds` (m/s, >= 0) at `times` (s,
/// strictly increasing), linear in between.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gusts {
    /// The times (s).
    pub times: Vec<f64>,
    /// The speeds (m/s).
    pub speeds: Vec<f64>,
}

/// A user's wind in time, `t -> (speed, coming_from)` (m/s, rad).
pub type WindFn = std::sync::Arc<dyn Fn(f64) -> (f64, f64) + Send + Sync>;

/// A wind that changes in time: a series, or a user's function.
#[derive(Clone)]
enum InTime {
    Series(crate::numeric::schedule::Schedule),
    Function(WindFn),
}

impl PartialEq for InTime {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Self::Series(a), Self::Series(b)) => a == b,
            (Self::Function(a), Self::Function(b)) => std::sync::Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

impl std::fmt::Debug for InTime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Series(s) => f.debug_tuple("Series").field(s).finish(),
            Self::Function(_) => f.write_str("Function(..)"),
        }
    }
}

/// Density of air at 15 C and sea level (kg/m^3), as Fossen (2021) gives it.
pub const RHO_AIR: f64 = 1.224;

#[doc = doc_wind!()]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "WindParameters", into = "WindParameters")]
pub struct Wind {
    p: WindParameters,
    from: f64,
    rho_air: f64,
    /// Where the coefficients come from, ready to evaluate.
    source: Source,
    /// The wind in time, if it changes.
    #[serde(skip)]
    in_time: Option<InTime>,
}

/// A [`WindCoefficients`] ready to evaluate.
#[derive(Debug, Clone, PartialEq)]
enum Source {
    /// Blendermann's `(CD_t, CD_l,AF bow, CD_l,AF stern, delta)` and `s_l`.
    Blendermann([f64; 4], f64),
    /// The table's angles (rad) and `[C_X, C_Y, C_N]` at each, with the
    /// Hermite slopes.
    Table(Periodic),
}

/// A periodic cubic Hermite interpolant of three coefficient rows.
#[derive(Debug, Clone, PartialEq)]
struct Periodic {
    x: Vec<f64>,
    y: Vec<[f64; 3]>,
    slope: Vec<[f64; 3]>,
}

impl Periodic {
    /// Through `(x_i, y_i)` (x in rad, strictly increasing, spanning less
    /// than 2 pi), with slopes of the centred differences across each point
    /// (the neighbours taken around the circle).
    fn new(x: Vec<f64>, y: Vec<[f64; 3]>) -> Self {
        let n = x.len();
        let at = |i: isize| -> (f64, [f64; 3]) {
            let k = i.rem_euclid(n as isize) as usize;
            let turns = i.div_euclid(n as isize) as f64;
            (x[k] + turns * TAU, y[k])
        };
        let slope = (0..n as isize)
            .map(|i| {
                let ((xa, ya), (xb, yb)) = (at(i - 1), at(i + 1));
                std::array::from_fn(|c| (yb[c] - ya[c]) / (xb - xa))
            })
            .collect();
        Self { x, y, slope }
    }

    /// The three coefficients at `g` (rad, any turn).
    fn eval(&self, g: f64) -> [f64; 3] {
        let n = self.x.len();
        let x0 = self.x[0];
        let g = x0 + (g - x0).rem_euclid(TAU);
        // The segment [x_i, x_{i+1}] holding g (the last wraps to x_0 + 2 pi).
        let i = self.x.partition_point(|&xi| xi <= g).saturating_sub(1);
        let (j, xb) = if i + 1 < n {
            (i + 1, self.x[i + 1])
        } else {
            (0, x0 + TAU)
        };
        let h = xb - self.x[i];
        let s = (g - self.x[i]) / h;
        let (h00, h10) = (
            (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s),
            s * (1.0 - s) * (1.0 - s),
        );
        let (h01, h11) = (s * s * (3.0 - 2.0 * s), s * s * (s - 1.0));
        std::array::from_fn(|c| {
            h00 * self.y[i][c]
                + h10 * h * self.slope[i][c]
                + h01 * self.y[j][c]
                + h11 * h * self.slope[j][c]
        })
    }
}

impl TryFrom<WindParameters> for Wind {
    type Error = Error;
    fn try_from(p: WindParameters) -> Result<Self> {
        non_negative("speed", p.speed)?;
        let from = finite(
            "coming_from",
            radians("coming_from", p.coming_from, p.coming_from_deg)?.unwrap_or(0.0),
        )?;
        positive("frontal_area", p.frontal_area)?;
        positive("lateral_area", p.lateral_area)?;
        positive("length", p.length)?;
        let rho_air = positive("rho_air", p.rho_air.unwrap_or(RHO_AIR))?;
        let source = match &p.coefficients {
            WindCoefficients::Blendermann { ship, s_l } => {
                let (cd_t, bow, stern, delta) = ship.coefficients();
                Source::Blendermann([cd_t, bow, stern, delta], finite("coefficients.s_l", *s_l)?)
            }
            WindCoefficients::Table {
                angles_deg,
                c_x,
                c_y,
                c_n,
            } => Source::Table(table(angles_deg, c_x, c_y, c_n)?),
        };
        let in_time = match &p.gusts {
            None => None,
            Some(g) => {
                // The schedule's own names (times, values) as the keys of
                // `gusts` (times, speeds).
                let at = |e: Error| {
                    e.renamed(|f| format!("gusts.{}", f.replacen("values", "speeds", 1)))
                };
                let series = crate::numeric::schedule::Schedule::new(
                    g.times.clone(),
                    g.speeds.clone(),
                    crate::numeric::schedule::Interpolation::Linear,
                )
                .map_err(at)?;
                if let Some(i) = g.speeds.iter().position(|v| *v < 0.0) {
                    return Err(Error::InvalidParameter {
                        field: format!("gusts.speeds[{i}]"),
                        value: g.speeds[i],
                        rule: "must be >= 0",
                    });
                }
                Some(InTime::Series(series))
            }
        };
        Ok(Self {
            p: WindParameters {
                coming_from: Some(from),
                coming_from_deg: None,
                rho_air: Some(rho_air),
                ..p
            },
            from,
            rho_air,
            source,
            in_time,
        })
    }
}

/// A validated coefficient table.
fn table(angles_deg: &[f64], c_x: &[f64], c_y: &[f64], c_n: &[f64]) -> Result<Periodic> {
    let n = angles_deg.len();
    if !(4..=MAX_TABLE_POINTS).contains(&n) {
        return Err(Error::WrongLength {
            field: "coefficients.angles_deg".into(),
            expected: format!("4 to {MAX_TABLE_POINTS} angles over the full circle"),
            got: n,
        });
    }
    for (name, column) in [("c_x", c_x), ("c_y", c_y), ("c_n", c_n)] {
        if column.len() != n {
            return Err(Error::WrongLength {
                field: format!("coefficients.{name}"),
                expected: format!("{n} values, one per angle"),
                got: column.len(),
            });
        }
        finite_entries(&format!("coefficients.{name}"), column)?;
    }
    finite_entries("coefficients.angles_deg", angles_deg)?;
    if let Some(i) = angles_deg.windows(2).position(|w| !(w[1] > w[0])) {
        return Err(Error::InvalidParameter {
            field: format!("coefficients.angles_deg[{}]", i + 1),
            value: angles_deg[i + 1],
            rule: "must be > the angle before it (angles strictly increasing)",
        });
    }
    if !(angles_deg[n - 1] - angles_deg[0] < 360.0) {
        return Err(Error::InvalidParameter {
            field: format!("coefficients.angles_deg[{}]", n - 1),
            value: angles_deg[n - 1],
            rule:
                "must be less than 360 degrees from the first angle (the circle closes by itself)",
        });
    }
    let x = angles_deg.iter().map(|a| a.to_radians()).collect();
    let y = (0..n).map(|i| [c_x[i], c_y[i], c_n[i]]).collect();
    Ok(Periodic::new(x, y))
}

described!(Wind, WindParameters, doc_wind!(), held in p);

impl Wind {
    /// The coefficients `(C_X, C_Y, C_N)` at the relative wind angle `gamma` (rad).
    #[must_use]
    pub fn coefficients(&self, gamma: f64) -> (f64, f64, f64) {
        match &self.source {
            Source::Table(t) => {
                let [cx, cy, cn] = t.eval(gamma);
                (cx, cy, cn)
            }
            &Source::Blendermann([cd_t, bow, stern, delta], s_l) => {
                // gamma within [-pi, pi].
                let g = (gamma + PI).rem_euclid(TAU) - PI;
                let cd_l_af = if g.abs() <= FRAC_PI_2 { bow } else { stern };
                let cd_l = cd_l_af * self.p.frontal_area / self.p.lateral_area;
                let s2 = (2.0 * g).sin();
                let den = 1.0 - 0.5 * delta * (1.0 - cd_l / cd_t) * s2 * s2;
                let c_x = -cd_l_af * g.cos() / den;
                let c_y = cd_t * g.sin() / den;
                let c_n = (s_l / self.p.length - 0.18 * (g.abs() - FRAC_PI_2)) * c_y;
                (c_x, c_y, c_n)
            }
        }
    }

    /// The same wind changing in time as `f` gives it, `t -> (speed,
    /// coming_from)` (m/s, rad), in place of its speed, direction and gusts
    /// (its parameter record keeps the mean ones). A speed below 0 or not
    /// finite stops a run as unstable.
    #[must_use]
    pub fn with_wind_fn(mut self, f: WindFn) -> Self {
        self.in_time = Some(InTime::Function(f));
        self
    }

    /// The true wind `(speed, coming_from)` at `t` (NaN where a user's
    /// function gives a speed below 0 or not finite).
    #[must_use]
    pub fn true_wind(&self, t: f64) -> (f64, f64) {
        match &self.in_time {
            None => (self.p.speed, self.from),
            Some(InTime::Series(s)) => (s.value(t), self.from),
            Some(InTime::Function(f)) => match f(t) {
                (v, from) if v >= 0.0 && v.is_finite() && from.is_finite() => (v, from),
                _ => (f64::NAN, f64::NAN),
            },
        }
    }

    /// The relative wind `(V_rw, gamma)` (m/s, rad) at time `t` and `state`.
    #[must_use]
    pub fn relative_wind(&self, t: f64, state: &State) -> (f64, f64) {
        let (speed, from) = self.true_wind(t);
        let (s, c) = (from - state[2]).sin_cos();
        let (u_rw, v_rw) = (state[3] + speed * c, state[4] + speed * s);
        (u_rw.hypot(v_rw), -v_rw.atan2(u_rw))
    }
}

impl ForceModel for Wind {
    fn force(&self, t: f64, state: &State) -> Vector3<f64> {
        let (v_rw, gamma) = self.relative_wind(t, state);
        let (c_x, c_y, c_n) = self.coefficients(gamma);
        let q = 0.5 * self.rho_air * v_rw * v_rw;
        let a_l = self.p.lateral_area;
        Vector3::new(
            q * c_x * self.p.frontal_area,
            q * c_y * a_l,
            q * c_n * a_l * self.p.length,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::forces::Described;

    const RHO: f64 = 1.224;

    fn tanker(coming_from: f64) -> Wind {
        Wind::try_from(WindParameters {
            speed: 20.0,
            coming_from: Some(coming_from),
            coming_from_deg: None,
            frontal_area: 1000.0,
            lateral_area: 4000.0,
            length: 300.0,
            rho_air: None,
            coefficients: WindCoefficients::Blendermann {
                ship: BlendermannShip::TankerLoaded,
                s_l: 10.0,
            },
            gusts: None,
        })
        .unwrap()
    }

    fn at_rest() -> State {
        State::zeros()
    }

    #[test]
    fn blendermanns_loads_worked_by_hand_at_four_angles() {
        // Tanker, loaded: CD_t = 0.70, CD_l,AF = 0.90 (bow) and 0.55
        // (stern), delta = 0.40. q = 1/2 rho V^2 with V = 20 m/s.
        let q = 0.5 * RHO * 400.0;
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * b.abs().max(1.0);
        // Head wind: gamma = 0, C_X = -0.90, no side force.
        let f = tanker(0.0).force(0.0, &at_rest());
        assert!(close(f.x, q * -0.90 * 1000.0), "{f}");
        assert!(f.y.abs() < 1e-9 && f.z.abs() < 1e-6, "{f}");
        // From the +y side: gamma = -pi/2, C_Y = -0.70 (pushed to -y),
        // C_N = (10/300 - 0) C_Y.
        let f = tanker(FRAC_PI_2).force(0.0, &at_rest());
        assert!(f.x.abs() < 1e-6, "{f}");
        assert!(close(f.y, q * -0.70 * 4000.0), "{f}");
        assert!(
            close(f.z, q * (10.0 / 300.0) * -0.70 * 4000.0 * 300.0),
            "{f}"
        );
        // From the bow quarter on the -y side: gamma = pi/4, sin^2(2 gamma)
        // = 1: den = 1 - 0.2 (1 - 0.225 / 0.70), CD_l = 0.90 * 1000 / 4000.
        let den = 1.0 - 0.2 * (1.0 - 0.225 / 0.70);
        let (c, s) = (FRAC_PI_4.cos(), FRAC_PI_4.sin());
        let f = tanker(-FRAC_PI_4).force(0.0, &at_rest());
        assert!(close(f.x, q * (-0.90 * c / den) * 1000.0), "{f}");
        let c_y = 0.70 * s / den;
        assert!(close(f.y, q * c_y * 4000.0), "{f}");
        let c_n = (10.0 / 300.0 - 0.18 * (FRAC_PI_4 - FRAC_PI_2)) * c_y;
        assert!(close(f.z, q * c_n * 4000.0 * 300.0), "{f}");
        // From astern: the stern's CD_l,AF, pushed ahead.
        let f = tanker(PI).force(0.0, &at_rest());
        assert!(close(f.x, q * 0.55 * 1000.0), "{f}");
    }

    #[test]
    fn the_relative_wind_is_the_air_seen_from_the_moving_ship() {
        // Calm air, the ship at 5 m/s ahead: a head wind of 5 m/s.
        let mut w = tanker(0.0);
        w.p.speed = 0.0;
        let s = State::from([0.0, 0.0, 0.3, 5.0, 0.0, 0.0]);
        assert_eq!(w.relative_wind(0.0, &s), (5.0, -0.0));
        // A true wind from the heading's direction, on a ship at rest
        // turned to it: a head wind too.
        let w = tanker(0.3);
        let (v, g) = w.relative_wind(0.0, &State::from([0.0, 0.0, 0.3, 0.0, 0.0, 0.0]));
        assert!((v - 20.0).abs() < 1e-12 && g.abs() < 1e-12);
        // The moment is odd in gamma: mirror images from either side.
        let (a, b) = (
            tanker(1.0).force(0.0, &at_rest()),
            tanker(-1.0).force(0.0, &at_rest()),
        );
        assert!((a.x - b.x).abs() < 1e-6 && (a.y + b.y).abs() < 1e-6 && (a.z + b.z).abs() < 1e-3);
    }

    fn table_of(f: impl Fn(f64) -> f64, n: usize) -> Wind {
        let angles: Vec<f64> = (0..n)
            .map(|i| -180.0 + 360.0 * i as f64 / n as f64)
            .collect();
        let c: Vec<f64> = angles.iter().map(|a| f(a.to_radians())).collect();
        Wind::try_from(WindParameters {
            coefficients: WindCoefficients::Table {
                angles_deg: angles,
                c_x: c.clone(),
                c_y: c.iter().map(|v| 2.0 * v).collect(),
                c_n: c.iter().map(|v| -v).collect(),
            },
            ..tanker(0.0).parameters()
        })
        .unwrap()
    }

    #[test]
    fn a_table_is_met_at_its_angles_and_closes_smoothly_around_the_circle() {
        let w = table_of(|g| (g).cos() + 0.3 * (2.0 * g).sin(), 36);
        // At each node, the node's values.
        for i in 0..36 {
            let g = (-180.0 + 10.0 * i as f64).to_radians();
            let (cx, cy, cn) = w.coefficients(g);
            let want = g.cos() + 0.3 * (2.0 * g).sin();
            assert!((cx - want).abs() < 1e-12 && (cy - 2.0 * want).abs() < 1e-12);
            assert!((cn + want).abs() < 1e-12);
            // Periodic: a turn later, the same.
            assert!((w.coefficients(g + TAU).0 - cx).abs() < 1e-12);
        }
        // Between nodes, within the cubic's error of the smooth function,
        // across the wrap (175 to 185 deg) as anywhere.
        for deg in [5.0, 93.0, 177.5, 182.5, -177.5, 359.0] {
            let g = f64::to_radians(deg);
            let want = g.cos() + 0.3 * (2.0 * g).sin();
            assert!(
                (w.coefficients(g).0 - want).abs() < 2e-3,
                "{deg}: {}",
                w.coefficients(g).0
            );
        }
        let (l, r) = (w.coefficients(PI - 1e-9).0, w.coefficients(-PI + 1e-9).0);
        assert!((l - r).abs() < 1e-6, "{l} vs {r}");
    }

    /// A table need not start at -180 deg: one from -100 deg on (every 20
    /// deg) is met at its nodes, whichever turn the angle is given in.
    #[test]
    fn a_table_starting_anywhere_is_met_at_its_angles() {
        let angles: Vec<f64> = (0..18).map(|i| -100.0 + 20.0 * f64::from(i)).collect();
        let c: Vec<f64> = angles.iter().map(|a| a.to_radians().sin()).collect();
        let w = Wind::try_from(WindParameters {
            coefficients: WindCoefficients::Table {
                angles_deg: angles.clone(),
                c_x: c.clone(),
                c_y: c.clone(),
                c_n: c.clone(),
            },
            ..tanker(0.0).parameters()
        })
        .unwrap();
        for (a, want) in angles.iter().zip(&c) {
            for turn in [-1.0, 0.0, 1.0] {
                let g = a.to_radians() + turn * TAU;
                assert!(
                    (w.coefficients(g).0 - want).abs() < 1e-12,
                    "{a} deg, turn {turn}"
                );
            }
        }
    }

    /// Winds in time compare as their series, or as the same function;
    /// a function is shown by name only.
    #[test]
    fn winds_in_time_compare_by_series_or_by_function() {
        let f: WindFn = std::sync::Arc::new(|t: f64| (20.0, 0.01 * t));
        let (a, b) = (
            tanker(0.0).with_wind_fn(f.clone()),
            tanker(0.0).with_wind_fn(f),
        );
        assert_eq!(a, b);
        let other = tanker(0.0).with_wind_fn(std::sync::Arc::new(|t: f64| (20.0, 0.01 * t)));
        assert_ne!(a, other);
        let gusty = |v: f64| {
            Wind::try_from(WindParameters {
                gusts: Some(Gusts {
                    times: vec![0.0, 10.0],
                    speeds: vec![10.0, v],
                }),
                ..tanker(0.0).parameters()
            })
            .unwrap()
        };
        assert_eq!(gusty(30.0), gusty(30.0));
        assert_ne!(gusty(30.0), gusty(31.0));
        assert_ne!(gusty(30.0), a);
        assert!(format!("{a:?}").contains("Function(..)"));
        assert!(format!("{:?}", gusty(30.0)).contains("Series("));
    }

    #[test]
    fn gusts_change_the_speed_in_time_and_a_function_changes_both() {
        let gusty = Wind::try_from(WindParameters {
            gusts: Some(Gusts {
                times: vec![0.0, 10.0, 20.0],
                speeds: vec![10.0, 30.0, 20.0],
            }),
            ..tanker(0.0).parameters()
        })
        .unwrap();
        assert_eq!(gusty.true_wind(-5.0).0, 10.0);
        assert_eq!(gusty.true_wind(5.0).0, 20.0);
        assert_eq!(gusty.true_wind(15.0).0, 25.0);
        assert_eq!(gusty.true_wind(99.0).0, 20.0);
        // At 20 m/s it is the steady 20 m/s wind.
        let steady = tanker(0.0).force(0.0, &at_rest());
        assert_eq!(gusty.force(50.0, &at_rest()), steady);
        let veering = tanker(0.0).with_wind_fn(std::sync::Arc::new(|t: f64| (20.0, 0.01 * t)));
        assert_eq!(veering.true_wind(100.0), (20.0, 1.0));
        assert_eq!(veering.force(0.0, &at_rest()), steady);
        let broken = tanker(0.0).with_wind_fn(std::sync::Arc::new(|_| (-1.0, 0.0)));
        assert!(broken.force(0.0, &at_rest()).x.is_nan());
        let bad = Wind::try_from(WindParameters {
            gusts: Some(Gusts {
                times: vec![0.0, 1.0],
                speeds: vec![1.0, -1.0],
            }),
            ..tanker(0.0).parameters()
        });
        assert_eq!(bad.unwrap_err().field(), Some("gusts.speeds[1]"));
    }

    #[test]
    fn bad_wind_is_refused_by_name() {
        let field = |p: WindParameters| Wind::try_from(p).unwrap_err().field().map(str::to_owned);
        let base = tanker(0.0).parameters();
        assert_eq!(
            field(WindParameters {
                speed: -1.0,
                ..base.clone()
            })
            .as_deref(),
            Some("speed")
        );
        assert_eq!(
            field(WindParameters {
                length: 0.0,
                ..base.clone()
            })
            .as_deref(),
            Some("length")
        );
        assert_eq!(
            field(WindParameters {
                coming_from: Some(f64::NAN),
                ..base.clone()
            })
            .as_deref(),
            Some("coming_from")
        );
        let table = |angles: Vec<f64>, n: usize| WindParameters {
            coefficients: WindCoefficients::Table {
                angles_deg: angles,
                c_x: vec![0.0; n],
                c_y: vec![0.0; n],
                c_n: vec![0.0; n],
            },
            ..base.clone()
        };
        assert_eq!(
            field(table(vec![0.0, 90.0, 180.0], 3)).as_deref(),
            Some("coefficients.angles_deg")
        );
        assert_eq!(
            field(table(vec![0.0, 90.0, 90.0, 180.0], 4)).as_deref(),
            Some("coefficients.angles_deg[2]")
        );
        assert_eq!(
            field(table(vec![0.0, 90.0, 180.0, 360.0], 4)).as_deref(),
            Some("coefficients.angles_deg[3]")
        );
        assert_eq!(
            field(table(vec![0.0, 90.0, 180.0, 270.0], 3)).as_deref(),
            Some("coefficients.c_x")
        );
        // The value named is the offending angle; a table reaching 360
        // degrees from a first angle below 0 is refused too.
        let err = Wind::try_from(table(vec![0.0, 90.0, 45.0, 180.0], 4)).unwrap_err();
        assert!(
            matches!(err, Error::InvalidParameter { ref field, value, .. }
                if field == "coefficients.angles_deg[2]" && value == 45.0),
            "{err}"
        );
        assert_eq!(
            field(table(vec![-90.0, 0.0, 90.0, 270.0], 4)).as_deref(),
            Some("coefficients.angles_deg[3]")
        );
        assert!(Wind::try_from(table(vec![-90.0, 0.0, 90.0, 260.0], 4)).is_ok());
    }

    /// A wind keeps its parameters as it resolved them: the angle in
    /// radians (given in degrees here), no degrees left, the air's density
    /// (the default, none given); built again from them it is the same wind.
    #[test]
    fn a_wind_gives_back_its_resolved_parameters() {
        let given = WindParameters {
            coming_from: None,
            coming_from_deg: Some(30.0),
            rho_air: None,
            ..tanker(0.0).parameters()
        };
        let wind = Wind::try_from(given).unwrap();
        let back = wind.parameters();
        assert_eq!(back.coming_from, Some(30f64.to_radians()));
        assert_eq!(back.coming_from_deg, None);
        assert_eq!(back.rho_air, Some(RHO_AIR));
        let again = Wind::try_from(back).unwrap();
        let s = State::from([0.0, 0.0, 0.3, 2.0, 0.5, 0.01]);
        assert_eq!(again.force(0.0, &s), wind.force(0.0, &s));
    }

    /// A gust may fall to a calm (0 m/s), not below.
    #[test]
    fn a_gust_may_fall_to_a_calm() {
        let gusts = |speeds: Vec<f64>| WindParameters {
            gusts: Some(Gusts {
                times: vec![0.0, 10.0],
                speeds,
            }),
            ..tanker(0.0).parameters()
        };
        let calm = Wind::try_from(gusts(vec![0.0, 5.0])).unwrap();
        assert_eq!(calm.true_wind(0.0).0, 0.0);
        assert_eq!(calm.force(0.0, &at_rest()), Vector3::zeros());
        assert!(Wind::try_from(gusts(vec![-1e-9, 5.0])).is_err());
    }
}
