"""The bundled Unitree G1 (example-robot-data's g1_29dof_rev_1_0.urdf, robots/g1): its legs'
roles and soles checked on the model's geometry, its legs solved by the numerical IK, and the
g1-05x5 sample planned: the soles on their footholds, the ZMP inside the support polygon, the
legs clear of the safety box."""

import numpy as np
import pinocchio as pin
import pytest
import yourdfpy
from scipy.spatial import ConvexHull

from stepover_cli import plan
from stepover_cli.config import resolve_robot
from stepover_cli.planner.bounds import stance
from stepover_cli.planner.pipeline import CONTACT_TOLERANCE
from stepover_cli.robot import load_robot
from stepover_cli.robot.geometry import SIDES, leg_and_sole_segments, sole_corners_xy
from stepover_cli.robot.leg_ik import NUMERICAL_REACHED
from stepover_cli.robot.posture import com_positions, frame_placements, half_sitting_joints, stand

from .conftest import motion_q, sole_round_trip

SAMPLE = "g1-05x5"
HIP_TILT_DEG = 10.0
"""G1's hip yaw and roll axes lean this far from z and x, about y (its URDF)."""


@pytest.fixture(scope="module")
def g1():
    return load_robot(resolve_robot("g1"))


def world_axes(robot, side):
    """The world axes (6, 3) of the leg's joints at zero angles, in robot.yaml's role order."""
    data = robot.model.createData()
    pin.computeJointJacobians(robot.model, data, pin.neutral(robot.model))
    return np.array([data.J[3:, v] for v in robot.legs[side].joint_v])


def degrees_between(a, b):
    return np.degrees(np.arccos(np.clip(np.dot(a, b), -1.0, 1.0)))


@pytest.mark.parametrize("side", SIDES)
def test_leg_roles_follow_the_joint_axes(g1, side):
    """Hip yaw about z and hip roll about x, each tilted 10 deg about y; hip pitch, knee and
    ankle pitch about y; ankle roll about x: the closed form does not hold, the numerical IK
    solves the legs."""
    yaw, roll, pitch, knee, ankle_pitch, ankle_roll = world_axes(g1, side)
    assert degrees_between(yaw, [0, 0, 1]) == pytest.approx(HIP_TILT_DEG, abs=0.05)
    assert degrees_between(roll, [1, 0, 0]) == pytest.approx(HIP_TILT_DEG, abs=0.05)
    assert abs(yaw[1]) < 1e-9 and abs(roll[1]) < 1e-9  # the tilt is about y
    for axis in (pitch, knee, ankle_pitch):
        assert degrees_between(axis, [0, 1, 0]) < 1e-6
    assert degrees_between(ankle_roll, [1, 0, 0]) < 1e-6
    assert not g1.legs[side].closed_form


def foot_spheres(robot, side):
    """The foot's collision spheres: centres (4, 3) in the ankle roll link's frame, radii."""
    urdf = yourdfpy.URDF.load(str(robot.config.urdf_path), load_meshes=False,
                              build_scene_graph=False)
    link = urdf.link_map[f"{side}_ankle_roll_link"]
    centres = np.array([c.origin[:3, 3] for c in link.collisions])
    return centres, np.array([c.geometry.sphere.radius for c in link.collisions])


@pytest.mark.parametrize("side", SIDES)
def test_sole_frame_and_rectangle_are_the_feet_collision_spheres(g1, side):
    """The sole frame sits at the spheres' lowest points, below the ankle; the sole
    rectangle is their bounding rectangle."""
    centres, radii = foot_spheres(g1, side)
    mount = g1.config.leg(side).sole
    bottoms = centres[:, 2] - radii - mount.offset[2]
    assert np.abs(bottoms).max() < 1e-9
    sole = g1.config.sole
    assert (centres[:, 0] - radii).min() == pytest.approx(-sole.heel_to_ankle, abs=1e-9)
    assert (centres[:, 0] + radii).max() == pytest.approx(sole.ankle_to_tip, abs=1e-9)
    assert 2 * np.abs(centres[:, 1] + np.sign(centres[:, 1]) * radii).max() == pytest.approx(
        sole.width, abs=1e-9)


def test_half_sitting_stands_flat_with_the_com_between_the_feet(g1):
    """At half-sitting both soles lie flat on the ground, 0.237 m apart, and the CoM is above
    the support polygon, 0.653 m high."""
    q = stand(g1, half_sitting_joints(g1))
    xyz, rot = frame_placements(g1, q, [g1.legs[s].sole_frame for s in SIDES])
    assert np.abs(xyz[0, :, 2]).max() < 1e-9
    assert np.abs(rot[0] - np.eye(3)).max() < 1e-9
    assert xyz[0, 1, 1] - xyz[0, 0, 1] == pytest.approx(0.237, abs=5e-4)
    com = com_positions(g1, q[None])[0]
    corners = np.concatenate([sole_corners_xy(g1.config.sole, xyz[0, k, :2], 0.0)
                              for k in range(2)])
    hull = ConvexHull(corners)
    assert (hull.equations[:, :2] @ com[:2] + hull.equations[:, 2]).max() < -0.01
    assert com[2] == pytest.approx(0.653, abs=1e-3)


