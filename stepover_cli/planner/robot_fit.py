"""A profile fitted to the robot it plans for: the figures of a profile that are the robot's.

The cart-table model of section II stands for the robot by one figure, z_c, the height of
its CoM. A profile may leave ``preview.com_height`` null: it is then the robot's own, the
whole-body CoM above the soles at half-sitting (Pinocchio, every link's mass). A profile that
sets it, as the paper profile sets HRP-2's 0.814 m, keeps its value; where that is further
than COM_HEIGHT_TOLERANCE from the robot's, the planner says so: the preview would then
track a ZMP with another robot's dynamics (JVRC-1 planned with HRP-2's 0.814 m instead of its
0.862 m left 13.6 mm of ZMP error after the second stage instead of 9.0 mm).
"""

from __future__ import annotations

from dataclasses import replace

from ..config import Profile
from ..robot import Robot
from .pipeline import standing

COM_HEIGHT_TOLERANCE = 0.02
"""m: a profile's z_c this far from the robot's is reported (HRP-2's model stands with its
CoM 4 mm under the paper's 0.814 m)."""


def com_height(robot: Robot) -> float:
    """The robot's CoM height (m) above the ground, standing at half-sitting on both soles."""
    return standing(robot).com_height


def fitted(profile: Profile, robot: Robot) -> tuple[Profile, tuple[str, ...]]:
    """``profile`` with its robot figures resolved, and a warning per figure of the profile
    that disagrees with the robot."""
    own = com_height(robot)
    given = profile.preview.com_height
    if given is None:
        return replace(profile, preview=replace(profile.preview, com_height=own)), ()
    if abs(given - own) <= COM_HEIGHT_TOLERANCE:
        return profile, ()
    return profile, (f"{profile.source}: preview.com_height {given:.3f} m is "
                     f"{1000 * abs(given - own):.0f} mm from {robot.config.name}'s CoM height "
                     f"at half-sitting ({own:.3f} m); set it to that, or to null to take the "
                     f"robot's",)
