"""Motions broken on purpose fail verification, on the check that names the fault."""

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main
from stepover_cli.verification import verify_motion

from .conftest import (
    copy_motion,
    move_obstacle,
    speed_up,
    stand_still,
    swing_joints,
    turn_joints,
)

FALL = {"root height error", "root tilt"}


def failed(directory) -> set[str]:
    return {c.name for c in verify_motion(directory, progress=False).failed()}


@pytest.fixture(scope="module")
def twice_as_fast(sample_motion):
    """The sample played twice as fast, verified through the command line."""
    directory = copy_motion(sample_motion, "twice-as-fast")
    speed_up(directory, 2.0)
    return CliRunner().invoke(main, ["verify", str(directory), "--json"])


@pytest.fixture(scope="module")
def obstacle_closer(sample_motion):
    directory = copy_motion(sample_motion, "obstacle-closer")
    move_obstacle(directory, -0.10)
    return failed(directory)


@pytest.fixture(scope="module")
def fast_wrist(sample_motion):
    """The right wrist turned by 0.2 rad at 5 Hz while walking: 6.3 rad/s, the URDF allows 5."""
    directory = copy_motion(sample_motion, "fast-wrist")
    assert swing_joints(directory, ["RARM_JOINT4"], 0.2, 5.0, 3.0, 4.0) > 5.0
    return failed(directory)


@pytest.fixture(scope="module")
def waving_arms(sample_motion):
    """Both shoulders swung +-0.5 rad at 1.2 Hz in single support before the step-over,
    within their 4 rad/s: the swing rocks the robot on its stance foot."""
    directory = copy_motion(sample_motion, "waving-arms")
    assert swing_joints(directory, ["RARM_JOINT0", "LARM_JOINT0"], 0.5, 1.2, 4.8, 6.0) < 4.0
    return failed(directory)


@pytest.fixture(scope="module")
def feet_crossed(sample_motion):
    """Standing, the hips turn both feet in by 0.6 rad until the toes cross."""
    directory = copy_motion(sample_motion, "feet-crossed")
    stand_still(directory, 3.0)
    turn_joints(directory, {"RLEG_JOINT0": 0.6, "LLEG_JOINT0": -0.6}, 1.0, 2.5)
    return verify_motion(directory, progress=False)


def test_twice_as_fast_falls_and_verify_exits_1_naming_the_checks(twice_as_fast):
    assert twice_as_fast.exit_code == 1
    info = json.loads(twice_as_fast.stdout)
    assert set(info) == {"passed", "checks", "failed", "report"}
    assert info["passed"] is False and FALL <= set(info["failed"])
    for check in info["checks"]:
        assert {"name", "value", "threshold", "unit", "passed", "bound", "detail"} <= set(check)
    assert Path(info["report"]).is_file()


def test_obstacle_moved_towards_the_robot_is_hit(obstacle_closer):
    assert {"obstacle contact", "obstacle clearance"} <= obstacle_closer


def test_a_joint_beyond_its_velocity_limit_is_named(fast_wrist):
    assert fast_wrist == {"arms velocity"}


def test_arms_swung_hard_tip_the_robot_off_its_stance_foot(waving_arms):
    """The ZMP reaches the stance sole's edge and the foot tips off the ground (whether and
    when the robot then falls is chaotic: it changes with the simulation rate)."""
    assert {"support margin", "foot contact lost"} <= waving_arms


def test_feet_crossing_each_other_are_a_self_collision(feet_crossed):
    checks = {c.name: c for c in feet_crossed.checks}
    assert not checks["self collision"].passed
    assert "LLEG_LINK5 / RLEG_LINK5" in checks["self collision"].detail
