"""The delta_DS look-up table (eq. 5) made with the preview controller."""

import numpy as np
import pytest

from stepover_cli.planner.delta_ds import delta_table
from stepover_cli.planner.preview_control import preview_gains


def test_symmetric_step_puts_the_com_midway():
    """With the ZMP under the ankles and equal holds before and after, the cart-table CoM
    crosses the middle of the step in the middle of the double support."""
    gains = preview_gains(0.814, 0.005, 1.6, 1.0, 1e-9)
    table = delta_table(gains, np.array([0.35, 0.45, 0.6]), 1.5, 0.04, 0.0, 0.0)
    assert np.array(table.deltas) == pytest.approx(0.5, abs=0.01)


def test_zmp_ahead_of_the_ankle_moves_the_hip_forward():
    gains = preview_gains(0.814, 0.005, 1.6, 1.0, 1e-9)
    lengths = np.array([0.4, 0.5])
    base = delta_table(gains, lengths, 1.5, 0.04, 0.0, 0.0)
    ahead = delta_table(gains, lengths, 1.5, 0.04, 0.02, 0.0)
    shift = (np.array(ahead.deltas) - np.array(base.deltas)) * lengths
    assert shift == pytest.approx(0.02, abs=1e-3)
