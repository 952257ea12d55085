"""Typed, validated inputs: obstacle files, robot.yaml and planner profiles.

Robots, profiles and obstacles are given by name or by path. A bare name is one of the
bundled robots (``robots/<name>/``), profiles (``profiles/<name>.yaml``) or sample obstacles
(``samples/<name>.yaml``) shipped with the package; anything else is a path.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from .bundled import (
    DEFAULT_PROFILE,
    DEFAULT_ROBOT,
    is_name,
    names,
    profile_file,
    robot_file,
    sample_file,
)
from .obstacle import Obstacle, ObstacleFile, load_obstacle
from .profile import Profile, load_profile
from .robot_config import RobotConfig, load_robot_config

__all__ = ["DEFAULT_PROFILE", "DEFAULT_ROBOT", "Obstacle", "ObstacleFile", "Profile",
           "RobotConfig", "load_obstacle", "load_profile", "load_robot_config", "names",
           "resolve_obstacle", "resolve_profile", "resolve_robot"]


def resolve_robot(name_or_path: str | Path | None) -> RobotConfig:
    """Load a robot by bundled name, or by a path to a robot.yaml or to its folder."""
    given = str(name_or_path or DEFAULT_ROBOT)
    path = Path(given)
    if path.is_dir():
        path = path / "robot.yaml"
    elif is_name(given) and not path.exists():
        path = robot_file(given)
    if not path.is_file():
        raise InputError(given, "robot", "a bundled robot name (" + ", ".join(names("robots"))
                         + ") or a path to a robot.yaml or its folder")
    return load_robot_config(path)


def resolve_profile(name_or_path: str | Path | None) -> Profile:
    """Load a profile by bundled name or by a path to a YAML file."""
    given = str(name_or_path or DEFAULT_PROFILE)
    path = Path(given)
    if is_name(given) and not path.is_file():
        path = profile_file(given)
    if not path.is_file():
        raise InputError(given, "profile", "a bundled profile name ("
                         + ", ".join(names("profiles")) + ") or a path to a profile YAML")
    return load_profile(path)


def resolve_obstacle(name_or_path: str | Path) -> Path:
    """The obstacle file: a path as given, or a bundled sample by name (``paper-15x5``)."""
    given = str(name_or_path)
    path = Path(given)
    if is_name(given) and not path.exists():
        path = sample_file(given)
    if not path.is_file():
        raise InputError(given, "obstacle", "an obstacle YAML file or a bundled sample name ("
                         + ", ".join(names("samples")) + ")")
    return path
