"""End to end on the paper's obstacle: geometry, bounds and ZMP of the planned motion."""

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest

from stepover_cli.motion.hrpsys import read_pos, read_waist, read_zmp
from stepover_cli.planner.collision import safety_box, to_obstacle_frame
from stepover_cli.planner.footsteps import STEP_OVER_KINDS
from stepover_cli.robot.geometry import leg_and_sole_segments, rpy_to_matrix
from stepover_cli.robot.posture import configuration

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def planned(paper_plan):
    result, out = paper_plan
    return result, out


def motion_q(result):
    m = result.motion
    return configuration(result.robot, m.root_xyz, rpy_to_matrix(m.root_rpy), m.joints)


def test_feasible_with_the_papers_step_length(planned):
    result, _ = planned
    assert result.summary["feasible"]
    assert 0.40 <= result.plan.double_support.step_length <= 0.56


def test_no_shank_or_sole_point_enters_the_safety_box(planned):
    result, _ = planned
    q = motion_q(result)
    ob = result.plan.obstacle
    box = safety_box(ob.position, ob.yaw, ob.height, ob.width, ob.length, 0.03, 0.03)
    segments = leg_and_sole_segments(result.robot, q).of_parts(("shin", "calf", "sole"))
    a, b = segments.start, segments.end
    s = np.linspace(0.0, 1.0, 25)[None, None, :, None]
    points = a[:, :, None, :] + s * (b - a)[:, :, None, :]
    local = to_obstacle_frame(points, box)
    depth = np.minimum.reduce([box.half_width_x - np.abs(local[..., 0]),
                               box.half_length_y - np.abs(local[..., 1]),
                               box.height_z - local[..., 2]])
    worst = depth.max()
    # Positive depth means inside; touching the boundary (the front heel on o_4) is allowed.
    assert worst <= 1e-3


def test_knee_never_below_q_min(planned):
    result, _ = planned
    names = list(result.robot.joint_names)
    config = result.robot.config
    knees = result.motion.joints[:, [names.index(leg.joint("knee"))
                                     for leg in (config.right_leg, config.left_leg)]]
    assert knees.min() >= result.robot.config.knee_min - 1e-9


def test_second_stage_brings_the_multibody_zmp_onto_the_reference(planned):
    m = planned[0].motion
    before, after = m.zmp_error(1).max(), m.zmp_error(2).max()
    assert after < 0.01
    assert after <= 0.5 * before


def test_reference_zmp_inside_the_stance_sole_in_single_support(planned):
    result, _ = planned
    m, sole = result.motion, result.robot.config.sole
    for step in result.plan.footsteps.steps:
        inside = (m.times > step.t_start + 1e-9) & (m.times < step.t_end - 1e-9)
        c, s = math.cos(step.stance.yaw), math.sin(step.stance.yaw)
        d = m.zmp_ref[inside] - step.stance.xy
        along, across = d @ [c, s], d @ [-s, c]
        assert (along >= -sole.heel_to_ankle).all() and (along <= sole.ankle_to_tip).all()
        assert (np.abs(across) <= 0.5 * sole.width).all()
        expected = sole.centre_x if step.kind in STEP_OVER_KINDS else 0.0
        assert along == pytest.approx(expected, abs=1e-9)


def test_feet_end_side_by_side_at_rest(planned):
    result, _ = planned
    m = result.motion
    right, left = m.feet_position["right"][-1], m.feet_position["left"][-1]
    assert np.linalg.norm(right - left) == pytest.approx(0.19, abs=1e-9)
    com_speed = np.linalg.norm(np.diff(m.com[-20:, :2], axis=0), axis=1) / m.dt
    assert com_speed.max() < 2e-3


def test_written_files_parse_as_hrpsys_reads_them(planned):
    result, out = planned
    name = "paper-15x5"
    times, q = read_pos(out / f"{name}.pos", 30)
    _, zmp = read_zmp(out / f"{name}.zmp")
    _, waist = read_waist(out / f"{name}.waist")
    assert len(times) == len(result.motion.times) == len(zmp) == len(waist)
    assert np.diff(times) == pytest.approx(0.005)
    assert np.abs(q - result.motion.joints).max() < 1e-9
    assert zmp[:, 2] == pytest.approx(-waist[:, 2], abs=1e-9)


