"""Leg inverse kinematics: root pose and sole pose to the six leg angles.

The closed form holds for legs whose joints run hip yaw (z), roll (x), pitch (y), knee,
ankle pitch (y), roll (x) from the root, whose three hip axes and two ankle axes meet in a
point each, with thigh and shank straight along z (HRP-2's layout); the model decides, and
checks it by a round trip at load (robot/model.py). Other legs are solved numerically:
Levenberg-Marquardt on Pinocchio's frame Jacobian of the leg chain, inside the joint ranges.
All poses are in the world frame; arrays carry a leading time axis N.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..config.robot_config import LEG_ROLES
from ..errors import IKSolverError, InfeasibleError
from .geometry import turned_about
from .model import LegChain, LegGeometry, Robot
from .posture import root_rotation
from .se3_log import log6, right_jacobian_inverse

REACH_TOLERANCE = 1e-12
"""m: a hip-to-ankle distance this much over the straight leg still counts as reachable."""
FOLDED_TOLERANCE = 1e-9
"""m: the hip-to-ankle distance must exceed |thigh - shank| by this (a fully folded knee has
no unique solution)."""
SINE_RULE_GUARD = 1e-12
"""m: smallest hip-to-ankle distance divided by in the knee's sine rule (no 0/0)."""
BOUND_TOLERANCE = 1e-9
"""rad: a joint this close outside its range or below q_min still counts as inside."""
NUMERICAL_ITERATIONS = 60
"""Levenberg-Marquardt iterations per sample at most."""
NUMERICAL_DAMPING = 1e-9
"""The constant part of the Levenberg-Marquardt damping (m^2, rad^2): keeps a step finite
at a singular pose (a straight knee)."""
NUMERICAL_TOLERANCE = 1e-12
"""Norm of the sole-pose error (log6, m and rad) at which a sample's iterations stop."""
STALLED = 1e-14
"""rad: a sample whose step (inside the ranges) moves no joint by more than this stops: it
rests at a limit or at the nearest pose it can reach."""
NUMERICAL_REACHED = 1e-6
"""m and rad: a sample whose sole ends within this of its target's position and rotation
is reached."""
CONTINUITY = 0.1
"""rad: a sample whose solution turns a joint by more than this from both its own start
and the previous sample's solution is solved again from the previous sample (20 rad/s at
a 5 ms sampling: another branch, not a motion)."""
HELD = 0.5
"""A sample with a joint on a limit whose error norm keeps more than this share of itself
HELD_ITERATIONS iterations in a row rests against that limit and stops (away from the
limits the error falls quadratically)."""
HELD_ITERATIONS = 8
"""Iterations in a row of HELD progress on a limit that stop a sample."""
PAST_LIMITS = np.pi
"""rad: how far past its range a joint may turn when a sample is solved again because it is
reachable only past a range (half a turn each way)."""
KNEE = LEG_ROLES.index("knee")
"""Column of the knee in the leg's angles."""


class IKError(InfeasibleError):
    """A sole pose the leg cannot reach, or that breaks a joint bound; says which and when.

    An InfeasibleError (exit code 3): the planned feet, which the obstacle dictates, ask
    for more than the leg can do; it is not a solver failure. (A numerical solution that
    misses its target raises IKSolverError, exit code 4: the solver's limitation.)
    """


@dataclass(frozen=True, eq=False)
class ChainEvaluations:
    """The leg chain's kinematics where the numerical IK last evaluated each sample: its
    angles (N, 6, chain order), the sole's placement in the chain's base (root) frame
    (N, 4, 4) and the sole's frame Jacobian in the sole frame (N, 6, 6) there, as Pinocchio
    computed them. A solve starting a sample at exactly these angles takes its first
    evaluation from here: the numbers Pinocchio would compute again."""

    angles: np.ndarray
    sole: np.ndarray
    jacobian: np.ndarray

    def cropped(self, keep) -> ChainEvaluations:
        """The evaluations of the samples ``keep`` (a slice or an index array)."""
        return ChainEvaluations(self.angles[keep], self.sole[keep], self.jacobian[keep])

    def replaced(self, rows: np.ndarray, part: ChainEvaluations) -> ChainEvaluations:
        """These evaluations with the samples ``rows`` (an index array) replaced by
        ``part``'s."""
        fields = [getattr(self, name).copy() for name in ("angles", "sole", "jacobian")]
        for values, new in zip(fields, (part.angles, part.sole, part.jacobian)):
            values[rows] = new
        return ChainEvaluations(*fields)


