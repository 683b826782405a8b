"""Side-by-side benchmark: hydrobody against scipy's solve_ivp, numba and
plain Python on the standard workloads, all in one process.

    pip install ".[bench]" && python benches/compare.py [w1] [w2] [kvlcc2]

(all three parts when none is named).

Workloads (README, "Benchmarks"): W1 is the reference vessel V1 from
(0, 0, 0, 2, 0, 0) over 600 s with output every second, by adaptive RK45 at
rtol = atol = 1e-8 and by RK4 with dt = 0.05 s; W2 is 10,000 V1 trajectories
with thrust, yaw moment and initial surge drawn by numpy.random.default_rng(42),
100 s each by RK4 with dt = 0.05 s, final states only.

Every implementation is checked against a reference before its time is
printed (DOP853 at rtol = atol = 1e-13 for W1; hydrobody's RK4, which the
same RK4 must match to rounding, for W2): a fast wrong answer fails the run.
Times are medians of repeated runs; ratios are to hydrobody's time.
"""

from __future__ import annotations

import ctypes
import math
import os
import platform
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from importlib.metadata import version

import numpy as np
import workloads
from scipy.integrate import solve_ivp

import hydrobody as hb
from hydrobody import _hydrobody

try:
    import numba
except ImportError:  # numba is an optional extra
    numba = None

# --- V1, written out here for the peers -------------------------------------
M, XG, YG, JG = 6.0e6, 1.5, 0.2, 2.166e9
M11, M22, M23, M33 = 3.0e5, 4.8e6, 9.12e6, 1.386e9
D = np.array([[6.3e4, 0.0, 0.0], [0.0, 5.4e5, 1.0e6], [0.0, 1.0e6, 1.78e8]])
DU = 2.0e4
TAU = np.array([3.0e5, 2.0e4, 3.0e6])
JA = JG + M * (XG**2 + YG**2)
MASS = np.array(
    [[M + M11, 0.0, -M * YG], [0.0, M + M22, M * XG + M23], [-M * YG, M * XG + M23, JA + M33]]
)
MINV = np.linalg.inv(MASS)
W1_STATE = np.array([0.0, 0.0, 0.0, 2.0, 0.0, 0.0])
W1_SPAN = (0.0, 600.0)
W1_T_EVAL = np.arange(0.0, 601.0)
TOL = 1e-8


def rhs_numpy(t, y, tau=TAU):
    """V1 in body axes with numpy: M nudot + C(nu) nu = tau."""
    phi, nu = y[2], y[3:]
    c, s = math.cos(phi), math.sin(phi)
    p = MASS @ nu
    coriolis = np.array([-nu[2] * p[1], nu[2] * p[0], nu[0] * p[1] - nu[1] * p[0]])
    force = tau - D @ nu - np.array([DU * abs(nu[0]) * nu[0], 0.0, 0.0])
    nudot = MINV @ (force - coriolis)
    return np.concatenate(([nu[0] * c - nu[1] * s, nu[0] * s + nu[1] * c, nu[2]], nudot))


def make_rhs_float(tau_x=TAU[0], tau_n=TAU[2]):
    """V1 in body axes with plain floats (no numpy in the inner loop)."""
    (a00, a01, a02), (a10, a11, a12), _ = MASS.tolist()
    (i00, i01, i02), (i10, i11, i12), (i20, i21, i22) = MINV.tolist()
    (d00, d01, d02), (d10, d11, d12), (d20, d21, d22) = D.tolist()
    ty = TAU[1]

    def rhs(t, y):
        phi, u, v, r = y[2], y[3], y[4], y[5]
        c, s = math.cos(phi), math.sin(phi)
        px = a00 * u + a01 * v + a02 * r
        py = a10 * u + a11 * v + a12 * r
        fx = tau_x - (d00 * u + d01 * v + d02 * r) - DU * abs(u) * u + r * py
        fy = ty - (d10 * u + d11 * v + d12 * r) - r * px
        fn = tau_n - (d20 * u + d21 * v + d22 * r) - (u * py - v * px)
        return [
            u * c - v * s,
            u * s + v * c,
            r,
            i00 * fx + i01 * fy + i02 * fn,
            i10 * fx + i11 * fy + i12 * fn,
            i20 * fx + i21 * fy + i22 * fn,
        ]

    return rhs


