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
from ..errors import InfeasibleError
from ..robot.geometry import rotate_xy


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
