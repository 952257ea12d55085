"""stepover envelope on Dask: a local cluster of two workers, and an external scheduler with
its worker started as separate processes; results per cell, resumable."""

import csv
import json
import subprocess
import sys
import time
from pathlib import Path

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main

GRID = ["--heights", "0.12,0.60", "--widths", "0.05"]


def run(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def rows(folder: Path) -> dict[float, dict]:
    with open(folder / "envelope.csv", newline="") as stream:
        return {float(r["height"]): r for r in csv.DictReader(stream)}


def test_a_local_cluster_of_two_workers_plans_each_cell_and_resumes(tmp_path):
    out = tmp_path / "env"
    first = run("envelope", *GRID, "--workers", "2", "-o", out, "--json")
    assert first.exit_code == 0, first.output
    info = json.loads(first.stdout)
    assert info["engine"]["kind"] == "local" and info["engine"]["workers"] == 2
    assert info["cells"] == 2 and info["computed"] == 2
    table = rows(out)
    assert table[0.12]["outcome"] == "planned" and float(table[0.12]["step_length"]) > 0.3
    assert table[0.60]["outcome"] == "infeasible" and "collides" in table[0.60]["reason"]
    assert (out / "cells" / "h0.120-w0.050-yaw+0.0-y+0.000" / "plan.json").is_file()
    assert (out / "envelope.png").stat().st_size > 0
    again = json.loads(run("envelope", *GRID, "-o", out, "--json").stdout)
    assert again["computed"] == 0 and again["engine"] is None
    assert rows(out) == table


def test_another_profile_is_computed_again(tmp_path):
    out = tmp_path / "env"
    grid = ["--heights", "0.60", "--widths", "0.05", "--workers", "1", "-o", out, "--json"]
    assert json.loads(run("envelope", *grid).stdout)["computed"] == 1
    profile = tmp_path / "p.yaml"
    profile.write_text("margins:\n  height: 0.04\n")
    assert json.loads(run("envelope", *grid, "--profile", profile).stdout)["computed"] == 1


@pytest.fixture
def dask_cluster(tmp_path):
    """A Dask scheduler and one worker, each its own process, as on a real cluster."""
    bin_dir = Path(sys.executable).parent
    address_file = tmp_path / "scheduler.json"
    scheduler = subprocess.Popen(
        [bin_dir / "dask", "scheduler", "--host", "127.0.0.1", "--port", "0",
         "--no-dashboard", "--scheduler-file", address_file],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    worker = None
    try:
        for _ in range(300):
            if address_file.is_file() and address_file.read_text().strip():
                break
            time.sleep(0.1)
        address = json.loads(address_file.read_text())["address"]
        worker = subprocess.Popen(
            [bin_dir / "dask", "worker", address, "--nthreads", "1", "--nworkers", "1",
             "--no-dashboard"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        yield address
    finally:
        for process in (worker, scheduler):
            if process is not None:
                process.terminate()
                process.wait(timeout=30)


def test_an_external_scheduler_runs_the_cells_and_verifies(dask_cluster, tmp_path):
    out = tmp_path / "env"
    result = run("envelope", *GRID, "--scheduler", dask_cluster, "--verify", "-o", out,
                 "--json")
    assert result.exit_code == 0, result.output
    info = json.loads(result.stdout)
    assert info["engine"] == {"kind": "scheduler", "scheduler": dask_cluster, "workers": 1}
    table = rows(out)
    assert table[0.12]["outcome"] == "verified" and table[0.12]["verified"] == "True"
    assert table[0.60]["outcome"] == "infeasible"
    assert (out / "cells" / "h0.120-w0.050-yaw+0.0-y+0.000" / "verify" / "report.json").is_file()


def test_an_unreachable_scheduler_is_one_line_exit_2(tmp_path):
    result = run("envelope", *GRID, "--scheduler", "tcp://127.0.0.1:1", "-o", tmp_path / "e")
    assert result.exit_code == 2 and "--scheduler" in result.stderr
