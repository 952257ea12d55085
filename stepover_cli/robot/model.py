"""The robot as the planner sees it: a Pinocchio model with a free-flyer root and its frames.

Configuration vectors follow Pinocchio's free-flyer convention: q = (x, y, z, quaternion
x y z w of the root in the world frame, joint angles in the model's order). ``pos_index``
maps the .pos column order of robot.yaml onto q.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from ..config.robot_config import RobotConfig
from ..errors import InputError


@dataclass(frozen=True)
class LegGeometry:
    """The dimensions of one leg, measured on the model at zero joint angles.

    ``hip_offset`` is the hip centre in the root (waist) frame; ``thigh`` and ``shank`` the
    hip-pitch-axis-to-knee and knee-to-ankle lengths; ``ankle_height`` the ankle axes above the
    sole. ``closed_form`` says whether the hip axes and the ankle axes intersect with the links
    straight along z, as the closed-form inverse kinematics assumes.
    """

    side: str
    joint_q: tuple[int, ...]
    joint_v: tuple[int, ...]
    hip_offset: np.ndarray
    thigh: float
    shank: float
    ankle_height: float
    sole_frame: int
    shank_frame: int
    closed_form: bool
    lower: np.ndarray
    upper: np.ndarray


@dataclass(frozen=True, eq=False)
class Robot:
    """A loaded robot: its configuration, Pinocchio model, and the indices the planner uses."""

    config: RobotConfig
    model: pin.Model
    pos_index: np.ndarray
    legs: dict[str, LegGeometry]
    mass: float
    data: pin.Data = field(repr=False)

    @property
    def v_index(self) -> np.ndarray:
        """Indices in the velocity vector v of the joints in .pos column order."""
        model = self.model
        return np.array([model.joints[model.getJointId(n)].idx_v for n in self.joint_names])

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The joint names in .pos column order."""
        return self.config.joint_names

    def q_indices(self, names) -> np.ndarray:
        """Indices in q of the named (one-degree-of-freedom) joints."""
        return np.array([self.model.joints[self.model.getJointId(n)].idx_q for n in names])


def load_robot(config: RobotConfig) -> Robot:
    """Build the Pinocchio model of ``config``'s URDF with a free-flyer root."""
    try:
        model = pin.buildModelFromUrdf(str(config.urdf_path), pin.JointModelFreeFlyer())
    except (RuntimeError, ValueError) as exc:
        raise InputError(config.urdf_path, "", "a URDF that Pinocchio can load", str(exc)) from None
    for name in config.joint_names:
        if not model.existJointName(name):
            raise InputError(config.path, "joint_names", "joints of the URDF", name)
    pos_index = np.array([model.joints[model.getJointId(n)].idx_q for n in config.joint_names])
    legs = {side: _leg_geometry(model, config, side) for side in ("right", "left")}
    for side, leg in legs.items():
        if abs(leg.ankle_height - config.ankle_height) > 1e-6:
            raise InputError(config.path, "ankle_height",
                             f"the URDF's ankle-to-sole height ({leg.ankle_height:.4f} m, "
                             f"{side} leg)", config.ankle_height)
    return Robot(config=config, model=model, pos_index=pos_index, legs=legs,
                 mass=float(pin.computeTotalMass(model)), data=model.createData())


def _frame(model: pin.Model, name: str, source: str, field_name: str) -> int:
    if not model.existFrame(name):
        raise InputError(source, field_name, "a frame of the URDF", name)
    return model.getFrameId(name)


def _leg_geometry(model: pin.Model, config: RobotConfig, side: str) -> LegGeometry:
    leg = config.right_leg if side == "right" else config.left_leg
    data = model.createData()
    q0 = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q0)
    ids = [model.getJointId(n) for n in leg.joints]
    centres = np.array([data.oMi[i].translation for i in ids])
    sole = _frame(model, leg.sole_frame, config.path, f"{side}_leg.sole_frame")
    shank = _frame(model, leg.shank_link, config.path, f"{side}_leg.shank_link")
    sole_xyz = data.oMf[sole].translation
    root = data.oMi[1].translation
    axes = [model.joints[i].shortname() for i in ids]
    straight = (np.allclose(centres[0:3, :2], centres[0, :2], atol=1e-9)
                and np.allclose(centres[1:3], centres[1], atol=1e-9)
                and np.allclose(centres[3:, :2], centres[0, :2], atol=1e-9)
                and np.allclose(centres[4], centres[5], atol=1e-9)
                and np.allclose(sole_xyz[:2], centres[0, :2], atol=1e-9))
    closed_form = straight and axes == ["JointModelRZ", "JointModelRX", "JointModelRY",
                                        "JointModelRY", "JointModelRY", "JointModelRX"]
    return LegGeometry(
        side=side,
        joint_q=tuple(model.joints[i].idx_q for i in ids),
        joint_v=tuple(model.joints[i].idx_v for i in ids),
        hip_offset=centres[1] - root,
        thigh=float(np.linalg.norm(centres[3] - centres[2])),
        shank=float(np.linalg.norm(centres[4] - centres[3])),
        ankle_height=float(np.linalg.norm(centres[5] - sole_xyz)),
        sole_frame=sole,
        shank_frame=shank,
        closed_form=closed_form,
        lower=np.array([model.lowerPositionLimit[model.joints[i].idx_q] for i in ids]),
        upper=np.array([model.upperPositionLimit[model.joints[i].idx_q] for i in ids]),
    )
