"""Hostile input files through the command line: refused in one line with exit 2, at once."""

import pytest

BOMB = "a: &a [x, x, x, x, x, x, x, x]\n" + "".join(
    f"l{i}: &l{i} [{', '.join([f'*{p}'] * 8)}]\n" for i, p in
    enumerate(["a", "l0", "l1", "l2", "l3", "l4", "l5", "l6"]))


@pytest.mark.parametrize("content, words", [
    (BOMB, "without aliases"),
    (b"obstacle: {height: 0.15, width: \xff\xfe}\n", "UTF-8"),
    ("obstacle: {height: 0.1, width: 0.05, length: 1.0, position: [0.8, 0]}\nname: a\nname: b\n",
     "'name' again"),
    ("robot: hrp2\n",
     "obstacle: expected a value (a mapping with height, width, length, position)"),
    ("obstacle: {height: 0.1, width: 0.05, length: 1.0, position: [0.8, 0], yaw_deg: .nan}\n",
     "obstacle.yaw_deg"),
])
def test_a_hostile_obstacle_file(stepover, tmp_path, content, words):
    path = tmp_path / "o.yaml"
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    result = stepover("plan", path, "-o", tmp_path / "m", "--json")
    assert result.exit_code == 2
    assert words in result.json["error"] and str(path) in result.stderr_lines[0]
    assert not (tmp_path / "m").exists()


def test_a_huge_obstacle_file_is_not_parsed(stepover, tmp_path):
    path = tmp_path / "o.yaml"
    path.write_text("obstacle: {height: 0.1}\nlist: [" + "1, " * 400_000 + "1]\n")
    result = stepover("plan", path)
    assert result.exit_code == 2 and "at most" in result.stderr_lines[0]


@pytest.mark.parametrize("text, field", [
    ("feasibility:\n  step_length_increments: 100000\n", "feasibility.step_length_increments"),
    ("preview:\n  second_stage_passes: 1000000\n", "preview.second_stage_passes"),
    ("preview:\n  preview_time: 0.001\n", "preview.preview_time"),
    ("step_over:\n  leading:\n    time_factors: [1.0e-300, 1, 1, 1]\n",
     "step_over.leading.time_factors"),
    ("preview:\n  com_height: 1.0e+308\n", "preview.com_height"),
])
def test_a_profile_asking_for_endless_work_is_refused(stepover, tmp_path, text, field):
    profile = tmp_path / "p.yaml"
    profile.write_text(text)
    result = stepover("plan", "paper-15x5", "--profile", profile, "-o", tmp_path / "m")
    assert result.exit_code == 2
    assert f"{profile}: {field}" in result.stderr_lines[0]


def test_an_exponent_without_a_dot_is_a_number(stepover, obstacle_file, tmp_path):
    path = obstacle_file(height="1e-1")
    result = stepover("plan", path, "-o", tmp_path / "m", "--json")
    assert result.exit_code == 0, result.json
    assert "expected" not in result.stdout
