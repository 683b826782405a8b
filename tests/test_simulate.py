"""simulate from Python: results, stability rates, energy balance, events,
callbacks, pickling, the GIL, and every bad-input path."""

import math
import pickle
import threading
import traceback

import numpy as np
import pytest

import hydrobody as hb

W1_STATE = [0.0, 0.0, 0.0, 2.0, 0.0, 0.0]


def diagonal_vessel(m11: float, m22: float, m33: float) -> hb.Vessel:
    """CG at A and a diagonal added mass: M = diag(M11, M22, M33)."""
    m, jg = 1000.0, 800.0
    return hb.Vessel(
        body=hb.RigidBody(mass=m, j_g=jg),
        added_mass=hb.AddedMass.symmetric_body(m11=m11 - m, m22=m22 - m, m33=m33 - jg),
    )


def test_result_arrays_and_views():
    run = hb.simulate(hb.reference_v1(), W1_STATE, (0.0, 600.0), t_eval=np.arange(601.0))
    assert run.success and run.status == "success"
    assert run.t.shape == (601,) and run.state.shape == (601, 6)
    assert run.state.dtype == np.float64 and run.state.flags["C_CONTIGUOUS"]
    for k, name in enumerate(["x", "y", "heading", "u", "v", "r"]):
        col = getattr(run, name)
        np.testing.assert_array_equal(col, run.state[:, k])
        assert np.shares_memory(col, run.state)
    assert not run.state.flags["WRITEABLE"] and not run.t.flags["WRITEABLE"]
    with pytest.raises(ValueError, match="read-only"):
        run.state[0, 0] = 1.0
    assert run.nsteps == run.naccepted + run.nrejected
    assert len(run) == 601
    # Inertial velocities are B(phi) nu.
    qdot = run.inertial_velocity()
    k = 300
    np.testing.assert_allclose(qdot[k], hb.body_to_inertial(run.heading[k], run.state[k, 3:]))
    assert "success" in repr(run)


def test_numbers_as_lists_tuples_or_arrays_give_the_same_run():
    # Flat lists and tuples of Python floats and ints are read without
    # numpy, anything else through numpy's conversion: every form of the
    # same numbers must give the same run, bit for bit.
    v = hb.reference_v1()
    numbers = [0, 0, 0, 2, 0.5, 0.01]
    times = [0.0, 2.5, 7, 10]
    reference = hb.simulate(
        v, np.array(numbers, float), np.array([0.0, 10.0]), t_eval=np.array(times, float),
        atol=np.full(6, 1e-9),
    )  # fmt: skip
    forms = [
        (numbers, (0, 10), times, [1e-9] * 6),
        (tuple(numbers), [0.0, 10.0], tuple(times), tuple([1e-9] * 6)),
        ([np.float64(x) for x in numbers], (np.float64(0), 10), times, [np.float64(1e-9)] * 6),
        ([False, 0, 0.0, 2, 0.5, 0.01], (0, 10.0), [0.0, 2.5, True * 7, 10], 1e-9),
        # Strided views and integer arrays go through numpy.
        (np.repeat(np.array(numbers, float), 2)[::2], np.array([0, 10]), np.array(times), 1e-9),
    ]
    for state0, span, t_eval, atol in forms:
        run = hb.simulate(v, state0, span, t_eval=t_eval, atol=atol)
        np.testing.assert_array_equal(run.t, reference.t)
        np.testing.assert_array_equal(run.state, reference.state)
    # A value numpy holds in single precision is its float32 value.
    x32 = np.float32(0.1)
    run = hb.simulate(v, [0, 0, 0, 2, x32, 0.01], (0, 1))
    assert run.state[0, 4] == float(x32) != 0.1


