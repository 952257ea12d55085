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
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..config import Profile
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


def com_height(robot: Robot) -> float:
    """The robot's CoM height (m) above the ground, standing at half-sitting on both soles."""
    return standing(robot).com_height


def stance_width(robot: Robot) -> float:
    """The distance (m) between the robot's sole frames standing at half-sitting."""
    q = stand(robot, half_sitting_joints(robot))
    xyz, _ = frame_placements(robot, q[None], [robot.legs[s].sole_frame for s in SIDES])
    return float(np.linalg.norm(xyz[0, 1, :2] - xyz[0, 0, :2]))


def fitted(profile: Profile, robot: Robot) -> tuple[Profile, tuple[str, ...]]:
    """``profile`` with its robot figures resolved, and a warning per figure of the profile
    that disagrees with the robot."""
    warnings = []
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
