"""The legs against each other: how close the right leg's bodies come to the left leg's.

Each leg is the set of line segments of ``robot.geometry.leg_and_sole_segments``: the sole
rectangle's four edges, the shank's leg layout (the front and rear outlines l_1 ... l_7 of the
paper's Fig. 2, in the shank's sagittal plane) and the thigh (hip centre to knee axis). The
clearance between the legs is the smallest distance between a segment of the right leg and
one of the left leg, over every sample of the motion. Two soles that overlap on the ground
have crossing edges (two congruent rectangles cannot hold one another strictly), so the edge
distances also decide the overlap of the soles.

The segments are outlines and centre lines, not the bodies' surfaces: ``leg_volume_clearance``
measures the URDF's collision shapes of the legs (robot/leg_volumes.py), as the verification's
self-collision check does, where the segments' bounds let two of them come close.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..config.robot_config import Sole
from ..errors import InfeasibleError, InputError
from ..robot import Robot
from ..robot.geometry import SegmentId, Segments
from ..robot.leg_volumes import leg_volumes

CEILING_STRIDE = 10
"""The mid-point distances that bound the legs' clearance from above are taken on every this
many samples (any pairs give a bound; these are a tenth of the work and near the minimum)."""
GAP_SLACK = 1e-9
"""m added to the upper bound against which the extents' gaps are tested: a gap and a distance
computed for the same pair may round apart (two soles side by side are as far apart as their
gap)."""
LEG_VOLUME_CLEARANCE = 0.005
"""m the legs' collision volumes keep between them (chosen: the simulation's convex shapes
come 2 mm nearer to each other than coal's hulls of the same meshes, its collision margin;
TALOS's thighs, planned 7.7 mm apart, came within 5.8 mm in simulation)."""
PARALLEL = 1e-12
"""Relative size of |d1 x d2|^2 against |d1|^2 |d2|^2 below which two segments are taken as
parallel (any closest pair then lies at an end point of one of them)."""


