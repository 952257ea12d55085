"""Shared fixtures: the HRP-2 model and the paper's sample planned once per session."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ROOT / "samples"


@pytest.fixture(scope="session")
def hrp2():
    from stepover_cli.config import resolve_robot
    from stepover_cli.robot import load_robot

    return load_robot(resolve_robot("hrp2"))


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
