"""Joints by their role, found from the model, not from their place in robot.yaml's lists:
the chest's yaw and pitch (the waist rotation and the chest pitch of the step-over), each
arm's shoulder pitch (the arm swing of Fig. 5), and the leg joints' roles robot.yaml's order
states (checked against the model: the knee bound and the IK read them by role).

A role follows from the joint's axis in the world frame at zero joint angles (x forward, z
up): a leg's joint about z is its hip yaw, those about x from the root its hip and ankle
roll, those about y its hip pitch, knee and ankle pitch; the chest joint about z is its yaw,
the one about y its pitch (a chest joint about x, such as a waist roll, has no role: it is
held at half-sitting); an arm's shoulder pitch is its joint about y among the joints at its
shoulder, those within SHOULDER_SPAN of the arm's highest joint centre (HRP-2's three
shoulder joints share one point, its elbow is 0.25 m below; TALOS's shoulder joints turn
about x and z, the first about y is its elbow, 0.27 m below: TALOS has no shoulder pitch).

A joint turns "about" the world axis nearest to its own when that one is clearly the nearest:
at most AXIS_TILT_MAX_DEG from it, so at least twice as far from each other axis. Designed
tilts stay within it (Unitree G1's hip roll axes 10.0 deg off x, its hip yaw 10.0 deg off z,
its shoulder pitch 16.0 deg off y; Romeo's shoulder pitch 26.5 deg off y); a joint the
planner turns by role about a tilted axis turns its link partly about another axis, which
`stepover robot init` reports from AXIS_TILT_REPORT_DEG on.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

AXIS_TILT_MAX_DEG = 30.0
"""deg: a joint axis this close to a world axis turns about it (then at least 60 deg from
each other axis: twice as far)."""
AXIS_COSINE = float(np.cos(np.radians(AXIS_TILT_MAX_DEG)))
AXIS_TILT_REPORT_DEG = 3.0
"""deg: a joint axis with a role tilted more than this off its world axis is reported."""
SHOULDER_SPAN = 0.05
"""m: the arm joints this close to the arm's highest joint centre are its shoulder's."""
WORLD_AXES = ("x", "y", "z")
CHEST_AXES = {"yaw": "z", "pitch": "y"}
"""The world axis of each chest role."""
LEG_AXES = {"z": ("hip_yaw",), "x": ("hip_roll", "ankle_roll"),
            "y": ("hip_pitch", "knee", "ankle_pitch")}
"""The leg roles turning about each world axis, from the root to the sole."""


@dataclass(frozen=True)
class RoleJoint:
    """A joint found by its role: its name, the sign of its axis along the role's world axis
    (+1 or -1: a positive angle turns about +axis or -axis) and the axis's tilt off that world
    axis (deg)."""

    name: str
    sign: float
    tilt_deg: float


def axis_in_world(model: pin.Model, data: pin.Data, joint: int) -> np.ndarray | None:
    """The unit axis (3,) the one-angle revolute ``joint`` turns about, in the world frame at
    the placements of ``data`` (zero angles); None when it is no revolute joint."""
    kind = model.joints[joint].shortname()
    if kind in ("JointModelRX", "JointModelRY", "JointModelRZ"):
        local = np.eye(3)["XYZ".index(kind[-1])]
    elif kind == "JointModelRevoluteUnaligned":
        local = np.asarray(model.joints[joint].extract().axis, dtype=float)
    else:
        return None
    return data.oMi[joint].rotation @ local


def world_axis(model: pin.Model, data: pin.Data, joint: int) -> str | None:
    """The world axis ("x", "y" or "z") the one-angle revolute ``joint`` turns about at the
    placements of ``data`` (zero angles): the nearest to its axis when at most
    AXIS_TILT_MAX_DEG from it; None when no axis is that near or it is no revolute joint."""
    world = axis_in_world(model, data, joint)
    if world is None:
        return None
    k = int(np.argmax(np.abs(world)))
    return WORLD_AXES[k] if abs(world[k]) >= AXIS_COSINE else None


def role_joint(model: pin.Model, data: pin.Data, joint: int) -> RoleJoint:
    """``joint`` (turning about a world axis, ``world_axis``) with its axis's sign and tilt."""
    world = axis_in_world(model, data, joint)
    along = float(world[WORLD_AXES.index(world_axis(model, data, joint))])
    return RoleJoint(name=model.names[joint], sign=float(np.sign(along)),
                     tilt_deg=float(np.degrees(np.arccos(min(1.0, abs(along))))))


def chest_roles(model: pin.Model, data: pin.Data, chest: list[int]) -> dict[str, int]:
    """The chest joints by role ("yaw", "pitch"), each the chest's one joint about its world
    axis (CHEST_AXES); a role without a joint is left out. ValueError naming the axis when
    two chest joints turn about it (no role would follow from the axes)."""
    axes = [world_axis(model, data, j) for j in chest]
    roles = {}
    for role, axis in CHEST_AXES.items():
        joints = [j for j, a in zip(chest, axes) if a == axis]
        if len(joints) > 1:
            raise ValueError(f"{len(joints)} chest joints turn about {axis} "
                             f"({', '.join(model.names[j] for j in joints)}): which is the "
                             f"{role}?")
        roles.update({role: joints[0]} if joints else {})
    return roles


def shoulder_pitch(model: pin.Model, data: pin.Data, arm: list[int]) -> int | None:
    """The arm's shoulder-pitch joint: about y, within SHOULDER_SPAN of the arm's highest
    joint centre; None when the shoulder has none (or there is no arm)."""
    if not arm:
        return None
    top = max((data.oMi[j].translation for j in arm), key=lambda xyz: xyz[2])
    shoulder = [j for j in arm if np.linalg.norm(data.oMi[j].translation - top) <= SHOULDER_SPAN]
    return next((j for j in shoulder if world_axis(model, data, j) == "y"), None)


def leg_roles(model: pin.Model, data: pin.Data, chain: list[int]) -> dict[str, int] | None:
    """The leg joints by role (robot/../config/robot_config.py's LEG_ROLES) for ``chain``, the
    leg's six joints from the root to the sole: by their axes, in chain order (LEG_AXES);
    None unless one turns about z, two about x and three about y."""
    axes = [world_axis(model, data, j) for j in chain]
    roles = {}
    for axis, names in LEG_AXES.items():
        joints = [j for j, a in zip(chain, axes) if a == axis]
        if len(joints) != len(names):
            return None
        roles.update(zip(names, joints))
    return roles
