"""Motions for the verification tests: the paper's sample, planned once per test module, and
copies of it broken on purpose."""

import json
import shutil
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from stepover_cli.motion.hrpsys import read_sequence, write_sequence
from stepover_cli.motion.readers import read_record
from stepover_cli.motion.record import PlanRecord


@pytest.fixture(scope="session")
def sample_motion(paper_plan) -> Path:
    """The paper-15x5 sample as planned once for the test run (copy it before changing it)."""
    return paper_plan[1]


def copy_motion(directory: Path, name: str) -> Path:
    """A copy beside ``directory`` (same depth: plan.json's relative robot paths still hold)."""
    copy = directory.parent / name
    shutil.copytree(directory, copy)
    return copy


def write_record(directory: Path, record: PlanRecord) -> None:
    (directory / "plan.json").write_text(json.dumps(record.to_dict()))


def hrpsys_files(directory: Path) -> list[Path]:
    files = read_record(directory).files
    return [directory / name for name in (files.pos, files.zmp, files.waist)]


def speed_up(directory: Path, factor: float) -> None:
    """Play the motion ``factor`` times faster: every time divided by ``factor``."""
    for path in hrpsys_files(directory):
        times, values = read_sequence(path)
        write_sequence(path, times / factor, values)
    series = directory / "timeseries.csv"
    header, *rows = series.read_text().splitlines()
    table = np.loadtxt(rows, delimiter=",", ndmin=2)
    table[:, 0] /= factor
    np.savetxt(series, table, fmt="%.10g", delimiter=",", header=header, comments="")
    record = read_record(directory)
    write_record(directory, replace(
        record, dt=record.dt / factor, duration=record.duration / factor,
        footsteps=tuple(replace(f, t_start=f.t_start / factor, t_end=f.t_end / factor)
                        for f in record.footsteps)))


def move_obstacle(directory: Path, dx: float) -> None:
    """Move the obstacle by ``dx`` along x in plan.json (the simulation's obstacle)."""
    record = read_record(directory)
    x, y = record.obstacle.position
    write_record(directory, replace(record, obstacle=replace(record.obstacle,
                                                             position=(x + dx, y))))


def swing_joints(directory: Path, joints: list[str], amplitude: float, frequency: float,
                 start: float, end: float) -> float:
    """Add a sine (rad, Hz) to the named joints of the .pos file between ``start`` and ``end``
    (s), zero at both ends; returns its peak velocity (rad/s)."""
    path = hrpsys_files(directory)[0]
    names = read_record(directory).joint_names
    times, q = read_sequence(path)
    inside = (times >= start) & (times <= end)
    periods = np.floor((end - start) * frequency)
    wave = amplitude * np.sin(2 * np.pi * frequency * (times - start))
    wave[~inside | (times > start + periods / frequency)] = 0.0
    for name in joints:
        q[:, names.index(name)] += wave
    write_sequence(path, times, q)
    return 2 * np.pi * frequency * abs(amplitude)


def stand_still(directory: Path, duration: float) -> None:
    """Turn the motion into ``duration`` s of standing in its first posture."""
    record = read_record(directory)
    count = int(round(duration / record.dt)) + 1
    for path in hrpsys_files(directory):
        times, values = read_sequence(path)
        write_sequence(path, record.dt * np.arange(count), values[[0] * count])
    series = directory / "timeseries.csv"
    header, first, *_ = series.read_text().splitlines()
    table = np.tile(np.array(first.split(","), dtype=float), (count, 1))
    table[:, 0] = record.dt * np.arange(count)
    np.savetxt(series, table, fmt="%.10g", delimiter=",", header=header, comments="")
    write_record(directory, replace(
        record, duration=duration, swings=(),
        footsteps=tuple(f for f in record.footsteps if not f.swings)))


def turn_joints(directory: Path, offsets: dict[str, float], start: float, end: float) -> None:
    """Add ``offsets`` (rad) to the named joints of the .pos file, ramped in linearly from
    ``start`` to ``end`` (s) and held to the last sample."""
    path = hrpsys_files(directory)[0]
    names = read_record(directory).joint_names
    times, q = read_sequence(path)
    ramp = np.clip((times - start) / (end - start), 0.0, 1.0)
    for name, offset in offsets.items():
        q[:, names.index(name)] += offset * ramp
    write_sequence(path, times, q)


def play_twice_as_fast(directory: Path) -> None:
    """The motion played twice as fast."""
    speed_up(directory, 2.0)


def move_obstacle_closer(directory: Path) -> None:
    """The obstacle 8 cm closer to the robot than planned: the legs crossing it strike it and
    the robot falls (near 9.7 s at 600 Hz, 1 kHz, 1.2 kHz and 2 kHz)."""
    move_obstacle(directory, -0.08)


def turn_wrist_fast(directory: Path) -> float:
    """The right wrist turned by 0.2 rad at 5 Hz while walking; its peak velocity (rad/s)."""
    return swing_joints(directory, ["RARM_JOINT4"], 0.2, 5.0, 3.0, 4.0)


def wave_arms(directory: Path) -> float:
    """Both arms swung +-0.4 rad at 1.5 Hz at the shoulder and elbow pitch joints, one period
    from 2.32 s, in the first single support (the right foot swinging, 0.8 m before the
    obstacle); their peak velocity (rad/s). The swing starts and stops at full speed: the
    saturated shoulders jerk the body, which tips on its stance foot; the robot walks on
    turned and short of its footholds, its first foot over the obstacle lands on it, and it
    falls (near 8.3 s at every rate tried from 600 Hz to 2 kHz, README: stepover verify)."""
    return swing_joints(directory, ["RARM_JOINT0", "LARM_JOINT0", "RARM_JOINT3", "LARM_JOINT3"],
                        0.4, 1.5, 2.32, 3.02)


def cross_feet(directory: Path) -> None:
    """Standing for 3 s, the hips turn both feet in by 0.6 rad until the toes cross."""
    stand_still(directory, 3.0)
    turn_joints(directory, {"RLEG_JOINT0": 0.6, "LLEG_JOINT0": -0.6}, 1.0, 2.5)


BROKEN = {"twice-as-fast": play_twice_as_fast, "obstacle-closer": move_obstacle_closer,
          "fast-wrist": turn_wrist_fast, "waving-arms": wave_arms, "feet-crossed": cross_feet}
"""The motions of test_verify_faults.py: each a copy of the sample broken by its function."""


def broken(sample: Path, name: str) -> Path:
    """A copy of ``sample`` named ``name``, broken by ``BROKEN[name]``."""
    directory = copy_motion(sample, name)
    BROKEN[name](directory)
    return directory
