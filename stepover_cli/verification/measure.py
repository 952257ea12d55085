"""Figures measured on the simulation: ZMP from the contact forces, the support polygon, foot
slip, touch-down forces and joint utilisation. Pure functions on arrays; world frame.
"""

from __future__ import annotations

import numpy as np

CONTACT_FORCE_MIN = 5.0
"""N: a foot carrying less vertical force than this is not in contact (chosen: 1 % of the
robot's weight, above the solver's noise on a foot brushing the ground)."""
ZMP_WINDOW = 0.025
"""s (5 samples at 200 Hz) of the centred moving average of the contact wrench the ZMP is
computed from: a force-sensor ZMP's bandwidth (-3 dB near 18 Hz). The rigid feet of the
simulation load a single corner for up to 10 ms at an impact, which no body tips on; the
average spreads such transients as a sole's compliance does."""
TORQUE_WINDOW = 0.025
"""s (5 samples at 200 Hz) of the centred moving average of the joint torques whose peak is
a joint group's torque use. The rigid contacts of the simulation resolve a touch-down's
impact within a few solver steps: the torque it sends through the joints is an impulse spread
over those steps, whose peak grows as the step shrinks while its impulse converges. At the
paper-15x5 sample's landing over the obstacle, the chest pitch torque peaks at 65 N m over a
1.7 ms step at 600 Hz and at 210 N m over 0.25 ms at 4 kHz, its 5 ms mean at 15 % and 22 % of
the 250 N m limit, while it integrates to 1.51 and 1.56 N m s over the 0.1 s around it. A
robot's compliant soles and gears spread an impact in time, which rigid bodies do not: the
torques are averaged over the window in which the ZMP spreads the contact forces for the
same reason (``ZMP_WINDOW``). Over it, an impact counts by its impulse, the same at every
time step (the chest's 25 ms peak: 13.9 % at 600 Hz, 14.4 % at 4 kHz), whereas the torques
the motion itself asks (the stance hip holding the body in single support, for hundreds of
ms) pass whole. The motors are capped at their effort limit at every step, so a mean never
exceeds it."""
TOUCHDOWN_WINDOW = (-0.1, 0.2)
"""s around a planned touch-down where its impact is looked for (early or late landing)."""
HULL_TOLERANCE = 1e-12
"""m: a point this close to an edge line counts as on it (collinear corners of two soles)."""


def contact_rows(steps, first_step: int) -> np.ndarray:
    """PyBullet contact points of the robot (body A), ``steps`` a list of each step's points
    from step ``first_step`` on, as rows (P, 19) of numbers: the step, the other body, the
    robot link, the other body's link, the point on the other body (3), its normal (3) and the
    normal force, then each friction direction (3) followed by its force (world frame, m, N)."""
    return np.array([(k, c[2], c[3], c[4], *c[6], *c[7], c[9], *c[11], c[10], *c[13], c[12])
                     for k, points in enumerate(steps, first_step) for c in points],
                    dtype=float).reshape(-1, 19)


def contact_wrenches(rows: np.ndarray, feet: tuple[int, int], steps: int) -> np.ndarray:
    """Contact force and moment about the world origin on each foot and on the other links,
    at each step, from the ``contact_rows`` (P, 19) of ``steps`` steps with the ground.

    The force on the robot at a contact is the normal force along the ground's normal plus
    the two friction forces along their directions. Returns (steps, 3, 6): right foot, left
    foot, any other link; force x y z (N), moment x y z (N m).
    """
    out = np.zeros((steps, 3, 6))
    if len(rows) == 0:
        return out
    step, link, (x, y, z) = rows[:, 0].astype(int), rows[:, 2], rows[:, 4:7].T
    fx, fy, fz = (rows[:, 7:10] * rows[:, 10:11] + rows[:, 11:14] * rows[:, 14:15]
                  + rows[:, 15:18] * rows[:, 18:19]).T
    wrench = np.column_stack([fx, fy, fz, y * fz - z * fy, z * fx - x * fz, x * fy - y * fx])
    source = np.where(link == feet[0], 0, np.where(link == feet[1], 1, 2))
    np.add.at(out, (step, source), wrench)
    return out


def zmp_from_wrench(wrench: np.ndarray) -> np.ndarray:
    """The ZMP on the ground plane z = 0 from the total contact wrench (..., 6) about the
    world origin: the point where the horizontal moment vanishes,

        x = -M_y / F_z,  y = M_x / F_z,

    (..., 2) in m; NaN where the vertical force is below ``CONTACT_FORCE_MIN``.
    """
    fz = wrench[..., 2]
    safe = np.where(fz > CONTACT_FORCE_MIN, fz, np.nan)
    return np.stack([-wrench[..., 4] / safe, wrench[..., 3] / safe], axis=-1)


def _edges_repeated(values: np.ndarray, window: int) -> np.ndarray:
    """``values`` (N, ...) with the first sample repeated ``window // 2`` times before and the
    last one ``window - window // 2 - 1`` times after: N + window - 1 samples, sample k + j
    the j-th of the centred window of sample k."""
    before = window // 2
    return np.concatenate([np.repeat(values[:1], before, axis=0), values,
                           np.repeat(values[-1:], window - before - 1, axis=0)])


def window_samples(window: float, times: np.ndarray) -> int:
    """Samples of ``times`` (N,) a ``window`` (s) spans: at least one."""
    period = float(np.median(np.diff(times))) if len(times) > 1 else window
    return max(1, round(window / period))


