"""Reading a motion directory written by ``stepover plan``: plan.json as its PlanRecord, the
hrpsys files and timeseries.csv, checked to agree with each other."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import InputError
from ..planner.motion import Motion
from .hrpsys import HrpsysFormatError, read_pos, read_waist, read_zmp
from .record import PlanRecord
from .timeseries import motion_from_columns, read_timeseries

PLAN_FILE = "plan.json"
PROFILE_FILE = "profile.yaml"
"""The effective profile beside plan.json."""
TIME_TOLERANCE = 1e-6
"""s: timeseries.csv prints times with 10 significant digits, the hrpsys files with 12."""


@dataclass(frozen=True, eq=False)
class MotionDirectory:
    """A motion directory: its PlanRecord, the planner's time series and the hrpsys files.

    ``pos`` (N, joints) in ``record.joint_names`` order; ``zmp`` (N, 3) in the waist frame;
    ``waist`` (N, 6) x y z roll pitch yaw in the world frame; ``times`` (N,) s.
    """

    path: Path
    record: PlanRecord
    motion: Motion
    times: np.ndarray
    pos: np.ndarray
    zmp: np.ndarray
    waist: np.ndarray

    @property
    def robot_config_path(self) -> Path:
        """The robot.yaml as plan.json names it, resolved against the motion directory."""
        return (self.path / self.record.robot.config).resolve()


def read_record(directory: str | Path) -> PlanRecord:
    """The PlanRecord of ``directory/plan.json``; InputError naming the file and the field."""
    path = Path(directory) / PLAN_FILE
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError:
        raise InputError(path, "", "a plan.json written by 'stepover plan'") from None
    except json.JSONDecodeError as exc:
        raise InputError(path, "", "valid JSON", f"error at line {exc.lineno}") from None
    return PlanRecord.from_dict(data, path)


def read_motion(directory: str | Path) -> MotionDirectory:
    """Load a motion directory; InputError naming the file and field on anything missing, a
    file name that leaves the directory, or files that disagree on their samples."""
    directory = Path(directory)
    record = read_record(directory)
    files = record.files
    for field in ("pos", "zmp", "waist", "timeseries"):
        name = getattr(files, field)
        if name in ("", ".", "..") or Path(name).name != name:
            raise InputError(directory / PLAN_FILE, f"files.{field}",
                             "a plain file name inside the motion directory", name)
    try:
        times, pos = read_pos(directory / files.pos, len(record.joint_names))
        zmp_times, zmp = read_zmp(directory / files.zmp)
        waist_times, waist = read_waist(directory / files.waist)
        columns = read_timeseries(directory / files.timeseries)
        motion = motion_from_columns(columns, pos)
    except (HrpsysFormatError, OSError, ValueError, KeyError) as exc:
        raise InputError(directory, "files", "readable motion files", str(exc)) from None
    for name, other in ((files.zmp, zmp_times), (files.waist, waist_times),
                        (files.timeseries, motion.times)):
        if other.shape != times.shape or not np.allclose(other, times, rtol=0.0,
                                                         atol=TIME_TOLERANCE):
            raise InputError(directory / name, "", f"the {times.size} sample times of "
                             f"{files.pos}", f"{other.size} samples")
    return MotionDirectory(path=directory, record=record, motion=motion, times=times, pos=pos,
                           zmp=zmp, waist=waist)
