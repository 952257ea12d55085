"""Writing a motion directory: <name>.pos/.zmp/.waist (hrpsys), plan.json, profile.yaml (the
effective profile), timeseries.csv.

The directory is written whole: every file goes into a staging directory that then replaces
the previous motion directory with everything in it (its verify/ and plots/ included, which
describe the previous motion), so a failure never leaves a half-written motion and a re-plan
leaves no stale output. A non-empty directory without plan.json is not a motion directory and
is never replaced.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..atomic import replaced_directory
from ..config.profile_yaml import profile_to_yaml
from ..errors import InputError
from ..planner.search.choose import Chosen
from ..robot import Robot
from .hrpsys import write_pos, write_waist, write_zmp, zmp_in_root_frame
from .plan_file import plan_record
from .readers import PLAN_FILE, PROFILE_FILE
from .timeseries import to_csv


def check_replaceable(directory: Path) -> None:
    """InputError unless ``directory`` is absent, empty or a motion directory (has plan.json)."""
    if not directory.exists():
        return
    if not directory.is_dir():
        raise InputError(directory, "", "a directory to write the motion to", "a file")
    if any(directory.iterdir()) and not (directory / PLAN_FILE).is_file():
        raise InputError(directory, "", f"an empty directory or a motion directory (with "
                         f"{PLAN_FILE}) to replace", "a directory of other files")


def write_motion(chosen: Chosen, robot: Robot, directory: Path, basename: str,
                 inputs: dict[str, str]) -> list[Path]:
    """Write the motion directory of ``chosen.plan``, replacing any previous one whole, with
    profile.yaml, the effective profile (planning the obstacle with it gives the same files
    without a search); returns the files written (sorted). ``inputs``: obstacle_file, robot
    and profile, as given to the planner."""
    directory = Path(directory)
    check_replaceable(directory)
    record = plan_record(chosen, robot, directory, basename, inputs)
    m, files = chosen.plan.motion, record.files
    zmp_world = np.column_stack([m.zmp_ref, np.zeros(len(m.times))])
    with replaced_directory(directory) as staging:
        write_pos(staging / files.pos, m.times, m.joints)
        write_zmp(staging / files.zmp, m.times,
                  zmp_in_root_frame(zmp_world, m.root_xyz, m.root_rpy))
        write_waist(staging / files.waist, m.times, np.column_stack([m.root_xyz, m.root_rpy]))
        (staging / files.timeseries).write_text(to_csv(m), encoding="utf-8")
        (staging / PROFILE_FILE).write_text(profile_to_yaml(chosen.profile), encoding="utf-8")
        (staging / PLAN_FILE).write_text(
            json.dumps(record.to_dict(), indent=1, sort_keys=True) + "\n", encoding="utf-8")
        names = sorted(p.name for p in staging.iterdir())
    return [directory / name for name in names]
