"""Numbers no robot has: refused in one line with exit 2."""

import math

import pytest

from stepover_cli.config import Obstacle


@pytest.mark.parametrize("value", ["nan", "inf", "-inf", "1e308", "0", "-1"])
def test_gains_refuse_a_com_height_no_robot_has(stepover, value):
    result = stepover("gains", "--com-height", value, "--json")
    assert result.exit_code == 2 and "--com-height" in result.json["error"]


@pytest.mark.parametrize("turns", [0.5, 1.0, -2.0, 3.5])
def test_a_box_turned_by_half_turns_is_the_same_box(turns):
    yaw = math.radians(20.0)
    turned = Obstacle(0.15, 0.05, 1.0, (0.8, 0.0), yaw + turns * 2 * math.pi)
    assert turned.yaw == pytest.approx(yaw, abs=1e-12)
    assert -math.pi / 2 <= turned.yaw < math.pi / 2


def test_a_yaw_in_range_is_kept_exactly():
    assert Obstacle(0.15, 0.05, 1.0, (0.8, 0.0), 0.3).yaw == 0.3
