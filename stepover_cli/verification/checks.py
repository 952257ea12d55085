"""The checks of a verification: each a figure measured on the simulation against a bound of
the profile (``VerifySettings``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..config.profile import VerifySettings
from ..config.robot_config import LEG_ROLES, RobotConfig
from ..motion.record import SIDES, PlanRecord
from .measure import slip, touchdown_peak
from .playback import CLEARANCE_CAP
from .signals import Signals


@dataclass(frozen=True)
class Check:
    """One check: the measured ``value`` against ``threshold`` (both in ``unit``); ``bound``
    says which side passes: ``"max"`` value <= threshold, ``"min"`` value >= threshold."""

    name: str
    value: float
    threshold: float
    unit: str
    passed: bool
    detail: str = ""
    bound: str = "max"


def limit(name: str, value: float, threshold: float, unit: str, detail: str = "",
          bound: str = "max") -> Check:
    """A Check that passes when ``value`` is on the ``bound`` side of ``threshold`` (a NaN
    value, nothing measured, fails)."""
    value, threshold = float(value), float(threshold)
    passed = value <= threshold if bound == "max" else value >= threshold
    return Check(name, value, threshold, unit, bool(passed), detail, bound)


def groups(config: RobotConfig) -> dict[str, tuple[str, ...]]:
    """The joint groups reported: legs, chest, head and arms, those the robot has."""
    found = {"legs": config.right_leg.joints + config.left_leg.joints, "chest": config.chest,
             "head": config.head, "arms": config.right_arm + config.left_arm}
    return {group: names for group, names in found.items() if names}


def evaluate(s: Signals, record: PlanRecord, joint_names: list[str], period: float,
             weight: float, obstacle_links: tuple[str, ...], self_links: tuple[str, ...],
             settings: VerifySettings, config: RobotConfig) -> tuple[Check, ...]:
    """Every check of the run, in the order of the report: fall, obstacle, self collision,
    balance, feet, joints. ``period`` is the sample period of ``s`` (s), ``weight`` the
    robot's (N), ``obstacle_links`` the robot links that touched the obstacle, ``self_links``
    the pairs of its links that touched each other."""
    return (fall_checks(s, settings) + obstacle_checks(s, period, obstacle_links, settings)
            + (self_collision_check(s, period, self_links),)
            + balance_checks(s, period, settings)
            + feet_checks(s, record, weight, settings)
            + joint_checks(s, joint_names, settings, config))


def _at(s: Signals, index) -> str:
    return f"t = {s.times[int(index)]:.3f} s"


def fall_checks(s: Signals, settings: VerifySettings) -> tuple[Check, ...]:
    """The robot stays up: WAIST height against its plan, WAIST tilt, both feet down at the end."""
    height = np.abs(s.root_xyz[:, 2] - s.root_z_plan)
    final = s.contact[-1]
    forces = ", ".join(f"{side} {f:.0f} N" for side, f in zip(SIDES, s.foot_force[-1, :, 2]))
    return (
        limit("root height error", height.max(), settings.root_height_error_max, "m",
              f"largest gap between simulated and planned WAIST height, at "
              f"{_at(s, height.argmax())}"),
        limit("root tilt", s.tilt.max(), settings.tilt_max, "rad",
              f"{math.degrees(s.tilt.max()):.2f} deg at {_at(s, s.tilt.argmax())}"),
        limit("final stance", final.sum(), 2, "feet",
              f"soles in contact at t = {s.times[-1]:.3f} s: {forces}", bound="min"),
    )


def obstacle_checks(s: Signals, period: float, links: tuple[str, ...],
                    settings: VerifySettings) -> tuple[Check, ...]:
    """No link touches the obstacle; the smallest robot-obstacle distance."""
    touching = s.obstacle_contacts > 0
    first = (f"{', '.join(links)}, first at {_at(s, np.argmax(touching))}" if touching.any()
             else "never")
    nearest = int(np.argmin(s.clearance))
    return (
        limit("obstacle contact", touching.sum() * period, 0.0, "s",
              f"time any link touches the obstacle; {first}"),
        limit("obstacle clearance", s.clearance[nearest], settings.clearance_min, "m",
              f"smallest robot-obstacle distance (resolved up to {CLEARANCE_CAP} m), at "
              f"{_at(s, nearest)}", bound="min"),
    )


def self_collision_check(s: Signals, period: float, pairs: tuple[str, ...]) -> Check:
    """No two links of the robot touch (a link and its parent excepted, and the pairs that
    overlap at half-sitting by construction: world.py)."""
    touching = s.self_contacts > 0
    first = (f"{', '.join(pairs)}, first at {_at(s, np.argmax(touching))}" if touching.any()
             else "never")
    return limit("self collision", touching.sum() * period, 0.0, "s",
                 f"time any two links of the robot touch; {first}")


def balance_checks(s: Signals, period: float, settings: VerifySettings) -> tuple[Check, ...]:
    """The ZMP measured from the contact forces inside the support polygon and on its plan."""
    standing = s.contact.any(axis=1)
    inside = standing & np.isfinite(s.margin)
    margin = np.where(inside, s.margin, np.inf)
    measured = standing & np.isfinite(s.zmp_error)
    error = np.where(measured, s.zmp_error, 0.0)
    worst = int(np.argmin(margin))
    rms = float(np.sqrt(np.mean(error[measured] ** 2))) if measured.any() else math.nan
    return (
        limit("foot contact lost", (~standing).sum() * period, 0.0, "s",
              "time with neither foot on the ground"),
        limit("support margin", margin[worst] if inside.any() else math.nan,
              settings.zmp_margin_min, "m",
              f"ZMP distance inside the support polygon (positive inside), smallest at "
              f"{_at(s, worst)}", bound="min"),
        limit("ZMP error RMS", rms, settings.zmp_error_rms_max, "m",
              "measured against the planned (desired) ZMP, zmp_ref"),
        limit("ZMP error max", error.max(), settings.zmp_error_max, "m",
              f"measured against the planned ZMP, at {_at(s, error.argmax())}"),
    )


def feet_checks(s: Signals, record: PlanRecord, weight: float,
                settings: VerifySettings) -> tuple[Check, ...]:
    """No sole corner sinks into the ground; stance feet do not slip, end where planned, and
    land softly."""
    stances = sorted(((start, end, i) for i, side in enumerate(SIDES)
                      for start, end in record.stance_intervals(side)), key=lambda p: p[0])
    drifts = [slip(s.times, s.sole_xyz[:, i, :2], s.contact[:, i], start, end)
              for start, end, i in stances]
    worst_start, _, worst_side = stances[int(np.argmax(drifts))]
    final = [record.foothold(side, math.inf) for side in SIDES]
    errors = [float(np.linalg.norm(s.sole_xyz[-1, i, :2] - foot.position))
              for i, foot in enumerate(final)]
    landings = record.moving_steps()
    peaks = [touchdown_peak(s.times, s.foot_force[:, SIDES.index(f.side), 2], f.t_end)
             for f in landings]
    listed = "; ".join(f"{f.side} at {f.t_end:.2f} s: {p:.0f} N"
                       for f, p in zip(landings, peaks))
    deepest = int(np.argmax(s.sole_depth))
    return (
        limit("sole below ground", s.sole_depth[deepest], settings.sole_depth_max, "m",
              f"deepest sole corner below the ground, at {_at(s, deepest)}"),
        limit("stance slip", max(drifts), settings.slip_max, "m",
              f"largest horizontal drift of a standing sole: {SIDES[worst_side]} foot standing "
              f"from {worst_start:.2f} s"),
        limit("final foot error", max(errors), settings.final_foot_error_max, "m",
              ", ".join(f"{side} {e * 1000:.1f} mm" for side, e in zip(SIDES, errors))),
        limit("touch-down force", max(peaks, default=0.0) / weight, settings.touchdown_force_max,
              "robot weights", f"peak vertical force at each touch-down: {listed}"),
    )


def joint_checks(s: Signals, joint_names: list[str], settings: VerifySettings,
                 config: RobotConfig) -> tuple[Check, ...]:
    """Peak use of the URDF's limits per joint group: the position range (100 % at a stop) and
    the velocity and effort limits (bounded by ``joint_utilisation_max``: a motor at 100 % is
    saturated, with no reserve left), the torques as means over ``TORQUE_WINDOW`` samples
    (25 ms at 200 Hz: an impact counts by its impulse); knee angle above the overstretch
    bound q_min (section III-A)."""
    checks = []
    bounds = {"position": 100.0, "velocity": 100.0 * settings.joint_utilisation_max,
              "torque": 100.0 * settings.joint_utilisation_max}
    for group, names in groups(config).items():
        columns = [joint_names.index(n) for n in names]
        for kind, use in (("position", s.use_position), ("velocity", s.use_velocity),
                          ("torque", s.use_torque)):
            part = use[:, columns]
            k, j = np.unravel_index(np.argmax(part), part.shape)
            checks.append(limit(f"{group} {kind}", 100.0 * part[k, j], bounds[kind], "%",
                                f"peak {names[j]} at {_at(s, k)}"))
    knee = LEG_ROLES.index("knee")
    knees = [joint_names.index(leg.joints[knee]) for leg in (config.right_leg, config.left_leg)]
    k, j = np.unravel_index(np.argmin(s.q[:, knees]), (len(s.times), 2))
    checks.append(limit("knee angle", s.q[k, knees[j]], config.knee_min, "rad",
                        f"smallest {SIDES[j]} knee {math.degrees(s.q[k, knees[j]]):.1f} deg at "
                        f"{_at(s, k)} (q_min {math.degrees(config.knee_min):.1f} deg)",
                        bound="min"))
    return tuple(checks)
