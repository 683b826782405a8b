//! Estimates of a ship's hydrodynamic coefficients from its main
//! particulars, for when no captive-model tests exist: the surge added mass
//! of Söding (1982), the linear manoeuvring derivatives of Clarke, Gedling
//! & Hine (1983), a slender-body strip estimate of the sway and yaw added
//! mass from section data, and a complete vessel from `L, B, T, C_B` and a
//! speed ([`vessel_from_particulars`]).
//!
//! Non-dimensional derivatives are in the prime system: masses over
//! `1/2 rho L^3` (times `L` for each yaw index: `Y'_rdot` over `1/2 rho
//! L^4`, `N'_rdot` over `1/2 rho L^5`), damping over `1/2 rho L^2 U` (times
//! `L` likewise).
//!
//! What they are worth: Clarke's formulas are regressions on model tests of
//! conventional merchant hulls (rotating-arm and planar-motion tests);
//! Söding's is a fit for ships. Both are first estimates for hulls of
//! conventional proportions (`L/B` of about 4 to 8, `B/T` of 2 to 4, `C_B`
//! of 0.5 to 0.85), not for catamarans, planing or very unusual hulls.
//! Strip theory holds for slender hulls (`L/B` large) away from the ends.

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::body::added_mass::{AddedMass, HydroDerivatives};
use crate::body::RigidBody;
use crate::error::{positive, Error, Result};
use crate::forces::{BodyForce, LinearDamping, QuadraticDamping};
use crate::vessel::{AddedMassTerms, Vessel};

/// Sea water's density used when none is given (kg/m^3).
pub const RHO_SEA: f64 = 1025.0;

/// The kinematic viscosity of sea water at 15 C (m^2/s), for the friction
/// line.
pub const NU_SEA: f64 = 1.19e-6;

/// The most stations a strip estimate may take.
pub const MAX_STATIONS: usize = 10_000;

/// Söding's (1982) surge added mass of a ship of mass `mass` (kg) and
/// length `l` (m) in water of density `rho` (kg/m^3):
/// `A_11 = -X_udot = 2.7 rho nabla^(5/3) / L^2`, `nabla = m / rho` (kg).
///
/// # Errors
/// An argument not finite and > 0.
pub fn soding_surge_added_mass(mass: f64, l: f64, rho: f64) -> Result<f64> {
    let (m, l, rho) = (
        positive("mass", mass)?,
        positive("l", l)?,
        positive("rho", rho)?,
    );
    let nabla = m / rho;
    Ok(2.7 * rho * nabla.powf(5.0 / 3.0) / (l * l))
}

/// The linear manoeuvring derivatives of Clarke, Gedling & Hine (1983),
/// non-dimensional (prime system, see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[allow(missing_docs)]
pub struct ClarkeDerivatives {
    pub y_vdot: f64,
    pub y_rdot: f64,
    pub n_vdot: f64,
    pub n_rdot: f64,
    pub y_v: f64,
    pub y_r: f64,
    pub n_v: f64,
    pub n_r: f64,
}

