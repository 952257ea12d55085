"""The legs' collision volumes: the URDF's <collision> shapes of each leg from the thigh down,
as the simulation takes them (a mesh by its convex hull), and the boxes that bound them at
any joint angles from the placements the planner already has (robot/geometry.py).

The segments of robot/geometry.py are outlines and centre lines: two legs whose outlines keep
apart may still touch with their volumes (TALOS's thighs, 12 mm apart standing, 116 mm
between their centre lines). Each volume is bound by what its link shares with a placed
frame or segment, measured once at zero joint angles:

- a volume on the shank (the knee's link) or the foot (the last joint's) is rigid with the
  shank or sole frame: the corners of its box in that frame;
- a volume on a link between the ankle joints lies within a radius of the last joint's point,
  which is fixed in the sole frame;
- a volume on the thigh (the link the knee turns) is rigid with the knee joint's frame
  turned back by the knee angle: the shank frame's pose and the knee angle place it.
"""

from __future__ import annotations

from dataclasses import dataclass

import coal
import numpy as np
import pinocchio as pin

from ..config import packages
from ..errors import InputError
from .geometry import SIDES, Segments
from .model import Robot

EDGE_TEST_BELOW = 0.05
"""m: two boxes whose faces' axes keep them further apart than this are not tested on the
axes across their edges (a separation is a lower bound whatever the axis; the planner asks
for a few mm)."""
CACHED = 8
"""Robot descriptions whose leg volumes ``leg_volumes`` keeps."""
_BUILT: dict[tuple, LegVolumes] = {}
THIGH = 4
"""The frame index of a thigh volume: after the four of ``Segments.frame_xyz`` (shank frames
right and left, sole frames right and left), the thigh frames right and left."""


