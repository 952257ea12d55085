"""Footsteps, their timing and the ZMP reference (paper sections III-A and IV).

The approach steps walk from the start pose at the normal timing, along a curve
(planner/approach.py) in strides of at most the normal step length, turning a foot by at most
walking.turn_max a step, so that the feet end side by side just before the obstacle, the rear
foot where the feasibility study put it; the step just before, the two step-over steps and the
step just after take the step-over timing; recovery steps end with the feet side by side. The
desired ZMP lies under the ankle on normal steps and in the middle of the sole on the
step-over-timed steps (section IV).

All positions are world-frame sole points beneath the ankles; yaw about z; times in s.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InfeasibleError
from ..robot.geometry import heading, rotate_xy
from .approach import centre_points, stride_count, stride_fractions
from .feasibility import DoubleSupport, Foothold

STEP_OVER_KINDS = ("pre", "over1", "over2", "post")
"""The steps that take the step-over timing."""
WHOLE_STRIDE = 1e-9
"""A distance within this fraction of a whole number of normal steps takes that number."""


@dataclass(frozen=True)
class Timing:
    """Single- and double-support durations of a step, s."""

    single_support: float
    double_support: float


@dataclass(frozen=True)
class Step:
    """One step: ``side``'s foot leaves ``start`` at ``t_start`` and lands on ``end`` at
    ``t_end`` while ``stance`` carries the robot; a double support of ``double_support`` s
    follows. ``kind``: approach, pre, over1, over2, post or recovery."""

    kind: str
    side: str
    start: Foothold
    end: Foothold
    stance: Foothold
    t_start: float
    t_end: float
    double_support: float


@dataclass(frozen=True)
class FootstepPlan:
    """The whole step sequence with the initial and final footholds and durations."""

    initial: dict[str, Foothold]
    steps: tuple[Step, ...]
    start_duration: float
    end_duration: float

    @property
    def duration(self) -> float:
        return self.steps[-1].t_end + self.end_duration

    @property
    def final(self) -> dict[str, Foothold]:
        feet = dict(self.initial)
        for step in self.steps:
            feet[step.side] = step.end
        return feet

    def step(self, kind: str) -> Step:
        return next(s for s in self.steps if s.kind == kind)


def other(side: str) -> str:
    return "left" if side == "right" else "right"


def _lateral(side: str) -> float:
    return 1.0 if side == "left" else -1.0


def _beside(foot: Foothold, side: str, step_width: float) -> Foothold:
    """The foothold of ``side`` side by side with ``foot`` (same yaw), ``step_width`` apart."""
    offset = (_lateral(side) - _lateral(foot.side)) * 0.5 * step_width
    x, y = foot.xy + rotate_xy(np.array([0.0, offset]), foot.yaw)
    return Foothold(side, float(x), float(y), foot.yaw)


def _placement(centre: np.ndarray, yaw: float, side: str, step_width: float) -> Foothold:
    """The foothold of ``side`` beside the point ``centre`` between the feet (world frame)."""
    x, y = centre + rotate_xy(np.array([0.0, _lateral(side) * 0.5 * step_width]), yaw)
    return Foothold(side, float(x), float(y), float(yaw))


def plan_footsteps(double_support: DoubleSupport, step_length: float, step_width: float,
                   turn_max: float, walking: Timing, step_over: Timing, start_duration: float,
                   end_duration: float, recovery_steps: int) -> FootstepPlan:
    """The step sequence from the start pose (feet at (0, +/- step_width / 2), yaw 0) over the
    obstacle and to the stop. The approach follows the curve of planner/approach.py from the
    start to the point midway between the feet before the obstacle, the feet along it, in
    strides of at most ``step_length`` (m) turning a foot by at most ``turn_max`` (rad) a
    step. Raises InfeasibleError when the obstacle is too close to the start."""
    rear, front = double_support.rear, double_support.front
    first = front.side
    pre_first = _beside(rear, first, step_width)
    goal = 0.5 * (rear.xy + pre_first.xy)
    if goal @ heading(rear.yaw) <= 0.0:
        raise InfeasibleError("the obstacle is too close to the start pose to step over it: "
                              "the rear foot would have to stand behind the start",
                              bound="start pose")
    strides = stride_count(goal, rear.yaw, step_length, turn_max, WHOLE_STRIDE)
    initial = {s: _placement(np.zeros(2), 0.0, s, step_width) for s in ("right", "left")}
    # Approach: leading feet at fractions k / strides of the way, the last two side by side
    # at the feasibility study's footholds.
    sides = [first if (strides - j) % 2 else rear.side for j in range(strides + 1)]
    centres, yaws = centre_points(goal, rear.yaw, stride_fractions(strides))
    targets = [_placement(c, yaw, s, step_width) for c, yaw, s in zip(centres, yaws, sides)]
    targets[-2:] = [pre_first, rear]
    kinds = ["approach"] * strides + ["pre"]
    moves = list(zip(kinds, targets))
    moves += [("over1", front), ("over2", _beside(front, rear.side, step_width))]
    direction = heading(front.yaw)
    centre = 0.5 * (front.xy + moves[-1][1].xy)
    for i in range(1, recovery_steps + 1):
        side = first if i % 2 else rear.side
        advance = min(i, max(recovery_steps - 1, 0)) * step_length
        kind = "post" if i == 1 else "recovery"
        moves.append((kind, _placement(centre + advance * direction, front.yaw, side,
                                       step_width)))
    return FootstepPlan(initial=initial, steps=_timed(initial, moves, walking, step_over,
                                                      start_duration),
                        start_duration=start_duration, end_duration=end_duration)


def _timed(initial: dict[str, Foothold], moves, walking: Timing, step_over: Timing,
           start: float) -> tuple[Step, ...]:
    feet = dict(initial)
    t = start
    steps = []
    for kind, target in moves:
        timing = step_over if kind in STEP_OVER_KINDS else walking
        side = target.side
        steps.append(Step(kind=kind, side=side, start=feet[side], end=target,
                          stance=feet[other(side)], t_start=t, t_end=t + timing.single_support,
                          double_support=timing.double_support))
        feet[side] = target
        t += timing.single_support + timing.double_support
    return tuple(steps)


def zmp_point(foot: Foothold, offset_x: float) -> np.ndarray:
    """The ZMP target on a foot: ``offset_x`` ahead of the ankle along the sole (world frame)."""
    return foot.xy + offset_x * heading(foot.yaw)


def zmp_reference(plan: FootstepPlan, times: np.ndarray, sole_centre_x: float,
                  centre_on_step_over: bool, zmp_shift: float,
                  lead: tuple[float, float] = (0.0, 0.0)) -> np.ndarray:
    """Desired ZMP (N, 2), world frame: on the stance foot during single support, moving
    linearly between feet during double support; from and back to midway between the feet at
    the start and the end, shifting over ``zmp_shift`` s (at most half the standing time; the
    standing time before it should be at least the preview window, so that the robot starts
    from rest). ``lead`` (m): how far the ZMP of over1 goes forward along its stance (rear)
    foot and that of over2 back along its stance (front) foot, from where it would be: the
    preview-controlled CoM, and the hip with it, then comes nearer to the foot landing
    beyond the obstacle and stays nearer to the one lifting off behind it."""
    offset = {s.kind: (sole_centre_x if centre_on_step_over and s.kind in STEP_OVER_KINDS
                       else 0.0) for s in plan.steps}
    offset["over1"] += lead[0]
    offset["over2"] -= lead[1]
    points = [zmp_point(s.stance, offset[s.kind]) for s in plan.steps]
    start_mid = 0.5 * (plan.initial["right"].xy + plan.initial["left"].xy)
    final = plan.final
    end_mid = 0.5 * (final["right"].xy + final["left"].xy)
    last = plan.steps[-1]
    knots_t = [0.0, plan.start_duration - min(zmp_shift, 0.5 * plan.start_duration)]
    knots_p = [start_mid, start_mid]
    for step, point in zip(plan.steps, points):
        knots_t += [step.t_start, step.t_end]
        knots_p += [point, point]
    knots_t += [last.t_end + min(zmp_shift, 0.5 * plan.end_duration), plan.duration]
    knots_p += [end_mid, end_mid]
    knots_t = np.array(knots_t)
    knots_p = np.array(knots_p)
    return np.column_stack([np.interp(times, knots_t, knots_p[:, i]) for i in range(2)])
