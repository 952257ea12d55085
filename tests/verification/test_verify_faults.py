"""Motions broken on purpose fail verification, on the check that names the fault."""

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main
from stepover_cli.verification import verify_motion

from .conftest import broken, copy_motion, turn_wrist_fast, wave_arms

FALL = {"root height error", "root tilt"}


def failed(directory) -> set[str]:
    return {c.name for c in verify_motion(directory, progress=False).failed()}


@pytest.fixture(scope="module")
def twice_as_fast(sample_motion):
    """The sample played twice as fast, verified through the command line."""
    directory = broken(sample_motion, "twice-as-fast")
    return CliRunner().invoke(main, ["verify", str(directory), "--json"])


@pytest.fixture(scope="module")
def obstacle_closer(sample_motion):
    return failed(broken(sample_motion, "obstacle-closer"))


@pytest.fixture(scope="module")
def fast_wrist(sample_motion):
    """The right wrist turned at 6.3 rad/s while walking, the URDF allows 5."""
    directory = copy_motion(sample_motion, "fast-wrist")
    assert turn_wrist_fast(directory) > 5.0
    return failed(directory)


@pytest.fixture(scope="module")
def waving_arms(sample_motion):
    """Both arms swung within their 4 rad/s in single support (conftest.wave_arms)."""
    directory = copy_motion(sample_motion, "waving-arms")
    assert wave_arms(directory) < 4.0
    return failed(directory)


@pytest.fixture(scope="module")
def feet_crossed(sample_motion):
    return verify_motion(broken(sample_motion, "feet-crossed"), progress=False)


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
    """The ZMP reaches the stance sole's edge, the foot tips off the ground, and the robot
    thrown off its footholds falls."""
    assert {"support margin", "foot contact lost"} | FALL <= waving_arms


def test_feet_crossing_each_other_are_a_self_collision(feet_crossed):
    checks = {c.name: c for c in feet_crossed.checks}
    assert not checks["self collision"].passed
    assert "LLEG_LINK5 / RLEG_LINK5" in checks["self collision"].detail
