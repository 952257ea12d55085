"""`stepover plot`: the figures of a motion directory (the paper's Figs. 2-5 and more).

    from stepover_cli.plot import plot_motion
    result = plot_motion("motion/")          # motion/plots/*.png
    result.figures["fig4_zmp_com"].panel("zmp_com_x").artist("zmp_ref").points

Figures are drawn on `matplotlib.figure.Figure` objects (Agg, svg and pdf canvases, no
pyplot state) inside a local rc context. The figure folder is written whole: an interrupted
plot leaves the previous figures as they were, never a mix of old and new.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import matplotlib
from matplotlib.figure import Figure

from ..atomic import check_writable, replaced_directory
from ..errors import InputError
from ..motion.readers import read_motion
from ..robot import load_robot
from .record import ArtistData, FigureData, PanelData, describe
from .scene import Scene, load_scene
from .side_view import side_view
from .style import STYLE
from .time_series import fig4_zmp_com, fig5_arm_cog, joints_legs, zmp_error
from .top_view import top_view

__all__ = ["ArtistData", "FigureData", "PanelData", "PlotResult", "plot_motion", "save_figure"]

FORMATS = ("png", "svg", "pdf")
FIGURES = ("fig4_zmp_com", "fig5_arm_cog", "side_view", "joints_legs", "zmp_error", "top_view")
DPI = 120
METADATA = {"png": {"Software": None},
            "svg": {"Date": None, "Creator": None},
            "pdf": {"CreationDate": None, "Creator": None, "Producer": None}}
SAVE_STYLE = {"svg.hashsalt": "stepover"}
"""A fixed salt for the ids in SVG files (matplotlib draws random ones otherwise)."""


@dataclass(frozen=True, eq=False)
class PlotResult:
    """The figures written: their files (in drawing order), what each shows (by figure name)
    and the notes on figures or parts that could not be drawn."""

    files: tuple[Path, ...]
    figures: dict[str, FigureData]
    missing: tuple[str, ...]


def _drawers(scene: Scene) -> dict[str, Callable[[], Figure]]:
    drawers = {"fig4_zmp_com": lambda: fig4_zmp_com(scene),
               "fig5_arm_cog": lambda: fig5_arm_cog(scene),
               "side_view": lambda: side_view(scene, load_robot(scene.robot)),
               "joints_legs": lambda: joints_legs(scene),
               "zmp_error": lambda: zmp_error(scene),
               "top_view": lambda: top_view(scene)}
    return {name: drawers[name] for name in FIGURES}


def save_figure(fig: Figure, path: Path, fmt: str) -> None:
    """Write ``fig`` to ``path`` with no date or software version in the file (same figure,
    same bytes)."""
    with open(path, "wb") as stream, matplotlib.rc_context(SAVE_STYLE):
        fig.savefig(stream, format=fmt, dpi=DPI, metadata=METADATA[fmt])


def check_replaceable(folder: Path) -> None:
    """InputError unless ``folder`` is absent, empty or holds only figures of ours: the
    figure folder is replaced whole, so a folder of other files is never touched."""
    if not folder.exists():
        return
    if not folder.is_dir():
        raise InputError(folder, "", "a folder to write the figures to", "a file")
    ours = {f"{name}.{fmt}" for name in FIGURES for fmt in FORMATS}
    others = sorted(p.name for p in folder.iterdir() if p.name not in ours)
    if others:
        raise InputError(folder, "", "an empty folder or one of stepover's figures to replace",
                         f"other files ({others[0]}, ...)")


def plot_motion(directory: str | Path, output: str | Path | None = None,
                fmt: str = "png") -> PlotResult:
    """Draw the figures of the motion ``directory`` into ``output`` (default
    ``directory/plots``) as ``fmt`` (png, svg or pdf) files named after the figures.

    Raises InputError for a directory that cannot be read or an unknown format.
    """
    if fmt not in FORMATS:
        raise InputError("format", "", "one of " + ", ".join(FORMATS), fmt)
    motion_dir = read_motion(directory)
    out = Path(output) if output is not None else motion_dir.path / "plots"
    check_replaceable(out)
    check_writable(out)
    scene = load_scene(motion_dir)
    files, figures = [], {}
    with matplotlib.rc_context(STYLE), replaced_directory(out) as staging:
        for name, draw in _drawers(scene).items():
            fig = draw()
            save_figure(fig, staging / f"{name}.{fmt}", fmt)
            files.append(out / f"{name}.{fmt}")
            figures[name] = describe(name, fig)
    missing = tuple(f"{name}: {' '.join(text.split())}" for name, data in figures.items()
                    for text in data.notes)
    return PlotResult(files=tuple(files), figures=figures, missing=missing)
