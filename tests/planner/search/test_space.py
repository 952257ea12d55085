"""The search space: the step-over parameters only, inside the robot's ranges."""

import math
from pathlib import Path

import pytest

from stepover_cli.config import load_profile
from stepover_cli.config.profile import Profile
from stepover_cli.planner.search.sources import parameter_sources
from stepover_cli.planner.search.space import STEP_OVER_SPACE, Choice, apply, value_of
from stepover_cli.robot.posture import half_sitting_joints

ROOT = Path(__file__).resolve().parents[3]
PAPER = load_profile(ROOT / "profiles" / "paper.yaml")
BY_NAME = {d.name: d for d in STEP_OVER_SPACE}


def field_of(name: str) -> str:
    """The profile field of a dimension's name (a time factor's is its leg's time_factors)."""
    return name.split("[")[0]


def test_the_space_holds_the_step_over_parameters_the_issue_lists():
    names = set(BY_NAME)
    for leg in ("leading", "trailing"):
        assert {f"step_over.{leg}.time_factors[{i}]" for i in range(4)} <= names
        assert {f"step_over.{leg}.omega1", f"step_over.{leg}.omega2"} <= names
    assert {"step_over.single_support", "step_over.double_support",
            "step_over.swing_cap_above_box", "step_over.waist_yaw", "step_over.arm_pitch_back",
            "step_over.zmp_at_sole_centre", "feasibility.root_height_span"} <= names


def test_no_robot_limit_safety_margin_or_check_is_searched():
    for d in STEP_OVER_SPACE:
        assert d.path[0] in ("step_over", "feasibility"), d.name
        value_of(Profile(), d.path)  # a profile field: robot limits are no profile field
    assert not {"feasibility.step_length_max", "feasibility.motion_attempts"} & set(BY_NAME)


def test_every_range_is_a_range_and_holds_the_paper_value():
    for d in STEP_OVER_SPACE:
        start = value_of(PAPER, d.path)
        if isinstance(d, Choice):
            assert start in d.options
            continue
        assert d.low < d.high and (d.low > 0 or not d.log)
        if start is None:  # a field the paper leaves to the planner (the pinned step)
            continue
        assert d.to_profile(d.low) <= start <= d.to_profile(d.high), d.name
        assert d.unit in ("s", "m", "deg", "1") and d.doc


def test_amplitudes_stay_inside_the_robots_joint_ranges(hrp2):
    model = hrp2.model

    def joint_range(name):
        index = model.joints[model.getJointId(name)].idx_q
        return model.lowerPositionLimit[index], model.upperPositionLimit[index]

    chest_low, chest_high = joint_range(hrp2.chest_joint("yaw"))
    waist = BY_NAME["step_over.waist_yaw"]
    assert chest_low <= -waist.to_profile(waist.high) and waist.to_profile(waist.high) <= chest_high
    arm = BY_NAME["step_over.arm_pitch_back"]
    half_sitting = dict(zip(hrp2.joint_names, half_sitting_joints(hrp2)))
    for shoulder in hrp2.shoulder_pitch_joints:
        assert half_sitting[shoulder] + arm.to_profile(arm.high) <= joint_range(shoulder)[1] + 1e-12


def test_apply_changes_exactly_the_named_fields():
    values = {BY_NAME["step_over.single_support"]: 1.8,
              BY_NAME["step_over.trailing.time_factors[1]"]: 4.0,
              BY_NAME["step_over.leading.omega1"]: 30.0,
              BY_NAME["step_over.zmp_at_sole_centre"]: False}
    searched = apply(PAPER, values)
    sources = parameter_sources(PAPER, searched, searched)
    changed = {name for name, entry in sources.items() if entry["source"] == "searched"}
    assert changed == {field_of(d.name) for d in values}
    assert searched.step_over.trailing.time_factors == (3.0, 4.0, 1.0, 3.0)
    assert searched.step_over.leading.omega1 == pytest.approx(math.pi / 6)
    assert searched.step_over.leading.omega2 == PAPER.step_over.leading.omega2


def test_every_corner_of_the_space_is_a_profile_the_loader_accepts():
    """check_consistent (in apply) wants every part of a swing two samples long at least: the
    shortest part is one factor at its low against three at their high in the shortest swing."""
    lows = {d: d.options[0] if isinstance(d, Choice) else d.low for d in STEP_OVER_SPACE}
    highs = {d: d.options[-1] if isinstance(d, Choice) else d.high for d in STEP_OVER_SPACE}
    shortest = dict(highs)
    shortest[BY_NAME["step_over.single_support"]] = BY_NAME["step_over.single_support"].low
    shortest[BY_NAME["step_over.leading.time_factors[0]"]] = 0.5
    for corner in (lows, highs, shortest):
        apply(PAPER, corner)
