"""Wind loads from Python and scenario files: the kernel's model, its
parameters as given, worked values, and bad input refused by name."""

import math

import numpy as np
import pytest

import hydrobody as hb

BLENDERMANN = {"kind": "blendermann", "ship": "tanker_loaded", "s_l": 10.0}


def wind(**kw):
    args = dict(
        speed=20.0,
        frontal_area=1000.0,
        lateral_area=4000.0,
        length=300.0,
        coefficients=BLENDERMANN,
    )
    args.update(kw)
    return hb.Wind(**args)


def test_a_beam_wind_pushes_the_ship_away_from_where_it_comes():
    q = 0.5 * 1.224 * 20.0**2
    # From the +y side: Y = q C_Y A_L with C_Y = -CD_t = -0.70 (tanker, loaded).
    x, y, n = wind(coming_from_deg=90.0).force(0.0, np.zeros(6))
    assert y == pytest.approx(-0.70 * q * 4000.0, rel=1e-12)
    assert n == pytest.approx(10.0 / 300.0 * -0.70 * q * 4000.0 * 300.0, rel=1e-12)
    assert abs(x) < 1e-6
    # Head wind: resistance, C_X = -CD_l,AF(bow) = -0.90.
    assert wind().force(0.0, np.zeros(6))[0] == pytest.approx(-0.90 * q * 1000.0)
    assert wind(coming_from_deg=90.0).coming_from == pytest.approx(math.pi / 2)


def test_a_wind_in_a_scenario_is_the_same_model():
    text = """
[body]
mass = 2.0e6
j_g = 1.0e9
[added_mass]
m11 = 1.0e5
m22 = 1.5e6
m33 = 4.0e8
[[forces]]
type = "linear_damping"
d = [[3.0e4, 0, 0], [0, 4.0e4, 0], [0, 0, 1.0e7]]
[[forces]]
type = "wind"
speed = 15.0
coming_from_deg = -90.0
frontal_area = 500.0
lateral_area = 2000.0
length = 100.0
coefficients = { kind = "blendermann", ship = "offshore_supply", s_l = 0.0 }
[time]
end = 10.0
"""
    sc = hb.Scenario.from_toml(text)
    w = sc.vessel.forces[1]
    assert isinstance(w, hb.Wind)
    assert w.coefficients == {"kind": "blendermann", "ship": "offshore_supply", "s_l": 0.0}
    run = sc.run()
    assert run.success and run.v[-1] > 0.0  # blown toward +y


def test_bad_wind_is_refused_by_name():
    for kw, field in [
        ({"speed": -1.0}, "speed"),
        ({"length": 0.0}, "length"),
        ({"coming_from": math.nan}, "coming_from"),
        (
            {
                "coefficients": {
                    "kind": "table",
                    "angles_deg": [0, 90],
                    "c_x": [0, 0],
                    "c_y": [0, 0],
                    "c_n": [0, 0],
                }
            },
            "coefficients.angles_deg",
        ),
    ]:
        with pytest.raises(hb.InvalidInputError) as e:
            wind(**kw)
        assert e.value.field == field, (field, e.value)
    with pytest.raises((ValueError, TypeError)):
        wind(coefficients={"kind": "blendermann", "ship": "galleon", "s_l": 0.0})


def test_a_run_in_a_current_is_the_still_water_run_carried_by_the_water():
    still = hb.reference_v1()
    moving = hb.Vessel(
        body=still.body, added_mass=still.added_mass, forces=still.forces, current=(0.6, -0.3)
    )
    assert moving.current == (0.6, -0.3)
    s_r = np.array([0.0, 0.0, 0.5, 2.0, 0.1, 0.0])
    s_g = s_r.copy()
    s_g[3:] += s_r[3:] - moving.water_velocity(0.0, s_r)  # nu = nu_r + nu_c
    np.testing.assert_allclose(moving.water_velocity(0.0, s_g), s_r[3:], atol=1e-15)
    times = np.linspace(0.0, 300.0, 31)
    a = hb.simulate(moving, s_g, (0.0, 300.0), t_eval=times, rtol=1e-11, atol=1e-11)
    b = hb.simulate(still, s_r, (0.0, 300.0), t_eval=times, rtol=1e-11, atol=1e-11)
    np.testing.assert_allclose(a.water_velocity(), b.state[:, 3:], atol=1e-8)
    np.testing.assert_allclose(a.heading, b.heading, atol=1e-9)
    np.testing.assert_allclose(a.x, b.x + 0.6 * times, atol=1e-6)
    np.testing.assert_allclose(a.y, b.y - 0.3 * times, atol=1e-6)
    # The current survives pickling and comparison.
    import pickle

    assert pickle.loads(pickle.dumps(moving)) == moving
    assert moving != still


def test_currents_beyond_nature_are_refused():
    v1 = hb.reference_v1()
    with pytest.raises(hb.InvalidInputError) as e:
        hb.Vessel(body=v1.body, current=(30.0, 0.0))
    assert e.value.field == "speed"
    with pytest.raises(hb.InvalidInputError) as e:
        hb.Vessel(body=v1.body, current=(math.nan, 0.0))
    assert e.value.field == "current[0]"
    with pytest.raises(hb.InvalidInputError):
        hb.Vessel(body=v1.body, current=(1.0, 2.0, 3.0))


