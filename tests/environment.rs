//! The environment held to independent truths: a ship in a steady wind
//! drifts to the velocity where the wind load balances its damping, solved
//! by hand.

use hydrobody::forces::{LinearDamping, Wind, WindCoefficients, WindParameters};
use hydrobody::integrate::Options;
use hydrobody::{simulate, AddedMass, RigidBody, State, Vessel};

#[test]
fn a_ship_in_a_beam_wind_drifts_to_where_the_wind_balances_the_damping() {
    // A flat table: C_Y = c at every angle, no C_X or C_N. The wind comes
    // from the -y side (blowing toward +y at V): on a ship drifting at v
    // the relative wind is V - v on the beam, Y = k (V - v)^2 with
    // k = 1/2 rho_air c A_L, and the damping D v balances it at
    // v = V + D / (2k) - sqrt((V + D / (2k))^2 - V^2).
    let (c, a_l, v_w, d) = (0.8, 2000.0, 15.0, 4.0e4);
    let table = |x: f64| vec![x; 8];
    let wind = Wind::try_from(WindParameters {
        speed: v_w,
        coming_from: None,
        coming_from_deg: Some(-90.0),
        frontal_area: 500.0,
        lateral_area: a_l,
        length: 100.0,
        rho_air: None,
        coefficients: WindCoefficients::Table {
            angles_deg: (0..8).map(|i| -180.0 + 45.0 * i as f64).collect(),
            c_x: table(0.0),
            c_y: table(c),
            c_n: table(0.0),
        },
    })
    .unwrap();
    let vessel = Vessel::new(
        RigidBody::new(2.0e6, 0.0, 0.0, 1.0e9).unwrap(),
        AddedMass::symmetric_body(1.0e5, 1.5e6, 0.0, 4.0e8).unwrap(),
    )
    .unwrap()
    .with_force(LinearDamping::diagonal(3.0e4, d, 1.0e7).unwrap())
    .with_force(wind);
    let run = simulate(
        &vessel,
        State::zeros(),
        (0.0, 3000.0),
        &Options::rk45(1e-10, 1e-12),
        &[],
    )
    .unwrap();
    let last = run.last().unwrap();
    let k = 0.5 * 1.224 * c * a_l;
    let b = v_w + d / (2.0 * k);
    let v_ss = b - (b * b - v_w * v_w).sqrt();
    assert!(
        (last[4] - v_ss).abs() < 1e-8 * v_ss,
        "{} vs {v_ss}",
        last[4]
    );
    // Pure drift: no surge, no yaw.
    assert!(last[3].abs() < 1e-12 && last[2].abs() < 1e-12 && last[5].abs() < 1e-12);
}
