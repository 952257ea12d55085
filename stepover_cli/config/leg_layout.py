"""Guan et al.'s leg layout (the shin and calf polylines of eqs. (2)-(4)) from the shank's
collision geometry: its convex outline in the shank's sagittal (x-z) plane, split at its top
and bottom into the front shin and the rear calf.

`stepover robot init` writes it into robot.yaml, and the loader derives it the same way when
robot.yaml leaves ``leg_layout`` out. Points are (x, z) in the shank frame (origin on the knee
axis), m, rounded to ``LAYOUT_DIGITS`` decimals as robot.yaml holds them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .collision_geometry import collision_points
from .schema import spec

if TYPE_CHECKING:
    import yourdfpy

OUTLINE_TOLERANCE = 0.002
"""m: points of the shank's outline within this of the line through their neighbours go."""
LAYOUT_DIGITS = 6
"""Decimals (m) of the layout's points: micrometres, as robot init writes them."""


@dataclass(frozen=True)
class LegLayout:
    """Guan et al.'s leg layout: (x, z) points in the shank frame (origin on the knee axis).

    ``shin`` is the polyline in front of the shank (p1..p4), ``calf`` behind it (p5..p7).
    """

    shin: tuple[tuple[float, float], ...] = spec(doc="a list of [x, z] points in metres")
    calf: tuple[tuple[float, float], ...] = spec(doc="a list of [x, z] points in metres")


def shank_leg_layout(urdf: Path, robot: yourdfpy.URDF, shank_link: str) -> LegLayout:
    """The leg layout of the link ``shank_link``: the convex outline of its collision
    geometry in its x-z plane (shank frame), split at its highest and lowest points (the
    front one of a level edge) into the front (shin, top down) and the rear (calf, bottom
    up); the shin's last point is the calf's first and the calf's last the shin's first.
    InputError naming the URDF when the link has no collision geometry."""
    xz = collision_points(urdf, robot, (shank_link,))[:, [0, 2]]
    hull = _convex_outline(xz)
    top = int(np.lexsort((-hull[:, 0], -hull[:, 1]))[0])
    bottom = int(np.lexsort((-hull[:, 0], hull[:, 1]))[0])
    ring = np.roll(hull, -top, axis=0)
    split = (bottom - top) % len(hull)
    first, second = ring[: split + 1], np.vstack([ring[split:], ring[:1]])
    shin, calf = (first, second) if first[:, 0].mean() > second[:, 0].mean() else (
        second[::-1], first[::-1])
    return LegLayout(shin=_points(shin), calf=_points(calf))


def layout_fields(layout: LegLayout) -> dict:
    """robot.yaml's ``leg_layout`` mapping of ``layout``: lists of [x, z] (m)."""
    return {"shin": [list(p) for p in layout.shin], "calf": [list(p) for p in layout.calf]}


def _points(xz: np.ndarray) -> tuple[tuple[float, float], ...]:
    return tuple((float(x), float(z)) for x, z in np.round(xz, LAYOUT_DIGITS))


def _convex_outline(xz: np.ndarray) -> np.ndarray:
    """The convex hull (K, 2) of points, counter-clockwise, simplified: the point nearest to
    the chord of its two neighbours goes while it is within OUTLINE_TOLERANCE of it."""
    from scipy.spatial import ConvexHull  # qhull: only when a layout is derived

    hull = list(xz[ConvexHull(xz).vertices])
    while len(hull) > 3:
        offsets = [_chord_offset(hull[i - 1], hull[i], hull[(i + 1) % len(hull)])
                   for i in range(len(hull))]
        nearest = int(np.argmin(offsets))
        if offsets[nearest] > OUTLINE_TOLERANCE:
            break
        del hull[nearest]
    return np.array(hull)


def _chord_offset(before: np.ndarray, point: np.ndarray, after: np.ndarray) -> float:
    """The distance (m) of ``point`` from the line through ``before`` and ``after``."""
    chord, arm = after - before, point - before
    return abs(chord[0] * arm[1] - chord[1] * arm[0]) / max(float(np.linalg.norm(chord)), 1e-12)
