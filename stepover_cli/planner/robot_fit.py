"""A profile fitted to the robot it plans for: the figures of a profile that are the robot's.

The cart-table model of section II stands for the robot by one figure, z_c, the height of
its CoM. A profile may leave ``preview.com_height`` null: it is then the robot's own, the
whole-body CoM above the soles at half-sitting (Pinocchio, every link's mass). A profile that
sets it, as the paper profile sets HRP-2's 0.814 m, keeps its value; where that is further
than COM_HEIGHT_TOLERANCE from the robot's, the planner says so: the preview would then
track a ZMP with another robot's dynamics (JVRC-1 planned with HRP-2's 0.814 m instead of its
0.862 m left 13.6 mm of ZMP error after the second stage instead of 9.0 mm).

Likewise ``walking.step_width`` null is the robot's stance width, the distance between its
sole frames standing at half-sitting (HRP-2's 0.19 m, TALOS's 0.17 m); a profile's further
than STEP_WIDTH_TOLERANCE from it is reported: the legs then walk rolled at the hips.

The walking root (hip) height is always the robot's: the root height standing at half-sitting
(planner/pipeline.py, ``standing``), from which the motion starts; no profile field sets it.

The ranges of the double-support search (section III-A) are HRP-2's pattern generator's
figures (shared reference: step lengths up to 0.60 m, the CoM from 0.75 m down to about
0.655 m) for HRP-2's legs, 0.60 m from the hip-pitch axis to the ankle (Kaneko et al.
2004: thigh and shank 0.30 m each). A profile may leave them null: they are then scaled
to the robot's leg length l (thigh + shank, measured on its model) by geometric
similarity, ``feasibility.step_length_max`` = STEP_LENGTH_MAX_RATIO l (HRP-2: 0.60 m,
TALOS: 0.705 m) and ``feasibility.root_height_span`` = ROOT_HEIGHT_SPAN_RATIO l (HRP-2:
0.095 m, TALOS: 0.112 m). A profile's value more than RANGE_TOLERANCE of the robot's from
it is reported. ``step_over.arm_motion`` needs a shoulder pitch on either arm
(robot/roles.py): a profile asking for the arm swing on a robot without (or without arms) is
refused; likewise a waist turn (``step_over.waist_yaw_deg``, and ``step_over.tall``'s and
``step_over.towering``'s when they
apply) on a robot whose chest has no yaw joint to turn the upper body back, and a chest
pitch on one whose chest has no pitch joint: such a profile sets them to 0.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..config import Profile
from ..errors import InputError
from ..robot import Robot
from ..robot.geometry import SIDES
from ..robot.posture import frame_placements, half_sitting_joints, stand
from .pipeline import standing

COM_HEIGHT_TOLERANCE = 0.02
"""m: a profile's z_c this far from the robot's is reported (HRP-2's model stands with its
CoM 4 mm under the paper's 0.814 m)."""


STEP_WIDTH_TOLERANCE = 0.04
"""m: a profile's step width this far from the robot's stance width is reported (TALOS's
legs, 0.73 m from hip to sole at half-sitting, stand rolled 0.8 deg each at the paper's
0.19 m against their 0.17 m; 0.04 m off, 1.6 deg)."""


STEP_LENGTH_MAX_RATIO = 0.60 / 0.60
"""The longest double-support step over the leg length: HRP-2's generator's 0.60 m over its
0.60 m leg."""
ROOT_HEIGHT_SPAN_RATIO = 0.095 / 0.60
"""How far the double support may lower the root, over the leg length: HRP-2's generator's
CoM from 0.75 m to about 0.655 m over its 0.60 m leg."""
RANGE_TOLERANCE = 0.25
"""A profile's search range more than this share of the robot's away from it is reported
(chosen): the ranges bound the grid of the search, whose double supports the feasibility
study checks against the legs themselves, so a range somewhat off moves the grid, not a
bound; one made for a robot of half or twice the leg is reported. profiles/talos.yaml keeps
HRP-2's 0.60 m and 0.095 m, 15 % under TALOS's own: the grid on which its 0.20 m obstacle
plans."""


def com_height(robot: Robot) -> float:
    """The robot's CoM height (m) above the ground, standing at half-sitting on both soles."""
    return standing(robot).com_height


def stance_width(robot: Robot) -> float:
    """The distance (m) between the robot's sole frames standing at half-sitting."""
    q = stand(robot, half_sitting_joints(robot))
    xyz, _ = frame_placements(robot, q[None], [robot.legs[s].sole_frame for s in SIDES])
    return float(np.linalg.norm(xyz[0, 1, :2] - xyz[0, 0, :2]))


def leg_length(robot: Robot) -> float:
    """The robot's leg length (m): thigh plus shank (hip-pitch axis to knee, knee to ankle
    axes), the longer of its two legs."""
    return max(leg.thigh + leg.shank for leg in robot.legs.values())


def search_ranges(robot: Robot) -> dict[str, float]:
    """The robot's ``feasibility.step_length_max`` and ``root_height_span`` (m): its leg
    length times STEP_LENGTH_MAX_RATIO and ROOT_HEIGHT_SPAN_RATIO."""
    length = leg_length(robot)
    return {"step_length_max": round(STEP_LENGTH_MAX_RATIO * length, 9),
            "root_height_span": round(ROOT_HEIGHT_SPAN_RATIO * length, 9)}


def fitted(profile: Profile, robot: Robot, obstacle_height: float | None = None
           ) -> tuple[Profile, tuple[str, ...]]:
    """``profile`` with its robot figures resolved, and a warning per figure of the profile
    that disagrees with the robot. InputError when the profile asks the robot for what it
    cannot do: the arm swing without shoulder pitches, a pinned step longer than the
    robot's longest, a chest turn without its joint (the towering rule's too when an
    obstacle ``obstacle_height`` (m) high takes it)."""
    warnings = []
    profile, range_warnings = _fitted_ranges(profile, robot)
    warnings += range_warnings
    over = profile.step_over
    if over.arm_motion and over.arm_pitch_back != 0.0 and not robot.shoulder_pitch_joints:
        raise InputError(profile.source, "step_over.arm_motion", f"false: {robot.config.name}'s "
                         "shoulders have no pitch joint (a joint about y at the shoulder of "
                         "either arm) for the arm swing", True)
    _check_chest(profile, robot, obstacle_height)
    own = com_height(robot)
    given = profile.preview.com_height
    if given is None:
        profile = replace(profile, preview=replace(profile.preview, com_height=own))
    elif abs(given - own) > COM_HEIGHT_TOLERANCE:
        warnings.append(f"{profile.source}: preview.com_height {given:.3f} m is "
                        f"{1000 * abs(given - own):.0f} mm from {robot.config.name}'s CoM "
                        f"height at half-sitting ({own:.3f} m); set it to that, or to null to "
                        "take the robot's")
    own = stance_width(robot)
    given = profile.walking.step_width
    if given is None:
        profile = replace(profile, walking=replace(profile.walking, step_width=round(own, 9)))
    elif abs(given - own) > STEP_WIDTH_TOLERANCE:
        warnings.append(f"{profile.source}: walking.step_width {given:.3f} m is "
                        f"{1000 * abs(given - own):.0f} mm from {robot.config.name}'s stance "
                        f"width at half-sitting ({own:.3f} m); set it nearer, or to null to "
                        "take the robot's")
    return profile, tuple(warnings)


def _check_chest(profile: Profile, robot: Robot, obstacle_height: float | None) -> None:
    """InputError naming the profile's field when it turns the waist (the upper body turned
    back by the chest yaw) on a robot without a chest yaw joint, or pitches the chest on one
    without a chest pitch joint (robot/roles.py); the towering rule's turns only for an
    obstacle ``obstacle_height`` (m) high that takes it, so that the lower ones still plan."""
    over, name = profile.step_over, robot.config.name
    turns = [("step_over.waist_yaw_deg", over.waist_yaw)]
    if over.tall.height is not None:
        turns.append(("step_over.tall.waist_yaw_deg", over.tall.waist_yaw))
    pitches = [("step_over.chest_pitch_deg", over.chest_pitch)]
    tower = over.towering
    if obstacle_height is not None and tower.blends(obstacle_height):
        turns.append(("step_over.towering.waist_yaw_deg", tower.waist_yaw))
        pitches.append(("step_over.towering.chest_pitch_deg", tower.chest_pitch))
    needs = [(field, value, "yaw", "z") for field, value in turns]
    needs += [(field, value, "pitch", "y") for field, value in pitches]
    for field, value, role, axis in needs:
        if value != 0.0 and robot.chest_joint(role) is None:
            raise InputError(profile.source, field, f"0: {name}'s chest has no {role} joint "
                             f"(a joint about {axis} between the root and the arms) for it",
                             round(float(np.degrees(value)), 6))


def _fitted_ranges(profile: Profile, robot: Robot) -> tuple[Profile, list[str]]:
    """``profile`` with its null search ranges the robot's (``search_ranges``), a warning
    per range set more than RANGE_TOLERANCE from the robot's."""
    feas, warnings, own = profile.feasibility, [], search_ranges(robot)
    for field, value in own.items():
        given = getattr(feas, field)
        if given is None:
            feas = replace(feas, **{field: value})
        elif abs(given - value) > RANGE_TOLERANCE * value:
            warnings.append(f"{profile.source}: feasibility.{field} {given:.3f} m is "
                            f"{100 * abs(given - value) / value:.0f} % from "
                            f"{robot.config.name}'s ({value:.3f} m, its {leg_length(robot):.3f} "
                            "m leg scaled as HRP-2's); set it nearer, or to null to take the "
                            "robot's")
    if feas.step_length is not None and feas.step_length > feas.step_length_max:
        raise InputError(profile.source, "feasibility.step_length", "a pinned step no longer "
                         f"than feasibility.step_length_max ({feas.step_length_max:g} m)",
                         feas.step_length)
    return replace(profile, feasibility=feas), warnings