/// Clarke, Gedling & Hine (1983, Trans. RINA 125, 45-68): the sway and yaw
/// derivatives of a hull of length `l`, beam `b` and draught `t` (m) and
/// block coefficient `c_b`, with `S = pi (T/L)^2`:
///
/// ```text
/// Y'_vdot = -S (1 + 0.16 C_B B/T - 5.1 (B/L)^2)     Y'_v = -S (1 + 0.4 C_B B/T)
/// Y'_rdot = -S (0.67 B/L - 0.0033 (B/T)^2)          Y'_r = -S (-1/2 + 2.2 B/L - 0.08 B/T)
/// N'_vdot = -S (1.1 B/L - 0.041 B/T)                N'_v = -S (1/2 + 2.4 T/L)
/// N'_rdot = -S (1/12 + 0.017 C_B B/T - 0.33 B/L)    N'_r = -S (1/4 + 0.039 B/T - 0.56 B/L)
/// ```
///
/// `Y'_rdot` and `N'_vdot` differ: the added mass they give is not
/// symmetric (a fitted one, [`AddedMass::fitted`]). The damping
/// derivatives were measured on the hull moving through the water: they
/// hold the added mass's linear inertial terms, so that a vessel made of
/// them carries no `C_A` ([`AddedMassTerms::None`]).
///
/// # Errors
/// A dimension not finite and > 0, or `c_b` outside `(0, 1]`.
pub fn clarke_1983(l: f64, b: f64, t: f64, c_b: f64) -> Result<ClarkeDerivatives> {
    let (l, b, t) = (positive("l", l)?, positive("b", b)?, positive("t", t)?);
    let c_b = block_coefficient(c_b)?;
    let s = std::f64::consts::PI * (t / l).powi(2);
    let (bl, bt, tl) = (b / l, b / t, t / l);
    Ok(ClarkeDerivatives {
        y_vdot: -s * (1.0 + 0.16 * c_b * bt - 5.1 * bl * bl),
        y_rdot: -s * (0.67 * bl - 0.0033 * bt * bt),
        n_vdot: -s * (1.1 * bl - 0.041 * bt),
        n_rdot: -s * (1.0 / 12.0 + 0.017 * c_b * bt - 0.33 * bl),
        y_v: -s * (1.0 + 0.4 * c_b * bt),
        y_r: -s * (-0.5 + 2.2 * bl - 0.08 * bt),
        n_v: -s * (0.5 + 2.4 * tl),
        n_r: -s * (0.25 + 0.039 * bt - 0.56 * bl),
    })
}

impl ClarkeDerivatives {
    /// The dimensional acceleration derivatives of a ship of length `l`
    /// (m) in water of density `rho` (kg/m^3), `X_udot` (not Clarke's)
    /// given: kg, kg m, kg m^2 (see the [module docs](self) for the scale).
    #[must_use]
    pub fn acceleration_derivatives(&self, l: f64, rho: f64, x_udot: f64) -> HydroDerivatives {
        let q = 0.5 * rho * l.powi(3);
        HydroDerivatives {
            x_udot,
            y_vdot: q * self.y_vdot,
            y_rdot: q * l * self.y_rdot,
            n_vdot: q * l * self.n_vdot,
            n_rdot: q * l * l * self.n_rdot,
            ..HydroDerivatives::default()
        }
    }

    /// The dimensional linear damping matrix in sway and yaw of a ship of
    /// length `l` (m) at the speed `u` (m/s) in water of density `rho`:
    /// `D = -1/2 rho L^2 U [[0, 0, 0], [0, Y'_v, L Y'_r], [0, L N'_v, L^2 N'_r]]`
    /// (`tau = -D nu`; N s/m, N s, N m s).
    #[must_use]
    pub fn damping(&self, l: f64, rho: f64, u: f64) -> Matrix3<f64> {
        let q = 0.5 * rho * l * l * u;
        -q * Matrix3::new(
            0.0,
            0.0,
            0.0,
            0.0,
            self.y_v,
            l * self.y_r,
            0.0,
            l * self.n_v,
            l * l * self.n_r,
        )
    }
}

/// One station of a strip estimate: its position along the hull `x` (m,
/// from the reference point, forward positive), its draught `t` (m) and
/// the sectional sway added-mass coefficient `c` of its shape (1 for the
/// ellipses, among them the circle and the flat plate).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Station {
    /// Position (m).
    pub x: f64,
    /// Draught (m), >= 0.
    pub t: f64,
    /// Sectional coefficient, >= 0 (1: an elliptic section).
    pub c: f64,
}

