"""Third-order transitions for the hip height, the waist and the arms (paper section IV).

The paper lowers the hip to the double-support height Z_hDS during the first step-over step
and raises it again during the second with "regular 3rd order polynomials which include
boundary conditions at position and velocity level"; the waist (chest yaw and pitch) and
the arms follow "an analogous polynomial structure". Each such motion is a cubic Hermite
polynomial between two instants, held constant outside them.

Values are joint angles (rad) or heights (m) in whatever frame the caller uses; they may be
scalars or arrays of shape (J,) (several joints moved together), in which case the results
gain a trailing axis (N, J).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import ArrayLike
from scipy.interpolate import CubicHermiteSpline

from ..errors import InputError

SETTINGS = "the profile"
"""The source named by an InputError on a transition's timing (its durations come from the
profile)."""


def _hermite(
    t_start: float,
    t_end: float,
    value_start: ArrayLike,
    value_end: ArrayLike,
    velocity_start: ArrayLike,
    velocity_end: ArrayLike,
) -> CubicHermiteSpline:
    if not t_end > t_start:
        raise InputError(SETTINGS, "single_support", "a transition with t_end > t_start",
                         (t_start, t_end))
    p0, p1, v0, v1 = np.broadcast_arrays(value_start, value_end, velocity_start, velocity_end)
    return CubicHermiteSpline(
        [t_start, t_end], np.stack((p0, p1)).astype(float), np.stack((v0, v1)).astype(float)
    )


def cubic_transition(
    t: ArrayLike,
    t_start: float,
    t_end: float,
    value_start: ArrayLike,
    value_end: ArrayLike,
    velocity_start: ArrayLike = 0.0,
    velocity_end: ArrayLike = 0.0,
) -> np.ndarray:
    """The cubic p(t) on [t_start, t_end] with given end positions and velocities.

    p(t_start) = value_start, p(t_end) = value_end, p'(t_start) = velocity_start,
    p'(t_end) = velocity_end (section IV's position and velocity boundary conditions);
    p is held at value_start before t_start and at value_end after t_end.

    Args:
        t: times (N,), s.
        t_start, t_end: the transition interval, s.
        value_start, value_end: end values, scalars or (J,).
        velocity_start, velocity_end: end rates (unit of the values per second).

    Returns:
        p(t), array (N,) or (N, J).
    """
    spline = _hermite(t_start, t_end, value_start, value_end, velocity_start, velocity_end)
    return spline(np.clip(np.asarray(t, float), t_start, t_end))


def piecewise_profile(
    t: ArrayLike,
    segments: Sequence[tuple[float, float, ArrayLike]],
    initial_value: ArrayLike,
) -> np.ndarray:
    """A value moved by successive rest-to-rest cubic transitions, held between them.

    Segment k = (t_start_k, t_end_k, value_end_k) moves the value from where segment k - 1
    left it (initial_value for k = 0) to value_end_k with zero velocity at both ends. With
    the transitions in time order and not overlapping, the profile is the initial value plus
    the sum of the transitions' increments, each held constant outside its interval.

    Used for the hip height (down to Z_hDS over the first step-over step, back up over the
    second), the chest yaw/pitch joints and the arm joints (section IV).

    Args:
        t: times (N,), s.
        segments: (t_start, t_end, value_end) in time order, s, s, value unit.
        initial_value: value before the first segment, scalar or (J,).

    Returns:
        The profile, array (N,) or (N, J).
    """
    t = np.asarray(t, float)
    initial = np.asarray(initial_value, float)
    bounds = np.array([(start, end) for start, end, _ in segments], float).reshape(-1, 2)
    if np.any(bounds[1:, 0] < bounds[:-1, 1]):
        raise InputError(SETTINGS, "step_over", "transitions in time order without overlap",
                         bounds.tolist())
    levels = np.stack(np.broadcast_arrays(initial, *(end for _, _, end in segments)))
    steps = np.diff(levels.astype(float), axis=0)
    profile = np.zeros(t.shape + initial.shape) + initial
    return profile + sum(
        (
            cubic_transition(t, start, end, np.zeros_like(step), step)
            for (start, end), step in zip(bounds, steps, strict=True)
        ),
        start=np.zeros_like(profile),
    )
