"""Leg inverse kinematics: root pose and sole pose to the six leg angles.

The closed form holds for legs whose three hip axes (yaw z, roll x, pitch y) meet in a point
and whose ankle axes (pitch y, roll x) meet in a point, with thigh and shank straight along z
(HRP-2's layout). Other legs fall back to damped least squares on Pinocchio's Jacobians.
All poses are in the world frame; arrays carry a leading time axis N.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..config.robot_config import LEG_ROLES
from ..errors import InfeasibleError
from .geometry import turned_about
from .model import LegGeometry, Robot
from .posture import root_rotation

REACH_TOLERANCE = 1e-12
"""m: a hip-to-ankle distance this much over the straight leg still counts as reachable."""
FOLDED_TOLERANCE = 1e-9
"""m: the hip-to-ankle distance must exceed |thigh - shank| by this (a fully folded knee has
no unique solution)."""
SINE_RULE_GUARD = 1e-12
"""m: smallest hip-to-ankle distance divided by in the knee's sine rule (no 0/0)."""
BOUND_TOLERANCE = 1e-9
"""rad: a joint this close outside its range or below q_min still counts as inside."""
NUMERICAL_ITERATIONS = 100
"""Damped least-squares iterations per sample at most."""
NUMERICAL_DAMPING = 1e-6
"""lambda of the damped least squares (m^2, rad^2)."""
NUMERICAL_TOLERANCE = 1e-10
"""Norm of the sole-pose error (log6, m and rad) at which the iterations stop."""
NUMERICAL_REACHED = 1e-6
"""Norm of the remaining sole-pose error under which a sample counts as reached."""
KNEE = LEG_ROLES.index("knee")
"""Column of the knee in the leg's angles."""


class IKError(InfeasibleError):
    """A sole pose the leg cannot reach, or that breaks a joint bound; says which and when.

    An InfeasibleError (exit code 3): the planned feet, which the obstacle dictates, ask
    for more than the leg can do; it is not a solver failure.
    """


@dataclass(frozen=True)
class LegSolution:
    """Leg angles (N, 6) in the order hip yaw, roll, pitch, knee, ankle pitch, roll, and checks.

    ``reach`` is the hip-to-ankle distance over the sum of thigh and shank (1 = straight leg).
    """

    angles: np.ndarray
    reachable: np.ndarray
    reach: np.ndarray

    @property
    def knee(self) -> np.ndarray:
        """The knee angle q_k (rad), 0 when the leg is straight."""
        return self.angles[:, KNEE]

    def cropped(self, keep) -> LegSolution:
        """The solution at the samples ``keep`` (a slice or an index array)."""
        return LegSolution(angles=self.angles[keep], reachable=self.reachable[keep],
                           reach=self.reach[keep])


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
    clipped to the straight leg and flagged. Frames: positions and rotations in the world.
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
    return LegSolution(angles=angles, reachable=reachable, reach=reach)


def solve_numerical(robot: Robot, leg: LegGeometry, q: np.ndarray, sole_xyz: np.ndarray,
                    sole_rot: np.ndarray) -> LegSolution:
    """Damped least squares on the leg's sole-frame Jacobian (any leg layout).

    ``q`` (N, nq) holds the root pose and the initial guess of the leg; the root stays fixed.
    Each sample iterates dq = J^T (J J^T + lambda I)^-1 e with e = log6(oMsole^-1 oMtarget)
    (NUMERICAL_ITERATIONS at most, NUMERICAL_DAMPING, NUMERICAL_TOLERANCE).
    """
    model = robot.model
    data = model.createData()
    cols = list(leg.joint_v)
    rows = list(leg.joint_q)
    out = np.empty((len(q), 6))
    ok = np.ones(len(q), dtype=bool)
    for k in range(len(q)):
        qk = q[k].copy()
        target = pin.SE3(sole_rot[k], sole_xyz[k])
        for _ in range(NUMERICAL_ITERATIONS):
            pin.framesForwardKinematics(model, data, qk)
            err = pin.log6(data.oMf[leg.sole_frame].actInv(target)).vector
            if np.linalg.norm(err) < NUMERICAL_TOLERANCE:
                break
            jac = pin.computeFrameJacobian(model, data, qk, leg.sole_frame, pin.LOCAL)[:, cols]
            step = jac.T @ np.linalg.solve(jac @ jac.T + NUMERICAL_DAMPING * np.eye(6), err)
            qk[rows] = qk[rows] + step
        ok[k] = np.linalg.norm(err) < NUMERICAL_REACHED
        out[k] = qk[rows]
    span = hip_from_ankle(leg, q[:, :3], root_rotation(q), sole_xyz, sole_rot)
    return LegSolution(angles=out, reachable=ok,
                       reach=np.linalg.norm(span, axis=1) / (leg.thigh + leg.shank))


def check_solution(leg: LegGeometry, solution: LegSolution, knee_min: float,
                   times: np.ndarray | None = None) -> None:
    """Raise IKError naming the first sample out of reach, below q_min, or past a joint limit."""
    t = np.arange(len(solution.angles)) if times is None else times
    unit = "sample" if times is None else "t ="
    bad = np.flatnonzero(~solution.reachable)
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
