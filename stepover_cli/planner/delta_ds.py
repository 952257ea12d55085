"""The delta_DS look-up table of eq. (5), built with the planner's own preview controller.

X_hDS = delta_DS X_aDS places the hip in the double support over the obstacle before the
pattern generator has run. The paper takes delta_DS from a table of estimates made with the
pattern generator for a chosen step time; this module makes that table: for each step length
it tracks, with stage 1 of the preview control, the ZMP reference of the stance foot behind
the obstacle followed by the foot beyond it (step-over timing), and reads where the CoM, and so
the hip, is in the middle of the double support. Frame: the crossing direction, origin at the
rear ankle.
"""

from __future__ import annotations

import numpy as np

from .feasibility import DeltaTable
from .preview_control import PreviewGains, track


def delta_table(gains: PreviewGains, step_lengths: np.ndarray, single_support: float,
                double_support: float, zmp_offset_x: float, com_ahead_of_hip: float
                ) -> DeltaTable:
    """delta_DS for each step length (m).

    ``zmp_offset_x`` is the desired ZMP ahead of the ankle on the step-over steps;
    ``com_ahead_of_hip`` the whole-body CoM ahead of the root link (half-sitting), m.
    """
    dt = gains.dt
    hold = gains.preview_time + single_support
    t_ds = hold + single_support
    times = np.arange(0.0, t_ds + double_support + hold, dt)
    k_mid = int(round((t_ds + 0.5 * double_support) / dt))
    ramp = np.clip((times - t_ds) / double_support, 0.0, 1.0)
    refs = zmp_offset_x + np.outer(ramp, step_lengths)
    com = track(gains, refs).com
    deltas = (com[k_mid] - com_ahead_of_hip) / step_lengths
    return DeltaTable(step_lengths=tuple(float(v) for v in step_lengths),
                      deltas=tuple(float(v) for v in deltas))
