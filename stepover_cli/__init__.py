"""stepover: dynamically stepping over large obstacles with an HRP-2-class humanoid.

Implements Verrelst, Stasse, Yokoi and Vanderborght, "Dynamically Stepping Over Obstacles by
the Humanoid Robot HRP-2" (IEEE-RAS Humanoids 2006).

    from stepover_cli import plan, verify
    result = plan("paper-15x5", output="motion/")
    report = verify("motion/")

The names below are imported on first use, so ``import stepover_cli`` (and the command line's
start-up) does not pay for the planner, Pinocchio or PyBullet.
"""

from __future__ import annotations

from importlib import import_module

_EXPORTS = {
    "PlanResult": ".api", "plan": ".api", "verify": ".api", "plot_motion": ".api",
    "load_obstacle": ".config", "load_profile": ".config", "resolve_profile": ".config",
    "resolve_robot": ".config", "resolve_obstacle": ".config",
    "StepoverError": ".errors", "InputError": ".errors", "InfeasibleError": ".errors",
    "SolverError": ".errors", "read_motion": ".motion.readers",
}
_RENAMED = {"plot_motion": "plot"}

__all__ = sorted(_EXPORTS)
__version__ = "0.1.0"


def __getattr__(name: str):
    """Import an exported name from its module on first use."""
    if name not in _EXPORTS:
        raise AttributeError(f"module 'stepover_cli' has no attribute {name!r}")
    value = getattr(import_module(_EXPORTS[name], __name__), _RENAMED.get(name, name))
    globals()[name] = value
    return value
