"""Planner profiles: timings, margins, preview settings and verification thresholds.

Defaults are the paper's values (Verrelst et al. 2006) or those of HRP-2's pattern generator
(shared reference sheet); ``profiles/paper.yaml`` spells every one of them out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Literal

from ..errors import InputError
from .schema import from_mapping, spec
from .yaml_input import read_yaml

MAX_LENGTH = 10.0
"""m: no length of a humanoid's motion is longer (every length a profile sets is bounded)."""
MAX_DURATION = 60.0
"""s: no phase of a step-over motion is longer (bounds the samples a profile can ask for)."""
MAX_SIM_RATE = 20_000.0
"""Hz: the finest simulation step of `stepover verify` (the convergence reference is 2 kHz)."""
MAX_SEARCH_BUDGET = 1000
"""Trials of one parameter search at most."""
MAX_PREVIEW_SAMPLES = 10_000
"""The longest preview window, in samples (jrl-walkgen's HRP-2 window is 320)."""


def length(default: float) -> float:
    """A positive length (m) of at most MAX_LENGTH."""
    return spec(default, check="positive", maximum=MAX_LENGTH,
                doc=f"a positive length in metres, at most {MAX_LENGTH:g}")


def duration(default: float) -> float:
    """A positive duration (s) of at most MAX_DURATION."""
    return spec(default, check="positive", maximum=MAX_DURATION,
                doc=f"a positive duration in seconds, at most {MAX_DURATION:g}")


@dataclass(frozen=True)
class PreviewSettings:
    """Cart-table preview control (section II): z_c, T, preview window, LQ weights."""

    com_height: float | None = spec(0.814, check="positive", maximum=MAX_LENGTH,
                                    doc="a positive length in metres, or null: the robot's "
                                    "CoM height at half-sitting")
    dt: float = duration(0.005)
    preview_time: float = duration(1.6)
    q_error: float = spec(1.0, check="positive", doc="a positive weight")
    r_input: float = spec(1.0e-9, check="positive", doc="a positive weight")
    second_stage: bool = spec(True)
    second_stage_passes: int = spec(2, minimum=1, maximum=10)


@dataclass(frozen=True)
class Margins:
    """Safety margins around the obstacle (S_h, S_w of section III-A) and between the legs
    (the smallest distance between the right leg's soles, shank outlines and thigh and the
    left's, planner/leg_clearance.py)."""

    height: float = spec(0.03, check="non_negative", doc="a length >= 0 in metres")
    width: float = spec(0.03, check="non_negative", doc="a length >= 0 in metres")
    leg_clearance: float = spec(0.02, check="non_negative", doc="a length >= 0 in metres")


@dataclass(frozen=True)
class WalkingSettings:
    """Normal steps (section IV: 0.78 s single and 0.02 s double support, 0.23 m steps)."""

    step_length: float = length(0.23)
    step_width: float | None = spec(0.19, check="positive", maximum=MAX_LENGTH,
                                    doc="a positive length in metres, or null: the robot's "
                                    "stance width at half-sitting")
    single_support: float = duration(0.78)
    double_support: float = duration(0.02)
    step_height: float = length(0.05)
    start_duration: float = duration(2.3)
    end_duration: float = duration(2.0)
    recovery_steps: int = spec(2, maximum=20, doc="0, or a number of steps from 2 to 20")
    first_leg: Literal["right", "left", "auto"] = spec("auto")
    turn_max: float = spec(15.0, check="positive", deg=True,
                           doc="a positive angle in degrees")
    zmp_shift: float = duration(0.6)


@dataclass(frozen=True)
class LegSwingSettings:
    """One leg's step-over swing (section III-B): the foot rotations omega_1 at P1 and
    omega_2 at P2 of eq. (6) (the paper's sign: toe up positive) and the relative durations
    of lift-off -> P1, P1 -> cap, cap -> P2 and P2 -> touch-down; and its lift point, an
    extra point of data sets (7a)-(7b) on [t0, t1] (planner/foot_splines.py: lift_point):
    (fraction of [t0, t1], metres behind the lift-off point, height as a fraction of Z_P1),
    none when the height is 0 (the paper's data sets). A field a profile leaves out keeps the
    paper's value for that leg."""

    time_factors: tuple[float, float, float, float] = spec(check="positive",
                                                           doc="four positive numbers")
    omega1: float = spec(deg=True, doc="an angle in degrees")
    omega2: float = spec(deg=True, doc="an angle in degrees")
    lift: tuple[float, float, float] = spec((0.0, 0.0, 0.0), check="non_negative",
                                            doc="three numbers >= 0")


