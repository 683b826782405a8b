//! Behaviour tests of the kernel: the two forms of the equations agree, the
//! energy balance and the impulses hold, conservative forces derive from
//! their potential, and the motion does not depend on the reference point.
//! Each asserts a truth of mechanics (docs/src/physics.md, "Invariants"), not a value
//! the code produced before.

use nalgebra::{Matrix3, Vector2, Vector3};
use proptest::prelude::*;

use hydrobody::forces::{
    BodyForce, InertialForce, LinearDamping, QuadraticDamping, Rudder, Spring,
};
use hydrobody::{AddedMass, AddedMassTerms, Force, ForceModel, RigidBody, State, Vessel};

/// dB/dphi.
fn d_rotation(phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    Matrix3::new(-s, -c, 0.0, c, -s, 0.0, 0.0, 0.0, 0.0)
}

/// A physical body: mass 1 to 1e4 kg scaled, CG off A in x and y.
fn body_strategy() -> impl Strategy<Value = RigidBody> {
    (1.0f64..1e4, -3.0f64..3.0, -1.0f64..1.0, 0.1f64..5.0)
        .prop_map(|(m, xg, yg, k)| RigidBody::new(m, xg, yg, m * k * k).unwrap())
}

/// A full added-mass matrix `L L^T` with every coupling non-zero in general.
fn added_mass_strategy() -> impl Strategy<Value = AddedMass> {
    prop::array::uniform6(-1.0f64..1.0).prop_flat_map(|l| {
        (1.0f64..1e4).prop_map(move |scale| {
            let lm = Matrix3::new(
                l[0] + 1.5,
                0.0,
                0.0,
                l[1],
                l[2] + 1.5,
                0.0,
                l[3],
                l[4],
                l[5] + 1.5,
            );
            AddedMass::from_matrix(&(lm * lm.transpose() * scale)).unwrap()
        })
    })
}

fn state_strategy() -> impl Strategy<Value = State> {
    prop::array::uniform6(-1.0f64..1.0).prop_map(|a| {
        State::from([
            50.0 * a[0],
            50.0 * a[1],
            4.0 * a[2],
            5.0 * a[3],
            2.0 * a[4],
            0.5 * a[5],
        ])
    })
}

fn forces_strategy() -> impl Strategy<Value = Vec<Force>> {
    (
        prop::array::uniform9(-1.0f64..1.0),
        prop::array::uniform3(0.0f64..100.0),
        prop::array::uniform3(-100.0f64..100.0),
        prop::array::uniform4(-10.0f64..10.0),
        (
            0.0f64..1e3,
            0.0f64..5.0,
            prop::array::uniform4(-10.0f64..10.0),
        ),
        (-10.0f64..10.0, -1.0f64..1.0),
    )
        .prop_map(|(d, q, b, f, (k, l0, sp), (x_r, delta))| {
            vec![
                LinearDamping::new(Matrix3::from_row_slice(&d) * 100.0)
                    .unwrap()
                    .into(),
                QuadraticDamping::new(q[0], q[1], q[2]).unwrap().into(),
                BodyForce::new(b[0], b[1], b[2]).unwrap().into(),
                InertialForce::new(10.0 * f[0], 10.0 * f[1], f[2], f[3])
                    .unwrap()
                    .into(),
                Spring::new((sp[0], sp[1]), (sp[2], sp[3]), k, l0)
                    .unwrap()
                    .into(),
                Rudder::new((x_r, 0.3), 0.5, 1000.0, 3.0, delta)
                    .unwrap()
                    .into(),
            ]
        })
}

fn close(a: &Vector3<f64>, b: &Vector3<f64>, scale: f64, rel: f64) -> bool {
    (a - b).amax() <= rel * scale
}

/// The inertial accelerations implied by the body form: `qddot = B nudot + r B' nu`.
fn qddot_from_body_form(v: &Vessel, s: &State) -> Vector3<f64> {
    let nudot = v.body_acceleration(0.0, s);
    let nu = Vector3::new(s[3], s[4], s[5]);
    hydrobody::body::frame::rotation(s[2]) * nudot + d_rotation(s[2]) * nu * s[5]
}

