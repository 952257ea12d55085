"""plan.json: the decisions behind a motion, in the field names DESIGN.md keeps stable.

Written from a Plan (planner/pipeline.py) and read back by verify, plot and users' scripts.
Lengths in m, times in s, angles in rad unless the key ends in ``_deg``.
"""

from __future__ import annotations

import math
import os
from pathlib import Path

import numpy as np

from ..planner.pipeline import Plan
from ..robot import Robot

FORMAT = "stepover-plan/1"


def _r(value: float, digits: int = 9) -> float:
    return round(float(value), digits)


def _foothold(foot) -> dict:
    return {"side": foot.side, "position": [_r(foot.x), _r(foot.y)], "yaw": _r(foot.yaw)}


def summary(plan: Plan) -> dict:
    """The figures a user reads first (also the CLI's human and --json summaries)."""
    m = plan.motion
    e1, e2 = m.zmp_error(1), m.zmp_error(2)
    ds = plan.double_support
    return {
        "feasible": True,
        "step_length": _r(ds.step_length),
        "hip_height": _r(ds.root_height),
        "duration": _r(m.duration),
        "zmp_error_max_stage1": _r(e1.max()), "zmp_error_max_stage2": _r(e2.max()),
        "zmp_error_rms_stage1": _r(np.sqrt(np.mean(e1**2))),
        "zmp_error_rms_stage2": _r(np.sqrt(np.mean(e2**2))),
        "min_knee_deg": _r(math.degrees(min(v.min() for v in m.knee.values())), 6),
        "min_clearance": _r(plan.min_clearance_obstacle),
        "min_clearance_where": plan.min_clearance_obstacle_where,
        "min_clearance_safety_box": _r(plan.min_clearance_box),
        "min_clearance_safety_box_where": plan.min_clearance_box_where,
    }


def plan_document(plan: Plan, robot: Robot, directory: Path, basename: str, inputs: dict) -> dict:
    """The plan.json mapping for a motion written to ``directory`` as ``basename``.*."""
    ob, ds, box = plan.obstacle, plan.double_support, plan.box
    urdf_ref = _relative(Path(robot.config.urdf_path), directory)
    config_ref = _relative(Path(robot.config.path), directory)
    steps = []
    for foot in plan.footsteps.initial.values():
        steps.append({**_foothold(foot), "kind": "initial", "t_start": 0.0, "t_end": 0.0})
    for s in plan.footsteps.steps:
        steps.append({**_foothold(s.end), "kind": s.kind, "t_start": _r(s.t_start),
                      "t_end": _r(s.t_end), "double_support": _r(s.double_support)})
    swings = []
    for step, knots, marks in plan.feet.knots:
        swings.append({
            "side": step.side, "kind": step.kind, "t_start": _r(step.t_start),
            "t_end": _r(step.t_end),
            "knots": {k: [_r(v) for v in getattr(knots, k)] for k in
                      ("times", "x", "y", "z", "pitch", "yaw")},
            "control_points": {name: [_r(v) for v in p] for name, p in marks.items()}})
    return {
        "format": FORMAT,
        "robot": {"name": robot.config.name, "urdf": urdf_ref, "config": config_ref},
        "joint_names": list(robot.joint_names),
        "dt": _r(plan.motion.dt), "duration": _r(plan.motion.duration),
        "files": {"pos": f"{basename}.pos", "zmp": f"{basename}.zmp",
                  "waist": f"{basename}.waist", "timeseries": "timeseries.csv"},
        "inputs": inputs,
        "obstacle": {"position": [_r(v) for v in ob.position], "yaw": _r(ob.yaw),
                     "height": ob.height, "width": ob.width, "length": ob.length,
                     "safety_margin": {"height": plan.profile.margins.height,
                                       "width": plan.profile.margins.width}},
        "safety_box": {"half_width_x": _r(box.half_width_x),
                       "half_length_y": _r(box.half_length_y), "height": _r(box.height_z),
                       "crossing_lateral": _r(plan.crossing.lateral)},
        "feasibility": {
            "step_length": _r(ds.step_length), "hip_height": _r(ds.root_height),
            "delta_ds": _r(ds.delta_ds), "rear": _foothold(ds.rear), "front": _foothold(ds.front),
            "waist_position": [_r(v) for v in ds.waist_xy], "waist_yaw": _r(ds.waist_yaw),
            "knee_rear_deg": _r(math.degrees(ds.knee_rear), 6),
            "knee_front_deg": _r(math.degrees(ds.knee_front), 6),
            "clearance": {k: _r(v) for k, v in ds.clearance.items()},
            "delta_ds_table": {"step_length": [_r(v) for v in plan.delta_table.step_lengths],
                               "delta_ds": [_r(v) for v in plan.delta_table.deltas]}},
        "footsteps": steps,
        "swings": swings,
        "summary": summary(plan),
    }


def _relative(target: Path, start: Path) -> str:
    """``target`` relative to ``start`` where possible (another drive: absolute)."""
    try:
        return os.path.relpath(target.resolve(), start.resolve())
    except ValueError:
        return str(target.resolve())
