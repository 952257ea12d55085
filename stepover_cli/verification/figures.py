"""The report's figures: ZMP, contact forces, torque use, snapshot strip.

Drawn on matplotlib Figure objects (Agg canvas, no pyplot and no global state).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from .signals import Signals

DPI = 110
METADATA = {"Software": None}
"""No software version in the PNGs: the same run gives the same bytes."""


def _save(figure, path: Path) -> Path:
    figure.savefig(path, dpi=DPI, metadata=METADATA)
    return path


def zmp_figure(s: Signals, path: Path) -> Path:
    """Measured against planned ZMP in x and y, over the support polygon's extent."""
    figure = Figure(figsize=(9, 6))
    axes = figure.subplots(2, 1, sharex=True)
    for axis, (ax, name) in enumerate(zip(axes, "xy")):
        ax.fill_between(s.times, s.bounds[:, axis, 0], s.bounds[:, axis, 1], color="0.85",
                        label="support polygon extent")
        ax.plot(s.times, s.zmp_ref[:, axis], "k--", lw=1.0, label="planned ZMP")
        ax.plot(s.times, s.zmp[:, axis], "C3", lw=0.8, label="measured ZMP")
        ax.set_ylabel(f"{name} (m)")
    axes[0].legend(loc="upper left", fontsize=8)
    axes[1].set_xlabel("time (s)")
    figure.suptitle("ZMP from the simulated contact forces (world frame)")
    return _save(figure, path)


def force_figure(s: Signals, weight: float, path: Path) -> Path:
    """Vertical contact force on each foot."""
    figure = Figure(figsize=(9, 3.5))
    ax = figure.subplots()
    for i, side in enumerate(("right", "left")):
        ax.plot(s.times, s.foot_force[:, i, 2], lw=0.8, label=f"{side} foot")
    ax.axhline(weight, color="k", ls=":", lw=1.0, label="robot weight")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("vertical force (N)")
    ax.legend(loc="upper right", fontsize=8)
    figure.tight_layout()
    return _save(figure, path)


def torque_figure(s: Signals, columns: dict[str, list[int]], bound: float, path: Path) -> Path:
    """Torque use per joint group: the largest |tau| / effort limit of the group's joints."""
    figure = Figure(figsize=(9, 3.5))
    ax = figure.subplots()
    for group, cols in columns.items():
        ax.plot(s.times, 100.0 * s.use_torque[:, cols].max(axis=1), lw=0.8, label=group)
    ax.axhline(100.0 * bound, color="k", ls=":", lw=1.0, label="bound")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("torque / effort limit (%)")
    ax.legend(loc="upper right", fontsize=8)
    figure.tight_layout()
    return _save(figure, path)


def snapshot_strip(snapshots: tuple[tuple[float, np.ndarray], ...], path: Path) -> Path:
    """The snapshots side by side, each titled with its time."""
    count = max(len(snapshots), 1)
    figure = Figure(figsize=(1.3 * count, 2.2))
    axes = figure.subplots(1, count, squeeze=False)
    for ax in axes[0]:
        ax.axis("off")
    for ax, (t, image) in zip(axes[0], snapshots):
        ax.imshow(image)
        ax.set_title(f"{t:.2f} s", fontsize=7)
    figure.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.9, wspace=0.02)
    return _save(figure, path)


def figures(s: Signals, snapshots, weight: float, columns: dict[str, list[int]], bound: float,
            directory: Path) -> list[Path]:
    """Every figure into ``directory``; returns their paths."""
    return [zmp_figure(s, directory / "zmp.png"),
            force_figure(s, weight, directory / "contact_forces.png"),
            torque_figure(s, columns, bound, directory / "torque_use.png"),
            snapshot_strip(snapshots, directory / "snapshots.png")]
