"""One cell of an envelope, as a Dask task runs it: plan the obstacle, write its motion
directory, verify it if asked; the outcome as a flat record."""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, fields
from functools import lru_cache
from pathlib import Path

from ..config import Profile, RobotConfig
from ..errors import InfeasibleError, InputError, SolverError
from .grid import Cell

OUTCOMES = ("verified", "planned", "verify failed", "infeasible", "solver failed", "error")
"""What became of a cell: planned and every check passed; planned (not verified); planned but
a check failed; infeasible (exit 3); the planner's solver failed (exit 4); anything else."""


@dataclass(frozen=True)
class Setup:
    """What every cell of an envelope shares: the robot and the profile (sent whole to the
    workers; the URDF path must be readable there), whether to verify, the output folder."""

    robot: RobotConfig
    profile: Profile
    verify: bool
    output: str


@dataclass(frozen=True)
class CellResult:
    """A row of envelope.csv: the cell, its outcome, the binding reason when it failed, the
    figures of its plan (m, deg) and the seconds spent."""

    height: float
    width: float
    yaw_deg: float
    lateral: float
    outcome: str
    feasible: bool
    verified: bool | None
    reason: str = ""
    bound: str = ""
    joint: str = ""
    failed_checks: str = ""
    step_length: float | None = None
    hip_height: float | None = None
    min_knee_deg: float | None = None
    min_clearance: float | None = None
    min_leg_clearance: float | None = None
    zmp_error_max_stage2: float | None = None
    plan_seconds: float = 0.0
    verify_seconds: float = 0.0

    @property
    def cell(self) -> Cell:
        return Cell(self.height, self.width, self.yaw_deg, self.lateral)

    def to_dict(self) -> dict:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict, source: str) -> CellResult:
        """A result read back (resume); InputError naming ``source`` if it is not one."""
        names = {f.name for f in fields(cls)}
        if not isinstance(data, dict) or not {"height", "width", "outcome"} <= set(data) \
                or not set(data) <= names or data["outcome"] not in OUTCOMES:
            raise InputError(source, "", "a cell result written by 'stepover envelope'")
        return cls(**data)


@lru_cache(maxsize=4)
def _robot(config: RobotConfig):
    """The robot of ``config``, loaded once per worker process."""
    from ..robot import load_robot

    return load_robot(config)


def run_cell(cell: Cell, setup: Setup) -> CellResult:
    """Plan ``cell`` (and verify it when ``setup.verify``); never raises for the obstacle's
    sake: infeasible, solver failures and unexpected errors become outcomes."""
    base = {"height": cell.height, "width": cell.width, "yaw_deg": cell.yaw_deg,
            "lateral": cell.lateral}
    start = time.perf_counter()
    try:
        plan = _plan(cell, setup)
    except InfeasibleError as exc:
        return _failed(base, "infeasible", exc, time.perf_counter() - start)
    except SolverError as exc:
        return _failed(base, "solver failed", exc, time.perf_counter() - start)
    except Exception as exc:  # noqa: BLE001 (a sweep records a cell's crash and goes on)
        return _failed(base, "error", exc, time.perf_counter() - start)
    plan_seconds = time.perf_counter() - start
    figures = _figures(plan)
    if not setup.verify:
        return CellResult(**base, outcome="planned", feasible=True, verified=None,
                          plan_seconds=plan_seconds, **figures)
    start = time.perf_counter()
    try:
        report = _verify(cell, setup)
    except Exception as exc:  # noqa: BLE001
        return CellResult(**base, outcome="error", feasible=True, verified=None,
                          reason=_one_line(exc), plan_seconds=plan_seconds,
                          verify_seconds=time.perf_counter() - start, **figures)
    failed = [c.name for c in report.checks if not c.passed]
    return CellResult(**base, outcome="verify failed" if failed else "verified", feasible=True,
                      verified=not failed, failed_checks=", ".join(failed),
                      bound=failed[0] if failed else "", plan_seconds=plan_seconds,
                      verify_seconds=time.perf_counter() - start, **figures)


def motion_dir(setup: Setup, cell: Cell) -> Path:
    """Where the cell's motion directory goes."""
    return Path(setup.output) / "cells" / cell.name


def _plan(cell: Cell, setup: Setup):
    from ..motion.writers import write_motion
    from ..planner.search.choose import plan_choosing

    robot = _robot(setup.robot)
    chosen = plan_choosing(robot, cell.obstacle(), setup.profile)
    inputs = {"obstacle_file": f"{cell.name}.yaml", "robot": setup.robot.name,
              "profile": setup.profile.name}
    write_motion(chosen, robot, motion_dir(setup, cell), cell.name, inputs)
    return chosen.plan


def _verify(cell: Cell, setup: Setup):
    from ..verification.run import verify_motion

    return verify_motion(motion_dir(setup, cell), profile=setup.profile, progress=False)


def _figures(plan) -> dict:
    from ..motion.plan_file import summary_record

    s = summary_record(plan)
    return {"step_length": s.step_length, "hip_height": s.hip_height,
            "min_knee_deg": s.min_knee_deg, "min_clearance": s.min_clearance,
            "min_leg_clearance": s.min_leg_clearance,
            "zmp_error_max_stage2": s.zmp_error_max_stage2}


def _failed(base: dict, outcome: str, exc: BaseException, seconds: float) -> CellResult:
    return CellResult(**base, outcome=outcome, feasible=False, verified=None,
                      reason=_one_line(exc), bound=getattr(exc, "bound", "") or "",
                      joint=getattr(exc, "joint", "") or "", plan_seconds=seconds)


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    return text if isinstance(exc, (InfeasibleError, SolverError, InputError)) else \
        f"{type(exc).__name__}: {text}"
