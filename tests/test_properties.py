"""Property-based tests: every public constructor and function, driven with
random arguments of every kind (finite, non-finite, huge, tiny, wrong type,
wrong shape), answers with an error that names the argument or with a
truthful result: never a panic, an abort, a hang, or a NaN called success.
"""

from __future__ import annotations

import math
import pickle
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import hydrobody as hb

SETTINGS = settings(
    max_examples=150,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
    derandomize=True,
)

# Numbers a careless or hostile caller might pass.
numbers = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 5e-324, 2.0**63, -1.0]),
    st.integers(min_value=-(2**70), max_value=2**70),
)
# Anything at all in an argument's place.
anything = st.one_of(
    numbers,
    st.none(),
    st.booleans(),
    st.text(max_size=5),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=7),
    st.lists(st.lists(st.floats(width=32), max_size=4), max_size=4),
    st.tuples(numbers, numbers),
    st.builds(np.zeros, st.tuples(st.integers(0, 4), st.integers(0, 7))),
    st.dictionaries(st.text(max_size=3), numbers, max_size=2),
)

STATUSES = {
    "success",
    "event",
    "max_steps",
    "step_too_small",
    "unstable",
    "stiff",
    "event_failed",
    "panicked",
    "cancelled",
    "output_limit",
}


def answers_well(make, name: str):
    """`make()` returns, or raises a ValueError/TypeError whose message names `name`."""
    try:
        # A warning (rtol raised to its floor, say) is a truthful answer too.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            return make()
    except (ValueError, TypeError) as e:
        # pyo3 names an argument it could not convert in a note
        # ("while processing 'm11'"), which the traceback shows.
        said = " ".join([str(e), *getattr(e, "__notes__", [])])
        # A rule of a whole matrix (positive definite) names the matrix.
        whole = isinstance(e, hb.InvalidInputError) and "M_A" in (e.field or "")
        assert name in said or whole, f"the error does not name {name!r}: {e!r}"
        return None


def valid_kwargs() -> dict[str, dict]:
    return {
        "RigidBody": {"mass": 10.0, "j_g": 3.0, "x_g": 0.1, "y_g": -0.2},
        "AddedMass": {"m11": 1.0, "m12": 0.1, "m13": 0.0, "m22": 4.0, "m23": 0.2, "m33": 2.0},
        "QuadraticDamping": {"d_u": 1.0, "d_v": 2.0, "d_r": 3.0},
        "BodyForce": {"x": 1.0, "y": 2.0, "n": 3.0},
        "InertialForce": {"f_x": 1.0, "f_y": 2.0, "x_p": 3.0, "y_p": 4.0},
        "Spring": {"point": (1.0, 0.0), "anchor": (5.0, 0.0), "stiffness": 2.0, "rest_length": 1.0},
        "Rudder": {"point": (-3.0, 0.0), "area": 1.0, "rho": 1025.0, "lift_slope": 3.0},
        "LinearDamping": {"d": np.eye(3)},
    }


@SETTINGS
@given(
    cls=st.sampled_from(sorted(valid_kwargs())),
    data=st.data(),
    value=anything,
)
def test_every_constructor_answers_any_argument_well(cls, data, value):
    kwargs = valid_kwargs()[cls]
    key = data.draw(st.sampled_from(sorted(kwargs)))
    kwargs = {**kwargs, key: value}
    obj = answers_well(lambda: getattr(hb, cls)(**kwargs), key)
    if obj is not None:
        # What was accepted is a valid object that survives a round trip.
        assert pickle.loads(pickle.dumps(obj)) == obj
        if hasattr(obj, "force"):
            assert np.isfinite(obj.force(0.0, [0, 0, 0, 1.0, 0.1, 0.01])).all()


@SETTINGS
@given(
    method=st.sampled_from(["ellipse", "circle", "flat_plate", "prolate_spheroid"]), data=st.data()
)
def test_added_mass_shapes_answer_any_argument_well(method, data):
    args = {
        "ellipse": {"a": 1.0, "b": 0.5, "rho": 1000.0, "span": 1.0},
        "circle": {"radius": 1.0, "rho": 1000.0, "span": 2.0},
        "flat_plate": {"half_chord": 1.0, "rho": 1000.0, "span": 1.0},
        "prolate_spheroid": {"a": 2.0, "b": 0.5, "rho": 1000.0},
    }[method]
    key = data.draw(st.sampled_from(sorted(args)))
    args = {**args, key: data.draw(anything)}
    ma = answers_well(lambda: getattr(hb.AddedMass, method)(**args), key)
    if ma is not None:
        assert np.isfinite(ma.matrix).all()
        assert np.linalg.eigvalsh(ma.matrix).min() >= -1e-9 * np.abs(ma.matrix).max()


