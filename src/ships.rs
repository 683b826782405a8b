//! Ships with published coefficients, each with its source and what it is
//! valid for.
//!
//! * [`kvlcc2`]: the KVLCC2 tanker in the MMG standard method, at any
//!   Froude scale of the 7 m model of Yasukawa & Yoshimura (2015).
//! * [`mariner`]: the Mariner class cargo ship, a Taylor-series (Abkowitz)
//!   model from planar-motion-mechanism tests (Chislett & Strom-Tejsen
//!   1965), with its non-symmetric mass matrix.
//! * [`cybership2`]: CyberShip II, the 1:70 supply-ship model of control
//!   research (Skjetne, Smogeli & Fossen 2004), with its nonlinear damping.
//! * [`otter`]: the Otter USV (Fossen 2021), its planar model, with its
//!   propellers ([`otter_propellers`]).
//!
//! [`preset`] gives each by name with what a trial needs of it (service
//! speed, steering gear, the scale to full scale): the scenario files'
//! `[vessel] preset`, the command line's `--vessel` and Python's `preset`.

use crate::added_mass::AddedMass;
use crate::body::RigidBody;
use crate::error::{positive, Error, Result};
use crate::forces::{
    Abkowitz, AbkowitzParameters, BodyForce, CrossFlowDrag, CrossFlowDragParameters, LinearDamping,
    Mmg, MmgHull, MmgParameters, MmgPropeller, MmgRudder, NonlinearDamping,
    NonlinearDampingParameters,
};
use crate::vessel::{AddedMassTerms, Vessel};
use crate::HydroDerivatives;

/// The names [`preset`] knows.
pub const PRESETS: [&str; 4] = ["kvlcc2", "mariner", "cybership2", "otter"];

/// A ship with published coefficients, as a trial takes it.
#[derive(Debug, Clone)]
pub struct Preset {
    /// The vessel, at the scale asked for.
    pub vessel: Vessel,
    /// Its service (approach) speed at that scale (m/s); none for a craft
    /// with no manoeuvring model (its trials need one).
    pub speed: Option<f64>,
    /// Its steering gear's rate at that scale (rad/s), likewise.
    pub rudder_rate: Option<f64>,
    /// The factor from this scale to the full-scale ship (lengths): what
    /// the IMO criteria judge.
    pub full_scale: f64,
}

/// The preset ship `name` (one of [`PRESETS`]) at `scale` (KVLCC2: times
/// the 7 m model, 45.714 the 320 m ship; the others: as published only,
/// 1); `None`: the full-scale ship (KVLCC2's 320 m, the others as
/// published). CyberShip II and the Otter have no manoeuvring model (no
/// rudder model): they come with no trial speed or steering gear.
///
/// # Errors
/// [`Error::InvalidArgument`] naming `preset` for an unknown name, or
/// `scale` for one the preset does not have.
pub fn preset(name: &str, scale: Option<f64>) -> Result<Preset> {
    match name {
        "kvlcc2" => {
            let s = positive("scale", scale.unwrap_or(KVLCC2_FULL_SCALE))?;
            Ok(Preset {
                vessel: kvlcc2(s)?,
                speed: Some(kvlcc2_service_speed(s)),
                rudder_rate: Some(kvlcc2_rudder_rate(s)),
                full_scale: KVLCC2_FULL_SCALE / s,
            })
        }
        "mariner" => {
            as_published(scale)?;
            Ok(Preset {
                vessel: mariner()?,
                speed: Some(MARINER_NOMINAL_SPEED),
                rudder_rate: Some(MARINER_RUDDER_RATE),
                full_scale: 1.0,
            })
        }
        "cybership2" | "otter" => {
            as_published(scale)?;
            Ok(Preset {
                vessel: if name == "otter" {
                    otter()?
                } else {
                    cybership2()?
                },
                speed: None,
                rudder_rate: None,
                full_scale: 1.0,
            })
        }
        other => Err(Error::InvalidArgument {
            field: "preset".into(),
            reason: format!("{other:?} is not a preset; expected one of {PRESETS:?}"),
        }),
    }
}

/// Checks that a preset published at one scale is asked for at it (1, or
/// none given).
fn as_published(scale: Option<f64>) -> Result<()> {
    match scale.filter(|&s| s != 1.0) {
        Some(s) => Err(Error::InvalidParameter {
            field: "scale".into(),
            value: s,
            rule: "this preset is the craft as published only (scale 1)",
        }),
        None => Ok(()),
    }
}