def test_slender_body_diverges_at_the_predicted_rate():
    m11, m22, m33, u = 1100.0, 2500.0, 1500.0, 2.0
    sigma = math.sqrt(m11 * (m22 - m11) * u * u / (m22 * m33))
    t1, t2 = 6.0 / sigma, 12.0 / sigma
    atol = [1e-12, 1e-18, 1e-18, 1e-12, 1e-20, 1e-20]
    run = hb.simulate(
        diagonal_vessel(m11, m22, m33),
        [0, 0, 0, u, 1e-9, 0],
        (0.0, t2),
        t_eval=[t1, t2],
        rtol=1e-12,
        atol=atol,
    )
    rate = (math.acosh(run.v[1] / 1e-9) - math.acosh(run.v[0] / 1e-9)) / (t2 - t1)
    assert rate == pytest.approx(sigma, rel=1e-3)


def test_damped_run_balances_energy_with_the_work_of_the_forces():
    run = hb.simulate(
        hb.reference_v1(), W1_STATE, (0.0, 600.0), rtol=1e-10, atol=1e-10, dense_output=True
    )
    e = run.energy()
    de = e[-1] - e[0]
    work = run.work()
    assert de == pytest.approx(work, rel=1e-8)
    assert work < 0  # damping takes more than the thrust gives, from 2 m/s


def test_dense_output_matches_t_eval_and_integrator_steps():
    v = hb.reference_v1()
    full = hb.simulate(v, W1_STATE, (0.0, 100.0), rtol=1e-9, atol=1e-9, dense_output=True)
    # sol at the step ends is the state at the step ends.
    np.testing.assert_allclose(full.sol(full.t), full.state, rtol=1e-13, atol=1e-13)
    te = np.linspace(0.0, 100.0, 37)
    at = hb.simulate(v, W1_STATE, (0.0, 100.0), rtol=1e-9, atol=1e-9, t_eval=te)
    np.testing.assert_allclose(full.sol(te), at.state, rtol=1e-13, atol=1e-13)
    assert full.sol(50.0).shape == (6,)
    with pytest.raises(ValueError, match="outside"):
        full.sol(150.0)
    with pytest.raises(ValueError, match="dense_output"):
        at.sol(1.0)


def test_rk4_lands_on_t_eval_exactly():
    te = np.arange(0.0, 600.0 + 1e-9, 1.0)
    run = hb.simulate(hb.reference_v1(), W1_STATE, (0.0, 600.0), method="rk4", dt=0.05, t_eval=te)
    np.testing.assert_array_equal(run.t, te)
    assert run.nsteps == 12000
    ref = hb.simulate(hb.reference_v1(), W1_STATE, (0.0, 600.0), rtol=1e-12, atol=1e-12, t_eval=te)
    np.testing.assert_allclose(run.state, ref.state, atol=1e-5)


def test_events_follow_the_solve_ivp_convention():
    v = diagonal_vessel(2500.0, 1100.0, 1500.0)

    def sway_zero(t, s):
        return s[4]

    sway_zero.direction = -1.0
    sway_zero.terminal = 2

    run = hb.simulate(
        v, [0, 0, 0, 2.0, 1e-3, 0], (0.0, 500.0), rtol=1e-10, atol=1e-12, events=[sway_zero]
    )
    assert run.status == "event"
    assert len(run.t_events[0]) == 2
    assert run.state_events[0].shape == (2, 6)
    np.testing.assert_allclose(run.state_events[0][:, 4], 0.0, atol=1e-12)
    assert run.t[-1] == run.t_events[0][-1]
    # Falling crossings of v = v0 cos(omega t) are a period apart.
    m11, m22, m33, u = 2500.0, 1100.0, 1500.0, 2.0
    omega = math.sqrt(m11 * (m11 - m22) * u * u / (m22 * m33))
    gap = run.t_events[0][1] - run.t_events[0][0]
    assert gap == pytest.approx(2 * math.pi / omega, rel=1e-3)
    # A direction that is NaN says neither rising nor falling: refused by name.
    sway_zero.direction = float("nan")
    with pytest.raises(hb.InvalidInputError, match=r"events\[0\]\.direction: NaN"):
        hb.simulate(v, [0, 0, 0, 2.0, 1e-3, 0], (0.0, 500.0), events=[sway_zero])


