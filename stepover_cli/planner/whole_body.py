"""Whole-body inverse kinematics of the planned motion (Fig. 1: CoM and feet to q).

The root (waist) height and yaw are given; its horizontal position is found so that the
whole-body CoM of the multibody model, with the legs reaching the planned feet and the chest,
head and arms on their profiles, lies above the planned CoM: a fixed-point iteration on the
CoM error, vectorized over the whole time series. The first fit steps each axis by its own
secant slope; a fit that starts from a previous one (the second stage's passes) steps by a
2 x 2 estimate of d(CoM)/d(root) carried from it, corrected by Broyden's rank-one update
after each step (the axes are coupled: a root moved along x moves the CoM along y by some
2 % of it, which a slope per axis reads as its own).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import SolverError
from ..robot import LegSolution, Robot, check_solution, root_rotation, solve_leg
from ..robot.geometry import rotation_about
from ..robot.posture import com_positions, configuration
from ..robot.reduced import locked_where_still
from .runs import run_starts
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
COUPLING_MAX = 0.3
"""The largest cross term of an updated d(CoM)/d(root) estimate (some 0.02 on HRP-2): an
update outside this or SLOPE_RANGE is dominated by the legs' IK noise and is not taken."""


@dataclass(frozen=True, eq=False)
class Start:
    """Where the CoM fit starts, per sample: the root's horizontal position (N, 2), world
    frame, the estimate of d(CoM)/d(root) (N, 2, 2) of its first step, and the leg solutions
    by side its legs start from (a previous fit's)."""

    root_xy: np.ndarray
    jacobian: np.ndarray
    legs: dict[str, LegSolution]

    def cropped(self, keep) -> Start:
        """The start at the samples ``keep`` (a slice or an index array)."""
        return Start(root_xy=self.root_xy[keep], jacobian=self.jacobian[keep],
                     legs={side: leg.cropped(keep) for side, leg in self.legs.items()})


@dataclass(frozen=True, eq=False)
class WholeBody:
    """A whole-body configuration series: q (N, nq), the leg solutions by side, the CoM
    (N, 3) of q (world frame, Pinocchio's, as the fit last computed it), the fit's estimate
    of d(CoM)/d(root) (N, 2, 2) and its miss (N,), m: the largest horizontal CoM error left
    (below TOLERANCE where the fit converged)."""

    q: np.ndarray
    legs: dict[str, LegSolution]
    com: np.ndarray
    jacobian: np.ndarray
    miss: np.ndarray

    def cropped(self, keep) -> WholeBody:
        """The solution at the samples ``keep`` (a slice or an index array)."""
        return WholeBody(q=self.q[keep],
                         legs={side: leg.cropped(keep) for side, leg in self.legs.items()},
                         com=self.com[keep], jacobian=self.jacobian[keep],
                         miss=self.miss[keep])

    def replaced(self, rows: slice, part: WholeBody) -> WholeBody:
        """This solution with the samples ``rows`` (a slice) replaced by ``part``."""
        index = np.arange(len(self.q))[rows]
        fields = {}
        for name in ("q", "com", "jacobian", "miss"):
            values = getattr(self, name).copy()
            values[index] = getattr(part, name)
            fields[name] = values
        return WholeBody(legs={side: _merge(leg, part.legs[side], index)
                               for side, leg in self.legs.items()}, **fields)

    def start_for(self, com_shift: np.ndarray) -> Start:
        """The start of a fit of the CoM targets shifted by ``com_shift`` (N, 2): each root
        shifted by the Newton step of the estimate of d(CoM)/d(root), the estimate carried
        on, the legs starting from this solution's. The fit then needs fewer steps and lands
        elsewhere within TOLERANCE: on the bundled samples, joint angles within 1e-7 rad
        (tolerance stated: 1e-6 rad) of a start with the root shifted by the CoM shift itself
        and the slopes at INITIAL_SLOPE."""
        return Start(root_xy=self.q[:, :2] + _newton_step(self.jacobian, com_shift),
                     jacobian=self.jacobian, legs=self.legs)


