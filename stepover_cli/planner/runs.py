"""Runs of identical samples in a time series (the robot standing still): solved once.

A sample equal to the one before it in every series of a stage's inputs gives the same
result; the stages find the first sample of each run and copy its result along the run.
"""

from __future__ import annotations

import numpy as np


def run_starts(*series: np.ndarray) -> np.ndarray:
    """Mask (N,): where a sample differs from the previous one in any of ``series`` (each
    (N, ...)); True at the first sample."""
    new = np.zeros(len(series[0]), dtype=bool)
    new[0] = True
    for values in series:
        values = np.asarray(values).reshape(len(values), -1)
        new[1:] |= (values[1:] != values[:-1]).any(axis=1)
    return new
