"""The report's figures: ZMP, contact forces, torque use, snapshot strip.

Drawn on matplotlib Figure objects (Agg canvas, no pyplot and no global state), each with a
fixed layout (no tight or constrained layout, which draw a figure once more to measure it):
drawn once, when saved.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from .signals import Signals

DPI = 110
SAVE_OPTIONS = {"metadata": {"Software": None}, "pil_kwargs": {"compress_level": 1}}
"""No software version in the PNGs (the same run gives the same bytes), deflated fast."""
SNAPSHOT_GAP = 0.03
"""White between two snapshots of the strip, in widths of a snapshot."""
STRIP_LAYOUT = {"left": 0.08, "right": 0.98, "bottom": 0.14, "top": 0.97}
"""Margins (fractions of the figure) of the 9 x 3.5 in time plots: room for the labels."""


def _save(figure, path: Path) -> Path:
    figure.savefig(path, dpi=DPI, **SAVE_OPTIONS)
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
    figure.subplots_adjust(**STRIP_LAYOUT)
    return _save(figure, path)


def torque_figure(s: Signals, columns: dict[str, list[int]], bound: float, path: Path) -> Path:
    """Torque use per joint group: the largest |tau| / effort limit of the group's joints, the
    torques as means over ``TORQUE_WINDOW`` (25 ms)."""
    figure = Figure(figsize=(9, 3.5))
    ax = figure.subplots()
    for group, cols in columns.items():
        ax.plot(s.times, 100.0 * s.use_torque[:, cols].max(axis=1), lw=0.8, label=group)
    ax.axhline(100.0 * bound, color="k", ls=":", lw=1.0, label="bound")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("mean torque / effort limit (%)")
    ax.legend(loc="upper right", fontsize=8)
    figure.subplots_adjust(**STRIP_LAYOUT)
    return _save(figure, path)


def snapshot_strip(snapshots: tuple[tuple[float, np.ndarray], ...], path: Path) -> Path:
    """The snapshots side by side, each titled with its time: one image (the snapshots
    joined with a white gap) on one axes, resampled once."""
    count = max(len(snapshots), 1)
    figure = Figure(figsize=(1.3 * count, 2.2))
    ax = figure.add_axes((0.01, 0.01, 0.98, 0.89))
    ax.axis("off")
    if snapshots:
        height, width = snapshots[0][1].shape[:2]
        gap = np.full((height, round(SNAPSHOT_GAP * width), 3), 255, dtype=np.uint8)
        strip = np.hstack([part for _, image in snapshots for part in (image, gap)][:-1])
        ax.imshow(strip)
        for i, (t, _) in enumerate(snapshots):
            ax.text(i * (width + gap.shape[1]) + width / 2, -0.04 * height, f"{t:.2f} s",
                    fontsize=7, ha="center", va="bottom")
    return _save(figure, path)


def figures(s: Signals, snapshots, weight: float, columns: dict[str, list[int]], bound: float,
            directory: Path) -> list[Path]:
    """Every figure into ``directory``; returns their paths."""
    return [zmp_figure(s, directory / "zmp.png"),
            force_figure(s, weight, directory / "contact_forces.png"),
            torque_figure(s, columns, bound, directory / "torque_use.png"),
            snapshot_strip(snapshots, directory / "snapshots.png")]
