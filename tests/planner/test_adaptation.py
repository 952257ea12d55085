"""The adaptive step-over: feet clear of the ground, swings timed by their joint speeds, the
root lowered where a leg overstretches; each adaptation idempotent, so the effective profile
plans the same motion again."""

import dataclasses
import json
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from stepover_cli import plan
from stepover_cli.config import Obstacle, resolve_profile
from stepover_cli.config.profile_yaml import degrees_reading_back
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner import pipeline
from stepover_cli.planner.adaptation import (
    _factors,
    _in_degrees,
    adapted_rotations,
    for_obstacle,
    towering_heights,
    with_rules_spent,
)
from stepover_cli.planner.collision import segment_box_depth
from stepover_cli.planner.feasibility import search
from stepover_cli.planner.foot_splines import swing_trajectory
from stepover_cli.planner.trajectories import swing_knots_in_world
from stepover_cli.robot.geometry import (
    leg_and_sole_segments,
    rpy_to_matrix,
    sole_corners_in_world,
    sole_rotation,
)
from stepover_cli.robot.posture import configuration

GROUND = pipeline.GROUND_TOLERANCE
LOW = Obstacle(height=0.05, width=0.05, length=1.0, position=(0.8, 0.0))
PAPER = resolve_profile("paper")


def fixed(profile):
    """The profile with the adaptive motion off: the paper's own swings."""
    return dataclasses.replace(profile, step_over=dataclasses.replace(
        profile.step_over, adapt_rotations=False, adaptation_rounds=0))


def first_double_support(robot, obstacle, profile):
    crossing = pipeline.crossing_frame(obstacle, profile, robot.config.sole)
    still = pipeline.standing(robot)
    table = pipeline.delta_ds_table(robot, profile, pipeline.gains(profile.preview),
                                    crossing.box, still.com_ahead_of_root)
    problem = pipeline.feasibility_problem(robot, profile, crossing, still.root_height, table)
    return crossing.box, search(robot, problem, 1)[0]


def sole_heights(robot, box, steps, times, profile):
    """Per step-over swing: the lowest sole corner and the ankle point's height (m) on the
    samples of the swing."""
    out = {}
    for kind in ("over1", "over2"):
        step = steps.step(kind)
        knots, _ = swing_knots_in_world(step, box, robot.config.sole, 0.0, profile.step_over)
        inside = times[(times >= step.t_start) & (times <= step.t_end)]
        position, pitch, yaw = swing_trajectory(knots).evaluate(inside)
        corners = sole_corners_in_world(robot.config.sole, position, sole_rotation(pitch, yaw))
        out[kind] = corners[..., 2].min(1), position[:, 2]
    return out


@pytest.fixture(scope="module")
def low_swings(hrp2):
    box, ds = first_double_support(hrp2, LOW, PAPER)
    steps = pipeline.footsteps(ds, PAPER)
    times = pipeline.sample_times(steps, PAPER.preview, 0)
    adapted = adapted_rotations(steps, box, hrp2.config.sole, times, PAPER, GROUND)
    return box, steps, times, adapted


def test_the_papers_rotations_swing_the_heel_through_a_low_obstacles_ground(hrp2, low_swings):
    box, steps, times, _ = low_swings
    lowest, _ = sole_heights(hrp2, box, steps, times, PAPER)["over1"]
    assert lowest.min() < -0.005


def test_adapted_rotations_keep_every_sole_corner_lifted_with_the_ankle(hrp2, low_swings):
    box, steps, times, adapted = low_swings
    for lowest, ankle in sole_heights(hrp2, box, steps, times, adapted).values():
        assert np.all(lowest >= adapted.step_over.sole_lift * ankle - GROUND)
    for leg in ("leading", "trailing"):
        given, made = getattr(PAPER.step_over, leg), getattr(adapted.step_over, leg)
        for omega in ("omega1", "omega2"):
            before, after = getattr(given, omega), getattr(made, omega)
            assert abs(after) <= abs(before) and after * before >= 0.0
    assert adapted.step_over.leading.omega1 < PAPER.step_over.leading.omega1


