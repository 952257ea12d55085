"""Whole-body inverse kinematics of the planned motion (Fig. 1: CoM and feet to q).

The root (waist) height and yaw are given; its horizontal position is found so that the
whole-body CoM of the multibody model, with the legs reaching the planned feet and the chest,
head and arms on their profiles, lies above the planned CoM: a fixed-point iteration on the
CoM error, vectorized over the whole time series.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import SolverError
from ..robot import LegSolution, Robot, check_solution, root_rotation, solve_leg
from ..robot.geometry import rotation_about
from ..robot.posture import com_positions, configuration
from .trajectories import FeetMotion

ITERATIONS = 12
"""Secant steps on the CoM error at most."""
TOLERANCE = 1e-8
"""m: the CoM fit stops here. The multibody ZMP differentiates the CoM twice, so a loose fit
would show as ZMP noise (1e-8 m of CoM noise is 0.1 mm of ZMP at 5 ms)."""
CONVERGED = 1e-6
"""m: a CoM fit worse than this after all iterations is a solver failure, not a motion."""
INITIAL_SLOPE = 0.85
"""d(CoM)/d(root), per horizontal axis, of the first secant step: the CoM moves by about
0.85 of a root shift with the feet held (the legs, some 15 % of the mass, stay behind)."""
SLOPE_RANGE = (0.3, 1.5)
"""The secant slope is clipped to this range: outside it a step is dominated by the legs'
IK noise rather than by the body's shift, and would overshoot or stall."""
MOVED = 1e-12
"""m: a root that moved less than this gives no secant slope (the previous one is kept)."""


@dataclass(frozen=True, eq=False)
class Start:
    """Where the CoM fit starts, per sample: the root's horizontal position (N, 2), world
    frame, and the secant slopes d(CoM)/d(root) (N, 2) of its first step."""

    root_xy: np.ndarray
    slope: np.ndarray

    def cropped(self, keep) -> Start:
        """The start at the samples ``keep`` (a slice or an index array)."""
        return Start(root_xy=self.root_xy[keep], slope=self.slope[keep])


@dataclass(frozen=True, eq=False)
class WholeBody:
    """A whole-body configuration series: q (N, nq), the leg solutions by side, the last
    secant slopes d(CoM)/d(root) (N, 2) of the CoM fit and its miss (N,), m: the largest
    horizontal CoM error left (below TOLERANCE where the fit converged)."""

    q: np.ndarray
    legs: dict[str, LegSolution]
    slope: np.ndarray
    miss: np.ndarray

    def cropped(self, keep) -> WholeBody:
        """The solution at the samples ``keep`` (a slice or an index array)."""
        return WholeBody(q=self.q[keep],
                         legs={side: leg.cropped(keep) for side, leg in self.legs.items()},
                         slope=self.slope[keep], miss=self.miss[keep])

    def start_for(self, com_shift: np.ndarray) -> Start:
        """The start of a fit of the CoM targets shifted by ``com_shift`` (N, 2): each root
        shifted by the shift over its slope, the slopes carried on. The fit then needs fewer
        steps and lands elsewhere within TOLERANCE: on the bundled samples, joint angles
        within 1e-7 rad (tolerance stated: 1e-6 rad) of a start with the root shifted by the
        CoM shift itself and the slopes at INITIAL_SLOPE."""
        return Start(root_xy=self.q[:, :2] + com_shift / self.slope, slope=self.slope)


