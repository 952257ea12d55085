"""Leg inverse kinematics against Pinocchio's forward kinematics: the closed form on HRP-2,
the numerical IK on HRP-2 with JVRC-1's leg chain (tests/robot/conftest.py)."""

import dataclasses
import pickle

import numpy as np
import pytest
from click.testing import CliRunner
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from stepover_cli.cli import main
from stepover_cli.config import resolve_robot
from stepover_cli.errors import IKSolverError, InfeasibleError, SolverError
from stepover_cli.robot import (
    IKError,
    check_solution,
    load_robot,
    root_rotation,
    solve_closed_form,
    solve_leg,
    solve_numerical,
)
from stepover_cli.robot.geometry import rpy_to_matrix
from stepover_cli.robot.leg_ik import in_range
from stepover_cli.robot.posture import configuration, frame_placements, half_sitting_joints, stand

from .conftest import sole_round_trip


@pytest.fixture(scope="module")
def robot():
    return load_robot(resolve_robot("hrp2"))


def random_poses(robot, n, seed):
    """Random reachable leg configurations: returns q (n, nq) and the sole poses they give."""
    rng = np.random.default_rng(seed)
    joints = np.tile(half_sitting_joints(robot), (n, 1))
    root = np.column_stack([rng.uniform(-0.2, 0.2, (n, 2)), rng.uniform(0.5, 0.7, n)])
    root_rot = rpy_to_matrix(rng.uniform(-0.3, 0.3, (n, 3)))
    q = configuration(robot, root, root_rot, joints)
    for leg in robot.legs.values():
        angles = rng.uniform(np.maximum(leg.lower, -1.0), np.minimum(leg.upper, 1.0), (n, 6))
        angles[:, 3] = rng.uniform(0.3, 2.0, n)
        q[:, list(leg.joint_q)] = angles
    return q


@pytest.mark.parametrize("side", ["right", "left"])
def test_closed_form_round_trip(robot, side):
    q = random_poses(robot, 3000, seed=1 if side == "right" else 2)
    leg = robot.legs[side]
    assert leg.closed_form
    sol, (xyz, rot), (xyz2, rot2) = sole_round_trip(robot, side, q, q)
    assert sol.reachable.all()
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


# The numerical IK, on HRP-2 with JVRC-1's leg chain (hip pitch, roll, yaw; knee offset).

REACHED = 1e-9
"""m and rad: a reached sole is this close to its target (NUMERICAL_REACHED is 1e-6)."""


def half_sitting_starts(robot, q):
    """``q`` with every leg at half-sitting: a cold start, as the whole-body fit's first pass."""
    starts = q.copy()
    starts[:, robot.pos_index] = half_sitting_joints(robot)
    return starts


def sole_miss(robot, q, leg, angles, xyz, rot):
    """The largest distance (m) and rotation-matrix difference of the sole that ``angles``
    place (Pinocchio's forward kinematics of the whole model) from ``xyz``, ``rot``."""
    placed = q.copy()
    placed[:, list(leg.joint_q)] = angles
    xyz2, rot2 = frame_placements(robot, placed, [leg.sole_frame])
    return (np.linalg.norm(xyz2[:, 0] - xyz, axis=1).max(), np.abs(rot2[:, 0] - rot).max())


def inside_ranges(leg, angles):
    return ((angles >= leg.lower - 1e-12) & (angles <= leg.upper + 1e-12)).all()


@pytest.mark.parametrize("side", ["right", "left"])
def test_numerical_ik_reaches_random_reachable_targets_from_half_sitting(jvrc1_ordered, side):
    robot = jvrc1_ordered
    leg = robot.legs[side]
    assert not leg.closed_form
    q = random_poses(robot, 200, seed=11 if side == "right" else 12)
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    sol = solve_leg(robot, side, half_sitting_starts(robot, q), root_rotation(q), xyz[:, 0],
                    rot[:, 0])
    assert sol.numerical and sol.reachable.all()
    assert max(sole_miss(robot, q, leg, sol.angles, xyz[:, 0], rot[:, 0])) < REACHED
    assert sol.miss_distance.max() < REACHED and sol.miss_angle.max() < REACHED
    assert inside_ranges(leg, sol.angles)
    check_solution(leg, sol, knee_min=0.0)


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(fractions=st.lists(st.floats(0.0, 1.0), min_size=6, max_size=6),
       turns=st.lists(st.integers(-40, 40), min_size=6, max_size=6))