def _leg_swing(time_factors: tuple[float, float, float, float], omega1_deg: float,
               omega2_deg: float):
    values = LegSwingSettings(time_factors, math.radians(omega1_deg), math.radians(omega2_deg))
    return field(default_factory=lambda: values)


@dataclass(frozen=True)
class TallObstacleSettings:
    """The step-over of an obstacle at least ``height`` high (O_h; null: none is): its
    step-over steps (and those just before and after) last ``single_support`` and the waist
    turns by ``waist_yaw`` over it, in place of the step-over's own (planner/adaptation.py:
    for_obstacle)."""

    height: float | None = spec(0.18, check="positive", maximum=MAX_LENGTH,
                                doc="null, or a positive length in metres")
    single_support: float = duration(1.8)
    waist_yaw: float = spec(35.0, deg=True, doc="an angle in degrees")


@dataclass(frozen=True)
class TowerSettings:
    """The step-over of an obstacle higher than ``blend_from`` (O_h; ``height`` null: none
    is): each value below goes linearly from the profile's own (after the tall and wide
    rules) at ``blend_from`` to this one at ``height``, and is held beyond it
    (planner/adaptation.py: for_obstacle). The defaults are a 0.25 m x 0.05 m step-over of
    HRP-2 that the parameter search found and verify passes (profiles/paper.yaml)."""

    height: float | None = spec(0.25, check="positive", maximum=MAX_LENGTH,
                                doc="null, or a positive length in metres")
    blend_from: float = length(0.20)
    single_support: float = duration(1.984613)
    double_support: float = duration(0.05065)
    leading: LegSwingSettings = field(default_factory=lambda: LegSwingSettings(
        (3.12162, 4.81604, 1.14841, 4.72981), math.radians(20.11624),
        math.radians(9.316862)))
    trailing: LegSwingSettings = field(default_factory=lambda: LegSwingSettings(
        (3.00921, 1.47252, 0.709695, 2.78945), math.radians(-18.592513),
        math.radians(-10.223714), (0.569904, 0.054139, 0.813492)))
    swing_cap_above_box: float = spec(0.048792, check="non_negative", maximum=MAX_LENGTH,
                                      doc="a length >= 0 in metres")
    waist_yaw: float = spec(39.197626, deg=True, doc="an angle in degrees")
    chest_pitch: float = spec(5.296177, deg=True, doc="an angle in degrees")
    arm_pitch_back: float = spec(36.081535, deg=True, doc="an angle in degrees")
    root_drop: float = spec(0.036804, check="non_negative", maximum=MAX_LENGTH,
                            doc="a length >= 0 in metres")
    zmp_lead: tuple[float, float] = spec((0.100956, 0.086997), check="non_negative",
                                         maximum=MAX_LENGTH, doc="two lengths >= 0 in metres")
    hip_rise: tuple[float, float] = spec((0.075882, 0.302347), check="non_negative",
                                         maximum=MAX_LENGTH,
                                         doc="a rise >= 0 in metres and a fraction")
    root_height_span: float = length(0.151915)
    step_length_extra: float = spec(0.200902, check="non_negative", maximum=MAX_LENGTH,
                                    doc="a length >= 0 in metres")

    def blends(self, obstacle_height: float) -> bool:
        """Whether an obstacle ``obstacle_height`` (m) high takes the blend."""
        return self.height is not None and obstacle_height > self.blend_from


@dataclass(frozen=True)
class WideObstacleSettings:
    """The step-over of an obstacle at least ``width`` wide (O_w; null: none is): its
    ZMP led by ``zmp_lead`` in place of the step-over's own (planner/adaptation.py:
    for_obstacle)."""

    width: float | None = spec(0.15, check="positive", maximum=MAX_LENGTH,
                               doc="null, or a positive length in metres")
    zmp_lead: tuple[float, float] = spec((0.06, 0.08), check="non_negative",
                                         maximum=MAX_LENGTH, doc="two lengths >= 0 in metres")


