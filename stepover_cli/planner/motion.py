"""The Motion: every signal the planner computed, sampled at the motion files' period.

All positions are in the world frame (m), angles in rad. ZMP and CoM series are (N, 2)
horizontal or (N, 3) points; the feet are the sole points right beneath the ankles.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, eq=False)
class Motion:
    """A planned motion.

    ``joints`` are in .pos column order; ``root_xyz``/``root_rpy`` the waist link pose;
    ``zmp_ref`` the desired ZMP; ``zmp_multibody_stage1``/``_stage2`` the multibody ZMP
    before and after the second preview stage; ``com_stage1`` the cart-table CoM of stage 1
    and ``com`` the whole-body CoM of the final motion; ``root_height`` the root (waist)
    height above the ground, the paper's "hip height"; ``root_no_arms`` (optional, (N, 2))
    the root position planned without the backward arm motion (Fig. 5: the second stage
    keeps the ZMP by moving the hip forward when the arms go back).
    """

    times: np.ndarray
    joints: np.ndarray
    root_xyz: np.ndarray
    root_rpy: np.ndarray
    zmp_ref: np.ndarray
    zmp_multibody_stage1: np.ndarray
    zmp_multibody_stage2: np.ndarray
    com_stage1: np.ndarray
    com: np.ndarray
    feet_position: dict[str, np.ndarray]
    feet_pitch: dict[str, np.ndarray]
    feet_yaw: dict[str, np.ndarray]
    root_height: np.ndarray
    waist_rotation: np.ndarray
    knee: dict[str, np.ndarray]
    root_no_arms: np.ndarray | None = None

    @property
    def dt(self) -> float:
        return float(self.times[1] - self.times[0])

    @property
    def duration(self) -> float:
        return float(self.times[-1])

    def zmp_error(self, stage: int) -> np.ndarray:
        """|ZMP_multibody - ZMP_ref| (N,) before (stage 1) or after (stage 2) the correction."""
        zmp = self.zmp_multibody_stage1 if stage == 1 else self.zmp_multibody_stage2
        return np.linalg.norm(zmp - self.zmp_ref, axis=1)
