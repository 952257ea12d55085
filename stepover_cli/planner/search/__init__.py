"""Automatic choice of the step-over parameters (the paper's future work, section VI): the
search space over a Profile, the Optuna study and the record of where each parameter of the
effective profile came from."""

from .optimise import SearchResult, Trial, search
from .sources import parameter_sources
from .space import STEP_OVER_SPACE, Choice, Parameter, apply

__all__ = ["STEP_OVER_SPACE", "Choice", "Parameter", "SearchResult", "Trial", "apply",
           "parameter_sources", "search"]
