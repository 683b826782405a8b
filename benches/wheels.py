"""Minimum times of the four benchmark runs from Python, for comparing two
builds of hydrobody side by side: run this alternately with each wheel
installed (two virtual environments), several times, and compare the minima.

    OPENBLAS_NUM_THREADS=1 python benches/wheels.py

Prints one line: W1 by RK4 (12,000 steps, 601 outputs) and by RK45 (1e-8,
601 outputs), KVLCC2's 35-degree turn at model scale (1e-6, 2001 outputs),
each the minimum of 30 runs in microseconds, and 4,096 W2 trajectories on
one thread, the minimum of 9 runs in milliseconds. Timings only: the
answers are checked by `benches/compare.py` and the tests.
"""

import time

import numpy as np
import workloads

import hydrobody as hb


def minimum(run, rounds: int) -> float:
    """The shortest of `rounds` timed calls of `run` (s), after one untimed."""
    run()
    times = []
    for _ in range(rounds):
        t0 = time.perf_counter()
        run()
        times.append(time.perf_counter() - t0)
    return min(times)


def main() -> None:
    v1 = hb.reference_v1()
    s0 = [0.0, 0.0, 0.0, 2.0, 0.0, 0.0]
    t_eval = np.arange(0.0, 601.0)
    turn, u0 = workloads.kvlcc2_turn()
    times = np.linspace(0.0, 200.0, 2001)
    rng = np.random.default_rng(42)
    n = 4096
    thrusts = zip(rng.uniform(2e5, 4e5, n), rng.uniform(2e6, 4e6, n), strict=True)
    fleet = [hb.reference_v1(x=float(x), n=float(m)) for x, m in thrusts]
    states = np.zeros((n, 6))
    states[:, 3] = rng.uniform(1, 3, n)
    runs = {
        "w1_rk4_us": (
            lambda: hb.simulate(v1, s0, (0.0, 600.0), method="rk4", dt=0.05, t_eval=t_eval),
            30,
            1e6,
        ),
        "w1_rk45_us": (
            lambda: hb.simulate(v1, s0, (0.0, 600.0), rtol=1e-8, atol=1e-8, t_eval=t_eval),
            30,
            1e6,
        ),
        "kvlcc2_turn_us": (
            lambda: hb.simulate(
                turn, [0, 0, 0, u0, 0, 0], (0.0, 200.0), rtol=1e-6, atol=1e-6, t_eval=times
            ),
            30,
            1e6,
        ),
        "w2_4096_1thread_ms": (
            lambda: hb.simulate_batch(
                fleet, states, (0.0, 100.0), method="rk4", dt=0.05, threads=1
            ),
            9,
            1e3,
        ),
    }
    shown = [f"{k} {minimum(run, rounds) * unit:.1f}" for k, (run, rounds, unit) in runs.items()]
    print(f"hydrobody {hb.__version__}: " + "  ".join(shown))


if __name__ == "__main__":
    main()
