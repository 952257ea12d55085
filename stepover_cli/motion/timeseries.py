"""timeseries.csv: every signal the planner computed, one row per sample (world frame, SI).

Columns (in this order): t; zmp_ref_x/y (desired ZMP); zmp_mb1_x/y and zmp_mb2_x/y (multibody
ZMP before and after the second preview stage); com_stage1_x/y (cart-table CoM of stage 1);
com_x/y/z (whole-body CoM of the final motion); root_x/y/z, root_roll/pitch/yaw (waist link);
hip_height; waist_rotation (waist yaw relative to the feet); right_/left_foot_x/y/z/pitch/yaw
(sole point beneath the ankle); right_/left_knee; optionally root_no_arms_x/y, the hip planned
without the backward arm motion (Fig. 5).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..planner.motion import Motion
from .text_table import format_table

SIDES = ("right", "left")


def columns(motion: Motion) -> dict[str, np.ndarray]:
    """The named columns of ``motion``."""
    out = {"t": motion.times}
    for name, series in (("zmp_ref", motion.zmp_ref), ("zmp_mb1", motion.zmp_multibody_stage1),
                         ("zmp_mb2", motion.zmp_multibody_stage2),
                         ("com_stage1", motion.com_stage1), ("com", motion.com),
                         ("root", motion.root_xyz)):
        for i, axis in enumerate("xyz"[: series.shape[1]]):
            out[f"{name}_{axis}"] = series[:, i]
    for i, axis in enumerate(("roll", "pitch", "yaw")):
        out[f"root_{axis}"] = motion.root_rpy[:, i]
    out["hip_height"] = motion.root_height
    out["waist_rotation"] = motion.waist_rotation
    for side in SIDES:
        for i, axis in enumerate("xyz"):
            out[f"{side}_foot_{axis}"] = motion.feet_position[side][:, i]
        out[f"{side}_foot_pitch"] = motion.feet_pitch[side]
        out[f"{side}_foot_yaw"] = motion.feet_yaw[side]
    for side in SIDES:
        out[f"{side}_knee"] = motion.knee[side]
    if motion.root_no_arms is not None:
        out["root_no_arms_x"] = motion.root_no_arms[:, 0]
        out["root_no_arms_y"] = motion.root_no_arms[:, 1]
    return out


def to_csv(motion: Motion) -> str:
    """The CSV text (deterministic: same motion, same bytes)."""
    cols = columns(motion)
    table = np.column_stack(list(cols.values()))
    return ",".join(cols) + "\n" + format_table(table, ["%.10g"] * len(cols), ",")


def read_timeseries(path: Path) -> dict[str, np.ndarray]:
    """The columns of a timeseries.csv by name."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
        table = np.loadtxt(f, delimiter=",", ndmin=2)
    return {name: table[:, i] for i, name in enumerate(header)}


def motion_from_columns(cols: dict[str, np.ndarray], joints: np.ndarray) -> Motion:
    """Rebuild a Motion from the columns (and the .pos joint angles)."""
    def stack(*names):
        return np.column_stack([cols[n] for n in names])

    return Motion(
        times=cols["t"], joints=joints, root_xyz=stack("root_x", "root_y", "root_z"),
        root_rpy=stack("root_roll", "root_pitch", "root_yaw"),
        zmp_ref=stack("zmp_ref_x", "zmp_ref_y"),
        zmp_multibody_stage1=stack("zmp_mb1_x", "zmp_mb1_y"),
        zmp_multibody_stage2=stack("zmp_mb2_x", "zmp_mb2_y"),
        com_stage1=stack("com_stage1_x", "com_stage1_y"), com=stack("com_x", "com_y", "com_z"),
        feet_position={s: stack(f"{s}_foot_x", f"{s}_foot_y", f"{s}_foot_z") for s in SIDES},
        feet_pitch={s: cols[f"{s}_foot_pitch"] for s in SIDES},
        feet_yaw={s: cols[f"{s}_foot_yaw"] for s in SIDES},
        root_height=cols["hip_height"], waist_rotation=cols["waist_rotation"],
        knee={s: cols[f"{s}_knee"] for s in SIDES},
        root_no_arms=(stack("root_no_arms_x", "root_no_arms_y") if "root_no_arms_x" in cols
                      else None))