@example(fractions=[0, 0, 0, 0, 0, 1], turns=[0, 0, 11, 0, 11, 0])
def test_numerical_ik_inverts_pinocchio_inside_the_ranges_from_any_turn(jvrc1_ordered,
                                                                         fractions, turns):
    """Any pose inside the joint ranges, started from the same angles turned by whole turns
    (a knee start of -23667 deg is 65.7 turns off): the IK comes back to the pose."""
    robot = jvrc1_ordered
    leg = robot.legs["left"]
    angles = leg.lower + np.array(fractions) * (leg.upper - leg.lower)
    angles[3] = max(angles[3], 0.2)
    q = stand(robot, half_sitting_joints(robot))[None]
    q[0, list(leg.joint_q)] = angles
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    starts = q.copy()
    starts[0, list(leg.joint_q)] = angles + 2 * np.pi * np.array(turns)
    sol = solve_leg(robot, "left", starts, root_rotation(q), xyz[:, 0], rot[:, 0])
    assert sol.reachable[0] and inside_ranges(leg, sol.angles)
    assert max(sole_miss(robot, q, leg, sol.angles, xyz[:, 0], rot[:, 0])) < REACHED


@given(lower=st.floats(-3.0, 0.0), span=st.floats(0.1, 5.0), turns=st.integers(-40, 40),
       fraction=st.floats(0.0, 1.0))
def test_in_range_gives_the_same_joint_position_inside_the_range(lower, span, turns, fraction):
    """An angle of the range turned by whole turns comes back to it, also at the range's ends
    where the turns' rounding puts it just outside; an angle no turn brings inside goes to the
    nearer end."""
    low, high = np.array([lower]), np.array([lower + span])
    angle = low + fraction * (high - low)
    back = in_range(angle + 2 * np.pi * turns, low, high)
    assert low[0] <= back[0] <= high[0]
    if span < 2 * np.pi - 1e-9:
        assert np.cos(back[0] - angle[0]) == pytest.approx(1.0, abs=1e-9)
    gap = 2 * np.pi - span
    if gap > 1e-6:
        above, under = np.array([high[0] + 0.3 * gap]), np.array([high[0] + 0.8 * gap])
        assert in_range(above, low, high)[0] == high[0]
        assert in_range(under, low, high)[0] == low[0]


def swing(robot, side, n):
    """An HRP-2-like step-over swing of ``side``'s leg over ``n`` samples: from half-sitting,
    the hip flexed to -85 deg and the knee to 115 deg with the foot pitched, and back (a
    smooth joint motion inside the ranges), the root moving forward; returns q (n, nq)."""
    s = 0.5 - 0.5 * np.cos(2 * np.pi * np.linspace(0.0, 1.0, n))
    hs = np.radians([0.0, 0.0, -26.0, 50.0, -24.0, 0.0])
    top = np.radians([8.0, 6.0, -85.0, 115.0, -20.0, -4.0])
    joints = np.tile(half_sitting_joints(robot), (n, 1))
    q = configuration(robot, np.column_stack([np.linspace(0, 0.3, n), np.zeros(n),
                                              np.full(n, 0.65)]),
                      rpy_to_matrix(np.column_stack([np.zeros((n, 2)), 0.2 * s])), joints)
    q[:, list(robot.legs[side].joint_q)] = hs + s[:, None] * (top - hs)
    return q


