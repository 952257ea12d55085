"""``python -m stepover_cli``: the ``stepover`` command."""

from .entry import run

run()
