"""Whole-body configurations: root pose and joint angles to Pinocchio q, and kinematic series.

Joint angles are given in the .pos column order of robot.yaml; q follows Pinocchio's
free-flyer convention (see model.py). Every series has a leading time axis N.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .model import Robot
from .reduced import ReducedModel, carrying


def configuration(robot: Robot, root_xyz: np.ndarray, root_rot: np.ndarray,
                  joints: np.ndarray) -> np.ndarray:
    """q (N, nq) from the root position (N, 3) and rotation (N, 3, 3) in the world frame and the
    joint angles (N, n_joints) in .pos order."""
    root_xyz = np.atleast_2d(root_xyz)
    q = np.zeros((len(root_xyz), robot.model.nq))
    q[:, :3] = root_xyz
    q[:, 3:7] = quaternion_from_matrix(np.reshape(root_rot, (-1, 3, 3)))
    q[:, robot.pos_index] = np.atleast_2d(joints)
    return q


def root_rotation(q: np.ndarray) -> np.ndarray:
    """The root rotations (N, 3, 3) in the world frame."""
    return matrix_from_quaternion(np.atleast_2d(q)[:, 3:7])


def quaternion_from_matrix(rot: np.ndarray) -> np.ndarray:
    """Unit quaternions (N, 4), (x, y, z, w), of rotation matrices (N, 3, 3).

    Shepperd's method: of 4 w^2 - 1 = trace and 4 x_i^2 - 1 = 2 R_ii - trace, the largest gives
    the best-conditioned component, and the others follow from the sums and differences of
    the off-diagonal pairs; the result is normalised. Written out over the series (Pinocchio's
    ``Quaternion(R)`` takes one matrix); the same arithmetic as scipy's ``from_matrix``, so q
    does not depend on which of the two wrote it.
    """
    trace = rot[:, 0, 0] + rot[:, 1, 1] + rot[:, 2, 2]
    choice = np.argmax(np.column_stack([rot[:, 0, 0], rot[:, 1, 1], rot[:, 2, 2], trace]), 1)
    quat = np.empty((len(rot), 4))
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        rows = choice == i
        r = rot[rows]
        quat[rows, i] = 1 - trace[rows] + 2 * r[:, i, i]
        quat[rows, j] = r[:, j, i] + r[:, i, j]
        quat[rows, k] = r[:, k, i] + r[:, i, k]
        quat[rows, 3] = r[:, k, j] - r[:, j, k]
    rows = choice == 3
    r = rot[rows]
    quat[rows] = np.column_stack([r[:, 2, 1] - r[:, 1, 2], r[:, 0, 2] - r[:, 2, 0],
                                  r[:, 1, 0] - r[:, 0, 1], 1 + trace[rows]])
    return quat / np.linalg.norm(quat, axis=1, keepdims=True)


def matrix_from_quaternion(quat: np.ndarray) -> np.ndarray:
    """Rotation matrices (N, 3, 3) of quaternions (N, 4), (x, y, z, w), normalised first."""
    x, y, z, w = (quat / np.linalg.norm(quat, axis=1, keepdims=True)).T
    return np.stack([x * x - y * y - z * z + w * w, 2 * (x * y - z * w), 2 * (x * z + y * w),
                     2 * (x * y + z * w), -x * x + y * y - z * z + w * w, 2 * (y * z - x * w),
                     2 * (x * z - y * w), 2 * (y * z + x * w), -x * x - y * y + z * z + w * w],
                    -1).reshape(-1, 3, 3)


def half_sitting_joints(robot: Robot) -> np.ndarray:
    """The half-sitting joint angles in .pos order (rad); joints not listed stay at 0."""
    angles = robot.config.half_sitting()
    return np.array([angles.get(n, 0.0) for n in robot.joint_names])


def frame_placements(robot: Robot, q: np.ndarray, frames: list[int]
                     ) -> tuple[np.ndarray, np.ndarray]:
    """World positions (N, F, 3) and rotations (N, F, 3, 3) of the given Pinocchio frames
    (computed on the model of the joints that carry them, robot/reduced.carrying)."""
    q = np.atleast_2d(q)
    part = carrying(robot, tuple(frames))
    model = part.model
    data = model.createData()
    ids = [part.frame(f, robot.model) for f in frames]
    placements = np.empty((len(q), len(frames), 4, 4))
    for k, qk in enumerate(q[:, part.q_index]):
        pin.forwardKinematics(model, data, qk)
        placements[k] = [pin.updateFramePlacement(model, data, f).homogeneous for f in ids]
    return (np.ascontiguousarray(placements[:, :, :3, 3]),
            np.ascontiguousarray(placements[:, :, :3, :3]))


def com_positions(robot: Robot, q: np.ndarray, part: ReducedModel | None = None
                  ) -> np.ndarray:
    """Whole-body centre of mass (N, 3) in the world frame, computed on ``part`` (a model
    with joints that q holds still locked, robot/reduced.py) or on the full model."""
    q = np.atleast_2d(q)
    if part is not None:
        q = q[:, part.q_index]
    model = robot.model if part is None else part.model
    data = model.createData()
    return np.array([pin.centerOfMass(model, data, qk, False) for qk in q])


def stand(robot: Robot, joints: np.ndarray, yaw: float = 0.0) -> np.ndarray:
    """q of the robot standing with ``joints`` (.pos order): root yawed by ``yaw``, placed so the
    soles' mean is at the world origin's (x, y) and the lower sole is on the ground (z = 0)."""
    q = configuration(robot, np.zeros(3), np.eye(3), joints)[0]
    q[3:7] = [0.0, 0.0, np.sin(0.5 * yaw), np.cos(0.5 * yaw)]
    soles = [leg.sole_frame for leg in robot.legs.values()]
    xyz, _ = frame_placements(robot, q, soles)
    q[:2] -= xyz[0, :, :2].mean(axis=0)
    q[2] -= xyz[0, :, 2].min()
    return q
