"""The cells of an envelope: every combination of obstacle heights, widths, yaws and lateral
offsets, for one robot and one profile."""

from __future__ import annotations

import math
from dataclasses import dataclass
from itertools import product

from ..config import Obstacle
from ..errors import InputError

DEFAULT_HEIGHTS = (0.05, 0.10, 0.15, 0.18, 0.20, 0.25)
"""m: the heights of issue's table of the first release (0.05 m to beyond the paper's 0.20 m)."""
DEFAULT_WIDTHS = (0.02, 0.05, 0.10, 0.20, 0.30)
"""m: obstacle widths along the walking direction (O_w)."""
OBSTACLE_X = 0.80
"""m: the obstacle's centre ahead of the start pose (the paper's samples)."""
OBSTACLE_LENGTH = 1.0
"""m: the obstacle's lateral extent (the paper's samples)."""
MAX_CELLS = 10_000
"""Cells of one envelope at most."""


@dataclass(frozen=True)
class Cell:
    """One obstacle of the grid: ``height`` (O_h) and ``width`` (O_w) in m, ``yaw_deg`` about
    z, ``lateral`` the offset of its centre across the walking path (m, world y)."""

    height: float
    width: float
    yaw_deg: float = 0.0
    lateral: float = 0.0

    @property
    def name(self) -> str:
        """A file stem naming the cell."""
        return (f"h{self.height:.3f}-w{self.width:.3f}-yaw{self.yaw_deg:+.1f}"
                f"-y{self.lateral:+.3f}")

    def obstacle(self) -> Obstacle:
        """The obstacle of the cell, world frame."""
        return Obstacle(height=self.height, width=self.width, length=OBSTACLE_LENGTH,
                        position=(OBSTACLE_X, self.lateral), yaw=math.radians(self.yaw_deg))


def parse_list(text: str | None, option: str, positive: bool) -> tuple[float, ...] | None:
    """A comma-separated list of numbers (``option``'s value), None when the option is not
    given (the grid's default then); InputError naming the option."""
    if text is None:
        return None
    try:
        values = tuple(float(item) for item in text.split(",") if item.strip())
    except ValueError:
        raise InputError(option, "", "comma-separated numbers", text) from None
    if not values or not all(math.isfinite(v) and (v > 0 or not positive) for v in values):
        kind = "positive numbers" if positive else "numbers"
        raise InputError(option, "", f"comma-separated {kind}", text)
    return values


def cells(heights=None, widths=None, yaws_deg=None, laterals=None) -> tuple[Cell, ...]:
    """Every combination, heights slowest (the rows of the table); a list not given takes its
    default (DEFAULT_HEIGHTS, DEFAULT_WIDTHS, yaw 0, offset 0)."""
    heights, widths = heights or DEFAULT_HEIGHTS, widths or DEFAULT_WIDTHS
    yaws_deg, laterals = yaws_deg or (0.0,), laterals or (0.0,)
    grid = tuple(Cell(h, w, y, lat) for y, lat, h, w in product(yaws_deg, laterals, heights,
                                                                  widths))
    if len(grid) > MAX_CELLS:
        raise InputError("envelope", "grid", f"at most {MAX_CELLS} cells", len(grid))
    return grid