@dataclass(frozen=True)
class StepOverSettings:
    """The step-over steps (sections III-B and IV)."""

    single_support: float = duration(1.5)
    double_support: float = duration(0.04)
    leading: LegSwingSettings = _leg_swing((2.0, 3.7, 1.0, 3.0), 20.0, 10.0)
    trailing: LegSwingSettings = _leg_swing((3.0, 2.7, 1.0, 3.0), -20.0, 0.0)
    swing_cap_above_box: float = spec(0.04, check="non_negative", doc="a length >= 0 in metres")
    touchdown_points: int = spec(5, minimum=4, maximum=50)
    cap_points: int = spec(4, minimum=1, maximum=50)
    zmp_at_sole_centre: bool = spec(True)
    waist_yaw: float = spec(25.0, deg=True, doc="an angle in degrees")
    chest_pitch: float = spec(0.0, deg=True, doc="an angle in degrees")
    arm_motion: bool = spec(True)
    arm_pitch_back: float = spec(30.0, deg=True, doc="an angle in degrees")
    record_without_arms: bool = spec(False)
    root_drop: float = spec(0.0, check="non_negative", maximum=MAX_LENGTH,
                            doc="a length >= 0 in metres")
    adapt_rotations: bool = spec(True)
    sole_lift: float = spec(0.5, check="fraction", doc="a fraction from 0 to 1")
    adaptation_rounds: int = spec(4, maximum=20, doc="a number of rounds from 0 to 20")
    lift_point: tuple[float, float, float] = spec((0.3, 0.06, 0.54), check="non_negative",
                                                  doc="three numbers >= 0")
    tall: TallObstacleSettings = field(default_factory=TallObstacleSettings)
    zmp_lead: tuple[float, float] = spec((0.0, 0.0), check="non_negative", maximum=MAX_LENGTH,
                                         doc="two lengths >= 0 in metres")
    wide: WideObstacleSettings = field(default_factory=WideObstacleSettings)
    hip_rise: tuple[float, float] = spec((0.0, 0.5), check="non_negative", maximum=MAX_LENGTH,
                                         doc="a rise >= 0 in metres and a fraction")
    towering: TowerSettings = field(default_factory=TowerSettings)


@dataclass(frozen=True)
class FeasibilitySettings:
    """The double-support search of section III-A and the delta_DS look-up table (eq. 5)."""

    step_length_max: float | None = spec(0.60, check="positive", maximum=MAX_LENGTH,
                                         doc="a positive length in metres, or null: the robot's")
    step_length_increments: int = spec(10, minimum=1, maximum=100)
    root_height_span: float | None = spec(0.095, check="positive", maximum=MAX_LENGTH,
                                          doc="a positive length in metres, or null: the robot's")
    root_height_increments: int = spec(10, minimum=1, maximum=100)
    delta_ds_fallback: float = spec(0.5, check="fraction")
    delta_ds_table: bool = spec(True)
    motion_attempts: int = spec(12, minimum=1, maximum=1000)
    step_length_extra: float = spec(0.0, check="non_negative", maximum=MAX_LENGTH,
                                    doc="a length >= 0 in metres")
    step_length: float | None = spec(None, check="positive", maximum=MAX_LENGTH,
                                     doc=f"null, or a positive length in metres, at most "
                                         f"{MAX_LENGTH:g}")
    root_height: float | None = spec(None, check="positive", maximum=MAX_LENGTH,
                                     doc=f"null, or a positive length in metres, at most "
                                         f"{MAX_LENGTH:g}")


@dataclass(frozen=True)
class VerifySettings:
    """The dynamic simulation (PyBullet), the optional stabilizer and the bounds of the checks
    of ``stepover verify`` (profiles/paper.yaml says what each one is)."""

    friction: float = spec(0.8, check="positive", doc="a positive friction coefficient")
    sim_rate: float = spec(600.0, check="positive", maximum=MAX_SIM_RATE,
                           doc=f"a positive rate in Hz, at most {MAX_SIM_RATE:g}")
    settle_time: float = spec(0.5, check="non_negative", maximum=MAX_DURATION,
                              doc=f"a duration in seconds from 0 to {MAX_DURATION:g}")
    hold_time: float = spec(2.0, check="non_negative", maximum=MAX_DURATION,
                            doc=f"a duration in seconds from 0 to {MAX_DURATION:g}")
    position_gain: float = spec(0.5, check="fraction", doc="PyBullet's positionGain, 0..1")
    velocity_gain: float = spec(1.0, check="non_negative", doc="PyBullet's velocityGain, >= 0")
    fall_height: float = length(0.25)
    stabilizer: bool = spec(False)
    stabilizer_gain: float = spec(1.0, check="non_negative",
                                  doc="a gain >= 0 in rad per second per metre of ZMP error")
    stabilizer_time_constant: float = duration(0.2)
    stabilizer_limit: float = spec(2.0, deg=True, check="positive",
                                   doc="a positive angle in degrees")
    root_height_error_max: float = length(0.05)
    tilt_max: float = spec(10.0, deg=True, check="positive", doc="a positive angle in degrees")
    clearance_min: float = spec(0.01, doc="a length in metres")
    zmp_margin_min: float = spec(0.01, doc="a length in metres")
    zmp_error_rms_max: float = length(0.01)
    zmp_error_max: float = length(0.08)
    slip_max: float = length(0.02)
    sole_depth_max: float = length(0.002)
    final_foot_error_max: float = length(0.05)
    touchdown_force_max: float = spec(1.5, check="positive",
                                      doc="a positive multiple of the robot's weight")
    joint_utilisation_max: float = spec(0.95, check="positive", doc="a positive fraction")


