"""The verification run: read the motion, build the PyBullet world, play, measure, check,
write MOTION_DIR/verify/ (see the package docstring)."""

from __future__ import annotations

from dataclasses import replace
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import numpy as np

from ..atomic import check_writable
from ..config import Profile, RobotConfig, resolve_profile
from ..config.profile import VerifySettings
from ..config.robot_config import LEG_ROLES
from ..errors import InputError
from ..motion.planned_robot import planned_profile, planned_robot
from ..motion.readers import MotionDirectory, read_motion
from ..progress import progress_bar
from .bullet import pybullet
from .checks import evaluate, groups
from .figures import figures
from .measure import TORQUE_WINDOW
from .playback import Playback, Recording, Stabilizer, interpolate, schedule, simulate
from .report import VerifyReport, timeseries_csv, write_report
from .signals import Signals, signals
from .snapshots import side_camera, snapshot_times
from .world import CONSTRAINT_FORCE_MIXING, World, build_world, place_robot


def verify_motion(directory: str | Path, profile: str | Path | Profile | None = None,
                  stabilizer: bool | None = None, progress: bool | None = None) -> VerifyReport:
    """Simulate the motion of ``directory``, check it, write ``directory/verify/``.

    ``profile`` None takes the one the motion was planned with (its profile.yaml);
    ``stabilizer`` None the profile's choice; ``progress`` None shows a bar on stderr only when
    it is a terminal, False never. Raises InputError on a missing or corrupt motion directory,
    a robot whose URDF is not the one planned with, or an unknown profile.
    """
    motion = read_motion(directory)
    check_writable(motion.path / "verify")
    chosen = (profile if isinstance(profile, Profile) else resolve_profile(profile) if profile
              else planned_profile(motion))
    settings = chosen.verify if stabilizer is None else replace(chosen.verify,
                                                                stabilizer=bool(stabilizer))
    config = planned_robot(motion)
    names = list(motion.record.joint_names)
    if tuple(names) != config.joint_names or len(motion.times) < 2:
        raise InputError(motion.path, "", f"a motion of two samples or more of the joints of "
                         f"{config.name}'s robot.yaml, in its order")
    world, playback, recording = _simulate(motion, config, settings, progress)
    measured = signals(recording, world, motion)
    checks = evaluate(measured, motion.record, names, playback.stride * world.time_step,
                      world.weight, recording.obstacle_links, recording.self_links, settings,
                      config)
    columns = {g: [names.index(n) for n in joints] for g, joints in groups(config).items()}
    report = VerifyReport(
        passed=all(c.passed for c in checks), checks=checks,
        settings=_settings(chosen.name, settings, playback, world),
        run=_run(measured, recording, motion, columns, world.weight))
    files = write_report(
        motion.path / "verify", report, motion.path.resolve().name,
        {"timeseries.csv": timeseries_csv(measured, names)},
        lambda folder: figures(measured, recording.snapshots, world.weight, columns,
                               settings.joint_utilisation_max, folder))
    return replace(report, files=files)


def _simulate(motion: MotionDirectory, config: RobotConfig, settings: VerifySettings,
              progress: bool | None) -> tuple[World, Playback, Recording]:
    """Build the world, place the robot on its first posture and play the motion."""
    world = build_world(config.urdf_path, config, motion.record.obstacle, settings.friction,
                        1.0 / settings.sim_rate)
    playback = _playback(settings, float(motion.times[1] - motion.times[0]))
    names = list(motion.record.joint_names)
    ankles = np.array([[names.index(leg.joints[LEG_ROLES.index(role)])
                        for role in ("ankle_pitch", "ankle_roll")]
                       for leg in (config.right_leg, config.left_leg)])
    try:
        place_robot(world, motion.pos[0], motion.waist[0, :3], motion.waist[0, 3:])
        plan = schedule(motion.times, motion.pos, motion.motion.zmp_ref, motion.waist[:, 2],
                        world.time_step, settings.hold_time)
        shots = snapshot_times(motion.record, float(plan.times[-1]))
        with progress_bar(progress, "verify") as update:
            recording = simulate(world, plan, playback, ankles,
                                 side_camera(world, motion.record.obstacle), shots, update)
    finally:
        world.close()
    return world, playback, recording


def _playback(settings: VerifySettings, sample_period: float) -> Playback:
    stabilizer = (Stabilizer(settings.stabilizer_gain, settings.stabilizer_time_constant,
                             settings.stabilizer_limit) if settings.stabilizer else None)
    return Playback(position_gain=settings.position_gain, velocity_gain=settings.velocity_gain,
                    settle_time=settings.settle_time,
                    stride=max(1, round(sample_period * settings.sim_rate)),
                    fall_height=settings.fall_height, stabilizer=stabilizer)


def _version(package: str) -> str:
    try:
        return version(package)
    except PackageNotFoundError:
        return "unknown"


def _settings(profile: str, settings: VerifySettings, playback: Playback, world: World) -> dict:
    """The simulation's settings as report.json lists them."""
    stabilizer = {"on": settings.stabilizer}
    if settings.stabilizer:
        stabilizer.update(gain=settings.stabilizer_gain,
                          time_constant=settings.stabilizer_time_constant,
                          limit=settings.stabilizer_limit)
    return {
        "profile": profile, "sim_rate": settings.sim_rate, "time_step": world.time_step,
        "solver": f"Dantzig LCP, constraint force mixing {CONSTRAINT_FORCE_MIXING:g}",
        "record_period": playback.stride * world.time_step,
        "servo": {"control": "POSITION_CONTROL", "position_gain": settings.position_gain,
                  "velocity_gain": settings.velocity_gain, "force_cap": "URDF effort limit",
                  "velocity_cap": "none"},
        "contact": {"friction": settings.friction, "restitution": 0.0},
        "self_collision": {"unchecked": "a link and its parent, the bodies of a multi-axis "
                                       "joint, pairs in contact at half-sitting",
                           "unchecked_pairs": [list(p) for p in world.unchecked]},
        "settle_time": settings.settle_time, "hold_time": settings.hold_time,
        "fall_height": settings.fall_height, "stabilizer": stabilizer,
        "zmp_reference": "zmp_ref (the planned, desired ZMP)",
        "torque_use": f"peak of the motor torques' centred "
                      f"{TORQUE_WINDOW * 1000:.0f} ms mean",
        "convergence": "every check against a 2 kHz, 200-iteration reference, the servo's time "
                       "constant kept: bench/verify_convergence.py, README (stepover verify)",
        "versions": {"pybullet_api": pybullet.getAPIVersion(), "pybullet": _version("pybullet"),
                     "stepover": _version("stepover")},
    }


def _run(s: Signals, recording: Recording, motion: MotionDirectory, columns: dict[str, list[int]],
         weight: float) -> dict:
    """Figures of the run that are not checks: how long, how well tracked, the stabilizer."""
    planned, _ = interpolate(motion.times, motion.pos, s.times)
    tracking = np.abs(s.q - planned)
    return {
        "simulated_time": float(s.times[-1]), "fell_at": recording.fell_at,
        "robot_weight": weight,
        "tracking_error_max": {g: float(tracking[:, c].max()) for g, c in columns.items()},
        "stabilizer_correction_max": float(np.abs(recording.correction).max()),
        "snapshots": [t for t, _ in recording.snapshots],
    }
