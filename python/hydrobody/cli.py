"""The ``hydrobody`` command line: run a scenario and report on it.

hydrobody run                      # the built-in default: vessel V1, workload W1
hydrobody run my_case.toml --out track.csv --plot track.png
hydrobody default-scenario > my_case.toml
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

from hydrobody._hydrobody import Scenario, Trajectory, _force_models

EXIT_RUN_FAILED = 1
EXIT_BAD_INPUT = 2

DESCRIPTION = """\
Simulate the planar motion (surge, sway, yaw) of a rigid body in a fluid with
added mass, from a TOML scenario file, and report on the run.

With no file, `hydrobody run` runs the built-in default scenario: the
reference vessel V1 (a 76 m supply vessel) turning under constant thrust, side
force and yaw moment for 600 s, with adaptive Dormand-Prince at
rtol = atol = 1e-8 (workload W1). `hydrobody default-scenario` prints that
file, to start your own from.

The report gives the final pose and speed, the turning rate, the diameter of
the turn once it is steady, the integrator's step counts and status, and the
energy balance: the change of energy minus the work of the forces, which is
zero up to the integration error.
"""

_SCENARIO_HELP = """\
Scenario keys (SI units; angles in rad, or degrees through *_deg keys):
  name                        a title for the report
  [body]                      mass, j_g (about the CG), x_g, y_g
  [added_mass]                m11 m12 m13 m22 m23 m33 | derivatives = {x_udot = ..}
                              | shape = {kind = "ellipse"|"circle"|"flat_plate"|
                                "prolate_spheroid", ...}; about = [x_c, y_c]
  added_mass_terms            "full" (default) | "mmg" (no Munk moment: the MMG
                              method) | "none" (Abkowitz models: no C_A at all)
  [[forces]] type = ...       @FORCES@
  [initial]                   x y heading|heading_deg u v r|r_deg
  [time]                      start end
  [integrator]                method = "rk45"|"rk4", dt, rtol, atol, max_step,
                              first_step, max_steps
  [output]                    interval (s), hull_length, hull_beam (for --plot)
Unknown keys are errors. A bad scenario exits with code 2.
"""


def _forces_help() -> str:
    """The force models and their keys, as the kernel lists them."""
    lines = [f"{name} ({' '.join(keys)})" for name, keys in _force_models()]
    return ",\n                              ".join(lines)


SCENARIO_HELP = _SCENARIO_HELP.replace("@FORCES@", _forces_help())


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="hydrobody",
        description=DESCRIPTION,
        epilog=SCENARIO_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = p.add_subparsers(dest="command", required=True)
    run = sub.add_parser(
        "run",
        help="run a scenario (default: vessel V1 in workload W1) and print a summary",
        description=DESCRIPTION,
        epilog=SCENARIO_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    run.add_argument(
        "scenario", nargs="?", type=Path, help="a TOML scenario file (default: built-in V1/W1)"
    )
    run.add_argument(
        "--out",
        type=Path,
        metavar="FILE",
        help="write the trajectory: .csv (t,x,y,heading,u,v,r) or .npz (arrays t, state)",
    )
    run.add_argument(
        "--plot",
        type=Path,
        metavar="FILE.png",
        help="draw the track with the hull outline, and the time series (needs hydrobody[plot])",
    )
    sub.add_parser("default-scenario", help="print the built-in default scenario (TOML)")
    return p


def _load(path: Path | None) -> Scenario:
    if path is None:
        return Scenario.default()
    return Scenario.from_toml(path.read_text())


def format_summary(scenario: Scenario, run: Trajectory) -> str:
    """The readable report of a run."""
    s = scenario.summary(run)
    x, y, phi, u, v, r = s["final_state"]
    lines = [f"hydrobody: {scenario.name or 'scenario'}"]
    lines.append(f"  status            {s['status']}: {s['message']}")
    lines.append(
        f"  steps             {s['naccepted']} accepted, {s['nrejected']} rejected, "
        f"{s['nfev']} right-hand-side evaluations"
    )
    lines.append(
        f"  final pose        x = {x:.3f} m, y = {y:.3f} m, "
        f"heading = {math.degrees(phi):.3f} deg "
        f"({math.degrees(phi) % 360.0:.2f} deg wrapped)   at t = {s['t_final']:g} s"
    )
    lines.append(f"  final speed       U = {s['speed']:.4f} m/s   (u = {u:.4f}, v = {v:.4f} m/s)")
    lines.append(f"  turning rate      r = {math.degrees(r):.5f} deg/s   ({r:.6e} rad/s)")
    d = s["turning_diameter"]
    if d is None:
        lines.append("  turning diameter  not steady over the last tenth of the run")
    else:
        lines.append(f"  turning diameter  D = 2 U / |r| = {d:.2f} m   (steady turn)")
    de = s["energy_end"] - s["energy_start"]
    scale = max(abs(de), abs(s["work"]), 1e-300)
    lines.append(
        f"  energy balance    dE = {de:.6e} J, work of forces = {s['work']:.6e} J, "
        f"residual = {s['energy_residual']:.3e} J ({s['energy_residual'] / scale:.1e} relative)"
    )
    return "\n".join(lines)


def check_outputs(out: Path | None, plot: Path | None) -> None:
    """Refuses output files that could not be written, before any work."""
    if out is not None and out.suffix.lower() not in (".csv", ".npz"):
        raise ValueError(f"--out {out}: expected a .csv or .npz file name")
    if plot is not None and plot.suffix.lower() != ".png":
        raise ValueError(f"--plot {plot}: expected a .png file name")
    for path in (out, plot):
        if path is not None and not path.parent.is_dir():
            raise ValueError(f"{path}: the folder {path.parent} does not exist")


def write_output(path: Path, run: Trajectory) -> None:
    """Writes the trajectory as CSV or NPZ, chosen by the file's suffix."""
    suffix = path.suffix.lower()
    if suffix == ".csv":
        table = np.column_stack([run.t, run.state])
        np.savetxt(
            path, table, delimiter=",", header="t,x,y,heading,u,v,r", comments="", fmt="%.17g"
        )
    elif suffix == ".npz":
        np.savez(path, t=run.t, state=run.state)
    else:
        raise ValueError(f"--out {path}: expected a .csv or .npz file name")


def main(argv: list[str] | None = None) -> int:
    """Entry point of the ``hydrobody`` command."""
    args = _parser().parse_args(argv)
    if args.command == "default-scenario":
        sys.stdout.write(Scenario.default_text())
        return 0
    try:
        check_outputs(args.out, args.plot)
        scenario = _load(args.scenario)
    except (OSError, ValueError) as e:
        print(f"hydrobody: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    run = scenario.run()
    print(format_summary(scenario, run))
    try:
        if args.out is not None:
            write_output(args.out, run)
            print(f"  wrote             {args.out}")
        if args.plot is not None:
            from hydrobody.plot import plot_run

            plot_run(scenario, run, args.plot)
            print(f"  drew              {args.plot}")
    except (OSError, ValueError, ImportError) as e:
        print(f"hydrobody: error: {e}", file=sys.stderr)
        return EXIT_BAD_INPUT
    return 0 if run.success else EXIT_RUN_FAILED


if __name__ == "__main__":
    sys.exit(main())
