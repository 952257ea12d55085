"""The parameter search on a cheap synthetic objective with a known feasible region, and once
on the real planner."""

import math
import os
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from stepover_cli.config import load_obstacle, load_profile
from stepover_cli.config.profile import Profile
from stepover_cli.errors import InfeasibleError, SolverError
from stepover_cli.planner.pipeline import pinned, plan_motion
from stepover_cli.planner.search.optimise import search
from stepover_cli.planner.search.space import STEP_OVER_SPACE, Choice, value_of

ROOT = Path(__file__).resolve().parents[3]
PAPER = load_profile(ROOT / "profiles" / "paper.yaml")
SAMPLERS = ("tpe", "cmaes")


def margin(profile: Profile) -> tuple[float, Profile]:
    """Feasible (>= 0) for a step-over single support of 1.9 s or more with the leading foot
    turned up by 25 deg at most: the worst of the two normalised margins."""
    over = profile.step_over
    return min((over.single_support - 1.9) / 1.5,
               (math.radians(25.0) - over.leading.omega1) / math.radians(40.0)), profile


def far_margin(profile: Profile) -> tuple[float, Profile]:
    """Feasible only near one point of the space: a search that keeps going for the budget."""
    over = profile.step_over
    return -abs(over.single_support - 2.2) - abs(over.double_support - 0.1), profile


def run(evaluate, sampler, seed, budget=25, until="budget", start=PAPER, progress=None):
    return search(evaluate, start, STEP_OVER_SPACE, budget, seed, sampler, until, progress)


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_the_same_seed_gives_the_same_trials_another_seed_others(sampler):
    first, again, other = run(far_margin, sampler, 7), run(far_margin, sampler, 7), \
        run(far_margin, sampler, 8)
    assert first.trials == again.trials and first.best_profile == again.best_profile
    assert [t.values for t in first.trials[1:]] != [t.values for t in other.trials[1:]]
    assert (first.seed, first.sampler) == (7, sampler)


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_the_start_profile_is_trial_zero(sampler):
    seen = []
    result = run(lambda p: (seen.append(p), far_margin(p))[1], sampler, 1, budget=3)
    assert seen[0] is PAPER
    assert result.trials[0].objective == pytest.approx(-0.7 - 0.06)
    zero = result.trials[0].values
    assert zero["step_over.single_support"] == 1.5 and zero["step_over.waist_yaw"] == 25.0
    assert zero["step_over.leading.time_factors[1]"] == 3.7


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_the_search_stops_at_the_first_motion_inside_every_bound(sampler):
    fractions = []
    result = run(margin, sampler, 3, budget=60, until="feasible", progress=fractions.append)
    objectives = [t.objective for t in result.trials]
    assert objectives[-1] >= 0 and all(o < 0 for o in objectives[:-1])
    assert result.feasible and result.best_trial == len(result.trials) - 1
    best = result.best_profile.step_over
    assert best.single_support >= 1.9 and best.leading.omega1 <= math.radians(25.0)
    assert fractions == sorted(fractions) and fractions[-1] == 1.0


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_until_budget_runs_every_trial_and_keeps_the_largest_margin(sampler):
    result = run(far_margin, sampler, 5, budget=30)
    objectives = [t.objective for t in result.trials]
    assert len(objectives) == 30
    assert result.best_objective == max(objectives) > objectives[0]
    assert result.best_payload is result.best_profile
    assert far_margin(result.best_profile)[0] == result.best_objective


@pytest.mark.parametrize("sampler", SAMPLERS)
def test_every_trial_keeps_inside_the_bounds_of_the_space(sampler):
    seen = []
    run(lambda p: (seen.append(p), far_margin(p))[1], sampler, 2, budget=30)
    for profile in seen[1:]:
        for d in STEP_OVER_SPACE:
            value = value_of(profile, d.path)
            if isinstance(d, Choice):
                assert value in d.options
            else:
                assert d.to_profile(d.low) <= value <= d.to_profile(d.high), d.name


def in_unit(d, value):
    """A dimension's profile value on its range scaled to [0, 1] (log-scaled where it is)."""
    here, low, high = (math.degrees(value) if d.unit == "deg" else value), d.low, d.high
    if d.log:
        here, low, high = math.log(here), math.log(low), math.log(high)
    return (here - low) / (high - low)


