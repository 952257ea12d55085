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
