"""The motion directory is written whole and read back checked: a re-plan leaves nothing of
the previous motion, a folder of other files is never replaced, files that disagree are
refused."""

import dataclasses
import json
import shutil

import numpy as np
import pytest

from stepover_cli.errors import InputError
from stepover_cli.motion import hrpsys
from stepover_cli.motion.hrpsys import read_sequence, write_sequence
from stepover_cli.motion.readers import read_motion
from stepover_cli.motion.writers import write_motion
from stepover_cli.planner.search.choose import Chosen

INPUTS = {"obstacle_file": "paper-15x5.yaml", "robot": "hrp2", "profile": "paper"}


@pytest.fixture(scope="module")
def planned(paper_plan):
    return paper_plan[0]


def write(planned, directory, basename="m"):
    plan = planned.plan
    return write_motion(Chosen(plan, plan.profile, plan.profile, None), planned.robot,
                        directory, basename, INPUTS)


def test_the_written_directory_reads_back_as_the_planned_motion(planned, tmp_path):
    directory = tmp_path / "motion"
    files = write(planned, directory)
    assert files == sorted(directory.iterdir())
    motion = read_motion(directory)
    m = planned.plan.motion
    np.testing.assert_allclose(motion.times, m.times, atol=1e-12)
    np.testing.assert_allclose(motion.pos, m.joints, atol=1e-9)
    np.testing.assert_allclose(motion.motion.com, m.com, atol=1e-9)
    assert motion.record.joint_names == planned.robot.joint_names
    urdf = (directory / motion.record.robot.urdf).resolve()
    assert urdf == planned.robot.config.urdf_path.resolve()


def test_a_re_plan_replaces_the_directory_as_a_whole(planned, tmp_path):
    """The old report and plots describe the old motion: they go with it, as does a motion
    file of another name."""
    directory = tmp_path / "motion"
    write(planned, directory, basename="old")
    (directory / "verify").mkdir()
    (directory / "verify" / "report.json").write_text("{}")
    (directory / "plots").mkdir()
    files = write(planned, directory, basename="new")
    assert sorted(p.name for p in directory.iterdir()) == sorted(p.name for p in files) == [
        "new.pos", "new.waist", "new.zmp", "plan.json", "profile.yaml", "timeseries.csv"]
    assert [p.name for p in tmp_path.iterdir()] == ["motion"], "staging left behind"


def test_a_folder_of_other_files_is_never_replaced(planned, tmp_path):
    documents = tmp_path / "Documents"
    documents.mkdir()
    (documents / "thesis.tex").write_text("keep me")
    with pytest.raises(InputError, match="plan.json") as caught:
        write(planned, documents)
    assert caught.value.exit_code == 2
    assert [p.name for p in documents.iterdir()] == ["thesis.tex"]
    empty = tmp_path / "empty"
    empty.mkdir()
    assert write(planned, empty)


def test_a_failed_write_keeps_the_previous_motion(planned, tmp_path, monkeypatch):
    directory = tmp_path / "motion"
    write(planned, directory)
    before = {p.name: p.read_bytes() for p in directory.iterdir()}

    def fail(*_args, **_kwargs):
        raise OSError("disk full")

    monkeypatch.setattr(hrpsys, "format_table", fail)
    with pytest.raises(OSError, match="disk full"):
        write(planned, directory, basename="other")
    assert {p.name: p.read_bytes() for p in directory.iterdir()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["motion"]


@pytest.fixture
def copy(paper_plan, tmp_path):
    directory = tmp_path / "motion"
    shutil.copytree(paper_plan[1], directory, ignore=shutil.ignore_patterns("verify", "plots"))
    document = json.loads((directory / "plan.json").read_text())
    for key in ("urdf", "config"):
        document["robot"][key] = str((paper_plan[1] / document["robot"][key]).resolve())
    (directory / "plan.json").write_text(json.dumps(document))
    return directory, document


@pytest.mark.parametrize("name", ["../m.pos", "/etc/passwd", "sub/m.pos", ".."])
def test_file_names_must_stay_inside_the_directory(copy, name):
    directory, document = copy
    document["files"]["pos"] = name
    (directory / "plan.json").write_text(json.dumps(document))
    with pytest.raises(InputError, match="files.pos: expected a plain file name"):
        read_motion(directory)


def test_files_that_disagree_on_their_samples_are_refused(copy):
    directory, document = copy
    path = directory / document["files"]["zmp"]
    times, values = read_sequence(path)
    write_sequence(path, times[:-1], values[:-1])
    with pytest.raises(InputError, match=document["files"]["zmp"]) as caught:
        read_motion(directory)
    assert f"{len(times) - 1} samples" in str(caught.value)


def test_the_effective_profile_and_each_parameters_source_are_written(planned, tmp_path):
    from stepover_cli.config import load_profile
    from stepover_cli.motion.readers import read_record
    from stepover_cli.planner.search.optimise import SearchResult

    effective = planned.plan.profile
    given = dataclasses.replace(effective, feasibility=dataclasses.replace(
        effective.feasibility, step_length=None, root_height=None))
    searched = dataclasses.replace(given, feasibility=dataclasses.replace(
        given.feasibility, motion_attempts=3))
    plan = dataclasses.replace(planned.plan, profile=dataclasses.replace(
        effective, feasibility=dataclasses.replace(effective.feasibility, motion_attempts=3)))
    result = SearchResult(best_profile=searched, best_objective=0.0, best_payload=plan,
                          best_trial=4, trials=(), seed=7, sampler="tpe", until="feasible",
                          budget=9)
    directory = tmp_path / "m"
    write_motion(Chosen(plan, given, searched, result), planned.robot, directory, "m", INPUTS)
    assert load_profile(directory / "profile.yaml") == plan.profile
    record = read_record(directory)
    parameters = record.parameters
    assert parameters["feasibility.motion_attempts"].source == "searched"
    assert parameters["feasibility.motion_attempts"].value == 3
    assert parameters["feasibility.step_length"].source == "adapted"
    assert parameters["feasibility.step_length"].value == plan.double_support.step_length
    assert parameters["preview.dt"].source == "profile"
    assert (record.search.best_trial, record.search.seed, record.search.budget) == (4, 7, 9)