/// Every added-mass convention.
const ALL_TERMS: [AddedMassTerms; 4] = [
    AddedMassTerms::Full,
    AddedMassTerms::Mmg,
    AddedMassTerms::None,
    AddedMassTerms::Taylor,
];

/// `(-r p_y, r p_x, u p_y - v p_x)` of `p = m nu`: all of `C(nu) nu`, written
/// out here from docs/src/physics.md, whatever terms a convention keeps.
fn full_coriolis(m: &Matrix3<f64>, nu: &Vector3<f64>) -> Vector3<f64> {
    let p = m * nu;
    Vector3::new(-nu.z * p.y, nu.z * p.x, nu.x * p.y - nu.y * p.x)
}

/// The size of the terms that make up the accelerations, for relative comparisons.
fn acceleration_scale(v: &Vessel, s: &State) -> f64 {
    let nu = Vector3::new(s[3], s[4], s[5]);
    let minv = v.mass_matrix().try_inverse().unwrap();
    let terms = (minv * v.generalized_force(0.0, s)).amax()
        + (minv * full_coriolis(&v.mass_matrix(), &nu)).amax()
        + (d_rotation(s[2]) * nu * s[5]).amax();
    terms.max(f64::MIN_POSITIVE)
}

/// The added mass of a fitted model: derivatives with no symmetry, the
/// couplings of either sign, the diagonal negative (`-M_A` on it positive).
fn fitted_added_mass_strategy() -> impl Strategy<Value = AddedMass> {
    (prop::array::uniform9(-1.0f64..1.0), 1.0f64..1e4).prop_map(|(a, scale)| {
        let d = |i: usize, diag: bool| {
            scale
                * if diag {
                    -(a[i].abs() + 0.5)
                } else {
                    0.3 * a[i]
                }
        };
        AddedMass::fitted(&hydrobody::HydroDerivatives {
            x_udot: d(0, true),
            x_vdot: d(1, false),
            x_rdot: d(2, false),
            y_udot: d(3, false),
            y_vdot: d(4, true),
            y_rdot: d(5, false),
            n_udot: d(6, false),
            n_vdot: d(7, false),
            n_rdot: d(8, true),
        })
        .unwrap()
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// Test 1: body form and inertial (Lagrange) form agree to rounding.
    #[test]
    fn body_and_inertial_forms_agree(
        body in body_strategy(),
        ma in added_mass_strategy(),
        forces in forces_strategy(),
        s in state_strategy(),
        terms in proptest::sample::select(ALL_TERMS.to_vec()),
    ) {
        prop_assert!(ma.m12() != 0.0 && ma.m13() != 0.0 && body.y_g() != 0.0);
        let v = Vessel::new(body, ma).unwrap().with_forces(forces).with_added_mass_terms(terms).unwrap();
        let a = qddot_from_body_form(&v, &s);
        let b = v.inertial_acceleration(0.0, &s);
        let scale = acceleration_scale(&v, &s);
        prop_assert!(close(&a, &b, scale, 1e-12), "body {a:?} inertial {b:?} scale {scale}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// Test 1 in a current: the body form (relative velocity in the
    /// hydrodynamic forces and in `M_A`, `C_A`) and the Lagrange form (the
    /// fluid's kinetic energy in `qdot - V_c`) agree to rounding, for a
    /// constant current and one that changes in time (with its rate).
    #[test]
    fn body_and_inertial_forms_agree_in_a_current(
        body in body_strategy(),
        ma in added_mass_strategy(),
        forces in forces_strategy(),
        s in state_strategy(),
        terms in proptest::sample::select(ALL_TERMS.to_vec()),
        (vx, vy, w, t) in (-3.0..3.0f64, -3.0..3.0f64, 0.01..0.5f64, 0.0..100.0f64),
        varying in any::<bool>(),
    ) {
        use hydrobody::environment::current::Current;
        let current = if varying {
            Current::Function(std::sync::Arc::new(move |t: f64| {
                let (s, c) = (w * t).sin_cos();
                ([vx * c, vy + 0.5 * s], [-vx * w * s, 0.5 * w * c])
            }))
        } else {
            Current::velocity(vx, vy).unwrap()
        };
        let v = Vessel::new(body, ma).unwrap().with_forces(forces)
            .with_added_mass_terms(terms).unwrap().with_current(current);
        let d = v.derivative(t, &s);
        let nu = Vector3::new(s[3], s[4], s[5]);
        let a = hydrobody::body::frame::rotation(s[2]) * Vector3::new(d[3], d[4], d[5])
            + d_rotation(s[2]) * nu * s[5];
        let b = v.inertial_acceleration(t, &s);
        let minv = v.mass_matrix().try_inverse().unwrap();
        let nu_r = v.water_velocity(t, &s);
        let scale = acceleration_scale(&v, &s)
            + (minv * full_coriolis(&v.mass_matrix(), &nu_r)).amax()
            + (minv * v.added_mass().matrix()).amax() * (vx.abs() + vy.abs() + 1.0) * (s[5].abs() + w);
        prop_assert!(close(&a, &b, scale, 1e-12), "body {a:?} inertial {b:?} scale {scale}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// Test 4: dE/dt computed from the state derivative equals the power of the
    /// non-conservative forces. dV/dt of the spring is computed here from its
    /// geometry, independently of the force the code applies.
    #[test]
    fn energy_rate_equals_non_conservative_power(
        body in body_strategy(),
        ma in added_mass_strategy(),
        forces in forces_strategy(),
        s in state_strategy(),
    ) {
        let v = Vessel::new(body, ma).unwrap().with_forces(forces.clone());
        let d = v.derivative(0.0, &s);
        let nu = Vector3::new(s[3], s[4], s[5]);
        let nudot = Vector3::new(d[3], d[4], d[5]);
        let kinetic_rate = nu.dot(&(v.mass_matrix() * nudot));
        let potential_rate: f64 = forces.iter().map(|f| match f {
            Force::Spring(sp) => spring_potential_rate(sp, &s, &d),
            _ => 0.0,
        }).sum();
        let scale: f64 = forces.iter().map(|f| nu.dot(&f.force(0.0, &s)).abs()).sum::<f64>()
            + (nu.abs().dot(&v.coriolis(&nu).abs()));
        let de_dt = kinetic_rate + potential_rate;
        let power = v.power(0.0, &s);
        prop_assert!((de_dt - power).abs() <= 1e-12 * scale.max(1e-300),
            "dE/dt {de_dt} power {power} scale {scale}");
    }

    /// Test 4, conservative case: with only springs the energy is constant.
    #[test]
    fn energy_is_constant_with_springs_only(
        body in body_strategy(),
        ma in added_mass_strategy(),
        s in state_strategy(),
        sp in prop::array::uniform4(-10.0f64..10.0),
        k in 0.0f64..1e3,
        l0 in 0.0f64..5.0,
    ) {
        let spring = Spring::new((sp[0], sp[1]), (sp[2], sp[3]), k, l0).unwrap();
        let v = Vessel::new(body, ma).unwrap().with_force(spring);
        let d = v.derivative(0.0, &s);
        let nu = Vector3::new(s[3], s[4], s[5]);
        let kinetic_rate = nu.dot(&(v.mass_matrix() * Vector3::new(d[3], d[4], d[5])));
        let potential_rate = spring_potential_rate(&spring, &s, &d);
        let scale = kinetic_rate.abs() + potential_rate.abs() + nu.abs().dot(&v.coriolis(&nu).abs());
        prop_assert_eq!(v.power(0.0, &s), 0.0);
        prop_assert!((kinetic_rate + potential_rate).abs() <= 1e-12 * scale.max(1e-300));
    }

    /// Test 4, force-free case: the inertial linear impulse and the angular
    /// impulse about O do not change.
    #[test]
    fn impulses_are_constant_without_forces(
        body in body_strategy(),
        ma in added_mass_strategy(),
        s in state_strategy(),
    ) {
        let v = Vessel::new(body, ma).unwrap();
        let d = v.derivative(0.0, &s);
        let nu = Vector3::new(s[3], s[4], s[5]);
        let p = v.mass_matrix() * nu;
        let pdot = v.mass_matrix() * Vector3::new(d[3], d[4], d[5]);
        // d/dt (B p) = B' phidot p + B pdot
        let b = hydrobody::body::frame::rotation(s[2]);
        let rot_part = d_rotation(s[2]) * p * d[2];
        let dp = rot_part + b * pdot;
        let scale = rot_part.amax() + (b * pdot).amax();
        prop_assert!(dp.x.abs() <= 1e-12 * scale && dp.y.abs() <= 1e-12 * scale, "{dp:?}");
        // dH_O/dt = hdot + xdot P_Y - ydot P_X (+ x, y times dP = 0 shown above).
        let (px, py) = v.linear_impulse(&s);
        let dh = pdot.z + d[0] * py - d[1] * px + s[0] * dp.y - s[1] * dp.x;
        let hscale = pdot.z.abs() + (d[0] * py).abs() + (d[1] * px).abs()
            + (s[0] * dp.y).abs() + (s[1] * dp.x).abs() + s[0].abs() * scale + s[1].abs() * scale;
        prop_assert!(dh.abs() <= 1e-12 * hscale, "dH {dh} scale {hscale}");
    }

    /// Any reference point gives the same motion of the body's material
    /// points: describe one body about its centre and about a point offset by
    /// (dx, dy), and compare the inertial acceleration of that point.
    #[test]
    fn motion_does_not_depend_on_the_reference_point(
        m in 1.0f64..1e3, jg in 0.1f64..1e3, a in 0.5f64..3.0, bb in 0.1f64..0.5,
        dx in -3.0f64..3.0, dy in -1.0f64..1.0,
        tau in prop::array::uniform3(-10.0f64..10.0),
        s1 in state_strategy(),
    ) {
        let ma_c = AddedMass::ellipse(a, bb, 1000.0, 1.0).unwrap();
        let v1 = Vessel::new(RigidBody::new(m, 0.0, 0.0, jg).unwrap(), ma_c)
            .unwrap()
            .with_force(BodyForce::new(tau[0], tau[1], tau[2]).unwrap());
        // About A2 = C - (dx, dy): the centre C sits at (dx, dy); the force that
        // acted at C gains the moment dx Y - dy X about A2.
        let v2 = Vessel::new(RigidBody::new(m, dx, dy, jg).unwrap(), ma_c.shifted(dx, dy).unwrap())
            .unwrap()
            .with_force(BodyForce::new(tau[0], tau[1], tau[2] + dx * tau[1] - dy * tau[0]).unwrap());
        // State of A2 from the state of C: position C + R(-dx, -dy), velocity of that point.
        let r = hydrobody::body::frame::rotation(s1[2]);
        let off = r * Vector3::new(-dx, -dy, 0.0);
        let nu1 = Vector3::new(s1[3], s1[4], s1[5]);
        let nu2 = hydrobody::body::frame::shift(-dx, -dy) * nu1;
        let s2 = State::from([s1[0] + off.x, s1[1] + off.y, s1[2], nu2.x, nu2.y, nu2.z]);
        // Inertial acceleration of the material point A2 seen from vessel 1:
        // a_C + phiddot R' p - r^2 R p with p = (-dx, -dy).
        let qdd1 = v1.inertial_acceleration(0.0, &s1);
        let pvec = Vector3::new(-dx, -dy, 0.0);
        let acc_from_1 = qdd1 + d_rotation(s1[2]) * pvec * qdd1.z - r * pvec * (s1[5] * s1[5]);
        let qdd2 = v2.inertial_acceleration(0.0, &s2);
        let scale = acc_from_1.amax() + qdd1.amax() * (1.0 + dx.abs() + dy.abs()) + s1[5] * s1[5] * 4.0;
        prop_assert!(close(&acc_from_1, &qdd2, scale, 1e-11), "{acc_from_1:?} vs {qdd2:?}");
        prop_assert!((v1.energy(&s1) - v2.energy(&s2)).abs() <= 1e-12 * v1.energy(&s1).abs().max(1e-300));
    }
}

/// `dV/dt` of a spring from its geometry: `k (l - l0) (d . ddot) / l`, with
/// `d = P - anchor`, `P = (x, y) + R(phi) p` and `Pdot = (xdot, ydot) + phidot R'(phi) p`.
fn spring_potential_rate(sp: &Spring, s: &State, d: &State) -> f64 {
    let (xp, yp) = sp.point();
    let (xa, ya) = sp.anchor();
    let (sn, c) = s[2].sin_cos();
    let p = Vector2::new(s[0] + c * xp - sn * yp - xa, s[1] + sn * xp + c * yp - ya);
    let pdot = Vector2::new(
        d[0] + d[2] * (-sn * xp - c * yp),
        d[1] + d[2] * (c * xp - sn * yp),
    );
    let l = p.norm();
    let stretch = l - sp.rest_length();
    if l == 0.0 || (sp.is_tension_only() && stretch < 0.0) {
        return 0.0;
    }
    sp.stiffness() * stretch * p.dot(&pdot) / l
}

/// Test 5: every conservative force is minus the gradient of its potential,
/// rotated to body axes: `tau^c = B^T (-dV/dq)`, by central differences.
#[test]
fn conservative_forces_are_minus_the_gradient_of_their_potential() {
    let springs = [
        Spring::new((3.0, -1.0), (10.0, 5.0), 200.0, 4.0).unwrap(),
        Spring::new((-2.0, 0.5), (-8.0, -3.0), 50.0, 0.0).unwrap(),
        Spring::new((1.0, 1.0), (0.0, 20.0), 80.0, 2.0)
            .unwrap()
            .tension_only(true),
    ];
    for sp in springs {
        for s in [
            State::from([1.0, 2.0, 0.3, 0.0, 0.0, 0.0]),
            State::from([-4.0, 7.0, -2.0, 0.0, 0.0, 0.0]),
            State::from([0.5, -6.0, 5.0, 0.0, 0.0, 0.0]),
        ] {
            let h = 1e-6;
            let mut grad = Vector3::zeros();
            for i in 0..3 {
                let (mut p, mut m) = (s, s);
                p[i] += h;
                m[i] -= h;
                grad[i] = (sp.potential(&p).unwrap() - sp.potential(&m).unwrap()) / (2.0 * h);
            }
            let expected = hydrobody::body::frame::inertial_to_body(s[2], &(-grad));
            let tau = sp.force(0.0, &s);
            assert!(
                (tau - expected).amax() <= 1e-6 * tau.amax().max(1.0),
                "spring {sp:?} state {s:?}: tau {tau:?} vs -grad V {expected:?}"
            );
        }
    }
}

/// A time-varying current for the property tests, with its rate.
fn swirling_current(vx: f64, vy: f64, w: f64) -> hydrobody::environment::current::Current {
    hydrobody::environment::current::Current::Function(std::sync::Arc::new(move |t: f64| {
        let (s, c) = (w * t).sin_cos();
        ([vx * c, vy + 0.5 * s], [-vx * w * s, 0.5 * w * c])
    }))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    /// A fitted model's non-symmetric mass matrix: the body form and the
    /// inertial form (from the kinematics: a non-symmetric `M` has no
    /// Lagrangian) agree to rounding, with and without a current; and the
    /// Taylor convention is `M nudot = tau` exactly, `M` inverted here.
    #[test]
    fn fitted_non_symmetric_models_agree_in_both_forms(
        body in body_strategy(),
        ma in fitted_added_mass_strategy(),
        forces in forces_strategy(),
        s in state_strategy(),
        taylor in any::<bool>(),
        (vx, vy, w, t) in (-3.0..3.0f64, -3.0..3.0f64, 0.01..0.5f64, 0.0..100.0f64),
        in_current in any::<bool>(),
    ) {
        prop_assume!(!ma.is_symmetric());
        let terms = if taylor { AddedMassTerms::Taylor } else { AddedMassTerms::None };
        let Ok(v) = Vessel::with_terms(body, ma, terms) else {
            // Only a singular M may be refused.
            let m = body.mass_matrix() + ma.matrix();
            let sv = m.singular_values();
            prop_assert!(sv.min() <= 1e-12 * sv.max());
            return Ok(());
        };
        let v = v.with_forces(forces);
        let minv = v.mass_matrix().try_inverse().unwrap();
        let nu = Vector3::new(s[3], s[4], s[5]);
        if taylor && !in_current {
            let nudot = v.body_acceleration(0.0, &s);
            let want = minv * v.generalized_force(0.0, &s);
            prop_assert!(close(&nudot, &want, want.amax().max(1e-300), 1e-12));
        }
        let v = if in_current { v.with_current(swirling_current(vx, vy, w)) } else { v };
        let t = if in_current { t } else { 0.0 };
        let d = v.derivative(t, &s);
        let a = hydrobody::body::frame::rotation(s[2]) * Vector3::new(d[3], d[4], d[5])
            + d_rotation(s[2]) * nu * s[5];
        let b = v.inertial_acceleration(t, &s);
        let nu_r = v.water_velocity(t, &s);
        let scale = acceleration_scale(&v, &s)
            + (minv * full_coriolis(&v.mass_matrix(), &nu_r)).amax()
            + (minv * v.added_mass().matrix()).amax() * (vx.abs() + vy.abs() + 1.0) * (s[5].abs() + w);
        prop_assert!(close(&a, &b, scale, 1e-10), "body {a:?} inertial {b:?} scale {scale}");
    }

    /// Fossen's Property 10.1, extended to a changing current: with the
    /// Froude-Krylov force, a vessel with all its terms obeys the equation
    /// of the motion through the water alone, `M nudot_r + C(nu_r) nu_r =
    /// tau(nu_r)`, with `nudot_r = nudot - nudot_c` and `nudot_c = (r v_c,
    /// -r u_c, 0) + B^T Vdot_c` worked out here; and a Taylor-convention
    /// vessel obeys `M nudot_r = tau(nu_r)`.
    #[test]
    fn the_equation_in_a_current_is_one_of_the_motion_through_the_water(
        body in body_strategy(),
        ma in added_mass_strategy(),
        forces in forces_strategy(),
        s in state_strategy(),
        taylor in any::<bool>(),
        (vx, vy, w, t) in (-3.0..3.0f64, -3.0..3.0f64, 0.01..0.5f64, 0.0..100.0f64),
    ) {
        let terms = if taylor { AddedMassTerms::Taylor } else { AddedMassTerms::Full };
        let current = swirling_current(vx, vy, w);
        let v = Vessel::with_terms(body, ma, terms).unwrap().with_forces(forces)
            .with_current(current.clone());
        let d = v.derivative(t, &s);
        let (phi, r) = (s[2], s[5]);
        let ([cx, cy], [ax, ay]) = current.at(t);
        let (sn, cs) = phi.sin_cos();
        let (u_c, v_c) = (cs * cx + sn * cy, -sn * cx + cs * cy);
        let (au, av) = (cs * ax + sn * ay, -sn * ax + cs * ay);
        let nu_r = Vector3::new(s[3] - u_c, s[4] - v_c, r);
        let nudot_r = Vector3::new(d[3] - r * v_c - au, d[4] + r * u_c - av, d[5]);
        let m = v.mass_matrix();
        let c = if taylor { Vector3::zeros() } else { full_coriolis(&m, &nu_r) };
        let lhs = m * nudot_r + c;
        let tau = v.generalized_force(t, &s);
        let scale = (m * nudot_r).amax() + full_coriolis(&m, &nu_r).amax() + tau.amax()
            + (m * Vector3::new(s[3], s[4], r)).amax() * (r.abs() + w);
        prop_assert!(close(&lhs, &tau, scale, 1e-11), "lhs {lhs:?} tau {tau:?} scale {scale}");
    }
}

#[test]
fn a_non_symmetric_added_mass_is_refused_with_c_a_terms_and_named() {
    let body = RigidBody::new(1000.0, 1.0, 0.0, 5000.0).unwrap();
    let ma = AddedMass::fitted(&hydrobody::HydroDerivatives {
        x_udot: -50.0,
        y_vdot: -800.0,
        y_rdot: -30.0,
        n_vdot: 20.0,
        n_rdot: -900.0,
        ..Default::default()
    })
    .unwrap();
    assert!(!ma.is_symmetric());
    // Kept as fitted, never symmetrised.
    assert_eq!(ma.matrix()[(1, 2)], 30.0);
    assert_eq!(ma.matrix()[(2, 1)], -20.0);
    for e in [
        Vessel::new(body, ma).unwrap_err(),
        Vessel::with_terms(body, ma, AddedMassTerms::Mmg).unwrap_err(),
        Vessel::with_terms(body, ma, AddedMassTerms::Taylor)
            .unwrap()
            .with_added_mass_terms(AddedMassTerms::Full)
            .unwrap_err(),
    ] {
        let text = e.to_string();
        assert!(text.starts_with("added_mass_terms: "), "{text}");
        assert!(
            text.contains("m23 = 30") && text.contains("m32 = -20"),
            "{text}"
        );
    }
    // The symmetric derivatives route still refuses the same set, naming both.
    let e = AddedMass::from_derivatives(&ma.derivatives()).unwrap_err();
    assert!(e.to_string().contains("Y_rdot"), "{e}");
    // A singular total mass matrix is refused by name: M_A = -M_RB + a
    // non-symmetric part with a zero row.
    let m_rb = body.mass_matrix();
    let singular = AddedMass::fitted(&hydrobody::HydroDerivatives {
        x_udot: m_rb[(0, 0)],
        y_vdot: m_rb[(1, 1)] - 1.0,
        y_rdot: m_rb[(1, 2)] - 2.0,
        n_vdot: m_rb[(2, 1)],
        n_rdot: m_rb[(2, 2)] - 3.0,
        ..Default::default()
    })
    .unwrap();
    let e = Vessel::with_terms(body, singular, AddedMassTerms::Taylor).unwrap_err();
    assert!(e.to_string().starts_with("mass matrix: "), "{e}");
    // Nearly singular, though LU still finds pivots: the surge inertia 1e-13
    // of the others'. Refused all the same; 1e-9 of them is taken.
    let nearly = |eps: f64| {
        AddedMass::fitted(&hydrobody::HydroDerivatives {
            x_udot: m_rb[(0, 0)] - eps * 5000.0,
            y_vdot: -800.0,
            y_rdot: -30.0,
            n_vdot: 20.0,
            n_rdot: -900.0,
            ..Default::default()
        })
        .unwrap()
    };
    let e = Vessel::with_terms(body, nearly(1e-13), AddedMassTerms::Taylor).unwrap_err();
    assert!(e.to_string().starts_with("mass matrix: "), "{e}");
    assert!(Vessel::with_terms(body, nearly(1e-9), AddedMassTerms::Taylor).is_ok());
    // Not finite: named.
    let e = AddedMass::fitted(&hydrobody::HydroDerivatives {
        n_vdot: f64::NAN,
        ..Default::default()
    })
    .unwrap_err();
    assert!(e.to_string().starts_with("N_vdot = NaN"), "{e}");
}

/// A force that turns non-finite is named in the run's message with the
/// component it gave, though the integrator sees only the state component
/// it entered (an infinite sway force makes `u` non-finite too, through the
/// mass matrix's coupling).
#[test]
fn a_non_finite_force_is_named_with_its_component() {
    use hydrobody::forces::Force;
    use hydrobody::{simulate, Options, State};
    let v = hydrobody::vessel::reference::v1().with_force(Force::from_fn(|t: f64, _s: &State| {
        nalgebra::Vector3::new(0.0, if t > 1.0 { f64::INFINITY } else { 0.0 }, 0.0)
    }));
    for options in [Options::rk45(1e-8, 1e-8), Options::rk4(0.05)] {
        let run = simulate(&v, State::zeros(), (0.0, 10.0), &options, &[]).unwrap();
        assert!(!run.success());
        assert!(
            run.message
                .contains("a user's force model gave a non-finite sway force Y = inf"),
            "{}",
            run.message
        );
    }
    // The same in a current, where the other forces see the water.
    let in_current =
        v.with_current(hydrobody::environment::current::Current::velocity(0.3, -0.2).unwrap());
    let run = simulate(
        &in_current,
        State::zeros(),
        (0.0, 10.0),
        &Options::rk4(0.05),
        &[],
    )
    .unwrap();
    assert!(
        run.message
            .contains("a user's force model gave a non-finite sway force Y = inf"),
        "{}",
        run.message
    );
    // The next run on the thread does not inherit the note.
    let plain = hydrobody::vessel::reference::v1();
    let bad = State::from([0.0, 0.0, 0.0, f64::MAX, 0.0, 0.0]);
    let run = simulate(&plain, bad, (0.0, 10.0), &Options::rk4(0.05), &[]).unwrap();
    assert!(!run.message.contains("force model"), "{}", run.message);
}
