"""Drawing and saving the figures: each is drawn once, at save, by one of two processes where
the machine has two cores (the figures are independent, and drawing is most of the work).

The worker processes are forked after the scene and the robot are loaded, so they inherit
both; a task is a figure's name, its answer the FigureData of the saved figure.
"""

from __future__ import annotations

import gc
import os
import signal
import sys
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import matplotlib
from matplotlib.figure import Figure

from ..robot import Robot
from .record import FigureData, describe
from .scene import Scene
from .side_view import side_view
from .style import STYLE
from .time_series import fig4_zmp_com, fig5_arm_cog, joints_legs, zmp_error
from .top_view import top_view

FORMATS = ("png", "svg", "pdf")
DPI = 120
SAVE_OPTIONS = {"png": {"metadata": {"Software": None}, "pil_kwargs": {"compress_level": 1}},
                "svg": {"metadata": {"Date": None, "Creator": None}},
                "pdf": {"metadata": {"CreationDate": None, "Creator": None, "Producer": None}}}
"""No date or software version in the files; PNG files deflated fast (about 8% larger)."""
SAVE_STYLE = {"svg.hashsalt": "stepover"}
"""A fixed salt for the ids in SVG files (matplotlib draws random ones otherwise)."""

DRAWERS: dict[str, Callable[[Scene, Robot], Figure]] = {
    "fig4_zmp_com": lambda scene, robot: fig4_zmp_com(scene),
    "fig5_arm_cog": lambda scene, robot: fig5_arm_cog(scene),
    "side_view": side_view,
    "joints_legs": lambda scene, robot: joints_legs(scene),
    "zmp_error": lambda scene, robot: zmp_error(scene),
    "top_view": lambda scene, robot: top_view(scene),
}
"""The figures in the order of their files."""

LONGEST_FIRST = ("joints_legs", "top_view", "side_view", "fig4_zmp_com", "zmp_error",
                 "fig5_arm_cog")
"""The order the workers take the figures in, the slowest to draw first, so that both
finish at about the same time (the top view imports scipy's qhull for its support
polygons, which costs as much as drawing it)."""


def save_figure(fig: Figure, path: Path, fmt: str) -> None:
    """Write ``fig`` to ``path`` with no date or software version in the file (same figure,
    same bytes)."""
    with open(path, "wb") as stream, matplotlib.rc_context(SAVE_STYLE):
        fig.savefig(stream, format=fmt, dpi=DPI, **SAVE_OPTIONS[fmt])


@dataclass(frozen=True, eq=False)
class Job:
    """The figures of one motion to draw into ``folder`` as ``fmt`` files."""

    scene: Scene
    robot: Robot
    folder: Path
    fmt: str

    def draw(self, name: str) -> FigureData:
        """Draw and save the figure ``name``; what it shows."""
        with matplotlib.rc_context(STYLE):
            fig = DRAWERS[name](self.scene, self.robot)
            save_figure(fig, self.folder / f"{name}.{self.fmt}", self.fmt)
            return describe(name, fig)


_worker_job: Job | None = None
"""The job of a worker process, set when it starts."""


def _start_worker(job: Job) -> None:
    """Set up a worker: its job, the signals, and no cyclic garbage collection. A worker
    draws three figures and exits; the collector would walk the figures' young artists
    again and again (a tenth of the drawing time) to free at most their cycles, some 30 MB,
    which the worker's exit frees anyway."""
    global _worker_job
    _worker_job = job
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    gc.disable()


def _draw_in_worker(name: str) -> FigureData:
    return _worker_job.draw(name)


def cores() -> int:
    """The processor cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def draw_all(job: Job) -> dict[str, FigureData]:
    """Draw and save every figure of ``job``; their FigureData in the order of DRAWERS.

    Two worker processes draw them on Linux machines with two cores or more (forked: the
    workers share the loaded scene and robot); one process otherwise. An interrupt cancels
    the figures not yet started and waits for the ones being drawn.

    The objects loaded so far are frozen while the workers are forked (Python's advice for
    fork without exec): the workers' garbage collections then skip the inherited heap
    instead of walking it, and touch none of its pages.
    """
    if cores() < 2 or not sys.platform.startswith("linux"):
        drawn = {name: job.draw(name) for name in LONGEST_FIRST}
    else:
        with ProcessPoolExecutor(2, mp_context=get_context("fork"), initializer=_start_worker,
                                 initargs=(job,)) as pool:
            gc.freeze()
            try:
                answers = pool.map(_draw_in_worker, LONGEST_FIRST)
            finally:
                gc.unfreeze()
            drawn = dict(zip(LONGEST_FIRST, answers, strict=True))
    return {name: drawn[name] for name in DRAWERS}
