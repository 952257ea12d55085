"""The report's figures drawn beside the simulation: worker processes, forked before the
simulation starts, import matplotlib while it runs and draw the figures in parallel once it
has ended, on Linux machines with two cores or more (as the plot command's workers); this
process then never imports matplotlib. This process draws them itself on one core, on
another platform, in a daemonic process (a Dask worker, which may not start processes) and
in a process running other threads (a forked child could inherit a lock another thread
holds).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from collections.abc import Iterator
from concurrent.futures import Executor, ProcessPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from importlib import import_module
from multiprocessing import current_process, get_context
from pathlib import Path

import numpy as np

from .signals import Signals

WORKERS = 2
FILES = ("zmp.png", "torque_use.png", "contact_forces.png", "snapshots.png")
"""The figures' files, the slowest to draw first (the workers take them in this order)."""


@dataclass(frozen=True, eq=False)
class FigureInputs:
    """What the figures show: the measured ``signals``, the ``snapshots`` (time, RGB image),
    the robot's ``weight`` (N), the .pos ``columns`` of each joint group and the torque use
    ``bound`` (fraction of the effort limit)."""

    signals: Signals
    snapshots: tuple[tuple[float, np.ndarray], ...]
    weight: float
    columns: dict[str, list[int]]
    bound: float


def _figures():
    return import_module(".figures", __package__)


def _start_worker() -> None:
    """A worker leaves interrupts to the main process (which shuts the workers down) and
    imports matplotlib at once."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _figures()


def _draw(name: str, inputs: FigureInputs, folder: Path) -> Path:
    return _figures().draw(name, inputs, folder)


def _parallel() -> bool:
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1
    return (cores >= WORKERS and sys.platform.startswith("linux")
            and not current_process().daemon and threading.active_count() == 1)


@contextmanager
def figure_workers() -> Iterator[Executor | None]:
    """The worker processes, started now (None where this process draws the figures); shut
    down when the block ends. A process pool forks its workers at its first task: a no-op."""
    if not _parallel():
        yield None
        return
    with ProcessPoolExecutor(WORKERS, mp_context=get_context("fork"),
                             initializer=_start_worker) as workers:
        workers.submit(int)
        yield workers


def draw_figures(workers: Executor | None, inputs: FigureInputs, folder: Path
                 ) -> Iterator[Path]:
    """Every figure drawn into ``folder`` by ``workers`` (``figure_workers``), which start
    at once, or by this process; their paths, in the order of FILES, each given once its
    figure is saved."""
    if workers is None:
        return (_draw(name, inputs, folder) for name in FILES)
    return workers.map(_draw, FILES, [inputs] * len(FILES), [folder] * len(FILES))
