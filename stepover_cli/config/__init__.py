"""Typed, validated inputs: obstacle files, robot.yaml and planner profiles.

Robots and profiles are given by name or by path. A name is looked up in ``robots/<name>/``
(``profiles/<name>.yaml``) of the working directory first, then of the stepover project.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import InputError
from .obstacle import Obstacle, ObstacleFile, load_obstacle
from .profile import Profile, load_profile
from .robot_config import RobotConfig, load_robot_config

PROJECT_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_ROBOT = "hrp2"
DEFAULT_PROFILE = "paper"

__all__ = ["Obstacle", "ObstacleFile", "Profile", "RobotConfig", "load_obstacle", "load_profile",
           "load_robot_config", "resolve_robot", "resolve_profile", "PROJECT_ROOT"]


def _search(relative: Path) -> list[Path]:
    return [Path.cwd() / relative, PROJECT_ROOT / relative]


def resolve_robot(name_or_path: str | None) -> RobotConfig:
    """Load a robot by name (``robots/<name>/robot.yaml``) or by a path to a robot.yaml or
    its folder."""
    given = Path(name_or_path or DEFAULT_ROBOT)
    candidates = [given / "robot.yaml", given] if given.exists() else _search(
        Path("robots") / given.name / "robot.yaml")
    for path in candidates:
        if path.is_file():
            return load_robot_config(path)
    raise InputError(str(given), "robot", "a robot name under robots/ or a path to a robot.yaml",
                     str(name_or_path or DEFAULT_ROBOT))


def resolve_profile(name_or_path: str | None) -> Profile:
    """Load a profile by name (``profiles/<name>.yaml``) or by path."""
    given = Path(name_or_path or DEFAULT_PROFILE)
    candidates = [given] if given.suffix in (".yaml", ".yml") or given.exists() else _search(
        Path("profiles") / f"{given.name}.yaml")
    for path in candidates:
        if path.is_file():
            return load_profile(path)
    raise InputError(str(given), "profile",
                     "a profile name under profiles/ or a path to a YAML file",
                     str(name_or_path or DEFAULT_PROFILE))
