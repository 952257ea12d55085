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
from scipy.spatial.transform import Rotation

from .model import LegGeometry, Robot


class IKError(ValueError):
    """A sole pose the leg cannot reach, or that breaks a joint bound; says which and when."""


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
        return self.angles[:, 3]


def rot_x(a: np.ndarray) -> np.ndarray:
    """Rotations about x, shape (N, 3, 3)."""
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([o, z, z, z, c, -s, z, s, c], axis=-1).reshape(*np.shape(a), 3, 3)


def rot_y(a: np.ndarray) -> np.ndarray:
    """Rotations about y, shape (N, 3, 3)."""
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([c, z, s, z, o, z, -s, z, c], axis=-1).reshape(*np.shape(a), 3, 3)


def rot_z(a: np.ndarray) -> np.ndarray:
    """Rotations about z, shape (N, 3, 3)."""
    c, s, o, z = np.cos(a), np.sin(a), np.ones_like(a), np.zeros_like(a)
    return np.stack([c, -s, z, s, c, z, z, z, o], axis=-1).reshape(*np.shape(a), 3, 3)


def rpy_matrix(rpy: np.ndarray) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) for rows (roll, pitch, yaw), shape (N, 3, 3)."""
    rpy = np.atleast_2d(rpy)
    return rot_z(rpy[:, 2]) @ rot_y(rpy[:, 1]) @ rot_x(rpy[:, 0])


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
    ankle = sole_xyz + sole_rot[:, :, 2] * leg.ankle_height
    hip = root_xyz + root_rot @ leg.hip_offset
    r = np.einsum("nji,nj->ni", sole_rot, hip - ankle)
    c = np.linalg.norm(r, axis=1)
    reach = c / (a + b)
    reachable = (c <= a + b + 1e-12) & (c >= abs(a - b) + 1e-9)
    cos_knee = np.clip((c**2 - a**2 - b**2) / (2 * a * b), -1.0, 1.0)
    knee = np.arccos(cos_knee)
    alpha = np.arcsin(np.clip(a * np.sin(knee) / np.maximum(c, 1e-12), -1.0, 1.0))
    up = np.where(r[:, 2] < 0.0, -1.0, 1.0)
    ankle_roll = np.arctan2(up * r[:, 1], up * r[:, 2])
    ankle_pitch = -np.arctan2(r[:, 0], up * np.hypot(r[:, 1], r[:, 2])) - alpha
    hip_rot = (np.swapaxes(root_rot, 1, 2) @ sole_rot @ rot_x(-ankle_roll)
               @ rot_y(-(knee + ankle_pitch)))
    hip_yaw = np.arctan2(-hip_rot[:, 0, 1], hip_rot[:, 1, 1])
    hip_roll = np.arctan2(hip_rot[:, 2, 1], -hip_rot[:, 0, 1] * np.sin(hip_yaw)
                          + hip_rot[:, 1, 1] * np.cos(hip_yaw))
    hip_pitch = np.arctan2(-hip_rot[:, 2, 0], hip_rot[:, 2, 2])
    angles = np.stack([hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll], axis=1)
    return LegSolution(angles=angles, reachable=reachable, reach=reach)


def solve_numerical(robot: Robot, leg: LegGeometry, q: np.ndarray, sole_xyz: np.ndarray,
                    sole_rot: np.ndarray, iterations: int = 100, damping: float = 1e-6,
                    tolerance: float = 1e-10) -> LegSolution:
    """Damped least squares on the leg's sole-frame Jacobian (any leg layout).

    ``q`` (N, nq) holds the root pose and the initial guess of the leg; the root stays fixed.
    Each sample iterates dq = J^T (J J^T + lambda I)^-1 e with e = log6(oMsole^-1 oMtarget).
    """
    model, data = robot.model, robot.data
    cols = list(leg.joint_v)
    rows = list(leg.joint_q)
    out = np.empty((len(q), 6))
    ok = np.ones(len(q), dtype=bool)
    for k in range(len(q)):
        qk = q[k].copy()
        target = pin.SE3(sole_rot[k], sole_xyz[k])
        for _ in range(iterations):
            pin.framesForwardKinematics(model, data, qk)
            err = pin.log6(data.oMf[leg.sole_frame].actInv(target)).vector
            if np.linalg.norm(err) < tolerance:
                break
            jac = pin.computeFrameJacobian(model, data, qk, leg.sole_frame, pin.LOCAL)[:, cols]
            step = jac.T @ np.linalg.solve(jac @ jac.T + damping * np.eye(6), err)
            qk[rows] = qk[rows] + step
        ok[k] = np.linalg.norm(err) < 1e-6
        out[k] = qk[rows]
    straight = leg.thigh + leg.shank
    hip = q[:, :3] + np.einsum("nij,j->ni", Rotation.from_quat(q[:, 3:7]).as_matrix(),
                               leg.hip_offset)
    ankle = sole_xyz + sole_rot[:, :, 2] * leg.ankle_height
    return LegSolution(angles=out, reachable=ok,
                       reach=np.linalg.norm(hip - ankle, axis=1) / straight)


def check_solution(leg: LegGeometry, solution: LegSolution, knee_min: float,
                   times: np.ndarray | None = None) -> None:
    """Raise IKError naming the first sample out of reach, below q_min, or past a joint limit."""
    t = np.arange(len(solution.angles)) if times is None else times
    unit = "sample" if times is None else "t ="
    bad = np.flatnonzero(~solution.reachable)
    if bad.size:
        k = bad[0]
        raise IKError(f"{leg.side} sole out of reach at {unit} {t[k]:.3f} "
                      f"(hip-ankle distance {solution.reach[k]:.3f} of the straight leg)")
    bad = np.flatnonzero(solution.knee < knee_min - 1e-9)
    if bad.size:
        k = bad[np.argmin(solution.knee[bad])]
        raise IKError(f"{leg.side} knee straightens to {np.degrees(solution.knee[k]):.1f} deg "
                      f"(below q_min {np.degrees(knee_min):.1f} deg) at {unit} {t[k]:.3f}")
    low = solution.angles < leg.lower - 1e-9
    high = solution.angles > leg.upper + 1e-9
    bad = np.flatnonzero((low | high).any(axis=1))
    if bad.size:
        k = bad[0]
        j = int(np.flatnonzero(low[k] | high[k])[0])
        raise IKError(f"{leg.side} leg joint {j} at {np.degrees(solution.angles[k, j]):.1f} deg "
                      f"is outside its range [{np.degrees(leg.lower[j]):.1f}, "
                      f"{np.degrees(leg.upper[j]):.1f}] at {unit} {t[k]:.3f}")