@dataclass(frozen=True)
class LegSolution:
    """Leg angles (N, 6) in the order hip yaw, roll, pitch, knee, ankle pitch, roll, and checks.

    ``reach`` is the hip-to-ankle distance over the sum of thigh and shank (1 = straight leg).
    ``miss_distance`` (m) and ``miss_angle`` (rad) are how far the sole the angles place is
    from its target, in position and rotation. ``numerical`` says the numerical solver made
    it: a sample not ``reachable`` is then one it did not reach, not one proven out of reach
    (the closed form's: farther than the straight leg, or nearer than the folded one).
    ``evaluations`` are the numerical solver's last, for a solve that starts from these
    angles (``solve_numerical``'s ``known``); None for the closed form's.
    """

    angles: np.ndarray
    reachable: np.ndarray
    reach: np.ndarray
    miss_distance: np.ndarray
    miss_angle: np.ndarray
    numerical: bool
    evaluations: ChainEvaluations | None = None

    @property
    def knee(self) -> np.ndarray:
        """The knee angle q_k (rad), 0 when the leg is straight."""
        return self.angles[:, KNEE]

    def cropped(self, keep) -> LegSolution:
        """The solution at the samples ``keep`` (a slice or an index array)."""
        return LegSolution(angles=self.angles[keep], reachable=self.reachable[keep],
                           reach=self.reach[keep], miss_distance=self.miss_distance[keep],
                           miss_angle=self.miss_angle[keep], numerical=self.numerical,
                           evaluations=None if self.evaluations is None
                           else self.evaluations.cropped(keep))

    def replaced(self, rows: np.ndarray, part: LegSolution) -> LegSolution:
        """This solution with the samples ``rows`` (an index array) replaced by ``part``."""
        fields = {}
        for name in ("angles", "reachable", "reach", "miss_distance", "miss_angle"):
            values = getattr(self, name).copy()
            values[rows] = getattr(part, name)
            fields[name] = values
        both = self.evaluations is not None and part.evaluations is not None
        return LegSolution(**fields, numerical=self.numerical or part.numerical,
                           evaluations=self.evaluations.replaced(rows, part.evaluations)
                           if both else None)


def hip_from_ankle(leg: LegGeometry, root_xyz: np.ndarray, root_rot: np.ndarray,
                   sole_xyz: np.ndarray, sole_rot: np.ndarray) -> np.ndarray:
    """The hip joints' centre seen from the ankle (N, 3), world frame, for root poses
    (N, 3), (N, 3, 3) and sole poses (N, 3), (N, 3, 3): the ankle ``ankle_height`` above the
    sole point along the sole's z axis."""
    hip = root_xyz + root_rot @ leg.hip_joint_offset
    return hip - (sole_xyz + sole_rot[:, :, 2] * leg.ankle_height)


