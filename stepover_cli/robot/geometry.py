"""The robot's geometry placed in the world: rotations, leg-layout segments, thighs, soles.

One module for every placement of the robot's bodies: the leg layout of the shanks (the
front and rear polylines l_1 ... l_7 of the paper's Fig. 2, eq. (4) up to its last factor),
the thighs (hip centre to knee axis), the sole rectangles and their edges, and the rotations
that place them (the 2D yaw rotation of the ground plane, roll-pitch-yaw matrices).

Frames: a "sole pose" is the sole frame's origin (the sole point right beneath the ankle) and
rotation in the world frame; the shank frame has its origin on the knee axis; every result is
in the world frame unless its name says otherwise. Arrays carry a leading time axis N.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..config.robot_config import LegLayout, Sole
from .model import Robot
from .posture import frame_placements, root_rotation

SIDES = ("right", "left")
"""The legs, in the order of every per-side axis below."""

SOLE_EDGES = {"right": ("outer edge", "toe", "inner edge", "heel"),
              "left": ("inner edge", "toe", "outer edge", "heel")}
"""Names of the sole rectangle's edges, in the order of ``Sole.corners`` (from the heel
corner on the sole frame's -y side, counter-clockwise)."""
SOLE_CORNERS = {"right": ("outer heel", "outer toe", "inner toe", "inner heel"),
                "left": ("inner heel", "inner toe", "outer toe", "outer heel")}
"""Names of the sole rectangle's corners, in the order of ``Sole.corners``: edge i of
``SOLE_EDGES`` runs from corner i to corner i + 1."""


