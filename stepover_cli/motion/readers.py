"""Reading a motion directory written by ``stepover plan``."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import RobotConfig, load_robot_config, resolve_robot
from ..errors import InputError
from .hrpsys import HrpsysFormatError, read_pos, read_waist, read_zmp
from ..planner.motion import Motion
from .timeseries import motion_from_columns, read_timeseries


@dataclass(frozen=True, eq=False)
class MotionDirectory:
    """A motion directory: plan.json, the planner's time series and the hrpsys files.

    ``pos`` (N, joints) in ``plan["joint_names"]`` order; ``zmp`` (N, 3) in the waist frame;
    ``waist`` (N, 6) x y z roll pitch yaw in the world frame; ``times`` (N,).
    """

    path: Path
    plan: dict
    motion: Motion
    times: np.ndarray
    pos: np.ndarray
    zmp: np.ndarray
    waist: np.ndarray

    @property
    def urdf_path(self) -> Path:
        """The robot's URDF, resolved against the motion directory."""
        return (self.path / self.plan["robot"]["urdf"]).resolve()

    @property
    def robot_config_path(self) -> Path:
        """The robot.yaml the motion was planned with, resolved against the directory."""
        return (self.path / self.plan["robot"]["config"]).resolve()

    def robot_config(self) -> RobotConfig:
        """The robot the motion was planned with: its robot.yaml where plan.json points, or,
        when the motion directory has moved since, the robot of that name (robots/<name>/)."""
        if self.robot_config_path.is_file():
            return load_robot_config(self.robot_config_path)
        return resolve_robot(self.plan["robot"]["name"])


def read_motion(directory: str | Path) -> MotionDirectory:
    """Load a motion directory; InputError naming the file and field on anything missing."""
    directory = Path(directory)
    plan_path = directory / "plan.json"
    try:
        plan = json.loads(plan_path.read_text(encoding="utf-8"))
    except OSError:
        raise InputError(plan_path, "", "a plan.json written by 'stepover plan'") from None
    except json.JSONDecodeError as exc:
        raise InputError(plan_path, "", "valid JSON", f"error at line {exc.lineno}") from None
    for key in ("joint_names", "files", "obstacle", "robot", "dt"):
        if key not in plan:
            raise InputError(plan_path, key, "a field written by 'stepover plan'", "nothing")
    files = plan["files"]
    try:
        times, pos = read_pos(directory / files["pos"], len(plan["joint_names"]))
        _, zmp = read_zmp(directory / files["zmp"])
        _, waist = read_waist(directory / files["waist"])
        cols = read_timeseries(directory / files.get("timeseries", "timeseries.csv"))
    except (HrpsysFormatError, OSError, ValueError, KeyError) as exc:
        raise InputError(directory, "files", "readable motion files", str(exc)) from None
    return MotionDirectory(path=directory, plan=plan, motion=motion_from_columns(cols, pos),
                           times=times, pos=pos, zmp=zmp, waist=waist)
