"""Margins to every guarded bound: statics and dynamics of the robot, geometry of the bounds."""

import dataclasses
import re

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.errors import InfeasibleError
from stepover_cli.planner import bounds
from stepover_cli.planner.collision import (
    safety_box,
    segment_box_depth,
    segment_box_distance,
    segments_hit_box,
)
from stepover_cli.planner.multibody_zmp import multibody_zmp, velocities
from stepover_cli.planner.trajectories import FeetMotion
from stepover_cli.robot import solve_leg
from stepover_cli.robot.geometry import (
    SIDES,
    leg_and_sole_segments,
    rpy_to_matrix,
)
from stepover_cli.robot.posture import (
    configuration,
    frame_placements,
    half_sitting_joints,
    root_rotation,
    stand,
)

DT = 0.005


def legs_of(robot, q, feet):
    """Both legs' IK at configurations q with the feet of ``feet``."""
    return {s: solve_leg(robot, s, q, root_rotation(q), feet.position[s], feet.rotation(s))
            for s in SIDES}
RESERVE = 0.95
"""Verify's joint_utilisation_max of the paper profile."""


@pytest.fixture(scope="module")
def still(hrp2):
    """The robot standing half-sitting for 0.2 s: q, v, a, times, both feet down."""
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2)), (40, 1))
    v, a = velocities(hrp2.model, q, DT)
    return q, v, a, np.arange(len(q)) * DT, np.ones((len(q), 2), dtype=bool)


@pytest.fixture(scope="module")
def paper(paper_plan):
    """The paper's planned motion: result, q, v, a, the stance feet."""
    result, _ = paper_plan
    m = result.motion
    q = configuration(result.robot, m.root_xyz, rpy_to_matrix(m.root_rpy), m.joints)
    v, a = velocities(result.robot.model, q, m.dt)
    return result, q, v, a, bounds.stance(result.plan.footsteps, m.times)


def standing_feet(robot, q):
    """The soles of configurations q as a FeetMotion (flat, as they stand)."""
    xyz, rot = frame_placements(robot, q, [robot.legs[s].sole_frame for s in SIDES])
    yaw = np.arctan2(rot[:, :, 1, 0], rot[:, :, 0, 0])
    return FeetMotion(position={s: xyz[:, i] for i, s in enumerate(SIDES)},
                      pitch={s: np.zeros(len(q)) for s in SIDES},
                      yaw={s: yaw[:, i] for i, s in enumerate(SIDES)}, knots=())


def ankle_pitch_ids(robot):
    return [robot.model.getJointId(leg.joints[4])
            for leg in (robot.config.right_leg, robot.config.left_leg)]


def test_standing_still_the_feet_carry_the_weight_and_the_ankles_its_moment(hrp2, still):
    """Statics: the contact forces sum to m g, vertical; the ankle pitch torques balance the
    moment about the ankle axes of the weight above them (the feet's own weight excluded)."""
    q, v, a, _, standing = still
    com = multibody_zmp(hrp2, q, DT)[1]
    dynamics = bounds.inverse_dynamics(hrp2, q, v, a, standing, com[:, :2])
    g = -hrp2.model.gravity.linear[2]
    force = dynamics.wrenches[:, :, :3].sum(axis=1)
    assert force[:, 2] == pytest.approx(hrp2.mass * g, rel=1e-12)
    assert np.abs(force[:, :2]).max() < 1e-9

    data = hrp2.model.createData()
    pin.centerOfMass(hrp2.model, data, q[0], True)
    ankles = ankle_pitch_ids(hrp2)
    feet_mass = sum(data.mass[j] for j in ankles)
    feet_moment = sum(data.mass[j] * data.com[j][0] for j in ankles)
    ankle_x = data.oMi[ankles[0]].translation[0]
    upper_moment = g * (hrp2.mass * data.com[0][0] - feet_moment - (hrp2.mass - feet_mass)
                        * ankle_x)
    names = list(hrp2.joint_names)
    pitch = [names.index(hrp2.model.names[j]) for j in ankles]
    assert dynamics.torques[:, pitch].sum(axis=1) == pytest.approx(upper_moment, abs=1e-9)
    assert abs(upper_moment) > 1.0


