"""The ``stepover`` console script: the command line, with Ctrl-C during its own import
(before the command group handles interrupts) ending in one line and exit code 130."""

import sys


def run() -> None:
    """Import the command line and run it."""
    try:
        from .cli import main
    except KeyboardInterrupt:
        main = None
    if main is None:
        sys.stderr.write("stepover: interrupted\n")
        sys.exit(130)
    main()