def solve_closed_form(leg: LegGeometry, root_xyz: np.ndarray, root_rot: np.ndarray,
                      sole_xyz: np.ndarray, sole_rot: np.ndarray) -> LegSolution:
    """Closed-form leg IK, vectorized over N samples.

    With r the hip centre seen from the ankle in the ankle frame, |r| = C, the knee follows from
    the law of cosines C^2 = A^2 + B^2 + 2AB cos(q_k); the ankle roll (kept within +/-90 deg)
    and pitch align the ankle with r; the hip yaw, roll and pitch are read off
    R = R_root^T R_ankle Rx(-q5) Ry(-(q3+q4)) = Rz(q0) Rx(q1) Ry(q2). A pose out of reach is
    clipped to the straight leg and flagged, its miss the distance past it (the sole's
rotation is kept). Frames: positions and rotations in the world.
    """
    a, b = leg.thigh, leg.shank
    r = np.einsum("nji,nj->ni", sole_rot, hip_from_ankle(leg, root_xyz, root_rot, sole_xyz,
                                                         sole_rot))
    c = np.linalg.norm(r, axis=1)
    reach = c / (a + b)
    reachable = (c <= a + b + REACH_TOLERANCE) & (c >= abs(a - b) + FOLDED_TOLERANCE)
    cos_knee = np.clip((c**2 - a**2 - b**2) / (2 * a * b), -1.0, 1.0)
    knee = np.arccos(cos_knee)
    alpha = np.arcsin(np.clip(a * np.sin(knee) / np.maximum(c, SINE_RULE_GUARD), -1.0, 1.0))
    up = np.where(r[:, 2] < 0.0, -1.0, 1.0)
    ankle_roll = np.arctan2(up * r[:, 1], up * r[:, 2])
    ankle_pitch = -np.arctan2(r[:, 0], up * np.hypot(r[:, 1], r[:, 2])) - alpha
    hip_rot = turned_about(turned_about(np.swapaxes(root_rot, 1, 2) @ sole_rot, "x", -ankle_roll),
                           "y", -(knee + ankle_pitch))
    hip_yaw = np.arctan2(-hip_rot[:, 0, 1], hip_rot[:, 1, 1])
    hip_roll = np.arctan2(hip_rot[:, 2, 1], -hip_rot[:, 0, 1] * np.sin(hip_yaw)
                          + hip_rot[:, 1, 1] * np.cos(hip_yaw))
    hip_pitch = np.arctan2(-hip_rot[:, 2, 0], hip_rot[:, 2, 2])
    angles = np.stack([hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll], axis=1)
    miss = np.maximum(np.maximum(c - (a + b), abs(a - b) - c), 0.0)
    return LegSolution(angles=angles, reachable=reachable, reach=reach, miss_distance=miss,
                       miss_angle=np.zeros(len(c)), numerical=False)


def solve_numerical(robot: Robot, leg: LegGeometry, q: np.ndarray, sole_xyz: np.ndarray,
                    sole_rot: np.ndarray, known: ChainEvaluations | None = None) -> LegSolution:
    """Leg IK of any leg layout: Levenberg-Marquardt on the leg chain, inside its ranges.

    ``q`` (N, nq) holds the root poses and each sample's start (its leg angles, e.g. a
    previous solution of the same sample; brought into the joint ranges). All samples are
    solved together from their starts (``levenberg_marquardt``, which takes a sample's first
    evaluation from ``known`` where that was made at its start); then, in time order, a
    sample after a reached one that is left unreached, or whose solution jumps (CONTINUITY)
    from both its start and the previous sample's solution, is solved again warm-started
    from the previous sample's solution, and the better of the two kept. A sample still
    unreached with a joint held at a limit is solved once more from there with the ranges
    widened by PAST_LIMITS: when that reaches the target, the solution is that one, its
    joints past their ranges for check_solution to name (as the closed form's would be).
    Frames: ``q``'s root and the sole poses (N, 3), (N, 3, 3) in the world; the chain works
    in the root frame. ``robot`` is the leg's robot (its model is the one ``leg`` was
    measured on).
    """
    chain = leg.chain
    columns = list(chain.roles)
    lower, upper = leg.lower[columns], leg.upper[columns]
    root_rot = root_rotation(q)
    target_rot = np.swapaxes(root_rot, 1, 2) @ sole_rot
    target_xyz = np.einsum("nji,nj->ni", root_rot, sole_xyz - q[:, :3])
    starts = in_range(q[:, list(leg.joint_q)][:, columns], lower, upper)

    def solve(rows, start, known=None):
        return levenberg_marquardt(chain, lower, upper, target_xyz[rows], target_rot[rows],
                                   start, known)

    theta, distance, angle, evaluations = solve(slice(None), starts, known)
    reached = _reached(distance, angle)
    k = _doubtful(starts, theta, reached, 1)
    while k < len(theta):
        again = solve(slice(k, k + 1), theta[k - 1:k])
        if _better(again, theta[k - 1], theta[k], reached[k], distance[k]):
            theta[k], distance[k], angle[k] = again[0][0], again[1][0], again[2][0]
            evaluations = evaluations.replaced(np.array([k]), again[3])
            reached[k] = _reached(distance[k], angle[k])
        k = _doubtful(starts, theta, reached, k + 1)
    held = np.flatnonzero(~reached & _at_a_limit(theta, lower, upper))
    if held.size:
        past = levenberg_marquardt(chain, lower - PAST_LIMITS, upper + PAST_LIMITS,
                                   target_xyz[held], target_rot[held], theta[held])
        hit = _reached(past[1], past[2])
        rows = held[hit]
        theta[rows], distance[rows], angle[rows], reached[rows] = (
            past[0][hit], past[1][hit], past[2][hit], True)
        evaluations = evaluations.replaced(rows, past[3].cropped(hit))
    angles = np.empty_like(theta)
    angles[:, columns] = theta
    span = hip_from_ankle(leg, q[:, :3], root_rot, sole_xyz, sole_rot)
    return LegSolution(angles=angles, reachable=reached,
                       reach=np.linalg.norm(span, axis=1) / (leg.thigh + leg.shank),
                       miss_distance=distance, miss_angle=angle, numerical=True,
                       evaluations=evaluations)


