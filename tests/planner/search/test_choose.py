"""Planning with the parameter search: the profile's own motion first, the search only when
it breaks a bound a parameter can move, and a refusal that says what the search found."""

import dataclasses

import pytest

from stepover_cli.config import Obstacle, resolve_profile
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.pipeline import pinned
from stepover_cli.planner.search.choose import plan_choosing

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