def moving_average(values: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average of ``values`` (N, ...) over ``window`` samples along the first
    axis (the end samples repeated beyond the ends): a running sum, the first window's sum
    then each sample's the previous one's plus the entering minus the leaving sample,
    divided by ``window`` (the arithmetic of scipy.ndimage's uniform_filter1d)."""
    padded = _edges_repeated(np.asarray(values, dtype=float), window)
    first = padded[0]
    for row in padded[1:window]:
        first = first + row
    return np.cumsum(np.concatenate([first[None], padded[window:] - padded[:-window]]),
                     axis=0) / window


def window_any(flags: np.ndarray, window: int) -> np.ndarray:
    """Whether a flag (N, ...) is set at any sample of the centred ``window``."""
    padded = _edges_repeated(np.asarray(flags, dtype=bool), window)
    return np.lib.stride_tricks.sliding_window_view(padded, window, axis=0).any(axis=-1)


def polygon_margin(points: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Signed distance (N,) from ``p`` (N, 2) to the edges of the convex hull of ``points``
    (N, M, 2): positive inside (the distance to the nearest edge), negative outside.

    The hull's edges are the segments a -> b between two of the points with every point on
    or to the left of the line (counter-clockwise); the signed distance to that line of a
    point x is cross(b - a, x - a) / |b - a|, positive on the left. The margin is the
    smallest over the edges (outside the hull, minus the distance to the farthest violated
    edge line, a lower bound of the true distance that is exact near the polygon). All the
    samples at once: every ordered pair of points is tried as an edge.
    """
    first, second = np.nonzero(~np.eye(points.shape[1], dtype=bool))
    start, edge = points[:, first], points[:, second] - points[:, first]
    length = np.linalg.norm(edge, axis=-1)

    def left(x: np.ndarray) -> np.ndarray:
        offset = x - start[..., None, :]
        return edge[..., 0, None] * offset[..., 1] - edge[..., 1, None] * offset[..., 0]

    tolerance = HULL_TOLERANCE * length[..., None]
    on_hull = (left(points[:, None]) >= -tolerance).all(axis=-1) & (length > HULL_TOLERANCE)
    distance = left(p[:, None, None])[..., 0] / np.where(on_hull, length, 1.0)
    return np.where(on_hull, distance, np.inf).min(axis=1)


def support_margin(zmp: np.ndarray, corners: np.ndarray, contact: np.ndarray) -> np.ndarray:
    """Margin (N,) of the ZMP (N, 2) inside the support polygon: the convex hull of the sole
    rectangles (``corners`` (N, 2, 4, 2), right foot first, projected on the ground) of the
    feet in contact (``contact`` (N, 2)); NaN when no foot is in contact."""
    margin = np.full(len(zmp), np.nan)
    right, left = contact[:, 0], contact[:, 1]
    for mask, hull in ((right & ~left, corners[:, 0]), (left & ~right, corners[:, 1]),
                       (right & left, corners.reshape(len(zmp), 8, 2))):
        if mask.any():
            margin[mask] = polygon_margin(hull[mask], zmp[mask])
    return margin


def support_bounds(corners: np.ndarray, contact: np.ndarray) -> np.ndarray:
    """Extent (N, 2, 2) of the support polygon: [[x_min, x_max], [y_min, y_max]] (m) of the
    sole corners (N, 2, 4, 2) of the feet in contact; NaN when none is."""
    masked = np.where(contact[:, :, None, None], corners, np.nan).reshape(len(corners), 8, 2)
    return np.stack([np.fmin.reduce(masked, axis=1), np.fmax.reduce(masked, axis=1)], axis=-1)


def slip(times: np.ndarray, sole_xy: np.ndarray, contact: np.ndarray, start: float,
         end: float) -> float:
    """Largest horizontal drift (m) of a sole (``sole_xy`` (N, 2), ``contact`` (N,)) from where
    it stood at the first sample in contact of its stance from ``start`` to ``end`` (s); 0 if
    never in contact."""
    inside = (times >= start) & (times <= end) & contact
    if not inside.any():
        return 0.0
    xy = sole_xy[inside]
    return float(np.linalg.norm(xy - xy[0], axis=1).max())


def touchdown_peak(times: np.ndarray, force_z: np.ndarray, t_touchdown: float) -> float:
    """Peak vertical force (N) of a foot (``force_z`` (N,)) around a planned touch-down."""
    start, end = t_touchdown + TOUCHDOWN_WINDOW[0], t_touchdown + TOUCHDOWN_WINDOW[1]
    window = (times >= start) & (times <= end)
    return float(force_z[window].max()) if window.any() else 0.0


def utilisation(values: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """Fraction (N, J) of the range [lower, upper] (J,) used by ``values`` (N, J), counted from
    the middle of the range: 0 in the middle, 1 at either end."""
    middle, half = (upper + lower) / 2, (upper - lower) / 2
    return np.abs(values - middle) / half


def roll_pitch_yaw(rotation_matrices: np.ndarray) -> np.ndarray:
    """Roll, pitch, yaw (N, 3) in rad of rotations R = Rz(yaw) Ry(pitch) Rx(roll) (N, 3, 3),
    as in .waist: roll = atan2(R_21, R_22), pitch = -asin(R_20), yaw = atan2(R_10, R_00)."""
    r = rotation_matrices
    return np.column_stack([np.arctan2(r[:, 2, 1], r[:, 2, 2]),
                            -np.arcsin(np.clip(r[:, 2, 0], -1.0, 1.0)),
                            np.arctan2(r[:, 1, 0], r[:, 0, 0])])


def tilt(rotation_matrices: np.ndarray) -> np.ndarray:
    """Angle (N,) in rad between a body's z axis and the vertical, from (N, 3, 3) rotations."""
    return np.arccos(np.clip(rotation_matrices[:, 2, 2], -1.0, 1.0))