def levenberg_marquardt(chain: LegChain, lower: np.ndarray, upper: np.ndarray,
                        target_xyz: np.ndarray, target_rot: np.ndarray, start: np.ndarray,
                        known: ChainEvaluations | None = None
                        ) -> tuple[np.ndarray, np.ndarray, np.ndarray, ChainEvaluations]:
    """The chain's angles (N, 6, chain order) placing its sole at the targets (N, 3),
    (N, 3, 3) in the chain's base (root) frame, from ``start`` (N, 6), all samples at once.

    The error is e = log6(oMsole^-1 oMtarget) in the sole frame, its Jacobian
    J_e = -Jlog6(oMtarget^-1 oMsole) J_sole (Pinocchio's frame Jacobian, local frame); the step
    dq = -(J_e^T J_e + lambda I)^-1 J_e^T e with lambda = e^T e / 2 + NUMERICAL_DAMPING
    (Sugihara, "Solvability-unconcerned inverse kinematics by the Levenberg-Marquardt
    method", IEEE T-RO 27(5), 2011: the damping follows the error, so a far or unreachable
    target takes short steps and a near one Gauss-Newton's), then wrapped and clipped into
    [lower, upper] (``in_range``). A sample stops at NUMERICAL_TOLERANCE, when it STALLED,
    when it rests on a limit (HELD, HELD_ITERATIONS), or
    after NUMERICAL_ITERATIONS. Pinocchio places the sole and gives its Jacobian, one sample
    at a time (at a sample's start, ``known``'s evaluation where it was made at exactly that
    start); log6 and Jlog6 are taken over all samples at once (robot/se3_log.py). Returns
    the angles, the sole's remaining distance (m) and rotation (rad) from its target, and
    the last evaluation of each sample.
    """
    model, frame = chain.model, chain.sole_frame
    data = model.createData()
    theta = in_range(np.array(start, dtype=float), lower, upper)
    n = len(theta)
    error, offset = np.zeros((n, 6)), np.zeros((n, 3))
    sole, jacobian = np.zeros((n, 4, 4)), np.zeros((n, 6, 6))
    evaluated = theta.copy()
    fresh = np.arange(n)
    if known is not None:
        again = (known.angles == theta).all(axis=1)
        sole[again], jacobian[again] = known.sole[again], known.jacobian[again]
        fresh = fresh[~again]
    active = np.arange(n)
    size, slow = np.full(n, np.inf), np.zeros(n, dtype=int)
    for iteration in range(NUMERICAL_ITERATIONS + 1):
        _evaluate(model, data, frame, theta, fresh, sole, jacobian)
        evaluated[active] = theta[active]
        sole_rot_t = np.swapaxes(sole[active, :3, :3], 1, 2)
        gap_rot = sole_rot_t @ target_rot[active]
        gap_xyz = np.einsum("nij,nj->ni", sole_rot_t, target_xyz[active] - sole[active, :3, 3])
        err = log6(gap_rot, gap_xyz)
        error[active], offset[active] = err, gap_xyz
        now = np.linalg.norm(err, axis=1)
        stuck = (now > HELD * size[active]) & _at_a_limit(theta[active], lower, upper)
        slow[active] = np.where(stuck, slow[active] + 1, 0)
        size[active] = now
        going = (now >= NUMERICAL_TOLERANCE) & (slow[active] < HELD_ITERATIONS)
        active, err = active[going], err[going]
        if iteration == NUMERICAL_ITERATIONS or not active.size:
            break
        jac = -right_jacobian_inverse(-err) @ jacobian[active]
        jac_t = np.swapaxes(jac, 1, 2)
        damping = 0.5 * np.einsum("ni,ni->n", err, err) + NUMERICAL_DAMPING
        normal = jac_t @ jac + damping[:, None, None] * np.eye(6)
        step = -np.linalg.solve(normal, jac_t @ err[:, :, None])[:, :, 0]
        moved = in_range(theta[active] + step, lower, upper)
        going = np.abs(moved - theta[active]).max(axis=1) > STALLED
        theta[active] = moved
        active = fresh = active[going]
    return (theta, np.linalg.norm(offset, axis=1), np.linalg.norm(error[:, 3:], axis=1),
            ChainEvaluations(evaluated, sole, jacobian))