def test_same_inputs_give_identical_files(planned, tmp_path):
    from stepover_cli import plan

    _, out = planned
    plan(ROOT / "samples" / "paper-15x5.yaml", output=tmp_path)
    for path in sorted(p for p in out.iterdir() if p.is_file()):
        if path.name != "plan.json":
            assert (tmp_path / path.name).read_bytes() == path.read_bytes(), path.name
    # plan.json differs only in where the robot's files are relative to the directory.
    import json

    a, b = (json.loads((d / "plan.json").read_text()) for d in (out, tmp_path))
    a.pop("robot"), b.pop("robot")
    assert a == b


def test_yawed_off_centre_obstacle():
    from stepover_cli import plan

    result = plan(ROOT / "samples" / "yawed-15x5.yaml")
    ds = result.plan.double_support
    assert ds.front.yaw == pytest.approx(math.radians(20))
    assert result.plan.min_clearance_obstacle > 0.0
    assert min(v.min() for v in result.motion.knee.values()) >= result.robot.config.knee_min


def test_a_quarter_metre_obstacle_is_stepped_over():
    """0.25 m x 0.05 m, beyond the paper's 0.20 m: planned with the paper profile's towering
    rule and no search, every leg joint inside its range and speed reserve, the knees above
    q_min, the legs outside the safety box."""
    from stepover_cli import plan
    from stepover_cli.planner.bounds import joint_speeds

    result = plan(ROOT / "samples" / "paper-25x5.yaml")
    assert result.search is None and result.plan.obstacle.height == 0.25
    assert result.plan.min_clearance_box >= 0.0 and result.plan.min_clearance_obstacle > 0.029
    robot, q = result.robot, motion_q(result)
    assert min(v.min() for v in result.motion.knee.values()) >= robot.config.knee_min
    angles = q[:, robot.pos_index]
    assert np.all(angles >= robot.model.lowerPositionLimit[robot.pos_index] - 1e-9)
    assert np.all(angles <= robot.model.upperPositionLimit[robot.pos_index] + 1e-9)
    use = np.abs(joint_speeds(robot, q, result.motion.times)) \
        / robot.model.velocityLimit[robot.v_index]
    assert use.max() <= result.profile.verify.joint_utilisation_max


def test_joint_speeds_within_the_urdf_limits(planned):
    """The guard of the planner: HRP-2's motors reached their speed limits at 0.20 m."""
    result, _ = planned
    m, robot = result.motion, result.robot
    speed = np.abs(np.gradient(m.joints, m.times, axis=0))
    assert (speed <= robot.model.velocityLimit[robot.v_index]).all()


def test_clearance_guard_catches_a_leg_inside_the_box(planned):
    """The planner's own check fails when the obstacle stands where a foot swings."""
    from stepover_cli.errors import InfeasibleError
    from stepover_cli.planner.pipeline import motion_clearance

    result, _ = planned
    plan = result.plan
    q = motion_q(result)
    over1 = plan.footsteps.step("over1")
    swing_x = plan.double_support.front.x - 0.2
    box = safety_box((swing_x, over1.end.y), 0.0, 0.15, 0.05, 0.2, 0.03, 0.03)
    shanks_and_soles = leg_and_sole_segments(result.robot, q).of_parts(("shin", "calf", "sole"))
    with pytest.raises(InfeasibleError, match="enters the obstacle's safety box"):
        motion_clearance(shanks_and_soles, result.motion.times, [box], plan.footsteps)
    clear, where = motion_clearance(shanks_and_soles, result.motion.times, [plan.box],
                                    plan.footsteps)[0]
    assert clear >= 0.0 and "at t =" in where


def test_legs_keep_their_clearance_over_the_whole_motion(planned):
    """The closest the legs come is the feet standing side by side: the step width less a
    sole width, 0.05 m (the swing passes farther from the standing leg)."""
    result, _ = planned
    gap = result.plan.profile.walking.step_width - result.robot.config.sole.width
    assert result.summary["min_leg_clearance"] == pytest.approx(gap)
    assert "right sole" in result.summary["min_leg_clearance_where"]
    assert "left sole" in result.summary["min_leg_clearance_where"]