/// The scale of the full-scale KVLCC2 (L_pp = 320 m) against the 7 m model
/// (SIMMAN 2008).
pub const KVLCC2_FULL_SCALE: f64 = 45.714;

/// KVLCC2's service speed at full scale, 15.5 kn (m/s).
pub const KVLCC2_SERVICE_SPEED_FULL_SCALE: f64 = 15.5 * 1852.0 / 3600.0;

/// The KVLCC2 MMG model at the scale of the 7 m model (Yasukawa & Yoshimura,
/// J. Mar. Sci. Technol. 20 (2015) 37-52, tables 1-4: also shipmmg's test
/// fixture), with the rudder amidships and `n = 10` 1/s (set the controls
/// with [`Mmg::with_controls`]). The propeller sits at `x'_P = -0.48`, the
/// paper's value (some codes use -0.690, which puts it behind the stern).
#[must_use]
pub fn kvlcc2_mmg_model_scale() -> MmgParameters {
    MmgParameters {
        l: 7.0,
        d: 0.46,
        rho: 1025.0,
        hull: MmgHull {
            r_0: 0.022,
            x_vv: -0.040,
            x_vr: 0.002,
            x_rr: 0.011,
            x_vvvv: 0.771,
            y_v: -0.315,
            y_r: 0.083,
            y_vvv: -1.607,
            y_vvr: 0.379,
            y_vrr: -0.391,
            y_rrr: 0.008,
            n_v: -0.137,
            n_r: -0.049,
            n_vvv: -0.030,
            n_vvr: -0.294,
            n_vrr: 0.055,
            n_rrr: -0.013,
        },
        propeller: MmgPropeller {
            d_p: 0.216,
            t_p: 0.220,
            w_p0: 0.40,
            x_p: -0.48,
            k_0: 0.2931,
            k_1: -0.2753,
            k_2: -0.1385,
            c_1: 2.0,
            c_2_plus: 1.6,
            c_2_minus: 1.1,
        },
        rudder: MmgRudder {
            area: 0.0539,
            h_r: 0.345,
            t_r: 0.387,
            a_h: 0.312,
            x_h: -0.464,
            x_r: -0.500,
            epsilon: 1.09,
            kappa: 0.50,
            l_r: -0.710,
            gamma_plus: 0.640,
            gamma_minus: 0.395,
            f_alpha: 2.747,
        },
        delta: None,
        delta_deg: None,
        n: 10.0,
    }
}

/// KVLCC2 at `scale` times the 7 m model (1: the model, L_pp = 7 m;
/// [`KVLCC2_FULL_SCALE`]: the ship, L_pp = 320 m), Froude-scaled: lengths by
/// `scale`, masses by `scale^3`, inertias by `scale^5`; the non-dimensional
/// coefficients are the model's. Midship is the reference point; the vessel
/// carries the MMG added-mass terms (no Munk moment) and one [`Mmg`] force
/// with the rudder amidships and the propeller at the approach speed of the
/// service speed (15.5 kn at full scale, 1.18 m/s at model scale):
///
/// ```text
/// m = rho 3.27 m^3 scale^3,  x_G = 0.25 m scale,  I_zG = m (0.25 L)^2
/// m_x = 0.022 (1/2 rho L^2 d),  m_y = 0.223 (1/2 rho L^2 d),  J_z = 0.011 (1/2 rho L^4 d)
/// ```
///
/// Valid ahead, for manoeuvres in deep calm water at speeds near the
/// service speed (the captive tests' range).
///
/// # Errors
/// `scale` not finite and > 0.
pub fn kvlcc2(scale: f64) -> Result<Vessel> {
    let s = positive("scale", scale)?;
    let p = kvlcc2_mmg_model_scale();
    let rho = p.rho;
    let (l, d) = (p.l * s, p.d * s);
    let scaled = MmgParameters {
        l,
        d,
        propeller: MmgPropeller {
            d_p: p.propeller.d_p * s,
            ..p.propeller
        },
        rudder: MmgRudder {
            area: p.rudder.area * s * s,
            h_r: p.rudder.h_r * s,
            ..p.rudder
        },
        ..p
    };
    let mass = rho * 3.27 * s.powi(3);
    let body = RigidBody::new(mass, 0.25 * s, 0.0, mass * (0.25 * l).powi(2))?;
    let q = 0.5 * rho * l * l * d;
    let added = AddedMass::symmetric_body(0.022 * q, 0.223 * q, 0.0, 0.011 * q * l * l)?;
    let mmg = Mmg::try_from(scaled)?;
    let n = mmg.approach_propeller_speed(kvlcc2_service_speed(s))?;
    Ok(
        Vessel::with_terms(body, added, AddedMassTerms::Mmg)?
            .with_force(mmg.with_controls(0.0, n)?),
    )
}