/// The slender-body (strip) estimate of the sway and yaw added mass from
/// section data: each section's two-dimensional sway added mass is that of
/// its double body (the free surface a rigid wall, the manoeuvring limit)
/// halved, `a_22(x) = c(x) rho pi t(x)^2 / 2` (an ellipse of vertical
/// semi-axis `t` in sway: its beam does not enter), and along the hull
///
/// ```text
/// m22 = int a_22 dx,   m23 = int x a_22 dx,   m33 = int x^2 a_22 dx
/// ```
///
/// by the trapezoidal rule over `stations` (in increasing `x`). A body
/// deeply submerged (`submerged`: its whole section in the fluid, `t` its
/// half height) takes the whole double body, `c rho pi t^2`. No surge
/// added mass (strip theory has none: see [`soding_surge_added_mass`]).
///
/// # Errors
/// Fewer than 2 stations or more than [`MAX_STATIONS`]; a station not
/// finite, `t` or `c` negative, or `x` not increasing.
pub fn strip_added_mass(stations: &[Station], rho: f64, submerged: bool) -> Result<AddedMass> {
    let rho = positive("rho", rho)?;
    if !(2..=MAX_STATIONS).contains(&stations.len()) {
        return Err(Error::WrongLength {
            field: "stations".into(),
            expected: format!("2 to {MAX_STATIONS} stations"),
            got: stations.len(),
        });
    }
    for (i, s) in stations.iter().enumerate() {
        crate::error::finite(&format!("stations[{i}].x"), s.x)?;
        crate::error::non_negative(&format!("stations[{i}].t"), s.t)?;
        crate::error::non_negative(&format!("stations[{i}].c"), s.c)?;
        if i > 0 && !(s.x > stations[i - 1].x) {
            return Err(Error::InvalidParameter {
                field: format!("stations[{i}].x"),
                value: s.x,
                rule: "must be greater than the station before it",
            });
        }
    }
    let half = if submerged { 1.0 } else { 0.5 };
    let a22 = |s: &Station| half * s.c * rho * std::f64::consts::PI * s.t * s.t;
    let (mut m22, mut m23, mut m33) = (0.0, 0.0, 0.0);
    for w in stations.windows(2) {
        let dx = w[1].x - w[0].x;
        let (f0, f1) = (a22(&w[0]), a22(&w[1]));
        m22 += 0.5 * dx * (f0 + f1);
        m23 += 0.5 * dx * (w[0].x * f0 + w[1].x * f1);
        m33 += 0.5 * dx * (w[0].x * w[0].x * f0 + w[1].x * w[1].x * f1);
    }
    AddedMass::symmetric_body(0.0, m22, m23, m33)
}

/// The ITTC 1957 model-ship correlation line, `C_F = 0.075 / (log10 Re -
/// 2)^2`, at the Reynolds number `re` (> 100: the line's pole is at 100).
///
/// # Errors
/// `re` not finite and > 100.
pub fn ittc_1957(re: f64) -> Result<f64> {
    if !(re > 100.0 && re.is_finite()) {
        return Err(Error::InvalidParameter {
            field: "re".into(),
            value: re,
            rule: "must be finite and > 100 (the line's pole is at Re = 100)",
        });
    }
    Ok(0.075 / (re.log10() - 2.0).powi(2))
}

