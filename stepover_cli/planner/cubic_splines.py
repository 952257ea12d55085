"""Piecewise cubic curves through knots: cubic Hermite pieces, C2 splines with given end slopes.

The foot swings (section III-B) are cubic splines with the velocity fixed at lift-off and
touch-down, the hip, waist and arm transitions (section IV) single cubic Hermite pieces. Both
are a ``PiecewiseCubic``: on [x_i, x_{i+1}] with h = x_{i+1} - x_i, d = (y_{i+1} - y_i) / h and
the knot slopes s_i, s_{i+1},

    p(x) = y_i + s_i u + c_2 u^2 + c_3 u^3,   u = x - x_i,
    c_3 = (s_i + s_{i+1} - 2 d) / h^2,   c_2 = (d - s_i) / h - c_3 h,

the Hermite cubic matching values and slopes at both ends (the coefficients scipy's
``CubicHermiteSpline`` and ``CubicSpline`` build). Written with numpy: scipy.interpolate
would bring scipy.optimize and scipy.spatial into every start-up of the planner.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike


@dataclass(frozen=True, eq=False)
class PiecewiseCubic:
    """A piecewise cubic p(x) on the knots ``x`` (K,), increasing; ``coefficients``
    (4, K - 1, ...) of u^3, u^2, u, 1 on each interval (u = x - x_i). Values may be scalars
    or arrays (trailing axes). Outside [x_0, x_{K-1}] the end pieces continue."""

    x: np.ndarray
    coefficients: np.ndarray

    def __call__(self, t: ArrayLike, nu: int = 0) -> np.ndarray:
        """The ``nu``-th derivative (0 to 3) at ``t``, shape t.shape + the values' shape."""
        t = np.asarray(t, dtype=float)
        piece = np.clip(np.searchsorted(self.x, t, side="right") - 1, 0, len(self.x) - 2)
        u = (t - self.x[piece]).reshape(t.shape + (1,) * (self.coefficients.ndim - 2))
        c3, c2, c1, c0 = self.coefficients[:, piece]
        if nu == 0:
            return ((c3 * u + c2) * u + c1) * u + c0
        if nu == 1:
            return (3.0 * c3 * u + 2.0 * c2) * u + c1
        if nu == 2:
            return 6.0 * c3 * u + 2.0 * c2
        return 6.0 * c3 + 0.0 * u


def hermite(x: ArrayLike, y: ArrayLike, slopes: ArrayLike) -> PiecewiseCubic:
    """The piecewise cubic with values ``y`` (K, ...) and slopes ``slopes`` (K, ...) at the
    knots ``x`` (K,), strictly increasing: C1 at the knots."""
    x = np.asarray(x, dtype=float)
    y, s = np.asarray(y, dtype=float), np.asarray(slopes, dtype=float)
    h = np.diff(x).reshape((-1,) + (1,) * (y.ndim - 1))
    d = np.diff(y, axis=0) / h
    c3_h = (s[:-1] + s[1:] - 2.0 * d) / h
    c2 = (d - s[:-1]) / h - c3_h
    return PiecewiseCubic(x=x, coefficients=np.stack([c3_h / h, c2, s[:-1], y[:-1]]))


def spline(x: ArrayLike, y: ArrayLike, start_slope: ArrayLike, end_slope: ArrayLike
           ) -> PiecewiseCubic:
    """The cubic spline (C2 at the interior knots) through ``y`` (K, ...) at ``x`` (K,),
    strictly increasing, with the slopes ``start_slope`` at x_0 and ``end_slope`` at x_{K-1}
    (zero for a clamped spline).

    C2 continuity at knot i gives h_i s_{i-1} + 2 (h_{i-1} + h_i) s_i + h_{i-1} s_{i+1} =
    3 (h_i d_{i-1} + h_{i-1} d_i); with the two end slopes that is a tridiagonal system for
    the knot slopes (a few knots: solved dense).
    """
    x = np.asarray(x, dtype=float)
    y = np.asarray(y, dtype=float)
    k = len(x)
    h = np.diff(x)
    d = np.diff(y, axis=0) / h.reshape((-1,) + (1,) * (y.ndim - 1))
    system = np.eye(k)
    rhs = np.empty(y.shape)
    rhs[0], rhs[-1] = start_slope, end_slope
    for i in range(1, k - 1):
        system[i, i - 1: i + 2] = h[i], 2.0 * (h[i - 1] + h[i]), h[i - 1]
        rhs[i] = 3.0 * (h[i] * d[i - 1] + h[i - 1] * d[i])
    slopes = np.linalg.solve(system, rhs.reshape(k, -1)).reshape(y.shape)
    return hermite(x, y, slopes)