def test_leg_guard_names_both_bodies_and_the_time(planned):
    from stepover_cli.errors import InfeasibleError
    from stepover_cli.planner.pipeline import guards

    result, _ = planned
    plan = result.plan
    with pytest.raises(InfeasibleError, match=r"the right sole .* comes within 50\.0 mm of the "
                                              r"left sole .* at t = \d+\.\d{3} s"):
        wider = dataclasses.replace(plan.profile, margins=dataclasses.replace(
            plan.profile.margins, leg_clearance=0.06))
        guards(result.robot, plan.obstacle, plan.box, motion_q(result), result.motion.times,
               plan.footsteps, wider)


def test_ground_guard_catches_a_sole_corner_below_the_ground(planned):
    """The planned soles stay on or above the ground; the motion lowered by 5 mm buries a
    sole corner, named with its depth and time."""
    from stepover_cli.errors import InfeasibleError
    from stepover_cli.planner.pipeline import GROUND_TOLERANCE, check_soles_above_ground
    from stepover_cli.robot.geometry import leg_and_sole_segments

    result, _ = planned
    q = motion_q(result)
    times = result.motion.times
    segments = leg_and_sole_segments(result.robot, q)
    check_soles_above_ground(segments, times, GROUND_TOLERANCE)
    q[:, 2] -= 0.005
    lowered = leg_and_sole_segments(result.robot, q)
    with pytest.raises(InfeasibleError, match=r"the (right|left) sole's (inner|outer) "
                                              r"(heel|toe) corner goes 5\.0 mm below the ground "
                                              r"at t = \d+\.\d{3} s"):
        check_soles_above_ground(lowered, times, GROUND_TOLERANCE)


def test_yawed_sample_keeps_its_feet_apart():
    """The yawed sample's approach turns 20 deg: its soles never touch (they overlapped when
    the feet turned off their way)."""
    from stepover_cli import plan

    result = plan(ROOT / "samples" / "yawed-15x5.yaml")
    assert result.summary["min_leg_clearance"] >= result.plan.profile.margins.leg_clearance


@pytest.mark.parametrize(("position", "reason"), [
    ((0.8, 2.0), "does not cross the walking path"),
    ((-0.8, 0.0), "behind the start pose"),
])
def test_obstacles_off_the_path_are_refused(hrp2, position, reason):
    from stepover_cli.config import Obstacle, Profile
    from stepover_cli.errors import InfeasibleError
    from stepover_cli.planner.pipeline import plan_motion

    obstacle = Obstacle(height=0.15, width=0.05, length=1.0, position=position)
    with pytest.raises(InfeasibleError, match=reason):
        plan_motion(hrp2, obstacle, Profile())


def test_a_step_width_narrower_than_the_soles_is_refused(hrp2):
    from dataclasses import replace

    from stepover_cli.config import Obstacle, Profile
    from stepover_cli.errors import InputError
    from stepover_cli.planner.pipeline import plan_motion

    profile = Profile()
    narrow = replace(profile, walking=replace(profile.walking, step_width=0.0001))
    obstacle = Obstacle(height=0.15, width=0.05, length=1.0, position=(0.8, 0.0))
    with pytest.raises(InputError, match="walking.step_width"):
        plan_motion(hrp2, obstacle, narrow)


def test_a_too_quick_step_over_names_its_worst_violation_over_every_attempt(hrp2):
    """Step-over steps of 0.8 s (the paper's take 1.5 s; the adaptive rounds off; four double
    supports tried) turn the knees too fast in most attempts (the ZMP leaves the soles'
    polygon in others); the error counts the attempts by their worst bound and names the
    closest one's worst joint, past its limit, with its normalised margin."""
    import dataclasses

    from stepover_cli.config import Obstacle, resolve_profile
    from stepover_cli.errors import InfeasibleError
    from stepover_cli.planner.pipeline import plan_motion

    paper = resolve_profile("paper")
    quick = dataclasses.replace(paper, step_over=dataclasses.replace(
        paper.step_over, single_support=0.8, adaptation_rounds=0),
        feasibility=dataclasses.replace(paper.feasibility, motion_attempts=4))
    obstacle = Obstacle(height=0.15, width=0.05, length=1.0, position=(0.8, 0.0))
    with pytest.raises(InfeasibleError) as caught:
        plan_motion(hrp2, obstacle, quick)
    error = caught.value
    attempts = quick.feasibility.motion_attempts
    counted = re.search(rf"\({attempts} tried: ([^)]*)\)", str(error))
    kinds = dict((kind, int(n)) for n, kind in
                 (part.split(" ", 1) for part in counted.group(1).split(", ")))
    assert sum(kinds.values()) == attempts and kinds["joint speed"] >= attempts // 2
    assert error.bound == "joint speed" and error.joint in hrp2.joint_names
    assert error.margin < 0
    limit = hrp2.model.velocityLimit[hrp2.v_index][list(hrp2.joint_names).index(error.joint)]
    assert f"of its {limit:.2f} rad/s limit" in str(error)


