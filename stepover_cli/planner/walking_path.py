"""Where the obstacle lies against the walking path, before anything is planned.

The robot starts with its feet at (0, +-step_width / 2), facing +x, and walks along the world
x axis; its path is the strip |y| <= step_width / 2 ahead of the start pose (world frame).
The planner steps over an obstacle whose footprint (its yawed rectangle on the ground)
crosses that strip in front of the robot; it may shift its steps sideways to cross within the
obstacle's length, but it does not walk around an obstacle that lies beside or behind it.
"""

from __future__ import annotations

import numpy as np

from ..config import Obstacle
from ..config.robot_config import Sole
from ..errors import InfeasibleError
from ..robot.geometry import heading, rotate_xy


def footprint_corners(obstacle: Obstacle) -> np.ndarray:
    """The corners (4, 2) of the obstacle's footprint on the ground, world frame (m)."""
    half = 0.5 * np.array([obstacle.width, obstacle.length])
    signs = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    return rotate_xy(signs * half, obstacle.yaw) + np.asarray(obstacle.position, dtype=float)


def check_on_path(obstacle: Obstacle, step_width: float) -> None:
    """InfeasibleError when the obstacle's footprint lies wholly behind the start pose
    (x <= 0) or does not reach the path strip |y| <= step_width / 2 (the footprint is convex,
    so it crosses the strip iff its extent in y overlaps the strip's)."""
    corners = footprint_corners(obstacle)
    (x_min, y_min), (x_max, y_max) = corners.min(axis=0), corners.max(axis=0)
    half = 0.5 * step_width
    if x_max <= 0.0:
        raise InfeasibleError(
            f"the obstacle is behind the start pose (its footprint spans x = {x_min:.3f}.."
            f"{x_max:.3f} m; the robot starts at x = 0 and walks towards +x)",
            bound="walking path")
    if y_min > half or y_max < -half:
        raise InfeasibleError(
            f"the obstacle does not cross the walking path (its footprint spans y = "
            f"{y_min:.3f}..{y_max:.3f} m, the path is y = 0 within +-{half:.3f} m, half the "
            f"step width)", bound="walking path")


def crossing_lateral(obstacle: Obstacle, margin_width: float, sole: Sole,
                     step_width: float) -> float:
    """Where along the obstacle's mid-line the robot crosses: y_c (m) in the obstacle frame
    (origin at the obstacle's centre, x along its width, the heading ``obstacle.yaw``).

    The feet stand side by side before the obstacle about the point g = o + x_g e(yaw) +
    y_c e(yaw + pi / 2), x_g ~ -(width / 2 + S_w + the sole's ankle-to-tip length) (the
    rear toe at the safety box). The approach from the start (origin, heading 0) is a
    circular arc exactly when g lies on the ray of direction yaw / 2 (planner/approach.py),
    which fixes y_c: cross(e(yaw / 2), g) = 0, that is
    y_c = -(cross(e(yaw / 2), o) + x_g sin(yaw / 2)) / cos(yaw / 2). Square to the path
    (yaw = 0) this is -o_y: the robot crosses on its own path line. y_c is kept within the
    obstacle's length, both feet on it."""
    half_turn = 0.5 * obstacle.yaw
    ray = heading(half_turn)
    centre = np.asarray(obstacle.position, dtype=float)
    x_goal = -(0.5 * obstacle.width + margin_width + sole.ankle_to_tip)
    lateral = -((ray[0] * centre[1] - ray[1] * centre[0]) + x_goal * np.sin(half_turn)) \
        / np.cos(half_turn)
    room = max(0.0, 0.5 * obstacle.length - 0.5 * step_width - 0.5 * sole.width)
    return float(np.clip(lateral, -room, room))
