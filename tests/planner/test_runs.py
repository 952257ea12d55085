"""Runs of identical samples: where each starts, over several series of any shape."""

import numpy as np

from stepover_cli.planner.runs import run_starts


def test_a_run_starts_where_any_series_changes():
    com = np.array([[0.0, 0.0], [0.0, 0.0], [0.1, 0.0], [0.1, 0.0], [0.1, 0.0]])
    rotation = np.tile(np.eye(3), (5, 1, 1))
    rotation[4, 0, 1] = 1e-15
    np.testing.assert_array_equal(run_starts(com, rotation), [True, False, True, False, True])


def test_a_sample_with_a_nan_starts_a_run():
    """A NaN equals nothing, not even itself: such samples are never merged."""
    values = np.array([1.0, np.nan, np.nan, 2.0, 2.0])
    np.testing.assert_array_equal(run_starts(values), [True, True, True, True, False])