/// KVLCC2's steering-gear rate at `scale` times the 7 m model (rad/s): 2.32
/// deg/s at full scale (SIMMAN 2008), 15.68 deg/s at model scale,
/// Froude-scaled by `sqrt(45.714 / scale)`.
#[must_use]
pub fn kvlcc2_rudder_rate(scale: f64) -> f64 {
    2.32f64.to_radians() * (KVLCC2_FULL_SCALE / scale).sqrt()
}

/// KVLCC2's service speed at `scale` times the 7 m model (m/s): 15.5 kn at
/// full scale, Froude-scaled by `sqrt(scale / 45.714)`.
#[must_use]
pub fn kvlcc2_service_speed(scale: f64) -> f64 {
    KVLCC2_SERVICE_SPEED_FULL_SCALE * (scale / KVLCC2_FULL_SCALE).sqrt()
}

/// The Mariner's length between perpendiculars (m).
pub const MARINER_LENGTH: f64 = 160.93;

/// The Mariner's nominal speed, 15 kn (m/s): the speed its coefficients
/// were expanded about.
pub const MARINER_NOMINAL_SPEED: f64 = 7.7175;

/// The Mariner's steering gear: 40 deg at most (rad) ...
pub const MARINER_MAX_RUDDER: f64 = 40.0 * std::f64::consts::PI / 180.0;

/// ... moved at 5 deg/s at most (rad/s).
pub const MARINER_RUDDER_RATE: f64 = 5.0 * std::f64::consts::PI / 180.0;

/// The Mariner's mass and inertia, non-dimensional (over `1/2 rho L^3`
/// and `1/2 rho L^5`; `x'_G` over `L`): `m'`, `I'_z` (about midship), `x'_G`.
const MARINER_BODY: (f64, f64, f64) = (798e-5, 39.2e-5, -0.023);

/// The Mariner's acceleration derivatives, non-dimensional:
/// `X'_udot, Y'_vdot, Y'_rdot, N'_vdot, N'_rdot`.
const MARINER_ACCELERATION: [f64; 5] = [-42e-5, -748e-5, -9.354e-5, 4.646e-5, -43.8e-5];

/// The Mariner class cargo ship's Abkowitz model: the coefficients of
/// Chislett & Strom-Tejsen (1965, Hydro- and Aerodynamics Laboratory,
/// Lyngby, report Hy-5) as Fossen's Marine Systems Simulator gives them
/// (`mariner.m`), at `U_0` = 15 kn, with the rudder at `delta`. The
/// source's rudder is positive to port; here it is positive to starboard
/// (the MMG convention of this library), so every term odd in `delta`
/// has its sign changed (`Y'_delta = -278e-5`: a rudder to starboard
/// pushes the stern to port and turns the ship to starboard).
#[must_use]
pub fn mariner_parameters() -> AbkowitzParameters {
    let t = |e: &[(&str, f64)]| {
        e.iter()
            .map(|&(k, v)| {
                let odd_in_delta = k.matches('d').count() % 2 == 1;
                (k.to_string(), if odd_in_delta { -v } else { v } * 1e-5)
            })
            .collect()
    };
    #[rustfmt::skip]
    let x = t(&[
        ("u", -184.0), ("uu", -110.0), ("uuu", -215.0), ("vv", -899.0), ("rr", 18.0),
        ("rv", 798.0), ("dd", -95.0), ("udd", -190.0), ("vd", 93.0), ("uvd", 93.0),
    ]);
    #[rustfmt::skip]
    let y = t(&[
        ("v", -1160.0), ("r", -499.0), ("vvv", -8078.0), ("vvr", 15356.0), ("uv", -1160.0),
        ("ur", -499.0), ("d", 278.0), ("ddd", -90.0), ("ud", 556.0), ("uud", 278.0),
        ("vdd", -4.0), ("vvd", 1190.0), ("0", -4.0), ("u", -8.0), ("uu", -4.0),
    ]);
    #[rustfmt::skip]
    let n = t(&[
        ("v", -264.0), ("r", -166.0), ("vvv", 1636.0), ("vvr", -5483.0), ("uv", -264.0),
        ("ur", -166.0), ("d", -139.0), ("ddd", 45.0), ("ud", -278.0), ("uud", -139.0),
        ("vdd", 13.0), ("vvd", -489.0), ("0", 3.0), ("u", 6.0), ("uu", 3.0),
    ]);
    AbkowitzParameters {
        l: MARINER_LENGTH,
        rho: 1025.0,
        u0: MARINER_NOMINAL_SPEED,
        x,
        y,
        n,
        delta: None,
        delta_deg: None,
    }
}

