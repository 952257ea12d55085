"""The approach walk: from the start pose to the feet side by side before the obstacle.

The point midway between the feet follows a planar curve c(u), u in [0, 1], from the start
(the origin, heading 0) to the goal g (midway between the feet before the obstacle, heading
phi, the obstacle's), and the feet face along it. The curve is the chord plus a cubic
Hermite deviation that vanishes at both ends:

    c(u) = u g + d(u),    d(0) = d(1) = 0,    d'(0) = k e(0) - g,    d'(1) = k e(phi) - g,

so c'(0) = k e(0) and c'(1) = k e(phi), e(a) the unit vector of heading a, and a straight
approach (phi = 0, g on the x axis) is the chord itself. The tangent length
k = |g| / cos^2(phi / 4) is that of the cubic closest to a circular arc (the Bezier arc's
handle (4/3) R tan(phi / 4) with R = |g| / (2 sin(phi / 2))): when g lies on the arc from
the start with the goal's heading, that is on the ray of direction phi / 2, the walk is
that arc, and each step turns the feet by the same angle. All points in the world frame (m),
headings about z (rad).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.interpolate import CubicHermiteSpline

from ..errors import InfeasibleError
from ..robot.geometry import heading

MAX_STRIDES = 200
"""More strides than this and the approach is not a walk: the turn bound cannot be met."""
PATH_SAMPLES = 64
"""Points of the curve summed for its length."""


def approach_curve(goal_xy: np.ndarray, goal_yaw: float) -> tuple[np.ndarray, np.ndarray]:
    """The start and end derivatives (2, 2) of the deviation d(u) (m per unit u) of the
    approach curve to ``goal_xy`` (world frame, m) with heading ``goal_yaw`` (rad)."""
    goal_xy = np.asarray(goal_xy, dtype=float)
    k = float(np.hypot(*goal_xy)) / math.cos(0.25 * goal_yaw) ** 2
    return np.array([k * heading(0.0) - goal_xy, k * heading(goal_yaw) - goal_xy])


def centre_points(goal_xy: np.ndarray, goal_yaw: float, u: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray]:
    """The points c(u) (M, 2) midway between the feet, world frame, m, and the headings
    (M,) rad of the curve there, at the curve parameters ``u`` (M,) in [0, 1]."""
    goal_xy = np.asarray(goal_xy, dtype=float)
    deviation = CubicHermiteSpline([0.0, 1.0], np.zeros((2, 2)),
                                   approach_curve(goal_xy, goal_yaw))
    u = np.asarray(u, dtype=float)
    points = u[:, None] * goal_xy + deviation(u)
    tangent = goal_xy + deviation(u, 1)
    return points, np.arctan2(tangent[:, 1], tangent[:, 0])


def path_length(goal_xy: np.ndarray, goal_yaw: float) -> float:
    """The length of the approach curve (m), summed over PATH_SAMPLES chords."""
    points, _ = centre_points(goal_xy, goal_yaw, np.linspace(0.0, 1.0, PATH_SAMPLES + 1))
    return float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())


def largest_turn(yaws: np.ndarray) -> float:
    """The largest turn (rad) of a foot from one of its placements to the next, ``yaws``
    (M,) the headings of the placements in walking order, the two feet alternating and
    both starting at heading 0."""
    both = np.concatenate([[0.0, 0.0], yaws])
    turns = np.angle(np.exp(1j * (both[2:] - both[:-2])))
    return float(np.abs(turns).max())


def stride_count(goal_xy: np.ndarray, goal_yaw: float, step_length: float, turn_max: float,
                 whole_stride: float) -> int:
    """The strides of the approach: enough that none is longer than ``step_length`` (m; a
    length within ``whole_stride`` of a whole number of steps takes that number) and that
    no foot turns by more than ``turn_max`` (rad) in one step. InfeasibleError when no
    walk of up to MAX_STRIDES strides keeps the turn bound."""
    length = path_length(goal_xy, goal_yaw)
    strides = max(1, math.ceil(length / step_length - whole_stride))
    while strides <= MAX_STRIDES:
        _, yaws = centre_points(goal_xy, goal_yaw, stride_fractions(strides))
        if largest_turn(yaws) <= turn_max:
            return strides
        strides += 1
    raise InfeasibleError(
        f"the approach turns the feet by more than walking.turn_max_deg "
        f"({math.degrees(turn_max):.1f} deg) in a step even in {MAX_STRIDES} steps",
        bound="start pose")


def stride_fractions(strides: int) -> np.ndarray:
    """The curve parameters (strides + 1,) of the approach's footholds: the leading foot at
    k / strides of the way for k = 1 .. strides, the other foot beside it at the end."""
    return np.minimum(np.arange(1, strides + 2), strides) / strides
