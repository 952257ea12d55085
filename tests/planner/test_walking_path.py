"""Obstacles beside or behind the walking path are refused before anything is planned."""

import numpy as np
import pytest

from stepover_cli.config import Obstacle
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.walking_path import check_on_path, footprint_corners

STEP_WIDTH = 0.19


def box(x, y, yaw_deg=0.0, length=1.0):
    return Obstacle(height=0.15, width=0.05, length=length, position=(x, y),
                    yaw=np.radians(yaw_deg))


def test_footprint_of_a_yawed_box():
    corners = footprint_corners(box(0.8, 0.0, 90.0 - 1e-9))
    # Turned a quarter: its length now runs along x, its width along y.
    np.testing.assert_allclose(corners.min(axis=0), [0.3, -0.025], atol=1e-9)
    np.testing.assert_allclose(corners.max(axis=0), [1.3, 0.025], atol=1e-9)


def test_an_obstacle_far_to_the_side_does_not_cross_the_path():
    with pytest.raises(InfeasibleError, match=r"does not cross the walking path \(its footprint "
                                              r"spans y = 1\.500\.\.2\.500 m, the path is y = 0 "
                                              r"within \+-0\.095 m"):
        check_on_path(box(0.8, 2.0), STEP_WIDTH)


def test_an_obstacle_behind_the_robot_is_behind_the_start_pose():
    with pytest.raises(InfeasibleError, match="behind the start pose"):
        check_on_path(box(-0.8, 0.0), STEP_WIDTH)


@pytest.mark.parametrize("obstacle", [
    box(0.8, 0.0), box(0.8, 0.05, 20.0),
    box(0.8, 0.55),              # one end reaches 0.05 m past the path's middle
    box(0.8, -0.58),             # one end overlaps the right foot's line
    box(0.8, 0.8, 30.0, 2.0),    # centre beside the path, a long box turned across it
])
def test_obstacles_across_the_path_pass(obstacle):
    check_on_path(obstacle, STEP_WIDTH)
