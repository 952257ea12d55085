"""The progress bar: shown on a terminal (or when asked), silent otherwise."""

import sys

from stepover_cli import progress
from stepover_cli.progress import progress_bar


def test_silent_when_stderr_is_not_a_terminal(capsys):
    with progress_bar(None, "work") as update:
        assert update is None
    assert capsys.readouterr().err == ""


def test_the_plain_bar_reaches_its_end(capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "tqdm", None)
    with progress_bar(True, "work") as update:
        for fraction in (0.0, 0.5, 1.0):
            update(fraction)
    err = capsys.readouterr().err
    assert err.endswith("\n") and f"[{'#' * progress.WIDTH}] 100%" in err
