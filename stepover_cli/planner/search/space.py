"""The search space of the automatic parameter choice: the step-over parameters of a Profile.

The paper tunes these by hand ("fine tuning of several parameters", section IV) and names
their automatic selection as future work (section VI). A Parameter is one number of the
profile (a path of attribute names, an integer picking an element of a tuple) with the
range the search may take it in; a Choice one of a few values. Angles are searched in
degrees and converted to radians as the profile loader converts a ``_deg`` field, so a
searched profile written back as YAML reads back bit for bit (config/profile_yaml.py).

What the space leaves out is as deliberate as what it holds: the robot's limits (joint
ranges, speeds, efforts, q_min; robot.yaml and the URDF, never in a profile), the safety
margins (``margins``), the verification bounds (``verify``), the preview controller, normal
walking and the longest step allowed (``feasibility.step_length_max``) are never searched.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ...config.profile import Profile, check_consistent

Path = tuple[str | int, ...]


@dataclass(frozen=True)
class Parameter:
    """A number of the profile searched in [low, high] (``unit``; on a log scale when
    ``log``); ``doc`` says what it is and where its range comes from."""

    path: Path
    low: float
    high: float
    log: bool
    unit: str
    doc: str

    @property
    def name(self) -> str:
        return dotted(self.path)

    def to_profile(self, value: float) -> float:
        """The profile's value (SI units, radians) of a searched ``value`` (``unit``)."""
        return math.radians(value) if self.unit == "deg" else float(value)


@dataclass(frozen=True)
class Choice:
    """A profile field searched over the values ``options``."""

    path: Path
    options: tuple[Any, ...]
    doc: str

    @property
    def name(self) -> str:
        return dotted(self.path)

    def to_profile(self, value: Any) -> Any:
        return value


Dimension = Parameter | Choice


def dotted(path: Path) -> str:
    """``("step_over", "leading", "time_factors", 0)`` -> ``step_over.leading.time_factors[0]``."""
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else part)
    return text


def _time_factors(leg: str, paper: tuple[float, ...]) -> tuple[Parameter, ...]:
    parts = ("lift-off to P1", "P1 to the cap", "the cap to P2", "P2 to touch-down")
    return tuple(Parameter(
        ("step_over", leg, "time_factors", i), 0.5, 6.0, True, "1",
        f"{leg} swing, relative duration of {part} (eq. 7 knots; paper {paper[i]:g}; range "
        "chosen: 0.5-6 keeps every part of a 1 s swing at least 5 samples long)")
        for i, part in enumerate(parts))


