"""``python -m stepover_cli``: the ``stepover`` command."""

from .cli import main

main()