def test_two_roots_in_one_step_are_found_where_event_samples_part_them():
    # g = (t - 3.3)(t - 3.7) crosses zero twice inside the one RK4 step of
    # 10 s. Read at the step's ends alone (scipy's way, event_samples = 1)
    # or at its quarters (the default, 4: g > 0 at 2.5 and 5) it never
    # changes sign; at 20 parts (0.5 s) the sample at 3.5 lies between the
    # roots, which are then both located.
    def twice(t, s):
        return (t - 3.3) * (t - 3.7)

    def run(**samples):
        return hb.simulate(V, W1_STATE, (0.0, 10.0), method="rk4", dt=10.0, events=twice, **samples)

    assert len(run().t_events[0]) == 0
    assert len(run(event_samples=1).t_events[0]) == 0
    found = run(event_samples=20).t_events[0]
    np.testing.assert_allclose(found, [3.3, 3.7], rtol=0, atol=1e-9)


def test_python_force_functions_are_used_alongside_built_ins():
    base = hb.reference_v1()
    thrust = 3.0e5

    def extra(t, s):
        return (thrust * 0.1, 0.0, 0.0)

    v = hb.Vessel(body=base.body, added_mass=base.added_mass, forces=[*base.forces, extra])
    expected = hb.reference_v1(x=3.0e5 * 1.1)
    a = hb.simulate(v, W1_STATE, (0.0, 100.0), rtol=1e-10, atol=1e-10, t_eval=[100.0])
    b = hb.simulate(expected, W1_STATE, (0.0, 100.0), rtol=1e-10, atol=1e-10, t_eval=[100.0])
    np.testing.assert_allclose(a.state, b.state, rtol=1e-12)


class ForceFailure(RuntimeError):
    pass


def test_a_callback_exception_reaches_the_caller_with_its_traceback():
    calls = []

    def failing(t, s):
        calls.append(t)
        if t > 5.0:
            raise ForceFailure(f"thruster failed at t={t:.3f}")
        return (0.0, 0.0, 0.0)

    base = hb.reference_v1()
    v = hb.Vessel(body=base.body, added_mass=base.added_mass, forces=[*base.forces, failing])
    for method, kw in [("rk45", {}), ("rk4", {"dt": 0.05})]:
        calls.clear()
        with pytest.raises(ForceFailure, match="thruster failed") as info:
            hb.simulate(v, W1_STATE, (0.0, 600.0), method=method, **kw)
        frames = [f.name for f in traceback.extract_tb(info.value.__traceback__)]
        assert "failing" in frames
        # It stops promptly: the callable is not called again after it failed.
        assert calls[-1] > 5.0 and sum(1 for t in calls if t > 5.0) == 1


def test_a_callback_with_a_wrong_return_is_a_type_error_naming_it():
    def three_numbers_please(t, s):
        return (1.0, 2.0)

    v = hb.Vessel(body=hb.RigidBody(mass=1.0, j_g=1.0), forces=[three_numbers_please])
    with pytest.raises(TypeError, match="three_numbers_please"):
        hb.simulate(v, [0, 0, 0, 1, 0, 0], (0.0, 1.0))
    with pytest.raises(TypeError, match="three_numbers_please"):
        v.derivative(0.0, [0, 0, 0, 1, 0, 0])


def test_an_event_exception_reaches_the_caller():
    def bad_event(t, s):
        raise KeyError("no such sensor")

    with pytest.raises(KeyError, match="no such sensor"):
        hb.simulate(hb.reference_v1(), W1_STATE, (0.0, 10.0), events=bad_event)


