"""The inputs a motion directory was planned with are found from wherever it is read."""

import dataclasses

from stepover_cli.config import load_profile, profile_file
from stepover_cli.motion.planned_robot import planned_profile
from stepover_cli.motion.readers import PROFILE_FILE, read_motion
from stepover_cli.motion.writers import write_motion
from stepover_cli.planner.search.choose import Chosen


def test_a_profile_given_by_a_relative_path_is_the_motions_own_from_anywhere(
        paper_plan, tmp_path, monkeypatch):
    """Planned with ``--profile slow.yaml`` in one folder, read from another: the profile is
    the effective one the directory holds, with the values it was planned with."""
    planned = paper_plan[0]
    slow = dataclasses.replace(planned.plan.profile, name="slow")
    slow = dataclasses.replace(slow, verify=dataclasses.replace(slow.verify, sim_rate=600.0))
    written = tmp_path / "planned-here"
    written.mkdir()
    monkeypatch.chdir(written)
    plan = dataclasses.replace(planned.plan, profile=slow)
    write_motion(Chosen(plan, slow, slow, None), planned.robot, written / "motion",
                 "m", {"obstacle_file": "x.yaml", "robot": "hrp2", "profile": "slow.yaml"})
    monkeypatch.chdir(tmp_path)
    found = planned_profile(read_motion(written / "motion"))
    assert found.name == "slow"
    assert found.verify.sim_rate == 600.0
    assert found.step_over == slow.step_over


def test_a_directory_without_its_profile_takes_the_one_plan_json_names(paper_plan, tmp_path):
    planned = paper_plan[0]
    plan = planned.plan
    write_motion(Chosen(plan, plan.profile, plan.profile, None), planned.robot,
                 tmp_path / "motion", "m",
                 {"obstacle_file": "x.yaml", "robot": "hrp2", "profile": "paper"})
    (tmp_path / "motion" / PROFILE_FILE).unlink()
    found = planned_profile(read_motion(tmp_path / "motion"))
    assert found == load_profile(profile_file("paper"))
