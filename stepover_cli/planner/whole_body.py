"""Whole-body inverse kinematics of the planned motion (Fig. 1: CoM and feet to q).

The root (waist) height and yaw are given; its horizontal position is found so that the
whole-body CoM of the multibody model, with the legs reaching the planned feet and the chest,
head and arms on their profiles, lies above the planned CoM: a fixed-point iteration on the
CoM error, vectorized over the whole time series.
"""

from __future__ import annotations

import numpy as np

from ..robot import IKError, LegSolution, Robot, check_solution, solve_leg
from ..robot.leg_ik import rot_z
from ..robot.posture import com_positions, configuration
from .trajectories import FeetMotion


def solve_whole_body(robot: Robot, com_xy: np.ndarray, hip_height: np.ndarray,
                     root_yaw: np.ndarray, feet: FeetMotion, joints: np.ndarray,
                     iterations: int = 12, tolerance: float = 1e-10
                     ) -> tuple[np.ndarray, dict[str, LegSolution]]:
    """q (N, nq) whose CoM is above ``com_xy`` (N, 2), world frame, and the leg solutions.

    ``joints`` (N, n_joints) gives every non-leg joint in .pos order (legs are solved). The
    root's horizontal position is updated by a secant step per sample and axis on the CoM
    error, to ``tolerance`` (m): the multibody ZMP differentiates the CoM twice, so a loose
    fit would show as ZMP noise.
    """
    root_rot = rot_z(root_yaw)
    root_xy = com_xy.copy()
    slope = np.full_like(com_xy, 0.85)
    previous = None
    for _ in range(iterations):
        q = configuration(robot, np.column_stack([root_xy, hip_height]), root_rot, joints)
        legs = {}
        for side, leg in robot.legs.items():
            legs[side] = solve_leg(robot, side, q, feet.position[side], feet.rotation(side))
            q[:, list(leg.joint_q)] = legs[side].angles
        com = com_positions(robot, q)[:, :2]
        error = com_xy - com
        if np.abs(error).max() < tolerance:
            break
        if previous is not None:
            moved = root_xy - previous[0]
            ok = np.abs(moved) > 1e-12
            slope[ok] = np.clip((com - previous[1])[ok] / moved[ok], 0.3, 1.5)
        previous = (root_xy.copy(), com)
        root_xy = root_xy + error / slope
    return q, legs


def check_legs(robot: Robot, legs: dict[str, LegSolution], times: np.ndarray) -> None:
    """Raise IKError on the first sample out of reach, below q_min or past a joint limit."""
    for side, solution in legs.items():
        check_solution(robot.legs[side], solution, robot.config.knee_min, times)


__all__ = ["IKError", "check_legs", "solve_whole_body"]
