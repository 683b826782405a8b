//! Presets of control research held to an independent re-derivation: each
//! model's equations written out here in the matrix form of its source
//! (Fossen's `M nudot + C(nu) nu + D(nu) nu = tau`, with `C_RB`, `C_A` and
//! `D` as their authors write them), against the kernel's accelerations.

use crate::common::sampler;

use nalgebra::{Matrix3, Vector3};

use hydrobody::forces::BodyForce;
use hydrobody::marine::presets::cybership2;
use hydrobody::{AddedMassTerms, State};

/// Skjetne, Smogeli & Fossen (2004): CyberShip II's `nudot` for `nu` and a
/// body-axis force `tau`, from the paper's tables and matrices.
fn skjetne_cybership2(nu: Vector3<f64>, tau: Vector3<f64>) -> Vector3<f64> {
    let (m, iz, xg) = (23.8, 1.760, 0.046);
    let (xudot, yvdot, yrdot, nvdot, nrdot) = (-2.0, -10.0, 0.0, 0.0, -1.0);
    let (xu, xuu, xuuu) = (-0.72253, -1.32742, -5.86643);
    let (yv, yvv, yrv, yr, yvr, yrr) = (-0.88965, -36.47287, -0.805, -7.250, -0.845, -3.450);
    let (nv, nvv, nrv, nr, nvr, nrr) = (0.03130, 3.95645, 0.130, -1.900, 0.080, -0.750);
    let (u, v, r) = (nu.x, nu.y, nu.z);
    let m_rb = Matrix3::new(m, 0.0, 0.0, 0.0, m, m * xg, 0.0, m * xg, iz);
    let m_a = -Matrix3::new(xudot, 0.0, 0.0, 0.0, yvdot, yrdot, 0.0, nvdot, nrdot);
    let c_rb = Matrix3::new(
        0.0,
        0.0,
        -m * (xg * r + v),
        0.0,
        0.0,
        m * u,
        m * (xg * r + v),
        -m * u,
        0.0,
    );
    let c13 = yvdot * v + 0.5 * (nvdot + yrdot) * r;
    let c_a = Matrix3::new(0.0, 0.0, c13, 0.0, 0.0, -xudot * u, -c13, xudot * u, 0.0);
    let d = Matrix3::new(
        -xu - xuu * u.abs() - xuuu * u * u,
        0.0,
        0.0,
        0.0,
        -yv - yvv * v.abs() - yrv * r.abs(),
        -yr - yvr * v.abs() - yrr * r.abs(),
        0.0,
        -nv - nvv * v.abs() - nrv * r.abs(),
        -nr - nvr * v.abs() - nrr * r.abs(),
    );
    (m_rb + m_a).try_inverse().unwrap() * (tau - (c_rb + c_a + d) * nu)
}

#[test]
fn cybership2_is_skjetnes_model() {
    let mut next = sampler(0x5eed_cafe_f00d_0001);
    let bare = cybership2().unwrap();
    assert_eq!(bare.added_mass_terms(), AddedMassTerms::Full);
    for _ in 0..300 {
        let nu = Vector3::new(1.0 * next(), 0.4 * next(), 0.8 * next());
        let tau = Vector3::new(3.0 * next(), 1.0 * next(), 0.5 * next());
        let v = bare
            .clone()
            .with_force(BodyForce::new(tau.x, tau.y, tau.z).unwrap());
        let s = State::from([0.0, 0.0, 2.0 * next(), nu.x, nu.y, nu.z]);
        let got = v.body_acceleration(0.0, &s);
        let want = skjetne_cybership2(nu, tau);
        let scale = want.amax() + (v.mass_matrix().try_inverse().unwrap() * tau).amax();
        assert!((got - want).amax() <= 1e-12 * scale, "{got:?} vs {want:?}");
    }
}

