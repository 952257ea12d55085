"""PyBullet, imported once for the whole package without the banner its C library prints.

Importing pybullet prints "pybullet build time: ..." on the standard error from C, where
Python's redirections do not reach; every module of the verification imports pybullet from
here, so the banner never reaches a user's terminal (the command line's stderr carries one
line, the error, when there is one).
"""

from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager


@contextmanager
def silenced(*descriptors: int) -> Iterator[None]:
    """Send what the C library writes on the file ``descriptors`` (1 the standard output, 2
    the standard error) to the null device while the block runs."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    sys.stderr.flush()
    libc.fflush(None)
    saved = [os.dup(d) for d in descriptors]
    null = os.open(os.devnull, os.O_WRONLY)
    for d in descriptors:
        os.dup2(null, d)
    try:
        yield
    finally:
        libc.fflush(None)
        for d, copy in zip(descriptors, saved):
            os.dup2(copy, d)
            os.close(copy)
        os.close(null)


with silenced(1, 2):
    import pybullet

__all__ = ["pybullet", "silenced"]