def solve_whole_body(robot: Robot, com_xy: np.ndarray, root_height: np.ndarray,
                     root_yaw: np.ndarray, feet: FeetMotion, joints: np.ndarray,
                     start: Start | None) -> WholeBody:
    """The configurations whose CoM is above ``com_xy`` (N, 2), world frame.

    ``joints`` (N, n_joints) gives every non-leg joint in .pos order (legs are solved). The
    root's horizontal position is updated by a step per sample on the CoM error, to
    TOLERANCE (m), at most ITERATIONS times; what a sample still misses after them is the
    solution's ``miss`` (check_fit judges it). Without a ``start`` the root starts above the
    CoM target and steps by a secant slope per axis (INITIAL_SLOPE first), while Broyden's
    update builds the 2 x 2 estimate the solution carries; a ``start``, e.g. from the fit of
    a previous pass (``WholeBody.start_for``), saves iterations: its steps are Newton steps
    of that estimate, updated after each. The CoM is Pinocchio's
    (robot/posture.com_positions).

    A run of samples asking for the same posture (the same CoM target, root height and yaw,
    feet, joints and start: the robot standing still) is solved once: the fit of a sample
    does not depend on the others, so the result is the same as solving each.
    """
    new = run_starts(com_xy, root_height, root_yaw, joints,
                     *[feet.position[s] for s in robot.legs], *[feet.pitch[s] for s in robot.legs],
                     *[feet.yaw[s] for s in robot.legs],
                     *([] if start is None else [start.root_xy, start.jacobian,
                                                 *[leg.angles for leg in start.legs.values()]]))
    if not new.all():
        first = np.flatnonzero(new)
        part = solve_whole_body(
            robot, com_xy[first], root_height[first], root_yaw[first], feet.cropped(first),
            joints[first], None if start is None else start.cropped(first))
        return part.cropped(np.cumsum(new) - 1)
    n = len(com_xy)
    root_now = com_xy.copy() if start is None else start.root_xy.copy()
    slope_now = np.full_like(com_xy, INITIAL_SLOPE)
    jacobian_now = (np.tile(INITIAL_SLOPE * np.eye(2), (n, 1, 1)) if start is None
                    else start.jacobian.copy())
    q = configuration(robot, np.column_stack([root_now, root_height]),
                      rotation_about("z", root_yaw), joints)
    if start is not None:
        for side, leg in robot.legs.items():
            q[:, leg.joint_q] = start.legs[side].angles
    moving = locked_where_still(robot, q, sum((leg.joint_q for leg in robot.legs.values()), ()))
    legs = {side: None for side in robot.legs}
    com, jacobian, miss = np.empty((n, 3)), np.empty((n, 2, 2)), np.zeros(n)
    # the samples still iterating, and their inputs and state, shrunk as samples converge
    active = np.arange(n)
    q_now, root_rot, target = q.copy(), root_rotation(q), com_xy
    soles = {side: (feet.position[side], feet.rotation(side)) for side in robot.legs}
    previous = None
    last = {side: None for side in robot.legs} if start is None else dict(start.legs)
    for _ in range(ITERATIONS):
        q_now[:, :2] = root_now
        for side, leg in robot.legs.items():
            last[side] = solve_leg(robot, side, q_now, root_rot, *soles[side], last[side])
            q_now[:, leg.joint_q] = last[side].angles
            legs[side] = _merge(legs[side], last[side], active)
        com_now = com_positions(robot, q_now, moving)
        q[active], com[active] = q_now, com_now
        error = target - com_now[:, :2]
        miss_now = np.abs(error).max(axis=1)
        miss[active] = miss_now
        if previous is not None:
            moved, change = root_now - previous[0], com_now[:, :2] - previous[1]
            ok = np.abs(moved) > MOVED
            slope_now[ok] = np.clip(change[ok] / moved[ok], *SLOPE_RANGE)
            jacobian_now = _broyden(jacobian_now, moved, change)
        jacobian[active] = jacobian_now
        keep = miss_now >= TOLERANCE
        if not keep.any():
            break
        previous = (root_now[keep], com_now[keep, :2])
        step = error / slope_now if start is None else _newton_step(jacobian_now, error)
        root_now = (root_now + step)[keep]
        active, q_now, root_rot, target, slope_now, jacobian_now = (
            active[keep], q_now[keep], root_rot[keep], target[keep], slope_now[keep],
            jacobian_now[keep])
        soles = {side: (xyz[keep], rot[keep]) for side, (xyz, rot) in soles.items()}
        last = {side: solution.cropped(keep) for side, solution in last.items()}
    return WholeBody(q=q, legs=legs, com=com, jacobian=jacobian, miss=miss)


def _newton_step(jacobian: np.ndarray, error: np.ndarray) -> np.ndarray:
    """J^-1 e (N, 2) for the estimates J (N, 2, 2) and errors e (N, 2), written out."""
    (a, b), (c, d) = jacobian[:, 0].T, jacobian[:, 1].T
    return np.column_stack([d * error[:, 0] - b * error[:, 1],
                            a * error[:, 1] - c * error[:, 0]]) / (a * d - b * c)[:, None]


def _broyden(jacobian: np.ndarray, moved: np.ndarray, change: np.ndarray) -> np.ndarray:
    """Broyden's update of the estimates J (N, 2, 2) by the root's move dr and the CoM's
    change dc (N, 2): J + (dc - J dr) dr^T / |dr|^2, where the root moved more than MOVED and
    the update keeps the slopes in SLOPE_RANGE and the cross terms under COUPLING_MAX."""
    size = (moved ** 2).sum(axis=1)
    moves = size > MOVED ** 2
    residual = change - np.einsum("nij,nj->ni", jacobian, moved)
    updated = jacobian + residual[:, :, None] * moved[:, None, :] / np.where(
        moves, size, 1.0)[:, None, None]
    slopes, cross = updated[:, [0, 1], [0, 1]], np.abs(updated[:, [0, 1], [1, 0]])
    sane = moves & ((slopes >= SLOPE_RANGE[0]) & (slopes <= SLOPE_RANGE[1])
                    & (cross < COUPLING_MAX)).all(axis=1)
    return np.where(sane[:, None, None], updated, jacobian)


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

