"""Planner profiles: timings, margins, preview settings and verification thresholds.

Defaults are the paper's values (Verrelst et al. 2006) or those of HRP-2's pattern generator
(shared reference sheet); ``profiles/paper.yaml`` spells every one of them out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

from ..errors import InputError
from .schema import from_mapping, spec
from .yaml_input import read_yaml

LENGTH = "a positive length in metres"
TIME = "a positive duration in seconds"


@dataclass(frozen=True)
class PreviewSettings:
    """Cart-table preview control (section II): z_c, T, preview window, LQ weights."""

    com_height: float = spec(0.814, check="positive", doc=LENGTH)
    dt: float = spec(0.005, check="positive", doc=TIME)
    preview_time: float = spec(1.6, check="positive", doc=TIME)
    q_error: float = spec(1.0, check="positive", doc="a positive weight")
    r_input: float = spec(1.0e-9, check="positive", doc="a positive weight")
    second_stage: bool = spec(True)
    second_stage_passes: int = spec(2, minimum=1, doc="a number of passes >= 1")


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

    step_length: float = spec(0.23, check="positive", doc=LENGTH)
    step_width: float = spec(0.19, check="positive", doc=LENGTH)
    single_support: float = spec(0.78, check="positive", doc=TIME)
    double_support: float = spec(0.02, check="positive", doc=TIME)
    step_height: float = spec(0.05, check="positive", doc=LENGTH)
    start_duration: float = spec(2.3, check="positive", doc=TIME)
    end_duration: float = spec(2.0, check="positive", doc=TIME)
    recovery_steps: int = spec(2, doc="0, or a number of steps >= 2")
    first_leg: Literal["right", "left"] = spec("right")
    zmp_shift: float = spec(0.6, check="positive", doc=TIME)


@dataclass(frozen=True)
class LegSwingSettings:
    """One leg's step-over swing (section III-B): the foot rotations omega_1 at P1 and
    omega_2 at P2 of eq. (6) (the paper's sign: toe up positive) and the relative durations
    of lift-off -> P1, P1 -> cap, cap -> P2 and P2 -> touch-down. A profile gives all of a
    leg's fields or none (then the paper's values for that leg)."""

    time_factors: tuple[float, float, float, float] = spec(check="positive",
                                                           doc="four positive numbers")
    omega1: float = spec(deg=True, doc="an angle in degrees")
    omega2: float = spec(deg=True, doc="an angle in degrees")


def _leg_swing(time_factors: tuple[float, float, float, float], omega1_deg: float,
               omega2_deg: float):
    values = LegSwingSettings(time_factors, math.radians(omega1_deg), math.radians(omega2_deg))
    return field(default_factory=lambda: values)


@dataclass(frozen=True)
class StepOverSettings:
    """The step-over steps (sections III-B and IV)."""

    single_support: float = spec(1.5, check="positive", doc=TIME)
    double_support: float = spec(0.04, check="positive", doc=TIME)
    leading: LegSwingSettings = _leg_swing((2.0, 3.7, 1.0, 3.0), 20.0, 10.0)
    trailing: LegSwingSettings = _leg_swing((3.0, 2.7, 1.0, 3.0), -20.0, 0.0)
    swing_cap_above_box: float = spec(0.04, check="non_negative", doc="a length >= 0 in metres")
    touchdown_points: int = spec(5, minimum=4, doc="a number of points >= 4")
    cap_points: int = spec(4, minimum=1, doc="a number of points >= 1")
    zmp_at_sole_centre: bool = spec(True)
    waist_yaw: float = spec(25.0, deg=True, doc="an angle in degrees")
    chest_pitch: float = spec(0.0, deg=True, doc="an angle in degrees")
    arm_motion: bool = spec(True)
    arm_pitch_back: float = spec(30.0, deg=True, doc="an angle in degrees")
    record_without_arms: bool = spec(False)


@dataclass(frozen=True)
class FeasibilitySettings:
    """The double-support search of section III-A and the delta_DS look-up table (eq. 5)."""

    step_length_max: float = spec(0.60, check="positive", doc=LENGTH)
    step_length_increments: int = spec(10, minimum=1, doc="a number of increments >= 1")
    root_height_span: float = spec(0.095, check="positive", doc=LENGTH)
    root_height_increments: int = spec(10, minimum=1, doc="a number of increments >= 1")
    delta_ds_fallback: float = spec(0.5, check="fraction")
    delta_ds_table: bool = spec(True)
    motion_attempts: int = spec(12, minimum=1, doc="a number of attempts >= 1")


@dataclass(frozen=True)
class VerifySettings:
    """The dynamic simulation (PyBullet), the optional stabilizer and the bounds of the checks
    of ``stepover verify`` (profiles/paper.yaml says what each one is)."""

    friction: float = spec(0.8, check="positive", doc="a positive friction coefficient")
    sim_rate: float = spec(1000.0, check="positive", doc="a positive rate in Hz")
    settle_time: float = spec(0.5, check="non_negative", doc="a duration >= 0 in seconds")
    hold_time: float = spec(2.0, check="non_negative", doc="a duration >= 0 in seconds")
    position_gain: float = spec(0.3, check="fraction", doc="PyBullet's positionGain, 0..1")
    velocity_gain: float = spec(1.0, check="non_negative", doc="PyBullet's velocityGain, >= 0")
    fall_height: float = spec(0.25, check="positive", doc=LENGTH)
    stabilizer: bool = spec(False)
    stabilizer_gain: float = spec(1.0, check="non_negative",
                                  doc="a gain >= 0 in rad per second per metre of ZMP error")
    stabilizer_time_constant: float = spec(0.2, check="positive", doc=TIME)
    stabilizer_limit: float = spec(2.0, deg=True, check="positive",
                                   doc="a positive angle in degrees")
    root_height_error_max: float = spec(0.05, check="positive", doc=LENGTH)
    tilt_max: float = spec(10.0, deg=True, check="positive", doc="a positive angle in degrees")
    clearance_min: float = spec(0.01, doc="a length in metres")
    zmp_margin_min: float = spec(0.01, doc="a length in metres")
    zmp_error_rms_max: float = spec(0.01, check="positive", doc=LENGTH)
    zmp_error_max: float = spec(0.08, check="positive", doc=LENGTH)
    slip_max: float = spec(0.02, check="positive", doc=LENGTH)
    sole_depth_max: float = spec(0.002, check="positive", doc=LENGTH)
    final_foot_error_max: float = spec(0.05, check="positive", doc=LENGTH)
    touchdown_force_max: float = spec(1.5, check="positive",
                                      doc="a positive multiple of the robot's weight")
    joint_utilisation_max: float = spec(0.95, check="positive", doc="a positive fraction")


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


def load_profile(path: str | Path) -> Profile:
    """Read and validate a profile file; omitted fields take the paper's defaults."""
    profile = from_mapping(Profile, read_yaml(Path(path)), str(path), "")
    if profile.walking.recovery_steps == 1:
        raise InputError(path, "walking.recovery_steps",
                         "0, or at least 2 steps to stop with the feet side by side", 1)
    return profile
