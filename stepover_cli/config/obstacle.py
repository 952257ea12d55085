"""The obstacle file: the box to step over, in the paper's words (O_h, O_w) and the world frame."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from .schema import from_mapping, spec
from .yaml_input import read_yaml


@dataclass(frozen=True)
class Obstacle:
    """A rectangular obstacle standing on the ground.

    ``position`` is the centre of its footprint on the ground in the world frame (x, y), m;
    ``yaw`` its rotation about z (rad, the YAML gives ``yaw_deg``); ``width`` (O_w) is its
    extent along the walking direction, ``length`` its lateral extent, ``height`` is O_h.
    A box is the same box turned by 180 deg, so ``yaw`` is kept in [-90 deg, 90 deg).
    """

    height: float = spec(check="positive", doc="a positive length in metres")
    width: float = spec(check="positive", doc="a positive length in metres")
    length: float = spec(check="positive", doc="a positive length in metres")
    position: tuple[float, float] = spec(doc="[x, y] in metres")
    yaw: float = spec(0.0, deg=True, doc="an angle in degrees")

    def __post_init__(self) -> None:
        object.__setattr__(self, "yaw", box_yaw(self.yaw))


def box_yaw(yaw: float) -> float:
    """``yaw`` (rad) of a box brought into [-pi/2, pi/2): the box is symmetric under a half
    turn about z. A yaw already in range is returned as it is (no rounding)."""
    if -0.5 * math.pi <= yaw < 0.5 * math.pi:
        return float(yaw)
    return float((yaw + 0.5 * math.pi) % math.pi - 0.5 * math.pi)


@dataclass(frozen=True)
class ObstacleFile:
    """An obstacle file: the obstacle and, optionally, the robot and profile to use."""

    obstacle: Obstacle = spec()
    robot: str | None = spec(None, doc="a robot name or a path to a robot.yaml")
    profile: str | None = spec(None, doc="a profile name or a path to a profile YAML")
    name: str | None = spec(None, doc="a basename for the motion files")


def load_obstacle(path: str | Path) -> ObstacleFile:
    """Read and validate an obstacle file (errors name the file and the field)."""
    return from_mapping(ObstacleFile, read_yaml(Path(path)), str(path), "")