def _evaluate(model: pin.Model, data: pin.Data, frame: int, theta: np.ndarray,
              rows: np.ndarray, sole: np.ndarray, jacobian: np.ndarray) -> None:
    """Pinocchio's sole placement (4, 4) and frame Jacobian (6, 6, local frame) of the chain
    at the angles ``theta[rows]``, written into ``sole[rows]`` and ``jacobian[rows]``."""
    placements, jacobians = [], []
    for angles in theta[rows]:
        pin.forwardKinematics(model, data, angles)
        placements.append(pin.updateFramePlacement(model, data, frame).homogeneous)
        jacobians.append(pin.computeFrameJacobian(model, data, angles, frame, pin.LOCAL))
    if len(rows):
        sole[rows], jacobian[rows] = placements, jacobians


def in_range(angles: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """``angles`` (rad, (N, 6)) brought into [lower, upper]: an angle outside its range is
    turned by a multiple of 2 pi into it where it fits (the same joint position), else to
    the turn nearest the range and clipped to it (an angle a rounding error below ``lower``
    after whole turns goes to ``lower``, not to ``upper``)."""
    turned = lower + np.mod(angles - lower, 2.0 * np.pi)
    below = turned - 2.0 * np.pi
    nearest = np.where(turned - upper <= lower - below, turned, below)
    inside = (angles >= lower) & (angles <= upper)
    return np.where(inside, angles, np.clip(nearest, lower, upper))


def _at_a_limit(theta: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Whether each sample of ``theta`` (N, 6) has a joint on a limit of its range (N,)."""
    return ((theta <= lower + BOUND_TOLERANCE) | (theta >= upper - BOUND_TOLERANCE)).any(axis=1)


def _doubtful(starts: np.ndarray, theta: np.ndarray, reached: np.ndarray, first: int) -> int:
    """The first sample from ``first`` on that follows a reached one and is unreached or
    jumps by more than CONTINUITY from both its start and the previous sample's solution
    (a sample after an unreached one has no warm start to gain); len(theta) when none is."""
    rows = np.arange(first, len(theta))
    jumps = ((np.abs(theta[rows] - starts[rows]).max(axis=1) > CONTINUITY)
             & (np.abs(theta[rows] - theta[rows - 1]).max(axis=1) > CONTINUITY))
    found = np.flatnonzero((~reached[rows] | jumps) & reached[rows - 1])
    return int(rows[found[0]]) if found.size else len(theta)


def _reached(distance, angle):
    """Whether a sole ``distance`` (m) and ``angle`` (rad) from its target is on it."""
    return (distance <= NUMERICAL_REACHED) & (angle <= NUMERICAL_REACHED)


def _better(again: tuple[np.ndarray, np.ndarray, np.ndarray], previous: np.ndarray,
            current: np.ndarray, reached: bool, distance: float) -> bool:
    """Whether ``again``, one sample's (angles, distance, angle) warm-started from the
    ``previous`` sample's solution, replaces its ``current`` one: it reaches the target
    where the current does not, or both do and it is nearer the previous sample, or
    neither does and it misses less."""
    angles, again_distance, again_angle = again[0][0], again[1][0], again[2][0]
    if _reached(again_distance, again_angle):
        return not reached or (np.abs(angles - previous).max()
                               < np.abs(current - previous).max())
    return not reached and again_distance < distance


def check_solution(leg: LegGeometry, solution: LegSolution, knee_min: float,
                   times: np.ndarray | None = None) -> None:
    """Raise IKError naming the first sample out of reach, below q_min, or past a joint
    limit; IKSolverError naming the first sample a numerical solution did not reach (its
    index, its time from ``times`` (s) when given, the miss and the joints at a limit)."""
    t = np.arange(len(solution.angles)) if times is None else times
    unit = "sample" if times is None else "t ="
    bad = np.flatnonzero(~solution.reachable)
    if bad.size and solution.numerical:
        k = int(bad[0])
        raise IKSolverError(leg.side, k, None if times is None else float(times[k]),
                            float(solution.miss_distance[k]), float(solution.miss_angle[k]),
                            int(bad.size), _at_limits(leg, solution.angles[k]))
    if bad.size:
        k = bad[0]
        raise IKError(f"{leg.side} sole out of reach at {unit} {t[k]:.3f} "
                      f"(hip-ankle distance {solution.reach[k]:.3f} of the straight leg)",
                      bound="leg reach", joint=f"{leg.side} leg")
    bad = np.flatnonzero(solution.knee < knee_min - BOUND_TOLERANCE)
    if bad.size:
        k = bad[np.argmin(solution.knee[bad])]
        raise IKError(f"{leg.side} knee straightens to {np.degrees(solution.knee[k]):.1f} deg "
                      f"(below q_min {np.degrees(knee_min):.1f} deg) at {unit} {t[k]:.3f}",
                      bound="knee", joint=f"{leg.side} knee")
    low = solution.angles < leg.lower - BOUND_TOLERANCE
    high = solution.angles > leg.upper + BOUND_TOLERANCE
    bad = np.flatnonzero((low | high).any(axis=1))
    if bad.size:
        k = bad[0]
        j = int(np.flatnonzero(low[k] | high[k])[0])
        raise IKError(f"{leg.side} {LEG_ROLES[j].replace('_', ' ')} at "
                      f"{np.degrees(solution.angles[k, j]):.1f} deg "
                      f"is outside its range [{np.degrees(leg.lower[j]):.1f}, "
                      f"{np.degrees(leg.upper[j]):.1f}] at {unit} {t[k]:.3f}",
                      bound="joint range", joint=f"{leg.side} {LEG_ROLES[j]}")


def _at_limits(leg: LegGeometry, angles: np.ndarray) -> str:
    """The joints of ``angles`` (6,) that rest on a limit of their range, as a message says
    them ("" when none does)."""
    held = []
    for j, angle in enumerate(angles):
        for name, limit in (("lower", leg.lower[j]), ("upper", leg.upper[j])):
            if abs(angle - limit) <= BOUND_TOLERANCE:
                held.append(f"the {LEG_ROLES[j].replace('_', ' ')} at its {name} limit "
                            f"{np.degrees(limit):.1f} deg")
    return f"with {' and '.join(held)}" if held else ""