/// The Mariner class cargo ship (L_pp = 160.93 m, about 17,000 t) as a
/// vessel: the Abkowitz model of [`mariner_parameters`], the rudder
/// amidships, and its mass matrix exactly as fitted, non-symmetric
/// (`m' x'_G - Y'_rdot != m' x'_G - N'_vdot`), with the
/// [`taylor`](AddedMassTerms::Taylor) terms (no `C(nu) nu`: its rigid-body
/// terms are in the coefficients, `X'_vr = m'`). Midship is the reference
/// point; with `q = 1/2 rho L^3` (rho = 1025 kg/m^3):
///
/// ```text
/// m = 798e-5 q,  x_G = -0.023 L,  I_z (about midship) = 39.2e-5 q L^2
/// X_udot = -42e-5 q,  Y_vdot = -748e-5 q,  Y_rdot = -9.354e-5 q L,
/// N_vdot = 4.646e-5 q L,  N_rdot = -43.8e-5 q L^2
/// ```
///
/// Valid ahead near 15 kn (its coefficients are expanded about it), in
/// deep calm water; its steering gear is [`MARINER_MAX_RUDDER`] at
/// [`MARINER_RUDDER_RATE`]. It has no propeller model: a [`Ship`](crate::ship::Ship)
/// of it keeps `n` at the nominal 1.
///
/// # Errors
/// None in practice (the parameters are fixed); the `Result` is that of
/// the constructors.
pub fn mariner() -> Result<Vessel> {
    let p = mariner_parameters();
    let q = 0.5 * p.rho * p.l.powi(3);
    let l = p.l;
    let (m, i_z, x_g) = MARINER_BODY;
    let (mass, x_g) = (m * q, x_g * l);
    // I_z is about midship: the body's own inertia is what is left.
    let body = RigidBody::new(mass, x_g, 0.0, i_z * q * l * l - mass * x_g * x_g)?;
    let [xu, yv, yr, nv, nr] = MARINER_ACCELERATION;
    let added = AddedMass::fitted(&HydroDerivatives {
        x_udot: xu * q,
        y_vdot: yv * q,
        y_rdot: yr * q * l,
        n_vdot: nv * q * l,
        n_rdot: nr * q * l * l,
        ..HydroDerivatives::default()
    })?;
    Ok(Vessel::with_terms(body, added, AddedMassTerms::Taylor)?.with_force(Abkowitz::try_from(p)?))
}

/// CyberShip II's length (m): a 1:70 model of a supply ship.
pub const CYBERSHIP2_LENGTH: f64 = 1.255;

