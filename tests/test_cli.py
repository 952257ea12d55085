"""The command line: exit codes, one-line errors, JSON on stdout, nothing half-written."""

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "samples" / "paper-15x5.yaml"


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def test_help_lists_every_command():
    out = run("--help").output
    for command in ("plan", "verify", "plot", "gains", "robot"):
        assert command in out


def test_plan_json_is_one_object_and_exit_0(tmp_path):
    result = run("plan", SAMPLE, "-o", tmp_path / "m", "--json")
    assert result.exit_code == 0, result.output
    info = json.loads(result.stdout)
    for key in ("feasible", "step_length", "hip_height", "duration", "zmp_error_max_stage1",
                "zmp_error_max_stage2", "min_knee_deg", "min_clearance"):
        assert key in info
    assert info["feasible"] is True
    assert {"paper-15x5.pos", "paper-15x5.zmp", "paper-15x5.waist", "plan.json",
            "timeseries.csv"} <= set(info["files"])
    assert info["warnings"] == []       # the paper's z_c is HRP-2's


def test_a_profile_com_height_far_from_the_robots_is_warned_of(tmp_path):
    profile = tmp_path / "tall.yaml"
    profile.write_text("name: tall\npreview:\n  com_height: 0.95\n")
    result = run("plan", SAMPLE, "-o", tmp_path / "m", "--profile", profile)
    assert result.exit_code == 0, result.output
    assert "warning: " in result.stderr and "preview.com_height 0.950 m" in result.stderr
    assert "warning" not in result.stdout


def test_infeasible_obstacle_exits_3_with_reason_and_writes_nothing(tmp_path):
    obstacle = tmp_path / "wall.yaml"
    obstacle.write_text("obstacle: {height: 0.60, width: 0.05, length: 1.0, position: [0.8, 0]}\n")
    out = tmp_path / "m"
    result = run("plan", obstacle, "-o", out)
    assert result.exit_code == 3
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "infeasible" in lines[0] and "collides" in lines[0]
    assert not out.exists() or not any(out.iterdir())


def test_infeasible_json_reports_reason(tmp_path):
    obstacle = tmp_path / "wall.yaml"
    obstacle.write_text("obstacle: {height: 0.60, width: 0.05, length: 1.0, position: [0.8, 0]}\n")
    result = run("plan", obstacle, "-o", tmp_path / "m", "--json")
    assert result.exit_code == 3
    info = json.loads(result.stdout)
    assert info["feasible"] is False and "collides" in info["reason"]


