"""The integrator's options are one record, read alike from Python's
keywords and from a scenario's [integrator] table."""

import numpy as np
import pytest

import hydrobody as hb

# The default scenario (V1 in W1) with an [integrator] table of every kind
# of option, and no [output] interval.
SCENARIO = (
    hb.Scenario.default_text().split("[integrator]")[0]
    + """
[integrator]
method = "rk45"
rtol = 1e-9
atol = [1e-9, 1e-9, 1e-9, 1e-10, 1e-10, 1e-10]
max_step = 70.0
first_step = 0.01
max_steps = 5000
t_eval = [0.0, 2.5, 7.0, 600.0]
"""
)


def test_a_scenarios_integrator_table_and_the_same_keywords_run_the_same():
    sc = hb.Scenario.from_toml(SCENARIO)
    from_file = sc.run()
    by_keywords = hb.simulate(
        sc.vessel,
        sc.state0,
        sc.t_span,
        method="rk45",
        rtol=1e-9,
        atol=np.array([1e-9, 1e-9, 1e-9, 1e-10, 1e-10, 1e-10]),
        max_step=70.0,
        first_step=0.01,
        max_steps=np.int64(5000),
        t_eval=[0.0, 2.5, 7.0, 600.0],
    )
    np.testing.assert_array_equal(from_file.t, [0.0, 2.5, 7.0, 600.0])
    np.testing.assert_array_equal(from_file.state, by_keywords.state)
    assert from_file.nfev == by_keywords.nfev
    # Another option makes another run: the keywords were read, not dropped.
    coarse = hb.simulate(sc.vessel, sc.state0, sc.t_span, rtol=1e-4, t_eval=[0.0, 600.0])
    assert coarse.nfev < by_keywords.nfev


def test_an_unknown_option_or_a_wrong_type_is_a_type_error_naming_it():
    v, s0 = hb.reference_v1(), [0, 0, 0, 2.0, 0, 0]
    with pytest.raises(TypeError, match="rtl") as caught:
        hb.simulate(v, s0, (0.0, 1.0), rtl=1e-8)
    assert "rtol" in str(caught.value)  # the keys it does hold, listed
    with pytest.raises(TypeError, match="rtol"):
        hb.simulate(v, s0, (0.0, 1.0), rtol="tight")
    with pytest.raises(TypeError, match="dense_output: not an option of this function"):
        hb.simulate_batch(v, np.array([s0]), (0.0, 1.0), dense_output=True)
    with pytest.raises(hb.InvalidInputError) as refused:
        hb.simulate(v, s0, (0.0, 1.0), method="euler")
    assert refused.value.field == "method"
    with pytest.raises(hb.InvalidInputError) as refused:
        hb.simulate(v, s0, (0.0, 1.0), max_step=-1.0)
    assert refused.value.field == "max_step"


def test_none_keeps_an_options_default():
    v, s0 = hb.reference_v1(), [0, 0, 0, 2.0, 0, 0]
    a = hb.simulate(v, s0, (0.0, 10.0), rtol=None, atol=None, max_step=None, max_steps=None)
    b = hb.simulate(v, s0, (0.0, 10.0))
    np.testing.assert_array_equal(a.state, b.state)


def test_the_command_lines_help_lists_the_records_keys():
    from hydrobody.cli import SCENARIO_HELP

    line = next(ln for ln in SCENARIO_HELP.splitlines() if "[integrator]" in ln)
    for key in ("method", "t_eval", "dt", "rtol", "atol", "max_step", "max_steps"):
        assert key in line, key


def test_every_field_of_the_record_is_read_from_its_keyword():
    # A valid value for each field: the binding must read every one (a field
    # added to the kernel's record and not to the binding is refused).
    valid = {
        "method": "rk45",
        "t_eval": [0.0, 1.0],
        "dt": 0.1,
        "rtol": 1e-7,
        "atol": 1e-8,
        "max_step": 0.5,
        "first_step": 0.01,
        "max_steps": 1000,
        "dense_output": True,
        "event_samples": 2,
    }
    assert set(valid) == set(hb._hydrobody._integrator_options())
    v, s0 = hb.reference_v1(), [0, 0, 0, 2.0, 0, 0]
    for key, value in valid.items():
        run = hb.simulate(v, s0, (0.0, 1.0), **{key: value})
        assert run.success, key
    # max_step is read: a run bounded to 0.05 s steps takes at least 20.
    assert hb.simulate(v, s0, (0.0, 1.0), max_step=0.05).nsteps >= 20