def test_cma_es_searches_around_the_start_and_holds_its_choices():
    seen = []
    run(lambda p: (seen.append(p), far_margin(p))[1], "cmaes", 4, budget=15)
    numbers = [d for d in STEP_OVER_SPACE if not isinstance(d, Choice)
               and value_of(PAPER, d.path) is not None
               and 0.0 <= in_unit(d, value_of(PAPER, d.path)) <= 1.0]
    assert len(numbers) > 20
    for profile in seen[1:]:
        for d in STEP_OVER_SPACE:
            if isinstance(d, Choice):
                assert value_of(profile, d.path) == value_of(PAPER, d.path), d.name
        # the first generation: each start value moved by N(0, 0.1) of its range
        moved = [in_unit(d, value_of(profile, d.path)) - in_unit(d, value_of(PAPER, d.path))
                 for d in numbers]
        assert max(map(abs, moved)) < 0.5 and 0.03 < math.sqrt(
            sum(m * m for m in moved) / len(moved)) < 0.2


def test_cma_es_climbs_from_the_start_towards_the_feasible_point():
    result = run(far_margin, "cmaes", 6, budget=120)
    objectives = [t.objective for t in result.trials]
    assert max(objectives[-14:]) > max(objectives[:15])
    assert result.best_objective > -0.1


def test_a_failed_attempt_keeps_its_reason_and_ranks_below_every_motion():
    def evaluate(profile):
        if profile.step_over.zmp_at_sole_centre:
            return -math.inf, "the CoM fit did not converge"
        return far_margin(profile)

    result = run(evaluate, "tpe", 4, budget=20)
    failed = [t for t in result.trials if t.objective == -math.inf]
    assert failed and all(t.failure == "the CoM fit did not converge" for t in failed)
    assert result.trials[0] in failed and result.best_objective > -math.inf
    assert not result.best_profile.step_over.zmp_at_sole_centre


def test_a_profile_the_loader_would_refuse_is_a_failed_trial_never_evaluated():
    """At 30 ms samples a double support needs 60 ms: the space's shorter ones are refused."""
    coarse = replace(PAPER, preview=replace(PAPER.preview, dt=0.03),
                     walking=replace(PAPER.walking, double_support=0.06),
                     step_over=replace(PAPER.step_over, double_support=0.06))
    seen = []
    result = run(lambda p: (seen.append(p), far_margin(p))[1], "tpe", 0, budget=40, start=coarse)
    refused = [t for t in result.trials if t.failure is not None]
    assert refused and all("step_over." in t.failure for t in refused)
    assert all(p.step_over.double_support >= 0.06 for p in seen)
    assert len(seen) + len(refused) == 40


def test_the_real_planner_takes_every_profile_the_search_makes(hrp2):
    """Two trials on the paper's obstacle: the paper profile plans; the sampled one plans or is
    infeasible with a reason (the planner accepts it as a profile)."""
    obstacle = load_obstacle(ROOT / "samples" / "paper-15x5.yaml").obstacle
    start = replace(PAPER, feasibility=replace(PAPER.feasibility, motion_attempts=1))

    def evaluate(profile):
        try:
            return 0.0, plan_motion(hrp2, obstacle, profile)
        except (InfeasibleError, SolverError) as exc:
            return -math.inf, str(exc)

    result = run(evaluate, "tpe", 0, budget=2, start=start)
    assert result.trials[0].objective == 0.0 and result.best_trial == 0
    plan = result.best_payload
    assert result.best_profile is start
    assert plan.profile == pinned(start, plan.double_support)
    assert len(result.trials) == 2 and result.trials[1].values != result.trials[0].values


SEARCH_IN_A_PROCESS = """
from stepover_cli.config import load_profile
from stepover_cli.planner.search.optimise import search
from stepover_cli.planner.search.space import STEP_OVER_SPACE
start = load_profile({profile!r})
def evaluate(profile):
    over = profile.step_over
    return (-abs(over.single_support - 2.2) - (0.0 if over.zmp_at_sole_centre else 0.1)
            - abs(over.hip_rise[0] - 0.08) - abs(over.zmp_lead[1] - 0.09)
            - abs(over.root_drop - 0.03) - abs(over.trailing.lift[2] - 0.8)), None
for sampler in ("tpe", "cmaes"):
    result = search(evaluate, start, STEP_OVER_SPACE, 15, 3, sampler, "budget", None)
    print([(t.values, t.objective) for t in result.trials])
"""


def test_the_same_seed_gives_the_same_trials_in_another_process():
    """Nothing depends on the process: not the clock, not Python's string hashing."""
    code = SEARCH_IN_A_PROCESS.format(profile=str(ROOT / "profiles" / "paper.yaml"))
    outputs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              check=True, cwd=ROOT, env={**os.environ, "PYTHONHASHSEED": seed}
                              ).stdout for seed in ("1", "2")]
    assert outputs[0] == outputs[1] and outputs[0].count("\n") == 2
    assert "step_over.hip_rise[1]" in outputs[0] and "step_over.trailing.lift[0]" in outputs[0]