def test_pickle_round_trips_give_equal_objects_and_identical_runs(coupled_vessel):
    objects = [
        coupled_vessel,
        coupled_vessel.body,
        coupled_vessel.added_mass,
        *coupled_vessel.forces,
        hb.Spring(point=(1, 2), anchor=(3, 4), stiffness=5, rest_length=6, tension_only=True),
        hb.Rudder(point=(-30.0, 0.0), area=10.0, rho=1025.0, lift_slope=3.0, angle_deg=10.0),
        hb.reference_v1(),
        hb.Scenario.default(),
    ]
    for obj in objects:
        back = pickle.loads(pickle.dumps(obj))
        assert back == obj, repr(obj)
        assert type(back) is type(obj)
        assert repr(back) == repr(obj)
    v2 = pickle.loads(pickle.dumps(coupled_vessel))
    s0 = [0.0, 0.0, 0.1, 1.0, 0.2, 0.01]
    a = hb.simulate(coupled_vessel, s0, (0.0, 50.0), dense_output=True)
    b = hb.simulate(v2, s0, (0.0, 50.0), dense_output=True)
    np.testing.assert_array_equal(a.state, b.state)
    np.testing.assert_array_equal(a.t, b.t)
    back = pickle.loads(pickle.dumps(a))
    assert back == a
    np.testing.assert_array_equal(back.sol(np.linspace(0, 50, 11)), a.sol(np.linspace(0, 50, 11)))


def test_the_gil_is_released_for_built_in_forces():
    v = hb.reference_v1()
    done = threading.Event()
    ticks = 0

    def work():
        hb.simulate(v, W1_STATE, (0.0, 6000.0), method="rk4", dt=0.002, t_eval=[6000.0])
        done.set()

    th = threading.Thread(target=work)
    th.start()
    while not done.is_set():
        ticks += 1
    th.join()
    # 3 million steps: with the GIL held, this loop could not have run meanwhile.
    assert ticks > 1000


def test_rtol_below_its_floor_is_raised_with_a_warning():
    with pytest.warns(UserWarning, match="rtol"):
        run = hb.simulate(hb.reference_v1(), W1_STATE, (0.0, 1.0), rtol=1e-20, atol=1e-12)
    assert run.success


def test_unstable_and_max_steps_are_reported_not_returned_as_results():
    def blows_up(t, s):
        return (math.nan, 0.0, 0.0) if t >= 5.0 else (0.0, 0.0, 0.0)

    base = hb.reference_v1()
    v = hb.Vessel(body=base.body, added_mass=base.added_mass, forces=[blows_up])
    run = hb.simulate(v, W1_STATE, (0.0, 60.0))
    assert run.status == "unstable" and not run.success
    assert 4.9 < run.t[-1] <= 5.0
    assert np.isfinite(run.state).all()
    assert "(u)" in run.message
    run = hb.simulate(hb.reference_v1(), W1_STATE, (0.0, 600.0), max_steps=10)
    assert run.status == "max_steps" and run.t[-1] < 600.0