def yaw_rotation(yaw) -> np.ndarray:
    """R(yaw) (..., 2, 2) of the ground plane: [[cos, -sin], [sin, cos]]."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def rotate_xy(xy, yaw) -> np.ndarray:
    """R(yaw) xy: points or vectors (..., 2) of the ground plane turned by ``yaw`` (rad)
    about the vertical axis, written out per component (``yaw_rotation(yaw) @ xy`` to the
    last bit or two: a matrix product may round differently)."""
    xy = np.asarray(xy, dtype=float)
    c, s = np.cos(yaw), np.sin(yaw)
    return np.stack([c * xy[..., 0] - s * xy[..., 1], s * xy[..., 0] + c * xy[..., 1]], -1)


def heading(yaw) -> np.ndarray:
    """The unit vector (..., 2) of direction ``yaw``: R(yaw) e_x."""
    return rotate_xy(np.array([1.0, 0.0]), yaw)


AXIS_PLANES = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}
"""The plane (i, j) a rotation about each axis turns, from axis i towards axis j."""


def rotation_about(axis: str, angle) -> np.ndarray:
    """Rx, Ry or Rz (..., 3, 3) of an array of angles (rad).

    Pinocchio has no batch form of its rotations (``pin.rpy.rpyToMatrix`` takes one angle
    triple); this writes the elementary rotation out per element, so that a product of them
    is bit for bit the same on every call (Pinocchio's quaternion product agrees to 4e-16).
    """
    angle = np.asarray(angle, dtype=float)
    i, j = AXIS_PLANES[axis]
    c, s = np.cos(angle), np.sin(angle)
    out = np.zeros(angle.shape + (3, 3))
    out[..., 3 - i - j, 3 - i - j] = 1.0
    out[..., i, i], out[..., i, j], out[..., j, i], out[..., j, j] = c, -s, s, c
    return out


def turned_about(rot: np.ndarray, axis: str, angle) -> np.ndarray:
    """rot @ R_axis(angle) (..., 3, 3): frames ``rot`` turned about their own ``axis`` by
    ``angle`` (rad). The product with an elementary rotation mixes two columns only,
    c_i' = c_i cos + c_j sin and c_j' = c_j cos - c_i sin, written out as such (a batched
    3 x 3 matrix product costs several times more)."""
    angle = np.asarray(angle, dtype=float)[..., None]
    i, j = AXIS_PLANES[axis]
    c, s = np.cos(angle), np.sin(angle)
    out = rot.copy()
    out[..., i] = rot[..., i] * c + rot[..., j] * s
    out[..., j] = rot[..., j] * c - rot[..., i] * s
    return out


def rpy_to_matrix(rpy: np.ndarray) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) (N, 3, 3) for rows (roll, pitch, yaw) (N, 3), rad:
    ``pin.rpy.rpyToMatrix`` over a time series (see ``rotation_about``)."""
    rpy = np.atleast_2d(rpy)
    return (rotation_about("z", rpy[:, 2]) @ rotation_about("y", rpy[:, 1])
            @ rotation_about("x", rpy[:, 0]))


def sole_rotation(pitch, yaw) -> np.ndarray:
    """Rotations (..., 3, 3) of feet pitched about their y axis and yawed: Rz(yaw) Ry(pitch)."""
    return rotation_about("z", yaw) @ rotation_about("y", pitch)


def points_in_world(xyz: np.ndarray, rot: np.ndarray, points_local: np.ndarray) -> np.ndarray:
    """Points (P, 3) of a body frame at poses ``xyz`` (..., 3), ``rot`` (..., 3, 3) in the
    world frame: (..., P, 3)."""
    return np.einsum("...ij,pj->...pi", rot, points_local) + np.asarray(xyz)[..., None, :]


def sole_corners_in_world(sole: Sole, sole_xyz: np.ndarray, sole_rot: np.ndarray) -> np.ndarray:
    """The sole rectangle's corners (..., 4, 3) at sole poses (..., 3), (..., 3, 3), in the
    order of ``Sole.corners``."""
    return points_in_world(sole_xyz, sole_rot, sole.corners())


def sole_corners_xy(sole: Sole, sole_xy, yaw: float) -> np.ndarray:
    """The corners (4, 2) of a flat sole on the ground at the foothold ``sole_xy`` (the point
    beneath the ankle) with yaw ``yaw``, world frame."""
    return rotate_xy(sole.corners()[:, :2], yaw) + np.asarray(sole_xy, dtype=float)


def sole_heel_and_toe(sole: Sole, sole_xyz: np.ndarray, sole_rot: np.ndarray
                      ) -> tuple[np.ndarray, np.ndarray]:
    """The middle of the heel edge and of the toe edge (..., 3) at sole poses: d_ah^X behind
    and d_at^X ahead of the point beneath the ankle along the sole's x axis."""
    ends = np.array([[-sole.heel_to_ankle, 0.0, 0.0], [sole.ankle_to_tip, 0.0, 0.0]])
    points = points_in_world(sole_xyz, sole_rot, ends)
    return points[..., 0, :], points[..., 1, :]


@dataclass(frozen=True)
class SegmentId:
    """Which body a segment belongs to: the leg's ``side``, the ``part`` ("shin" and "calf":
    the front and rear leg-layout polylines of the shank; "thigh"; "sole": an edge of the sole
    rectangle) and its ``index`` along the part (1-based; 1 for a thigh; sole edges 1..4 in
    the order of ``SOLE_EDGES``)."""

    side: str
    part: str
    index: int

    @property
    def label(self) -> str:
        """The name in messages and plan.json: "right shin 1", "left thigh", "right sole toe"."""
        if self.part == "thigh":
            return f"{self.side} thigh"
        if self.part == "sole":
            return f"{self.side} sole {SOLE_EDGES[self.side][self.index - 1]}"
        return f"{self.side} {self.part} {self.index}"


@dataclass(frozen=True, eq=False)
class Segments:
    """Line segments of the robot's bodies at N samples: ``start`` and ``end`` (N, S, 3) in
    the world frame and the identity of each of the S segments. ``leg_and_sole_segments``
    also keeps the poses of the frames that placed them, ``frame_xyz`` (N, 4, 3) and
    ``frame_rot`` (N, 4, 3, 3): the shank frames and the sole frames, right then left (None
    on Segments combined or selected)."""

    start: np.ndarray
    end: np.ndarray
    ids: tuple[SegmentId, ...]
    frame_xyz: np.ndarray | None = None
    frame_rot: np.ndarray | None = None

    def __add__(self, other: Segments) -> Segments:
        return Segments(np.concatenate([self.start, other.start], 1),
                        np.concatenate([self.end, other.end], 1), self.ids + other.ids)

    def __getitem__(self, samples) -> Segments:
        """The same segments at the samples ``samples`` (an index array, slice or mask)."""
        return Segments(self.start[samples], self.end[samples], self.ids)

    def flat(self) -> tuple[np.ndarray, np.ndarray]:
        """Start and end points (N S, 3), sample-major."""
        return self.start.reshape(-1, 3), self.end.reshape(-1, 3)

    def of_parts(self, parts: tuple[str, ...]) -> Segments:
        """The segments of the given parts ("shin", "calf", "thigh", "sole"), in order."""
        keep = [j for j, i in enumerate(self.ids) if i.part in parts]
        return Segments(self.start[:, keep], self.end[:, keep],
                        tuple(self.ids[j] for j in keep))

    def of_side(self, side: str) -> np.ndarray:
        """Mask (S,) of the segments of leg ``side``."""
        return np.array([i.side == side for i in self.ids])


def layout_segments_in_shank(layout: LegLayout) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                         list]:
    """The leg layout's segments in the shank frame (y = 0 plane): its points (P, 3), the
    indices of each segment's start and end point (S,) and (part, index) of each, shin
    first."""
    points, starts, ends, parts = [], [], [], []
    for part, outline in (("shin", layout.shin), ("calf", layout.calf)):
        first = len(points)
        points += [(x, 0.0, z) for x, z in outline]
        for i in range(len(outline) - 1):
            starts.append(first + i)
            ends.append(first + i + 1)
            parts.append((part, i + 1))
    return np.array(points), np.array(starts), np.array(ends), parts


