"""simulate_batch: workload W2 in a few lines, parallel equals serial, failures
stay with their trajectory, bad input is refused before work, and Dask."""

import math
import pickle

import numpy as np
import pytest

import hydrobody as hb


def w2(n: int = 10_000):
    """Workload W2: V1 with random thrust, yaw moment and initial surge."""
    rng = np.random.default_rng(42)
    thrust = rng.uniform(1e5, 5e5, n)
    moment = rng.uniform(-5e6, 5e6, n)
    u0 = rng.uniform(0.0, 3.0, n)
    vessels = [hb.reference_v1(x=x, n=m) for x, m in zip(thrust, moment, strict=True)]
    states0 = np.zeros((n, 6))
    states0[:, 3] = u0
    return vessels, states0


def test_w2_runs_as_a_batch_and_matches_solo_runs():
    vessels, states0 = w2()
    res = hb.simulate_batch(vessels, states0, (0.0, 100.0), method="rk4", dt=0.05)
    assert res.state.shape == (10_000, 6) and res.state.dtype == np.float64
    assert res.success.all() and (res.nsteps == 2000).all()
    assert res.status.shape == (10_000,) and set(res.status) == {"success"}
    for i in [0, 4321, 9999]:
        solo = hb.simulate(vessels[i], states0[i], (0.0, 100.0), method="rk4", dt=0.05)
        np.testing.assert_array_equal(res.state[i], solo.state[-1])
    assert len(res) == 10_000 and "succeeded=10000" in repr(res)


def test_parallel_equals_serial_bit_for_bit():
    vessels, states0 = w2(200)
    for kw in [{"method": "rk4", "dt": 0.05}, {"rtol": 1e-8, "atol": 1e-8}]:
        one = hb.simulate_batch(vessels, states0, (0.0, 100.0), threads=1, **kw)
        two = hb.simulate_batch(vessels, states0, (0.0, 100.0), threads=2, **kw)
        np.testing.assert_array_equal(one.state, two.state)
        np.testing.assert_array_equal(one.nfev, two.nfev)


def test_full_trajectories_on_a_shared_grid():
    vessels, states0 = w2(8)
    te = np.linspace(0.0, 100.0, 11)
    res = hb.simulate_batch(vessels, states0, (0.0, 100.0), keep="full", t_eval=te)
    assert res.state.shape == (8, 11, 6)
    np.testing.assert_array_equal(res.t, te)
    solo = hb.simulate(vessels[3], states0[3], (0.0, 100.0), t_eval=te)
    np.testing.assert_array_equal(res.state[3], solo.state)
    res = hb.simulate_batch(vessels[0], states0, (0.0, 10.0), keep="full", method="rk4", dt=0.5)
    assert res.state.shape == (8, 21, 6)
    with pytest.raises(ValueError, match="t_eval"):
        hb.simulate_batch(vessels, states0, (0.0, 10.0), keep="full")


def test_a_failing_trajectory_leaves_the_others_identical():
    vessels, states0 = w2(5)
    clean = hb.simulate_batch(vessels, states0, (0.0, 100.0), method="rk4", dt=0.05)
    base = vessels[2]

    def blows_up(t, s):
        return (math.nan, 0.0, 0.0) if t > 30.0 else (0.0, 0.0, 0.0)

    vessels[2] = hb.Vessel(
        body=base.body, added_mass=base.added_mass, forces=[*base.forces, blows_up]
    )
    res = hb.simulate_batch(vessels, states0, (0.0, 100.0), method="rk4", dt=0.05)
    assert list(res.status) == ["success", "success", "unstable", "success", "success"]
    assert 29.9 < res.t_final[2] <= 30.0
    assert np.isfinite(res.state).all()
    ok = [0, 1, 3, 4]
    np.testing.assert_array_equal(res.state[ok], clean.state[ok])