def test_a_refused_motion_is_assessed_whole_torques_included(planned):
    """The assessment of a refused motion covers every bound: the paper's own motion, with a
    guard's refusal standing in, holds them all (its knee margin 23.5 deg against 15, torques
    well under the efforts), so the guard's error stands; the same motion played four times
    faster breaks the joint speeds, and the worst of them is reported with its margin."""
    import dataclasses as dc

    from stepover_cli.errors import InfeasibleError
    from stepover_cli.planner.pipeline import assessed

    result, _ = planned
    plan = result.plan
    stages = _stages_of(result)
    ref = _reference_of(result)
    guard = InfeasibleError("the right shin enters the safety box", bound="safety box")
    assert assessed(result.robot, plan.profile, plan.box, ref, stages, plan.footsteps,
                    guard) is guard
    quick = dc.replace(ref, times=ref.times / 4.0)
    error = assessed(result.robot, plan.profile, plan.box, quick, stages, plan.footsteps, guard)
    assert error.bound in ("joint speed", "joint torque") and error.margin < 0
    assert "(also: the right shin enters the safety box)" in str(error)


def _stages_of(result):
    """The preview stages' outcome of a planned motion, rebuilt from what it recorded."""
    from stepover_cli.planner.pipeline import Stages
    from stepover_cli.robot import solve_leg
    from stepover_cli.robot.posture import root_rotation

    q, plan, m = motion_q(result), result.plan, result.motion
    legs = {s: solve_leg(result.robot, s, q, root_rotation(q), plan.feet.position[s],
                         plan.feet.rotation(s)) for s in ("right", "left")}
    return Stages(q=q, legs=legs, zmp1=m.zmp_multibody_stage1, zmp2=m.zmp_multibody_stage2,
                  com=m.com, com_stage1=m.com_stage1, miss=np.zeros(len(m.times)))


def _reference_of(result):
    """The reference a planned motion tracked."""
    from stepover_cli.planner.pipeline import Reference

    plan = result.plan
    return Reference(times=result.motion.times, zmp=result.motion.zmp_ref, feet=plan.feet,
                     body=plan.body)


def test_the_last_pass_solves_only_what_is_kept(planned):
    """The samples planned before t = 0 for the preview stages to look ahead through are
    cut off: the last pass does not solve them, and the kept samples are those of solving
    every sample, to the bit."""
    from stepover_cli.planner.pipeline import (
        gains,
        padding,
        preview_stages,
        reference,
        standing,
    )
    from stepover_cli.planner.preview_control import track

    result, _ = planned
    plan, robot, settings = result.plan, result.robot, result.profile.preview
    preview = gains(settings)
    pad = padding(settings, preview)
    ref = reference(robot, result.profile, plan.box, plan.double_support, plan.footsteps,
                    standing(robot).root_height, pad)
    stage1 = track(preview, ref.zmp)
    every = preview_stages(robot, preview, settings, ref, stage1, ref.body)
    kept = preview_stages(robot, preview, settings, ref, stage1, ref.body, pad)
    for name in ("q", "zmp1", "zmp2", "com", "miss"):
        np.testing.assert_array_equal(getattr(kept, name)[pad:], getattr(every, name)[pad:])
    for side, leg in kept.legs.items():
        np.testing.assert_array_equal(leg.angles[pad:], every.legs[side].angles[pad:])
    np.testing.assert_array_equal(kept.q[pad:, robot.pos_index], plan.motion.joints)


