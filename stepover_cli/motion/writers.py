"""Writing a motion directory: <name>.pos/.zmp/.waist (hrpsys), plan.json, timeseries.csv.

Every file is first written into a fresh temporary folder beside the target directory and
moved in only when all of them are complete, so a failure never leaves a half-written motion.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from pathlib import Path

import numpy as np

from ..planner.pipeline import Plan
from ..robot import Robot
from .hrpsys import write_pos, write_waist, write_zmp, zmp_in_root_frame
from .plan_file import plan_document
from .timeseries import to_csv


def write_motion(plan: Plan, robot: Robot, directory: Path, basename: str,
                 inputs: dict) -> list[Path]:
    """Write the motion directory; returns the files written."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    m = plan.motion
    staging = Path(tempfile.mkdtemp(prefix=".stepover-", dir=directory))
    try:
        write_pos(staging / f"{basename}.pos", m.times, m.joints)
        zmp_world = np.column_stack([m.zmp_ref, np.zeros(len(m.times))])
        write_zmp(staging / f"{basename}.zmp", m.times,
                  zmp_in_root_frame(zmp_world, m.root_xyz, m.root_rpy))
        write_waist(staging / f"{basename}.waist", m.times, np.column_stack([m.root_xyz,
                                                                               m.root_rpy]))
        (staging / "timeseries.csv").write_text(to_csv(m), encoding="utf-8")
        document = plan_document(plan, robot, directory, basename, inputs)
        (staging / "plan.json").write_text(json.dumps(document, indent=1, sort_keys=True) + "\n",
                                           encoding="utf-8")
        written = []
        for path in sorted(staging.iterdir()):
            os.replace(path, directory / path.name)
            written.append(directory / path.name)
        return written
    finally:
        shutil.rmtree(staging, ignore_errors=True)