def test_standing_still_keeps_every_margin_large(hrp2, still):
    q, v, a, times, standing = still
    feet = standing_feet(hrp2, q)
    zmp = multibody_zmp(hrp2, q, DT)[0]
    legs = legs_of(hrp2, q, feet)
    dynamics = bounds.inverse_dynamics(hrp2, q, v, a, standing, zmp)
    assessment = bounds.Assessment(
        bounds.joint_range_margins(hrp2, q, times)
        + bounds.joint_speed_margins(hrp2, v, times, RESERVE)
        + bounds.joint_torque_margins(hrp2, dynamics.torques, times, RESERVE)
        + bounds.knee_margins(hrp2, legs, times) + bounds.reach_margins(hrp2, legs, times)
        + (bounds.support_margin(hrp2.config.sole, zmp, feet, standing, times),)
        + bounds.ground_margins(leg_and_sole_segments(hrp2, q), times, 1e-4))
    assert assessment.objective > 0.3 and not assessment.violations
    assert assessment.counts() == {}
    assert assessment.reason().startswith("every bound holds; the closest: ")
    assert all(m.margin == 1.0 for m in assessment.margins if m.kind == "joint speed")


def test_the_support_margin_is_the_zmps_distance_to_the_nearest_sole_edge(hrp2, still):
    """Side by side, the support polygon's front and back edges are the toes and heels: the
    ZMP under the CoM is that far inside; pushed 1 cm past the toes it is 1 cm outside."""
    q, _, _, times, standing = still
    sole = hrp2.config.sole
    feet = standing_feet(hrp2, q)
    zmp = multibody_zmp(hrp2, q, DT)[0]
    x = zmp[0, 0] - feet.position["right"][0, 0]
    inside = bounds.support_margin(sole, zmp, feet, standing, times)
    expected = min(x + sole.heel_to_ankle, sole.ankle_to_tip - x)
    assert inside.value == pytest.approx(expected, abs=1e-12)
    assert inside.margin == pytest.approx(expected / (0.5 * sole.width), abs=1e-12)
    ahead = zmp.copy()
    ahead[:, 0] = feet.position["right"][0, 0] + sole.ankle_to_tip + 0.01
    outside = bounds.support_margin(sole, ahead, feet, standing, times)
    assert outside.value == pytest.approx(-0.01, abs=1e-12)
    assert outside.subject == "right and left sole" and "outside the support" in \
        outside.describe()


def test_the_paper_motion_obeys_newton_and_its_contacts_press_at_the_zmp(paper):
    """Over the whole planned motion the contact forces are m (c'' + g) and their centre of
    pressure on the ground is the multibody ZMP (away from the ends, where the planner
    differentiated samples before the motion's start); a swinging foot carries nothing."""
    result, q, v, a, standing = paper
    robot, m = result.robot, result.motion
    dynamics = bounds.inverse_dynamics(robot, q, v, a, standing, m.zmp_multibody_stage2)
    inner = slice(2, -2)
    com_acc = np.gradient(np.gradient(m.com, m.dt, axis=0), m.dt, axis=0)
    weight = robot.mass * (com_acc + [0.0, 0.0, -robot.model.gravity.linear[2]])
    force = dynamics.wrenches[:, :, :3].sum(axis=1)
    assert np.abs(force - weight)[inner].max() < 2e-3 * robot.mass * 9.81
    soles = frame_placements(robot, q, [robot.legs[s].sole_frame for s in SIDES])[0]
    moment = (dynamics.wrenches[:, :, 3:] + np.cross(soles, dynamics.wrenches[:, :, :3])).sum(1)
    centre = np.column_stack([-moment[:, 1], moment[:, 0]]) / force[:, 2:]
    assert np.abs(centre - m.zmp_multibody_stage2)[inner].max() < 1e-9
    assert np.all(dynamics.wrenches[~standing] == 0.0)


def test_a_motion_played_faster_breaks_the_speed_bound_of_its_fastest_joint(paper):
    """Played 1.25 times faster every joint turns 1.25 times faster: the fastest joint passes
    its reserved limit at the same sample, at the scaled time."""
    result, q, v, _, _ = paper
    robot, times = result.robot, result.motion.times
    fastest = min(bounds.joint_speed_margins(robot, v, times, RESERVE), key=lambda m: m.margin)
    assert fastest.margin > 0.0
    faster, _ = velocities(robot.model, q, result.motion.dt / 1.25)
    speeds = bounds.joint_speed_margins(robot, faster, times / 1.25, RESERVE)
    worst = min(speeds, key=lambda m: m.margin)
    assert worst.margin < 0.0 and worst.subject == fastest.subject
    assert worst.value == pytest.approx(1.25 * fastest.value, rel=1e-9)
    assert worst.time == pytest.approx(fastest.time / 1.25)


