"""Motions for the verification tests: the paper's sample, planned once per test module, and
copies of it broken on purpose."""

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from stepover_cli import plan
from stepover_cli.motion.hrpsys import read_sequence, write_sequence

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "samples" / "paper-15x5.yaml"


@pytest.fixture(scope="module")
def sample_motion(tmp_path_factory) -> Path:
    """The paper-15x5 sample planned into a fresh motion directory."""
    directory = tmp_path_factory.mktemp("motions") / "paper-15x5"
    plan(SAMPLE, output=directory)
    return directory


def copy_motion(directory: Path, name: str) -> Path:
    """A copy beside ``directory`` (same depth: plan.json's relative robot paths still hold)."""
    copy = directory.parent / name
    shutil.copytree(directory, copy)
    return copy


def read_plan(directory: Path) -> dict:
    return json.loads((directory / "plan.json").read_text())


def write_plan(directory: Path, document: dict) -> None:
    (directory / "plan.json").write_text(json.dumps(document))


def hrpsys_files(directory: Path) -> list[Path]:
    files = read_plan(directory)["files"]
    return [directory / files[key] for key in ("pos", "zmp", "waist")]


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
    document = read_plan(directory)
    document["dt"] /= factor
    document["duration"] /= factor
    for step in document["footsteps"]:
        step["t_start"] /= factor
        step["t_end"] /= factor
    write_plan(directory, document)


def move_obstacle(directory: Path, dx: float) -> None:
    """Move the obstacle by ``dx`` along x in plan.json (the simulation's obstacle)."""
    document = read_plan(directory)
    document["obstacle"]["position"][0] += dx
    write_plan(directory, document)


def swing_joints(directory: Path, joints: list[str], amplitude: float, frequency: float,
                 start: float, end: float) -> float:
    """Add a sine (rad, Hz) to the named joints of the .pos file between ``start`` and ``end``
    (s), zero at both ends; returns its peak velocity (rad/s)."""
    path = hrpsys_files(directory)[0]
    names = read_plan(directory)["joint_names"]
    times, q = read_sequence(path)
    inside = (times >= start) & (times <= end)
    periods = np.floor((end - start) * frequency)
    wave = amplitude * np.sin(2 * np.pi * frequency * (times - start))
    wave[~inside | (times > start + periods / frequency)] = 0.0
    for name in joints:
        q[:, names.index(name)] += wave
    write_sequence(path, times, q)
    return 2 * np.pi * frequency * amplitude


def stand_still(directory: Path, duration: float) -> None:
    """Turn the motion into ``duration`` s of standing in its first posture."""
    document = read_plan(directory)
    for path in hrpsys_files(directory):
        times, values = read_sequence(path)
        count = int(round(duration / document["dt"])) + 1
        write_sequence(path, document["dt"] * np.arange(count), values[[0] * count])
    series = directory / "timeseries.csv"
    header, first, *_ = series.read_text().splitlines()
    table = np.tile(np.array(first.split(","), dtype=float), (count, 1))
    table[:, 0] = document["dt"] * np.arange(count)
    np.savetxt(series, table, fmt="%.10g", delimiter=",", header=header, comments="")
    document["duration"] = duration
    document["footsteps"] = [s for s in document["footsteps"] if s["kind"] == "initial"]
    write_plan(directory, document)
