"""Obstacles beside or behind the walking path are refused before anything is planned."""

import numpy as np
import pytest

from stepover_cli.config import Obstacle
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.walking_path import check_on_path, crossing_lateral, footprint_corners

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


def test_a_yawed_obstacle_is_crossed_where_the_approach_is_an_arc(yawed_plan):
    """The yawed sample (20 deg, 5 cm to the left): the feet before it stand about a point
    on the ray of half its yaw from the start (an arc from heading 0 to 20 deg ends there),
    and the approach turns the feet one way only, each by at most walking.turn_max."""
    plan = yawed_plan[0].plan
    steps = [s for s in plan.footsteps.steps if s.kind in ("approach", "pre")]
    goal = 0.5 * (steps[-1].end.xy + steps[-2].end.xy)
    assert np.degrees(np.arctan2(goal[1], goal[0])) == pytest.approx(10.0, abs=1.5)
    yaws = np.array([0.0, 0.0] + [s.end.yaw for s in steps])
    assert np.all(np.diff(yaws[1:]) >= 0.0)
    assert np.abs(yaws[2:] - yaws[:-2]).max() <= plan.profile.walking.turn_max + 1e-12


@pytest.mark.parametrize("lateral", [0.0, 0.1, -0.1])
def test_square_to_the_path_the_robot_crosses_on_its_own_line(hrp2, lateral):
    obstacle = box(0.8, lateral)
    assert crossing_lateral(obstacle, 0.03, hrp2.config.sole, STEP_WIDTH) == -lateral


def test_the_crossing_stays_on_the_obstacle():
    """A short box turned away: the arc would cross beyond its end; the crossing stops where
    both feet, side by side, still stand within its length."""
    from stepover_cli.config.robot_config import Sole

    sole = Sole(length=0.24, width=0.14, heel_to_ankle=0.10, ankle_to_tip=0.14)
    obstacle = box(0.8, 0.1, -30.0, length=0.6)
    room = 0.3 - 0.095 - 0.07
    assert crossing_lateral(obstacle, 0.03, sole, STEP_WIDTH) == pytest.approx(-room)