def test_a_body_carried_by_a_changing_current_goes_where_the_water_goes():
    # V_c = (0.5 sin(0.1 t), 0.2): started with the water, a body feeling
    # only hydrodynamic forces stays with it, at x = 5 (1 - cos(0.1 t)), y = 0.2 t.
    def current(t):
        return (0.5 * math.sin(0.1 * t), 0.2, 0.05 * math.cos(0.1 * t), 0.0)

    def drag(t, s):
        return (-500.0 * s[3], -800.0 * s[4], -1.0e4 * s[5])

    drag.sees_water = True
    body = hb.RigidBody(mass=1.0e3, j_g=5.0e3)
    added = hb.AddedMass.symmetric_body(m11=100.0, m22=800.0, m33=2.0e3)
    v = hb.Vessel(body=body, added_mass=added, forces=[drag], current=current)
    assert v.current is current
    run = hb.simulate(v, [0, 0, 0, 0, 0.2, 0], (0.0, 60.0), rtol=1e-11, atol=1e-12)
    assert run.success, run.message
    np.testing.assert_allclose(run.water_velocity(), 0.0, atol=1e-9)
    np.testing.assert_allclose(run.x, 5.0 * (1 - np.cos(0.1 * run.t)), atol=1e-8)
    np.testing.assert_allclose(run.y, 0.2 * run.t, atol=1e-8)
    # The same drag at the velocity over ground holds the body back.
    del drag.sees_water
    ground = hb.Vessel(body=body, added_mass=added, forces=[drag], current=current)
    run = hb.simulate(ground, [0, 0, 0, 0, 0.2, 0], (0.0, 60.0), rtol=1e-11, atol=1e-12)
    assert np.max(np.abs(run.water_velocity())) > 1e-2


def test_a_current_callable_that_raises_or_runs_wild_stops_the_run():
    body = hb.RigidBody(mass=1.0e3, j_g=5.0e3)

    def broken(t):
        raise RuntimeError("no tide tables")

    with pytest.raises(RuntimeError, match="no tide tables"):
        hb.simulate(hb.Vessel(body=body, current=broken), [0, 0, 0, 1, 0, 0], (0.0, 1.0))
    wild = hb.Vessel(body=body, current=lambda t: (50.0, 0.0, 0.0, 0.0))
    run = hb.simulate(wild, [0, 0, 0, 1, 0, 0], (0.0, 1.0))
    assert run.status == "unstable" and np.isfinite(run.state).all()


def test_gusts_change_the_wind_in_time():
    gusty = wind(coming_from_deg=90.0, gusts={"times": [0.0, 10.0], "speeds": [10.0, 20.0]})
    assert gusty.gusts == {"times": [0.0, 10.0], "speeds": [10.0, 20.0]}
    steady = wind(coming_from_deg=90.0)
    np.testing.assert_allclose(gusty.force(10.0, np.zeros(6)), steady.force(0.0, np.zeros(6)))
    np.testing.assert_allclose(
        gusty.force(0.0, np.zeros(6)), 0.25 * steady.force(0.0, np.zeros(6)), rtol=1e-12
    )
    # Bad gusts are the Python API's errors, named by their keys in `gusts`.
    for gusts, field in [
        ({"times": [0.0, 1.0], "speeds": [1.0]}, "gusts.speeds"),
        ({"times": [1.0, 0.0], "speeds": [1.0, 2.0]}, "gusts.times[1]"),
        ({"times": [0.0, 1.0], "speeds": [1.0, float("nan")]}, "gusts.speeds[1]"),
        ({"times": [0.0, 1.0], "speeds": [1.0, -1.0]}, "gusts.speeds[1]"),
    ]:
        with pytest.raises(hb.InvalidInputError) as caught:
            wind(gusts=gusts)
        assert not isinstance(caught.value, hb.ScenarioError)
        assert caught.value.field == field, str(caught.value)


def test_a_manoeuvre_in_a_current_reports_the_velocity_through_the_water():
    k = hb.kvlcc2()
    drift = hb.Vessel(
        body=k.body,
        added_mass=k.added_mass,
        forces=k.forces,
        added_mass_terms="mmg",
        current=(0.05, 0.0),
    )
    u = hb.kvlcc2_service_speed()
    tc = hb.turning_circle(drift, u, rudder_deg=35.0)
    run = tc.trajectory
    w = run.water_velocity()
    # Straight ahead at first: u through the water, u + 0.05 over ground.
    assert w[0, 0] == pytest.approx(u, rel=1e-12)
    assert run.u[0] == pytest.approx(u + 0.05, rel=1e-12)
    still = hb.turning_circle(k, u, rudder_deg=35.0)
    assert tc.steady_speed == pytest.approx(still.steady_speed, rel=1e-9)
