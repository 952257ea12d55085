"""`stepover plot`: the figures of a motion directory (the paper's Figs. 2-5 and more).

    from stepover_cli.plot import plot_motion
    result = plot_motion("motion/")          # motion/plots/*.png
    result.figures["fig4_zmp_com"].panel("zmp_com_x").artist("zmp_ref").points

Figures are drawn on `matplotlib.figure.Figure` objects (Agg, svg and pdf canvases, no
pyplot state) inside a local rc context. The figure folder is written whole: an interrupted
plot leaves the previous figures as they were, never a mix of old and new.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..atomic import check_writable, replaced_directory
from ..errors import InputError
from ..motion.readers import read_motion
from ..robot import load_robot
from .record import ArtistData, FigureData, PanelData
from .render import DRAWERS, FORMATS, Job, draw_all, save_figure
from .scene import load_scene

__all__ = ["ArtistData", "FigureData", "PanelData", "PlotResult", "plot_motion", "save_figure"]

FIGURES = tuple(DRAWERS)


@dataclass(frozen=True, eq=False)
class PlotResult:
    """The figures written: their files (in drawing order), what each shows (by figure name)
    and the notes on figures or parts that could not be drawn."""

    files: tuple[Path, ...]
    figures: dict[str, FigureData]
    missing: tuple[str, ...]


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
    with replaced_directory(out) as staging:
        figures = draw_all(Job(scene, load_robot(scene.robot), staging, fmt))
    files = tuple(out / f"{name}.{fmt}" for name in figures)
    missing = tuple(f"{name}: {' '.join(text.split())}" for name, data in figures.items()
                    for text in data.notes)
    return PlotResult(files=files, figures=figures, missing=missing)