def test_the_reason_names_the_worse_of_two_speed_violations(hrp2, still):
    """Two arm joints swung sinusoidally, peak speeds 110 % and 130 % of the reserved limit:
    the reason names the faster one, its speed, share of the URDF limit and peak time."""
    q, _, _, _, _ = still
    times = np.arange(400) * DT
    q = np.tile(q[0], (len(times), 1))
    names = list(hrp2.joint_names)
    omega = 2 * np.pi
    for joint, over in (("RARM_JOINT2", 1.1), ("LARM_JOINT2", 1.3)):
        limit = hrp2.model.velocityLimit[hrp2.v_index[names.index(joint)]]
        q[:, hrp2.pos_index[names.index(joint)]] = over * RESERVE * limit / omega * np.sin(
            omega * times)
    v, _ = velocities(hrp2.model, q, DT)
    assessment = bounds.Assessment(bounds.joint_speed_margins(hrp2, v, times, RESERVE))
    assert assessment.counts() == {"joint speed": 2}
    assert [m.subject for m in assessment.violations] == ["LARM_JOINT2", "RARM_JOINT2"]
    assert assessment.objective == pytest.approx(1 - 1.3, abs=1e-3)
    assert re.fullmatch(r"LARM_JOINT2 turns at 6\.17 rad/s, 123 % of its 5\.00 rad/s limit "
                        r"\(95 % reserve\), at t = \d\.[05]00 s", assessment.reason())
    error = assessment.error()
    assert isinstance(error, InfeasibleError)
    assert (str(error), error.bound, error.joint) == (assessment.reason(), "joint speed",
                                                      "LARM_JOINT2")


def test_a_knee_weaker_than_gravity_breaks_the_torque_bound(hrp2, still):
    """A copy of the model whose knees hold half the torque standing asks of them: the knee
    torque margin goes negative; the shipped model keeps its efforts."""
    q, v, a, times, standing = still
    zmp = multibody_zmp(hrp2, q, DT)[0]
    torques = bounds.inverse_dynamics(hrp2, q, v, a, standing, zmp).torques
    shipped = bounds.joint_torque_margins(hrp2, torques, times, RESERVE)
    assert min(m.margin for m in shipped) > 0.0
    names = list(hrp2.joint_names)
    knees = [names.index(leg.joints[3]) for leg in (hrp2.config.right_leg,
                                                    hrp2.config.left_leg)]
    model = pin.Model(hrp2.model)
    efforts = model.effortLimit.copy()
    efforts[hrp2.v_index[knees]] = 0.5 * np.abs(torques[0, knees])
    model.effortLimit = efforts
    weak = dataclasses.replace(hrp2, model=model)
    margins = {m.subject: m for m in bounds.joint_torque_margins(weak, torques, times, RESERVE)}
    for k in knees:
        assert margins[names[k]].margin == pytest.approx(1 - 2 / RESERVE)
        assert margins[names[k]].value == pytest.approx(abs(torques[0, k]))
    assert np.all(hrp2.model.effortLimit[hrp2.v_index[knees]] == 300.0)


def test_a_straightened_leg_breaks_the_knee_and_reach_bounds(hrp2, still):
    """The root raised 10 cm over the standing feet: the legs cannot reach (reach > 1), the
    knees straighten below q_min; standing half-sitting both margins are positive."""
    q, _, _, times, _ = still
    feet = standing_feet(hrp2, q)
    raised = q.copy()
    raised[:, 2] += 0.1
    for config, sign in ((q, 1.0), (raised, -1.0)):
        legs = legs_of(hrp2, config, feet)
        for m in bounds.knee_margins(hrp2, legs, times) + bounds.reach_margins(hrp2, legs, times):
            assert np.sign(m.margin) == sign
    legs = legs_of(hrp2, raised, feet)
    knee = bounds.knee_margins(hrp2, legs, times)[0]
    assert knee.value == 0.0 and knee.limit == hrp2.config.knee_min
    assert re.fullmatch(r"the right knee bends to 0\.0 deg \(q_min 15\.0 deg\), at t = \d\.\d{3} s",
                        knee.describe())


def test_the_paper_knees_keep_above_q_min(paper):
    """The worst knee margin is the planned knee's smallest angle (plan.json's min knee)."""
    result, q, _, _, _ = paper
    robot, feet, m = result.robot, result.plan.feet, result.motion
    legs = legs_of(robot, q, feet)
    for margin, side in zip(bounds.knee_margins(robot, legs, m.times), SIDES, strict=True):
        assert margin.value == pytest.approx(m.knee[side].min(), abs=1e-9)
        assert margin.margin > 0.0


