"""stepover verify on the paper's sample motion and on the robot standing still: the checks,
the report and the physics of the measured signals."""

import json
from dataclasses import replace

import numpy as np
import pytest

from stepover_cli.errors import InputError
from stepover_cli.motion.readers import read_record
from stepover_cli.motion.timeseries import read_timeseries
from stepover_cli.verification import verify_motion

from .conftest import copy_motion, stand_still, write_record

STANDING = 1.5
"""s of standing still simulated."""


@pytest.fixture(scope="module")
def verified_motion(sample_motion, shared_simulation):
    """A copy of the sample, verified: the one simulation of the sample in the test run
    (shared with the README's commands)."""
    return copy_motion(sample_motion, "verified")


@pytest.fixture(scope="module")
def sample_report(verified_motion):
    return verify_motion(verified_motion, progress=False)


@pytest.fixture(scope="module")
def standing(sample_motion):
    directory = copy_motion(sample_motion, "standing")
    stand_still(directory, STANDING)
    return directory, verify_motion(directory, stabilizer=True, progress=False)


def test_sample_passes_every_check(sample_report):
    assert [(c.name, c.value, c.detail) for c in sample_report.failed()] == []
    assert sample_report.passed


def test_sample_stays_up_clear_of_the_obstacle_and_on_its_plan(sample_report):
    """The physics the plan promises, each figure well inside its bound."""
    checks = {c.name: c for c in sample_report.checks}
    assert checks["root height error"].value < 0.01
    assert checks["obstacle contact"].value == 0.0
    assert checks["self collision"].value == 0.0
    assert checks["sole below ground"].value < 0.001
    assert checks["obstacle clearance"].value > 0.02
    assert checks["support margin"].value > 0.02
    assert checks["ZMP error RMS"].value < 0.005
    assert checks["final foot error"].value < 0.005
    assert sample_report.run["fell_at"] is None


def test_report_json_lists_every_check_with_its_figures(verified_motion, sample_report):
    document = json.loads((verified_motion / "verify" / "report.json").read_text())
    assert document == sample_report.to_dict()
    assert len(document["checks"]) == len(sample_report.checks) >= 20
    for check in document["checks"]:
        assert {"name", "value", "threshold", "unit", "passed"} <= set(check)
        assert isinstance(check["passed"], bool) and check["unit"]
        assert check["passed"] == (check["value"] <= check["threshold"] if check["bound"] == "max"
                                   else check["value"] >= check["threshold"])
    assert document["passed"] == all(c["passed"] for c in document["checks"])
    settings = document["settings"]
    assert settings["sim_rate"] == 600.0 and settings["stabilizer"] == {"on": False}
    assert {"position_gain", "velocity_gain"} <= set(settings["servo"])
    assert {"pybullet_api", "pybullet", "stepover"} <= set(settings["versions"])


def test_report_files_are_written_and_linked(verified_motion, sample_report):
    folder = verified_motion / "verify"
    names = {p.name for p in sample_report.files}
    assert names == {p.name for p in folder.iterdir()}
    assert {"report.json", "report.md", "timeseries.csv", "zmp.png", "snapshots.png"} <= names
    markdown = (folder / "report.md").read_text()
    for name in names - {"report.md"}:
        assert f"({name})" in markdown
    assert not [p for p in verified_motion.iterdir() if p.name.startswith(".verify")]


def test_snapshots_are_taken_every_064_s_over_the_step_over(verified_motion, sample_report):
    record = read_record(verified_motion)
    times = np.array(sample_report.run["snapshots"])
    assert times[0] == pytest.approx(record.footstep("pre").t_start)
    np.testing.assert_allclose(np.diff(times), 0.64)
    assert times[-1] <= record.footstep("post").t_end < times[-1] + 0.64


def test_contact_forces_move_the_centre_of_mass(verified_motion, sample_report):
    """Newton on the measured signals: the contact forces equal m (a_com - g); a wrong sign of
    the friction forces or of the normal would break it."""
    series = read_timeseries(verified_motion / "verify" / "timeseries.csv")
    mass = sample_report.run["robot_weight"] / 9.81
    dt = series["t"][1] - series["t"][0]
    force = np.column_stack([series[f"right_force_{a}"] + series[f"left_force_{a}"]
                             for a in "xyz"])
    com = np.column_stack([series[f"com_{a}"] for a in "xyz"])
    acceleration = (com[2:] - 2 * com[1:-1] + com[:-2]) / dt**2
    expected = mass * (acceleration + [0.0, 0.0, 9.81])
    window = np.ones(9) / 9
    smooth = np.column_stack([np.convolve(force[1:-1, i] - expected[:, i], window, "valid")
                              for i in range(3)])
    assert np.abs(smooth[:, :2]).max() < 15.0
    assert np.sqrt(np.mean(smooth[:, 2] ** 2)) < 10.0


def test_standing_zmp_is_the_centre_of_mass_projection(standing):
    directory, report = standing
    series = read_timeseries(directory / "verify" / "timeseries.csv")
    zmp = np.column_stack([series["zmp_x"], series["zmp_y"]])
    com = np.column_stack([series["com_x"], series["com_y"]])
    assert np.abs(zmp - com).max() < 0.003
    weight = series["right_force_z"] + series["left_force_z"]
    np.testing.assert_allclose(weight, report.run["robot_weight"], rtol=0.01)


def test_standing_passes_with_the_stabilizer_reported_on(standing):
    _, report = standing
    assert report.passed, [c.name for c in report.failed()]
    assert report.settings["stabilizer"]["on"] is True
    assert report.run["simulated_time"] == pytest.approx(STANDING + 2.0)


def test_bad_inputs_are_input_errors(sample_motion, tmp_path):
    with pytest.raises(InputError):
        verify_motion(tmp_path / "nowhere", progress=False)
    with pytest.raises(InputError):
        verify_motion(sample_motion, profile="no-such-profile", progress=False)
    broken = copy_motion(sample_motion, "broken")
    (broken / "plan.json").write_text("{not json")
    with pytest.raises(InputError):
        verify_motion(broken, progress=False)


def test_a_motion_planned_for_another_urdf_is_refused(sample_motion):
    """The robot found is not the one planned with: its URDF's sha256 differs from
    plan.json's robot_fingerprint, so the simulation would play the motion on another body."""
    other = copy_motion(sample_motion, "other-urdf")
    record = read_record(other)
    write_record(other, replace(record, robot=replace(record.robot, fingerprint="0" * 64)))
    with pytest.raises(InputError, match="robot_fingerprint"):
        verify_motion(other, progress=False)
