"""stepover: dynamically stepping over large obstacles with an HRP-2-class humanoid.

Implements Verrelst, Stasse, Yokoi and Vanderborght, "Dynamically Stepping Over Obstacles by
the Humanoid Robot HRP-2" (IEEE-RAS Humanoids 2006).
"""

from . import verify as _verify_package  # noqa: F401  (bound first: ``verify`` is the function)
from .api import PlanResult, plan, verify
from .api import plot as plot_motion
from .config import load_obstacle, load_profile, resolve_profile, resolve_robot
from .errors import InfeasibleError, InputError
from .motion.readers import read_motion

__all__ = ["InfeasibleError", "InputError", "PlanResult", "load_obstacle", "load_profile",
           "plan", "plot_motion", "read_motion", "resolve_profile", "resolve_robot", "verify"]
__version__ = "0.1.0"
