"""The motion directory as the figures need it: its record, signals, robot and safety box.

Support phases are the record's queries (`PlanRecord.single_support` and the like). The
double support over the obstacle is the one between the touch-down of the footstep of kind
"over1" and the lift-off of kind "over2" (Fig. 2).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import RobotConfig
from ..errors import InputError
from ..motion.planned_robot import planned_robot
from ..motion.readers import PLAN_FILE, MotionDirectory
from ..motion.record import SIDES, FootstepRecord, ObstacleRecord, PlanRecord, SwingRecord
from ..planner.collision import SafetyBox, safety_box
from ..planner.motion import Motion

OVER = ("over1", "over2")
__all__ = ["OVER", "SIDES", "Scene", "load_scene"]


@dataclass(frozen=True, eq=False)
class Scene:
    """Everything the figures draw, world frame, SI units.

    ``single_support[side]`` holds (K, 2) intervals (s) during which ``side`` is the only
    stance foot; ``over_double_support`` the interval (s) of the double support over the
    obstacle; ``steps`` and ``swings`` the footsteps of the two step-over swings and their
    splines, by kind; ``box`` the obstacle's safety box.
    """

    name: str
    motion: Motion
    record: PlanRecord
    steps: dict[str, FootstepRecord]
    swings: dict[str, SwingRecord]
    single_support: dict[str, np.ndarray]
    over_double_support: tuple[float, float]
    box: SafetyBox
    robot: RobotConfig

    @property
    def times(self) -> np.ndarray:
        return self.motion.times

    @property
    def joint_names(self) -> tuple[str, ...]:
        return self.record.joint_names

    @property
    def obstacle(self) -> ObstacleRecord:
        return self.record.obstacle


def load_scene(md: MotionDirectory) -> Scene:
    """The Scene of a motion directory; InputError naming plan.json's field when the plan has
    no step-over swing."""
    record = md.record
    steps, swings = {}, {}
    for kind in OVER:
        steps[kind], swings[kind] = record.footstep(kind), record.swing(kind)
        for field, found in (("footsteps", steps[kind]), ("swings", swings[kind])):
            if found is None:
                raise InputError(md.path / PLAN_FILE, field, f"an entry of kind {kind!r}",
                                 "none")
    ob = record.obstacle
    box = safety_box(ob.position, ob.yaw, ob.height, ob.width, ob.length,
                     ob.safety_margin.height, ob.safety_margin.width)
    return Scene(
        name=Path(record.files.pos).stem, motion=md.motion, record=record, steps=steps,
        swings=swings, single_support={side: record.single_support(side) for side in SIDES},
        over_double_support=(steps["over1"].t_end, steps["over2"].t_start), box=box,
        robot=planned_robot(md))