def _placed(points: np.ndarray, starts: np.ndarray, ends: np.ndarray, parts: list,
            xyz: np.ndarray, rot: np.ndarray) -> Segments:
    """Local segments, from the points ``starts`` to the points ``ends`` of ``points``,
    placed by one frame per side (N, 2, 3), (N, 2, 3, 3); each point placed once."""
    placed = points_in_world(xyz, rot, points)
    n = len(xyz)
    ids = tuple(SegmentId(side, part, index) for side in SIDES for part, index in parts)
    return Segments(placed[:, :, starts].reshape(n, -1, 3), placed[:, :, ends].reshape(n, -1, 3),
                    ids)


def shank_segments(robot: Robot, shank_xyz: np.ndarray, shank_rot: np.ndarray) -> Segments:
    """The leg layout of both shanks (eq. (4) up to its last factor: R_{b->w} R_{l->b} l^leg)
    placed by the shank frames' world poses (N, 2, 3), (N, 2, 3, 3), right then left."""
    return _placed(*layout_segments_in_shank(robot.config.leg_layout), shank_xyz, shank_rot)


def sole_segments(sole: Sole, sole_xyz: np.ndarray, sole_rot: np.ndarray) -> Segments:
    """The four edges of both sole rectangles placed by the sole poses (N, 2, 3),
    (N, 2, 3, 3), right then left."""
    corners = sole.corners()
    parts = [("sole", i + 1) for i in range(len(corners))]
    order = np.arange(len(corners))
    return _placed(corners, order, np.roll(order, -1), parts, sole_xyz, sole_rot)


def thigh_segments(robot: Robot, q: np.ndarray, knee_xyz: np.ndarray) -> Segments:
    """Both thighs, hip centre (the hip joints' common point) to the knee axis (the shank
    frame's origin, (N, 2, 3)), for configurations q (N, nq)."""
    root = root_rotation(q)
    hips = np.stack([q[:, :3] + root @ robot.legs[s].hip_joint_offset for s in SIDES], 1)
    return Segments(hips, knee_xyz, tuple(SegmentId(s, "thigh", 1) for s in SIDES))


def leg_segments(robot: Robot, q: np.ndarray) -> Segments:
    """The shanks' leg layout and the thighs at configurations q (N, nq): the shanks are the
    paper's leg layout, the thighs keep the body above the obstacle (section III-A)."""
    xyz, rot = frame_placements(robot, q, [robot.legs[s].shank_frame for s in SIDES])
    return shank_segments(robot, xyz, rot) + thigh_segments(robot, q, xyz)


def leg_and_sole_segments(robot: Robot, q: np.ndarray) -> Segments:
    """The shanks' leg layout, the thighs and the sole edges at configurations q (N, nq), one
    forward kinematics pass for all; the sole edges' start points are the sole corners."""
    legs = [robot.legs[side] for side in SIDES]
    xyz, rot = frame_placements(robot, q, [leg.shank_frame for leg in legs]
                                + [leg.sole_frame for leg in legs])
    both = (shank_segments(robot, xyz[:, :2], rot[:, :2]) + thigh_segments(robot, q, xyz[:, :2])
            + sole_segments(robot.config.sole, xyz[:, 2:], rot[:, 2:]))
    return Segments(both.start, both.end, both.ids, xyz, rot)


def segment_point_distances(start: np.ndarray, end: np.ndarray, points: np.ndarray
                            ) -> np.ndarray:
    """Distance (...) from ``points`` to the segments (start, end), all (..., 3) broadcast
    together, m: to the closest point start + t (end - start), t clamped to [0, 1]."""
    along = end - start
    t = np.einsum("...i,...i->...", points - start, along) / np.maximum(
        np.einsum("...i,...i->...", along, along), 1e-300)
    closest = start + np.clip(t, 0.0, 1.0)[..., None] * along
    return np.linalg.norm(points - closest, axis=-1)