@dataclass(frozen=True, eq=False)
class LegVolumes:
    """The leg volumes of a robot: ``geometry`` (Pinocchio's GeometryModel of the URDF's
    collision shapes, meshes as convex hulls) with a collision pair for every right-leg
    volume against every left-leg one (``pair``); per side the geometry objects, their URDF
    links and how each is bound: ``frame`` (index into ``Segments.frame_xyz``, THIGH + side
    for a thigh volume), ``corners`` (O, 8, 3) in that frame (a point volume: its point,
    eight times) and ``radius`` (O,) m around the corners (a box volume: 0); per side the
    knee: its q index, its axis (3,) in its joint frame and the shank frame's placement in
    that joint frame ``shank_in_knee``."""

    geometry: pin.GeometryModel
    objects: dict[str, np.ndarray]
    links: dict[str, tuple[str, ...]]
    frame: dict[str, np.ndarray]
    corners: dict[str, np.ndarray]
    radius: dict[str, np.ndarray]
    knee_q: dict[str, int]
    knee_axis: dict[str, np.ndarray]
    shank_in_knee: dict[str, pin.SE3]

    def pair(self, right: int, left: int) -> int:
        """The collision pair of the ``right``-th right-leg and ``left``-th left-leg volume."""
        return int(right * len(self.objects["left"]) + left)

    def boxes(self, frames: tuple[np.ndarray, np.ndarray], side: str
              ) -> tuple[np.ndarray, np.ndarray]:
        """The centres and half extents (N, O, 3) of world-aligned boxes that hold the volumes
        of leg ``side`` with their frames at ``frames`` (``LegVolumes.frames``), world
        frame: each volume's box in its frame, turned (|R| times its half extents)."""
        frame, corners, radius = self.frame[side], self.corners[side], self.radius[side]
        xyz, rot = frames[0][:, frame], frames[1][:, frame]
        low, high = corners.min(axis=1), corners.max(axis=1)
        centre = np.matmul(rot, (0.5 * (low + high))[..., None])[..., 0] + xyz
        half = np.matmul(np.abs(rot), (0.5 * (high - low))[..., None])[..., 0]
        return centre, half + radius[:, None]

    def separations(self, frames: tuple[np.ndarray, np.ndarray], k: np.ndarray,
                    right: np.ndarray, left: np.ndarray) -> np.ndarray:
        """Lower bounds (P,) m of the distance between the ``right``-th right-leg and the
        ``left``-th left-leg volume at the samples ``k`` (P,), their frames at ``frames``
        (``LegVolumes.frames``): the largest gap between the two volumes' boxes
        (oriented with their frames, grown by their radii) projected on the separating-axis
        candidates of two boxes (each box's three axes and their nine cross products)."""
        xyz, rot = frames
        boxes = []
        for side, index in (("right", right), ("left", left)):
            corners = self.corners[side]
            low, high = corners.min(axis=1)[index], corners.max(axis=1)[index]
            frame = self.frame[side][index]
            axes = rot[k, frame]
            centre = np.matmul(axes, (0.5 * (low + high))[:, :, None])[:, :, 0] + xyz[k, frame]
            boxes.append((centre, axes, 0.5 * (high - low), self.radius[side][index]))
        (c_a, r_a, e_a, s_a), (c_b, r_b, e_b, s_b) = boxes
        apart = c_b - c_a
        gap = _projected_gap(apart, np.concatenate([r_a, r_b], 2), r_a, e_a, r_b, e_b) - s_a - s_b
        open_ = np.flatnonzero(gap < EDGE_TEST_BELOW)
        r_a, r_b = r_a[open_], r_b[open_]
        crossed = np.cross(r_a[:, :, :, None], r_b[:, :, None, :], axis=1).reshape(-1, 3, 9)
        length = np.linalg.norm(crossed, axis=1, keepdims=True)
        edges = crossed / np.where(length > 1e-9, length, np.inf)
        gap[open_] = np.maximum(gap[open_], _projected_gap(
            apart[open_], edges, r_a, e_a[open_], r_b, e_b[open_]) - s_a[open_] - s_b[open_])
        return gap

    def frames(self, segments: Segments, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The poses (N, 6, 3), (N, 6, 3, 3) of the frames of ``frame``, world frame."""
        xyz, rot = self.thigh_frames(segments, q)
        return (np.concatenate([segments.frame_xyz, xyz], 1),
                np.concatenate([segments.frame_rot, rot], 1))

    def thigh_frames(self, segments: Segments, q: np.ndarray
                     ) -> tuple[np.ndarray, np.ndarray]:
        """The poses (N, 2, 3), (N, 2, 3, 3) of the frames the thighs' volumes are rigid
        with, right then left: the knee joint's frame, turned back about its axis by the
        knee angle; from the shank frames' poses."""
        xyz, rot = [], []
        for s, side in enumerate(SIDES):
            placement = self.shank_in_knee[side]
            knee_rot = segments.frame_rot[:, s] @ placement.rotation.T
            xyz.append(segments.frame_xyz[:, s] - knee_rot @ placement.translation)
            rot.append(knee_rot @ _turn(self.knee_axis[side], -q[:, self.knee_q[side]]))
        return np.stack(xyz, 1), np.stack(rot, 1)


def _projected_gap(apart: np.ndarray, axes: np.ndarray, rot_a: np.ndarray, half_a: np.ndarray,
                   rot_b: np.ndarray, half_b: np.ndarray) -> np.ndarray:
    """The largest gap (P,) m between two sets of boxes (centres ``apart`` (P, 3) from the
    first to the second; axes ``rot`` (P, 3, 3) as columns, half extents ``half`` (P, 3)),
    projected on each of the unit ``axes`` (P, 3, A): |apart . u| less each box's half
    width along u, sum_i half_i |axis_i . u|."""
    along = np.abs(np.matmul(apart[:, None], axes))[:, 0]
    width_a = np.matmul(half_a[:, None], np.abs(np.matmul(rot_a.transpose(0, 2, 1), axes)))
    width_b = np.matmul(half_b[:, None], np.abs(np.matmul(rot_b.transpose(0, 2, 1), axes)))
    return (along - width_a[:, 0] - width_b[:, 0]).max(axis=1)


def _turn(axis: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rotations (N, 3, 3) about the unit ``axis`` by ``angle`` (N,) rad (Rodrigues)."""
    cross = np.array([[0.0, -axis[2], axis[1]], [axis[2], 0.0, -axis[0]],
                      [-axis[1], axis[0], 0.0]])
    c, s = np.cos(angle)[:, None, None], np.sin(angle)[:, None, None]
    return c * np.eye(3) + s * cross + (1.0 - c) * np.outer(axis, axis)


def leg_volumes(robot: Robot) -> LegVolumes:
    """The leg volumes of ``robot``, read from its URDF once per robot description: the
    same robot.yaml and URDF file (size, time) loaded again give the same volumes (the last
    CACHED descriptions are kept)."""
    stat = robot.config.urdf_path.stat()
    key = (robot.config, stat.st_size, stat.st_mtime_ns)
    if key not in _BUILT:
        if len(_BUILT) >= CACHED:
            del _BUILT[next(iter(_BUILT))]
        _BUILT[key] = _build(robot)
    return _BUILT[key]


def _build(robot: Robot) -> LegVolumes:
    """The leg volumes of ``robot``, from its URDF."""
    model, urdf = robot.model, robot.config.urdf_path
    dirs = [str(urdf.parent)] + [str(f) for f in packages.share_folders()]
    try:
        geometry = pin.buildGeomFromUrdf(model, str(urdf), pin.GeometryType.COLLISION,
                                         package_dirs=dirs)
    except (RuntimeError, ValueError) as exc:
        raise InputError(urdf, "collision", "collision shapes Pinocchio can load",
                         str(exc)) from None
    data = model.createData()
    q = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q)
    placements = pin.GeometryData(geometry)
    pin.updateGeometryPlacements(model, data, geometry, placements)
    fields = {"objects": {}, "links": {}, "frame": {}, "corners": {}, "radius": {},
              "knee_q": {}, "knee_axis": {}, "shank_in_knee": {}}
    for s, side in enumerate(SIDES):
        knee = model.getJointId(robot.config.leg(side).joint("knee"))
        fields["knee_q"][side] = model.joints[knee].idx_q
        fields["knee_axis"][side] = _knee_axis(model.joints[knee])
        fields["shank_in_knee"][side] = data.oMi[knee].actInv(
            data.oMf[robot.legs[side].shank_frame])
        bound = [_bound(robot, data, s, index, obj, placements.oMg[index])
                 for index, obj in enumerate(geometry.geometryObjects)]
        bound = [b for b in bound if b is not None]
        if not bound:
            raise InputError(urdf, f"{side} leg", "collision shapes on the leg's links", "none")
        fields["objects"][side] = np.array([b[0] for b in bound], dtype=int)
        fields["links"][side] = tuple(model.frames[geometry.geometryObjects[b[0]].parentFrame]
                                      .name for b in bound)
        fields["frame"][side] = np.array([b[1] for b in bound], dtype=int)
        fields["corners"][side] = np.array([b[2] for b in bound])
        fields["radius"][side] = np.array([b[3] for b in bound])
    for obj in geometry.geometryObjects:
        if isinstance(obj.geometry, coal.BVHModelBase):
            obj.geometry.buildConvexRepresentation(False)
            obj.geometry = obj.geometry.convex
    for right in fields["objects"]["right"]:
        for left in fields["objects"]["left"]:
            geometry.addCollisionPair(pin.CollisionPair(int(right), int(left)))
    return LegVolumes(geometry=geometry, **fields)


def _bound(robot: Robot, data: pin.Data, s: int, index: int,
           obj: pin.GeometryObject, placement: pin.SE3):
    """(object, frame, corners, radius) of the geometry object ``index`` when it lies on leg
    ``SIDES[s]`` from the thigh down (module docstring), else None; the robot at zero
    joint angles."""
    model, leg = robot.model, robot.config.leg(SIDES[s])
    chain = sorted(model.getJointId(name) for name in leg.joints)
    knee = model.getJointId(leg.joint("knee"))
    at = chain.index(knee)
    if obj.parentJoint not in chain[at - 1:]:
        return None
    corners = _corners(obj, placement)
    frames = robot.legs[SIDES[s]]
    if obj.parentJoint == chain[at - 1]:
        return index, THIGH + s, _local(data.oMi[knee], corners), 0.0
    if obj.parentJoint == knee:
        return index, s, _local(data.oMf[frames.shank_frame], corners), 0.0
    sole = data.oMf[frames.sole_frame]
    if obj.parentJoint == chain[-1]:
        return index, 2 + s, _local(sole, corners), 0.0
    point = data.oMi[chain[-1]].translation
    return (index, 2 + s, np.tile(_local(sole, point[None]), (8, 1)),
            float(np.linalg.norm(corners - point, axis=1).max()))


def _knee_axis(joint: pin.JointModel) -> np.ndarray:
    """The unit axis (3,) of the revolute knee ``joint`` in its own frame."""
    name = joint.shortname()
    if name in ("JointModelRX", "JointModelRY", "JointModelRZ"):
        return np.eye(3)["XYZ".index(name[-1])]
    axis = np.asarray(joint.extract().axis, dtype=float)
    return axis / np.linalg.norm(axis)


def _local(frame: pin.SE3, points: np.ndarray) -> np.ndarray:
    """World ``points`` (P, 3) in ``frame``'s coordinates."""
    return (points - frame.translation) @ frame.rotation


def _corners(obj: pin.GeometryObject, placement: pin.SE3) -> np.ndarray:
    """The corners (8, 3) of the box bounding the object's shape in its own frame, placed in
    the world frame."""
    shape = obj.geometry
    shape.computeLocalAABB()
    low, high = np.asarray(shape.aabb_local.min_), np.asarray(shape.aabb_local.max_)
    local = np.array([[(low, high)[i >> k & 1][k] for k in range(3)] for i in range(8)])
    return local @ placement.rotation.T + placement.translation
