"""Collision geometry of the double-support feasibility study (paper section III-A).

The leg layout is a set of line segments (the front and rear sides of each lower leg,
points l_1 ... l_7 of the paper's Fig. 2); the obstacle is a rectangular box grown by the
safety margins (S_w, S_h). A leg collides when one of its segments crosses a face of that
safety box, which the paper decides with 2D segment tests on two projections of each face
in the obstacle frame (eqs. (2)-(4)).

Obstacle frame: origin at the centre of the obstacle's footprint on the ground, x along the
crossing direction (the obstacle's width O_w), y along its length, z up. Its pose in the
world frame is a position (x, y) on the ground and a yaw about z.
"""

from __future__ import annotations

from dataclasses import dataclass

import coal
import numpy as np

from ..errors import InputError
from ..robot.geometry import rotation_about

GJK_TOLERANCE = 1e-10
"""m: convergence tolerance of coal's GJK in the segment-to-box distances."""
OBSTACLE = "the obstacle"
"""The source named by an InputError on the obstacle's size or margins."""

_HELPER_AXIS_SWITCH = 0.9
"""|d_x| above which a segment's frame is built from the obstacle y axis instead of x."""


def oriented_area(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Oriented area of the triangle (a, b, c), eq. (2).

    A = x_a (z_b - z_c) + x_b (z_c - z_a) + x_c (z_a - z_b), twice the signed area: positive
    when (a, b, c) turn counter-clockwise in the projection plane.

    Args:
        a, b, c: 2D points, arrays (..., 2) broadcast together; component 0 plays x and
            component 1 plays z, so any two coordinates of a projection may be passed.

    Returns:
        Array (...) of oriented areas (m^2).
    """
    a, b, c = (np.asarray(p, dtype=float) for p in (a, b, c))
    return (
        a[..., 0] * (b[..., 1] - c[..., 1])
        + b[..., 0] * (c[..., 1] - a[..., 1])
        + c[..., 0] * (a[..., 1] - b[..., 1])
    )


def _intervals_overlap(p1: np.ndarray, p2: np.ndarray, q1: np.ndarray, q2: np.ndarray):
    """Whether the bounding boxes of segments (p1, p2) and (q1, q2) overlap, (..., 2) -> (...)."""
    overlap = np.maximum(np.minimum(p1, p2), np.minimum(q1, q2)) <= np.minimum(
        np.maximum(p1, p2), np.maximum(q1, q2)
    )
    return np.all(overlap, axis=-1)


def segments_intersect_2d(
    l1: np.ndarray, l2: np.ndarray, o1: np.ndarray, o2: np.ndarray
) -> np.ndarray:
    """Whether the 2D segments (l1, l2) and (o1, o2) intersect, eq. (3).

    Eq. (3): no intersection iff max(A_{l1,l2,o1} A_{l1,l2,o2}, A_{o1,o2,l1} A_{o1,o2,l2}) > 0,
    with the oriented areas of eq. (2). When all four areas vanish the segments are collinear
    and eq. (3) alone would report an intersection; they then intersect iff their bounding
    intervals overlap. Touching (an end point on the other segment) counts as intersecting,
    the conservative side for collision avoidance.

    Args:
        l1, l2, o1, o2: end points, arrays (..., 2) broadcast together, in one projection plane.

    Returns:
        Bool array (...), True where the segments intersect or touch.
    """
    a_l_o1 = oriented_area(l1, l2, o1)
    a_l_o2 = oriented_area(l1, l2, o2)
    a_o_l1 = oriented_area(o1, o2, l1)
    a_o_l2 = oriented_area(o1, o2, l2)
    separated = np.maximum(a_l_o1 * a_l_o2, a_o_l1 * a_o_l2) > 0.0
    collinear = (a_l_o1 == 0.0) & (a_l_o2 == 0.0) & (a_o_l1 == 0.0) & (a_o_l2 == 0.0)
    overlap = _intervals_overlap(
        *np.broadcast_arrays(*(np.asarray(p, dtype=float) for p in (l1, l2, o1, o2)))
    )
    return np.where(collinear, overlap, ~separated)


@dataclass(frozen=True)
class SafetyBox:
    """The obstacle grown by the safety margins (S_w, S_h), the box the legs must not enter.

    In the obstacle frame it spans x in [-half_width_x, half_width_x] (crossing direction),
    y in [-half_length_y, half_length_y] (along the obstacle) and z in [0, height_z].

    Attributes:
        half_width_x: O_w / 2 + S_w (m).
        half_length_y: L / 2 + S_w (m), the lateral ends grown by the same margin S_w.
        height_z: O_h + S_h (m).
        position_xy: centre of the footprint in the world frame (m).
        yaw: rotation of the obstacle frame about the world z axis (rad).
    """

    half_width_x: float
    half_length_y: float
    height_z: float
    position_xy: tuple[float, float]
    yaw: float

    @property
    def corners_xz(self) -> np.ndarray:
        """Corners o_1 ... o_4 of Fig. 2, (4, 2) in the obstacle frame's x-z section (m).

        o_1 near bottom, o_2 near top, o_3 far top, o_4 far bottom; "near" is the side of
        negative obstacle x, the one a robot walking along +x reaches first.
        """
        w, h = self.half_width_x, self.height_z
        return np.array([[-w, 0.0], [-w, h], [w, h], [w, 0.0]])

    @property
    def rotation_obstacle_to_world(self) -> np.ndarray:
        """R_{o->w} of eq. (4), (3, 3): the yaw of the obstacle about the world z axis."""
        return rotation_about("z", self.yaw)

    @property
    def origin_world(self) -> np.ndarray:
        """Origin of the obstacle frame in the world frame, (3,) on the ground (m)."""
        return np.array([self.position_xy[0], self.position_xy[1], 0.0])


def safety_box(
    obstacle_position_xy: tuple[float, float] | np.ndarray,
    yaw: float,
    height: float,
    width: float,
    length: float,
    margin_height: float,
    margin_width: float,
) -> SafetyBox:
    """The safety box of an obstacle of height O_h, width O_w and length L (section III-A).

    The width (along the crossing direction) and the length are both grown by S_w on each
    side, the height by S_h on top; the paper's margins are (S_w, S_h), the lateral margin
    reuses S_w.

    Args:
        obstacle_position_xy: centre of the footprint in the world frame (m).
        yaw: obstacle yaw about the world z axis (rad).
        height, width, length: O_h, O_w, L (m), positive.
        margin_height, margin_width: S_h, S_w (m), non-negative.

    Raises:
        InputError: a size is not positive or a margin is negative.
    """
    if min(height, width, length) <= 0.0:
        raise InputError(OBSTACLE, "height, width, length", "positive sizes",
                         (height, width, length))
    if min(margin_height, margin_width) < 0.0:
        raise InputError(OBSTACLE, "margins", "safety margins >= 0",
                         (margin_height, margin_width))
    x, y = (float(v) for v in obstacle_position_xy)
    return SafetyBox(
        half_width_x=width / 2.0 + margin_width,
        half_length_y=length / 2.0 + margin_width,
        height_z=height + margin_height,
        position_xy=(x, y),
        yaw=float(yaw),
    )


def to_obstacle_frame(points_world: np.ndarray, box: SafetyBox) -> np.ndarray:
    """Express world points in the obstacle frame, the last step of eq. (4).

    l^obst = R_{o->w}^{-1} (p^world - o^world). The earlier steps of eq. (4), lower leg to
    waist (R_{l->b}) and waist to world (R_{b->w}), are the robot's forward kinematics
    (Pinocchio) and are applied by the caller, which passes world points here.

    Args:
        points_world: points (..., 3) in the world frame (m).
        box: the safety box giving the obstacle pose.

    Returns:
        The same points (..., 3) in the obstacle frame (m).
    """
    relative = np.asarray(points_world, dtype=float) - box.origin_world
    return relative @ box.rotation_obstacle_to_world


def _faces(box: SafetyBox) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The box faces tested by `segments_hit_box`, as arrays over faces F.

    Returns (normal_axis (F,), offset (F,), in_plane_axes (F, 2), in_plane_bounds (F, 2, 2)):
    face f is the rectangle {p : p[normal_axis] = offset, in_plane_bounds[f, j, 0] <=
    p[in_plane_axes[f, j]] <= in_plane_bounds[f, j, 1]} in the obstacle frame.
    """
    w, ln, h = box.half_width_x, box.half_length_y, box.height_z
    span_x, span_y, span_z = (-w, w), (-ln, ln), (0.0, h)
    normal_axis = np.array([0, 0, 2, 1, 1])
    offset = np.array([-w, w, h, -ln, ln])
    in_plane_axes = np.array([[2, 1], [2, 1], [0, 1], [2, 0], [2, 0]])
    in_plane_bounds = np.array(
        [[span_z, span_y], [span_z, span_y], [span_x, span_y], [span_z, span_x], [span_z, span_x]]
    )
    return normal_axis, offset, in_plane_axes, in_plane_bounds


def _inside(points_obstacle: np.ndarray, box: SafetyBox) -> np.ndarray:
    """Whether points (..., 3) in the obstacle frame lie in the closed safety box, (...)."""
    x, y, z = np.moveaxis(points_obstacle, -1, 0)
    return (
        (np.abs(x) <= box.half_width_x)
        & (np.abs(y) <= box.half_length_y)
        & (z >= 0.0)
        & (z <= box.height_z)
    )


def segments_hit_box(a_world: np.ndarray, b_world: np.ndarray, box: SafetyBox) -> np.ndarray:
    """Whether each segment (a, b) enters the safety box, the 3D test of section III-A.

    Both end points are taken to the obstacle frame (eq. (4)). Each face is a rectangle in a
    plane normal to one obstacle axis n with in-plane axes u, v; it is tested with the 2D
    segment test of eq. (3) in the two projections (n, u) and (n, v), where the face is a
    line segment. A segment not lying in the face's plane crosses the face iff it crosses
    it in both projections: the crossing point is the same in both, and each projection
    bounds one of its coordinates. Faces and projections:

    - the vertical faces x = +-half_width_x (the paper's "YZ" planes): (x, z) and (x, y);
    - the top face z = height_z (the "XY" plane): (x, z) and (y, z);
    - the lateral end faces y = +-half_length_y: (y, z) and (y, x). They are needed for a
      segment that runs along the obstacle's length and leaves through both ends, or
      leaves through one end and the top, without touching the other faces.

    The bottom face lies on the ground and need not be tested: a segment with both end
    points outside the box that meets it crosses the boundary twice, through two faces.
    A segment with an end point inside the closed box collides too. Segments touching a
    face, or lying in a face's plane with overlapping projections, count as colliding
    (conservative).

    Args:
        a_world, b_world: end points (M, 3) of M segments in the world frame (m).
        box: the safety box.

    Returns:
        Bool array (M,), True where the segment collides with the safety box.
    """
    a = to_obstacle_frame(a_world, box)
    b = to_obstacle_frame(b_world, box)
    normal_axis, offset, in_plane_axes, in_plane_bounds = _faces(box)
    projection_axes = np.stack(
        [np.broadcast_to(normal_axis[:, None], in_plane_axes.shape), in_plane_axes], axis=-1
    )
    offsets = np.broadcast_to(offset[:, None], in_plane_axes.shape)
    face_start = np.stack([offsets, in_plane_bounds[..., 0]], axis=-1)
    face_end = np.stack([offsets, in_plane_bounds[..., 1]], axis=-1)
    crosses_in_projection = segments_intersect_2d(
        np.take(a, projection_axes, axis=-1),
        np.take(b, projection_axes, axis=-1),
        face_start,
        face_end,
    )
    crosses_face = np.all(crosses_in_projection, axis=-1)
    return np.any(crosses_face, axis=-1) | _inside(a, box) | _inside(b, box)


def segment_box_depth(a_world: np.ndarray, b_world: np.ndarray, box: SafetyBox) -> np.ndarray:
    """How deep (m) each segment reaches into the safety box: the largest distance from a
    point of the segment inside the box to the box's surface above the ground, 0 for a
    segment outside it.

    In the obstacle frame the depth of a point p is min(hx - x, hx + x, hy - y, hy + y,
    hz - z), the least of five functions linear along the segment p(s) = a + s (b - a); its
    largest value on [0, 1] is at an end point or where two of them are equal, so it is the
    largest of those few candidates (exact). A segment that enters the box shrunk by t on
    every face but the ground (``segments_hit_box``) is the one deeper than t.

    Args:
        a_world, b_world: end points (..., 3) of the segments in the world frame (m).
        box: the safety box.

    Returns:
        Array (...) of the depths (m), >= 0.
    """
    a = to_obstacle_frame(a_world, box)
    d = to_obstacle_frame(b_world, box) - a
    half = np.array([box.half_width_x, box.half_width_x, box.half_length_y, box.half_length_y,
                     box.height_z])
    sign = np.array([-1.0, 1.0, -1.0, 1.0, -1.0])
    axis = np.array([0, 0, 1, 1, 2])
    offset = half + sign * a[..., axis]  # the five functions at s = 0 ...
    slope = sign * d[..., axis]  # ... and their slopes along the segment
    i, j = np.triu_indices(len(axis), 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        meet = (offset[..., i] - offset[..., j]) / (slope[..., j] - slope[..., i])
    s = np.concatenate([np.zeros(a.shape[:-1] + (1,)), np.ones(a.shape[:-1] + (1,)),
                        np.where(np.isfinite(meet), np.clip(meet, 0.0, 1.0), 0.0)], axis=-1)
    depth = (offset[..., None, :] + s[..., None] * slope[..., None, :]).min(-1)
    return np.maximum(depth.max(-1), 0.0)


def segment_box_penetration(a_world: np.ndarray, b_world: np.ndarray, box: SafetyBox
                            ) -> np.ndarray:
    """How far (m) each segment must move to leave the safety box standing on the ground: the
    shortest translation that separates it from the box (its penetration depth, the signed
    distance inside), 0 for a segment outside it.

    Unlike ``segment_box_depth``, which is the depth of the deepest point and so never more
    than the box's half-width, this keeps growing as a shank lying across the box sinks
    deeper: a segment through the whole box at height z is top - z deep.

    Separating-axis theorem: the segment (direction d) and the box are convex, and the
    shortest separating translation is along a face normal of their Minkowski difference:
    the box's axes x, y, z and d x x, d x y, d x z (obstacle frame). Along each unit axis n
    the overlap of their projections is min(box_max - seg_min, seg_max - box_min); the
    penetration is the least overlap over the axes, 0 when one of them is negative (a
    separating axis). The ground closes the box from below, so it is taken as reaching down
    without end: no translation through the ground separates.

    Args:
        a_world, b_world: end points (..., 3) of the segments in the world frame (m).
        box: the safety box.

    Returns:
        Array (...) of the penetrations (m), >= 0.
    """
    a = to_obstacle_frame(a_world, box)
    b = to_obstacle_frame(b_world, box)
    d = b - a
    eye = np.eye(3)
    crossed = np.cross(d[..., None, :], eye)
    length = np.linalg.norm(crossed, axis=-1, keepdims=True)
    usable = length[..., 0] > 1e-12 * np.maximum(np.linalg.norm(d, axis=-1, keepdims=True), 1e-12)
    axes = np.concatenate([np.broadcast_to(eye, crossed.shape),
                           np.where(usable[..., None], crossed / np.where(length > 0, length, 1.0),
                                    eye)], axis=-2)
    half = np.array([box.half_width_x, box.half_length_y])
    reach = np.abs(axes[..., :2]) @ half
    nz = axes[..., 2]
    with np.errstate(invalid="ignore"):
        box_max = reach + np.where(nz > 0.0, nz * box.height_z, np.where(nz < 0.0, np.inf, 0.0))
        box_min = -reach + np.where(nz < 0.0, nz * box.height_z,
                                    np.where(nz > 0.0, -np.inf, 0.0))
    pa = np.einsum("...i,...ki->...k", a, axes)
    pb = np.einsum("...i,...ki->...k", b, axes)
    overlap = np.minimum(box_max - np.minimum(pa, pb), np.maximum(pa, pb) - box_min)
    return np.maximum(overlap.min(-1), 0.0)


def segment_box_distance_bounds(a_world: np.ndarray, b_world: np.ndarray, box: SafetyBox
                                ) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds (M,) on each segment's distance to the box, closed forms.

    In the obstacle frame the box is axis-aligned: the distance from the segment's own
    axis-aligned bounding box to it is a lower bound (the segment lies in that box), the
    distance from the nearer end point an upper bound (a point of the segment). A segment whose
    lower bound is 0 may touch the box; one whose lower bound exceeds another's upper bound
    cannot be the closest, so the exact distances (`segment_box_distance`) are only needed
    for the others.

    Args:
        a_world, b_world: end points (..., 3) of the segments in the world frame (m).
        box: the safety box.

    Returns:
        Arrays (...) of the lower and the upper bounds (m), >= 0.
    """
    a = to_obstacle_frame(a_world, box)
    b = to_obstacle_frame(b_world, box)
    low = np.array([-box.half_width_x, -box.half_length_y, 0.0])
    high = np.array([box.half_width_x, box.half_length_y, box.height_z])

    def gap(lowest: np.ndarray, highest: np.ndarray) -> np.ndarray:
        return np.linalg.norm(np.maximum(np.maximum(low - highest, lowest - high), 0.0), axis=-1)

    return (gap(np.minimum(a, b), np.maximum(a, b)), np.minimum(gap(a, a), gap(b, b)))


def segments_near_box(a_world: np.ndarray, b_world: np.ndarray, box: SafetyBox) -> np.ndarray:
    """Whether each segment's axis-aligned bounding box in the obstacle frame meets the box
    (closed), (...): the segments whose lower bound of `segment_box_distance_bounds` is 0,
    the only ones that can touch the box.

    Args:
        a_world, b_world: end points (..., 3) of the segments in the world frame (m).
        box: the safety box.
    """
    a = to_obstacle_frame(a_world, box)
    b = to_obstacle_frame(b_world, box)
    low = np.array([-box.half_width_x, -box.half_length_y, 0.0])
    high = np.array([box.half_width_x, box.half_length_y, box.height_z])
    return ((np.minimum(a, b) <= high) & (np.maximum(a, b) >= low)).all(axis=-1)


def _frames_along(directions: np.ndarray) -> np.ndarray:
    """Rotations (M, 3, 3) whose z axis is each unit direction (M, 3).

    Directions and rotations are in the obstacle frame; the x axis is made orthogonal to z
    from the obstacle's x axis, or from its y axis when the direction is close to x.
    """
    helper = np.where(
        np.abs(directions[:, :1]) > _HELPER_AXIS_SWITCH, [[0.0, 1.0, 0.0]], [[1.0, 0.0, 0.0]]
    )
    x_axis = np.cross(helper, directions)
    x_axis /= np.linalg.norm(x_axis, axis=-1, keepdims=True)
    y_axis = np.cross(directions, x_axis)
    return np.stack([x_axis, y_axis, directions], axis=-1)


def segment_box_distance(a_world: np.ndarray, b_world: np.ndarray, box: SafetyBox) -> np.ndarray:
    """Clearance between each segment (a, b) and the safety box, computed with coal.

    Each segment is a zero-radius `coal.Capsule` (a line segment) and the safety box a
    `coal.Box`, both placed in the obstacle frame (eq. (4)); `coal.distance` gives their
    Euclidean distance. Used to report how far the legs stay from the obstacle, so no
    penetration depth is returned: 0 when they touch or intersect.

    Args:
        a_world, b_world: end points (M, 3) of M segments in the world frame (m).
        box: the safety box.

    Returns:
        Array (M,) of distances (m), >= 0.
    """
    a = np.atleast_2d(to_obstacle_frame(a_world, box))
    b = np.atleast_2d(to_obstacle_frame(b_world, box))
    span = b - a
    lengths = np.linalg.norm(span, axis=-1)
    directions = np.where(
        lengths[:, None] > 0.0, span / np.where(lengths > 0.0, lengths, 1.0)[:, None], [0, 0, 1.0]
    )
    rotations = _frames_along(directions)
    centres = 0.5 * (a + b)
    shape = coal.Box(2.0 * box.half_width_x, 2.0 * box.half_length_y, box.height_z)
    shape_pose = coal.Transform3s(np.eye(3), np.array([0.0, 0.0, 0.5 * box.height_z]))
    request = coal.DistanceRequest()
    request.gjk_tolerance = GJK_TOLERANCE
    distances = np.array(
        [
            coal.distance(
                shape,
                shape_pose,
                coal.Capsule(0.0, float(length)),
                coal.Transform3s(rotation, centre),
                request,
                coal.DistanceResult(),
            )
            for length, rotation, centre in zip(lengths, rotations, centres, strict=True)
        ]
    )
    return np.maximum(distances, 0.0)