def test_the_safety_box_margin_is_the_depth_inside_it_over_the_safety_margin():
    """The depth is the shortest translation that takes the segment out of the box. A
    vertical segment dipping 10 mm into the top of a 0.20 x 0.05 m obstacle's safety
    box (S_h = S_w = 3 cm) at one sample and 20 mm above it at the other is 20 mm from the
    obstacle at its worst: signed clearance -10 mm, margin (-10 + 1) / 30 with the 1 mm of
    touching the guard allows; lifted 5 mm above the box it is +5 mm, margin 6 / 30."""
    from stepover_cli.config import resolve_profile
    from stepover_cli.planner.pipeline import box_margin
    from stepover_cli.robot.geometry import SegmentId, Segments

    paper = resolve_profile("paper")
    box = safety_box((0.8, 0.0), 0.0, 0.20, 0.05, 1.0, paper.margins.height,
                     paper.margins.width)
    top = box.height_z

    def shin(lowest):
        start = np.array([[[0.8, 0.0, z + 0.1]] for z in lowest])
        end = np.array([[[0.8, 0.0, z]] for z in lowest])
        return Segments(start, end, (SegmentId("left", "shin", 3),))

    times = np.array([1.0, 2.0])
    inside = box_margin(shin([top + 0.02, top - 0.01]), times, box, paper)
    assert inside.kind == "safety box" and inside.subject == "left shin 3"
    assert inside.time == 2.0
    assert inside.value == pytest.approx(-0.01, abs=1e-6)
    assert inside.margin == pytest.approx((-0.01 + 0.001) / 0.03, abs=1e-4)
    outside = box_margin(shin([top + 0.005, top + 0.02]), times, box, paper)
    assert outside.value == pytest.approx(0.005, abs=1e-6)
    assert outside.margin == pytest.approx(0.006 / 0.03, abs=1e-4)
    # Across the near top edge at 45 deg, 4 mm below the corner along z: inside the box's
    # corner sliver, farther than the margins from the obstacle, it is still inside the box,
    # as the guard's entry test sees it, by the 4 / sqrt(2) mm it must move square to itself
    # to clear the corner (its deepest point is 2 mm from the top and the near face).
    near_x = box.position_xy[0] - box.half_width_x
    across = Segments(np.array([[[near_x - 0.05, 0.0, top - 0.004 - 0.05]]]),
                      np.array([[[near_x + 0.05, 0.0, top - 0.004 + 0.05]]]),
                      (SegmentId("left", "shin", 3),))
    sliver = box_margin(across, times[:1], box, paper)
    assert sliver.value == pytest.approx(-0.004 / math.sqrt(2), abs=1e-9)
    assert sliver.margin == pytest.approx((-0.004 / math.sqrt(2) + 0.001) / 0.03, abs=1e-6)


def test_the_assessment_bounds_the_zmp_by_the_standing_soles(hrp2, monkeypatch):
    """The adaptive rounds' assessment of the paper's 0.20 m obstacle covers every bound
    kind, and a multibody ZMP moved 0.2 m ahead of the planned one leaves the support
    polygon: the assessment names it as a violation of its own kind."""
    from stepover_cli.config import Obstacle, resolve_profile
    from stepover_cli.planner import bounds, pipeline

    calls = []
    assess = pipeline.assessment
    monkeypatch.setattr(pipeline, "assessment",
                        lambda *args: calls.append(args) or assess(*args))
    pipeline.plan_motion(hrp2, Obstacle(height=0.20, width=0.05, length=1.0,
                                        position=(0.8, 0.0)), resolve_profile("paper"))
    robot, profile, box, ref, stages, steps = calls[-1]
    found = assess(robot, profile, box, ref, stages, steps)
    assert {m.kind for m in found.margins} == set(bounds.KINDS)
    support = next(m for m in found.margins if m.kind == "support polygon")
    assert 0.0 < support.value <= 0.5 * robot.config.support_polygon.width
    ahead = dataclasses.replace(stages, zmp2=stages.zmp2 + np.array([0.2, 0.0]))
    moved = assess(robot, profile, box, ref, ahead, steps)
    assert "support polygon" in {m.kind for m in moved.violations}
