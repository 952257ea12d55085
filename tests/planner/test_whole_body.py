"""The whole-body CoM fit: the CoM lands on its target where the legs reach their feet; a
foot out of reach is the legs' reach bound, an unconverged fit a solver failure."""

import numpy as np
import pytest

from stepover_cli.errors import InfeasibleError, SolverError
from stepover_cli.planner.trajectories import FeetMotion
from stepover_cli.planner.whole_body import CONVERGED, check_fit, check_legs, solve_whole_body
from stepover_cli.robot.posture import com_positions, half_sitting_joints, stand

TIMES = np.array([0.0, 0.005])


def standing_fit(hrp2, com_shift_x: float, front_foot_x: float):
    """Two samples of the robot standing, the CoM target moved forward by ``com_shift_x`` and
    the right foot placed ``front_foot_x`` ahead (m, world frame)."""
    q = stand(hrp2, half_sitting_joints(hrp2))
    com = com_positions(hrp2, q[None])[0]
    soles = {"right": np.array([0.0, -0.095, 0.0]), "left": np.array([0.0, 0.095, 0.0])}
    soles["right"][0] += front_foot_x
    feet = FeetMotion(position={s: np.tile(p, (2, 1)) for s, p in soles.items()},
                      pitch={s: np.zeros(2) for s in soles}, yaw={s: np.zeros(2) for s in soles},
                      knots=())
    target = np.tile(com[:2] + [com_shift_x, 0.0], (2, 1))
    solution = solve_whole_body(hrp2, target, np.full(2, q[2]), np.zeros(2), feet,
                                np.tile(half_sitting_joints(hrp2), (2, 1)), None)
    return solution, target


def test_the_fit_puts_the_whole_body_com_on_its_target(hrp2):
    solution, target = standing_fit(hrp2, 0.03, 0.0)
    check_legs(hrp2, solution.legs, TIMES)
    check_fit(solution.miss, TIMES)
    assert np.allclose(com_positions(hrp2, solution.q)[:, :2], target, atol=1e-7)
    assert solution.miss.max() < CONVERGED


def test_a_foot_out_of_reach_is_named_as_the_legs_reach(hrp2):
    solution, _ = standing_fit(hrp2, 0.0, 1.2)
    with pytest.raises(InfeasibleError) as caught:
        check_legs(hrp2, solution.legs, TIMES)
    assert caught.value.bound == "leg reach" and "right" in str(caught.value)


def test_an_unconverged_fit_is_a_solver_failure_at_its_worst_sample():
    check_fit(np.array([0.0, 0.5 * CONVERGED]), TIMES)
    with pytest.raises(SolverError, match=r"misses its target by 0\.003 mm .* at t = 0\.005 s"):
        check_fit(np.array([2 * CONVERGED, 3 * CONVERGED]), TIMES)


def test_a_fit_started_from_a_previous_one_lands_where_a_fresh_fit_does(hrp2):
    """A stance with the feet apart and turned, the waist yawing and the CoM target moving;
    then the targets shifted by a few millimetres, as a second-stage pass shifts them: the
    fit carried from the first (its Newton start and Broyden steps) and a fresh fit both put
    the CoM on the new targets, and their joint angles agree within the tolerance stated in
    WholeBody.start_for (1e-6 rad)."""
    from stepover_cli.planner.whole_body import TOLERANCE

    n = 40
    q0 = stand(hrp2, half_sitting_joints(hrp2))
    com0 = com_positions(hrp2, q0[None])[0]
    yaw = np.linspace(0.0, 0.3, n)
    soles = {"right": np.array([0.12, -0.1, 0.0]), "left": np.array([-0.1, 0.09, 0.0])}
    feet = FeetMotion(position={s: np.tile(p, (n, 1)) for s, p in soles.items()},
                      pitch={s: np.zeros(n) for s in soles},
                      yaw={"right": np.full(n, 0.2), "left": np.full(n, -0.1)}, knots=())
    target = com0[:2] + np.column_stack([np.linspace(-0.02, 0.03, n), 0.01 * np.sin(yaw)])
    height, joints = np.full(n, q0[2] - 0.02), np.tile(half_sitting_joints(hrp2), (n, 1))
    first = solve_whole_body(hrp2, target, height, yaw, feet, joints, None)
    shift = np.column_stack([0.004 * np.cos(8 * yaw), -0.003 * np.sin(5 * yaw)])
    carried = solve_whole_body(hrp2, target + shift, height, yaw, feet, joints,
                               first.start_for(shift))
    fresh = solve_whole_body(hrp2, target + shift, height, yaw, feet, joints, None)
    for solution in (first, carried, fresh):
        assert solution.miss.max() < TOLERANCE
    np.testing.assert_allclose(com_positions(hrp2, carried.q)[:, :2], target + shift,
                               atol=TOLERANCE)
    np.testing.assert_allclose(carried.q[:, hrp2.pos_index], fresh.q[:, hrp2.pos_index],
                               atol=1e-6, rtol=0)
