"""The logarithm of rigid motions and its Jacobian, over a series of poses at once.

Pinocchio's ``log6`` and ``Jlog6`` take one pose per call; the leg IK needs them for
hundreds of poses per iteration, where a Python call per pose costs more than its arithmetic.
These are the same maps written out over the series (as ``posture.quaternion_from_matrix``
writes out Pinocchio's ``Quaternion(R)``), checked against Pinocchio's and against finite
differences on random poses (tests/robot/test_se3_log.py). The formulas: Sola, Deray and
Atchuthan, "A micro Lie theory for state estimation in robotics" (arXiv:1812.01537, 2018),
appendix D (SE(3): the logarithm, the right Jacobian and its Q block) and appendix C (SO(3):
the logarithm through the quaternion, the right Jacobian inverse).

A pose is a rotation (N, 3, 3) and a translation (N, 3); its logarithm xi = (rho, phi) (N, 6)
is ordered as Pinocchio's motions, linear then angular, in the pose's own (local) frame;
theta = |phi| (rad). Products of cross-product matrices are written out with
[a]x [b]x = b a^T - (a . b) I.
"""

from __future__ import annotations

import numpy as np

from .posture import quaternion_from_matrix

NEAR_HALF_TURN = -0.9
"""cos(theta) below which log3 takes the rotation vector from the quaternion (theta over
154 deg): there sin(theta), the size of R's skew part, is under 0.44."""
SERIES_BELOW = 0.01
"""rad: below this rotation angle the coefficients are evaluated by their Taylor series
(truncated after the theta^4 term: the next one is under 1e-17 there); above it by their
closed forms (whose cancellation leaves a relative error under 1e-5 of a coefficient
multiplying a term of size theta^3 at most)."""


def skew(v: np.ndarray) -> np.ndarray:
    """[v]x (N, 3, 3): the cross-product matrices of the vectors ``v`` (N, 3)."""
    out = np.zeros((len(v), 3, 3))
    out[:, 0, 1], out[:, 0, 2], out[:, 1, 2] = -v[:, 2], v[:, 1], -v[:, 0]
    out[:, 1, 0], out[:, 2, 0], out[:, 2, 1] = v[:, 2], -v[:, 1], v[:, 0]
    return out


def cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b (N, 3) of the vectors ``a``, ``b`` (N, 3), written out (``np.cross`` to the bit,
    without its axis handling)."""
    out = np.empty_like(a)
    out[:, 0] = a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1]
    out[:, 1] = a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2]
    out[:, 2] = a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]
    return out


def log3(rot: np.ndarray) -> np.ndarray:
    """phi (N, 3), the rotation vectors of the rotations ``rot`` (N, 3, 3).

    With a = vee(R - R^T) / 2 = sin(theta) u and cos(theta) = (trace R - 1) / 2, theta =
    atan2(|a|, cos theta) and phi = theta a / |a| (0 at |a| = 0, theta = 0). Where cos theta
    is below NEAR_HALF_TURN, |a| is small next to the rounding of R and the axis is
    ill-conditioned there: phi comes from the unit quaternion (v, w) with w >= 0 instead,
    phi = 2 atan2(|v|, w) v / |v| (``posture.quaternion_from_matrix``, Shepperd's method).
    """
    a = 0.5 * np.column_stack([rot[:, 2, 1] - rot[:, 1, 2], rot[:, 0, 2] - rot[:, 2, 0],
                               rot[:, 1, 0] - rot[:, 0, 1]])
    cos = 0.5 * (rot[:, 0, 0] + rot[:, 1, 1] + rot[:, 2, 2] - 1.0)
    size = np.sqrt(np.einsum("ni,ni->n", a, a))
    factor = np.divide(np.arctan2(size, cos), size, out=np.ones(len(size)), where=size > 0.0)
    phi = a * factor[:, None]
    near = np.flatnonzero(cos < NEAR_HALF_TURN)
    if near.size:
        quat = quaternion_from_matrix(rot[near])
        quat *= np.where(quat[:, 3] < 0.0, -1.0, 1.0)[:, None]
        v, w = quat[:, :3], quat[:, 3]
        size = np.linalg.norm(v, axis=1)
        phi[near] = v * (2.0 * np.arctan2(size, w) / size)[:, None]
    return phi


def _jacobian_coefficient(theta: np.ndarray) -> np.ndarray:
    """c = 1/theta^2 - (1 + cos theta)/(2 theta sin theta) (N,) of SO(3)'s Jacobian
    inverses, for the angles theta (N,)."""
    t2 = theta * theta
    c = 1 / 12 + t2 * (1 / 720 + t2 / 30240)
    big = theta >= SERIES_BELOW
    if big.any():
        t = theta[big]
        c[big] = 1.0 / (t * t) - np.cos(t / 2) / (2 * t * np.sin(t / 2))
    return c


def _q_coefficients(theta: np.ndarray) -> np.ndarray:
    """(3, N): a1 = (theta - sin theta)/theta^3, a2 = (theta^2 + 2 cos theta - 2) /
    (2 theta^4) and a3 = (2 theta - 3 sin theta + theta cos theta)/(2 theta^5) of the Q block,
    for the angles theta (N,)."""
    t2 = theta * theta
    series = np.array([1 / 6 - t2 * (1 / 120 - t2 / 5040), 1 / 24 - t2 * (1 / 720 - t2 / 40320),
                       1 / 120 - t2 * (1 / 2520 - t2 / 120960)])
    big = theta >= SERIES_BELOW
    if big.any():
        t = theta[big]
        sin, cos, t2 = np.sin(t), np.cos(t), t * t
        series[:, big] = ((t - sin) / (t2 * t), (t2 + 2 * cos - 2) / (2 * t2 * t2),
                          (2 * t - 3 * sin + t * cos) / (2 * t2 * t2 * t))
    return series


def log6(rot: np.ndarray, xyz: np.ndarray) -> np.ndarray:
    """xi = (rho, phi) (N, 6) of the poses (``rot`` (N, 3, 3), ``xyz`` (N, 3)): phi =
    log3(R), rho = J_l(phi)^-1 p with J_l(phi)^-1 = I - [phi]x / 2 + c [phi]x^2 (appendix D:
    the translation's V matrix inverted), as ``pin.log6(pin.SE3(rot, xyz)).vector``."""
    phi = log3(rot)
    c = _jacobian_coefficient(np.sqrt(np.einsum("ni,ni->n", phi, phi)))[:, None]
    turned = cross(phi, xyz)
    return np.concatenate([xyz - 0.5 * turned + c * cross(phi, turned), phi], axis=1)


def jlog6(rot: np.ndarray, xyz: np.ndarray) -> np.ndarray:
    """d log6(M exp(delta)) / d delta at delta = 0 (N, 6, 6) of the poses M, as
    ``pin.Jlog6(pin.SE3(rot, xyz))``: ``right_jacobian_inverse(log6(rot, xyz))``."""
    return right_jacobian_inverse(log6(rot, xyz))


def right_jacobian_inverse(xi: np.ndarray) -> np.ndarray:
    """J_r(xi)^-1 (N, 6, 6) of the motions xi = (rho, phi) (N, 6): [[A, -A Q A], [0, A]]
    with A = J_r(phi)^-1 = I + [phi]x / 2 + c [phi]x^2 and Q = Q(-rho, -phi) the block of the
    right Jacobian J_r(xi) = [[J_r(phi), Q], [0, J_r(phi)]] (appendix D):
    Q(r, p) = [r]x / 2 + a1 ([p]x[r]x + [r]x[p]x + [p]x[r]x[p]x)
              + a2 ([p]x^2 [r]x + [r]x[p]x^2 - 3 [p]x[r]x[p]x)
              + a3 ([p]x[r]x[p]x^2 + [p]x^2 [r]x[p]x).
    With d = p . r, w = p x r, [p]x^2 = p p^T - theta^2 I, [p]x[r]x = r p^T - d I,
    [p]x[r]x[p]x = -d [p]x, [p]x^2 [r]x + [r]x[p]x^2 = p w^T - w p^T - 2 theta^2 [r]x and
    a b^T - b a^T = [b x a]x, this is
    Q = [s]x + a1 (r p^T + p r^T) - 2 a3 d p p^T + 2 d (a3 theta^2 - a1) I with
    s = (1/2 - 2 a2 theta^2) r + (3 a2 - a1) d p + a2 w x p."""
    r, p = -xi[:, :3], -xi[:, 3:]
    theta2 = np.einsum("ni,ni->n", p, p)
    c = _jacobian_coefficient(np.sqrt(theta2))
    a1, a2, a3 = _q_coefficients(np.sqrt(theta2))
    d = np.einsum("ni,ni->n", p, r)
    s = ((0.5 - 2 * a2 * theta2)[:, None] * r + ((3 * a2 - a1) * d)[:, None] * p
         + a2[:, None] * cross(cross(p, r), p))
    outer_pr = p[:, :, None] * r[:, None, :]
    outer_pp = p[:, :, None] * p[:, None, :]
    q = (skew(s) + a1[:, None, None] * (outer_pr + np.swapaxes(outer_pr, 1, 2))
         + (-2 * a3 * d)[:, None, None] * outer_pp
         + (2 * d * (a3 * theta2 - a1))[:, None, None] * np.eye(3))
    a = skew(-0.5 * p) + c[:, None, None] * outer_pp + (1 - c * theta2)[:, None, None] * np.eye(3)
    out = np.zeros((len(xi), 6, 6))
    out[:, :3, :3] = out[:, 3:, 3:] = a
    out[:, :3, 3:] = -a @ q @ a
    return out