@pytest.mark.parametrize("fixture", ["jvrc1_ordered", "hrp2"])
def test_numerical_ik_follows_a_swing_without_jumps(fixture, request):
    """Cold-started from half-sitting at every sample, the IK follows the swing's soles to
    its joint motion: no jump between samples beyond the motion's own."""
    robot = request.getfixturevalue(fixture)
    leg = robot.legs["left"]
    q = swing(robot, "left", 240)
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    sol = solve_numerical(robot, leg, half_sitting_starts(robot, q), xyz[:, 0], rot[:, 0])
    assert sol.reachable.all()
    assert max(sole_miss(robot, q, leg, sol.angles, xyz[:, 0], rot[:, 0])) < REACHED
    truth = q[:, list(leg.joint_q)]
    assert np.abs(np.diff(sol.angles, axis=0)).max() <= np.abs(np.diff(truth, axis=0)).max() + 1e-8
    assert np.abs(sol.angles - truth).max() < 1e-8


def sole_past_the_ankle_range(robot):
    """The right leg, the robot standing at half-sitting (q, 1 x nq), and the right sole's
    pose (1 x 3, 1 x 3 x 3) with its ankle pitched 10 deg past the lower end of its range."""
    leg = robot.legs["right"]
    q = stand(robot, half_sitting_joints(robot))[None]
    past = q.copy()
    past[0, leg.joint_q[4]] = leg.lower[4] - np.radians(10)
    xyz, rot = frame_placements(robot, past, [leg.sole_frame])
    return leg, q, xyz[:, 0], rot[:, 0]


def test_a_target_only_reachable_past_a_range_is_named_as_the_closed_form_does(
        jvrc1_ordered):
    """A sole pitched 10 deg further than the ankle can turn: the IK, held at the ankle's
    limit inside the ranges, solves on past it and reaches the target; check_solution names
    the ankle past its range (an infeasible obstacle, as for a closed-form leg), which the
    planner's adaptation reads to turn the foot less."""
    robot = jvrc1_ordered
    leg, q, xyz, rot = sole_past_the_ankle_range(robot)
    sol = solve_leg(robot, "right", q, root_rotation(q), xyz, rot)
    assert sol.reachable[0]
    assert max(sole_miss(robot, q, leg, sol.angles, xyz, rot)) < REACHED
    assert np.degrees(sol.angles[0, 4]) == pytest.approx(np.degrees(leg.lower[4]) - 10, abs=1e-6)
    with pytest.raises(IKError, match=r"right ankle pitch at -85.0 deg is outside its range"):
        check_solution(leg, sol, knee_min=np.radians(15))


def test_a_joint_held_at_its_limit_is_named_when_the_target_stays_out_of_reach(jvrc1_ordered):
    """The sole too low for the straight leg and pitched past the ankle's range: unreached,
    the solver failure names the joints resting on a limit."""
    robot = jvrc1_ordered
    leg, q, xyz, rot = sole_past_the_ankle_range(robot)
    sol = solve_leg(robot, "right", q, root_rotation(q), xyz - [0.0, 0.0, 0.3], rot)
    assert not sol.reachable[0] and inside_ranges(leg, sol.angles)
    with pytest.raises(IKSolverError, match="at its lower limit"):
        check_solution(leg, sol, knee_min=np.radians(15))


def test_an_unreachable_target_is_a_solver_error_naming_its_sample_and_miss(jvrc1_ordered):
    robot = jvrc1_ordered
    leg = robot.legs["left"]
    n, k, drop = 12, 7, 0.2
    q = np.repeat(stand(robot, half_sitting_joints(robot))[None], n, axis=0)
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    target = xyz[:, 0].copy()
    target[k:, 2] -= drop
    times = 0.005 * np.arange(n)
    sol = solve_leg(robot, "left", q, root_rotation(q), target, rot[:, 0])
    assert sol.reachable[:k].all() and not sol.reachable[k:].any()
    # No nearer than the hip-to-ankle distance past thigh + shank, no farther than standing.
    beyond = (sol.reach[k] - 1) * (leg.thigh + leg.shank)
    assert 0 < beyond - 1e-9 < sol.miss_distance[k] < drop
    with pytest.raises(IKSolverError) as caught:
        check_solution(leg, sol, knee_min=0.0, times=times)
    error = caught.value
    assert (error.sample, error.time, error.missed) == (k, times[k], n - k)
    assert f"{sol.miss_distance[k] * 1000:.3f} mm" in str(error)
    assert f"sample {k} (t = {times[k]:.3f} s)" in str(error)
    assert isinstance(error, SolverError) and not isinstance(error, InfeasibleError)
    assert error.exit_code == 4
    assert str(pickle.loads(pickle.dumps(error))) == str(error)


