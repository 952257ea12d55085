"""Whole-body configurations: root pose and joint angles to Pinocchio q, and kinematic series.

Joint angles are given in the .pos column order of robot.yaml; q follows Pinocchio's
free-flyer convention (see model.py). Every series has a leading time axis N.

The forward kinematics of a series is batched over N with numpy on the model's kinematic
tree (Pinocchio's joint placements, axes and body inertias): world placement of joint j,
oMj = oM(parent j) * jointPlacement_j * R_axis(q_j), one array operation per joint for the
whole series instead of one Pinocchio call per sample. It is Pinocchio's forward kinematics
to rounding (about 1e-15 m).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from .model import Robot

REVOLUTE_AXES = {"JointModelRX": 0, "JointModelRY": 1, "JointModelRZ": 2}
"""The revolute joints of the batched kinematics, by the axis (x, y, z) of their own frame."""
IDENTITY = np.eye(3)


@dataclass(frozen=True, eq=False)
class KinematicTree:
    """A Pinocchio model's joint tree as arrays, for joints j = 1 ... J - 1 (joint 1 the
    free-flyer root; index 0 is the universe): the parent joint (J,), the joint placement in
    the parent joint's frame (rotation (J, 3, 3), translation (J, 3), m), the axis of each
    revolute joint (J,), 0/1/2 for x/y/z, its index in q (J,), and the body each joint
    carries: mass (J,), kg, and centre of mass in the joint's frame (J, 3), m."""

    parent: tuple[int, ...]
    placement_rot: np.ndarray
    placement_xyz: np.ndarray
    axis: tuple[int, ...]
    idx_q: tuple[int, ...]
    mass: np.ndarray
    lever: np.ndarray

    def subtree(self, joint: int) -> tuple[int, ...]:
        """``joint`` and every joint it carries."""
        out = [joint]
        for j in range(joint + 1, len(self.parent)):
            if self.parent[j] in out:
                out.append(j)
        return tuple(out)


@functools.lru_cache(maxsize=8)
def kinematic_tree(robot: Robot) -> KinematicTree:
    """The kinematic tree of ``robot``'s model (a Robot is immutable, so the tree is made
    once per robot); InputError for a joint other than the free-flyer root or a revolute
    joint about an axis of its frame."""
    model = robot.model
    kinds = [joint.shortname() for joint in model.joints]
    for j in range(2, model.njoints):
        if kinds[j] not in REVOLUTE_AXES:
            raise InputError(robot.config.urdf_path, model.names[j],
                             "a revolute joint about the x, y or z axis of its frame", kinds[j])
    return KinematicTree(
        parent=tuple(model.parents), idx_q=tuple(joint.idx_q for joint in model.joints),
        placement_rot=np.array([m.rotation for m in model.jointPlacements]),
        placement_xyz=np.array([m.translation for m in model.jointPlacements]),
        axis=tuple(REVOLUTE_AXES.get(kind, -1) for kind in kinds),
        mass=np.array([inertia.mass for inertia in model.inertias]),
        lever=np.array([inertia.lever for inertia in model.inertias]))


def joint_placements(robot: Robot, q: np.ndarray, joints
                     ) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """World rotations (3, 3, N) and positions (3, N) of the model's ``joints`` (ids) and of
    the joints between them and the root, by joint id, at the configurations q (N, nq).

    Components first, the time axis last (``rot[i, j]`` is the series of element (i, j)), so
    that every component is one contiguous array (the batched products below are then a few
    array operations each)."""
    tree = kinematic_tree(robot)
    needed = set()
    for j in joints:
        while j > 0 and j not in needed:
            needed.add(j)
            j = tree.parent[j]
    out = {}
    for j in sorted(needed):
        rot_in, xyz_in, i = tree.placement_rot[j], tree.placement_xyz[j], tree.idx_q[j]
        if j == 1:
            root = matrix_from_quaternion(q[:, i + 3:i + 7]).transpose(1, 2, 0)
            out[j] = (np.tensordot(rot_in, root, 1), rot_in @ q[:, i:i + 3].T + xyz_in[:, None])
            continue
        parent_rot, parent_xyz = out[tree.parent[j]]
        rot = times_matrix(parent_rot, rot_in)
        a, b = (tree.axis[j] + 1) % 3, (tree.axis[j] + 2) % 3
        c, s = np.cos(q[:, i]), np.sin(q[:, i])
        col_a, col_b = rot[:, a], rot[:, b]
        rot[:, a], rot[:, b] = c * col_a + s * col_b, c * col_b - s * col_a
        out[j] = (rot, parent_xyz + rotate(parent_rot, xyz_in))
    return out


def rotate(rot: np.ndarray, vector: np.ndarray) -> np.ndarray:
    """rot @ vector (3, N) for rotations (3, 3, N) and a vector (3,) or (3, N)."""
    return rot[:, 0] * vector[0] + rot[:, 1] * vector[1] + rot[:, 2] * vector[2]


def times_matrix(rot: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """rot @ matrix (3, 3, N), a new array, for rotations (3, 3, N) and one matrix (3, 3)."""
    if np.array_equal(matrix, IDENTITY):
        return rot.copy()
    return np.stack([rotate(rot, matrix[:, k]) for k in range(3)], axis=1)


def mass_moment(robot: Robot, q: np.ndarray, joints) -> np.ndarray:
    """sum_j m_j c_j (N, 3), kg m: the first mass moment, world frame, of the bodies that the
    model's ``joints`` (ids) carry, at the configurations q (N, nq)."""
    tree = kinematic_tree(robot)
    placed = joint_placements(robot, q, joints)
    return sum(tree.mass[j] * (placed[j][1] + rotate(placed[j][0], tree.lever[j]))
               for j in joints).T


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
    """World positions (N, F, 3) and rotations (N, F, 3, 3) of the given Pinocchio frames:
    oMf = oM(parent joint) * frame placement."""
    q = np.atleast_2d(q)
    frames = [robot.model.frames[f] for f in frames]
    placed = joint_placements(robot, q, [f.parentJoint for f in frames])
    xyz = np.empty((len(q), len(frames), 3))
    rot = np.empty((len(q), len(frames), 3, 3))
    for j, frame in enumerate(frames):
        joint_rot, joint_xyz = placed[frame.parentJoint]
        rot[:, j] = times_matrix(joint_rot, frame.placement.rotation).transpose(2, 0, 1)
        xyz[:, j] = (joint_xyz + rotate(joint_rot, frame.placement.translation)).T
    return xyz, rot


def com_positions(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Whole-body centre of mass (N, 3) in the world frame."""
    q = np.atleast_2d(q)
    return mass_moment(robot, q, range(1, robot.model.njoints)) / robot.mass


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
