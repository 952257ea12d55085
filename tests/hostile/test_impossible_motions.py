"""Physically impossible motions are refused by `stepover plan`, in one line: an obstacle
beside or behind the path, feet that would stand on one spot."""

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_an_obstacle_far_to_the_side_is_not_walked_around(stepover, obstacle_file, tmp_path):
    result = stepover("plan", obstacle_file(y=2.0), "-o", tmp_path / "m")
    assert result.exit_code == 3
    assert "does not cross the walking path" in result.stderr_lines[0]
    assert "y = 1.500..2.500 m" in result.stderr_lines[0]
    assert not (tmp_path / "m").exists()


def test_an_obstacle_behind_the_robot_is_said_to_be_behind(stepover, obstacle_file, tmp_path):
    result = stepover("plan", obstacle_file(x=-0.8), "-o", tmp_path / "m", "--json")
    assert result.exit_code == 3
    assert "behind the start pose" in result.json["reason"]
    assert "too close" not in result.json["reason"]


def test_feet_on_one_spot_are_refused_as_bad_input(stepover, obstacle_file, tmp_path):
    profile = tmp_path / "narrow.yaml"
    profile.write_text("name: narrow\nwalking: {step_width: 0.0001}\n")
    result = stepover("plan", obstacle_file(), "--profile", profile, "-o", tmp_path / "m")
    assert result.exit_code == 2
    assert "walking.step_width" in result.stderr_lines[0]
    assert "soles are 0.140 m wide" in result.stderr_lines[0]


def test_the_summary_gives_the_legs_clearance(stepover, tmp_path):
    result = stepover("plan", ROOT / "samples" / "yawed-15x5.yaml", "-o", tmp_path / "m",
                      "--json")
    assert result.exit_code == 0
    assert result.json["min_leg_clearance"] >= 0.02
    assert "sole" in result.json["min_leg_clearance_where"]