BAD_INPUTS = [
    (lambda: hb.RigidBody(mass=-1.0, j_g=1.0), ValueError, "mass = -1"),
    (lambda: hb.RigidBody(mass=1.0, j_g=math.nan), ValueError, "j_g = NaN"),
    (lambda: hb.RigidBody(mass="heavy", j_g=1.0), TypeError, "mass"),
    (lambda: hb.AddedMass(m11=1.0, m22=-1.0), ValueError, "positive semi-definite"),
    (lambda: hb.AddedMass(m11=math.inf), ValueError, "m11 = inf"),
    (lambda: hb.AddedMass.from_derivatives(y_rdot=-1.0, n_vdot=-2.0), ValueError, "Y_rdot"),
    (
        lambda: hb.AddedMass.from_derivatives(y_rdotx=-1.0),
        TypeError,
        "AddedMass.from_derivatives: y_rdotx: unknown field `y_rdotx`, expected one of `x_udot`",
    ),
    (lambda: hb.AddedMass.fitted(x_udot="big"), TypeError, "AddedMass.fitted: x_udot"),
    (lambda: hb.AddedMass.fitted(x_udot=math.nan), ValueError, "NaN"),
    (
        lambda: hb.AddedMass.from_matrix([[1, 2], [3, 4]]),
        ValueError,
        r"matrix: expected shape \(3, 3\)",
    ),
    (
        lambda: hb.AddedMass.from_matrix([[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]),
        ValueError,
        "m\\[0\\]\\[1\\]",
    ),
    (lambda: hb.AddedMass.ellipse(a=1.0, b=0.5, rho=-1.0), ValueError, "rho = -1"),
    (lambda: hb.AddedMass.prolate_spheroid(a=1.0, b=2.0, rho=1.0), ValueError, "b = 2"),
    (lambda: hb.AddedMass.circle(radius=0.0, rho=1.0), ValueError, "radius = 0"),
    (lambda: hb.AddedMass.flat_plate(half_chord=-1.0, rho=1.0), ValueError, "half_chord"),
    (lambda: hb.AddedMass().shifted(x_c=math.nan, y_c=0.0), ValueError, "x_c = NaN"),
    (
        lambda: hb.LinearDamping([[1, 0, 0], [0, math.nan, 0], [0, 0, 1]]),
        ValueError,
        r"d\[1\]\[1\]",
    ),
    (lambda: hb.LinearDamping("stiff"), TypeError, "d: expected an array"),
    (lambda: hb.QuadraticDamping(d_v=-2.0), ValueError, "d_v = -2"),
    (lambda: hb.BodyForce(n=math.inf), ValueError, "N = inf"),
    (lambda: hb.InertialForce(x_p=math.nan), ValueError, "x_p = NaN"),
    (lambda: hb.Spring(point=(0, 0), anchor=(1, 1), stiffness=-1.0), ValueError, "stiffness"),
    (
        lambda: hb.Spring(point=(0, 0), anchor=(1, 1), stiffness=1.0, rest_length=-1.0),
        ValueError,
        "rest_length",
    ),
    (lambda: hb.Vessel(body=hb.RigidBody(mass=1, j_g=1), forces=[42]), TypeError, r"forces\[0\]"),
    (
        lambda: hb.Rudder(point=(0, 0), area=-1.0, rho=1.0, lift_slope=1.0),
        ValueError,
        "area = -1",
    ),
    (
        lambda: hb.Rudder(point=(0, 0), area=1.0, rho=1.0, lift_slope=1.0, angle=0.1, angle_deg=5),
        ValueError,
        "angle",
    ),
    (lambda: hb.Vessel(body="hull"), TypeError, "body"),
    (lambda: hb.reference_v1(x=math.nan), ValueError, "x = NaN"),
    (lambda: hb.body_to_inertial(0.0, [1, 2]), ValueError, r"v: expected shape \(3,\)"),
]


@pytest.mark.parametrize(("make", "error", "match"), BAD_INPUTS)
def test_bad_constructor_input_raises_a_named_error(make, error, match):
    with pytest.raises(error, match=match):
        make()


V = hb.reference_v1()
BAD_SIMULATE = [
    ({"state0": [0, 0, 0, 1, 0]}, ValueError, r"state0: expected shape \(6,\), got \(5,\)"),
    ({"state0": [0, 0, 0, math.nan, 0, 0]}, ValueError, r"state0\[3\] = NaN"),
    ({"state0": "ship"}, TypeError, "state0"),
    ({"t_span": (0.0, 1.0, 2.0)}, ValueError, "t_span: expected two numbers"),
    ({"t_span": (0.0, math.inf)}, ValueError, "t_span"),
    ({"method": "rk5"}, ValueError, "method"),
    ({"method": "rk4"}, ValueError, "dt: required"),
    ({"method": "rk4", "dt": -0.1}, ValueError, "dt = -0.1"),
    ({"rtol": -1.0}, ValueError, "rtol = -1"),
    ({"atol": -1.0}, ValueError, "atol = -1"),
    ({"atol": [1e-6, 1e-6]}, ValueError, "atol: expected"),
    ({"max_step": 0.0}, ValueError, "max_step = 0"),
    ({"first_step": 100.0}, ValueError, "first_step = 100"),
    ({"t_eval": [5.0, 1.0]}, ValueError, r"t_eval\[1\] = 1"),
    ({"t_eval": [20.0]}, ValueError, "within t_span"),
    ({"t_eval": [[1.0]]}, ValueError, "t_eval: expected a 1-D array"),
    ({"events": [3.0]}, TypeError, r"events\[0\]"),
    ({"max_steps": -1}, ValueError, "max_steps = -1: must be >= 1"),
    ({"max_steps": 0}, ValueError, "max_steps = 0: must be >= 1"),
    # Beyond 64 bits: a ValueError with the value, not an OverflowError.
    ({"max_steps": 2**64}, ValueError, r"max_steps = 18446744073709552000: must be < 2\^63"),
    ({"max_steps": -(2**70)}, ValueError, "max_steps = -1180591620717411300000: must be >= 1"),
    ({"max_steps": 10**400}, ValueError, r"max_steps = inf: must be < 2\^63"),
    ({"max_steps": 2.5}, TypeError, "max_steps"),
    ({"event_samples": 0}, ValueError, "event_samples = 0: must be >= 1"),
    ({"event_samples": 1001}, ValueError, "event_samples = 1001: must be <= 1000"),
    ({"event_samples": 2**64}, ValueError, "event_samples = 18446744073709552000"),
    ({"event_samples": 4.0}, TypeError, "event_samples"),
]


@pytest.mark.parametrize(("change", "error", "match"), BAD_SIMULATE)
def test_bad_simulate_input_raises_a_named_error(change, error, match):
    args = {"state0": W1_STATE, "t_span": (0.0, 10.0), **change}
    state0, t_span = args.pop("state0"), args.pop("t_span")
    with pytest.raises(error, match=match):
        hb.simulate(V, state0, t_span, **args)


def test_bad_event_attributes_are_named():
    def g(t, s):
        return s[0]

    g.terminal = "yes"
    with pytest.raises(ValueError, match=r"events\[0\]\.terminal"):
        hb.simulate(V, W1_STATE, (0.0, 1.0), events=[g])


def test_a_stern_rudder_turns_the_vessel_and_does_no_work():
    """A stern rudder at +10 deg pushes the stern to +y: the bow turns clockwise."""
    base = hb.reference_v1(x=3.0e5, n=0.0)
    rudder = hb.Rudder(point=(-36.0, 0.0), area=12.0, rho=1025.0, lift_slope=3.0, angle_deg=10.0)
    v = hb.Vessel(body=base.body, added_mass=base.added_mass, forces=[*base.forces, rudder])
    run = hb.simulate(v, [0, 0, 0, 4.0, 0, 0], (0.0, 120.0), dense_output=True, rtol=1e-10)
    straight = hb.simulate(base, [0, 0, 0, 4.0, 0, 0], (0.0, 120.0), rtol=1e-10)
    assert run.heading[-1] < straight.heading[-1] - 0.3
    # The rudder's lift is normal to the velocity of its point: its power is 0.
    for s in run.state[::10]:
        tau = rudder.force(0.0, s)
        u, vv, r = s[3:]
        assert abs(tau @ [u, vv, r]) <= 1e-9 * np.linalg.norm(tau) * 10.0


@pytest.mark.parametrize(
    ("workload", "repeats", "match"),
    [
        ("w1_rk4", 0, r"repeats.*\[1, 10000\]"),
        ("w1_rk4", -3, r"repeats.*-3"),
        ("w1_rk45", 10_001, r"repeats.*10001"),
        ("w1_rk45", 2**63, r"repeats = 9223372036854776000: must be in \[1, 10000\]"),
        ("w9", 1, "workload"),
    ],
)
def test_the_benchmarks_kernel_timer_checks_its_input(workload, repeats, match):
    # A count from a user's numbers is bounded before anything runs.
    with pytest.raises(ValueError, match=match):
        hb._hydrobody._kernel_median_seconds(workload, repeats)


def test_a_force_that_turns_infinite_is_named_with_its_component():
    v = hb.reference_v1()
    blows = hb.Vessel(
        body=v.body,
        added_mass=v.added_mass,
        forces=[*v.forces, lambda t, s: (0.0, math.inf if t > 1 else 0.0, 0.0)],
    )
    run = hb.simulate(blows, [0, 0, 0, 1, 0, 0], (0, 10))
    assert not run.success
    assert "a user's force model gave a non-finite sway force Y = inf" in run.message