def test_a_python_force_exception_is_raised_from_the_batch():
    vessels, states0 = w2(4)

    def broken(t, s):
        raise ZeroDivisionError("lookup table empty")

    base = vessels[1]
    vessels[1] = hb.Vessel(body=base.body, added_mass=base.added_mass, forces=[broken])
    with pytest.raises(ZeroDivisionError, match="lookup table empty"):
        hb.simulate_batch(vessels, states0, (0.0, 10.0), method="rk4", dt=0.05)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"states0": np.zeros((3, 5))}, ValueError, r"states0: expected shape \(n, 6\)"),
        ({"vessels": [hb.reference_v1()] * 2}, ValueError, "vessels: expected 3"),
        ({"vessels": [1, 2, 3]}, TypeError, r"vessels\[0\]"),
        ({"keep": "some"}, ValueError, "keep"),
        ({"threads": 0}, ValueError, "threads = 0"),
        ({"threads": 2**100}, ValueError, r"threads = 12676506002282294(0){14}: must be < 2\^63"),
        ({"method": "rk4"}, ValueError, "dt: required"),
    ],
)
def test_bad_input_is_refused_before_any_work(kwargs, error, match):
    args = {"vessels": hb.reference_v1(), "states0": np.zeros((3, 6)), **kwargs}
    with pytest.raises(error, match=match):
        hb.simulate_batch(args.pop("vessels"), args.pop("states0"), (0.0, 1.0), **args)
    bad = np.zeros((3, 6))
    bad[1, 2] = np.inf
    with pytest.raises(ValueError, match=r"states0\[1\]\[2\] = inf"):
        hb.simulate_batch(hb.reference_v1(), bad, (0.0, 1.0))


def test_progress_bar_and_ctrl_c(capsys):
    pytest.importorskip("tqdm")
    vessels, states0 = w2(300)
    res = hb.simulate_batch(vessels, states0, (0.0, 100.0), method="rk4", dt=0.05, progress=True)
    assert res.success.all()
    assert "300/300" in capsys.readouterr().err
    # Ctrl-C (SIGINT to the main thread) stops a long batch with KeyboardInterrupt.
    import _thread
    import signal
    import threading
    import time

    vessels, states0 = w2(20_000)
    # Python's own SIGINT handler, which a process started in the background
    # by a shell without job control lacks (SIGINT ignored, so that
    # interrupt_main would do nothing).
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.3, _thread.interrupt_main)
        start = time.perf_counter()
        timer.start()
        with pytest.raises(KeyboardInterrupt):
            hb.simulate_batch(vessels, states0, (0.0, 1000.0), method="rk4", dt=0.05)
        assert time.perf_counter() - start < 10.0  # the whole batch would take over a minute
        timer.join()
    finally:
        signal.signal(signal.SIGINT, previous)


def test_w2_on_a_dask_cluster_gives_the_local_results_bit_for_bit():
    distributed = pytest.importorskip("dask.distributed")
    vessels, states0 = w2(2000)
    local = hb.simulate_batch(vessels, states0, (0.0, 100.0), method="rk4", dt=0.05)
    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as cluster,
        distributed.Client(cluster) as client,
    ):
        # The README's recipe: chunks of the batch, each on a worker.
        chunks = np.array_split(np.arange(len(vessels)), 4)
        futures = [
            client.submit(
                hb.simulate_batch,
                [vessels[i] for i in idx],
                states0[idx],
                (0.0, 100.0),
                method="rk4",
                dt=0.05,
                threads=1,
            )
            for idx in chunks
        ]
        remote = np.concatenate([r.state for r in client.gather(futures)])
    np.testing.assert_array_equal(remote, local.state)


def test_batch_results_pickle():
    vessels, states0 = w2(6)
    res = hb.simulate_batch(vessels, states0, (0.0, 10.0), method="rk4", dt=0.05)
    back = pickle.loads(pickle.dumps(res))
    assert back == res
    np.testing.assert_array_equal(back.state, res.state)
    assert list(back.status) == list(res.status)
