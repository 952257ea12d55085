"""The measured time series of a run, beside the planned ones, on the motion's sample times."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..motion.readers import MotionDirectory
from ..robot.geometry import sole_corners_in_world
from ..robot.posture import matrix_from_quaternion
from .measure import (
    CONTACT_FORCE_MIN,
    TORQUE_WINDOW,
    ZMP_WINDOW,
    moving_average,
    roll_pitch_yaw,
    support_bounds,
    support_margin,
    tilt,
    utilisation,
    window_any,
    window_samples,
    zmp_from_wrench,
)
from .playback import Recording, interpolate
from .world import World, root_from_inertial


@dataclass(frozen=True, eq=False)
class Signals:
    """Measured signals (world frame, SI) at ``times`` (M,) s, with the plan on the same times.

    ``root_xyz``/``root_rpy`` (M, 3) the WAIST frame (roll, pitch, yaw as in .waist);
    ``tilt`` (M,) its z axis from the vertical (rad); ``com`` (M, 3); ``zmp`` (M, 2) measured
    from the contact forces averaged over ``ZMP_WINDOW`` (s), ``zmp_ref`` (M, 2) the
    planned (desired) ZMP of the motion;
    ``foot_force`` (M, 2, 3) contact force on each foot, right first, and ``other_force``
    (M, 3) on the other links; ``contact`` (M, 2) feet in contact; ``sole_xyz`` (M, 2, 3),
    ``sole_yaw`` (M, 2); ``margin`` (M,) the ZMP's distance inside the support polygon (the
    soles in contact during the averaging window) and ``bounds`` (M, 2, 2) the polygon's
    [[x_min, x_max], [y_min, y_max]]; ``q``, ``qd``, ``tau``
    (M, J) joint angles, velocities and motor torques; ``use_position``, ``use_velocity``,
    ``use_torque`` (M, J) their fractions of the URDF's limits (the torques averaged over
    ``TORQUE_WINDOW`` (s) first: an impact counts by its impulse); ``root_z_plan`` (M,) the
    planned WAIST height; ``sole_depth`` (M,) how far the lowest sole corner is below the
    ground (m, negative above it); ``clearance`` (M,), ``obstacle_contacts`` (M,) and
    ``self_contacts`` (M,) as recorded.
    """

    times: np.ndarray
    root_xyz: np.ndarray
    root_rpy: np.ndarray
    tilt: np.ndarray
    com: np.ndarray
    zmp: np.ndarray
    zmp_ref: np.ndarray
    foot_force: np.ndarray
    other_force: np.ndarray
    contact: np.ndarray
    sole_xyz: np.ndarray
    sole_yaw: np.ndarray
    margin: np.ndarray
    bounds: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    use_position: np.ndarray
    use_velocity: np.ndarray
    use_torque: np.ndarray
    root_z_plan: np.ndarray
    sole_depth: np.ndarray
    clearance: np.ndarray
    obstacle_contacts: np.ndarray
    self_contacts: np.ndarray

    @property
    def zmp_error(self) -> np.ndarray:
        """|measured - planned ZMP| (M,), m; NaN with no contact."""
        return np.linalg.norm(self.zmp - self.zmp_ref, axis=1)


def signals(recording: Recording, world: World, motion: MotionDirectory) -> Signals:
    """The Signals of ``recording``, a run of ``motion`` in ``world``."""
    t = recording.times
    root_xyz, root_rotation = root_from_inertial(world, recording.base_xyz, recording.base_quat)
    sole_rotation = matrix_from_quaternion(recording.sole_quat.reshape(-1, 4))
    corners = sole_corners_in_world(world.sole, recording.sole_xyz.reshape(-1, 3),
                                    sole_rotation)
    depth = -corners[:, :, 2].reshape(len(t), -1).min(axis=1)
    corners = sole_corners_in_world(world.support, recording.sole_xyz.reshape(-1, 3),
                                    sole_rotation)[:, :, :2].reshape(len(t), 2, 4, 2)
    contact = recording.wrench[:, :2, 2] > CONTACT_FORCE_MIN
    zmp_window = window_samples(ZMP_WINDOW, t)
    zmp = zmp_from_wrench(moving_average(recording.wrench.sum(axis=1), zmp_window))
    support = window_any(contact, zmp_window)
    plan_zmp, _ = interpolate(motion.times, motion.motion.zmp_ref, t)
    plan_z, _ = interpolate(motion.times, motion.waist[:, 2:3], t)
    return Signals(
        times=t, root_xyz=root_xyz, root_rpy=roll_pitch_yaw(root_rotation),
        tilt=tilt(root_rotation), com=recording.com, zmp=zmp, zmp_ref=plan_zmp,
        foot_force=recording.wrench[:, :2, :3], other_force=recording.wrench[:, 2, :3],
        contact=contact, sole_xyz=recording.sole_xyz,
        sole_yaw=roll_pitch_yaw(sole_rotation)[:, 2].reshape(len(t), 2),
        margin=support_margin(zmp, corners, support), bounds=support_bounds(corners, support),
        q=recording.q, qd=recording.qd, tau=recording.tau,
        use_position=utilisation(recording.q, world.lower, world.upper),
        use_velocity=np.abs(recording.qd) / world.velocity_limit,
        use_torque=(np.abs(moving_average(recording.tau, window_samples(TORQUE_WINDOW, t)))
                    / world.effort_limit),
        root_z_plan=plan_z[:, 0], sole_depth=depth, clearance=recording.clearance,
        obstacle_contacts=recording.obstacle_contacts, self_contacts=recording.self_contacts)