STEP_OVER_SPACE: tuple[Dimension, ...] = (
    Parameter(("step_over", "single_support"), 1.0, 2.5, False, "s",
              "single support of the step-over steps (paper 1.5 s, section IV; range chosen: "
              "from above the 0.78 s of a normal step to 2.5 s, past which the paper warns the "
              "motion turns static and the knee overstretches)"),
    Parameter(("step_over", "double_support"), 0.02, 0.2, True, "s",
              "double support over the obstacle (paper 0.04 s, section IV; range chosen: from "
              "the normal steps' 0.02 s to 0.2 s: the dynamic method's point is a short one, "
              "section III-A)"),
    *_time_factors("leading", (2.0, 3.7, 1.0, 3.0)),
    *_time_factors("trailing", (3.0, 2.7, 1.0, 3.0)),
    Parameter(("step_over", "leading", "omega1"), 0.0, 40.0, False, "deg",
              "leading foot rotation at P1, toe up (eq. 6; profile 20 deg; range chosen)"),
    Parameter(("step_over", "leading", "omega2"), -10.0, 30.0, False, "deg",
              "leading foot rotation at P2 (eq. 6; profile 10 deg; range chosen)"),
    Parameter(("step_over", "trailing", "omega1"), -40.0, 0.0, False, "deg",
              "trailing foot rotation at P1, toe down (eq. 6; profile -20 deg; range chosen)"),
    Parameter(("step_over", "trailing", "omega2"), -20.0, 20.0, False, "deg",
              "trailing foot rotation at P2 (eq. 6; profile 0 deg; range chosen)"),
    Parameter(("step_over", "swing_cap_above_box"), 0.0, 0.10, False, "m",
              "swing cap above the safety box top and P1, P2 (profile 0.04 m; range chosen: "
              "the box already holds the 3 cm margin S_h)"),
    Parameter(("feasibility", "root_height_span"), 0.02, 0.20, False, "m",
              "how far below its walking height the double support may lower the root (hip) "
              "(section III-A; 0.095 m = HRP-2's generator's CoM 0.75 to 0.655 m; range "
              "chosen: the search still keeps q_min and every leg joint range)"),
    Parameter(("feasibility", "step_length"), 0.25, 0.60, False, "m",
              "the double support's step X_aDS itself, pinned (section III-A searches it from "
              "the shortest step up; range chosen: HRP-2's shortest step over a 0.02 m box with "
              "its margins is 0.32 m, its longest the profile's step_length_max 0.60 m; a step "
              "shorter than the obstacle needs is refused, a failed trial)"),
    Choice(("feasibility", "step_length_increments"), (10, 20, 40),
           "steps of the step-length grid of the double-support search (section III-A; HRP-2's "
           "generator 10): a finer grid offers double supports between the coarse ones"),
    Choice(("feasibility", "root_height_increments"), (10, 20, 40),
           "steps of the root-height grid of the double-support search (section III-A; HRP-2's "
           "generator 10)"),
    Parameter(("step_over", "waist_yaw"), 0.0, 45.0, False, "deg",
              "waist yaw over the obstacle, the chest turning back by as much (paper 25 deg, "
              "section III-B; 45 deg: HRP-2's chest yaw range, CHEST_JOINT0 +-45 deg)"),
    Parameter(("step_over", "chest_pitch"), 0.0, 20.0, False, "deg",
              "chest pitch forward during the step-over, which carries the upper body's CoM "
              "towards the landing foot like the arms' swing back (profile 0 deg; range "
              "chosen: under half of HRP-2's 45 deg forward range, CHEST_JOINT1 -10 to 45 deg, "
              "which keeps the head and arms clear of the front leg)"),
    Parameter(("step_over", "arm_pitch_back"), 0.0, 45.0, False, "deg",
              "shoulder pitch added backwards during the step-over (Fig. 5; profile 30 deg; "
              "45 deg: the half-sitting 15 deg to the shoulder's 60 deg limit, ARM_JOINT0)"),
    Choice(("step_over", "zmp_at_sole_centre"), (True, False),
           "ZMP reference at the middle of the sole (section IV, against the knee "
           "overstretch) or beneath the ankle"),
    Parameter(("step_over", "root_drop"), 0.0, 0.08, False, "m",
              "hip lowering: how far the root goes below Z_hDS through the step-over steps "
              "(section IV: the hip low through the landing; profile 0, the adaptive motion's "
              "eq. (H) adds to it; range chosen: 0.08 m, most of HRP-2's generator's 0.095 m "
              "root-height span again, past which the knees fold beyond their range)"),
    Parameter(("step_over", "zmp_lead", 0), 0.0, 0.11, False, "m",
              "ZMP placement: lead forward along the rear foot while the first leg swings "
              "(profile 0, wide obstacles 0.06 m; 0.11 m: with the reference at the sole's "
              "middle, HRP-2's sole, 0.14 m ankle to tip, keeps the led ZMP 1 cm, verify's "
              "zmp_margin_min, inside its toe)"),
    Parameter(("step_over", "zmp_lead", 1), 0.0, 0.11, False, "m",
              "ZMP placement: lead back along the front foot while the second leg swings "
              "(profile 0, wide obstacles 0.08 m; 0.11 m: with the reference at the sole's "
              "middle, 0.02 m ahead of HRP-2's ankle, 0.10 m ankle to heel, keeps it 1 cm "
              "inside the heel; beneath the ankle a lead past 0.10 m is refused, a failed "
              "trial)"),
    Parameter(("step_over", "hip_rise", 0), 0.0, 0.12, False, "m",
              "hip lead through the second step: the root's rise above Z_hDS in the second "
              "step-over step (profile 0, the paper's hip; range chosen: 0.12 m takes the root "
              "from the lowest double support of HRP-2's generator, 0.095 m below walking, "
              "with a few cm of drop, back to the walking height)"),
    Parameter(("step_over", "hip_rise", 1), 0.1, 0.9, False, "1",
              "where in the second step-over step the rising root peaks (profile 0.5; the "
              "profile wants a fraction strictly inside the step; range chosen: each side of "
              "the peak at least a tenth of the step)"),
    Parameter(("step_over", "trailing", "lift", 0), 0.1, 0.9, False, "1",
              "the second leg's lift point (planner/foot_splines.py: lift_point): its time "
              "as a fraction of lift-off to P1 (profile none, the adaptive motion's "
              "step_over.lift_point 0.3; range chosen: at least a tenth of that part from "
              "either end, as the spline needs distinct knots)"),
    Parameter(("step_over", "trailing", "lift", 1), 0.0, 0.10, False, "m",
              "the second leg's lift point: how far behind its lift-off point the foot "
              "rises (adaptive motion 0.06 m; range chosen: 0.10 m, under half of HRP-2's "
              "0.23 m normal step, the rear foot's room behind the obstacle)"),
    Parameter(("step_over", "trailing", "lift", 2), 0.0, 1.0, False, "1",
              "the second leg's lift point: its height as a fraction of Z_P1 (0: none, the "
              "paper's data sets; adaptive motion 0.54; 1: as high as P1 itself)"),
)
"""Every step-over parameter the issue lists that a profile holds, the double support's step
among them (its root height follows from the search of section III-A at that step), the hip
lowering and lead, the ZMP placement and the second leg's lift point. A searched value
wins over the tall and wide rules of planner/adaptation.py (choose.py: their values are the
start's, the rules switched off); the adaptive motion's rounds still build on it (the root
drop of eq. (H) is added to the searched one; a searched lift point is kept)."""


def value_of(profile: Any, path: Path) -> Any:
    """The field (or tuple element) of ``profile`` at ``path``."""
    for part in path:
        profile = profile[part] if isinstance(part, int) else getattr(profile, part)
    return profile


def _replaced(settings: Any, path: Path, value: Any) -> Any:
    head, rest = path[0], path[1:]
    if isinstance(head, int):
        items = list(settings)
        items[head] = _replaced(items[head], rest, value) if rest else value
        return tuple(items)
    inner = _replaced(getattr(settings, head), rest, value) if rest else value
    return dataclasses.replace(settings, **{head: inner})


def apply(profile: Profile, values: Mapping[Dimension, Any]) -> Profile:
    """``profile`` with each dimension's field set to its value (given in the dimension's
    unit); InputError when the fields no longer agree (check_consistent)."""
    for dimension, value in values.items():
        profile = _replaced(profile, dimension.path, dimension.to_profile(value))
    check_consistent(profile, profile.source)
    return profile
