"""What a figure shows, read back from the drawn matplotlib Figure.

Every artist the figures draw carries a ``gid`` (its stable name); `describe` collects those
artists per panel with their vertices in the panel's data coordinates, so that a test or a
script checks the data that was drawn, not only that a file exists.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import Collection
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.text import Text


@dataclass(frozen=True, eq=False)
class ArtistData:
    """One drawn artist: ``kind`` is "line", "patch", "collection" or "text"; ``paths`` are
    its vertex arrays (n, 2) in the panel's data coordinates (one per line, patch or member
    of a collection; a text's anchor point); ``label`` its legend entry or text."""

    name: str
    kind: str
    label: str
    paths: tuple[np.ndarray, ...]

    @property
    def points(self) -> np.ndarray:
        """All vertices (n, 2) of the artist."""
        return np.vstack(self.paths) if self.paths else np.empty((0, 2))


@dataclass(frozen=True, eq=False)
class PanelData:
    """One panel (axes): its labels, scales, limits, legend entries and named artists."""

    name: str
    title: str
    xlabel: str
    ylabel: str
    xscale: str
    yscale: str
    xlim: tuple[float, float]
    ylim: tuple[float, float]
    equal_aspect: bool
    legend: tuple[str, ...]
    artists: dict[str, ArtistData]

    def artist(self, name: str) -> ArtistData:
        return self.artists[name]


@dataclass(frozen=True, eq=False)
class FigureData:
    """One figure: its name, title, panels by name, figure legend and notes written on it."""

    name: str
    title: str
    panels: dict[str, PanelData]
    legend: tuple[str, ...]
    notes: tuple[str, ...]

    def panel(self, name: str) -> PanelData:
        return self.panels[name]


def _paths(artist, ax: Axes) -> tuple[np.ndarray, ...]:
    to_data = artist.get_transform() - ax.transData
    if isinstance(artist, Line2D):
        xy = np.column_stack([np.asarray(artist.get_xdata(), float),
                              np.asarray(artist.get_ydata(), float)])
        return (to_data.transform(xy) if xy.size else xy,)
    if isinstance(artist, Text):
        return (to_data.transform(np.atleast_2d(artist.get_position())),)
    if isinstance(artist, Patch):
        path = artist.get_path().transformed(artist.get_patch_transform())
        return (to_data.transform(path.vertices),)
    return tuple(to_data.transform(p.vertices) for p in artist.get_paths())


def _kind(artist) -> str:
    for cls, kind in ((Line2D, "line"), (Patch, "patch"), (Collection, "collection"),
                      (Text, "text")):
        if isinstance(artist, cls):
            return kind
    return type(artist).__name__


def _label(artist) -> str:
    return artist.get_text() if isinstance(artist, Text) else str(artist.get_label())


def _legend(legend) -> tuple[str, ...]:
    return tuple(t.get_text() for t in legend.get_texts()) if legend is not None else ()


def _panel(ax: Axes) -> PanelData:
    named = [a for a in ax.get_children() if a.get_gid() is not None]
    titles = [ax.get_title(loc=loc) for loc in ("left", "center", "right")]
    return PanelData(
        name=ax.get_gid(), title=" ".join(t for t in titles if t), xlabel=ax.get_xlabel(),
        ylabel=ax.get_ylabel(),
        xscale=ax.get_xscale(), yscale=ax.get_yscale(),
        xlim=tuple(float(v) for v in ax.get_xlim()), ylim=tuple(float(v) for v in ax.get_ylim()),
        equal_aspect=ax.get_aspect() == 1.0, legend=_legend(ax.get_legend()),
        artists={a.get_gid(): ArtistData(a.get_gid(), _kind(a), _label(a), _paths(a, ax))
                 for a in named})


def describe(name: str, fig: Figure) -> FigureData:
    """The FigureData of a figure as last drawn (saved): every axes with a gid and its
    artists with a gid."""
    notes = tuple(t.get_text() for t in fig.texts if t.get_gid() == "note")
    notes += tuple(t.get_text() for ax in fig.axes for t in ax.texts if t.get_gid() == "note")
    return FigureData(
        name=name, title=fig.get_suptitle(),
        panels={ax.get_gid(): _panel(ax) for ax in fig.axes if ax.get_gid() is not None},
        legend=tuple(label for lg in fig.legends for label in _legend(lg)), notes=notes)
