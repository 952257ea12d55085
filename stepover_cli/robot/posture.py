"""Whole-body configurations: root pose and joint angles to Pinocchio q, and kinematic series.

Joint angles are given in the .pos column order of robot.yaml; q follows Pinocchio's
free-flyer convention (see model.py). Every series has a leading time axis N.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.spatial.transform import Rotation

from .model import Robot


def configuration(robot: Robot, root_xyz: np.ndarray, root_rot: np.ndarray,
                  joints: np.ndarray) -> np.ndarray:
    """q (N, nq) from the root position (N, 3) and rotation (N, 3, 3) in the world frame and the
    joint angles (N, n_joints) in .pos order."""
    root_xyz = np.atleast_2d(root_xyz)
    q = np.zeros((len(root_xyz), robot.model.nq))
    q[:, :3] = root_xyz
    q[:, 3:7] = Rotation.from_matrix(np.reshape(root_rot, (-1, 3, 3))).as_quat()
    q[:, robot.pos_index] = np.atleast_2d(joints)
    return q


def root_rotation(q: np.ndarray) -> np.ndarray:
    """The root rotations (N, 3, 3) in the world frame."""
    return Rotation.from_quat(np.atleast_2d(q)[:, 3:7]).as_matrix()


def half_sitting_joints(robot: Robot) -> np.ndarray:
    """The half-sitting joint angles in .pos order (rad); joints not listed stay at 0."""
    angles = robot.config.half_sitting()
    return np.array([angles.get(n, 0.0) for n in robot.joint_names])


def frame_placements(robot: Robot, q: np.ndarray, frames: list[int]
                     ) -> tuple[np.ndarray, np.ndarray]:
    """World positions (N, F, 3) and rotations (N, F, 3, 3) of the given Pinocchio frames."""
    q = np.atleast_2d(q)
    model = robot.model
    data = model.createData()
    xyz = np.empty((len(q), len(frames), 3))
    rot = np.empty((len(q), len(frames), 3, 3))
    for k, qk in enumerate(q):
        pin.forwardKinematics(model, data, qk)
        for j, f in enumerate(frames):
            placement = pin.updateFramePlacement(model, data, f)
            xyz[k, j] = placement.translation
            rot[k, j] = placement.rotation
    return xyz, rot


def com_positions(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Whole-body centre of mass (N, 3) in the world frame."""
    q = np.atleast_2d(q)
    model = robot.model
    data = model.createData()
    return np.array([pin.centerOfMass(model, data, qk, False) for qk in q])


def stand(robot: Robot, joints: np.ndarray, yaw: float = 0.0) -> np.ndarray:
    """q of the robot standing with ``joints`` (.pos order): root yawed by ``yaw``, placed so the
    soles' mean is at the world origin's (x, y) and the lower sole is on the ground (z = 0)."""
    q = configuration(robot, np.zeros(3), Rotation.from_euler("z", yaw).as_matrix(), joints)[0]
    soles = [leg.sole_frame for leg in robot.legs.values()]
    xyz, _ = frame_placements(robot, q, soles)
    q[:2] -= xyz[0, :, :2].mean(axis=0)
    q[2] -= xyz[0, :, 2].min()
    return q
