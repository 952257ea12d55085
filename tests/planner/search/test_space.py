"""The search space: the step-over parameters only, inside the robot's ranges."""

import math
from pathlib import Path

import pytest

from stepover_cli.config import load_profile
from stepover_cli.config.profile import Profile
from stepover_cli.config.profile_yaml import profile_to_yaml
from stepover_cli.errors import InputError
from stepover_cli.planner.foot_splines import lift_point
from stepover_cli.planner.pipeline import check_zmp_lead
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
        if d.path[-2:] == ("lift", 0) and value_of(PAPER, d.path[:-1])[2] == 0.0:
            continue  # no lift point (height 0): its time is no value of the motion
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


NEW = {"step_over.root_drop": ("step_over", "root_drop"),
       "step_over.zmp_lead[0]": ("step_over", "zmp_lead", 0),
       "step_over.zmp_lead[1]": ("step_over", "zmp_lead", 1),
       "step_over.hip_rise[0]": ("step_over", "hip_rise", 0),
       "step_over.hip_rise[1]": ("step_over", "hip_rise", 1),
       "step_over.trailing.lift[0]": ("step_over", "trailing", "lift", 0),
       "step_over.trailing.lift[1]": ("step_over", "trailing", "lift", 1),
       "step_over.trailing.lift[2]": ("step_over", "trailing", "lift", 2)}
"""The hip lowering and lead, the ZMP placement and the second leg's lift point: by name,
the profile field each one sets."""


def test_the_hip_the_zmp_placement_and_the_lift_point_are_searched():
    assert {name: BY_NAME[name].path for name in NEW} == NEW


def test_a_trials_hip_zmp_and_lift_values_read_back_from_yaml_bit_for_bit(tmp_path):
    """Values as a sampler draws them (no round figures), written as the effective profile
    beside a motion, read back as the same numbers in the fields the dimensions name."""
    values = {BY_NAME["step_over.root_drop"]: 0.034917623841,
              BY_NAME["step_over.zmp_lead[0]"]: 0.0966012387,
              BY_NAME["step_over.zmp_lead[1]"]: 0.093511110001,
              BY_NAME["step_over.hip_rise[0]"]: 0.08160000000000001,
              BY_NAME["step_over.hip_rise[1]"]: 0.28049999999999997,
              BY_NAME["step_over.trailing.lift[0]"]: 0.6027,
              BY_NAME["step_over.trailing.lift[1]"]: 0.0582,
              BY_NAME["step_over.trailing.lift[2]"]: 0.7778}
    searched = apply(PAPER, values)
    path = tmp_path / "profile.yaml"
    path.write_text(profile_to_yaml(searched), encoding="utf-8")
    back = load_profile(path)
    assert back.step_over == searched.step_over
    for d, value in values.items():
        assert value_of(back, d.path) == value, d.name
    assert back.step_over.trailing.lift == (0.6027, 0.0582, 0.7778)
    assert back.step_over.leading.lift == PAPER.step_over.leading.lift


def test_the_zmp_lead_range_keeps_the_zmp_on_hrp2s_sole_centred_and_refused_under_the_ankle(hrp2):
    """The largest leads keep the led ZMP 1 cm inside HRP-2's 0.24 m sole from its middle;
    from beneath the ankle the 0.11 m back lead passes its heel (0.10 m), an input refusal."""
    sole = hrp2.config.sole
    high = {BY_NAME["step_over.zmp_lead[0]"]: 0.11, BY_NAME["step_over.zmp_lead[1]"]: 0.11}
    centred = apply(PAPER, high)
    check_zmp_lead(sole, centred)
    assert sole.ankle_to_tip - (sole.centre_x + 0.11) == pytest.approx(0.01)
    assert (sole.centre_x - 0.11) + sole.heel_to_ankle == pytest.approx(0.01)
    under_ankle = apply(PAPER, {**high, BY_NAME["step_over.zmp_at_sole_centre"]: False})
    with pytest.raises(InputError, match="step_over.zmp_lead"):
        check_zmp_lead(sole, under_ankle)


def test_every_lift_point_of_the_space_lies_inside_lift_off_to_p1_behind_the_foot():
    """The lift point's knot (planner/foot_splines.py) falls strictly between t0 and t1, no
    further forward than the lift-off point and no higher than P1, for every corner."""
    t0, t1, x_start, z_p1 = 4.0, 4.6, 0.35, 0.28
    names = [f"step_over.trailing.lift[{i}]" for i in range(3)]
    for corner in ((0.1, 0.0, 1e-6), (0.9, 0.10, 1.0), (0.1, 0.10, 1.0), (0.9, 0.0, 1e-6)):
        leg = apply(PAPER, {BY_NAME[n]: v for n, v in zip(names, corner)}).step_over.trailing
        t, x, z = lift_point(t0, t1, x_start, z_p1, leg)
        assert t0 < t < t1 and x <= x_start and 0.0 < z <= z_p1
    assert lift_point(t0, t1, x_start, z_p1, PAPER.step_over.trailing) is None