/// Hoerner's two-dimensional cross-flow drag coefficient of a section of
/// beam `b` and draught `t` (m), as a function of `b / (2 t)`: his curve as
/// digitised by Leite, Aranha, Umeda & de Conti (Applied Ocean Research 20
/// (1998) 145-156) and tabulated in Fossen's Marine Systems Simulator
/// (`Hoerner.m`), interpolated linearly between its 20 points
/// (`b / (2 t)` from 0.0109 to 4.003: 1.97 for a flat plate down to 0.56
/// for a wide, shallow section).
///
/// # Errors
/// `b` or `t` not finite and > 0, or `b / (2 t)` outside the curve.
pub fn hoerner_cd(b: f64, t: f64) -> Result<f64> {
    const CURVE: [(f64, f64); 20] = [
        (0.0108623, 1.96608),
        (0.176606, 1.96573),
        (0.353025, 1.89756),
        (0.451863, 1.78718),
        (0.472838, 1.58374),
        (0.492877, 1.27862),
        (0.493252, 1.21082),
        (0.558473, 1.08356),
        (0.646401, 0.998631),
        (0.833589, 0.87959),
        (0.988002, 0.828415),
        (1.30807, 0.759941),
        (1.63918, 0.691442),
        (1.85998, 0.657076),
        (2.31288, 0.630693),
        (2.59998, 0.596186),
        (3.00877, 0.586846),
        (3.45075, 0.585909),
        (3.7379, 0.559877),
        (4.00309, 0.559315),
    ];
    let ratio = positive("b", b)? / (2.0 * positive("t", t)?);
    let (first, last) = (CURVE[0].0, CURVE[CURVE.len() - 1].0);
    if !(first..=last).contains(&ratio) {
        return Err(Error::InvalidParameter {
            field: "b / (2 t)".into(),
            value: ratio,
            rule: "must be within Hoerner's curve, 0.0108623 to 4.00309",
        });
    }
    // The segment [x_i, x_i+1] holding the ratio (the first for the first
    // point): ratio is within the curve, so the point found is 0 to 19.
    let i = CURVE.partition_point(|p| p.0 < ratio).max(1) - 1;
    let ((x0, y0), (x1, y1)) = (CURVE[i], CURVE[i + 1]);
    Ok(y0 + (y1 - y0) * (ratio - x0) / (x1 - x0))
}

/// Mumford's wetted surface of a hull, `S = 1.025 L (C_B B + 1.7 T)` (m^2).
#[must_use]
pub fn mumford_wetted_surface(l: f64, b: f64, t: f64, c_b: f64) -> f64 {
    1.025 * l * (c_b * b + 1.7 * t)
}

/// A ship's main particulars: what [`vessel_from_particulars`] builds a
/// vessel from. Lengths in m, speed in m/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Particulars {
    /// Length between perpendiculars `L`.
    pub l: f64,
    /// Beam `B`.
    pub b: f64,
    /// Draught `T`.
    pub t: f64,
    /// Block coefficient `C_B = nabla / (L B T)`, in `(0, 1]`.
    pub c_b: f64,
    /// The speed the linear derivatives are made dimensional at, and held
    /// by a constant thrust (m/s), > 0.
    pub speed: f64,
    /// Mass (kg); default `rho C_B L B T`.
    #[serde(default)]
    pub mass: Option<f64>,
    /// Longitudinal position of the CG from midship (m); default 0.
    #[serde(default)]
    pub x_g: Option<f64>,
    /// Radius of gyration in yaw about the CG (m); default `0.25 L`.
    #[serde(default)]
    pub r_66: Option<f64>,
    /// Water density (kg/m^3); default [`RHO_SEA`].
    #[serde(default)]
    pub rho: Option<f64>,
    /// The form factor `k` of the resistance, `(1 + k)` times the
    /// friction; default 0.1.
    #[serde(default)]
    pub form_factor: Option<f64>,
}

