"""The double-support feasibility search of section III-A on the HRP-2 model."""

import dataclasses
import math

import numpy as np
import pytest

from stepover_cli.config import Obstacle, resolve_profile
from stepover_cli.planner.collision import segments_hit_box, to_obstacle_frame
from stepover_cli.planner.feasibility import (
    DeltaTable,
    Infeasible,
    footholds,
    search,
)
from stepover_cli.planner.pipeline import crossing_frame, feasibility_problem
from stepover_cli.robot import root_rotation, solve_leg
from stepover_cli.robot.geometry import leg_segments, rotation_about
from stepover_cli.robot.posture import configuration, half_sitting_joints, stand


def problem(hrp2, height=0.15, width=0.05, yaw_deg=0.0, position=(0.8, 0.0), **changes):
    """The search of the paper profile for an obstacle, delta_DS fixed at 0.5."""
    obstacle = Obstacle(height=height, width=width, length=1.0, position=position,
                        yaw=math.radians(yaw_deg))
    profile = resolve_profile("paper")
    crossing = crossing_frame(obstacle, profile, hrp2.config.sole)
    base = feasibility_problem(hrp2, profile, crossing,
                               float(stand(hrp2, half_sitting_joints(hrp2))[2]),
                               DeltaTable((0.3, 0.6), (0.5, 0.5)))
    return dataclasses.replace(base, **changes)


def test_minimal_step_length_is_obstacle_margins_and_foot(hrp2):
    p = problem(hrp2)
    assert p.minimal_step_length == pytest.approx(0.05 + 2 * 0.03 + 0.10 + 0.14)


@pytest.mark.parametrize("yaw_deg, position", [(0.0, (0.8, 0.0)), (20.0, (0.8, 0.05))])
def test_front_heel_on_o4_and_rear_toe_outside(hrp2, yaw_deg, position):
    p = problem(hrp2, yaw_deg=yaw_deg, position=position)
    rear, front = footholds(p, 0.45)
    box = p.crossing.box
    local = to_obstacle_frame(np.array([[rear.x, rear.y, 0.0], [front.x, front.y, 0.0]]), box)
    heel = local[1, 0] - p.sole.heel_to_ankle
    toe = local[0, 0] + p.sole.ankle_to_tip
    assert heel == pytest.approx(box.half_width_x, abs=1e-12)
    assert toe <= -box.half_width_x + 1e-12
    assert local[1, 0] - local[0, 0] == pytest.approx(0.45, abs=1e-12)
    assert rear.yaw == front.yaw == pytest.approx(math.radians(yaw_deg))


@pytest.mark.parametrize("yaw_deg", [0.0, 20.0])
def test_chosen_double_support_is_collision_free_and_knees_bent(hrp2, yaw_deg):
    p = problem(hrp2, yaw_deg=yaw_deg, position=(0.8, 0.05))
    ds = search(hrp2, p, limit=1)[0]
    assert min(ds.clearance.values()) > 0.0
    assert min(ds.knee_rear, ds.knee_front) >= hrp2.config.knee_min
    # Rebuild the configuration independently and check it with the 3D test of eq. (4).
    q = configuration(hrp2, np.array([[*ds.waist_xy, ds.root_height]]),
                      rotation_about("z", np.array([ds.waist_yaw])),
                      half_sitting_joints(hrp2)[None])
    for foot in (ds.rear, ds.front):
        sol = solve_leg(hrp2, foot.side, q, root_rotation(q), np.array([[foot.x, foot.y, 0.0]]),
                        rotation_about("z", np.array([foot.yaw])))
        assert sol.reachable.all()
        q[:, list(hrp2.legs[foot.side].joint_q)] = sol.angles
    segments = leg_segments(hrp2, q)
    assert not segments_hit_box(segments.start[0], segments.end[0], p.crossing.box).any()


def test_tall_obstacle_is_infeasible_with_the_binding_reason(hrp2):
    with pytest.raises(Infeasible, match="collides with the obstacle") as err:
        search(hrp2, problem(hrp2, height=0.60), limit=1)
    assert "at every root height" in str(err.value)


def test_knee_bound_binds_when_q_min_is_large(hrp2):
    with pytest.raises(Infeasible, match="knee would straighten past q_min"):
        search(hrp2, problem(hrp2, knee_min=math.radians(80)), limit=1)


def test_too_wide_obstacle_is_infeasible(hrp2):
    with pytest.raises(Infeasible, match="needs a step of at least"):
        search(hrp2, problem(hrp2, width=0.40), limit=1)


def test_search_order_shortest_step_then_highest_root(hrp2):
    found = search(hrp2, problem(hrp2), limit=50)
    keys = [(round(d.step_length, 9), -round(d.root_height, 9)) for d in found]
    assert keys == sorted(keys)


def test_an_extra_step_starts_the_search_that_much_beyond_the_minimal_step(hrp2):
    base = problem(hrp2)
    extra = dataclasses.replace(base, settings=dataclasses.replace(
        base.settings, step_length_extra=0.15))
    found = search(hrp2, extra, limit=50)
    lengths = sorted({d.step_length for d in found})
    assert lengths[0] == pytest.approx(base.minimal_step_length + 0.15)
    assert lengths[-1] <= base.settings.step_length_max + 1e-12
    assert min(d.step_length for d in search(hrp2, base, limit=50)) < lengths[0]
    beyond = dataclasses.replace(base, settings=dataclasses.replace(
        base.settings, step_length_extra=1.0))
    assert {d.step_length for d in search(hrp2, beyond, limit=5)} == {
        base.settings.step_length_max}


def test_the_first_leg_over_follows_the_obstacles_turn_unless_the_profile_names_it(hrp2):
    assert [problem(hrp2, yaw_deg=yaw).front_side for yaw in (30.0, 0.0, -30.0)] == \
        ["right", "right", "left"]
    paper = resolve_profile("paper")
    named = dataclasses.replace(paper.walking, first_leg="right")
    assert problem(hrp2, yaw_deg=-30.0, walking=named).front_side == "right"


def test_an_obstacle_turned_to_the_right_is_stepped_over_left_leg_first(hrp2):
    from stepover_cli.planner.pipeline import plan_motion

    turned = Obstacle(height=0.10, width=0.05, length=1.0, position=(0.8, 0.0),
                      yaw=math.radians(-30.0))
    made = plan_motion(hrp2, turned, resolve_profile("paper"))
    assert made.footsteps.step("over1").side == "left"
    assert made.min_leg_clearance >= made.profile.margins.leg_clearance


def test_a_waist_turned_past_the_hips_yaw_range_names_the_hip_yaw_joints(hrp2):
    """Turned by 60 deg to bring the front hip forward, the waist leaves both hips' yaw
    outside HRP-2's range at every configuration: the refusal names the joints by role."""
    leg = hrp2.legs["right"]
    assert math.radians(60.0) > max(abs(leg.lower[0]), abs(leg.upper[0]))
    with pytest.raises(Infeasible, match=r"the front hip yaw \(RLEG_JOINT0\) leaves its range "
                                         r"in 121 of 121.*rear hip yaw \(LLEG_JOINT0\)"):
        search(hrp2, problem(hrp2, waist_yaw=math.radians(60.0)), limit=1)