@pytest.mark.parametrize("text, words", [
    ("obstacle: {height: -0.1, width: 0.05, length: 1.0, position: [0.8, 0]}\n",
     "obstacle.height: expected a positive length in metres, got -0.1"),
    ("obstacle: {height: 0.1, width: 0.05, length: 1.0}\n", "obstacle.position"),
    ("obstacle: {height: 0.1, width: 0.05, length: 1.0, position: [0.8, 0], mass: 3}\n",
     "unknown field"),
    ("obstacle: [\n", "valid YAML"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, text, words):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    result = run("plan", path, "-o", tmp_path / "m")
    assert result.exit_code == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0] and words in lines[0]
    assert "Traceback" not in result.output


def test_unknown_profile_exits_2(tmp_path):
    result = run("plan", SAMPLE, "-o", tmp_path / "m", "--profile", "nonesuch")
    assert result.exit_code == 2 and "profile" in result.stderr


def test_gains_parse_back_in_ini_layout(tmp_path):
    result = run("gains", "-o", tmp_path / "g.ini")
    assert result.exit_code == 0
    values = [float(v) for v in (tmp_path / "g.ini").read_text().split()]
    assert values[:3] == [0.814, 0.005, 1.6]
    assert len(values) == 3 + 3 + 1 + 320
    other = run("gains", "--com-height", "0.7").stdout.split()
    assert float(other[0]) == 0.7 and other[3:] != [str(v) for v in values[3:]]


def test_plot_json_names_the_figures(paper_plan, tmp_path):
    _, motion_dir = paper_plan
    result = run("plot", motion_dir, "-o", tmp_path / "plots", "--json")
    assert result.exit_code == 0, result.output
    info = json.loads(result.stdout)
    assert {"fig4_zmp_com", "fig5_arm_cog", "side_view", "joints_legs", "zmp_error",
            "top_view"} <= set(info["figures"])
    assert all(Path(p).is_file() for p in info["figures"].values())
    assert any("record_without_arms" in note for note in info["missing"])


@pytest.mark.parametrize("command", ["plot", "verify"])
def test_missing_motion_directory_exits_2(command, tmp_path):
    result = run(command, tmp_path / "nothing-here")
    assert result.exit_code == 2
    assert "plan.json" in result.stderr and "Traceback" not in result.output


def test_gains_json_and_bad_height():
    info = json.loads(run("gains", "--json").stdout)
    assert info["com_height"] == 0.814 and len(info["preview_gains"]) == 320
    assert len(info["state_gain"]) == 3 and info["integral_gain"] > 0
    bad = run("gains", "--com-height", "-1")
    assert bad.exit_code == 2 and "--com-height" in bad.stderr


def test_robot_build_regenerates_the_committed_urdf(tmp_path):
    import shutil

    robot_dir = tmp_path / "hrp2"
    shutil.copytree(ROOT / "robots" / "hrp2", robot_dir)
    (robot_dir / "hrp2.urdf").unlink()
    info = json.loads(run("robot", "build", robot_dir, "--json").stdout)
    assert Path(info["urdf"]).read_bytes() == (ROOT / "robots" / "hrp2" / "hrp2.urdf").read_bytes()
    (robot_dir / "model.yaml").write_text("name: broken\n")
    bad = run("robot", "build", robot_dir)
    assert bad.exit_code == 2 and "model.yaml" in bad.stderr and "Traceback" not in bad.output


def test_samples_lists_the_bundled_obstacles():
    info = json.loads(run("samples", "--json").stdout)
    rows = {row["name"]: row for row in info["samples"]}
    assert rows["paper-15x5"]["height"] == 0.15 and rows["paper-15x5"]["width"] == 0.05
    assert "paper-20x5" in run("samples").stdout


def test_plan_a_bundled_sample_by_name_from_an_empty_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = run("plan", "paper-15x5", "-o", "m", "--json")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "m" / "paper-15x5.pos").is_file()


def test_an_obstacle_file_without_robot_or_profile_uses_the_bundled_defaults(tmp_path):
    obstacle = tmp_path / "own.yaml"
    obstacle.write_text("obstacle: {height: 0.12, width: 0.05, length: 1.0, position: [0.8, 0]}\n")
    result = run("plan", obstacle, "-o", tmp_path / "m", "--json")
    assert result.exit_code == 0, result.output
    assert json.loads((tmp_path / "m" / "plan.json").read_text())["robot"]["name"] == "hrp2"


@pytest.mark.parametrize("args", [["plan"], ["gains", "--com-height", "abc"], ["nosuch"],
                                  ["plan", "paper-15x5", "--bogus"]])
def test_usage_errors_are_one_line_and_one_json_object(args):
    result = run(*args)
    assert result.exit_code == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "Usage" not in result.stderr
    as_json = run(*args, "--json")
    assert as_json.exit_code == 2
    info = json.loads(as_json.stdout)
    assert info["exit_code"] == 2 and info["error"]


def test_bad_input_with_json_prints_one_object(tmp_path):
    result = run("plan", tmp_path / "missing.yaml", "--json")
    assert result.exit_code == 2
    info = json.loads(result.stdout)
    assert info["exit_code"] == 2 and "missing.yaml" in info["error"]


def test_an_unwritable_output_is_one_line_exit_2():
    result = run("gains", "-o", "/proc/no/gains.ini")
    assert result.exit_code == 2
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.output


@pytest.mark.parametrize("budget", ["-1", "1001", "many"])
def test_a_search_budget_out_of_range_is_exit_2(budget, tmp_path):
    result = run("plan", "paper-15x5", "--search-budget", budget, "-o", tmp_path / "m", "--json")
    assert result.exit_code == 2 and "--search-budget" in json.loads(result.stdout)["error"]


def test_plan_json_says_whether_a_search_ran(paper_plan, tmp_path):
    info = json.loads(run("plan", "paper-15x5", "-o", tmp_path / "m", "--json").stdout)
    assert info["search"] is None and "profile.yaml" in info["files"]