@dataclass(frozen=True)
class SearchSettings:
    """The automatic choice of the step-over parameters (the paper's section VI): when the
    profile's own motion breaks a bound, up to ``budget`` trials of Optuna's ``sampler``
    (seeded: the same input gives the same motion) over the parameters of
    planner/search/space.py, each trial planned with ``attempts`` double supports, until a
    motion keeps every bound."""

    budget: int = spec(0, maximum=MAX_SEARCH_BUDGET,
                       doc=f"a number of trials from 0 (no search) to {MAX_SEARCH_BUDGET}")
    seed: int = spec(0, maximum=2**31 - 1, doc="a seed from 0 to 2**31 - 1")
    sampler: Literal["tpe", "cmaes"] = spec("tpe")
    attempts: int = spec(3, minimum=1, maximum=100)


@dataclass(frozen=True)
class Profile:
    """A complete planner profile."""

    name: str = spec("paper")
    preview: PreviewSettings = field(default_factory=PreviewSettings)
    margins: Margins = field(default_factory=Margins)
    walking: WalkingSettings = field(default_factory=WalkingSettings)
    step_over: StepOverSettings = field(default_factory=StepOverSettings)
    feasibility: FeasibilitySettings = field(default_factory=FeasibilitySettings)
    verify: VerifySettings = field(default_factory=VerifySettings)
    search: SearchSettings = field(default_factory=SearchSettings)
    path: str = field(default="", compare=False,
                      metadata={"doc": "(set by the loader: the file the profile was read from)"})

    @property
    def source(self) -> str:
        """What an error on one of its fields names: the file, else the profile's name."""
        return self.path or f"profile {self.name!r}"


def load_profile(path: str | Path) -> Profile:
    """Read and validate a profile file; omitted fields take the paper's defaults."""
    data = read_yaml(Path(path))
    if "path" in data:
        raise InputError(path, "path", "no such field: the loader sets it")
    profile = replace(from_mapping(Profile, data, str(path), ""), path=str(path))
    check_consistent(profile, str(path))
    return profile


def check_consistent(profile: Profile, source: str) -> None:
    """The rules that tie fields together; InputError naming ``source`` and the field."""
    pre, walk, over = profile.preview, profile.walking, profile.step_over
    if walk.recovery_steps == 1:
        raise InputError(source, "walking.recovery_steps",
                         "0, or at least 2 steps to stop with the feet side by side", 1)
    samples = pre.preview_time / pre.dt
    if not 1 <= round(samples) <= MAX_PREVIEW_SAMPLES:
        raise InputError(source, "preview.preview_time", f"from one to {MAX_PREVIEW_SAMPLES} "
                         f"sampling periods of preview.dt ({pre.dt:g} s)", pre.preview_time)
    for where, value in (("walking.double_support", walk.double_support),
                         ("step_over.double_support", over.double_support),
                         ("step_over.towering.double_support", over.towering.double_support)):
        if value < 2 * pre.dt - 1e-12:
            raise InputError(source, where, f"at least two sampling periods of preview.dt "
                             f"({2 * pre.dt:g} s)", value)
    tower = over.towering
    if tower.height is not None and tower.height <= tower.blend_from:
        raise InputError(source, "step_over.towering.height", "null, or a height above "
                         f"step_over.towering.blend_from ({tower.blend_from:g} m)",
                         tower.height)
    for where, hip_rise in (("step_over.hip_rise", over.hip_rise),
                            ("step_over.towering.hip_rise", tower.hip_rise)):
        if not 0.0 < hip_rise[1] < 1.0:
            raise InputError(source, where, "a rise in metres and a fraction of the second "
                             "step-over step strictly between 0 and 1", hip_rise)
    feas = profile.feasibility
    if None not in (feas.step_length, feas.step_length_max) and \
            feas.step_length > feas.step_length_max:
        raise InputError(source, "feasibility.step_length", "a pinned step no longer than "
                         f"feasibility.step_length_max ({feas.step_length_max:g} m)",
                         feas.step_length)
    for side in ("leading", "trailing"):
        factors = getattr(over, side).time_factors
        shortest = min(factors) / sum(factors) * over.single_support
        if shortest < 2 * pre.dt - 1e-12:
            raise InputError(source, f"step_over.{side}.time_factors", "factors that give each "
                             f"part of the {over.single_support:g} s swing at least two sampling "
                             f"periods ({2 * pre.dt:g} s)", factors)
