"""robot.yaml: what the planner needs to know about a robot besides its URDF."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import InputError
from . import packages
from .collision_geometry import has_collision_geometry, read_description
from .leg_layout import LegLayout, shank_leg_layout
from .schema import from_mapping, spec
from .yaml_input import read_yaml

LEG_ROLES = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")
"""The roles of a leg's six joints, in the order of ``Leg.joints`` and of the IK's angles."""
SOLE_LENGTH_TOLERANCE = 1e-9
"""m: sole.length and heel_to_ankle + ankle_to_tip agree to this."""
SIDES = ("right", "left")


@dataclass(frozen=True)
class SoleMount:
    """A sole frame the URDF does not have, made in the model (robot/model.py): on ``link``,
    its origin at ``offset`` (m, in that link's frame), its axes the link's."""

    link: str = spec(doc="a link of the URDF, the foot's")
    offset: tuple[float, float, float] = spec(doc="[x, y, z] in metres, in the link's frame")


@dataclass(frozen=True)
class Leg:
    """One leg: its six joints in the order of ``LEG_ROLES``, its shank link, its sole frame
    (a frame of the URDF, or made from ``sole`` when given)."""

    joints: tuple[str, str, str, str, str, str] = spec(
        doc="six joint names: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll")
    shank_link: str = spec(doc="the URDF link whose frame has its origin on the knee axis")
    sole_frame: str = spec("", doc="the URDF frame on the sole right beneath the ankle (with "
                           "sole: the name of the frame made, by default <side>_leg_sole)")
    sole: SoleMount | None = spec(None, doc="null, or {link: NAME, offset: [x, y, z]}: the "
                                  "sole frame made on a link of the URDF")

    def joint(self, role: str) -> str:
        """The name of the leg's joint of ``role`` (one of ``LEG_ROLES``)."""
        return self.joints[LEG_ROLES.index(role)]


@dataclass(frozen=True)
class Sole:
    """The sole rectangle in the sole frame (x forward): the paper's d_ah^X and d_at^X."""

    length: float = spec(check="positive", doc="a positive length in metres")
    width: float = spec(check="positive", doc="a positive length in metres")
    heel_to_ankle: float = spec(check="positive", doc="a positive length in metres")
    ankle_to_tip: float = spec(check="positive", doc="a positive length in metres")

    def corners(self) -> np.ndarray:
        """The sole rectangle's corners (4, 3) in the sole frame (z = 0), counter-clockwise
        from the heel on the -y side: heel -y, tip -y, tip +y, heel +y."""
        half = 0.5 * self.width
        return np.array([[-self.heel_to_ankle, -half, 0.0], [self.ankle_to_tip, -half, 0.0],
                         [self.ankle_to_tip, half, 0.0], [-self.heel_to_ankle, half, 0.0]])

    @property
    def centre_x(self) -> float:
        """x of the middle of the sole in the sole frame (m): where the step-over ZMP goes."""
        return 0.5 * (self.ankle_to_tip - self.heel_to_ankle)

    def holds(self, other: Sole) -> bool:
        """Whether the rectangle ``other`` lies inside this one (both in the sole frame)."""
        return (other.heel_to_ankle <= self.heel_to_ankle + SOLE_LENGTH_TOLERANCE
                and other.ankle_to_tip <= self.ankle_to_tip + SOLE_LENGTH_TOLERANCE
                and other.width <= self.width + SOLE_LENGTH_TOLERANCE)


@dataclass(frozen=True)
class HalfSitting:
    """The half-sitting posture, per group of joints, in the order of the group's joints:
    ``leg`` for both legs, or ``right_leg`` and ``left_leg`` each its own."""

    chest: tuple[float, ...] = spec((), doc="angles in degrees")
    head: tuple[float, ...] = spec((), doc="angles in degrees")
    right_arm: tuple[float, ...] = spec((), doc="angles in degrees")
    left_arm: tuple[float, ...] = spec((), doc="angles in degrees")
    leg: tuple[float, ...] | None = spec(None, doc="six angles in degrees, both legs'")
    right_leg: tuple[float, ...] | None = spec(None, doc="six angles in degrees")
    left_leg: tuple[float, ...] | None = spec(None, doc="six angles in degrees")

    def of_leg(self, side: str) -> tuple[float, ...]:
        """The ``side`` ("right" or "left") leg's six angles (deg), ``LEG_ROLES`` order."""
        own = self.right_leg if side == "right" else self.left_leg
        return own if own is not None else self.leg


@dataclass(frozen=True, kw_only=True)
class RobotConfig:
    """Everything in robot.yaml. ``urdf`` is resolved against the robot.yaml's folder.
    ``leg_layout`` is never None once loaded (``load_robot_config`` derives it when robot.yaml
    leaves it out)."""

    name: str = spec()
    urdf: str = spec(doc="the URDF file: relative to robot.yaml, absolute, or a "
                          "package://PACKAGE/PATH of an installed package")
    joint_names: tuple[str, ...] = spec(doc="the joint names in .pos column order")
    right_leg: Leg = spec()
    left_leg: Leg = spec()
    chest: tuple[str, ...] = spec((), doc="the chest joints between the root and the head "
                                  "and arms (0 to 3: a yaw, a pitch, others; any order)")
    head: tuple[str, ...] = spec((), doc="the head joints (none: no head)")
    right_arm: tuple[str, ...] = spec((), doc="the right arm joints, from the shoulder "
                                      "(none: no arm)")
    left_arm: tuple[str, ...] = spec((), doc="the left arm joints, from the shoulder (none: "
                                     "no arm)")
    sole: Sole = spec()
    ankle_height: float = spec(check="positive", doc="a positive length in metres")
    knee_min: float = spec(deg=True, check="non_negative", doc="an angle >= 0 in degrees")
    half_sitting_deg: HalfSitting = spec()
    leg_layout: LegLayout | None = spec(None, doc="{shin: [[x, z], ...], calf: [[x, z], "
                                        "...]} in metres, or left out: derived from the "
                                        "right shank's collision geometry by the loader")
    support: Sole | None = spec(None, doc="null (the sole rectangle), or the support polygon's "
                                "rectangle in the sole frame: length, width, heel_to_ankle, "
                                "ankle_to_tip, inside the sole's")
    path: str = spec("", doc="(set by the loader)")

    @property
    def urdf_path(self) -> Path:
        """The URDF's path: ``urdf`` resolved against the folder of robot.yaml, or in the
        installed packages (config/packages.py) for a package:// URI (the URI itself, as a
        path, when no package holds it)."""
        if self.urdf.startswith(packages.SCHEME):
            return packages.named_file(self.urdf)
        return (Path(self.path).parent / self.urdf).resolve()

    def leg(self, side: str) -> Leg:
        """The ``side`` ("right" or "left") leg."""
        return self.right_leg if side == "right" else self.left_leg

    @property
    def support_polygon(self) -> Sole:
        """The rectangle (sole frame) of a standing foot's support polygon, where the ZMP
        must stay: ``support`` when given, else the sole rectangle. ``sole`` stays the
        foot's footprint for collisions and the ground."""
        return self.support if self.support is not None else self.sole

    def half_sitting(self) -> dict[str, float]:
        """Half-sitting joint angles (rad) by joint name (the joints of the groups; a joint
        of ``joint_names`` in none of them stands at 0)."""
        hs = self.half_sitting_deg
        groups = [(self.right_leg.joints, hs.of_leg("right")),
                  (self.left_leg.joints, hs.of_leg("left")),
                  (self.chest, hs.chest), (self.head, hs.head),
                  (self.right_arm, hs.right_arm), (self.left_arm, hs.left_arm)]
        return {j: math.radians(a) for names, angles in groups for j, a in zip(names, angles)}


def load_robot_config(path: str | Path) -> RobotConfig:
    """Read robot.yaml; checks that the groups name only joints of ``joint_names``."""
    path = Path(path)
    data = read_yaml(path)
    data.pop("path", None)
    robot = from_mapping(RobotConfig, data, str(path), "")
    robot = replace(robot, **{f"{side}_leg": _sole_named(robot.leg(side), side, path)
                              for side in SIDES})
    known = set(robot.joint_names)
    groups = {"right_leg.joints": robot.right_leg.joints, "left_leg.joints": robot.left_leg.joints,
              "chest": robot.chest, "head": robot.head, "right_arm": robot.right_arm,
              "left_arm": robot.left_arm}
    for field, names in groups.items():
        missing = [n for n in names if n not in known]
        if missing:
            raise InputError(path, field, "joint names listed in joint_names", missing[0])
    _check_half_sitting(robot, path)
    for field, sole in (("sole", robot.sole), ("support", robot.support)):
        if sole is not None and abs(sole.heel_to_ankle + sole.ankle_to_tip
                                    - sole.length) > SOLE_LENGTH_TOLERANCE:
            raise InputError(path, f"{field}.length", "heel_to_ankle + ankle_to_tip",
                             sole.length)
    if not robot.sole.holds(robot.support_polygon):
        raise InputError(path, "support", "a rectangle inside the sole's (a foot stands on "
                         "no more than its footprint)", _rectangle(robot.support_polygon))
    robot = replace(robot, path=str(path.resolve()))
    if not robot.urdf_path.is_file():
        raise InputError(path, "urdf", "an existing URDF file (a package:// URI: a file of an "
                         "installed package)", str(robot.urdf))
    if robot.leg_layout is None:
        robot = replace(robot, leg_layout=_derived_leg_layout(robot, path))
    return robot


def _derived_leg_layout(robot: RobotConfig, path: Path) -> LegLayout:
    """The leg layout robot.yaml leaves out: from the collision geometry of the right leg's
    shank link, as `stepover robot init` derives it (config/leg_layout.py; the planner takes
    one layout for both legs). InputError naming robot.yaml and ``leg_layout`` when that
    link has no collision geometry."""
    urdf = robot.urdf_path
    described = read_description(urdf)
    shank = robot.right_leg.shank_link
    if shank not in described.link_map:
        raise InputError(path, "right_leg.shank_link", f"a link of {urdf.name}", shank)
    if not has_collision_geometry(described, shank):
        raise InputError(path, "leg_layout", "shin and calf points, or collision geometry on "
                         f"the shank link {shank} of {urdf.name} to derive them from", "none")
    return shank_leg_layout(urdf, described, shank)


def _sole_named(leg: Leg, side: str, path: Path) -> Leg:
    """``leg`` with its sole frame named: a URDF frame, or the one ``leg.sole`` makes."""
    if leg.sole is not None:
        return replace(leg, sole_frame=leg.sole_frame or f"{side}_leg_sole")
    if not leg.sole_frame:
        raise InputError(path, f"{side}_leg.sole_frame", "a frame of the URDF on the sole "
                         "beneath the ankle, or a sole: {link: NAME, offset: [x, y, z]} to "
                         "make one", "none")
    return leg


def _check_half_sitting(robot: RobotConfig, path: Path) -> None:
    """Each group of half_sitting_deg holds one angle per joint; the legs either ``leg`` for
    both or ``right_leg`` and ``left_leg``, each six angles."""
    hs = robot.half_sitting_deg
    sided = (hs.right_leg is not None, hs.left_leg is not None)
    if hs.leg is not None and any(sided):
        raise InputError(path, "half_sitting_deg.leg", "either leg (both legs) or right_leg "
                         "and left_leg, not both", "all three")
    if hs.leg is None and not all(sided):
        missing = "right_leg" if not sided[0] else "left_leg"
        raise InputError(path, f"half_sitting_deg.{missing if any(sided) else 'leg'}",
                         "six angles in degrees (leg for both legs, or right_leg and left_leg)",
                         "none")
    legs = [("leg" if hs.leg is not None else f"{side}_leg", robot.leg(side).joints,
             hs.of_leg(side)) for side in SIDES]
    for field, names, angles in legs + [("chest", robot.chest, hs.chest),
                                        ("head", robot.head, hs.head),
                                        ("right_arm", robot.right_arm, hs.right_arm),
                                        ("left_arm", robot.left_arm, hs.left_arm)]:
        if len(names) != len(angles):
            raise InputError(path, f"half_sitting_deg.{field}", f"{len(names)} angles", len(angles))


def _rectangle(sole: Sole) -> str:
    return (f"heel_to_ankle {sole.heel_to_ankle:g}, ankle_to_tip {sole.ankle_to_tip:g}, "
            f"width {sole.width:g}")