/// A complete vessel from main particulars, about midship, all from the
/// estimates of this module:
///
/// * body: `m` (default `rho C_B L B T`), `x_G`, `I_zG = m r_66^2`;
/// * added mass: `X_udot` of Söding, `Y_vdot, Y_rdot, N_vdot, N_rdot` of
///   Clarke as fitted (non-symmetric), with [`AddedMassTerms::None`] (the
///   damping derivatives hold the added mass's linear inertial terms; the
///   rigid body's `C_RB` stays);
/// * sway-yaw damping: Clarke's `Y_v, Y_r, N_v, N_r` at `speed` (a
///   [`LinearDamping`], valid near that speed);
/// * surge resistance: `R = 1/2 rho S (1 + k) C_F u |u|` with Mumford's
///   wetted surface and the ITTC 1957 line at `speed` (a
///   [`QuadraticDamping`]), and a constant thrust equal to it at `speed`
///   (a [`BodyForce`]), so that the ship runs straight at `speed`.
///
/// No rudder: add one ([`Rudder`](crate::forces::Rudder)). A first
/// estimate for conventional hulls (see the [module docs](self) for what
/// the formulas are worth); measured coefficients are always better.
///
/// # Errors
/// A particular not finite and > 0 (`x_g` finite, `form_factor` >= 0), or
/// `c_b` outside `(0, 1]`.
pub fn vessel_from_particulars(p: &Particulars) -> Result<Vessel> {
    let (l, b, t) = (
        positive("l", p.l)?,
        positive("b", p.b)?,
        positive("t", p.t)?,
    );
    let c_b = block_coefficient(p.c_b)?;
    let u = positive("speed", p.speed)?;
    let rho = positive("rho", p.rho.unwrap_or(RHO_SEA))?;
    let mass = positive("mass", p.mass.unwrap_or(rho * c_b * l * b * t))?;
    let x_g = crate::error::finite("x_g", p.x_g.unwrap_or(0.0))?;
    let r_66 = positive("r_66", p.r_66.unwrap_or(0.25 * l))?;
    let k = crate::error::non_negative("form_factor", p.form_factor.unwrap_or(0.1))?;
    let body = RigidBody::new(mass, x_g, 0.0, mass * r_66 * r_66)?;
    let clarke = clarke_1983(l, b, t, c_b)?;
    let x_udot = -soding_surge_added_mass(mass, l, rho)?;
    let added = AddedMass::fitted(&clarke.acceleration_derivatives(l, rho, x_udot))?;
    let c_f = ittc_1957(u * l / NU_SEA)?;
    let x_uu = 0.5 * rho * mumford_wetted_surface(l, b, t, c_b) * (1.0 + k) * c_f;
    Ok(Vessel::with_terms(body, added, AddedMassTerms::None)?
        .with_force(LinearDamping::new(clarke.damping(l, rho, u))?)
        .with_force(QuadraticDamping::new(x_uu, 0.0, 0.0)?)
        .with_force(BodyForce::new(x_uu * u * u, 0.0, 0.0)?))
}