/// CyberShip II (Skjetne, Smogeli & Fossen, "A nonlinear ship manoeuvering
/// model: identification and adaptive control with experiments for a model
/// ship", Modeling, Identification and Control 25(1) (2004) 3-27, tables
/// 1, 2 and 4): a 1:70 model of a supply ship (L = 1.255 m, 23.8 kg) of
/// the NTNU Marine Cybernetics Laboratory, much used in control research.
/// About its centre point CO (the reference point here), with the full
/// added-mass terms and the identified nonlinear damping, in SI units:
///
/// ```text
/// m = 23.8 kg,  x_G = 0.046 m,  I_z (about CO) = 1.760 kg m^2
/// X_udot = -2.0,  Y_vdot = -10.0,  Y_rdot = N_vdot = 0,  N_rdot = -1.0
/// X = -0.72253 u - 1.32742 |u|u - 5.86643 u^3
/// Y = -0.88965 v - 36.47287 |v|v - 0.805 |r|v - 7.250 r - 0.845 |v|r - 3.450 |r|r
/// N = 0.03130 v + 3.95645 |v|v + 0.130 |r|v - 1.900 r + 0.080 |v|r - 0.750 |r|r
/// ```
///
/// No actuators: add the thrust of its propellers, rudders and bow
/// thruster as forces of your own (a constant [`BodyForce`], a function).
/// Valid at model scale, in calm water, at the low speeds of its
/// identification tests (of order 0.1 to 1 m/s).
///
/// # Errors
/// None in practice (the parameters are fixed).
pub fn cybership2() -> Result<Vessel> {
    let (m, x_g, i_z) = (23.8, 0.046, 1.760);
    let body = RigidBody::new(m, x_g, 0.0, i_z - m * x_g * x_g)?;
    let added = AddedMass::symmetric_body(2.0, 10.0, 0.0, 1.0)?;
    let t = |e: &[(&str, f64)]| e.iter().map(|&(k, v)| (k.to_string(), v)).collect();
    #[rustfmt::skip]
    let damping = NonlinearDamping::try_from(NonlinearDampingParameters {
        x: t(&[("u", -0.72253), ("|u|u", -1.32742), ("uuu", -5.86643)]),
        y: t(&[("v", -0.88965), ("|v|v", -36.47287), ("|r|v", -0.805),
               ("r", -7.250), ("|v|r", -0.845), ("|r|r", -3.450)]),
        n: t(&[("v", 0.03130), ("|v|v", 3.95645), ("|r|v", 0.130),
               ("r", -1.900), ("|v|r", 0.080), ("|r|r", -0.750)]),
    })?;
    Ok(Vessel::new(body, added)?.with_force(damping))
}

/// The Otter's length (m): Maritime Robotics' Otter USV, a 2 m catamaran.
pub const OTTER_LENGTH: f64 = 2.0;

/// The Otter's maximum speed, 6 kn (m/s): its data sheet's, which its
/// surge damping is set from.
pub const OTTER_MAX_SPEED: f64 = 6.0 * 0.5144;

/// The Otter's propellers' thrust coefficients (N s^2/rad^2, one propeller):
/// ahead and astern (bollard tests).
const OTTER_K_PROP: (f64, f64) = (0.02216 / 2.0, 0.01289 / 2.0);

/// The Otter's bollard thrusts (kgf, both propellers): ahead, astern.
const OTTER_BOLLARD: (f64, f64) = (24.4, 13.6);

/// The propellers' distance from the centre line (m).
const OTTER_Y_PROPELLER: f64 = 0.395;

/// The Otter USV (Maritime Robotics; Fossen, Handbook of Marine Craft
/// Hydrodynamics and Motion Control, 2nd ed. 2021, and the Marine Systems
/// Simulator's `otter.m`, 2024 revision), its planar model with no
/// payload, about its centre CO midships on the centre line:
///
/// ```text
/// m = 55 kg,  x_G = 0.2 m,  I_zG = m (0.25 L)^2,  L = 2 m
/// X_udot = -2.7 rho nabla^(5/3) / L^2 (Soding),  Y_vdot = -1.5 m,  N_rdot = -1.7 I_z (about CO)
/// X = X_u u,  X_u = -24.4 g / U_max  (U_max = 6 kn at the bollard thrust)
/// Y = -(M_22 / T_sway) v,  N = -(M_66 / T_yaw) (1 + 10 |r|) r,  T_sway = T_yaw = 1 s
/// ```
///
/// with the full added-mass terms (the Munk moment in), and the cross-flow
/// drag of one pontoon (beam 0.25 m, draught `T = nabla / (2 0.4 0.25 L)`,
/// 0.134 m, Hoerner's `c_d` of it) integrated exactly over the length (the
/// source sums 21 strips of `L/20`). Its two propellers are
/// [`otter_propellers`]. Valid for the planar motion of the unloaded boat
/// in calm water, up to its 6 kn (its roll, pitch and heave are left out).
///
/// # Errors
/// None in practice (the parameters are fixed).
pub fn otter() -> Result<Vessel> {
    let (rho, l, m, x_g) = (1025.0, OTTER_LENGTH, 55.0, 0.2);
    let g = 9.81;
    let j_g = m * (0.25 * l).powi(2);
    let i_z = j_g + m * x_g * x_g;
    let body = RigidBody::new(m, x_g, 0.0, j_g)?;
    let a11 = crate::estimate::soding_surge_added_mass(m, l, rho)?;
    let added = AddedMass::symmetric_body(a11, 1.5 * m, 0.0, 1.7 * i_z)?;
    let vessel = Vessel::new(body, added)?;
    let mm = vessel.mass_matrix();
    let (x_u, y_v, n_r) = (-24.4 * g / OTTER_MAX_SPEED, -mm[(1, 1)], -mm[(2, 2)]);
    let draught = m / rho / (2.0 * 0.4 * 0.25 * l);
    let yaw = NonlinearDamping::try_from(NonlinearDampingParameters {
        n: [("|r|r".to_string(), 10.0 * n_r)].into(),
        ..NonlinearDampingParameters::default()
    })?;
    let cross_flow = CrossFlowDrag::try_from(CrossFlowDragParameters {
        l,
        t: draught,
        c_d: crate::estimate::hoerner_cd(0.25, draught)?,
        rho,
        x_aft: None,
        x_fore: None,
    })?;
    Ok(vessel
        .with_force(LinearDamping::diagonal(-x_u, -y_v, -n_r)?)
        .with_force(yaw)
        .with_force(cross_flow))
}