def solve_whole_body(robot: Robot, com_xy: np.ndarray, root_height: np.ndarray,
                     root_yaw: np.ndarray, feet: FeetMotion, joints: np.ndarray,
                     start: Start | None) -> WholeBody:
    """The configurations whose CoM is above ``com_xy`` (N, 2), world frame.

    ``joints`` (N, n_joints) gives every non-leg joint in .pos order (legs are solved). The
    root's horizontal position is updated by a secant step per sample and axis on the CoM
    error, to TOLERANCE (m), at most ITERATIONS times; what a sample still misses after them
    is the solution's ``miss`` (check_fit judges it). A ``start``, e.g. from the fit of a
    previous pass (``WholeBody.start_for``), saves iterations; without one the root starts
    above the CoM target with the slopes INITIAL_SLOPE. The CoM is Pinocchio's
    (robot/posture.com_positions).

    A run of samples asking for the same posture (the same CoM target, root height and yaw,
    feet, joints and start: the robot standing still) is solved once: the fit of a sample
    does not depend on the others, so the result is the same as solving each.
    """
    key = np.column_stack([com_xy, root_height, root_yaw, joints]
                          + [feet.position[s] for s in robot.legs]
                          + [feet.rotation(s).reshape(len(com_xy), -1) for s in robot.legs]
                          + ([] if start is None else [start.root_xy, start.slope]))
    new = np.concatenate([[True], (key[1:] != key[:-1]).any(axis=1)])
    if not new.all():
        first = np.flatnonzero(new)
        part = solve_whole_body(
            robot, com_xy[first], root_height[first], root_yaw[first], feet.cropped(first),
            joints[first], None if start is None else start.cropped(first))
        return part.cropped(np.cumsum(new) - 1)
    root_xy = com_xy.copy() if start is None else start.root_xy.copy()
    slope = np.full_like(com_xy, INITIAL_SLOPE) if start is None else start.slope.copy()
    q = configuration(robot, np.column_stack([root_xy, root_height]),
                      rotation_about("z", root_yaw), joints)
    root_rot = root_rotation(q)
    legs = {side: None for side in robot.legs}
    miss = np.zeros(len(com_xy))
    active = np.arange(len(com_xy))
    previous = None
    sole_rot = {side: feet.rotation(side) for side in robot.legs}
    for _ in range(ITERATIONS):
        q[active, :2] = root_xy[active]
        for side, leg in robot.legs.items():
            solution = solve_leg(robot, side, q[active], root_rot[active],
                                 feet.position[side][active], sole_rot[side][active])
            q[np.ix_(active, leg.joint_q)] = solution.angles
            legs[side] = _merge(legs[side], solution, active)
        com = com_positions(robot, q[active])[:, :2]
        error = com_xy[active] - com
        miss[active] = np.abs(error).max(axis=1)
        if previous is not None:
            moved = root_xy[active] - previous[0]
            ok = np.abs(moved) > MOVED
            rates = slope[active]
            rates[ok] = np.clip((com - previous[1])[ok] / moved[ok], *SLOPE_RANGE)
            slope[active] = rates
        keep = np.abs(error).max(axis=1) >= TOLERANCE
        if not keep.any():
            break
        previous = (root_xy[active][keep], com[keep])
        root_xy[active] += error / slope[active]
        active = active[keep]
    return WholeBody(q=q, legs=legs, slope=slope, miss=miss)


def check_fit(miss: np.ndarray, times: np.ndarray) -> None:
    """SolverError when the CoM fit misses (``miss`` (N,), m, at ``times``, s) by more than
    CONVERGED anywhere: a solver failure, not a motion (check_legs first names a leg that
    cannot reach, which is what usually stalls the fit)."""
    k = int(np.argmax(miss))
    if miss[k] > CONVERGED:
        raise SolverError(f"the whole-body CoM misses its target by {miss[k] * 1000:.3f} mm "
                          f"after {ITERATIONS} iterations, at t = {times[k]:.3f} s")


def _merge(into: LegSolution | None, part: LegSolution, rows: np.ndarray) -> LegSolution:
    """``into`` with the samples ``rows`` replaced by ``part``."""
    return part if into is None else into.replaced(rows, part)


def check_legs(robot: Robot, legs: dict[str, LegSolution], times: np.ndarray) -> None:
    """Raise IKError on the first sample out of reach, below q_min or past a joint limit."""
    for side, solution in legs.items():
        check_solution(robot.legs[side], solution, robot.config.knee_min, times)

