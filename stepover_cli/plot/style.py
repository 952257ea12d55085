"""The look shared by the figures: colours, fonts, support-phase bands, obstacle outlines."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure
from matplotlib.patches import Patch, Polygon

from .scene import Scene

STYLE = {
    "font.family": "serif",
    "font.serif": ["DejaVu Serif"],
    "mathtext.fontset": "dejavuserif",
    "font.size": 9.0,
    "axes.titlesize": 9.0,
    "axes.labelsize": 9.0,
    "legend.fontsize": 7.5,
    "xtick.labelsize": 8.0,
    "ytick.labelsize": 8.0,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "grid.linewidth": 0.5,
    "lines.linewidth": 1.2,
    "legend.framealpha": 0.9,
    "legend.borderaxespad": 0.3,
    "axes.titley": 1.0,
    "text.hinting": "no_hinting",
}
"""The rc settings of every figure. Titles sit at a fixed height above their panels (the
layout is fixed; matplotlib need not look for tick labels above a panel). Glyphs are drawn
unhinted: a PNG's text then has the advance widths of the SVG and PDF files (which are never
hinted), and FreeType's hinter, about a tenth of the drawing time, is skipped."""

SIDE_COLOUR = {"right": "#c0392b", "left": "#2166ac"}
ZMP_REF = "#000000"
ZMP_STAGE = {1: "#e08214", 2: "#7b3294"}
COM = "#1b7837"
HIP = "#8c510a"
HIP_NO_ARMS = "#d8b365"
OBSTACLE = "#8c8c8c"
SAFETY = "#404040"
SUPPORT_COLOUR = {"right": "#f4a582", "left": "#92c5de"}
OVER_DS = "#fdb863"
NOTE_BOX = {"boxstyle": "round,pad=0.4", "facecolor": "#fff7e6", "edgecolor": "#e08214"}


@dataclass(frozen=True)
class Margins:
    """The space (inches) a figure keeps around and between its panels for what is drawn
    outside them: tick labels, axis labels, titles, legends and the figure title. The layout
    is fixed before drawing, so no layout engine runs at save (the figure is drawn once)."""

    left: float
    right: float
    bottom: float
    top: float
    hgap: float = 0.0
    wgap: float = 0.0


TITLE_TOP = 0.06
"""inches from the top edge of the figure to the top of its title."""


def new_figure(width: float, height: float, margins: Margins, rows: int = 1,
               cols: int = 1) -> Figure:
    """A figure of ``width`` x ``height`` inches (no pyplot state) whose grid of ``rows`` x
    ``cols`` panels fills the box inside ``margins``."""
    fig = Figure(figsize=(width, height))
    fig.subplots_adjust(**grid_box(width, height, margins, rows, cols))
    return fig


def grid_box(width: float, height: float, margins: Margins, rows: int = 1,
             cols: int = 1) -> dict[str, float]:
    """The gridspec parameters (figure fractions; gaps as fractions of the mean panel size)
    that put ``rows`` x ``cols`` panels inside ``margins`` on a ``width`` x ``height`` inch
    figure."""
    panel_w = (width - margins.left - margins.right - (cols - 1) * margins.wgap) / cols
    panel_h = (height - margins.bottom - margins.top - (rows - 1) * margins.hgap) / rows
    return {"left": margins.left / width, "right": 1.0 - margins.right / width,
            "bottom": margins.bottom / height, "top": 1.0 - margins.top / height,
            "wspace": margins.wgap / panel_w, "hspace": margins.hgap / panel_h}


def suptitle(fig: Figure, text: str) -> None:
    """The figure's title, centred at the top edge."""
    height = fig.get_size_inches()[1]
    fig.suptitle(text, y=1.0 - TITLE_TOP / height, va="top")


def _bands(ax: Axes, intervals: np.ndarray, name: str, colour: str, alpha: float) -> None:
    t0, t1 = np.asarray(intervals, dtype=float).reshape(-1, 2).T
    verts = np.stack([np.column_stack([t0, np.zeros_like(t0)]),
                      np.column_stack([t1, np.zeros_like(t1)]),
                      np.column_stack([t1, np.ones_like(t1)]),
                      np.column_stack([t0, np.ones_like(t0)])], axis=1)
    ax.add_collection(PolyCollection(verts, transform=ax.get_xaxis_transform(), gid=name,
                                     label=f"_{name}", facecolor=colour, edgecolor="none",
                                     alpha=alpha, zorder=0), autolim=False)


def mark_phases(ax: Axes, scene: Scene) -> None:
    """Shade the single-support phases (by stance foot) and the double support over the
    obstacle as vertical bands on a time axis (s)."""
    for side in ("right", "left"):
        _bands(ax, scene.single_support[side], f"{side} single support",
               SUPPORT_COLOUR[side], 0.22)
    _bands(ax, np.array([scene.over_double_support]), "double support over the obstacle",
           OVER_DS, 0.7)


def phase_legend(fig: Figure) -> None:
    """A figure legend for the bands of `mark_phases`, below the panels."""
    handles = [Patch(facecolor=SUPPORT_COLOUR["right"], alpha=0.4, label="right-foot support"),
               Patch(facecolor=SUPPORT_COLOUR["left"], alpha=0.4, label="left-foot support"),
               Patch(facecolor=OVER_DS, alpha=0.8, label="double support over the obstacle"),
               Patch(facecolor="white", edgecolor="#bbbbbb", label="double support")]
    fig.legend(handles=handles, loc="lower center", ncols=4, frameon=False)


def note(ax: Axes, text: str) -> None:
    """Write a note (what could not be drawn) on the panel; it is reported as missing."""
    ax.text(0.5, 0.5, text, transform=ax.transAxes, gid="note", ha="center", va="center",
            fontsize=8.5, bbox=NOTE_BOX, zorder=10)


def polygon(ax: Axes, corners: np.ndarray, name: str, label: str, **style) -> None:
    """A closed polygon (corners (n, 2) in data coordinates) named ``name``."""
    ax.add_patch(Polygon(corners, closed=True, gid=name, label=label, **style))