/// The Otter's two propellers at `n_left` and `n_right` (rad/s) as a body
/// force: each thrusts `k n |n|` (`k` = 0.01108 N s^2 ahead, 0.006445
/// astern), 0.395 m either side of the centre line,
/// `tau = (T_l + T_r, 0, 0.395 (T_l - T_r))` (the left, port, propeller
/// turns the boat to starboard). Each is limited to the speeds of its
/// bollard thrusts, 24.4 kgf ahead and 13.6 kgf astern for the pair.
///
/// # Errors
/// A speed not finite or beyond its limits (named with them).
pub fn otter_propellers(n_left: f64, n_right: f64) -> Result<BodyForce> {
    let g = 9.81;
    let (k_pos, k_neg) = OTTER_K_PROP;
    let n_max = (0.5 * OTTER_BOLLARD.0 * g / k_pos).sqrt();
    let n_min = -(0.5 * OTTER_BOLLARD.1 * g / k_neg).sqrt();
    let thrust = |name: &str, n: f64| -> Result<f64> {
        let n = crate::error::finite(name, n)?;
        if !(n_min..=n_max).contains(&n) {
            return Err(Error::InvalidParameter {
                field: name.into(),
                value: n,
                rule: "must be within the Otter's propeller speeds, -101.7 to 103.9 rad/s",
            });
        }
        Ok(if n > 0.0 { k_pos } else { k_neg } * n * n.abs())
    };
    let (t_l, t_r) = (thrust("n_left", n_left)?, thrust("n_right", n_right)?);
    BodyForce::new(t_l + t_r, 0.0, OTTER_Y_PROPELLER * (t_l - t_r))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    /// Every KVLCC2 coefficient as Yasukawa & Yoshimura (2015) tabulate it,
    /// by its name in the paper, checked against a second transcription:
    /// shipmmg's KVLCC2 example (`shipmmg/mmg_3dof.py`), which holds the
    /// same values for all but `x'_P` (-0.650 there; see the preset's doc)
    /// and `C_1`, `C_2`, which it does not carry.
    #[test]
    fn kvlcc2_coefficients_are_the_published_tables() {
        let p = kvlcc2_mmg_model_scale();
        let (h, pr, r) = (p.hull, p.propeller, p.rudder);
        let published = [
            ("L_pp", p.l, 7.00),
            ("d", p.d, 0.46),
            ("R'_0", h.r_0, 0.022),
            ("X'_vv", h.x_vv, -0.040),
            ("X'_vr", h.x_vr, 0.002),
            ("X'_rr", h.x_rr, 0.011),
            ("X'_vvvv", h.x_vvvv, 0.771),
            ("Y'_v", h.y_v, -0.315),
            ("Y'_r", h.y_r, 0.083),
            ("Y'_vvv", h.y_vvv, -1.607),
            ("Y'_vvr", h.y_vvr, 0.379),
            ("Y'_vrr", h.y_vrr, -0.391),
            ("Y'_rrr", h.y_rrr, 0.008),
            ("N'_v", h.n_v, -0.137),
            ("N'_r", h.n_r, -0.049),
            ("N'_vvv", h.n_vvv, -0.030),
            ("N'_vvr", h.n_vvr, -0.294),
            ("N'_vrr", h.n_vrr, 0.055),
            ("N'_rrr", h.n_rrr, -0.013),
            ("D_P", pr.d_p, 0.216),
            ("t_P", pr.t_p, 0.220),
            ("w_P0", pr.w_p0, 0.40),
            ("x'_P", pr.x_p, -0.48),
            ("k_0", pr.k_0, 0.2931),
            ("k_1", pr.k_1, -0.2753),
            ("k_2", pr.k_2, -0.1385),
            ("C_1", pr.c_1, 2.0),
            ("C_2 (beta_P > 0)", pr.c_2_plus, 1.6),
            ("C_2 (beta_P < 0)", pr.c_2_minus, 1.1),
            ("A_R", r.area, 0.0539),
            ("H_R", r.h_r, 0.345),
            ("t_R", r.t_r, 0.387),
            ("a_H", r.a_h, 0.312),
            ("x'_H", r.x_h, -0.464),
            ("x'_R", r.x_r, -0.500),
            ("epsilon", r.epsilon, 1.09),
            ("kappa", r.kappa, 0.50),
            ("l'_R", r.l_r, -0.710),
            ("gamma_R (beta_R > 0)", r.gamma_plus, 0.640),
            ("gamma_R (beta_R < 0)", r.gamma_minus, 0.395),
            ("f_alpha", r.f_alpha, 2.747),
        ];
        for (name, preset, paper) in published {
            assert_eq!(preset, paper, "{name}");
        }
    }

    /// KVLCC2's mass matrix `M_RB + M_A` about midship, worked by hand at
    /// model scale from its doc formulas (rho = 1025, L = 7 m, d = 0.46 m:
    /// m = 3351.75 kg, `1/2 rho L^2 d` = 11551.75 kg), and Froude-scaled:
    /// masses by `s^3`, the sway-yaw coupling `m x_G` by `s^4`, the yaw
    /// inertia by `s^5`.
    #[test]
    fn kvlcc2_mass_matrix_is_its_formulas_and_scales_as_froude_says() {
        let model = kvlcc2(1.0).unwrap().mass_matrix();
        let m = 3351.75;
        let i_zg = m * 1.75 * 1.75;
        let j_mid = i_zg + m * 0.25 * 0.25;
        let q = 11551.75;
        let by_hand = Matrix3::new(
            m + 0.022 * q,
            0.0,
            0.0,
            0.0,
            m + 0.223 * q,
            m * 0.25,
            0.0,
            m * 0.25,
            j_mid + 0.011 * q * 49.0,
        );
        assert!(
            (model - by_hand).abs().max() < 1e-9 * by_hand.abs().max(),
            "{model} against {by_hand}"
        );
        let s: f64 = KVLCC2_FULL_SCALE;
        let ship = kvlcc2(s).unwrap().mass_matrix();
        for (i, j) in [(0, 0), (1, 1), (1, 2), (2, 1), (2, 2)] {
            let k = 3 + i32::from(i == 2) + i32::from(j == 2);
            let want = model[(i, j)] * s.powi(k);
            assert!(
                (ship[(i, j)] - want).abs() < 1e-12 * want.abs(),
                "({i}, {j}): {} against {want}",
                ship[(i, j)]
            );
        }
        for (i, j) in [(0, 1), (0, 2), (1, 0), (2, 0)] {
            assert_eq!(ship[(i, j)], 0.0, "({i}, {j})");
        }
    }

    /// KVLCC2's gear rate and service speed: 2.32 deg/s and 15.5 kn (7.974
    /// m/s) at full scale, the SIMMAN 2008 values, and Froude-scaled to the
    /// 7 m model by `sqrt(45.714)` = 6.7612: 15.686 deg/s and 1.1794 m/s.
    #[test]
    fn kvlcc2_gear_rate_and_service_speed_at_both_scales() {
        let full = KVLCC2_FULL_SCALE;
        let deg = |x: f64| x.to_degrees();
        assert!((deg(kvlcc2_rudder_rate(full)) - 2.32).abs() < 1e-12);
        assert!((deg(kvlcc2_rudder_rate(1.0)) - 15.686).abs() < 1e-3);
        assert!((kvlcc2_service_speed(full) - 7.974).abs() < 1e-3);
        assert!((kvlcc2_service_speed(1.0) - 1.1794).abs() < 1e-4);
    }
}
