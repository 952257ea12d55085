"""A motion name is a plain file stem: nothing is written outside the output folder."""

import pytest


@pytest.mark.parametrize("name", ["../x", "../../x", "/tmp/x", "a/b", "x" * 300, "", ".hidden"])
def test_a_name_that_is_not_a_plain_stem_is_refused(stepover, tmp_path, name):
    out = tmp_path / "deep" / "out"
    result = stepover("plan", "paper-15x5", "-o", out, "--name", name)
    assert result.exit_code == 2 and "--name" in result.stderr_lines[0]
    assert not (tmp_path / "deep").exists()


def test_a_name_in_the_obstacle_file_is_checked_too(stepover, obstacle_file, tmp_path):
    path = obstacle_file(extra="name: ../../escaped\n")
    result = stepover("plan", path, "-o", tmp_path / "out")
    assert result.exit_code == 2
    assert f"{path}: name" in result.stderr_lines[0]
    assert not list(tmp_path.rglob("escaped*"))
