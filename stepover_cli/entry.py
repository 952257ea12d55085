"""The ``stepover`` console script: the command line, with Ctrl-C during its own import
(before the command group handles interrupts) ending in one line and exit code 130."""

import gc
import os
import sys

BLAS_THREADS = "1"
"""OpenBLAS threads of the command's process, unless the environment sets them: the planner's
matrix products are small (the preview control's lifted simulation, 132 x 128 by 128 x 232),
and handing them to a second thread costs more than it saves (on a busy 2-core machine a
threaded product of that size takes 20 ms instead of 0.2 ms); several plans run side by side
share the cores better too. Set before numpy is first imported, when the variable is read."""


def run() -> None:
    """Import the command line and run it.

    When the command ends, the objects still alive are frozen: the garbage collections of
    the interpreter's exit then skip them (the memory goes back whole with the process),
    which saves about 0.1 s after a command that loaded matplotlib, SciPy or Pinocchio."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", BLAS_THREADS)
    try:
        from .cli import main
    except KeyboardInterrupt:
        main = None
    if main is None:
        sys.stderr.write("stepover: interrupted\n")
        sys.exit(130)
    try:
        main()
    finally:
        gc.freeze()