#[test]
fn cybership2_reaches_the_speed_where_its_surge_damping_equals_the_thrust() {
    // A steady surge thrust F: the steady speed solves
    // F = 0.72253 u + 1.32742 u^2 + 5.86643 u^3 (bisection here), the sway
    // and yaw never stirred (the CG on the centre line, no coupling).
    let f = 2.0;
    let resistance = |u: f64| 0.72253 * u + 1.32742 * u * u + 5.86643 * u * u * u;
    let (mut lo, mut hi) = (0.0, 2.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if resistance(mid) < f {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let v = cybership2()
        .unwrap()
        .with_force(BodyForce::new(f, 0.0, 0.0).unwrap());
    let last = crate::common::settled(&v, 400.0);
    assert!((last[3] - lo).abs() < 1e-8, "u = {} vs {lo}", last[3]);
    assert_eq!((last[4], last[5]), (0.0, 0.0));
}

#[test]
fn a_vessel_from_particulars_runs_straight_and_is_the_textbook_linear_model() {
    use hydrobody::marine::estimate::{
        clarke_1983, soding_surge_added_mass, vessel_from_particulars, Particulars,
    };
    let p = Particulars {
        l: 100.0,
        b: 16.0,
        t: 6.0,
        c_b: 0.7,
        speed: 6.0,
        mass: None,
        x_g: Some(-1.5),
        r_66: None,
        rho: None,
        form_factor: None,
    };
    let v = vessel_from_particulars(&p).unwrap();
    assert_eq!(v.added_mass_terms(), AddedMassTerms::None);
    let (u, rho, l) = (6.0, 1025.0, 100.0f64);
    let m = rho * 0.7 * 100.0 * 16.0 * 6.0;
    assert!((v.body().mass() - m).abs() < 1e-6 * m);
    // Straight at its speed: the thrust is the resistance there.
    let ahead = State::from([0.0, 0.0, 0.0, u, 0.0, 0.0]);
    let d = v.derivative(0.0, &ahead);
    assert!(d[3].abs() < 1e-12 && d[4] == 0.0 && d[5] == 0.0, "{d:?}");
    // Linearised about it, the sway-yaw motion is the textbook linear
    // manoeuvring model (Clarke's derivatives, the rigid body's m U r):
    //   [m - Y_vdot, m x_G - Y_rdot; m x_G - N_vdot, I_z - N_rdot] (vdot, rdot)
    //     = [Y_v, Y_r - m U; N_v, N_r - m x_G U] (v, r)
    let c = clarke_1983(100.0, 16.0, 6.0, 0.7).unwrap();
    let (q, qu) = (0.5 * rho * l.powi(3), 0.5 * rho * l * l * u);
    let x_g = -1.5;
    let i_z = m * (0.25 * l).powi(2) + m * x_g * x_g;
    let m_lin = Matrix3::new(
        m - q * c.y_vdot,
        m * x_g - q * l * c.y_rdot,
        0.0,
        m * x_g - q * l * c.n_vdot,
        i_z - q * l * l * c.n_rdot,
        0.0,
        0.0,
        0.0,
        1.0,
    );
    let n_lin = Matrix3::new(
        qu * c.y_v,
        qu * l * c.y_r - m * u,
        0.0,
        qu * l * c.n_v,
        qu * l * l * c.n_r - m * x_g * u,
        0.0,
        0.0,
        0.0,
        0.0,
    );
    let a = m_lin.try_inverse().unwrap() * n_lin;
    let h = 1e-6;
    for (j, (dv, dr)) in [(h, 0.0), (0.0, h)].into_iter().enumerate() {
        let plus = v.body_acceleration(0.0, &State::from([0.0, 0.0, 0.0, u, dv, dr]));
        let minus = v.body_acceleration(0.0, &State::from([0.0, 0.0, 0.0, u, -dv, -dr]));
        let col = (plus - minus) / (2.0 * h);
        for i in 0..2 {
            let want = a[(i, j)];
            assert!(
                (col[1 + i] - want).abs() < 1e-6 * want.abs().max(1e-3),
                "{i},{j}: {} vs {want}",
                col[1 + i]
            );
        }
    }
    // Surge: Söding's added mass in the inertia.
    let a11 = soding_surge_added_mass(m, l, rho).unwrap();
    assert!((v.mass_matrix()[(0, 0)] - (m + a11)).abs() < 1e-9 * m);
}

/// The Otter's planar equations as the Marine Systems Simulator's
/// `otter.m` writes them (no payload, its 6-DOF matrices restricted to
/// surge, sway and yaw), written out here: `nudot` at `nu` for the force
/// `tau`, the cross-flow drag integrated by the midpoint rule on a fine
/// grid.
fn mss_otter(nu: Vector3<f64>, tau: Vector3<f64>) -> Vector3<f64> {
    let (rho, g, l, m, x_g) = (1025.0, 9.81, 2.0, 55.0, 0.2);
    let nabla: f64 = m / rho;
    let i_z = m * 0.5f64.powi(2) + m * x_g * x_g;
    let (a11, a22, a66) = (
        2.7 * rho * nabla.powf(5.0 / 3.0) / (l * l),
        1.5 * m,
        1.7 * i_z,
    );
    let mm = Matrix3::new(
        m + a11,
        0.0,
        0.0,
        0.0,
        m + a22,
        m * x_g,
        0.0,
        m * x_g,
        i_z + a66,
    );
    let (u, v, r) = (nu.x, nu.y, nu.z);
    let c_rb = Vector3::new(-m * (v + x_g * r) * r, m * u * r, m * x_g * u * r);
    let c_a = Vector3::new(-a22 * v * r, a11 * u * r, (a22 - a11) * u * v);
    let x_u = -24.4 * g / (6.0 * 0.5144);
    let (y_v, n_r) = (-mm[(1, 1)], -mm[(2, 2)]);
    let damping = Vector3::new(x_u * u, y_v * v, n_r * (1.0 + 10.0 * r.abs()) * r);
    // Cross-flow drag of one pontoon, Hoerner's c_d at B/(2T) interpolated
    // from the source's table by hand.
    let t = nabla / (2.0 * 0.4 * 0.25 * l);
    let ratio = 0.25 / (2.0 * t);
    let c_d = 0.87959 + (0.828415 - 0.87959) * (ratio - 0.833589) / (0.988002 - 0.833589);
    let (n, dx) = (100_000, l / 100_000.0);
    let (mut yh, mut nh) = (0.0, 0.0);
    for i in 0..n {
        let x = -l / 2.0 + (i as f64 + 0.5) * dx;
        let ucf = (v + x * r).abs() * (v + x * r);
        yh -= 0.5 * rho * t * c_d * ucf * dx;
        nh -= 0.5 * rho * t * c_d * x * ucf * dx;
    }
    let cross = Vector3::new(0.0, yh, nh);
    mm.try_inverse().unwrap() * (tau + damping + cross - c_rb - c_a)
}

#[test]
fn the_otter_is_the_marine_systems_simulators_planar_model() {
    use hydrobody::marine::presets::otter;
    let bare = otter().unwrap();
    assert_eq!(bare.added_mass_terms(), AddedMassTerms::Full);
    let mut next = sampler(0x0773_e5a5_1de5_0002);
    for _ in 0..100 {
        let nu = Vector3::new(3.0 * next(), 0.5 * next(), 0.6 * next());
        let tau = Vector3::new(200.0 * next(), 20.0 * next(), 60.0 * next());
        let v = bare
            .clone()
            .with_force(BodyForce::new(tau.x, tau.y, tau.z).unwrap());
        let s = State::from([0.0, 0.0, 1.0, nu.x, nu.y, nu.z]);
        let got = v.body_acceleration(0.0, &s);
        let want = mss_otter(nu, tau);
        assert!(
            (got - want).amax() <= 1e-7 * (want.amax() + 1.0),
            "{got:?} vs {want:?}"
        );
    }
}

#[test]
fn the_otter_at_its_bollard_thrust_reaches_its_six_knots() {
    use hydrobody::marine::presets::{otter, otter_propellers, OTTER_MAX_SPEED};
    // Both propellers at their highest speed: 24.4 kgf, and the surge
    // damping was set so that this is 6 kn.
    let n_max = (0.5 * 24.4 * 9.81 / (0.02216 / 2.0f64)).sqrt();
    let thrust = otter_propellers(n_max, n_max).unwrap();
    assert!((thrust.tau().x - 24.4 * 9.81).abs() < 1e-9 && thrust.tau().z.abs() < 1e-12);
    let v = otter().unwrap().with_force(thrust);
    let last = crate::common::settled(&v, 300.0);
    assert!((last[3] - 6.0 * 0.5144).abs() < 1e-8, "u = {}", last[3]);
    assert_eq!(OTTER_MAX_SPEED, 6.0 * 0.5144);
    // The left propeller alone turns it to starboard; beyond its speed, no.
    assert!(otter_propellers(50.0, 0.0).unwrap().tau().z > 0.0);
    // Astern, the bollard tests' other coefficient: 0.01289/2 each, and
    // 13.6 kgf for the pair at the lowest speed.
    let back = otter_propellers(-50.0, -50.0).unwrap().tau();
    assert!(
        (back.x + 2.0 * 0.01289 / 2.0 * 2500.0).abs() < 1e-12,
        "{back:?}"
    );
    let n_min = -(0.5 * 13.6 * 9.81 / (0.01289 / 2.0f64)).sqrt();
    assert!((otter_propellers(n_min, n_min).unwrap().tau().x + 13.6 * 9.81).abs() < 1e-9);
    assert!(otter_propellers(n_min * 1.01, 0.0).is_err());
    let e = otter_propellers(n_max * 1.01, 0.0).unwrap_err();
    assert!(e.to_string().starts_with("n_left = 104"), "{e}");
}

#[test]
fn the_presets_by_name_are_the_presets_and_their_steering_is_published() {
    use hydrobody::marine::presets::{
        cybership2, mariner, otter, preset, MARINER_MAX_RUDDER, MARINER_RUDDER_RATE,
    };
    assert_eq!(
        preset("cybership2", None).unwrap().vessel,
        cybership2().unwrap()
    );
    assert_eq!(preset("otter", Some(1.0)).unwrap().vessel, otter().unwrap());
    assert_eq!(preset("mariner", None).unwrap().vessel, mariner().unwrap());
    assert!(preset("otter", None).unwrap().speed.is_none());
    assert!(preset("otter", Some(2.0)).is_err());
    // The Mariner's gear: 40 deg at 5 deg/s (MSS mariner.m).
    assert!((MARINER_RUDDER_RATE - 5f64.to_radians()).abs() < 1e-15);
    assert!((MARINER_MAX_RUDDER - 40f64.to_radians()).abs() < 1e-15);
}

#[test]
fn a_vessel_from_particulars_has_the_ittc_resistance_of_its_wetted_surface() {
    use hydrobody::marine::estimate::{vessel_from_particulars, Particulars};
    use hydrobody::Force;
    let (l, b, t, c_b, u) = (120.0f64, 18.0, 7.0, 0.65, 7.5);
    let p = Particulars {
        l,
        b,
        t,
        c_b,
        speed: u,
        mass: None,
        x_g: None,
        r_66: None,
        rho: None,
        form_factor: Some(0.15),
    };
    let v = vessel_from_particulars(&p).unwrap();
    // R = 1/2 rho S (1 + k) C_F u|u|, Mumford's S, the ITTC 1957 line at
    // Re = U L / nu: worked out here.
    let s = 1.025 * l * (c_b * b + 1.7 * t);
    let c_f = 0.075 / ((u * l / 1.19e-6).log10() - 2.0).powi(2);
    let want = 0.5 * 1025.0 * s * 1.15 * c_f;
    let q = v
        .forces()
        .iter()
        .find_map(|f| match f {
            Force::QuadraticDamping(q) => Some(*q),
            _ => None,
        })
        .unwrap();
    assert!(
        (q.coefficients().x - want).abs() < 1e-12 * want,
        "{} vs {want}",
        q.coefficients().x
    );
    // A block coefficient of 0 or above 1 is no hull.
    for bad in [0.0, 1.01, f64::NAN] {
        let e = vessel_from_particulars(&Particulars { c_b: bad, ..p }).unwrap_err();
        assert!(e.to_string().starts_with("c_b = "), "{e}");
    }
    assert!(vessel_from_particulars(&Particulars { c_b: 1.0, ..p }).is_ok());
}
