"""Input files: typed values; one-line errors naming the file, the field and the expectation."""

import math
from pathlib import Path

import pytest

from stepover_cli.config import Profile, load_obstacle, load_profile, resolve_profile, resolve_robot
from stepover_cli.config.profile import LegSwingSettings
from stepover_cli.errors import InputError

ROOT = Path(__file__).resolve().parents[2]


def write(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "obstacle.yaml"
    path.write_text(text)
    return path


GOOD = """obstacle:
  height: 0.15
  width: 0.05
  length: 1.0
  position: [1.2, 0.05]
  yaw_deg: 20
"""


def test_obstacle_values_and_units(tmp_path):
    spec = load_obstacle(write(tmp_path, GOOD))
    assert spec.obstacle.height == 0.15
    assert spec.obstacle.position == (1.2, 0.05)
    assert spec.obstacle.yaw == pytest.approx(math.radians(20))
    assert spec.robot is None and spec.profile is None


@pytest.mark.parametrize("text, field, words", [
    (GOOD.replace("  height: 0.15\n", ""), "obstacle.height", "missing"),
    (GOOD.replace("0.15", "high"), "obstacle.height", "positive length"),
    (GOOD.replace("0.15", "-0.1"), "obstacle.height", "-0.1"),
    (GOOD + "  colour: red\n", "obstacle.colour", "unknown field"),
    (GOOD.replace("[1.2, 0.05]", "[1.2]"), "obstacle.position", "2 values"),
    (GOOD.replace("yaw_deg: 20", "yaw: 0.3"), "obstacle.yaw", "unknown field"),
])
def test_obstacle_errors_name_file_and_field(tmp_path, text, field, words):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as err:
        load_obstacle(path)
    message = str(err.value)
    assert message.startswith(f"{path}: {field}: expected")
    assert words in message
    assert "\n" not in message


def test_unreadable_yaml(tmp_path):
    path = write(tmp_path, "obstacle: [height: 0.1\n")
    with pytest.raises(InputError, match="valid YAML"):
        load_obstacle(path)


def test_missing_file(tmp_path):
    with pytest.raises(InputError, match="readable YAML"):
        load_obstacle(tmp_path / "absent.yaml")


def test_paper_profile_holds_the_papers_values():
    profile = resolve_profile("paper")
    assert profile.walking.single_support == 0.78 and profile.walking.double_support == 0.02
    assert profile.step_over.single_support == 1.5 and profile.step_over.double_support == 0.04
    assert profile.margins.height == 0.03 and profile.margins.width == 0.03
    assert profile.preview.com_height == 0.814 and profile.preview.dt == 0.005
    assert round(profile.preview.preview_time / profile.preview.dt) == 320
    assert profile.step_over.waist_yaw == pytest.approx(math.radians(25))
    assert profile == load_profile(ROOT / "profiles" / "paper.yaml")
    # Every field is spelled out in paper.yaml, and the defaults are the same values.
    assert Profile() == profile


def test_each_legs_swing_is_one_section(tmp_path):
    """A leg's swing settings are given whole; the other leg keeps the paper's."""
    path = tmp_path / "p.yaml"
    path.write_text("step_over:\n  trailing:\n    time_factors: [1, 1, 1, 1]\n"
                    "    omega1_deg: -10\n    omega2_deg: 5\n")
    over = load_profile(path).step_over
    assert over.trailing == LegSwingSettings((1.0, 1.0, 1.0, 1.0), math.radians(-10),
                                             math.radians(5))
    assert over.leading == Profile().step_over.leading
    assert over.leading.omega1 == pytest.approx(math.radians(20))
    assert over.leading.time_factors == (2.0, 3.7, 1.0, 3.0)


def test_profile_rejects_wrong_types(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("walking:\n  first_leg: middle\n")
    with pytest.raises(InputError,
                       match="walking.first_leg: expected one of 'right', 'left', 'auto'"):
        load_profile(path)
    path.write_text("preview:\n  second_stage: 1\n")
    with pytest.raises(InputError, match="preview.second_stage: expected true or false"):
        load_profile(path)


def test_robot_config_groups_and_half_sitting():
    robot = resolve_robot("hrp2")
    assert len(robot.joint_names) == 30
    assert robot.joint_names[:6] == robot.right_leg.joints
    assert robot.sole.heel_to_ankle + robot.sole.ankle_to_tip == pytest.approx(robot.sole.length)
    hs = robot.half_sitting()
    assert hs["RLEG_JOINT3"] == pytest.approx(math.radians(50))
    assert hs["LARM_JOINT1"] == pytest.approx(math.radians(10))


def test_joints_by_role():
    robot = resolve_robot("hrp2")
    assert robot.right_leg.joint("knee") == "RLEG_JOINT3"
    assert robot.left_leg.joint("ankle_roll") == "LLEG_JOINT5"


def test_robot_config_unknown_joint(tmp_path):
    text = (ROOT / "robots" / "hrp2" / "robot.yaml").read_text()
    path = tmp_path / "robot.yaml"
    path.write_text(text.replace("chest: [CHEST_JOINT0, CHEST_JOINT1]", "chest: [WAIST_YAW]")
                    .replace("urdf: hrp2.urdf", f"urdf: {ROOT / 'robots' / 'hrp2' / 'hrp2.urdf'}"))
    with pytest.raises(InputError, match="chest: expected joint names listed in joint_names"):
        resolve_robot(str(path))


def test_unknown_robot_and_profile_names():
    with pytest.raises(InputError, match="robot name"):
        resolve_robot("no-such-robot")
    with pytest.raises(InputError, match="profile name"):
        resolve_profile("no-such-profile")


@pytest.mark.parametrize("text, field", [
    ("step_over:\n  touchdown_points: 3\n",
     "step_over.touchdown_points: expected an integer from 4 to 50"),
    ("step_over:\n  leading:\n    time_factors: [2.0, -1.0, 1.0, 3.0]\n    omega1_deg: 20.0\n"
     "    omega2_deg: 10.0\n", "step_over.leading.time_factors[1]"),
    ("step_over:\n  trailing:\n    time_factors: [1.0e-300, 1, 1, 1]\n",
     "step_over.trailing.time_factors: expected factors that give each part"),
    ("preview:\n  dt: 0.5\n", "walking.double_support: expected at least two sampling periods"),
    ("preview:\n  preview_time: 1.0e+6\n", "preview.preview_time"),
    ("feasibility:\n  step_length_increments: 100000\n", "from 1 to 100"),
    ("verify:\n  sim_rate: 1.0e+9\n", "verify.sim_rate"),
    ("feasibility:\n  motion_attempts: 0\n", "feasibility.motion_attempts"),
    ("walking:\n  recovery_steps: 1\n", "walking.recovery_steps"),
    ("step_over:\n  towering:\n    hip_rise: [0.05, 1.0]\n",
     "step_over.towering.hip_rise: expected a rise in metres and a fraction.*got \\(0.05, 1.0\\)"),
    ("step_over:\n  towering:\n    height: 0.19\n",
     "step_over.towering.height: expected null, or a height above"),
])
def test_profile_bounds_are_input_errors(tmp_path, text, field):
    path = tmp_path / "p.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=field.replace("[", r"\[").replace("]", r"\]")):
        load_profile(path)


def test_a_section_given_in_part_keeps_the_rest_of_its_defaults(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("step_over:\n  trailing:\n    omega1_deg: -15.0\n")
    over, paper = load_profile(path).step_over, Profile().step_over
    assert over.trailing.omega1 == pytest.approx(math.radians(-15.0))
    assert over.trailing.time_factors == paper.trailing.time_factors
    assert over.trailing.omega2 == paper.trailing.omega2
    assert over.leading == paper.leading
