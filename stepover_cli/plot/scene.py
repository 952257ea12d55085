"""The motion directory as the figures need it: signals, support phases, obstacle, swings.

Support phases come from plan.json ``footsteps``: footstep k swings its foot from t_start
(lift-off) to t_end (touch-down), the other foot is the stance foot; between two swings
both feet are on the ground. The double support over the obstacle is the one between the
touch-down of the footstep of kind "over1" and the lift-off of kind "over2" (Fig. 2).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import RobotConfig
from ..errors import InputError
from ..planner.motion import Motion
from ..motion.readers import MotionDirectory
from ..planner.collision import SafetyBox, safety_box

SIDES = ("right", "left")
OVER = ("over1", "over2")


@dataclass(frozen=True, eq=False)
class Scene:
    """Everything the figures draw, world frame, SI units.

    ``single_support[side]`` holds (K, 2) intervals (s) during which ``side`` is the only
    stance foot; ``over_double_support`` the interval (s) of the double support over the
    obstacle; ``footsteps`` and ``swings`` are plan.json's entries, ``swings`` keyed by kind
    for the two step-over swings; ``obstacle`` the obstacle's size (height O_h, width O_w,
    length, m) and ``box`` its safety box.
    """

    name: str
    motion: Motion
    joint_names: tuple[str, ...]
    footsteps: tuple[dict, ...]
    swings: dict[str, dict]
    single_support: dict[str, np.ndarray]
    over_double_support: tuple[float, float]
    obstacle: dict[str, float]
    box: SafetyBox
    robot: RobotConfig

    @property
    def times(self) -> np.ndarray:
        return self.motion.times


def _field(md: MotionDirectory, key: str):
    if key not in md.plan:
        raise InputError(md.path / "plan.json", key, "a field written by 'stepover plan'",
                         "nothing")
    return md.plan[key]


def _of_kind(md: MotionDirectory, entries: list[dict], field: str, kind: str) -> dict:
    for entry in entries:
        if entry.get("kind") == kind:
            return entry
    raise InputError(md.path / "plan.json", field, f"an entry of kind {kind!r}", "none")


def single_support_intervals(footsteps: tuple[dict, ...]) -> dict[str, np.ndarray]:
    """(K, 2) single-support intervals by stance side: each swing of one foot is a single
    support on the other (footsteps with t_end = t_start, the initial stance, are none)."""
    other = {"right": "left", "left": "right"}
    swings = [f for f in footsteps if f["t_end"] > f["t_start"]]
    return {side: np.array([(f["t_start"], f["t_end"]) for f in swings
                            if other[f["side"]] == side], dtype=float).reshape(-1, 2)
            for side in SIDES}


def load_scene(md: MotionDirectory) -> Scene:
    """The Scene of a motion directory; InputError naming plan.json's field when one lacks."""
    footsteps = tuple(_field(md, "footsteps"))
    swings = _field(md, "swings")
    over = {kind: _of_kind(md, list(footsteps), "footsteps", kind) for kind in OVER}
    obstacle = md.plan["obstacle"]
    margin = obstacle["safety_margin"]
    if "config" not in md.plan["robot"]:
        raise InputError(md.path / "plan.json", "robot.config", "the robot.yaml planned with",
                         "nothing")
    box = safety_box(obstacle["position"], obstacle["yaw"], obstacle["height"],
                     obstacle["width"], obstacle["length"], margin["height"], margin["width"])
    return Scene(
        name=Path(md.plan["files"]["pos"]).stem, motion=md.motion,
        joint_names=tuple(md.plan["joint_names"]), footsteps=footsteps,
        swings={kind: _of_kind(md, swings, "swings", kind) for kind in OVER},
        single_support=single_support_intervals(footsteps),
        over_double_support=(float(over["over1"]["t_end"]), float(over["over2"]["t_start"])),
        obstacle={k: float(obstacle[k]) for k in ("height", "width", "length")},
        box=box, robot=md.robot_config())