def test_the_safety_box_margin_is_negative_exactly_where_a_body_enters_the_box(paper):
    """A box standing where the first swing passes: the segments the entry test flags have a
    clearance <= 0, the others a positive one; the worst is negative and names a body."""
    result, q, _, _, _ = paper
    plan, times = result.plan, result.motion.times
    over1 = plan.footsteps.step("over1")
    box = safety_box((plan.double_support.front.x - 0.2, over1.end.y), 0.0, 0.15, 0.05, 0.2,
                     0.03, 0.03)
    window = (times >= over1.t_start) & (times <= over1.t_end)
    segments = leg_and_sole_segments(result.robot, q).of_parts(
        ("shin", "calf", "sole"))[window]
    start, end = segments.flat()
    clearance = bounds.signed_box_clearance(segment_box_distance(start, end, box),
                                            segment_box_depth(start, end, box))
    hit = segments_hit_box(start, end, box)
    assert hit.any() and np.all(clearance[hit] <= 0.0) and np.all(clearance[~hit] > 0.0)
    labels = np.tile([i.label for i in segments.ids], window.sum())
    worst = bounds.clearance_margin("safety box", clearance, labels,
                                    np.repeat(times[window], len(segments.ids)), 0.0, 0.03)
    assert worst.margin < 0.0 and worst.subject in labels
    assert "inside the obstacle's safety box, at t = " in worst.describe()
    touching = bounds.clearance_margin("safety box", [-0.0004], ["left sole heel"], [9.0],
                                       -0.001, 0.03)
    assert touching.margin == pytest.approx(0.02)
    assert touching.describe() == ("the left sole heel comes 0.4 mm inside the obstacle's "
                                   "safety box (touching to 1.0 mm allowed), at t = 9.000 s")


def test_the_legs_clearance_is_scaled_by_the_profiles_minimum(paper):
    """The paper's legs keep step width - sole width = 50 mm apart: 1.5 margins of 20 mm
    beyond the bound; at a 60 mm minimum the same legs break it."""
    result, _, _, _, _ = paper
    plan = result.plan
    gap = plan.profile.walking.step_width - result.robot.config.sole.width
    kept = bounds.clearance_margin("leg clearance", [plan.min_leg_clearance],
                                   [plan.min_leg_clearance_where], [0.0], 0.02, 0.02)
    assert kept.margin == pytest.approx((gap - 0.02) / 0.02)
    broken = bounds.clearance_margin("leg clearance", [plan.min_leg_clearance],
                                     [plan.min_leg_clearance_where], [0.0], 0.06, 0.06)
    assert broken.margin < 0.0 and "must keep 60.0 mm" in broken.describe()


def test_a_motion_lowered_into_the_ground_breaks_the_ground_bound(paper):
    result, q, _, _, _ = paper
    times = result.motion.times
    on = bounds.ground_margins(leg_and_sole_segments(result.robot, q), times, 1e-4)
    assert all(m.margin > 0.0 for m in on)
    lowered = q.copy()
    lowered[:, 2] -= 0.005
    under = bounds.ground_margins(leg_and_sole_segments(result.robot, lowered), times, 1e-4)
    for before, after in zip(on, under, strict=True):
        assert after.value == pytest.approx(before.value - 0.005, abs=1e-12)
        assert after.margin < 0.0
        assert re.fullmatch(r"the (right|left) sole (inner|outer) (heel|toe) corner is "
                            r"\d\.\d mm below the ground \(tolerance 0\.1 mm\), at t = .*",
                            after.describe())


def test_one_assessment_of_the_paper_motion(paper):
    """Every kind assessed on the planned motion: joint bounds hold at verify's reserve, and
    the worst margin is the objective."""
    result, q, v, a, standing = paper
    robot, plan, m = result.robot, result.plan, result.motion
    dynamics = bounds.inverse_dynamics(robot, q, v, a, standing, m.zmp_multibody_stage2)
    legs = legs_of(robot, q, plan.feet)
    margins = (bounds.joint_range_margins(robot, q, m.times)
               + bounds.joint_speed_margins(robot, v, m.times, RESERVE)
               + bounds.joint_torque_margins(robot, dynamics.torques, m.times, RESERVE)
               + bounds.knee_margins(robot, legs, m.times)
               + bounds.reach_margins(robot, legs, m.times)
               + (bounds.support_margin(robot.config.sole, m.zmp_multibody_stage2, plan.feet,
                                        standing, m.times),))
    assessment = bounds.Assessment(margins)
    assert {x.kind for x in margins} == set(bounds.KINDS) - {"safety box", "leg clearance",
                                                              "ground"}
    assert assessment.objective == min(x.margin for x in margins) > 0.0
    assert len([x for x in margins if x.kind == "joint speed"]) == len(robot.joint_names)