def test_adapted_rotations_are_idempotent(hrp2, low_swings):
    box, steps, times, adapted = low_swings
    assert adapted_rotations(steps, box, hrp2.config.sole, times, adapted, GROUND) == adapted


def test_the_papers_swings_over_its_own_obstacle_need_no_rotation_change(hrp2):
    paper_box = Obstacle(height=0.15, width=0.05, length=1.0, position=(0.8, 0.0))
    box, ds = first_double_support(hrp2, paper_box, PAPER)
    steps = pipeline.footsteps(ds, PAPER)
    times = pipeline.sample_times(steps, PAPER.preview, 0)
    assert adapted_rotations(steps, box, hrp2.config.sole, times, PAPER, GROUND) == PAPER


@given(st.floats(-1.5, 1.5))
def test_an_adapted_angle_is_one_profile_yaml_writes_exactly(angle):
    degrees = degrees_reading_back(_in_degrees(angle), "an adapted rotation")
    assert math.radians(degrees) == _in_degrees(angle)
    assert abs(_in_degrees(angle) - angle) <= 1e-15


def test_retiming_gives_an_overused_part_the_time_it_needs_and_keeps_the_swing():
    durations = np.array([0.3, 0.5, 0.2, 0.5])
    factors = np.array(_factors(durations, np.array([0.5, 0.8, 1.5, 0.9]), 0.01, 9.7))
    new = factors / factors.sum() * durations.sum()
    assert factors.sum() == pytest.approx(9.7)
    assert new[2] >= 1.5 * durations[2] - 1e-12
    assert np.all(new >= np.array([0.5, 0.8, 1.5, 0.9]) * durations - 1e-12)


def test_when_the_needs_exceed_the_swing_the_parts_share_it_in_their_proportion():
    durations = np.array([0.3, 0.5, 0.2, 0.5])
    need = np.array([2.0, 1.0, 3.0, 1.0]) * durations
    factors = np.array(_factors(durations, need / durations, 0.01, 1.0))
    assert np.allclose(factors, need / need.sum())


def test_a_low_obstacle_the_fixed_swings_refuse_is_planned_inside_every_bound(hrp2):
    with pytest.raises(InfeasibleError):
        pipeline.plan_motion(hrp2, LOW, dataclasses.replace(
            fixed(PAPER), feasibility=dataclasses.replace(PAPER.feasibility,
                                                          motion_attempts=2)))
    made = pipeline.plan_motion(hrp2, LOW, PAPER)
    m = made.motion
    reserve = PAPER.verify.joint_utilisation_max
    speed = np.abs(np.gradient(m.joints, m.times, axis=0))
    assert np.all(speed <= reserve * hrp2.model.velocityLimit[hrp2.v_index] + 1e-9)
    assert made.profile.feasibility.step_length == made.double_support.step_length


