"""The automatic parameter choice: a search over the step-over parameters.

The objective is the motion's worst normalised margin to every bound the planner guards
(>= 0 when every bound holds; larger is better), which the search maximises: Optuna's TPE
(Bergstra et al. 2011) over the whole space, or CMA-ES (Hansen 2016, the ``cmaes`` library)
around the start, the adaptive motion's own choice. Trial 0 is the start profile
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

import cmaes
import numpy as np
import optuna

from ...config.profile import Profile
from ...config.profile_yaml import degrees_reading_back
from ...errors import InputError
from .space import Choice, Dimension, Parameter, apply, value_of

Evaluate = Callable[[Profile], tuple[float, Any]]
"""A profile -> (objective, payload); a failed attempt gives (-inf, the reason)."""

CMA_SIGMA0 = 0.1
"""CMA-ES's initial step size, a fraction of each range (every range scaled to [0, 1], on
a log scale where the dimension is; Optuna's CMA-ES starts at 1/6 from the middle): a search
around the start rather than over the whole space (chosen)."""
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
    if sampler not in ("tpe", "cmaes"):
        raise ValueError(f"sampler {sampler!r}: 'tpe' or 'cmaes'")
    verbosity = optuna.logging.get_verbosity()
    optuna.logging.set_verbosity(optuna.logging.ERROR)
    try:
        starting = {d.name: _start_value(start, d) for d in space}
        proposer = (_Cma if sampler == "cmaes" else _Tpe)(space, starting, seed)
        trials, best = [], None
        for number in range(budget):
            trial, profile, objective, payload = _run(proposer, evaluate, start, space, number,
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


class _Tpe:
    """Optuna's multivariate TPE over the whole space, trial 0 enqueued at the start's
    values (those it can take: out-of-range numbers with a warning, silenced; a choice that
    is no option, or a field the start leaves unset, is left to the sampler)."""

    def __init__(self, space: tuple[Dimension, ...], starting: Mapping[str, Any], seed: int):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", optuna.exceptions.ExperimentalWarning)
            sampler = optuna.samplers.TPESampler(seed=seed, multivariate=True)
        self.study = optuna.create_study(direction="maximize", sampler=sampler)
        self.study.enqueue_trial({d.name: starting[d.name] for d in space
                                  if starting[d.name] is not None
                                  and (isinstance(d, Parameter) or starting[d.name] in d.options)})
        self.space = space

    def ask(self) -> tuple[Any, dict[Dimension, Any]]:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UserWarning)
            asked = self.study.ask()
            return asked, {d: _suggest(asked, d) for d in self.space}

    def tell(self, asked: Any, objective: float) -> None:
        self.study.tell(asked, objective)


class _Cma:
    """CMA-ES around the start: its mean the start's values, each range scaled to [0, 1]
    (a value outside its range clipped onto it, an unset one the range's middle), its step
    size CMA_SIGMA0 and its population the library's default, 4 + 3 ln n; each choice held
    at the start's option (CMA-ES samples numbers; a choice drawn at random would be noise
    to its ranking), the first option when the start's is none of them. Told a whole
    generation at a time, as the method wants."""

    def __init__(self, space: tuple[Dimension, ...], starting: Mapping[str, Any], seed: int):
        self.numbers = [d for d in space if isinstance(d, Parameter)]
        self.held = {d: starting[d.name] if starting[d.name] in d.options else d.options[0]
                     for d in space if isinstance(d, Choice)}
        mean = np.array([_unit(d, starting[d.name]) for d in self.numbers])
        bounds = np.tile([0.0, 1.0], (len(self.numbers), 1))
        self.cma = cmaes.CMA(mean=mean, sigma=CMA_SIGMA0, bounds=bounds, seed=seed)
        self.told: list[tuple[np.ndarray, float]] = []

    def ask(self) -> tuple[Any, dict[Dimension, Any]]:
        x = self.cma.ask()
        values = {d: _from_unit(d, u) for d, u in zip(self.numbers, x)}
        return x, {**values, **self.held}

    def tell(self, x: np.ndarray, objective: float) -> None:
        self.told.append((x, -objective))
        if len(self.told) == self.cma.population_size:
            self.cma.tell(self.told)
            self.told = []


def _unit(dimension: Parameter, value: float | None) -> float:
    """``value`` (the dimension's unit) on its range scaled to [0, 1] (log-scaled where the
    dimension is), clipped onto it; 0.5 when it is None."""
    if value is None:
        return 0.5
    low, high, v = dimension.low, dimension.high, min(max(float(value), dimension.low),
                                                      dimension.high)
    if dimension.log:
        low, high, v = math.log(low), math.log(high), math.log(v)
    return (v - low) / (high - low)


def _from_unit(dimension: Parameter, u: float) -> float:
    """The dimension's value (its unit) at ``u`` in [0, 1] of its (log-)range."""
    if dimension.log:
        return math.exp(math.log(dimension.low) + u * math.log(dimension.high / dimension.low))
    return dimension.low + u * (dimension.high - dimension.low)


def _start_value(start: Profile, dimension: Dimension) -> Any:
    """The start profile's value of ``dimension`` in its unit (what trial 0 records)."""
    value = value_of(start, dimension.path)
    if not (isinstance(dimension, Parameter) and dimension.unit == "deg"):
        return value
    try:
        return degrees_reading_back(value, dimension.name)
    except ValueError:
        return math.degrees(value)


def _run(proposer: _Tpe | _Cma, evaluate: Evaluate, start: Profile,
         space: tuple[Dimension, ...], number: int, starting: Mapping[str, Any]
         ) -> tuple[Trial, Profile, float, Any]:
    """Ask ``proposer`` for trial ``number``, evaluate it and tell it the objective.

    Trial 0 evaluates ``start`` itself and records its values (``starting``), which may lie
    outside the space."""
    asked, values = proposer.ask()
    if number == 0:
        values = {d: starting[d.name] for d in space}
    try:
        profile = start if number == 0 else apply(start, values)
        objective, payload = evaluate(profile)
    except InputError as exc:
        profile, objective, payload = start, -math.inf, str(exc)
    failed = not objective > -math.inf
    objective = -math.inf if failed else float(objective)
    proposer.tell(asked, FAILED_OBJECTIVE if failed else max(objective, FAILED_OBJECTIVE))
    trial = Trial(number=number, values={d.name: v for d, v in values.items()},
                  objective=objective, failure=str(payload) if failed else None)
    return trial, profile, objective, payload


def _suggest(trial: optuna.Trial, dimension: Dimension) -> Any:
    if isinstance(dimension, Choice):
        return trial.suggest_categorical(dimension.name, dimension.options)
    return trial.suggest_float(dimension.name, dimension.low, dimension.high, log=dimension.log)
