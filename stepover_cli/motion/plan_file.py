"""The PlanRecord of a planned motion: what plan.json says about a Plan (planner/pipeline.py).

Numbers are rounded to 9 decimals (knee angles in degrees to 6), so that the same plan gives
the same plan.json.
"""

from __future__ import annotations

import hashlib
import math
import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..planner.search.sources import parameter_sources
from .record import (
    FORMAT,
    ControlPoint,
    DeltaTableRecord,
    FeasibilityRecord,
    FilesRecord,
    FootholdRecord,
    FootstepRecord,
    InputsRecord,
    KnotsRecord,
    ObstacleRecord,
    ParameterRecord,
    PlanRecord,
    RobotRef,
    SafetyBoxRecord,
    SafetyMargin,
    SearchRecord,
    SummaryRecord,
    SwingRecord,
)

if TYPE_CHECKING:
    from ..planner.pipeline import Plan
    from ..planner.search.choose import Chosen
    from ..planner.search.optimise import SearchResult
    from ..robot import Robot

TIMESERIES = "timeseries.csv"


def _r(value: float, digits: int = 9) -> float:
    return round(float(value), digits)


def _rs(values) -> tuple[float, ...]:
    return tuple(_r(v) for v in values)


def _foothold(foot) -> FootholdRecord:
    return FootholdRecord(side=foot.side, position=_rs((foot.x, foot.y)), yaw=_r(foot.yaw))


def urdf_fingerprint(urdf_path: str | os.PathLike) -> str:
    """The sha256 (hex) of a URDF file's bytes: the robot a motion was planned for."""
    return hashlib.sha256(Path(urdf_path).read_bytes()).hexdigest()


def summary_record(plan: Plan) -> SummaryRecord:
    """The figures a user reads first (also the CLI's human and --json summaries)."""
    m = plan.motion
    e1, e2 = m.zmp_error(1), m.zmp_error(2)
    ds = plan.double_support
    return SummaryRecord(
        feasible=True, step_length=_r(ds.step_length), hip_height=_r(ds.root_height),
        duration=_r(m.duration), zmp_error_max_stage1=_r(e1.max()),
        zmp_error_max_stage2=_r(e2.max()), zmp_error_rms_stage1=_r(np.sqrt(np.mean(e1**2))),
        zmp_error_rms_stage2=_r(np.sqrt(np.mean(e2**2))),
        min_knee_deg=_r(math.degrees(min(v.min() for v in m.knee.values())), 6),
        min_clearance=_r(plan.min_clearance_obstacle),
        min_clearance_where=plan.min_clearance_obstacle_where,
        min_clearance_safety_box=_r(plan.min_clearance_box),
        min_clearance_safety_box_where=plan.min_clearance_box_where,
        min_leg_clearance=_r(plan.min_leg_clearance),
        min_leg_clearance_where=plan.min_leg_clearance_where)


def summary(plan: Plan) -> dict:
    """`summary_record` as the mapping the CLI prints."""
    return summary_record(plan).to_dict()


def _footsteps(plan: Plan) -> tuple[FootstepRecord, ...]:
    initial = tuple(FootstepRecord(side=f.side, kind="initial", position=_rs((f.x, f.y)),
                                   yaw=_r(f.yaw), t_start=0.0, t_end=0.0, double_support=None)
                    for f in plan.footsteps.initial.values())
    return initial + tuple(
        FootstepRecord(side=s.side, kind=s.kind, position=_rs((s.end.x, s.end.y)),
                       yaw=_r(s.end.yaw), t_start=_r(s.t_start), t_end=_r(s.t_end),
                       double_support=_r(s.double_support))
        for s in plan.footsteps.steps)


