"""envelope.png: for each yaw and lateral offset, a height x width map of the cells coloured
by outcome, with the bound that binds written in each cell that failed."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Rectangle

from ..atomic import atomic_file
from .cells import OUTCOMES, CellResult

COLOURS = {"verified": "#2e7d32", "planned": "#9ccc65", "verify failed": "#ffa726",
           "infeasible": "#e57373", "solver failed": "#9575cd", "error": "#424242"}
PANEL_INCHES = 4.2
MIN_WIDTH_INCHES = 6.0
"""The legend's width: the figure is never narrower."""
WORDS = 3
"""Words of a failure's reason written in its cell."""


def label(result: CellResult) -> str:
    """What a cell says: the failed check or the binding bound, briefly."""
    if result.outcome in ("verified", "planned"):
        return ""
    text = result.bound or result.failed_checks or result.reason
    return "\n".join(" ".join(text.split()[:WORDS]).split(", ")[:2])


def draw_map(results: tuple[CellResult, ...]) -> Figure:
    """The map figure: one panel per (yaw, lateral) of the grid."""
    panels = sorted({(r.yaw_deg, r.lateral) for r in results})
    fig = Figure(figsize=(max(PANEL_INCHES * len(panels), MIN_WIDTH_INCHES), PANEL_INCHES + 1.1))
    for i, (yaw, lateral) in enumerate(panels):
        ax = fig.add_axes([(i + 0.16) / len(panels), 0.27, 0.78 / len(panels), 0.63])
        _panel(ax, [r for r in results if (r.yaw_deg, r.lateral) == (yaw, lateral)])
        ax.set_title(f"yaw {yaw:g} deg, offset {lateral * 1000:g} mm", fontsize=9)
    handles = [Patch(color=COLOURS[o], label=o) for o in OUTCOMES]
    fig.legend(handles=handles, loc="lower center", ncol=3, fontsize=8, frameon=False)
    return fig


def _panel(ax, results: list[CellResult]) -> None:
    heights = sorted({r.height for r in results})
    widths = sorted({r.width for r in results})
    for r in results:
        col, row = widths.index(r.width), heights.index(r.height)
        ax.add_patch(_square(col, row, COLOURS[r.outcome]))
        ax.text(col, row, label(r), ha="center", va="center", fontsize=6,
                color="white" if r.outcome in ("error", "solver failed") else "black")
    ax.set_xlim(-0.5, len(widths) - 0.5)
    ax.set_ylim(-0.5, len(heights) - 0.5)
    ax.set_xticks(np.arange(len(widths)), [f"{w:g}" for w in widths], fontsize=8)
    ax.set_yticks(np.arange(len(heights)), [f"{h:g}" for h in heights], fontsize=8)
    ax.set_xlabel("width O_w (m)", fontsize=8)
    ax.set_ylabel("height O_h (m)", fontsize=8)


def _square(col: int, row: int, colour: str) -> Rectangle:
    return Rectangle((col - 0.48, row - 0.48), 0.96, 0.96, color=colour)


def write_map(path: Path, results: tuple[CellResult, ...]) -> Path:
    """Draw and write the map (PNG, no date or version in the file)."""
    with atomic_file(path, binary=True) as stream:
        draw_map(results).savefig(stream, format="png", dpi=110, metadata={"Software": None})
    return path