@pytest.mark.parametrize("side", SIDES)
def test_numerical_ik_inverts_the_legs_forward_kinematics(g1, side):
    """Random leg poses near half-sitting, solved from half-sitting: Pinocchio puts the sole
    back on its target within NUMERICAL_REACHED."""
    rng = np.random.default_rng(7)
    leg = g1.legs[side]
    n = 200
    q = np.tile(stand(g1, half_sitting_joints(g1)), (n, 1))
    start = q.copy()
    q[:, list(leg.joint_q)] += rng.uniform(-0.3, 0.3, (n, 6)) * np.array([1, 0.5, 1, 1, 1, 0.5])
    q[:, list(leg.joint_q)] = np.clip(q[:, list(leg.joint_q)], leg.lower, leg.upper)
    solution, (xyz, rot), (xyz2, rot2) = sole_round_trip(g1, side, q, start)
    assert solution.reachable.all()
    assert np.linalg.norm(xyz2 - xyz, axis=-1).max() < NUMERICAL_REACHED
    assert np.abs(rot2 - rot).max() < NUMERICAL_REACHED


@pytest.fixture(scope="module")
def g1_plan():
    return plan(SAMPLE)


def footholds(steps, times):
    """Each foot's foothold (x, y) at ``times`` (N,): the last one it landed on, (2, N, 2)."""
    out = np.array([np.tile(steps.initial[s].xy, (len(times), 1)) for s in SIDES])
    for step in steps.steps:
        out[SIDES.index(step.side), times >= step.t_end] = step.end.xy
    return out


def test_g1_soles_stand_on_their_footholds(g1_plan):
    """The planned joint angles, through Pinocchio, put each standing sole flat on its
    foothold."""
    robot, motion = g1_plan.robot, g1_plan.plan.motion
    xyz, rot = frame_placements(robot, motion_q(g1_plan), [robot.legs[s].sole_frame
                                                           for s in SIDES])
    standing = stance(g1_plan.plan.footsteps, motion.times)
    expected = footholds(g1_plan.plan.footsteps, motion.times)
    for k in range(len(SIDES)):
        on = standing[:, k]
        assert np.abs(xyz[on, k, :2] - expected[k, on]).max() < 1e-6
        assert np.abs(xyz[on, k, 2]).max() < 1e-6
        assert np.abs(rot[on, k, 2, 2] - 1.0).max() < 1e-9


def test_g1_zmp_stays_inside_the_support_polygon(g1_plan):
    robot, motion = g1_plan.robot, g1_plan.plan.motion
    standing = stance(g1_plan.plan.footsteps, motion.times)
    sole = robot.config.support_polygon
    worst = -np.inf
    for k in range(0, len(motion.times), 5):
        corners = [sole_corners_xy(sole, motion.feet_position[s][k, :2], motion.feet_yaw[s][k])
                   for j, s in enumerate(SIDES) if standing[k, j]]
        hull = ConvexHull(np.concatenate(corners))
        zmp = motion.zmp_multibody_stage2[k]
        worst = max(worst, (hull.equations[:, :2] @ zmp + hull.equations[:, 2]).max())
    assert worst < 0.0


def test_g1_legs_stay_out_of_the_safety_box(g1_plan):
    """Points along every shin, calf and sole edge, at every sample, are outside the
    obstacle grown by its margins (in the obstacle frame), or within the planner's contact
    tolerance of its surface (a landing heel is placed on it by design; the swinging toes
    pass 0.3 mm inside it)."""
    box = g1_plan.plan.box
    segments = leg_and_sole_segments(g1_plan.robot, motion_q(g1_plan)).of_parts(
        ("shin", "calf", "sole"))
    along = np.linspace(0.0, 1.0, 11)[:, None, None, None]
    points = (segments.start + along * (segments.end - segments.start)).reshape(-1, 3)
    c, s = np.cos(box.yaw), np.sin(box.yaw)
    local = points[:, :2] - np.asarray(box.position_xy)
    x, y = c * local[:, 0] + s * local[:, 1], -s * local[:, 0] + c * local[:, 1]
    depth = np.minimum.reduce([box.half_width_x - np.abs(x), box.half_length_y - np.abs(y),
                               box.height_z - points[:, 2]])
    assert depth.max() <= CONTACT_TOLERANCE