def small_vessel() -> hb.Vessel:
    return hb.Vessel(
        body=hb.RigidBody(mass=100.0, j_g=50.0),
        added_mass=hb.AddedMass.symmetric_body(m11=10.0, m22=80.0, m33=20.0),
        forces=[hb.LinearDamping.diagonal(5.0, 40.0, 10.0)],
    )


SIMULATE_ARGS = {
    "state0": [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
    "t_span": (0.0, 5.0),
    "method": "rk45",
    "t_eval": None,
    "dt": None,
    "rtol": 1e-6,
    "atol": None,
    "max_step": None,
    "first_step": None,
    "max_steps": None,
    "events": None,
    "dense_output": False,
    "event_samples": None,
}


@SETTINGS
@given(
    key=st.sampled_from(sorted(SIMULATE_ARGS)),
    value=anything,
    method=st.sampled_from(["rk45", "rk4"]),
)
def test_simulate_answers_any_argument_well(key, value, method):
    args = {**SIMULATE_ARGS, "method": method, "dt": 0.1 if method == "rk4" else None}
    args[key] = value
    state0, t_span = args.pop("state0"), args.pop("t_span")
    # A huge span with a tiny step is bounded by max_steps, not run for days.
    run = answers_well(lambda: hb.simulate(small_vessel(), state0, t_span, **args), key)
    if run is None:
        return
    assert run.status in STATUSES
    assert len(run.t) == run.state.shape[0]
    assert np.isfinite(run.state).all(), "a non-finite state returned as a result"


@SETTINGS
@given(
    key=st.sampled_from(["states0", "t_span", "keep", "threads", "dt", "max_steps"]),
    value=anything,
)
def test_simulate_batch_answers_any_argument_well(key, value):
    args = {
        "states0": np.array([[0.0, 0.0, 0.0, 1.0, 0.0, 0.0]] * 3),
        "t_span": (0.0, 2.0),
        "keep": "final",
        "threads": 1,
        "dt": 0.1,
        # (Bounded here only to keep the suite quick: huge spans are bounded
        # by the default max_steps too, in seconds rather than milliseconds.)
        "max_steps": 10_000,
    }
    args[key] = value
    states0, t_span = args.pop("states0"), args.pop("t_span")
    res = answers_well(
        lambda: hb.simulate_batch(small_vessel(), states0, t_span, method="rk4", **args), key
    )
    if res is None:
        return
    for status, success, state in zip(res.status, res.success, res.state, strict=True):
        assert status in STATUSES
        if success:
            assert np.isfinite(state).all()


@SETTINGS
@given(
    key=st.sampled_from(
        ["states0", "t_span", "method", "keep", "threads", "rtol", "max_steps", "event_samples"]
    ),
    value=anything,
)
def test_simulate_ship_batch_answers_any_argument_well(key, value):
    gear = hb.Actuator.steering_gear(35.0, 2.32, 0.5)
    ship = hb.Ship(hb.kvlcc2(), gear, hb.Actuator.shaft(40.0, 1.0), rudder=0.2)
    state = ship.state([0.0, 0.0, 0.0, hb.kvlcc2_service_speed(), 0.0, 0.0])
    args = {
        "states0": np.array([state] * 3),
        "t_span": (0.0, 2.0),
        "method": "rk45",
        "keep": "final",
        "threads": 1,
        "rtol": 1e-6,
        # (Bounded to keep the suite quick, as in the vessels' batch above.)
        "max_steps": 10_000,
        "event_samples": 4,
    }
    args[key] = value
    states0, t_span = args.pop("states0"), args.pop("t_span")
    res = answers_well(lambda: hb.simulate_ship_batch(ship, states0, t_span, **args), key)
    if res is None:
        return
    for status, state in zip(res["status"], res["states"], strict=True):
        assert status in STATUSES | {"error"}
        if status == "success":
            assert np.isfinite(state).all()


def test_threads_beyond_the_cap_are_refused_at_once():
    with pytest.raises(hb.InvalidInputError, match="threads") as caught:
        hb.simulate_batch(
            small_vessel(), np.zeros((2, 6)), (0, 1), method="rk4", dt=0.1, threads=10**6
        )
    assert caught.value.field == "threads"


@SETTINGS
@given(
    key=st.sampled_from(["t", "y", "status", "counts", "events", "dense"]),
    value=anything,
)
def test_pickled_trajectories_are_checked_when_read_back(key, value):
    run = hb.simulate(small_vessel(), [0, 0, 0, 1.0, 0, 0], (0.0, 2.0), dense_output=True)
    names = ["t", "y", "status", "message", "counts", "events", "dense", "stiff", "warnings"]
    vessel, parts = run.__reduce__()[1]
    parts = dict(zip(names, parts, strict=True))
    parts[key] = value
    try:
        back = hb._hydrobody._trajectory_from_parts(vessel, tuple(parts.values()))
    except (ValueError, TypeError):
        return
    # What was accepted holds together.
    assert back.state.shape == (len(back.t), 6)
    assert back.status in STATUSES


@SETTINGS
@given(text=st.text(max_size=300))
def test_scenario_text_of_any_kind_is_answered(text):
    try:
        hb.Scenario.from_toml(text)
    except hb.ScenarioError as e:
        assert str(e).startswith("scenario: ")


@SETTINGS
@given(
    line=st.sampled_from(
        [
            "end",
            "start",
            "interval",
            "mass",
            "j_g",
            "x",
            "stiffness",
            "rtol",
            "dt",
            "max_steps",
            "heading_deg",
            "u",
            "area",
        ]
    ),
    value=st.one_of(
        st.sampled_from(["nan", "inf", "-inf", '"20"', "[1, 2]", "true", "{ a = 1 }"]),
        st.floats(allow_nan=False, allow_infinity=False).map(repr),
        st.integers(min_value=-(2**70), max_value=2**70).map(str),
    ),
)
def test_a_mutated_scenario_is_answered(line, value):
    text = hb.Scenario.default_text() + (
        '\n[[forces]]\ntype = "rudder"\npoint = [-30.0, 0.0]\narea = 10.0\nrho = 1025.0\n'
        "lift_slope = 3.0\n"
    )
    lines = [
        f"{line} = {value}" if ln.split("=")[0].strip() == line else ln for ln in text.splitlines()
    ]
    try:
        sc = hb.Scenario.from_toml("\n".join(lines))
    except hb.ScenarioError as e:
        # A value that is no TOML (an integer beyond 64 bits) is a syntax
        # error, located by line; any other names its key path.
        assert e.path or "TOML parse error" in str(e), f"no key path in {e}"
        return
    if abs(sc.t_span[1] - sc.t_span[0]) <= 1e4:
        run = sc.run()
        assert np.isfinite(run.state).all()
        if len(run.t):
            sc.summary(run)


def test_a_run_with_no_points_has_no_summary_but_no_panic():
    sc = hb.Scenario.default()
    run = hb.simulate(sc.vessel, sc.state0, (0.0, 1.0), t_eval=[])
    with pytest.raises(hb.InvalidInputError, match="no points"):
        sc.summary(run)


def test_huge_output_counts_are_refused_before_allocating():
    base = hb.Scenario.default_text()
    for end, interval in [("1e15", "1.0"), ("600.0", "1e-300")]:
        text = base.replace("end = 600.0", f"end = {end}").replace(
            "interval = 1.0", f"interval = {interval}"
        )
        with pytest.raises(hb.ScenarioError, match="output") as caught:
            hb.Scenario.from_toml(text)
        assert caught.value.path == "output"
    with pytest.raises(hb.ScenarioError) as caught:
        hb.Scenario.from_toml(base.replace("end = 600.0", "end = inf"))
    assert caught.value.path == "time.end"
    with pytest.raises(hb.InvalidInputError, match="max_steps"):
        hb.simulate(small_vessel(), [0] * 6, (0, 1), max_steps=10**12)


def test_a_nan_force_names_the_component_that_went_non_finite():
    def surge_nan(t, s):
        return (math.nan if t > 1.0 else 0.0, 0.0, 0.0)

    vessel = hb.Vessel(body=hb.RigidBody(mass=10.0, j_g=2.0), forces=[surge_nan])
    for method, dt in [("rk4", 0.1), ("rk45", None)]:
        run = hb.simulate(vessel, [0, 0, 0, 1.0, 0, 0], (0.0, 5.0), method=method, dt=dt)
        assert run.status == "unstable"
        assert "component 3 (u)" in run.message, run.message