def test_the_command_line_exits_4_on_an_ik_solver_error(monkeypatch):
    import stepover_cli.api

    def fail(*args, **kwargs):
        raise IKSolverError("left", 7, 0.035, 0.0123, 0.0, 3, "")

    monkeypatch.setattr(stepover_cli.api, "plan", fail)
    result = CliRunner().invoke(main, ["plan", "paper-15x5", "--json"])
    assert result.exit_code == 4
    assert result.stderr.strip().splitlines() == [
        "stepover: the left leg's numerical IK misses its sole target by 12.300 mm and "
        "0.000 deg at sample 7 (t = 0.035 s) and 2 later samples"]


def test_the_papers_step_over_feet_on_pitch_first_legs(paper_plan, straight_pitch_first):
    """HRP-2's planned soles of the paper's step-over, asked of the straight legs with
    JVRC-1's hip order from the same root poses: the numerical IK lands on every one (the
    closed form, which such legs got before, lands up to decimetres off)."""
    result, _ = paper_plan
    robot, m, feet = straight_pitch_first, result.motion, result.plan.feet
    every = slice(None, None, 5)
    q = configuration(robot, m.root_xyz[every], rpy_to_matrix(m.root_rpy[every]),
                      np.tile(half_sitting_joints(robot), (len(m.times[every]), 1)))
    closed_form_miss = 0.0
    for side, leg in robot.legs.items():
        xyz, rot = feet.position[side][every], feet.rotation(side)[every]
        sol = solve_leg(robot, side, q, root_rotation(q), xyz, rot)
        assert sol.reachable.all()
        assert max(sole_miss(robot, q, leg, sol.angles, xyz, rot)) < REACHED
        wrong = solve_closed_form(leg, q[:, :3], root_rotation(q), xyz, rot)
        closed_form_miss = max(closed_form_miss,
                               sole_miss(robot, q, leg, wrong.angles, xyz, rot)[0])
    assert closed_form_miss > 0.05


def test_a_solve_from_the_previous_solution_reuses_its_last_evaluations(jvrc1_ordered,
                                                                       monkeypatch):
    """As the whole-body fit does: the roots moved by a millimetre, the legs solved again
    from the previous solution. Lent that solution's evaluations, the solver gives the same
    angles to the bit with one Pinocchio evaluation fewer per sample; evaluations made at
    other angles are not used."""
    import stepover_cli.robot.leg_ik as leg_ik

    robot, side = jvrc1_ordered, "left"
    leg = robot.legs[side]
    q = random_poses(robot, 100, seed=21)
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    first = solve_leg(robot, side, half_sitting_starts(robot, q), root_rotation(q), xyz[:, 0],
                      rot[:, 0])
    moved = q.copy()
    moved[:, :2] += 1e-3
    moved[:, list(leg.joint_q)] = first.angles
    counted = []
    evaluate = leg_ik._evaluate

    def counting(model, data, frame, theta, rows, sole, jacobian):
        counted.append(len(rows))
        return evaluate(model, data, frame, theta, rows, sole, jacobian)

    monkeypatch.setattr(leg_ik, "_evaluate", counting)

    def solved(previous):
        counted.clear()
        sol = solve_leg(robot, side, moved, root_rotation(moved), xyz[:, 0], rot[:, 0],
                        previous)
        return sol, sum(counted)

    alone, evaluations = solved(None)
    lent, fewer = solved(first)
    assert alone.reachable.all() and np.array_equal(lent.angles, alone.angles)
    assert np.array_equal(lent.miss_distance, alone.miss_distance)
    assert fewer == evaluations - len(q)
    assert max(sole_miss(robot, moved, leg, lent.angles, xyz[:, 0], rot[:, 0])) < REACHED
    elsewhere = dataclasses.replace(first.evaluations, angles=first.evaluations.angles + 1e-9)
    other, same = solved(dataclasses.replace(first, evaluations=elsewhere))
    assert np.array_equal(other.angles, alone.angles) and same == evaluations
