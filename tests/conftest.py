"""Shared fixtures: the HRP-2 model and the paper's sample planned once per session, and the
simulations of a test run shared by the tests that verify the same motion."""

import fcntl
import hashlib
import os
import pickle
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ROOT / "samples"


@pytest.fixture(scope="session")
def hrp2():
    from stepover_cli.config import resolve_robot
    from stepover_cli.robot import load_robot

    return load_robot(resolve_robot("hrp2"))


@pytest.fixture
def hrp2_yaml(tmp_path):
    """A writer of HRP-2's robot.yaml edited by ``change`` (a function of its mapping), beside
    HRP-2's URDF, into tmp_path; it returns the file's path."""
    def write(change) -> Path:
        config = yaml.safe_load((ROOT / "robots" / "hrp2" / "robot.yaml").read_text(
            encoding="utf-8"))
        config["urdf"] = str(ROOT / "robots" / "hrp2" / "hrp2.urdf")
        change(config)
        path = tmp_path / "robot.yaml"
        path.write_text(yaml.safe_dump(config), encoding="utf-8")
        return path

    return write


@pytest.fixture(scope="session")
def paper_plan(tmp_path_factory):
    """samples/paper-15x5.yaml planned and written to a motion directory, once a test run
    (once a worker with pytest-xdist); tests that write into it work on copies."""
    from stepover_cli import plan

    out = tmp_path_factory.mktemp("paper-15x5") / "paper-15x5"
    return plan(SAMPLES / "paper-15x5.yaml", output=out), out


@pytest.fixture(scope="session")
def yawed_plan(tmp_path_factory):
    """samples/yawed-15x5.yaml planned and written to a motion directory, once."""
    from stepover_cli import plan

    out = tmp_path_factory.mktemp("yawed-15x5") / "yawed-15x5"
    return plan(SAMPLES / "yawed-15x5.yaml", output=out), out


def _run_folder(tmp_path_factory) -> Path:
    """The temporary folder of this test run, shared by its pytest-xdist workers."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def _simulation_key(motion, config, settings) -> str:
    """What the simulation of ``motion`` depends on: the played samples, the obstacle, the
    footsteps (the snapshot times), the robot (wherever its files are) and its URDF, the
    verify settings."""
    digest = hashlib.sha256()
    for array in (motion.times, motion.pos, motion.waist, motion.motion.zmp_ref):
        digest.update(np.ascontiguousarray(array, dtype=float).tobytes())
    digest.update(repr((motion.record.obstacle, motion.record.footsteps,
                        replace(config, path=""), settings)).encode())
    digest.update(Path(config.urdf_path).read_bytes())
    return digest.hexdigest()


@pytest.fixture(scope="module")
def shared_simulation(tmp_path_factory):
    """While the module's tests run, the verification of a motion already simulated in this
    test run (the same samples, obstacle, robot and settings) takes that simulation's world
    and recording instead of simulating it again: PyBullet is deterministic, the same inputs
    give the same recording. Each simulation is stored in the run's temporary folder under a
    lock, so the tests of both xdist workers simulate the sample once a run; everything after
    the simulation (signals, checks, report, figures, the command line) runs as usual."""
    from stepover_cli.verification import run

    store = _run_folder(tmp_path_factory) / "simulations"
    store.mkdir(exist_ok=True)
    simulate = run._simulate

    def once(motion, config, settings, progress):
        stored = store / f"{_simulation_key(motion, config, settings)}.pickle"
        with open(stored.with_suffix(".lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if stored.exists():
                return pickle.loads(stored.read_bytes())
            result = simulate(motion, config, settings, progress)
            part = stored.with_suffix(".part")
            part.write_bytes(pickle.dumps(result))
            part.replace(stored)
            return result

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(run, "_simulate", once)
        yield