def test_the_effective_profile_of_an_adapted_motion_plans_the_same_files(tmp_path):
    obstacle = tmp_path / "low.yaml"
    obstacle.write_text("obstacle:\n  height: 0.05\n  width: 0.05\n  length: 1.0\n"
                        "  position: [0.8, 0.0]\n")
    first = plan(obstacle, output=tmp_path / "a", name="m")
    record = json.loads((tmp_path / "a" / "plan.json").read_text())
    adapted = {k for k, v in record["parameters"].items() if v["source"] == "adapted"}
    assert {"feasibility.step_length", "feasibility.root_height",
            "step_over.leading.omega1"} <= adapted
    again = plan(obstacle, output=tmp_path / "b", name="m",
                 profile=tmp_path / "a" / "profile.yaml")
    assert again.plan.double_support.step_length == first.plan.double_support.step_length
    for f in ("m.pos", "m.zmp", "m.waist", "timeseries.csv", "profile.yaml"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f


@pytest.fixture(scope="module")
def trailing_ankle_round(hrp2):
    """The first round over 0.20 m x 0.05 m (the paper's simulation result) on the double
    support 0.475 m, root 0.645 m: its trailing ankle pitch passes HRP-2's -75 deg while the
    foot crosses the obstacle, the knee folded to 131 deg."""
    obstacle = Obstacle(height=0.20, width=0.05, length=1.0, position=(0.8, 0.0))
    profile = dataclasses.replace(PAPER, feasibility=dataclasses.replace(
        PAPER.feasibility, step_length=0.475, root_height=0.645))
    box, ds = first_double_support(hrp2, obstacle, profile)
    preview = pipeline.gains(profile.preview)
    pad = pipeline.padding(profile.preview, preview)
    still = pipeline.standing(hrp2)
    crossing = pipeline.crossing_frame(obstacle, profile, hrp2.config.sole)
    this = pipeline._one_round(hrp2, profile, crossing, ds, preview, still.root_height, pad)
    keep = slice(pad, None)
    return box, this, this.ref.times[keep], this.stages.q[keep], keep


def _trailing_ankle(robot, box, steps, profile, times, q, k):
    """The trailing leg's ankle pitch (rad) at sample ``k`` with ``profile``'s swing, the root
    where ``q`` has it."""
    from stepover_cli.config.robot_config import LEG_ROLES
    from stepover_cli.robot import root_rotation, solve_leg

    step = steps.step("over2")
    knots, _ = swing_knots_in_world(step, box, robot.config.sole, 0.0, profile.step_over)
    position, pitch, yaw = swing_trajectory(knots).evaluate(times[k:k + 1])
    solution = solve_leg(robot, step.side, q[k:k + 1], root_rotation(q[k:k + 1]), position,
                         sole_rotation(pitch, yaw))
    return float(solution.angles[0, LEG_ROLES.index("ankle_pitch")])


def test_the_ankle_step_brings_the_trailing_ankle_back_through_rotations_the_ground_allows(
        hrp2, trailing_ankle_round):
    """Eq. (A) over 0.20 m: the new foot rotations, re-solved through the leg IK with the root
    held, bring the worst trailing ankle sample at least half-way back to its -75 deg bound,
    and they are ones the ground rule leaves as they are (a rotation it would scale back
    towards flat does not count)."""
    from stepover_cli.planner.adaptation import refined

    box, this, times, q, keep = trailing_ankle_round
    steps, profile = this.steps, this.profile
    step = steps.step("over2")
    index = hrp2.pos_index[hrp2.joint_names.index(hrp2.config.leg(step.side).joint(
        "ankle_pitch"))]
    low = hrp2.model.lowerPositionLimit[index]
    inside = np.flatnonzero((times >= step.t_start) & (times <= step.t_end))
    k = inside[np.argmin(q[inside, index])]
    assert q[k, index] < low - np.radians(3.0)
    made = refined(hrp2, steps, box, this.ref.feet.cropped(keep), times, q, profile,
                   1e-6, GROUND, pipeline.CONTACT_TOLERANCE)
    assert made is not None
    before = _trailing_ankle(hrp2, box, steps, profile, times, q, k)
    after = _trailing_ankle(hrp2, box, steps, made, times, q, k)
    assert after - low > 0.5 * (before - low)
    sample_times = pipeline.sample_times(steps, profile.preview, 0)
    assert adapted_rotations(steps, box, hrp2.config.sole, sample_times, made,
                             GROUND).step_over.trailing == made.step_over.trailing


def test_rounds_end_when_they_stop_raising_the_worst_margin_and_the_best_is_reported(
        hrp2, monkeypatch):
    """Over 0.20 m x 0.05 m with the 0.15 m motion's timing and waist turn (no tall-obstacle
    rule) no double support of three plans. Within each, a round is refined further only
    while its worst normalised margin rises above every round before it (of this double
    support and of the ones before); each refusal reports its best round, and the whole
    refusal the best motion of all."""
    obstacle = Obstacle(height=0.20, width=0.05, length=1.0, position=(0.8, 0.0))
    profile = dataclasses.replace(
        PAPER, feasibility=dataclasses.replace(PAPER.feasibility, motion_attempts=3),
        step_over=dataclasses.replace(PAPER.step_over, tall=dataclasses.replace(
            PAPER.step_over.tall, height=None)))
    assess, over, guarded = pipeline.assessment, pipeline._plan_over, pipeline.assessed
    attempts, reported, in_guard = [], [], []

    def recorded(*args):
        found = assess(*args)
        if not in_guard:
            attempts[-1].append(found.objective)
        return found

    def guard_refusal(*args):
        in_guard.append(True)
        try:
            return guarded(*args)
        finally:
            in_guard.pop()

    def attempt(*args):
        attempts.append([])
        try:
            return over(*args)
        except InfeasibleError as exc:
            reported.append(exc.margin)
            raise

    monkeypatch.setattr(pipeline, "assessment", recorded)
    monkeypatch.setattr(pipeline, "assessed", guard_refusal)
    monkeypatch.setattr(pipeline, "_plan_over", attempt)
    with pytest.raises(InfeasibleError) as caught:
        pipeline.plan_motion(hrp2, obstacle, profile)
    rounds = profile.step_over.adaptation_rounds
    best = -math.inf
    for margins, margin in zip(attempts, reported, strict=True):
        assert 1 <= len(margins) <= rounds + 1
        assert all(b > a for a, b in zip(margins[:-2], margins[1:-1]))
        assert all(m > best for m in margins[:-1])
        ended = margins[-1]
        assert (len(margins) == rounds + 1 or ended <= max(margins[:-1], default=-math.inf)
                or ended <= best)
        assert margin == max(margins)
        best = max(best, margin)
    assert caught.value.margin == pytest.approx(best)


PAPER_SIMULATION = Obstacle(height=0.20, width=0.05, length=1.0, position=(0.8, 0.0))
"""The paper's simulation result (section VI): 0.20 m high, 0.05 m wide."""


def test_obstacles_from_the_tall_height_on_take_the_tall_step_over():
    tall = PAPER.step_over.tall
    for height, changed in ((tall.height - 1e-3, False), (tall.height, True), (0.20, True)):
        over = for_obstacle(PAPER, height, 0.05).step_over
        assert (over.single_support, over.waist_yaw) == (
            (tall.single_support, tall.waist_yaw) if changed
            else (PAPER.step_over.single_support, PAPER.step_over.waist_yaw))
        assert dataclasses.replace(over, single_support=PAPER.step_over.single_support,
                                   waist_yaw=PAPER.step_over.waist_yaw) == PAPER.step_over
    never = dataclasses.replace(PAPER, step_over=dataclasses.replace(
        PAPER.step_over, tall=dataclasses.replace(tall, height=None)))
    assert for_obstacle(never, 0.20, 0.05) == never


def test_obstacles_from_the_wide_width_on_lead_the_zmp_and_nothing_else():
    wide = PAPER.step_over.wide
    assert PAPER.step_over.zmp_lead == (0.0, 0.0)
    for width, changed in ((wide.width - 1e-3, False), (wide.width, True), (0.30, True)):
        over = for_obstacle(PAPER, 0.05, width).step_over
        assert over.zmp_lead == (wide.zmp_lead if changed else (0.0, 0.0))
        assert dataclasses.replace(over, zmp_lead=(0.0, 0.0)) == PAPER.step_over
    both = for_obstacle(PAPER, 0.20, 0.30).step_over
    assert (both.single_support, both.zmp_lead) == (PAPER.step_over.tall.single_support,
                                                    wide.zmp_lead)
    never = dataclasses.replace(PAPER, step_over=dataclasses.replace(
        PAPER.step_over, wide=dataclasses.replace(wide, width=None)))
    assert for_obstacle(never, 0.05, 0.30) == never
    led = for_obstacle(PAPER, 0.05, 0.30)
    assert for_obstacle(led, 0.05, 0.30) == led


def test_a_value_set_in_place_of_a_spent_rule_is_planned_as_set():
    """The search's start: the tall and wide rules' values with the rules off. Planning it
    takes the same single support, waist turn and lead as the rules give; a single support,
    waist turn and lead set in it afterwards (the search's) stay, where the rules would have
    overwritten them."""
    tall, wide = PAPER.step_over.tall, PAPER.step_over.wide
    spent = with_rules_spent(PAPER, 0.20, 0.30)
    assert for_obstacle(spent, 0.20, 0.30) == spent
    assert dataclasses.replace(spent.step_over, tall=tall, wide=wide) == \
        for_obstacle(PAPER, 0.20, 0.30).step_over
    assert (spent.step_over.tall.height, spent.step_over.wide.width) == (None, None)
    searched = dataclasses.replace(spent, step_over=dataclasses.replace(
        spent.step_over, single_support=2.1, waist_yaw=math.radians(40.0),
        zmp_lead=(0.09, 0.1)))
    over = for_obstacle(searched, 0.20, 0.30).step_over
    assert (over.single_support, over.waist_yaw, over.zmp_lead) == (
        2.1, math.radians(40.0), (0.09, 0.1))
    unspent = dataclasses.replace(searched, step_over=dataclasses.replace(
        searched.step_over, tall=tall, wide=wide))
    assert for_obstacle(unspent, 0.20, 0.30).step_over.single_support == tall.single_support


def test_only_a_rule_that_applies_is_spent():
    assert with_rules_spent(PAPER, 0.15, 0.05) is PAPER
    tall_only = with_rules_spent(PAPER, 0.20, 0.05).step_over
    assert tall_only.tall.height is None and tall_only.wide == PAPER.step_over.wide
    assert tall_only.zmp_lead == PAPER.step_over.zmp_lead


def test_a_towering_obstacle_blends_the_step_over_in_with_its_height():
    """Above towering.blend_from every value goes linearly from the tall rule's (the paper's
    where it sets none; the second leg's lift from the adaptive lift point) to the towering
    one, reached at towering.height and held above; the rules spent, so the effective
    profile plans the same again; at blend_from nothing blends."""
    tower, over = PAPER.step_over.towering, PAPER.step_over
    at_start = for_obstacle(PAPER, tower.blend_from, 0.05)
    assert at_start.step_over.single_support == over.tall.single_support
    assert at_start.step_over.towering == tower
    for height in (tower.height, tower.height + 0.05):
        top = for_obstacle(PAPER, height, 0.05)
        o = top.step_over
        assert (o.single_support, o.double_support, o.root_drop) == pytest.approx(
            (tower.single_support, tower.double_support, tower.root_drop), abs=1e-12)
        assert o.waist_yaw == pytest.approx(tower.waist_yaw, abs=1e-12)
        assert o.trailing.lift == pytest.approx(tower.trailing.lift, abs=1e-12)
        assert o.leading.time_factors == pytest.approx(tower.leading.time_factors, abs=1e-12)
        assert top.feasibility.step_length_extra == pytest.approx(tower.step_length_extra)
        assert (o.tall.height, o.wide.width, o.towering.height) == (None, None, None)
        assert for_obstacle(top, height, 0.05) == top
    halfway = for_obstacle(PAPER, 0.5 * (tower.blend_from + tower.height), 0.05)
    o = halfway.step_over
    assert o.single_support == pytest.approx(0.5 * (over.tall.single_support
                                                   + tower.single_support))
    assert o.waist_yaw == pytest.approx(0.5 * (over.tall.waist_yaw + tower.waist_yaw))
    assert o.trailing.lift == pytest.approx(tuple(0.5 * (a + b) for a, b in zip(
        over.lift_point, tower.trailing.lift)))
    assert halfway.feasibility.root_height_span == pytest.approx(
        0.5 * (PAPER.feasibility.root_height_span + tower.root_height_span))
    for angle in (o.waist_yaw, o.chest_pitch, o.arm_pitch_back, o.leading.omega1,
                  o.trailing.omega2):
        assert math.radians(degrees_reading_back(angle, "blended")) == angle
    assert with_rules_spent(PAPER, 0.24, 0.05) == for_obstacle(PAPER, 0.24, 0.05)
    never = dataclasses.replace(PAPER, step_over=dataclasses.replace(
        over, towering=dataclasses.replace(tower, height=None)))
    assert for_obstacle(never, 0.25, 0.05).step_over.single_support == over.tall.single_support


def test_the_towering_blends_tried_go_from_the_obstacles_height_up_to_the_towering_one():
    tower = PAPER.step_over.towering
    assert towering_heights(tower, 0.22) == pytest.approx(
        [0.22, 0.225, 0.23, 0.235, 0.24, 0.245, 0.25])
    for outside in (0.15, tower.blend_from, tower.height, 0.30):
        assert towering_heights(tower, outside) == [outside]
    assert towering_heights(dataclasses.replace(tower, height=None), 0.22) == [0.22]


def test_a_refused_blend_gives_way_to_the_next_taller_and_the_closest_refusal_is_named(
        hrp2, monkeypatch):
    tried = []

    def refusing(robot, obstacle, profile, still, preview):
        tried.append(profile.step_over.single_support)
        raise InfeasibleError(f"refused {len(tried)}", bound="joint range",
                              margin=-0.1 if len(tried) == 3 else -0.5)

    monkeypatch.setattr(pipeline, "_plan_ruled", refusing)
    obstacle = Obstacle(height=0.23, width=0.05, length=1.0, position=(0.8, 0.0))
    with pytest.raises(InfeasibleError) as caught:
        pipeline.plan_motion(hrp2, obstacle, PAPER)
    assert tried == sorted(tried) and len(tried) == 5
    assert tried[0] == pytest.approx(for_obstacle(PAPER, 0.23, 0.05).step_over.single_support)
    assert tried[-1] == pytest.approx(PAPER.step_over.towering.single_support)
    assert str(caught.value).startswith("refused 3 (the closest of the towering step-overs "
                                        "blended for 5 heights from 0.230 m up)")
    assert caught.value.margin == -0.1


def test_the_effective_profile_of_a_towering_motion_plans_the_same_files(tmp_path):
    first = plan("paper-25x5", output=tmp_path / "a", name="m")
    over = first.profile.step_over
    assert (over.tall.height, over.towering.height) == (None, None)
    assert over.single_support == PAPER.step_over.towering.single_support
    plan("paper-25x5", output=tmp_path / "b", name="m", profile=tmp_path / "a" / "profile.yaml")
    for f in ("m.pos", "m.zmp", "m.waist", "timeseries.csv", "profile.yaml"):
        assert (tmp_path / "a" / f).read_bytes() == (tmp_path / "b" / f).read_bytes(), f


WIDE_LOW = Obstacle(height=0.02, width=0.20, length=1.0, position=(0.8, 0.0))
"""A low, wide obstacle: the step over it is 0.50 m long (0.26 m with its margins)."""


def test_a_wide_obstacle_plans_with_the_hip_led_over_the_landing_foot(hrp2):
    """Over 0.02 m x 0.20 m the ZMP is led forward on the rear foot while the first leg
    swings and back on the front foot while the second swings (the paper profile's 0.06 m and
    0.08 m), inside the support polygon; the hip is then
    within reach of the landing foot at touch-down and of the lifting foot at lift-off, both
    knees stay above q_min, every leg joint keeps the speed reserve. With the ZMP in the
    middle of each foot (no wide-obstacle rule) the same obstacle is refused."""
    made = pipeline.plan_motion(hrp2, WIDE_LOW, PAPER)
    over = made.profile.step_over
    assert over.zmp_lead == over.wide.zmp_lead
    m, sole = made.motion, hrp2.config.support_polygon
    for kind, sign in (("over1", 1.0), ("over2", -1.0)):
        step = made.footsteps.step(kind)
        inside = (m.times > step.t_start + 1e-9) & (m.times < step.t_end - 1e-9)
        along = (m.zmp_ref[inside] - step.stance.xy) @ [math.cos(step.stance.yaw),
                                                       math.sin(step.stance.yaw)]
        lead = over.zmp_lead[0] if kind == "over1" else over.zmp_lead[1]
        assert along == pytest.approx(sole.centre_x + sign * lead, abs=1e-9)
        assert (along < sole.ankle_to_tip).all() and (along > -sole.heel_to_ankle).all()
    for _side, knee in m.knee.items():
        assert knee.min() >= hrp2.config.knee_min - 1e-6
    speed = np.abs(np.gradient(m.joints, m.times, axis=0))
    reserve = PAPER.verify.joint_utilisation_max
    assert np.all(speed <= reserve * hrp2.model.velocityLimit[hrp2.v_index] + 1e-9)
    centred = dataclasses.replace(PAPER, step_over=dataclasses.replace(
        PAPER.step_over, wide=dataclasses.replace(PAPER.step_over.wide, width=None)))
    with pytest.raises(InfeasibleError):
        pipeline.plan_motion(hrp2, WIDE_LOW, pipeline.pinned(centred, made.double_support))


def test_a_lead_taking_the_zmp_off_the_foot_is_refused_as_input(hrp2):
    from stepover_cli.errors import InputError

    sole = hrp2.config.support_polygon
    too_far = dataclasses.replace(PAPER, step_over=dataclasses.replace(
        PAPER.step_over, wide=dataclasses.replace(
            PAPER.step_over.wide, zmp_lead=(sole.ankle_to_tip - sole.centre_x, 0.0))))
    with pytest.raises(InputError, match="step_over.wide.zmp_lead"):
        pipeline.plan_motion(hrp2, WIDE_LOW, too_far)
    back = dataclasses.replace(PAPER, step_over=dataclasses.replace(
        PAPER.step_over, zmp_lead=(0.0, sole.heel_to_ankle + sole.centre_x + 1e-3)))
    with pytest.raises(InputError, match="step_over.zmp_lead"):
        pipeline.plan_motion(hrp2, LOW, back)


def test_the_papers_simulation_result_plans_with_the_second_foot_rising_behind_itself(hrp2):
    """Over 0.20 m x 0.05 m the second leg gets the lift point: its foot goes back behind its
    lift-off before P1, its shank and calf stay out of the safety box (1 mm of touching) from
    lift-off to P1, and every leg joint keeps the speed reserve. Without the lift point, or
    with the 0.15 m motion's timing and waist turn, the same obstacle is refused on the
    double support the rules planned on."""
    made = pipeline.plan_motion(hrp2, PAPER_SIMULATION, PAPER)
    over = made.profile.step_over
    assert over.trailing.lift == PAPER.step_over.lift_point
    assert over.single_support == over.tall.single_support
    m, step = made.motion, made.footsteps.step("over2")
    t1 = step.t_start + (step.t_end - step.t_start) * over.trailing.time_factors[0] / sum(
        over.trailing.time_factors)
    rising = (m.times >= step.t_start) & (m.times <= t1)
    assert m.feet_position[step.side][rising, 0].min() < step.start.x - 0.03
    q = configuration(hrp2, m.root_xyz, rpy_to_matrix(m.root_rpy), m.joints)
    shanks = leg_and_sole_segments(hrp2, q[rising]).of_parts(("shin", "calf"))
    mine = [j for j, i in enumerate(shanks.ids) if i.side == step.side]
    depth = segment_box_depth(shanks.start[:, mine], shanks.end[:, mine], made.box)
    assert depth.max() <= pipeline.CONTACT_TOLERANCE
    speed = np.abs(np.gradient(m.joints, m.times, axis=0))
    reserve = PAPER.verify.joint_utilisation_max
    assert np.all(speed <= reserve * hrp2.model.velocityLimit[hrp2.v_index] + 1e-9)
    paper = PAPER.step_over
    for refused in (dataclasses.replace(paper, lift_point=(0.0, 0.0, 0.0)),
                    dataclasses.replace(paper, tall=dataclasses.replace(paper.tall,
                                                                        height=None))):
        with pytest.raises(InfeasibleError):
            pipeline.plan_motion(hrp2, PAPER_SIMULATION, pipeline.pinned(
                dataclasses.replace(PAPER, step_over=refused), made.double_support))


def test_the_papers_own_obstacle_keeps_its_timing_waist_turn_and_second_swing(hrp2):
    """Over 0.15 m x 0.05 m the second leg's shank stays out of the safety box without a lift
    point and the obstacle is below the tall height: the paper's 1.5 s, 25 deg and data sets
    (7) are kept."""
    made = pipeline.plan_motion(hrp2, Obstacle(height=0.15, width=0.05, length=1.0,
                                               position=(0.8, 0.0)), PAPER)
    over = made.profile.step_over
    assert over.trailing.lift[2] == 0.0
    assert (over.single_support, over.waist_yaw) == (PAPER.step_over.single_support,
                                                     PAPER.step_over.waist_yaw)
