"""Planning with the automatic parameter choice: the profile's own motion first; when it
breaks a bound and the profile allows a search, the search of optimise.py over the step-over
parameters, each trial a planned motion scored by the normalised margin of its worst
violation (planner/bounds.py), until a motion keeps every bound (Fig. 1's feedback, made
automatic as the paper's section VI proposes)."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

from ...config import Obstacle, Profile
from ...errors import InfeasibleError, SolverError
from ...robot import Robot
from ..adaptation import with_rules_spent
from ..pipeline import Plan, plan_motion
from ..robot_fit import fitted
from .space import STEP_OVER_SPACE, Dimension

if TYPE_CHECKING:
    from .optimise import SearchResult

UNSEARCHABLE = ("walking path", "start pose")
"""Refusals no step-over parameter can change: the obstacle's place, not the motion."""


@dataclass(frozen=True, eq=False)
class Chosen:
    """The plan; the profile given (its robot figures resolved) and the one the plan was
    asked for (the search's choice,
    else the one given); the search's record, or None; the warnings on the profile's figures
    against the robot's (planner/robot_fit.py). The plan's own profile is the effective one:
    the robot's figures, the adaptive motion's and the double support's choices made in it."""

    plan: Plan
    given: Profile
    searched: Profile
    search: SearchResult | None
    warnings: tuple[str, ...] = ()

    @property
    def profile(self) -> Profile:
        """The effective profile: planning with it reproduces the motion."""
        return self.plan.profile


def plan_choosing(robot: Robot, obstacle: Obstacle, profile: Profile,
                  progress: Callable[[float], None] | None = None) -> Chosen:
    """``plan_motion`` with ``profile`` fitted to the robot (planner/robot_fit.py); when it is
    refused for a bound a parameter can move and ``profile.search.budget`` > 0, the search,
    from ``profile`` with its tall and wide rules' values and the rules switched off
    (adaptation.py: with_rules_spent), so that a searched single support, waist turn or ZMP
    lead is planned as searched (plan.json: "searched") and not replaced by a rule's.
    InfeasibleError naming the profile's own refusal and the search's closest attempt when no
    trial keeps every bound."""
    profile, warnings = fitted(profile, robot, obstacle.height)
    try:
        return Chosen(plan_motion(robot, obstacle, profile), profile, profile, None, warnings)
    except InfeasibleError as exc:
        if profile.search.budget == 0 or exc.bound in UNSEARCHABLE:
            raise
        refused = exc
    from .optimise import search

    settings = profile.search
    start = with_rules_spent(replace(profile, feasibility=replace(
        profile.feasibility, motion_attempts=settings.attempts)), obstacle.height,
        obstacle.width)
    result = search(lambda candidate: _evaluate(robot, obstacle, candidate), start,
                    space_for(robot), settings.budget, settings.seed, settings.sampler,
                    "feasible", progress)
    if not result.feasible:
        raise InfeasibleError(
            f"{refused}; a search of {len(result.trials)} trials ({settings.sampler}, seed "
            f"{settings.seed}) found no motion inside every bound, the closest: "
            f"{result.best_payload}", bound=refused.bound, joint=refused.joint,
            margin=refused.margin)
    return Chosen(result.best_payload, profile, result.best_profile, result, warnings)


def space_for(robot: Robot) -> tuple[Dimension, ...]:
    """STEP_OVER_SPACE without the chest's turns the robot has no joint for (the waist yaw
    without a chest yaw, the chest pitch without a chest pitch: planner/robot_fit.py refuses
    them), nor the arms' swing without shoulder pitches."""
    moves = {("step_over", "waist_yaw"): robot.chest_joint("yaw") is not None,
             ("step_over", "chest_pitch"): robot.chest_joint("pitch") is not None,
             ("step_over", "arm_pitch_back"): bool(robot.shoulder_pitches)}
    return tuple(d for d in STEP_OVER_SPACE if moves.get(d.path, True))


def _evaluate(robot: Robot, obstacle: Obstacle, profile: Profile) -> tuple[float, object]:
    """A trial: (0, the plan) for a motion inside every bound; (the normalised margin of
    its worst violation, the reason) for a refused one; (-inf, the reason) when the
    refusal has no margin (no double support, a solver failure)."""
    try:
        return 0.0, plan_motion(robot, obstacle, profile)
    except InfeasibleError as exc:
        return (exc.margin if exc.margin is not None else -math.inf), str(exc)
    except SolverError as exc:
        return -math.inf, str(exc)
