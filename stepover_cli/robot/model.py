"""The robot as the planner sees it: a Pinocchio model with a free-flyer root and its frames.

Configuration vectors follow Pinocchio's free-flyer convention: q = (x, y, z, quaternion
x y z w of the root in the world frame, joint angles in the model's order). ``pos_index``
maps the .pos column order of robot.yaml onto q.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..config.robot_config import LEG_ROLES, RobotConfig
from ..errors import InputError

ANKLE_HEIGHT_TOLERANCE = 1e-6
"""m: robot.yaml's ankle_height and the URDF's ankle-to-sole distance agree to this."""
COINCIDENT = 1e-9
"""m: joint centres this close count as one point (the closed-form IK's layout test)."""


@dataclass(frozen=True)
class LegGeometry:
    """The dimensions of one leg, measured on the model at zero joint angles.

    ``hip_joint_offset`` is the hip joints' centre in the root (waist) frame; ``thigh`` and
    ``shank`` the
    hip-pitch-axis-to-knee and knee-to-ankle lengths; ``ankle_height`` the ankle axes above the
    sole. ``closed_form`` says whether the hip axes and the ankle axes intersect with the links
    straight along z, as the closed-form inverse kinematics assumes.
    """

    side: str
    joint_q: tuple[int, ...]
    joint_v: tuple[int, ...]
    hip_joint_offset: np.ndarray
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
    """A loaded robot: its configuration, Pinocchio model, and the indices the planner uses.

    Immutable and shareable: every kinematics call makes its own ``pin.Data``."""

    config: RobotConfig
    model: pin.Model
    pos_index: np.ndarray
    legs: dict[str, LegGeometry]
    mass: float

    @property
    def v_index(self) -> np.ndarray:
        """Indices in the velocity vector v of the joints in .pos column order."""
        model = self.model
        return np.array([model.joints[model.getJointId(n)].idx_v for n in self.joint_names])

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The joint names in .pos column order."""
        return self.config.joint_names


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
        if abs(leg.ankle_height - config.ankle_height) > ANKLE_HEIGHT_TOLERANCE:
            raise InputError(config.path, "ankle_height",
                             f"the URDF's ankle-to-sole height ({leg.ankle_height:.4f} m, "
                             f"{side} leg)", config.ankle_height)
    return Robot(config=config, model=model, pos_index=pos_index, legs=legs,
                 mass=float(pin.computeTotalMass(model)))


def _frame(model: pin.Model, name: str, source: str, field_name: str) -> int:
    if not model.existFrame(name):
        raise InputError(source, field_name, "a frame of the URDF", name)
    return model.getFrameId(name)


def _leg_geometry(model: pin.Model, config: RobotConfig, side: str) -> LegGeometry:
    leg = config.leg(side)
    data = model.createData()
    q0 = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q0)
    ids = [model.getJointId(n) for n in leg.joints]
    centre = {role: data.oMi[i].translation for role, i in zip(LEG_ROLES, ids)}
    sole = _frame(model, leg.sole_frame, config.path, f"{side}_leg.sole_frame")
    shank = _frame(model, leg.shank_link, config.path, f"{side}_leg.shank_link")
    sole_xyz = data.oMf[sole].translation
    root = data.oMi[1].translation
    axes = [model.joints[i].shortname() for i in ids]

    def same(roles, point, dims=slice(None)) -> bool:
        return all(np.allclose(centre[r][dims], point[dims], atol=COINCIDENT) for r in roles)

    hip = centre["hip_yaw"]
    straight = (same(("hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"), hip,
                     slice(0, 2))
                and same(("hip_pitch",), centre["hip_roll"])
                and same(("ankle_roll",), centre["ankle_pitch"])
                and np.allclose(sole_xyz[:2], hip[:2], atol=COINCIDENT))
    closed_form = straight and axes == ["JointModelRZ", "JointModelRX", "JointModelRY",
                                        "JointModelRY", "JointModelRY", "JointModelRX"]
    return LegGeometry(
        side=side,
        joint_q=tuple(model.joints[i].idx_q for i in ids),
        joint_v=tuple(model.joints[i].idx_v for i in ids),
        hip_joint_offset=centre["hip_roll"] - root,
        thigh=float(np.linalg.norm(centre["knee"] - centre["hip_pitch"])),
        shank=float(np.linalg.norm(centre["ankle_pitch"] - centre["knee"])),
        ankle_height=float(np.linalg.norm(centre["ankle_roll"] - sole_xyz)),
        sole_frame=sole,
        shank_frame=shank,
        closed_form=closed_form,
        lower=np.array([model.lowerPositionLimit[model.joints[i].idx_q] for i in ids]),
        upper=np.array([model.upperPositionLimit[model.joints[i].idx_q] for i in ids]),
    )
