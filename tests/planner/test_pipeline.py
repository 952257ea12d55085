"""End to end on the paper's obstacle: geometry, bounds and ZMP of the planned motion."""

import math
from pathlib import Path

import numpy as np
import pytest

from stepover_cli.motion.hrpsys import read_pos, read_waist, read_zmp
from stepover_cli.planner.collision import safety_box, to_obstacle_frame
from stepover_cli.planner.footsteps import STEP_OVER_KINDS
from stepover_cli.robot.geometry import rpy_to_matrix, shank_and_sole_segments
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
    segments = shank_and_sole_segments(result.robot, q)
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
    with pytest.raises(InfeasibleError, match="enters the obstacle's safety box"):
        motion_clearance(result.robot, q, result.motion.times, [box], plan.footsteps)
    clear, where = motion_clearance(result.robot, q, result.motion.times, [plan.box],
                                    plan.footsteps)[0]
    assert clear >= 0.0 and "at t =" in where
