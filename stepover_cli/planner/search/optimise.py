"""The automatic parameter choice: an Optuna study over the step-over parameters.

The objective is the motion's worst normalised margin to every bound the planner guards
(>= 0 when every bound holds; larger is better), which the study maximises: TPE (Bergstra
et al. 2011) or CMA-ES (Hansen 2016, through ``cmaes``). Trial 0 is the start profile
itself; the search stops at the first trial inside every bound (``until="feasible"``) or
runs the whole budget for the largest margin (``until="budget"``).

Deterministic: the sampler is seeded, trials run one after the other and nothing depends on
the clock, so the same start, space, budget and seed give the same trials and result.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any, Literal

import optuna

from ...config.profile import Profile
from ...config.profile_yaml import degrees_reading_back
from ...errors import InputError
from .space import Choice, Dimension, Parameter, apply, value_of

Evaluate = Callable[[Profile], tuple[float, Any]]
"""A profile -> (objective, payload); a failed attempt gives (-inf, the reason)."""

FAILED_OBJECTIVE = -1.0e3
"""What the sampler is told of a failed attempt (no motion, or a NaN objective): below
every motion's margin, yet finite (both samplers rank trials; CMA-ES needs finite values)."""


@dataclass(frozen=True)
class Trial:
    """One attempt: its number (0 = the start profile), the searched values (each in its
    dimension's unit, by name), the objective and, for a failed attempt, the reason."""

    number: int
    values: Mapping[str, Any]
    objective: float
    failure: str | None


@dataclass(frozen=True)
class SearchResult:
    """The best trial's profile, objective and payload, every trial run, and how."""

    best_profile: Profile
    best_objective: float
    best_payload: Any
    best_trial: int
    trials: tuple[Trial, ...]
    seed: int
    sampler: str
    until: str
    budget: int

    @property
    def feasible(self) -> bool:
        """Whether the best motion keeps every bound."""
        return self.best_objective >= 0.0


def search(evaluate: Evaluate, start: Profile, space: tuple[Dimension, ...], budget: int,
           seed: int, sampler: Literal["tpe", "cmaes"], until: Literal["feasible", "budget"],
           progress: Callable[[float], None] | None) -> SearchResult:
    """At most ``budget`` trials (trial 0 = ``start``) of ``evaluate`` on profiles of
    ``space``; the best has the largest objective (the first of equals). ``progress`` gets
    the fraction of the budget done after every trial, and 1 at the end."""
    if budget < 1:
        raise ValueError(f"a search needs a budget of at least one trial, got {budget}")
    if until not in ("feasible", "budget"):
        raise ValueError(f"until {until!r}: 'feasible' or 'budget'")
    verbosity = optuna.logging.get_verbosity()
    optuna.logging.set_verbosity(optuna.logging.ERROR)
    try:
        study = optuna.create_study(direction="maximize", sampler=_sampler(sampler, seed))
        starting = {d.name: _start_value(start, d) for d in space}
        study.enqueue_trial({name: value for (name, value), d in zip(starting.items(), space)
                             if value is not None
                             and (isinstance(d, Parameter) or value in d.options)})
        trials, best = [], None
        for number in range(budget):
            trial, profile, objective, payload = _run(study, evaluate, start, space, number,
                                                      starting)
            trials.append(trial)
            if best is None or objective > best[1]:
                best = (profile, objective, payload, number)
            if progress is not None:
                progress((number + 1) / budget)
            if until == "feasible" and objective >= 0.0:
                break
    finally:
        optuna.logging.set_verbosity(verbosity)
    if progress is not None:
        progress(1.0)
    profile, objective, payload, number = best
    return SearchResult(best_profile=profile, best_objective=objective, best_payload=payload,
                        best_trial=number, trials=tuple(trials), seed=seed, sampler=sampler,
                        until=until, budget=budget)


def _sampler(name: str, seed: int) -> optuna.samplers.BaseSampler:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
        if name == "tpe":
            return optuna.samplers.TPESampler(seed=seed, multivariate=True)
        if name == "cmaes":
            return optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False)
    raise ValueError(f"sampler {name!r}: 'tpe' or 'cmaes'")


def _start_value(start: Profile, dimension: Dimension) -> Any:
    """The start profile's value of ``dimension`` in its unit (what trial 0 records)."""
    value = value_of(start, dimension.path)
    if not (isinstance(dimension, Parameter) and dimension.unit == "deg"):
        return value
    try:
        return degrees_reading_back(value, dimension.name)
    except ValueError:
        return math.degrees(value)


def _run(study: optuna.Study, evaluate: Evaluate, start: Profile, space: tuple[Dimension, ...],
         number: int, starting: Mapping[str, Any]) -> tuple[Trial, Profile, float, Any]:
    """Ask the study for trial ``number``, evaluate it and tell the study its objective.

    Trial 0 evaluates ``start`` itself and records its values (``starting``), which may lie
    outside the space: the study was given those it can take (out-of-range numbers with a
    warning, silenced; a choice that is no option, or a field the start leaves unset, is
    left to the sampler)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)
        asked = study.ask()
        values = {d: _suggest(asked, d) for d in space}
    if number == 0:
        values = {d: starting[d.name] for d in space}
    try:
        profile = start if number == 0 else apply(start, values)
        objective, payload = evaluate(profile)
    except InputError as exc:
        profile, objective, payload = start, -math.inf, str(exc)
    failed = not objective > -math.inf
    objective = -math.inf if failed else float(objective)
    study.tell(asked, FAILED_OBJECTIVE if failed else max(objective, FAILED_OBJECTIVE))
    trial = Trial(number=number, values={d.name: v for d, v in values.items()},
                  objective=objective, failure=str(payload) if failed else None)
    return trial, profile, objective, payload


def _suggest(trial: optuna.Trial, dimension: Dimension) -> Any:
    if isinstance(dimension, Choice):
        return trial.suggest_categorical(dimension.name, dimension.options)
    return trial.suggest_float(dimension.name, dimension.low, dimension.high, log=dimension.log)
