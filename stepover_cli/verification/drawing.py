"""The report's figures drawn beside the simulation: worker processes, forked before the
simulation starts, import matplotlib and build a copy of the world while it runs, render
the snapshots from the states it sends them (the same images: the same scene at the same
state) and draw the figures in parallel once it has ended, on Linux machines with two cores
or more (as the plot command's workers); this process then never imports matplotlib nor
renders. This process renders and draws itself on one core, on
another platform, in a daemonic process (a Dask worker, which may not start processes) and
in a process running other threads (a forked child could inherit a lock another thread
holds).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from collections.abc import Callable, Iterator
from concurrent.futures import Executor, ProcessPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass
from importlib import import_module
from multiprocessing import current_process, get_context
from pathlib import Path

import numpy as np

from ..config import RobotConfig
from ..motion.record import ObstacleRecord
from .signals import Signals
from .snapshots import side_camera
from .world import World, build_world, pose_robot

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


@dataclass(frozen=True, eq=False)
class Scene:
    """The world to simulate and render: ``build_world``'s arguments."""

    urdf_path: Path
    config: RobotConfig
    obstacle: ObstacleRecord
    friction: float
    time_step: float

    def build(self) -> World:
        return build_world(self.urdf_path, self.config, self.obstacle, self.friction,
                           self.time_step)


_worker_camera: tuple[World, Callable[[], np.ndarray]] | None = None
"""A worker's copy of the world and its camera, made when it starts."""


def _figures():
    return import_module(".figures", __package__)


def _start_worker(scene: Scene) -> None:
    """A worker leaves interrupts to the main process (which shuts the workers down),
    imports matplotlib and builds its world at once."""
    global _worker_camera
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    _figures()
    world = scene.build()
    _worker_camera = world, side_camera(world, scene.obstacle)


def _render(base_xyz: np.ndarray, base_quat: np.ndarray, q: np.ndarray) -> np.ndarray:
    world, camera = _worker_camera
    pose_robot(world, base_xyz, base_quat, q)
    return camera()


def _draw(name: str, inputs: FigureInputs, folder: Path) -> Path:
    return _figures().draw(name, inputs, folder)


def _parallel() -> bool:
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1
    return (cores >= WORKERS and sys.platform.startswith("linux")
            and not current_process().daemon and threading.active_count() == 1)


@contextmanager
def figure_workers(scene: Scene) -> Iterator[Executor | None]:
    """The worker processes of ``scene``, started now (None where this process renders and
    draws); shut down when the block ends. A process pool forks its workers at its first
    task: a no-op."""
    if not _parallel():
        yield None
        return
    with ProcessPoolExecutor(WORKERS, mp_context=get_context("fork"),
                             initializer=_start_worker, initargs=(scene,)) as workers:
        workers.submit(int)
        yield workers


def snapshot_taker(workers: Executor | None, world: World, obstacle: ObstacleRecord
                   ) -> Callable[..., Callable[[], np.ndarray]]:
    """A function of the robot's state in ``world`` (PyBullet's base position, quaternion,
    joint angles in .pos order) returning a function that gives the snapshot of that state:
    rendered by ``workers``, or at once in ``world`` (which is in that state)."""
    if workers is not None:
        return lambda *state: workers.submit(_render, *state).result
    camera = side_camera(world, obstacle)

    def now(*_state) -> Callable[[], np.ndarray]:
        image = camera()
        return lambda: image

    return now


def draw_figures(workers: Executor | None, inputs: FigureInputs, folder: Path
                 ) -> Iterator[Path]:
    """Every figure drawn into ``folder`` by ``workers`` (``figure_workers``), which start
    at once, or by this process; their paths, in the order of FILES, each given once its
    figure is saved."""
    if workers is None:
        return (_draw(name, inputs, folder) for name in FILES)
    return workers.map(_draw, FILES, [inputs] * len(FILES), [folder] * len(FILES))
