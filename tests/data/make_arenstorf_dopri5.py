"""Reference step counts of Hairer's DOPRI5 on the Arenstorf orbit.

Runs the DOPRI5 code that scipy wraps (``scipy.integrate.ode`` with
``set_integrator("dopri5")``) on the Arenstorf orbit of Hairer, Norsett and
Wanner, *Solving Ordinary Differential Equations I*, 2nd ed., eq. (0.1),
over one period, and writes the code's own counters (IWORK(17..20): function
evaluations, steps, accepted and rejected steps) and the final state to
``arenstorf_dopri5.toml``.

    python tests/data/make_arenstorf_dopri5.py

Settings: scalar rtol = atol, DOPRI5's defaults (safety 0.9, step ratio in
[0.2, 10], beta 0.04, automatic initial step, h_max = the span).
"""

from pathlib import Path

import numpy as np
import scipy
from scipy.integrate import ode

MU = 0.012277471
MU1 = 1.0 - MU
Y0 = [0.994, 0.0, 0.0, -2.00158510637908252240537862224]
T_END = 17.0652165601579625588917206249


def arenstorf(t, y):
    y1, y2, v1, v2 = y
    d1 = ((y1 + MU) ** 2 + y2**2) ** 1.5
    d2 = ((y1 - MU1) ** 2 + y2**2) ** 1.5
    return [
        v1,
        v2,
        y1 + 2.0 * v2 - MU1 * (y1 + MU) / d1 - MU * (y1 - MU1) / d2,
        y2 - 2.0 * v1 - MU1 * y2 / d1 - MU * y2 / d2,
    ]


def run(tol):
    r = ode(arenstorf).set_integrator("dopri5", rtol=tol, atol=tol, nsteps=100000)
    r.set_initial_value(Y0, 0.0)
    y = r.integrate(T_END)
    assert r.successful()
    iwork = r._integrator.iwork
    return {
        "rhs_evaluations": int(iwork[16]),
        "steps": int(iwork[17]),
        "accepted": int(iwork[18]),
        "rejected": int(iwork[19]),
        "final_state": [float(v) for v in y],
    }


def main():
    lines = [
        "# Hairer's DOPRI5 (through scipy.integrate.ode 'dopri5') on the Arenstorf",
        "# orbit over one period. Made by tests/data/make_arenstorf_dopri5.py with",
        f"# scipy {scipy.__version__}, numpy {np.__version__}.",
    ]
    for tol in (1e-7, 1e-10):
        res = run(tol)
        lines.append("")
        lines.append("[[run]]")
        lines.append(f"tol = {tol!r}")
        for key in ("rhs_evaluations", "steps", "accepted", "rejected"):
            lines.append(f"{key} = {res[key]}")
        lines.append("final_state = [" + ", ".join(repr(v) for v in res["final_state"]) + "]")
    out = Path(__file__).with_name("arenstorf_dopri5.toml")
    out.write_text("\n".join(lines) + "\n")
    print(out.read_text())


if __name__ == "__main__":
    main()
