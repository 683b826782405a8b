"""The model from Python: the two forms of the equations, frames, added-mass
shapes, energy and impulses. Each test asserts a truth of mechanics."""

import math

import numpy as np
import pytest

import hydrobody as hb


def d_rotation(phi: float) -> np.ndarray:
    s, c = math.sin(phi), math.cos(phi)
    return np.array([[-s, -c, 0.0], [c, -s, 0.0], [0.0, 0.0, 0.0]])


def random_state(rng: np.random.Generator) -> np.ndarray:
    return rng.uniform(-1, 1, 6) * np.array([50.0, 50.0, 4.0, 5.0, 2.0, 0.5])


@pytest.mark.parametrize("coriolis", [True, False])
def test_body_and_inertial_forms_agree(coupled_vessel, rng, coriolis):
    v = hb.Vessel(
        body=coupled_vessel.body,
        added_mass=coupled_vessel.added_mass,
        forces=coupled_vessel.forces,
        added_mass_coriolis=coriolis,
    )
    for _ in range(500):
        s = random_state(rng)
        d = v.derivative(0.0, s)
        nu = s[3:]
        # qddot = B nudot + r B' nu, from the body form.
        qdd_body = hb.rotation(s[2]) @ d[3:] + s[5] * d_rotation(s[2]) @ nu
        qdd_inertial = v.inertial_acceleration(0.0, s)
        scale = np.abs(qdd_body).max() + np.abs(s[5] * d_rotation(s[2]) @ nu).max() + 1e-300
        np.testing.assert_allclose(qdd_inertial, qdd_body, rtol=0, atol=1e-11 * scale)


def test_frame_helpers_round_trip_and_rotation_is_orthogonal(rng):
    for _ in range(50):
        phi = rng.uniform(-10, 10)
        vec = rng.normal(size=3)
        b = hb.rotation(phi)
        np.testing.assert_allclose(b @ b.T, np.eye(3), atol=1e-15)
        np.testing.assert_allclose(hb.inertial_to_body(phi, hb.body_to_inertial(phi, vec)), vec)
        np.testing.assert_allclose(hb.body_to_inertial(phi, vec), b @ vec)


def test_added_mass_shapes_match_published_values():
    e = hb.AddedMass.ellipse(a=1.0, b=0.5, rho=1000.0)
    assert e.m11 == pytest.approx(785.398, abs=5e-4)
    assert e.m22 == pytest.approx(3141.593, abs=5e-4)
    assert e.m33 == pytest.approx(220.893, abs=5e-4)
    s = hb.AddedMass.prolate_spheroid(a=2.0, b=1.0, rho=1000.0)
    m_f = 1000.0 * 4.0 / 3.0 * math.pi * 2.0
    assert s.m11 / m_f == pytest.approx(0.21002, abs=5e-6)
    assert s.m22 / m_f == pytest.approx(0.70421, abs=5e-6)
    i_f = m_f * (2.0**2 + 1.0**2) / 5.0
    assert s.m33 / i_f == pytest.approx(0.23942, abs=5e-6)


def test_mass_matrix_is_rigid_plus_added(coupled_vessel):
    m = coupled_vessel.mass_matrix
    np.testing.assert_allclose(
        m, coupled_vessel.body.mass_matrix + coupled_vessel.added_mass.matrix, rtol=1e-15
    )
    phi = 0.7
    b = hb.rotation(phi)
    np.testing.assert_allclose(coupled_vessel.inertial_mass_matrix(phi), b @ m @ b.T, rtol=1e-14)


def test_energy_rate_is_the_power_of_the_non_conservative_forces(coupled_vessel, rng):
    v = coupled_vessel
    spring = v.forces[-1]
    for _ in range(200):
        s = random_state(rng)
        d = v.derivative(0.0, s)
        kinetic_rate = s[3:] @ v.mass_matrix @ d[3:]
        # dV/dt of the spring by a central difference along the motion.
        h = 1e-6
        potential_rate = (spring.potential(s + h * d) - spring.potential(s - h * d)) / (2 * h)
        power = v.power(0.0, s)
        scale = abs(kinetic_rate) + abs(potential_rate) + abs(power) + 1e-300
        assert kinetic_rate + potential_rate == pytest.approx(power, abs=1e-7 * scale)


def test_impulses_are_constant_without_forces(rng):
    v = hb.Vessel(
        body=hb.RigidBody(mass=5.0e3, j_g=8.0e3, x_g=1.2, y_g=-0.3),
        added_mass=hb.AddedMass(m11=900.0, m12=120.0, m13=-300.0, m22=4.0e3, m23=1.5e3, m33=6.0e3),
    )
    s0 = np.array([3.0, -2.0, 0.4, 1.0, 0.3, 0.1])
    run = hb.simulate(v, s0, (0.0, 200.0), rtol=1e-11, atol=1e-12)
    p0 = v.linear_impulse(s0)
    h0 = v.angular_impulse(s0)
    for s in run.state:
        np.testing.assert_allclose(v.linear_impulse(s), p0, rtol=1e-8, atol=1e-8 * np.abs(p0).max())
        assert v.angular_impulse(s) == pytest.approx(h0, rel=1e-7, abs=1e-7 * np.abs(p0).max())


def test_force_models_report_the_parameters_they_were_given():
    s = hb.Spring(point=(1, 2), anchor=(3, 4), stiffness=5, rest_length=6, tension_only=True)
    assert (s.point, s.anchor, s.stiffness, s.rest_length, s.tension_only) == (
        (1, 2),
        (3, 4),
        5,
        6,
        True,
    )
    f = hb.InertialForce(f_x=1, f_y=2, x_p=3, y_p=4)
    assert (f.f_x, f.f_y, f.x_p, f.y_p) == (1, 2, 3, 4)
    r = hb.Rudder(point=(-3, 0), area=2, rho=1000, lift_slope=3, angle_deg=10, stall_angle=0.5)
    assert (r.point, r.area, r.rho, r.lift_slope, r.stall_angle) == ((-3, 0), 2, 1000, 3, 0.5)
    assert r.angle == pytest.approx(math.radians(10), rel=1e-15)
    np.testing.assert_array_equal(hb.QuadraticDamping(d_u=1, d_v=2).coefficients, [1, 2, 0])
    np.testing.assert_array_equal(hb.BodyForce(x=1, n=3).tau, [1, 0, 3])
    np.testing.assert_array_equal(hb.LinearDamping.diagonal(1, 2, 3).d, np.diag([1, 2, 3]))
