"""Leg inverse kinematics against Pinocchio's forward kinematics."""

import numpy as np
import pytest

from stepover_cli.config import resolve_robot
from stepover_cli.robot import (
    IKError,
    check_solution,
    load_robot,
    root_rotation,
    solve_leg,
    solve_numerical,
)
from stepover_cli.robot.geometry import rpy_to_matrix
from stepover_cli.robot.posture import configuration, frame_placements, half_sitting_joints, stand


@pytest.fixture(scope="module")
def robot():
    return load_robot(resolve_robot("hrp2"))


def random_poses(robot, n, seed):
    """Random reachable leg configurations: returns q (n, nq) and the sole poses they give."""
    rng = np.random.default_rng(seed)
    joints = np.tile(half_sitting_joints(robot), (n, 1))
    root = np.column_stack([rng.uniform(-0.2, 0.2, (n, 2)), rng.uniform(0.5, 0.7, n)])
    root_rot = rpy_to_matrix(rng.uniform(-0.3, 0.3, (n, 3)))
    for side, offset in (("right", 0), ("left", 6)):
        leg = robot.legs[side]
        angles = rng.uniform(np.maximum(leg.lower, -1.0), np.minimum(leg.upper, 1.0), (n, 6))
        angles[:, 3] = rng.uniform(0.3, 2.0, n)
        joints[:, offset:offset + 6] = angles
    return configuration(robot, root, root_rot, joints)


@pytest.mark.parametrize("side", ["right", "left"])
def test_closed_form_round_trip(robot, side):
    q = random_poses(robot, 3000, seed=1 if side == "right" else 2)
    leg = robot.legs[side]
    assert leg.closed_form
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    sol = solve_leg(robot, side, q, root_rotation(q), xyz[:, 0], rot[:, 0])
    assert sol.reachable.all()
    q2 = q.copy()
    q2[:, list(leg.joint_q)] = sol.angles
    xyz2, rot2 = frame_placements(robot, q2, [leg.sole_frame])
    assert np.abs(xyz2 - xyz).max() < 1e-9
    assert np.abs(rot2 - rot).max() < 1e-9
    assert np.abs(sol.angles - q[:, list(leg.joint_q)]).max() < 1e-7


def test_numerical_fallback_agrees(robot):
    q = random_poses(robot, 20, seed=3)
    leg = robot.legs["left"]
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    guess = q.copy()
    guess[:, list(leg.joint_q)] = robot.model.upperPositionLimit[list(leg.joint_q)] * 0
    guess[:, leg.joint_q[3]] = 0.8
    sol = solve_numerical(robot, leg, guess, xyz[:, 0], rot[:, 0])
    assert sol.reachable.all()
    q2 = q.copy()
    q2[:, list(leg.joint_q)] = sol.angles
    xyz2, _ = frame_placements(robot, q2, [leg.sole_frame])
    assert np.abs(xyz2 - xyz).max() < 1e-8


def test_half_sitting_knee_and_standing_height(robot):
    q = stand(robot, half_sitting_joints(robot))
    leg = robot.legs["right"]
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    sol = solve_leg(robot, "right", q[None], root_rotation(q[None]), xyz[:, 0], rot[:, 0])
    assert np.degrees(sol.knee[0]) == pytest.approx(50.0, abs=1e-9)
    expected = leg.ankle_height + leg.thigh * np.cos(np.radians(26)) + leg.shank * np.cos(
        np.radians(24)) - leg.hip_joint_offset[2]
    assert q[2] == pytest.approx(expected, abs=1e-12)


def test_unreachable_pose_is_reported_not_nan(robot):
    q = stand(robot, half_sitting_joints(robot))[None]
    leg = robot.legs["right"]
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    far = xyz[:, 0] - [0.0, 0.0, 0.2]
    sol = solve_leg(robot, "right", q, root_rotation(q), far, rot[:, 0])
    assert not sol.reachable[0] and np.isfinite(sol.angles).all()
    with pytest.raises(IKError, match="out of reach"):
        check_solution(leg, sol, knee_min=np.radians(15))


def test_knee_below_bound_is_reported(robot):
    q = stand(robot, half_sitting_joints(robot))[None]
    leg = robot.legs["right"]
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    # Lower the sole until the knee opens to ~10 deg: reachable, but past q_min = 15 deg.
    target = leg.thigh + leg.shank
    reach = 2 * leg.thigh * np.cos(np.radians(5))
    hip_z = q[0, 2] + leg.hip_joint_offset[2]
    low = xyz[:, 0].copy()
    low[:, :2] = q[0, :2] + leg.hip_joint_offset[:2]
    low[:, 2] = hip_z - leg.ankle_height - reach
    sol = solve_leg(robot, "right", q, root_rotation(q), low, rot[:, 0])
    assert sol.reachable[0] and reach < target
    assert np.degrees(sol.knee[0]) == pytest.approx(10.0, abs=1e-6)
    with pytest.raises(IKError, match="below q_min"):
        check_solution(leg, sol, knee_min=np.radians(15))
