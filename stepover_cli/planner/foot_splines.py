"""Swing-foot trajectories as clamped cubic splines (paper section III-B, eqs. (6)-(9)).

Step frame. Every swing is planned in the frame of its stance foot: x along the crossing
direction (normal to the obstacle, pointing forward), y lateral (left), z up, origin on the
ground at the sole point beneath the stance ankle. The tracked point of the swing foot is
the sole point right beneath its ankle. The step-over knots are made in the step frame and
the caller maps them to the world frame (trajectories.swing_knots_in_world); a normal step's
knots are made directly in the frame its end points are given in (the world frame there).

Foot pitch. The paper's foot rotation omega is counter-clockwise positive when seen with the
walking direction to the right, so omega > 0 lifts the toe. A toe-up rotation about the +y
axis of the step frame (y left) is negative: the foot's pitch angle about +y is -omega.
Arguments named ``omega`` are the paper's angle; every ``pitch`` is the angle about +y.
With the foot pitched, its toe tip is at p + d_at (cos omega, sin omega) and its heel at
p - d_ah (cos omega, sin omega) in the (x, z) plane, p being the tracked sole point.

Each coordinate (x, y, z, pitch, yaw) is a cubic spline of time through its knots with zero
velocity at lift-off and touch-down (scipy's ``CubicSpline(bc_type="clamped")``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicSpline

from ..config.profile import LegSwingSettings
from ..errors import InfeasibleError, InputError
from .polynomials import cubic_transition

Point2 = tuple[float, float]

SETTINGS = "the profile"
"""The source named by an InputError on a swing setting."""

_SAME_HEIGHT = 1e-12
"""m; two consecutive knots closer than this are one knot (eq. (8) with a zero end speed)."""

_MIN_TOUCHDOWN_POINTS = 4
"""Smallest n of eq. (8) on [t2, t3] for which the spline stays above the ground."""

_ON_FAR_FACE = 1e-9
"""m: a touch-down x this close to x_far + d_ah puts the heel on the far face."""


@dataclass(frozen=True)
class StepOverGeometry:
    """Safety box and foot of one step-over swing, in the step frame.

    The safety box is the obstacle grown by its margins: x_near < x < x_far, 0 <= z < top.
    For the first step-over leg, with the front foot's heel put on the far face (o_4):
    x_near = X_aDS - d_ah - 2 S_w - O_w and x_far = X_aDS - d_ah; top = O_h + S_h.

    Attributes:
        x_near: x of the near vertical face (through o_1, o_2), m.
        x_far: x of the far vertical face (through o_3, o_4), m.
        top: height of the box top (O_h + S_h), m.
        heel_to_ankle: d_ah^X, horizontal ankle-to-heel distance with the foot flat, m.
        ankle_to_tip: d_at^X, horizontal ankle-to-toe-tip distance with the foot flat, m.
    """

    x_near: float
    x_far: float
    top: float
    heel_to_ankle: float
    ankle_to_tip: float

    def __post_init__(self) -> None:
        if not self.x_far > self.x_near:
            raise InfeasibleError(f"the safety box's far face (x = {self.x_far} m) is not "
                                  f"beyond its near face (x = {self.x_near} m)")
        if min(self.top, self.heel_to_ankle, self.ankle_to_tip) <= 0.0:
            raise InputError(SETTINGS, "sole", "positive top, heel_to_ankle and ankle_to_tip",
                             (self.top, self.heel_to_ankle, self.ankle_to_tip))


def control_points(
    geometry: StepOverGeometry, omega1: float, omega2: float
) -> tuple[Point2, Point2]:
    """Control points P1 and P2 of the step-over swing, eqs. (6a)-(6d).

    At P1 the foot, rotated by omega1, has its toe tip on the near top corner o_2 =
    (x_near, top); at P2, rotated by omega2, its heel on the far top corner o_3 =
    (x_far, top):

        X_P1 = x_near - d_at cos(omega1),   Z_P1 = top - d_at sin(omega1)
        X_P2 = x_far + d_ah cos(omega2),    Z_P2 = top + d_ah sin(omega2)

    With the first leg's x_near and x_far (see :class:`StepOverGeometry`) these are eqs.
    (6a)-(6d) term by term; the second leg passes its own faces relative to its stance foot.

    Args:
        geometry: safety box and foot, step frame.
        omega1, omega2: the paper's foot rotations at P1 and P2 (toe up positive), rad.

    Returns:
        P1 and P2 as (x, z) of the tracked sole point, step frame, m.
    """
    g = geometry
    p1 = (g.x_near - g.ankle_to_tip * np.cos(omega1), g.top - g.ankle_to_tip * np.sin(omega1))
    p2 = (g.x_far + g.heel_to_ankle * np.cos(omega2), g.top + g.heel_to_ankle * np.sin(omega2))
    return (float(p1[0]), float(p1[1])), (float(p2[0]), float(p2[1]))


def speed_weights(v_start: float, v_end: float, n: int) -> np.ndarray:
    """Speed weight function of eqs. (8a)-(8b).

    V_d(i) = (v_e - v_s) i / n + v_s and V_w(i) = V_d(i) / sum_j V_d(j), i = 1..n.

    Args:
        v_start, v_end: v_s and v_e, speeds of the shaped coordinate (m/s); only their
            ratio matters. V_d must not change sign over i = 1..n and must not vanish.
        n: number of points Z_1..Z_n, n >= 1.

    Returns:
        V_w, array (n,), summing to one.
    """
    if n < 1:
        raise InputError(SETTINGS, "step_over.cap_points", "eq. (8)'s n >= 1", n)
    v_d = (v_end - v_start) * (np.arange(1, n + 1) / n) + v_start
    if not (np.all(v_d >= 0.0) or np.all(v_d <= 0.0)) or not np.any(v_d):
        raise InfeasibleError(f"the swing speeds v_s = {v_start}, v_e = {v_end} m/s of eq. (8) "
                              "give no one-signed weights")
    return v_d / v_d.sum()


def speed_spaced_values(
    z_start: float, z_end: float, v_start: float, v_end: float, n: int
) -> np.ndarray:
    """Points Z_1..Z_n from Z_0 = z_start to Z_n = z_end spaced by eq. (8c).

    |Z_i - Z_{i-1}| = V_w(i) |Z_n - Z_0|, every step going from z_start towards z_end, so the
    sequence is monotone; Z_n is set to z_end exactly.

    Args:
        z_start, z_end: Z_0 and Z_n, m (any coordinate).
        v_start, v_end: v_s and v_e of eq. (8a), m/s.
        n: number of points, n >= 1.

    Returns:
        Z_1..Z_n, array (n,).
    """
    values = z_start + (z_end - z_start) * np.cumsum(speed_weights(v_start, v_end, n))
    values[-1] = z_end
    return values


def touchdown_speeds(z_p2: float, t2: float, t3: float) -> tuple[float, float]:
    """Begin and end speeds of the touch-down interval [t2, t3], eq. (9).

    v_s = -Z_P2 / (t3 - t2), v_e = 0: the foot leaves P2 downwards at its mean descent
    speed and lands with zero speed.

    Returns:
        (v_s, v_e), vertical speeds in the step frame, m/s.
    """
    return -z_p2 / (t3 - t2), 0.0


@dataclass(frozen=True)
class SwingKnots:
    """Knots of one swing, data sets (7a)-(7c) expanded with extra points.

    Frame: the one its maker works in. ``step_over_knots`` returns them in the step frame,
    ``normal_step_knots`` in the frame of its end points; the knots of a planned motion
    (``FeetMotion.knots``, plan.json) are in the world frame.

    All coordinates share the knot times. A coordinate's values at times where it has no
    knot of its own are read from its own clamped spline, which such points leave unchanged
    (the clamped cubic spline through points of itself is itself).

    Attributes:
        times: (K,) strictly increasing, s; times[0] is lift-off t0, times[-1] touch-down t3.
        x, y, z: (K,) tracked sole point beneath the swing ankle, m.
        pitch: (K,) foot pitch about +y (= -omega), rad.
        yaw: (K,) foot yaw about +z, rad.
    """

    times: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    pitch: np.ndarray
    yaw: np.ndarray

    def __post_init__(self) -> None:
        shapes = {
            np.shape(getattr(self, name)) for name in ("times", "x", "y", "z", "pitch", "yaw")
        }
        if len(shapes) != 1 or len(shapes.pop()) != 1 or len(self.times) < 2:
            raise InputError(SETTINGS, "swing knots", "(K,) arrays of one length K >= 2")
        if np.any(np.diff(self.times) <= 0.0):
            raise InputError(SETTINGS, "swing knots", "strictly increasing knot times",
                             self.times)


def _clamped(times: ArrayLike, values: ArrayLike) -> CubicSpline:
    return CubicSpline(np.asarray(times, float), np.asarray(values, float), bc_type="clamped")


def split_times(t0: float, t3: float, time_factors: Sequence[float]) -> tuple[float, float, float]:
    """t1, tc, t2 splitting [t0, t3] into four intervals proportional to time_factors."""
    factors = np.asarray(time_factors, float)
    if factors.shape != (4,) or np.any(factors <= 0.0):
        raise InputError(SETTINGS, "step_over.time_factors", "four positive numbers",
                         time_factors)
    if not t3 > t0:
        raise InputError(SETTINGS, "single_support", "a swing of positive duration", (t0, t3))
    t1, tc, t2, _ = t0 + (t3 - t0) * np.cumsum(factors) / factors.sum()
    return float(t1), float(tc), float(t2)


def _spaced_knots(
    t_start: float, t_end: float, z_start: float, z_end: float, v_start: float, v_end: float, n: int
) -> tuple[np.ndarray, np.ndarray]:
    """Knots on (t_start, t_end]: eq. (8) points Z_1..Z_n at equal time steps.

    Z_n is the knot at t_end; a point equal to its successor (the zero last step of a zero
    end speed) is dropped, so that no two equal knots follow each other. With n = 1, or on a
    flat interval (z_start = z_end), only the end knot remains.
    """
    if n == 1 or abs(z_end - z_start) <= _SAME_HEIGHT:
        return np.array([t_end]), np.array([z_end])
    values = speed_spaced_values(z_start, z_end, v_start, v_end, n)
    times = t_start + (t_end - t_start) * np.arange(1, n + 1) / n
    distinct = np.append(np.abs(np.diff(values)) > _SAME_HEIGHT, True)
    return times[distinct], values[distinct]


def lift_point(t0: float, t1: float, x_start: float, z_p1: float,
               leg: LegSwingSettings) -> tuple[float, float, float] | None:
    """The leg's lift point (t, x, z) on (t0, t1), step frame, or None when it has none.

    An extra point of data sets (7a)-(7b) (section III-B: extra points "mold the trajectory
    at will"): with the leg's lift (f, b, h), at t0 + f (t1 - t0) the tracked sole point is b
    behind its lift-off point and h Z_P1 high. The foot rises behind itself before it goes
    forward to P1: the second leg's foot leaves the ground behind the obstacle while the hip,
    above the obstacle, moves on, and the knee, folding as the foot rises, lowers the shank
    onto the near top edge of the safety box unless the foot is high or far back.
    """
    fraction, back, height = leg.lift
    if height == 0.0:
        return None
    if not 0.0 < fraction < 1.0:
        raise InputError(SETTINGS, "step_over.lift", "a time fraction strictly between 0 and "
                         "1 when the height is not 0", leg.lift)
    return (t0 + fraction * (t1 - t0), x_start - back, height * z_p1)


def _x_knots(times: np.ndarray, t: Sequence[float], x: Sequence[float], pitch: CubicSpline,
             geometry: StepOverGeometry, heel_on_far_face: bool) -> np.ndarray:
    """x at the knot times: data set (7a), the descent on [t2, t3] kept off the box.

    ``t`` and ``x`` are the knots of (7a), t0, [the lift point,] t1, tc, t2, t3.

    When the foot lands with its heel on the far face (``heel_on_far_face``: x_end = x_far +
    d_ah, as the front foot on o_4, and the second foot beside it), X_P2 is only
    d_ah (1 - cos omega2) short of the foothold and a spline through (7a) alone overshoots it
    while the foot comes down. On [t2, t3] x then follows the foot's
    rotation, x = x_end - d_ah (1 - cos pitch), so the heel slides down the far face; the
    spline on [t0, t2] meets that descent with the same speed.
    """
    t2 = t[-2]
    x_end = x[-1]
    if not heel_on_far_face:
        return _clamped(t, x)(times)
    if not np.isclose(x_end, geometry.x_far + geometry.heel_to_ankle, atol=_ON_FAR_FACE):
        raise InfeasibleError(f"a foot landing with its heel on the far face has its ankle at "
                              f"x_far + d_ah = {geometry.x_far + geometry.heel_to_ankle} m, "
                              f"not {x_end} m")
    d = geometry.heel_to_ankle
    speed = -d * np.sin(pitch(t2)) * pitch(t2, 1)
    approach = CubicSpline(np.asarray(t[:-1], float), np.asarray(x[:-1], float),
                           bc_type=((1, 0.0), (1, float(speed))))
    descent = x_end - d * (1.0 - np.cos(pitch(times)))
    return np.where(times <= t2, approach(times), descent)


def step_over_knots(
    t0: float,
    t3: float,
    start_xy: Point2,
    end_xy: Point2,
    geometry: StepOverGeometry,
    leg: LegSwingSettings,
    *,
    swing_height_cap: float,
    n_touchdown: int,
    n_cap: int,
    yaw_start: float = 0.0,
    yaw_end: float = 0.0,
    heel_on_far_face: bool = False,
) -> SwingKnots:
    """Knots of a step-over swing, data sets (7a)-(7c) with the extra points of eqs. (8)-(9).

    Timing: [t0, t3] is cut into four consecutive intervals in the ratio of the leg's
    time_factors (HRP-2's generator uses 2.0 : 3.7 : 1.0 : 3.0): lift-off -> P1 at t1,
    P1 -> cap point at tc, cap point -> P2 at t2, P2 -> touch-down at t3.

    - x, eq. (7a): (t0, x_start), (t1, X_P1), (tc, x_c), (t2, X_P2), (t3, x_end), x_c on
      the line from P1 to P2 in proportion to time; with the leg's lift point (``lift_point``)
      also its x and z on (t0, t1).
    - z, eq. (7b): (t0, 0), (t1, Z_P1), (tc, swing_height_cap), (t2, Z_P2), (t3, 0), plus
      eq. (8) points at equal time steps: on [t2, t3] n_touchdown steps with eq. (9)'s speeds;
      on [t1, tc] n_cap steps rising with decreasing speed (v_s = mean rise speed, v_e = 0)
      and on [tc, t2] n_cap steps falling with increasing speed (v_s = 0, v_e = mean fall
      speed), so the foot slows into the cap point and speeds up out of it. Zero-length last
      steps of a zero end speed are merged with their end knot.
    - pitch, eq. (7c) with pitch = -omega: (t0, 0), (t1, -omega1), (t2, -omega2), (t3, 0).
    - y and yaw: a rest-to-rest cubic from start to end value (knots at t0 and t3, values at
      the inner times read from it), monotone.

    Eq. (6c) puts X_P2 within d_ah (1 - cos omega2) of the touch-down x of a foot landing with
    its heel on the far face; a clamped x spline through (7a) alone then passes the touch-down
    point and comes back (2.2 cm for a 0.48 m step, omega2 = 10 deg, 1.5 s). With
    ``heel_on_far_face`` the descent instead follows the foot's rotation (see _x_knots). The
    height may exceed the cap between knots by a few mm. The cap point sits where the time
    factors put it (79 % of [t1, t2] with HRP-2's), not in the middle of [t1, t2] as the
    paper's text has it: the factors are those of the HRP-2 generator.

    Args:
        t0, t3: lift-off and touch-down times, s.
        start_xy, end_xy: (x, y) of the tracked sole point at lift-off and touch-down,
            step frame, m; z is 0 (on the ground) at both.
        geometry: safety box and foot, step frame.
        leg: the swinging leg's settings: omega1, omega2 (the paper's foot rotations at P1
            and P2, toe up positive, rad) and the time factors.
        swing_height_cap: z of the cap point at tc, m, at least max(Z_P1, Z_P2).
        n_touchdown: eq. (8)'s n on [t2, t3], at least 4 (with 3, the merged last step
            leaves a gap over which the spline dips below the ground).
        n_cap: eq. (8)'s n on each of [t1, tc] and [tc, t2].
        yaw_start, yaw_end: foot yaw about +z at lift-off and touch-down, rad.
        heel_on_far_face: the foot lands with its heel on the far face (x_end = x_far + d_ah).

    Returns:
        The knots, step frame.
    """
    omega1, omega2 = leg.omega1, leg.omega2
    (x_p1, z_p1), (x_p2, z_p2) = control_points(geometry, omega1, omega2)
    cap = swing_height_cap
    if cap < max(z_p1, z_p2):
        raise InputError(SETTINGS, "step_over.swing_cap_above_box",
                         f"a swing_height_cap above the control points (Z_P1={z_p1:.4f} m, "
                         f"Z_P2={z_p2:.4f} m)", cap)
    if n_touchdown < _MIN_TOUCHDOWN_POINTS:
        raise InputError(SETTINGS, "step_over.touchdown_points",
                         f"n_touchdown >= {_MIN_TOUCHDOWN_POINTS}", n_touchdown)
    t1, tc, t2 = split_times(t0, t3, leg.time_factors)
    rise = _spaced_knots(t1, tc, z_p1, cap, (cap - z_p1) / (tc - t1), 0.0, n_cap)
    fall = _spaced_knots(tc, t2, cap, z_p2, 0.0, (z_p2 - cap) / (t2 - tc), n_cap)
    land = _spaced_knots(t2, t3, z_p2, 0.0, *touchdown_speeds(z_p2, t2, t3), n_touchdown)
    lift = lift_point(t0, t1, start_xy[0], z_p1, leg)
    t_lift, x_lift, z_lift = ([], [], []) if lift is None else ([v] for v in lift)
    times = np.concatenate(([t0], t_lift, [t1], rise[0], fall[0], land[0]))
    x_c = x_p1 + (x_p2 - x_p1) * (tc - t1) / (t2 - t1)
    pitch_knots = _clamped([t0, t1, t2, t3], [0.0, -omega1, -omega2, 0.0])
    return SwingKnots(
        times=times,
        x=_x_knots(times, (t0, *t_lift, t1, tc, t2, t3),
                   (start_xy[0], *x_lift, x_p1, x_c, x_p2, end_xy[0]),
                   pitch_knots, geometry, heel_on_far_face),
        y=cubic_transition(times, t0, t3, start_xy[1], end_xy[1]),
        z=np.concatenate(([0.0], z_lift, [z_p1], rise[1], fall[1], land[1])),
        pitch=pitch_knots(times),
        yaw=cubic_transition(times, t0, t3, yaw_start, yaw_end),
    )


def normal_step_knots(
    t0: float,
    t3: float,
    start_xy: Point2,
    end_xy: Point2,
    step_height: float,
    yaw_start: float = 0.0,
    yaw_end: float = 0.0,
) -> SwingKnots:
    """Knots of an ordinary step: lift-off, a mid point half-way in time, touch-down.

    The same clamped-spline machinery as the step-over swing (section III-B): at
    (t0 + t3) / 2, x, y and yaw are half-way between their start and end values and z is
    step_height; the foot stays flat (pitch 0).

    Args:
        t0, t3: lift-off and touch-down times, s.
        start_xy, end_xy: (x, y) of the tracked sole point, m, in any horizontal frame (the
            world frame in the planner); z = 0 at both.
        step_height: z of the mid point, m, positive.
        yaw_start, yaw_end: foot yaw about +z, rad.

    Returns:
        The knots, in the frame of start_xy and end_xy.
    """
    if not t3 > t0:
        raise InputError(SETTINGS, "single_support", "a swing of positive duration", (t0, t3))
    if not step_height > 0.0:
        raise InputError(SETTINGS, "walking.step_height", "a positive swing height",
                         step_height)

    def through_middle(start: float, end: float) -> np.ndarray:
        return np.array([start, 0.5 * (start + end), end], float)

    return SwingKnots(
        times=through_middle(t0, t3),
        x=through_middle(start_xy[0], end_xy[0]),
        y=through_middle(start_xy[1], end_xy[1]),
        z=np.array([0.0, step_height, 0.0]),
        pitch=np.zeros(3),
        yaw=through_middle(yaw_start, yaw_end),
    )


@dataclass(frozen=True)
class SwingTrajectory:
    """Clamped cubic splines of one swing, in the frame of its knots: one spline of the
    columns (x, y, z, pitch, yaw) over the knot times (each column its own clamped spline:
    the same as splining each alone).

    Attributes:
        spline: the columns' spline: the tracked sole point (x, y, z), m, the foot pitch
            about +y (= -omega) and its yaw about +z, rad.
    """

    spline: CubicSpline

    @property
    def t_start(self) -> float:
        """Lift-off time t0, s."""
        return float(self.spline.x[0])

    @property
    def t_end(self) -> float:
        """Touch-down time t3, s."""
        return float(self.spline.x[-1])

    def position(self, t: ArrayLike, nu: int = 0) -> np.ndarray:
        """The sole point (..., 3), m (its ``nu``-th derivative), at times t, s."""
        return self.spline(t, nu)[..., :3]

    def pitch(self, t: ArrayLike, nu: int = 0) -> np.ndarray:
        """The foot pitch (...), rad (its ``nu``-th derivative), at times t, s."""
        return self.spline(t, nu)[..., 3]

    def yaw(self, t: ArrayLike, nu: int = 0) -> np.ndarray:
        """The foot yaw (...), rad (its ``nu``-th derivative), at times t, s."""
        return self.spline(t, nu)[..., 4]

    def evaluate(self, t: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pose at times t (N,), s, held at the end values outside [t0, t3].

        Returns:
            positions (N, 3) in m, pitch (N,) and yaw (N,) in rad, frame of the knots.
        """
        pose = self.spline(np.clip(np.asarray(t, float), self.t_start, self.t_end))
        return pose[:, :3], pose[:, 3], pose[:, 4]


def swing_trajectory(knots: SwingKnots) -> SwingTrajectory:
    """Clamped cubic splines through the knots, zero velocity at lift-off and touch-down.

    Args:
        knots: knots of the swing.

    Returns:
        The swing's splines, in the frame of the knots.
    """
    return SwingTrajectory(_clamped(knots.times, np.column_stack(
        (knots.x, knots.y, knots.z, knots.pitch, knots.yaw))))
