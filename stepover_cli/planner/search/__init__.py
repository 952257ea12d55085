"""Automatic choice of the step-over parameters (the paper's future work, section VI):
``space`` (the parameters and their bounds), ``optimise`` (the Optuna study), ``sources``
(where each parameter of the effective profile came from) and ``choose`` (planning with the
search). Optuna is imported only when a search runs."""