def calls_per_batch(fn, target: float) -> int:
    """How many calls of `fn` take about `target` seconds (after a warm-up)."""
    for _ in range(3):
        fn()
    start = time.perf_counter()
    fn()
    once = max(time.perf_counter() - start, 1e-7)
    return max(1, int(target / once))


def race(fns: list, rounds: int, target: float = 0.02, pause: float = 0.0) -> list[float]:
    """Median time per call of each function, timed in interleaved rounds so
    that a slow spell of the machine hits every implementation alike. A
    `pause` between implementations lets the worker threads of the last one
    (numba's and rayon's spin before they sleep) settle first."""
    sizes = [calls_per_batch(f, target) for f in fns]
    samples: list[list[float]] = [[] for _ in fns]
    for _ in range(rounds):
        for f, k, out in zip(fns, sizes, samples, strict=True):
            time.sleep(pause)
            start = time.perf_counter()
            for _ in range(k):
                f()
            out.append((time.perf_counter() - start) / k)
    return [statistics.median(x) for x in samples]


# --- numba peers --------------------------------------------------------------
if numba is not None:
    _MASS, _MINV, _D = MASS.copy(), MINV.copy(), D.copy()

    @numba.njit(cache=True, fastmath=False)
    def nb_rhs(y, tx, ty, tn, out):
        phi, u, v, r = y[2], y[3], y[4], y[5]
        c, s = math.cos(phi), math.sin(phi)
        px = _MASS[0, 0] * u + _MASS[0, 1] * v + _MASS[0, 2] * r
        py = _MASS[1, 0] * u + _MASS[1, 1] * v + _MASS[1, 2] * r
        fx = tx - (_D[0, 0] * u + _D[0, 1] * v + _D[0, 2] * r) - DU * abs(u) * u + r * py
        fy = ty - (_D[1, 0] * u + _D[1, 1] * v + _D[1, 2] * r) - r * px
        fn = tn - (_D[2, 0] * u + _D[2, 1] * v + _D[2, 2] * r) - (u * py - v * px)
        out[0] = u * c - v * s
        out[1] = u * s + v * c
        out[2] = r
        out[3] = _MINV[0, 0] * fx + _MINV[0, 1] * fy + _MINV[0, 2] * fn
        out[4] = _MINV[1, 0] * fx + _MINV[1, 1] * fy + _MINV[1, 2] * fn
        out[5] = _MINV[2, 0] * fx + _MINV[2, 1] * fy + _MINV[2, 2] * fn

    @numba.njit(cache=True)
    def nb_rk4(y0, t0, t1, dt, every, tx, ty, tn):
        n = int(round((t1 - t0) / dt))  # noqa: RUF046 (numba types round() as float)
        out = np.empty((n // every + 1, 6))
        y = y0.copy()
        k1, k2, k3, k4, tmp = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
        out[0] = y
        for i in range(n):
            nb_rhs(y, tx, ty, tn, k1)
            for j in range(6):
                tmp[j] = y[j] + 0.5 * dt * k1[j]
            nb_rhs(tmp, tx, ty, tn, k2)
            for j in range(6):
                tmp[j] = y[j] + 0.5 * dt * k2[j]
            nb_rhs(tmp, tx, ty, tn, k3)
            for j in range(6):
                tmp[j] = y[j] + dt * k3[j]
            nb_rhs(tmp, tx, ty, tn, k4)
            for j in range(6):
                y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            if (i + 1) % every == 0:
                out[(i + 1) // every] = y
        return out

    @numba.njit(cache=True, parallel=True)
    def nb_rk4_batch(y0s, thrust, moment, t1, dt):
        n_traj = y0s.shape[0]
        out = np.empty((n_traj, 6))
        n = int(round(t1 / dt))  # noqa: RUF046 (numba types round() as float)
        for k in numba.prange(n_traj):
            y = y0s[k].copy()
            k1, k2, k3, k4, tmp = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
            for _ in range(n):
                nb_rhs(y, thrust[k], TAU[1], moment[k], k1)
                for j in range(6):
                    tmp[j] = y[j] + 0.5 * dt * k1[j]
                nb_rhs(tmp, thrust[k], TAU[1], moment[k], k2)
                for j in range(6):
                    tmp[j] = y[j] + 0.5 * dt * k2[j]
                nb_rhs(tmp, thrust[k], TAU[1], moment[k], k3)
                for j in range(6):
                    tmp[j] = y[j] + dt * k3[j]
                nb_rhs(tmp, thrust[k], TAU[1], moment[k], k4)
                for j in range(6):
                    y[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
            out[k] = y
        return out

    # Dormand-Prince 5(4) with Hairer's controller and dense output for t_eval.
    _A = np.zeros((7, 7))
    _A[1, :1] = [1 / 5]
    _A[2, :2] = [3 / 40, 9 / 40]
    _A[3, :3] = [44 / 45, -56 / 15, 32 / 9]
    _A[4, :4] = [19372 / 6561, -25360 / 2187, 64448 / 6561, -212 / 729]
    _A[5, :5] = [9017 / 3168, -355 / 33, 46732 / 5247, 49 / 176, -5103 / 18656]
    _A[6, :6] = [35 / 384, 0, 500 / 1113, 125 / 192, -2187 / 6784, 11 / 84]
    _E = np.array([71 / 57600, 0, -71 / 16695, 71 / 1920, -17253 / 339200, 22 / 525, -1 / 40])
    _DD = np.array(
        [
            -12715105075 / 11282082432,
            0,
            87487479700 / 32700410799,
            -10690763975 / 1880347072,
            701980252875 / 199316789632,
            -1453857185 / 822651844,
            69997945 / 29380423,
        ]
    )

    @numba.njit(cache=True)
    def nb_dopri(y0, t0, t1, t_eval, rtol, atol, h):
        k = np.empty((7, 6))
        y, y1, tmp = y0.copy(), np.empty(6), np.empty(6)
        out = np.empty((t_eval.size, 6))
        nb_rhs(y, TAU[0], TAU[1], TAU[2], k[0])
        t, fac_old, reject, i_out, nfev = t0, 1e-4, False, 0, 1
        while i_out < t_eval.size and t_eval[i_out] <= t0:
            out[i_out] = y0
            i_out += 1
        while t < t1:
            last = False
            if t + 1.01 * h >= t1:
                h, last = t1 - t, True
            for st in range(1, 7):
                for j in range(6):
                    acc = 0.0
                    for m in range(st):
                        acc += _A[st, m] * k[m, j]
                    tmp[j] = y[j] + h * acc
                nb_rhs(tmp, TAU[0], TAU[1], TAU[2], k[st])
            nfev += 6
            for j in range(6):
                y1[j] = tmp[j]
            err = 0.0
            for j in range(6):
                e = 0.0
                for m in range(7):
                    e += _E[m] * k[m, j]
                sk = atol + rtol * max(abs(y[j]), abs(y1[j]))
                err += (h * e / sk) ** 2
            err = math.sqrt(err / 6)
            fac11 = err**0.17
            fac = max(0.1, min(5.0, fac11 / fac_old**0.04 / 0.9))
            h_new = h / fac
            if err <= 1.0:
                fac_old = max(err, 1e-4)
                t_new = t1 if last else t + h
                while i_out < t_eval.size and t_eval[i_out] <= t_new:
                    th = (t_eval[i_out] - t) / h
                    th1 = 1.0 - th
                    for j in range(6):
                        ydiff = y1[j] - y[j]
                        bspl = h * k[0, j] - ydiff
                        r5 = 0.0
                        for m in range(7):
                            r5 += _DD[m] * k[m, j]
                        out[i_out, j] = y[j] + th * (
                            ydiff + th1 * (bspl + th * (ydiff - h * k[6, j] - bspl + th1 * h * r5))
                        )
                    i_out += 1
                for j in range(6):
                    y[j] = y1[j]
                    k[0, j] = k[6, j]
                t = t_new
                if reject:
                    h_new = min(h_new, h)
                reject = False
            else:
                h_new = h / min(5.0, fac11 / 0.9)
                reject = True
            h = h_new
        return out, nfev


def rk4_python(rhs, y0, t_span, dt, every):
    n = round((t_span[1] - t_span[0]) / dt)
    y = list(y0)
    out = [list(y)]
    t = t_span[0]
    for i in range(n):
        k1 = rhs(t, y)
        k2 = rhs(t, [a + 0.5 * dt * b for a, b in zip(y, k1, strict=True)])
        k3 = rhs(t, [a + 0.5 * dt * b for a, b in zip(y, k2, strict=True)])
        k4 = rhs(t, [a + dt * b for a, b in zip(y, k3, strict=True)])
        y = [
            a + dt / 6.0 * (b + 2.0 * c + 2.0 * d + e)
            for a, b, c, d, e in zip(y, k1, k2, k3, k4, strict=True)
        ]
        t += dt
        if (i + 1) % every == 0:
            out.append(list(y))
    return np.array(out)


# --- the C peers (benches/w2_soa.c, benches/w1_dopri.c) ---------------------
C_FLAGS = [
    "-O3",
    "-march=native",
    "-mprefer-vector-width=512",
    "-ffast-math",
    "-fno-builtin-sin",
    "-fno-builtin-cos",
    "-fopenmp",
    "-shared",
    "-fPIC",
]
# The Dormand-Prince peer is scalar C as written: no fast-math, which could
# change its steps.
C_DOPRI_FLAGS = ["-O3", "-march=native", "-shared", "-fPIC"]
ARR = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")


def build_c(what: str, name: str, flags: list[str], lib_options: list[list[str]]):
    """Compiles benches/`name`.c with the C compiler present (the first of
    `lib_options` that links) and returns (library, how it was built), or
    None with a message where there is no compiler or the build fails."""
    cc = os.environ.get("CC") or shutil.which("cc") or shutil.which("gcc")
    if cc is None:
        print(f"  ({what} skipped: no C compiler; set CC)")
        return None
    src = os.path.join(os.path.dirname(os.path.abspath(__file__)), f"{name}.c")
    lib_path = os.path.join(tempfile.mkdtemp(prefix="hydrobody-bench-"), f"{name}.so")
    for libs in lib_options:
        build = subprocess.run(
            [cc, *flags, src, "-o", lib_path, *libs], capture_output=True, text=True
        )
        if build.returncode == 0:
            break
    else:
        print(f"  ({what} skipped: {cc} failed: {build.stderr.strip()[:300]})")
        return None
    shown = [f for f in flags if f not in ("-shared", "-fPIC")]
    return ctypes.CDLL(lib_path), f"{os.path.basename(cc)} {' '.join(shown)} {' '.join(libs)}"


def c_peer():
    """benches/w2_soa.c's W2 function (thrust, moment, states0, threads) ->
    final states, or None with a message where it cannot be built."""
    # glibc's vector sin/cos (libmvec) where it exists; plain libm else.
    built = build_c("hand-vectorised C peer", "w2_soa", C_FLAGS, [["-lmvec", "-lm"], ["-lm"]])
    if built is None:
        return None
    lib, compiler = built
    lib.w2_rk4.argtypes = [ctypes.c_long, ARR, ARR, ARR, ARR, ARR, ARR]
    lib.w2_rk4.argtypes += [ctypes.c_double, ctypes.c_double, ctypes.c_long, ctypes.c_double]
    lib.w2_rk4.argtypes += [ctypes.c_int, ARR]
    lib.w2_rk4.restype = None
    mass, minv, d = (np.ascontiguousarray(a, dtype=np.float64) for a in (MASS, MINV, D))

    def run(thrust, moment, states0, threads, t_end=100.0, dt=0.05):
        out = np.empty_like(states0)
        steps = round(t_end / dt)
        n = len(states0)
        lib.w2_rk4(n, states0, thrust, moment, mass, minv, d, DU, TAU[1], steps, dt, threads, out)
        return out

    run.compiler = compiler
    return run


def c_dopri_peer():
    """benches/w1_dopri.c: W1 RK45 in C, as `run() -> (states at W1_T_EVAL,
    right-hand side evaluations)` with `run.median(repeats)`, the median time
    of that many runs timed in C; or None where it cannot be built."""
    built = build_c("C Dormand-Prince peer", "w1_dopri", C_DOPRI_FLAGS, [["-lm"]])
    if built is None:
        return None
    lib, compiler = built
    scalars = [ctypes.c_double, ctypes.c_double, ARR, ctypes.c_long, ctypes.c_double]
    scalars += [ctypes.c_double, ARR, ARR, ARR, ctypes.c_double, ARR, ARR]
    lib.w1_dopri.argtypes = [ARR, *scalars]
    lib.w1_dopri.restype = ctypes.c_long
    lib.w1_dopri_median_seconds.argtypes = [ctypes.c_long, ARR, *scalars]
    lib.w1_dopri_median_seconds.restype = ctypes.c_double
    mass, minv, d, tau = (np.ascontiguousarray(a, dtype=np.float64) for a in (MASS, MINV, D, TAU))
    y0, t_eval = np.ascontiguousarray(W1_STATE), np.ascontiguousarray(W1_T_EVAL, dtype=float)
    out = np.empty((t_eval.size, 6))
    args = (y0, *W1_SPAN, t_eval, t_eval.size, TOL, TOL, mass, minv, d, DU, tau, out)

    def run():
        nfev = lib.w1_dopri(*args)
        return out.copy(), nfev

    run.median = lambda repeats: lib.w1_dopri_median_seconds(repeats, *args)
    run.compiler = compiler
    return run


class Table:
    def __init__(self, title: str, rounds: int, pause: float = 0.0):
        self.title = title
        self.rounds = rounds
        self.pause = pause
        self.entries: list[tuple[str, object, str]] = []
        self.rows: list[tuple[str, float, str]] = []

    def add(self, name: str, fn, note: str) -> None:
        """`fn`: a callable to time, or a time in seconds measured elsewhere."""
        self.entries.append((name, fn, note))

    def show(self, base: str) -> None:
        callables = [fn for _, fn, _ in self.entries if callable(fn)]
        times = iter(race(callables, self.rounds, pause=self.pause))
        self.rows = [
            (name, next(times) if callable(fn) else fn, note) for name, fn, note in self.entries
        ]
        ref = dict((n, s) for n, s, _ in self.rows)[base]
        print(f"\n{self.title}")
        print(f"  {'implementation':<44} {'median':>12} {'/ hydrobody':>12}  check")
        for name, s, note in self.rows:
            print(f"  {name:<44} {fmt(s):>12} {s / ref:>11.2f}x  {note}")


def fmt(s: float) -> str:
    if s < 1e-3:
        return f"{s * 1e6:.1f} us"
    if s < 1.0:
        return f"{s * 1e3:.2f} ms"
    return f"{s:.3f} s"


def check(name: str, err: float, bound: float) -> str:
    if not err <= bound:
        sys.exit(f"FAILED: {name} is off the reference by {err:.3e} (bound {bound:.1e})")
    return f"final error {err:.1e}"


def final_error(state, ref) -> float:
    """Largest position error (m) at the end of W1."""
    return float(np.abs(np.asarray(state)[-1, :2] - ref[:2]).max())


def cpu_name() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def main() -> None:
    print(
        f"hydrobody {version('hydrobody')}; python {platform.python_version()}; "
        f"numpy {np.__version__}; numba {numba.__version__ if numba else 'not installed'}"
    )
    print(f"machine: {cpu_name()}, {platform.machine()}, {os.cpu_count()} cores")
    parts = sys.argv[1:] or ["w1", "w2", "kvlcc2"]
    unknown = set(parts) - {"w1", "w2", "kvlcc2"}
    if unknown:
        sys.exit(f"unknown part(s) {sorted(unknown)}: choose from w1, w2, kvlcc2")
    if "w1" in parts:
        w1_runs()
    if "w2" in parts:
        w2_runs()
    if "kvlcc2" in parts:
        kvlcc2_turn()


def w1_runs() -> None:
    """W1 by RK45 and RK4 against solve_ivp, numba and plain Python."""
    ref = solve_ivp(rhs_numpy, W1_SPAN, W1_STATE, method="DOP853", rtol=1e-13, atol=1e-13).y[:, -1]
    vessel = hb.reference_v1()
    rhs_float = make_rhs_float()

    # --- W1, RK45 ---
    w1 = Table("W1 RK45 (Dormand-Prince), rtol = atol = 1e-8, 601 outputs", rounds=15)
    run = lambda: hb.simulate(vessel, W1_STATE, W1_SPAN, rtol=TOL, atol=TOL, t_eval=W1_T_EVAL)  # noqa: E731
    res = run()
    note = check("hydrobody rk45", final_error(res.state, ref), 1e-4)
    w1.add(
        "hydrobody (Python API, arrays included)",
        run,
        f"{note}, {res.naccepted} steps, {res.nfev} evaluations",
    )
    for label, f in [("numpy", rhs_numpy), ("pure-float", rhs_float)]:
        sol = lambda f=f: solve_ivp(f, W1_SPAN, W1_STATE, rtol=TOL, atol=TOL, t_eval=W1_T_EVAL)  # noqa: E731
        s = sol()
        note = check(f"solve_ivp {label}", final_error(s.y.T, ref), 1e-4)
        w1.add(
            f"scipy solve_ivp RK45, {label} rhs",
            sol,
            f"{note}, {s.t.size} outputs, {s.nfev} evaluations",
        )
    if numba is not None:
        nb = lambda: nb_dopri(W1_STATE, 0.0, 600.0, W1_T_EVAL, TOL, TOL, 0.02)  # noqa: E731
        out, nfev = nb()
        note = check("numba dopri", final_error(out, ref), 1e-4)
        w1.add(
            "numba Dormand-Prince loop",
            nb,
            f"{note}, {nfev} evaluations",
        )
    w1.show("hydrobody (Python API, arrays included)")
    w1_loops_alone(res)

    # --- W1, RK4 ---
    w1r = Table("W1 RK4, dt = 0.05 s (12,000 steps), 601 outputs", rounds=9)
    run4 = lambda: hb.simulate(vessel, W1_STATE, W1_SPAN, method="rk4", dt=0.05, t_eval=W1_T_EVAL)  # noqa: E731
    res = run4()
    note = check("hydrobody rk4", final_error(res.state, ref), 1e-3)
    w1r.add("hydrobody (Python API, arrays included)", run4, note)
    w1r.add(
        "hydrobody kernel alone (timed in Rust)",
        lambda: _hydrobody._kernel_median_seconds("w1_rk4", 1),
        "the same run, no Python in the loop",
    )
    if numba is not None:
        nb4 = lambda: nb_rk4(W1_STATE, 0.0, 600.0, 0.05, 20, TAU[0], TAU[1], TAU[2])  # noqa: E731
        note = check("numba rk4", final_error(nb4(), ref), 1e-3)
        w1r.add("numba RK4 loop", nb4, note)
    pyr = lambda: rk4_python(rhs_float, W1_STATE, W1_SPAN, 0.05, 20)  # noqa: E731
    note = check("python rk4", final_error(pyr(), ref), 1e-3)
    w1r.add("plain Python RK4 loop, pure-float rhs", pyr, note)
    w1r.show("hydrobody (Python API, arrays included)")
    times = {name: t for name, t, _ in w1r.rows}
    ratio = (
        times["hydrobody (Python API, arrays included)"]
        / times["hydrobody kernel alone (timed in Rust)"]
    )
    print(f"  the Python API costs {ratio:.3f}x the kernel alone")


def w1_loops_alone(res) -> None:
    """W1 RK45's loop alone: hydrobody's kernel timed in Rust against the C
    Dormand-Prince (benches/w1_dopri.c) timed in C, the same steps."""
    peer = c_dopri_peer()
    if peer is None:
        return
    out, nfev = peer()
    if nfev != res.nfev:
        sys.exit(f"FAILED: the C Dormand-Prince made {nfev} evaluations, hydrobody {res.nfev}")
    err = float(np.abs(out - res.state).max() / np.abs(res.state).max())
    check("C dopri", err, 1e-10)
    # Alternate the two, a median of 201 runs each time, and keep the median
    # of the rounds' medians: a slow spell hits both alike.
    rust, c = [], []
    for _ in range(7):
        rust.append(_hydrobody._kernel_median_seconds("w1_rk45", 201))
        c.append(peer.median(201))
    table = Table("W1 RK45, the loops alone (each timed in its own language)", rounds=0)
    table.add(
        "hydrobody kernel (timed in Rust)",
        statistics.median(rust),
        f"{res.nfev} evaluations, the Solution's arrays included",
    )
    table.add(
        "hand-written C (benches/w1_dopri.c)",
        statistics.median(c),
        f"the same {nfev} evaluations, matches to {err:.0e} relative",
    )
    print(f"\n  C Dormand-Prince built with: {peer.compiler}")
    table.show("hydrobody kernel (timed in Rust)")


def w2_runs() -> None:
    """W2: the batch against numba's prange loop and hand-vectorised C."""
    # --- W2 ---
    rng = np.random.default_rng(42)
    n = 10_000
    thrust, moment, u0 = rng.uniform(1e5, 5e5, n), rng.uniform(-5e6, 5e6, n), rng.uniform(0, 3, n)
    states0 = np.zeros((n, 6))
    states0[:, 3] = u0
    start = time.perf_counter()
    vessels = [hb.reference_v1(x=x, n=m) for x, m in zip(thrust, moment, strict=True)]
    build = time.perf_counter() - start
    w2 = Table(
        f"W2: 10,000 trajectories x 2,000 RK4 steps (building the 10,000 vessels: {fmt(build)})",
        rounds=5,
        pause=0.5,
    )
    base = None
    for threads in (1, 2):
        batch = lambda k=threads: hb.simulate_batch(  # noqa: E731
            vessels, states0, (0.0, 100.0), method="rk4", dt=0.05, threads=k
        )
        out = batch()
        assert out.success.all()
        if base is None:
            base = out.state
        note = check(f"hydrobody {threads}", float(np.abs(out.state - base).max()), 0.0)
        w2.add(f"hydrobody simulate_batch, {threads} thread(s)", batch, note)
    one = solve_ivp(
        make_rhs_float(thrust[0], moment[0]),
        (0.0, 100.0),
        states0[0],
        method="DOP853",
        rtol=1e-13,
        atol=1e-13,
    ).y[:, -1]
    print(f"\n  W2 trajectory 0 against DOP853: {np.abs(base[0, :2] - one[:2]).max():.1e} m")
    if numba is not None:
        for threads in (1, 2):

            def nbb(k=threads):
                numba.set_num_threads(k)
                return nb_rk4_batch(states0, thrust, moment, 100.0, 0.05)

            out = nbb()
            err = float(np.abs(out - base).max() / np.abs(base).max())
            note = check(f"numba batch {threads}", err, 1e-12)
            w2.add(
                f"numba prange RK4, {threads} thread(s)",
                nbb,
                f"matches hydrobody to {err:.0e} relative",
            )
    peer = c_peer()
    if peer is not None:
        print(f"  hand-vectorised C built with: {peer.compiler}")
        for threads in (1, 2):

            def cb(k=threads):
                return peer(thrust, moment, states0, k)

            err = float(np.abs(cb() - base).max() / np.abs(base).max())
            check(f"C batch {threads}", err, 1e-10)
            w2.add(
                f"hand-vectorised C (benches/w2_soa.c), {threads} thr",
                cb,
                f"matches hydrobody to {err:.0e} relative",
            )
    w2.show("hydrobody simulate_batch, 2 thread(s)")
    times = {name: t for name, t, _ in w2.rows}
    if peer is not None:
        for threads in (1, 2):
            ours = times[f"hydrobody simulate_batch, {threads} thread(s)"]
            theirs = times[f"hand-vectorised C (benches/w2_soa.c), {threads} thr"]
            print(f"  hydrobody / hand-vectorised C, {threads} thread(s): {ours / theirs:.2f}")
    one_to_two = (
        times["hydrobody simulate_batch, 1 thread(s)"]
        / times["hydrobody simulate_batch, 2 thread(s)"]
    )
    print(f"  hydrobody 1 -> 2 threads: {one_to_two:.2f}x")


def kvlcc2_turn() -> None:
    """KVLCC2's 35-degree turn at model scale over 200 s (the rudder put over
    at once, the approach propeller speed), both sides giving the states at
    shipmmg's 2001 output times, hydrobody against shipmmg (the
    same MMG model over scipy's solve_ivp), each checked against a tight run
    of its own model (shipmmg's wake formula and drift angle differ a little
    from the paper's, so the two trajectories are not the same)."""
    try:
        from shipmmg.mmg_3dof import simulate as shipmmg_simulate
    except ImportError:
        print("\nKVLCC2 turn: shipmmg is not installed (pip install shipmmg): skipped")
        return
    turn, u0 = workloads.kvlcc2_turn()
    ship, mmg = turn, turn.forces[0]
    h, q, r = mmg.hull, mmg.propeller, mmg.rudder
    length, n = mmg.l, mmg.n
    params = dict(
        L_pp=length, B=1.27, d=mmg.d, x_G=ship.body.x_g, D_p=q["d_p"], m=ship.body.mass,
        I_zG=ship.body.j_g, A_R=r["area"], η=q["d_p"] / r["h_r"], m_x=ship.added_mass.m11,
        m_y=ship.added_mass.m22, J_z=ship.added_mass.m33, f_α=r["f_alpha"], ϵ=r["epsilon"],
        t_R=r["t_r"], x_R=r["x_r"] * length, a_H=r["a_h"], x_H=r["x_h"] * length,
        γ_R_minus=r["gamma_minus"], γ_R_plus=r["gamma_plus"], l_R=r["l_r"], κ=r["kappa"],
        t_P=q["t_p"], w_P0=q["w_p0"], x_P=q["x_p"], k_0=q["k_0"], k_1=q["k_1"], k_2=q["k_2"],
        R_0_dash=h["r_0"], X_vv_dash=h["x_vv"], X_vr_dash=h["x_vr"], X_rr_dash=h["x_rr"],
        X_vvvv_dash=h["x_vvvv"], Y_v_dash=h["y_v"], Y_r_dash=h["y_r"], Y_vvv_dash=h["y_vvv"],
        Y_vvr_dash=h["y_vvr"], Y_vrr_dash=h["y_vrr"], Y_rrr_dash=h["y_rrr"],
        N_v_dash=h["n_v"], N_r_dash=h["n_r"], N_vvv_dash=h["n_vvv"], N_vvr_dash=h["n_vvr"],
        N_vrr_dash=h["n_vrr"], N_rrr_dash=h["n_rrr"],
    )  # fmt: skip
    times = np.linspace(0.0, 200.0, 2001)
    delta = np.full(times.size, math.radians(35.0))
    nps = np.full(times.size, n)

    def peer(tol):
        return shipmmg_simulate(
            **params, time_list=times, δ_list=delta, nps_list=nps, u0=u0, rtol=tol, atol=tol
        )

    def ours(tol):
        return hb.simulate(
            turn, [0, 0, 0, u0, 0, 0], (0.0, 200.0), rtol=tol, atol=tol, t_eval=times
        )

    # shipmmg's state is (u, v, r, x, y, psi).
    peer_ref = peer(1e-12).y[3:5, -1]
    our_ref = ours(1e-12).state[-1, :2]
    table = Table(
        "KVLCC2 35 deg turn, model scale (L = 7 m), 200 s, rudder at once, 2001 outputs", rounds=5
    )
    tols = (1e-6, 1e-8)
    errors: dict[tuple[str, float], float] = {}
    for tol in tols:
        errors["hydrobody", tol] = float(np.abs(ours(tol).state[-1, :2] - our_ref).max())
        table.add(
            f"hydrobody simulate, rtol = atol = {tol:.0e}",
            lambda t=tol: ours(t),
            f"final position error {errors['hydrobody', tol]:.1e} m against its own rtol 1e-12 run",
        )
    for tol in tols:
        errors["shipmmg", tol] = float(np.abs(peer(tol).y[3:5, -1] - peer_ref).max())
        table.add(
            f"shipmmg (solve_ivp RK45), rtol = atol = {tol:.0e}",
            lambda t=tol: peer(t),
            f"final position error {errors['shipmmg', tol]:.1e} m against its own rtol 1e-12 run",
        )
    gap = float(np.abs(our_ref - peer_ref).max())
    table.show("hydrobody simulate, rtol = atol = 1e-06")
    print(f"  the two models' final positions differ by {gap:.3f} m (their own choices)")
    times = {name: s for name, s, _ in table.rows}
    for tol in tols:
        ratio = (
            times[f"shipmmg (solve_ivp RK45), rtol = atol = {tol:.0e}"]
            / times[f"hydrobody simulate, rtol = atol = {tol:.0e}"]
        )
        ours_err, peer_err = errors["hydrobody", tol], errors["shipmmg", tol]
        accuracy = "more accurate" if ours_err <= peer_err else "LESS accurate"
        print(
            f"  at rtol = atol = {tol:.0e}: hydrobody {ratio:.0f}x faster than shipmmg "
            f"and {accuracy} ({ours_err:.1e} m against {peer_err:.1e} m)"
        )


if __name__ == "__main__":
    main()