def _swings(plan: Plan) -> tuple[SwingRecord, ...]:
    first = len(plan.footsteps.initial)
    return tuple(
        SwingRecord(footstep=first + plan.footsteps.steps.index(step),
                    knots=KnotsRecord(times=_rs(k.times), x=_rs(k.x), y=_rs(k.y), z=_rs(k.z),
                                      pitch=_rs(k.pitch), yaw=_rs(k.yaw)),
                    control_points={name: ControlPoint(time=_r(p[0]), position=_rs(p[1:4]))
                                    for name, p in marks.items()})
        for step, k, marks in plan.feet.knots)


def _feasibility(plan: Plan) -> FeasibilityRecord:
    ds = plan.double_support
    return FeasibilityRecord(
        step_length=_r(ds.step_length), hip_height=_r(ds.root_height), delta_ds=_r(ds.delta_ds),
        rear=_foothold(ds.rear), front=_foothold(ds.front), waist_position=_rs(ds.waist_xy),
        waist_yaw=_r(ds.waist_yaw), knee_rear_deg=_r(math.degrees(ds.knee_rear), 6),
        knee_front_deg=_r(math.degrees(ds.knee_front), 6),
        clearance={k: _r(v) for k, v in ds.clearance.items()},
        delta_ds_table=DeltaTableRecord(step_length=_rs(plan.delta_table.step_lengths),
                                        delta_ds=_rs(plan.delta_table.deltas)))


def plan_record(chosen: Chosen, robot: Robot, directory: Path, basename: str,
                inputs: dict[str, str]) -> PlanRecord:
    """The record of ``chosen.plan`` written to ``directory`` as ``basename``.* (the robot's
    files referred to relative to ``directory``); ``inputs`` the InputsRecord's fields; every
    parameter of the effective profile with its source, and the search when one ran."""
    plan = chosen.plan
    ob, box, margins = plan.obstacle, plan.box, plan.profile.margins
    config = robot.config
    return PlanRecord(
        format=FORMAT,
        robot=RobotRef(name=config.name, urdf=_relative(Path(config.urdf_path), directory),
                       config=_relative(Path(config.path), directory),
                       fingerprint=urdf_fingerprint(config.urdf_path)),
        joint_names=tuple(robot.joint_names), dt=_r(plan.motion.dt),
        duration=_r(plan.motion.duration),
        files=FilesRecord(pos=f"{basename}.pos", zmp=f"{basename}.zmp",
                          waist=f"{basename}.waist", timeseries=TIMESERIES),
        inputs=InputsRecord(**inputs),
        obstacle=ObstacleRecord(position=_rs(ob.position), yaw=_r(ob.yaw), height=ob.height,
                                width=ob.width, length=ob.length,
                                safety_margin=SafetyMargin(height=margins.height,
                                                           width=margins.width)),
        safety_box=SafetyBoxRecord(half_width_x=_r(box.half_width_x),
                                   half_length_y=_r(box.half_length_y), height=_r(box.height_z),
                                   crossing_lateral=_r(plan.crossing.lateral)),
        feasibility=_feasibility(plan), footsteps=_footsteps(plan), swings=_swings(plan),
        summary=summary_record(plan), parameters=_parameters(chosen),
        search=_search(chosen.search))


def _parameters(chosen: Chosen) -> dict[str, ParameterRecord]:
    sources = parameter_sources(chosen.given, chosen.searched, chosen.profile)
    return {name: ParameterRecord(value=tuple(p["value"]) if isinstance(p["value"], list)
                                  else p["value"], source=p["source"])
            for name, p in sources.items()}


def _search(result: SearchResult | None) -> SearchRecord | None:
    if result is None:
        return None
    return SearchRecord(trials=len(result.trials), objective=_r(result.best_objective),
                        best_trial=result.best_trial, budget=result.budget, seed=result.seed,
                        sampler=result.sampler)


def _relative(target: Path, start: Path) -> str:
    """``target`` relative to ``start`` where possible (another drive: absolute)."""
    try:
        return os.path.relpath(target.resolve(), start.resolve())
    except ValueError:
        return str(target.resolve())
