"""Planning with the parameter search: the profile's own motion first, the search only when
it breaks a bound a parameter can move, and a refusal that says what the search found."""

import dataclasses
import math

import pytest

from stepover_cli.config import Obstacle, resolve_profile
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.adaptation import for_obstacle
from stepover_cli.planner.pipeline import pinned
from stepover_cli.planner.search import optimise
from stepover_cli.planner.search.choose import plan_choosing, space_for
from stepover_cli.planner.search.optimise import SearchResult
from stepover_cli.planner.search.sources import parameter_sources
from stepover_cli.planner.search.space import STEP_OVER_SPACE, apply

PAPER_BOX = Obstacle(height=0.15, width=0.05, length=1.0, position=(0.8, 0.0))


def quick(budget: int):
    """The paper's profile with step-over steps of 0.8 s: its attempts turn a knee too fast
    (tests/planner/test_pipeline.py); the adaptive motion's rounds off (a 0.8 s swing has no
    time to share out, tests/planner/test_adaptation.py tests them); four double supports
    tried, and one in each trial."""
    paper = resolve_profile("paper")
    return dataclasses.replace(
        paper, step_over=dataclasses.replace(paper.step_over, single_support=0.8,
                                             adaptation_rounds=0),
        feasibility=dataclasses.replace(paper.feasibility, motion_attempts=4),
        search=dataclasses.replace(paper.search, budget=budget, attempts=1))


def test_a_motion_inside_every_bound_needs_no_search(hrp2):
    paper = resolve_profile("paper")
    chosen = plan_choosing(hrp2, PAPER_BOX, dataclasses.replace(
        paper, search=dataclasses.replace(paper.search, budget=5)))
    assert chosen.search is None and chosen.searched is chosen.given
    assert chosen.profile == pinned(chosen.given, chosen.plan.double_support)


def test_without_a_budget_the_profiles_refusal_stands(hrp2):
    with pytest.raises(InfeasibleError) as caught:
        plan_choosing(hrp2, PAPER_BOX, quick(0))
    assert "search" not in str(caught.value) and caught.value.bound == "joint speed"


def test_an_obstacle_off_the_path_is_not_searched(hrp2):
    aside = dataclasses.replace(PAPER_BOX, position=(0.8, 2.0))
    with pytest.raises(InfeasibleError) as caught:
        plan_choosing(hrp2, aside, quick(50))
    assert caught.value.bound == "walking path" and "search" not in str(caught.value)


def test_a_fruitless_search_says_so_and_keeps_the_profiles_reason(hrp2):
    with pytest.raises(InfeasibleError) as caught:
        plan_choosing(hrp2, PAPER_BOX, quick(2))
    message = str(caught.value)
    assert "a search of 2 trials (tpe, seed 0) found no motion inside every bound" in message
    assert message.startswith("no feasible double support") and "joint speed" in message


def test_the_search_starts_from_the_rules_values_with_the_rules_off(hrp2, monkeypatch):
    """An obstacle both tall and wide for the profile: the search starts from the tall and
    wide rules' single support, waist turn and lead with the rules switched off, so that a
    trial's own values are planned (plan.json: searched) instead of the rules'."""
    profile = quick(3)
    over = profile.step_over
    profile = dataclasses.replace(profile, step_over=dataclasses.replace(
        over, tall=dataclasses.replace(over.tall, height=0.15, single_support=0.8),
        wide=dataclasses.replace(over.wide, width=0.05)),
        feasibility=dataclasses.replace(profile.feasibility, motion_attempts=1))
    starts = []

    def search(evaluate, start, space, budget, seed, sampler, until, progress):
        starts.append(start)
        return SearchResult(start, -1.0, "refused", 0, (), seed, sampler, until, budget)

    monkeypatch.setattr(optimise, "search", search)
    with pytest.raises(InfeasibleError):
        plan_choosing(hrp2, PAPER_BOX, profile)
    (start,) = starts
    assert (start.step_over.tall.height, start.step_over.wide.width) == (None, None)
    assert (start.step_over.single_support, start.step_over.waist_yaw,
            start.step_over.zmp_lead) == (0.8, over.tall.waist_yaw, over.wide.zmp_lead)
    values = {"step_over.single_support": 2.1, "step_over.waist_yaw": 40.0,
              "step_over.zmp_lead[0]": 0.09}
    trial = apply(start, {d: values[d.name] for d in STEP_OVER_SPACE if d.name in values})
    effective = for_obstacle(trial, PAPER_BOX.height, PAPER_BOX.width)
    sources = parameter_sources(profile, trial, effective)
    assert sources["step_over.single_support"] == {"value": 2.1, "source": "searched"}
    assert sources["step_over.zmp_lead"] == {"value": [0.09, over.wide.zmp_lead[1]],
                                             "source": "searched"}
    assert effective.step_over.waist_yaw == pytest.approx(math.radians(40.0))


def test_the_space_leaves_out_the_turns_a_robot_has_no_joint_for(hrp2):
    names = {d.name for d in space_for(hrp2)}
    assert names == {d.name for d in STEP_OVER_SPACE}
    bare = dataclasses.replace(hrp2, chest={"yaw": hrp2.chest["yaw"]}, shoulder_pitches=())
    left_out = {d.name for d in STEP_OVER_SPACE} - {d.name for d in space_for(bare)}
    assert left_out == {"step_over.chest_pitch", "step_over.arm_pitch_back"}
    assert "step_over.waist_yaw" not in {d.name for d in space_for(
        dataclasses.replace(bare, chest={}))}