/// Checks a block coefficient: in `(0, 1]`.
fn block_coefficient(c_b: f64) -> Result<f64> {
    if c_b > 0.0 && c_b <= 1.0 {
        Ok(c_b)
    } else {
        Err(Error::InvalidParameter {
            field: "c_b".into(),
            value: c_b,
            rule: "must be in (0, 1]: the displaced volume over L B T",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn soding_is_its_formula() {
        // 1025 kg/m^3, nabla = 8 m^3, L = 10 m: 2.7 * 1025 * 32 / 100.
        let a = soding_surge_added_mass(8.0 * 1025.0, 10.0, 1025.0).unwrap();
        assert_relative_eq!(a, 2.7 * 1025.0 * 32.0 / 100.0, max_relative = 1e-14);
        assert!(soding_surge_added_mass(-1.0, 10.0, 1025.0).is_err());
    }

    #[test]
    fn clarke_without_beam_is_the_flat_plate_and_jones_slender_wing() {
        // B -> 0: Y'_vdot = Y'_v = -pi (T/L)^2. Dimensional: the added mass
        // of a vertical flat plate of draught T (its double body of span
        // 2T halved), rho pi T^2 L / 2; and the lift of Jones' slender wing
        // of span 2T halved, Y_v = -1/2 rho U pi T^2 (C_L_alpha = pi A / 2).
        let (l, t, rho, u) = (50.0, 2.0, 1000.0, 3.0);
        let d = clarke_1983(l, 1e-9, t, 0.7).unwrap();
        let m22 = -d.acceleration_derivatives(l, rho, 0.0).y_vdot;
        let plate = AddedMass::flat_plate(t, rho, l).unwrap().m22() / 2.0;
        assert_relative_eq!(m22, plate, max_relative = 1e-6);
        let y_v = -d.damping(l, rho, u)[(1, 1)];
        assert_relative_eq!(
            y_v,
            -0.5 * rho * u * std::f64::consts::PI * t * t,
            max_relative = 1e-6
        );
        // The rest are the paper's formulas at a worked point (B/L = 0.16,
        // B/T = 2.5, T/L = 0.064, C_B = 0.8).
        let c = clarke_1983(100.0, 16.0, 6.4, 0.8).unwrap();
        let s = std::f64::consts::PI * 0.064f64.powi(2);
        let want = [
            (c.y_vdot, -s * (1.0 + 0.16 * 0.8 * 2.5 - 5.1 * 0.0256)),
            (c.y_rdot, -s * (0.67 * 0.16 - 0.0033 * 6.25)),
            (c.n_vdot, -s * (1.1 * 0.16 - 0.041 * 2.5)),
            (
                c.n_rdot,
                -s * (1.0 / 12.0 + 0.017 * 0.8 * 2.5 - 0.33 * 0.16),
            ),
            (c.y_v, -s * (1.0 + 0.4 * 0.8 * 2.5)),
            (c.y_r, -s * (-0.5 + 2.2 * 0.16 - 0.08 * 2.5)),
            (c.n_v, -s * (0.5 + 2.4 * 0.064)),
            (c.n_r, -s * (0.25 + 0.039 * 2.5 - 0.56 * 0.16)),
        ];
        for (got, want) in want {
            assert_relative_eq!(got, want, max_relative = 1e-12);
        }
        // Dimensional: the scales of the module docs.
        let (l, rho, u) = (100.0, 1025.0, 5.0);
        let d = c.acceleration_derivatives(l, rho, -7.0);
        let q = 0.5 * rho * l * l * l;
        assert_eq!(d.x_udot, -7.0);
        assert_relative_eq!(d.y_rdot, q * l * c.y_rdot, max_relative = 1e-14);
        assert_relative_eq!(d.n_vdot, q * l * c.n_vdot, max_relative = 1e-14);
        assert_relative_eq!(d.n_rdot, q * l * l * c.n_rdot, max_relative = 1e-14);
        let dm = c.damping(l, rho, u);
        let qu = 0.5 * rho * l * l * u;
        assert_relative_eq!(dm[(1, 2)], -qu * l * c.y_r, max_relative = 1e-14);
        assert_relative_eq!(dm[(2, 1)], -qu * l * c.n_v, max_relative = 1e-14);
        assert_relative_eq!(dm[(2, 2)], -qu * l * l * c.n_r, max_relative = 1e-14);
        assert!(c.y_rdot != c.n_vdot, "not symmetric");
        let e = clarke_1983(100.0, 16.0, 6.4, 1.2).unwrap_err();
        assert!(e.to_string().starts_with("c_b = 1.2"), "{e}");
    }

    #[test]
    fn strips_of_a_slender_spheroid_tend_to_the_exact_added_mass() {
        // A submerged prolate spheroid of semi-axes a, b: R(x) = b sqrt(1 -
        // x^2/a^2). Strips give rho pi int R^2 = (4/3) rho pi a b^2 in sway
        // (k2 = 1), Lamb's exact value is k2 of it: the ratio tends to 1 as
        // the body gets slender, and the yaw one likewise (k' = 1).
        let rho = 1000.0;
        let mut last = f64::INFINITY;
        for ratio in [5.0, 10.0, 20.0, 40.0] {
            let (a, b) = (ratio, 1.0);
            let n = 4001;
            let stations: Vec<Station> = (0..n)
                .map(|i| {
                    let x = -a + 2.0 * a * i as f64 / (n - 1) as f64;
                    Station {
                        x,
                        t: b * (1.0 - (x / a).powi(2)).max(0.0).sqrt(),
                        c: 1.0,
                    }
                })
                .collect();
            let strip = strip_added_mass(&stations, rho, true).unwrap();
            let exact = AddedMass::prolate_spheroid(a, b, rho).unwrap();
            let slender = 4.0 / 3.0 * rho * std::f64::consts::PI * a * b * b;
            assert_relative_eq!(strip.m22(), slender, max_relative = 1e-5);
            assert_relative_eq!(strip.m33(), slender * a * a / 5.0, max_relative = 1e-5);
            assert!(strip.m23().abs() < 1e-9 * strip.m33());
            let gap = strip.m22() / exact.m22() - 1.0;
            assert!(gap > 0.0 && gap < last, "a/b = {ratio}: {gap}");
            last = gap;
        }
        assert!(last < 0.01, "{last}");
        // A surface ship takes half its double body: a circle section of
        // radius R is rho pi R^2 / 2 per metre, whatever its beam.
        let half = strip_added_mass(
            &[
                Station {
                    x: 0.0,
                    t: 2.0,
                    c: 1.0,
                },
                Station {
                    x: 3.0,
                    t: 2.0,
                    c: 1.0,
                },
            ],
            rho,
            false,
        )
        .unwrap();
        assert_relative_eq!(
            half.m22(),
            3.0 * rho * std::f64::consts::PI * 2.0,
            max_relative = 1e-14
        );
        assert_relative_eq!(half.m23(), half.m22() * 1.5, max_relative = 1e-14);
        // A section coefficient scales its section's added mass.
        let lewis = strip_added_mass(
            &[
                Station {
                    x: 0.0,
                    t: 2.0,
                    c: 0.8,
                },
                Station {
                    x: 3.0,
                    t: 2.0,
                    c: 0.8,
                },
            ],
            rho,
            false,
        )
        .unwrap();
        assert_relative_eq!(lewis.m22(), 0.8 * half.m22(), max_relative = 1e-14);
    }

    #[test]
    fn strip_input_is_checked_by_station() {
        let st = |x: f64, t: f64| Station { x, t, c: 1.0 };
        let e = strip_added_mass(&[st(0.0, 1.0)], 1000.0, false).unwrap_err();
        assert!(
            e.to_string().starts_with("stations: expected 2 to 10000"),
            "{e}"
        );
        let e = strip_added_mass(&[st(0.0, 1.0), st(0.0, 1.0)], 1000.0, false).unwrap_err();
        assert!(e.to_string().starts_with("stations[1].x = 0"), "{e}");
        let e = strip_added_mass(&[st(0.0, 1.0), st(1.0, -1.0)], 1000.0, false).unwrap_err();
        assert!(e.to_string().starts_with("stations[1].t = -1"), "{e}");
    }

    #[test]
    fn hoerners_curve_is_its_table_between_and_at_its_points() {
        // At a point: b/(2t) = 0.988002 gives 0.828415.
        assert_relative_eq!(
            hoerner_cd(0.988002, 0.5).unwrap(),
            0.828415,
            max_relative = 1e-12
        );
        // Halfway between two points, halfway between their values.
        let x = 0.5 * (1.30807 + 1.63918);
        let want = 0.5 * (0.759941 + 0.691442);
        assert_relative_eq!(
            hoerner_cd(2.0 * x, 1.0).unwrap(),
            want,
            max_relative = 1e-12
        );
        // The ends, and beyond them nothing.
        assert_relative_eq!(
            hoerner_cd(4.00309, 0.5).unwrap(),
            0.559315,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            hoerner_cd(0.0108623, 0.5).unwrap(),
            1.96608,
            max_relative = 1e-12
        );
        let e = hoerner_cd(10.0, 0.5).unwrap_err();
        assert!(e.to_string().starts_with("b / (2 t) = 10"), "{e}");
        assert!(hoerner_cd(1e-3, 1.0).is_err() && hoerner_cd(1.0, 0.0).is_err());
    }

    #[test]
    fn the_friction_line_and_the_wetted_surface_are_their_formulas() {
        assert_relative_eq!(ittc_1957(1e7).unwrap(), 0.075 / 25.0, max_relative = 1e-14);
        assert!(ittc_1957(100.0).is_err() && ittc_1957(f64::NAN).is_err());
        assert_relative_eq!(
            mumford_wetted_surface(100.0, 16.0, 6.0, 0.7),
            102.5 * (11.2 + 10.2)
        );
    }
}
