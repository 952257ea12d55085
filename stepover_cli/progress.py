"""A progress bar on stderr: tqdm's when it is installed, else a carriage-return line."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

WIDTH = 30
"""Characters of the plain bar."""


@contextmanager
def progress_bar(show: bool | None, label: str) -> Iterator[Callable[[float], None] | None]:
    """Yields a function taking the fraction done (0..1), or None when nothing is shown.

    ``show`` None shows the bar only when stderr is a terminal.
    """
    if show is None:
        show = sys.stderr.isatty()
    if not show:
        yield None
        return
    try:
        from tqdm import tqdm
    except ImportError:
        yield from _plain(label)
        return
    bar = tqdm(total=100, desc=label, unit="%", file=sys.stderr, leave=False)
    try:
        yield lambda fraction: bar.update(round(100 * fraction) - bar.n)
    finally:
        bar.close()


def _plain(label: str) -> Iterator[Callable[[float], None]]:
    def update(fraction: float) -> None:
        filled = round(WIDTH * fraction)
        sys.stderr.write(f"\r{label} [{'#' * filled}{'.' * (WIDTH - filled)}] "
                         f"{100 * fraction:3.0f}%")
        sys.stderr.flush()

    try:
        yield update
    finally:
        sys.stderr.write("\n")