def _dot(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...i->...", u, v)


def segment_distances(start_a: np.ndarray, end_a: np.ndarray, start_b: np.ndarray,
                      end_b: np.ndarray) -> np.ndarray:
    """Distance (...) between the segments (start_a, end_a) and (start_b, end_b), end points
    (..., 3) broadcast together, m; every segment of positive length.

    The closest points p_a(s) = start_a + s d_a and p_b(t) = start_b + t d_b, s, t in [0, 1],
    minimise |p_a(s) - p_b(t)|^2 (Ericson, Real-Time Collision Detection, sec. 5.1.9): s of
    the lines' closest pair clamped to [0, 1] (0 for parallel segments), t of the closest
    point of segment b to p_a(s), and where t had to be clamped, s again for that end of b.
    """
    d_a, d_b, r = end_a - start_a, end_b - start_b, start_a - start_b
    a, e, b = _dot(d_a, d_a), _dot(d_b, d_b), _dot(d_a, d_b)
    c, f = _dot(d_a, r), _dot(d_b, r)
    denominator = a * e - b * b
    skew = denominator > PARALLEL * a * e
    s = np.where(skew, np.clip((b * f - c * e) / np.where(skew, denominator, 1.0), 0.0, 1.0),
                 0.0)
    t = (b * s + f) / e
    s = np.where(t < 0.0, np.clip(-c / a, 0.0, 1.0),
                 np.where(t > 1.0, np.clip((b - c) / a, 0.0, 1.0), s))
    t = np.clip(t, 0.0, 1.0)
    return np.linalg.norm(start_a + s[..., None] * d_a - start_b - t[..., None] * d_b, axis=-1)


@dataclass(frozen=True)
class LegClearance:
    """The smallest distance (m) between the legs, the two segments and the time (s)."""

    distance: float
    right: SegmentId
    left: SegmentId
    time: float

    @property
    def where(self) -> str:
        """The two segments and the time, e.g. "right sole inner edge to left sole heel at
        t = 11.650 s"."""
        return f"{self.right.label} to {self.left.label} at t = {self.time:.3f} s"


def leg_clearance(segments: Segments, times: np.ndarray) -> LegClearance:
    """The smallest distance between a right-leg and a left-leg segment of ``segments``
    (N samples at ``times`` (N,) s), world frame.

    Bounds first: the distance between the mid-points of any pair (on every CEILING_STRIDE-th
    sample) bounds the smallest distance from above; a pair's distance is at least the gap
    between the two segments' extents along the world y axis (the legs stand side by side
    along it), and at least |m_a - m_b| - h_a - h_b (m the mid-points, h the half lengths).
    Only the pairs whose lower bounds are within the smallest upper bound can hold the
    minimum; those get their exact distance, the others cannot hold it.
    """
    right = np.flatnonzero(segments.of_side("right"))
    left = np.flatnonzero(segments.of_side("left"))
    start, end = segments.start, segments.end
    middle = 0.5 * (start + end)
    sparse = middle[::CEILING_STRIDE]
    ceiling = np.linalg.norm(sparse[:, right, None] - sparse[:, None, left], axis=-1).min()
    low, high = np.minimum(start[..., 1], end[..., 1]), np.maximum(start[..., 1], end[..., 1])
    gap_y = np.maximum(low[:, None, left] - high[:, right, None],
                       low[:, right, None] - high[:, None, left])
    k, i, j = np.nonzero(gap_y <= ceiling + GAP_SLACK)
    a, b = right[i], left[j]
    apart = np.linalg.norm(middle[k, a] - middle[k, b], axis=-1)
    lower = (apart - 0.5 * np.linalg.norm(end[k, a] - start[k, a], axis=-1)
             - 0.5 * np.linalg.norm(end[k, b] - start[k, b], axis=-1))
    near = lower <= min(ceiling, apart.min())
    k, a, b = k[near], a[near], b[near]
    exact = segment_distances(start[k, a], end[k, a], start[k, b], end[k, b])
    best = int(np.argmin(exact))
    return LegClearance(float(exact[best]), segments.ids[a[best]], segments.ids[b[best]],
                        float(times[k[best]]))


def check_leg_clearance(clearance: LegClearance, minimum: float) -> None:
    """InfeasibleError when the legs come closer than ``minimum`` (m)."""
    if clearance.distance < minimum:
        raise InfeasibleError(
            f"the {clearance.right.label} comes within {1000 * clearance.distance:.1f} mm of "
            f"the {clearance.left.label} at t = {clearance.time:.3f} s (the legs must keep "
            f"{1000 * minimum:.1f} mm apart, margins.leg_clearance)", bound="leg clearance",
            joint=f"{clearance.right.label} / {clearance.left.label}")


def check_stance_width(sole: Sole, step_width: float, minimum: float, source: object) -> None:
    """InputError naming ``source`` (the profile) when the feet standing side by side
    ``step_width`` apart (m, between the sole frames) keep less than ``minimum`` (m) between
    their soles: such a profile cannot be walked by a robot with this sole, whatever the
    obstacle."""
    if step_width - sole.width < minimum:
        raise InputError(source, "walking.step_width",
                         f"at least {sole.width + minimum:.3f} m: the robot's soles are "
                         f"{sole.width:.3f} m wide and, side by side, must keep "
                         f"margins.leg_clearance ({minimum:.3f} m) between them", step_width)


@dataclass(frozen=True)
class VolumeClearance:
    """The smallest distance (m) between a right-leg and a left-leg collision volume, their
    URDF links and the time (s)."""

    distance: float
    right: str
    left: str
    time: float


def leg_volume_clearance(robot: Robot, q: np.ndarray, segments: Segments, times: np.ndarray,
                         within: float) -> VolumeClearance | None:
    """The smallest distance between the legs' collision volumes at configurations q (N, nq)
    (``segments``: ``leg_and_sole_segments`` of q; ``times`` (N,) s) among the pairs that
    may come within ``within`` (m) of each other; None when no pair can.

    Each volume lies inside a box placed with the leg, so two volumes are at least as far
    apart as their boxes: first those boxes' world-aligned bounds (``LegVolumes.boxes``),
    then, for the pairs these let come within ``within``, the boxes themselves
    (``LegVolumes.separations``); only the samples and pairs whose boxes come within
    ``within`` are measured (coal, the shapes' convex hulls)."""
    volumes = leg_volumes(robot)
    frames = volumes.frames(segments, q)
    centre_r, half_r = volumes.boxes(frames, "right")
    centre_l, half_l = volumes.boxes(frames, "left")
    gap = np.maximum(0.0, np.abs(centre_l[:, None] - centre_r[:, :, None]) - half_l[:, None]
                     - half_r[:, :, None])
    k, i, j = np.nonzero(np.einsum("...i,...i->...", gap, gap) < within * within)
    near = volumes.separations(frames, k, i, j) < within
    k, i, j = k[near], i[near], j[near]
    if not len(k):
        return None
    geometry, data = volumes.geometry, robot.model.createData()
    placements = geometry.createData()
    distance = np.empty(len(k))
    for sample in np.unique(k):
        pin.forwardKinematics(robot.model, data, q[sample])
        pin.updateGeometryPlacements(robot.model, data, geometry, placements)
        for n in np.flatnonzero(k == sample):
            distance[n] = pin.computeDistance(geometry, placements,
                                              volumes.pair(i[n], j[n])).min_distance
    best = int(np.argmin(distance))
    return VolumeClearance(float(distance[best]), volumes.links["right"][i[best]],
                           volumes.links["left"][j[best]], float(times[k[best]]))


def check_leg_volumes(clearance: VolumeClearance | None, minimum: float) -> None:
    """InfeasibleError when two legs' collision volumes come closer than ``minimum`` (m)."""
    if clearance is not None and clearance.distance < minimum:
        raise InfeasibleError(
            f"the {clearance.right} comes within {1000 * clearance.distance:.1f} mm of the "
            f"{clearance.left} at t = {clearance.time:.3f} s (the legs' collision volumes "
            f"must keep {1000 * minimum:.1f} mm apart)", bound="leg clearance",
            joint=f"{clearance.right} / {clearance.left}")
