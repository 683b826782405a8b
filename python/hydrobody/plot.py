"""Drawings of a run: the track in the plane with the hull outline, and the
time series. Needs matplotlib (``pip install hydrobody[plot]``)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from hydrobody._hydrobody import Scenario, Trajectory, body_to_inertial


def hull_outline(length: float, beam: float) -> np.ndarray:
    """A ship-shaped outline about the reference point (midship), body axes,
    shape (k, 2): a parallel body with a pointed bow and a square stern."""
    half_l, half_b = length / 2.0, beam / 2.0
    bow = 0.3 * length
    return np.array(
        [
            [-half_l, -half_b],
            [half_l - bow, -half_b],
            [half_l, 0.0],
            [half_l - bow, half_b],
            [-half_l, half_b],
            [-half_l, -half_b],
        ]
    )


def plot_run(scenario: Scenario, run: Trajectory, path: Path, n_outlines: int = 12) -> None:
    """Draws the track with the hull every so often, and u, v, r against time."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the extra
        raise ImportError("--plot needs matplotlib: pip install 'hydrobody[plot]'") from e

    length, beam = scenario.hull or (1.0, 0.25)
    outline = hull_outline(length, beam)
    fig = plt.figure(figsize=(11, 6.5), layout="constrained")
    grid = fig.add_gridspec(3, 2, width_ratios=[1.4, 1.0])
    track = fig.add_subplot(grid[:, 0])
    track.plot(run.x, run.y, color="tab:blue", lw=1.2, label="track of A")
    idx = np.linspace(0, len(run.t) - 1, n_outlines).round().astype(int)
    for i in np.unique(idx):
        x, y, phi = run.state[i, :3]
        pts = np.array([body_to_inertial(phi, [px, py, 0.0])[:2] for px, py in outline])
        track.fill(pts[:, 0] + x, pts[:, 1] + y, alpha=0.25, color="tab:gray", lw=0.8)
        track.annotate(f"{run.t[i]:g} s", (x, y), fontsize=7, ha="center")
    track.set_aspect("equal", adjustable="datalim")
    track.set_xlabel("X (m)")
    track.set_ylabel("Y (m)")
    track.set_title(scenario.name or "track")
    track.grid(True, lw=0.3)
    series = [
        (run.u, "u (m/s)"),
        (run.v, "v (m/s)"),
        (np.degrees(run.r), "r (deg/s)"),
    ]
    for k, (values, label) in enumerate(series):
        ax = fig.add_subplot(grid[k, 1])
        ax.plot(run.t, values, lw=1.0)
        ax.set_ylabel(label)
        ax.grid(True, lw=0.3)
        if k == 2:
            ax.set_xlabel("t (s)")
    heading_end = math.degrees(run.heading[-1])
    fig.suptitle(f"status {run.status}, final heading {heading_end:.1f} deg", fontsize=9)
    fig.savefig(path, dpi=110)
    plt.close(fig)
