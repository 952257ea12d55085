"""The robot a motion directory was planned with, checked against plan.json's fingerprint, and
the profile it was planned with."""

from __future__ import annotations

from ..config import (
    Profile,
    RobotConfig,
    load_profile,
    load_robot_config,
    resolve_profile,
    resolve_robot,
)
from ..errors import InputError
from .plan_file import urdf_fingerprint
from .readers import PLAN_FILE, PROFILE_FILE, MotionDirectory


def planned_robot(motion: MotionDirectory) -> RobotConfig:
    """The robot.yaml where plan.json points or, when the motion directory has moved since,
    the robot of that name; InputError when its URDF is not the one planned with (another
    sha256 than ``robot_fingerprint``)."""
    path = motion.robot_config_path
    config = (load_robot_config(path) if path.is_file()
              else resolve_robot(motion.record.robot.name))
    planned = motion.record.robot.fingerprint
    found = urdf_fingerprint(config.urdf_path)
    if found != planned:
        raise InputError(motion.path / PLAN_FILE, "robot_fingerprint",
                         f"the sha256 of {config.urdf_path} ({found}): the motion was planned "
                         "for another URDF", planned)
    return config


def planned_profile(motion: MotionDirectory) -> Profile:
    """The effective profile the motion was planned with: the directory's profile.yaml, so a
    profile given by a path relative to where it was planned is found from anywhere; the
    profile plan.json names for a directory written without one."""
    path = motion.path / PROFILE_FILE
    return load_profile(path) if path.is_file() else resolve_profile(motion.record.inputs.profile)
