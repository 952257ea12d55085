"""Outputs under hostile conditions: unwritable places, stale output, interrupts, two
writers; one line, the right exit code, nothing half-written, the previous output intact."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest


def test_an_unwritable_output_fails_before_planning(stepover):
    result = stepover("plan", "paper-15x5", "-o", "/proc/stepover-motion", "--json")
    assert result.exit_code == 2 and "/proc/stepover-motion" in result.json["error"]


def test_a_folder_of_other_files_is_never_replaced(stepover, tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    result = stepover("plan", "paper-15x5", "-o", tmp_path)
    assert result.exit_code == 2
    assert (tmp_path / "notes.txt").read_text() == "mine"


def test_replanning_removes_the_old_motion_and_its_derived_output(stepover, paper_plan,
                                                                  tmp_path):
    import shutil

    _, planned = paper_plan
    motion = tmp_path / "m"
    shutil.copytree(planned, motion, ignore=shutil.ignore_patterns("plots"))
    (motion / "verify").mkdir(exist_ok=True)
    (motion / "verify" / "report.json").write_text(json.dumps({"passed": True}))
    result = stepover("plan", "paper-15x5", "-o", motion, "--name", "other")
    assert result.exit_code == 0
    assert sorted(p.name for p in motion.iterdir()) == [
        "other.pos", "other.waist", "other.zmp", "plan.json", "profile.yaml",
        "timeseries.csv"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m"]


def test_plot_refuses_a_folder_of_other_files(stepover, paper_plan, tmp_path):
    _, motion = paper_plan
    (tmp_path / "keep.txt").write_text("mine")
    result = stepover("plot", motion, "-o", tmp_path)
    assert result.exit_code == 2 and (tmp_path / "keep.txt").is_file()


def _command(*args):
    return [sys.executable, "-m", "stepover_cli", *map(str, args)]


@pytest.mark.parametrize("delay", [0.3, 1.0, 1.6])
def test_sigterm_leaves_no_debris_and_the_previous_output(tmp_path, delay):
    motion = tmp_path / "m"
    first = subprocess.run(_command("plan", "paper-15x5", "-o", motion), capture_output=True)
    assert first.returncode == 0
    before = {p.name: p.read_bytes() for p in motion.iterdir()}
    run = subprocess.Popen(_command("plan", "paper-15x5", "-o", motion, "--name", "second"),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    time.sleep(delay)
    run.send_signal(signal.SIGTERM)
    _, err = run.communicate(timeout=60)
    # 143: the run stopped itself; -15: the signal came after its work, as it was exiting
    # (a shell reports both as 143).
    assert run.returncode in (0, 128 + signal.SIGTERM, -signal.SIGTERM), err
    assert len(err.decode().strip().splitlines()) <= 1 and b"Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m"]
    after = {p.name: p.read_bytes() for p in motion.iterdir()}
    assert after == before or sorted(after) == [
        "plan.json", "profile.yaml", "second.pos", "second.waist", "second.zmp",
        "timeseries.csv"]


def test_a_second_writer_of_the_same_folder_gets_exit_2(tmp_path):
    motion = tmp_path / "m"
    lock = tmp_path / ".m.lock"
    holder = subprocess.Popen([sys.executable, "-c", (
        "import fcntl, os, sys, time\n"
        f"fd = os.open({str(lock)!r}, os.O_CREAT | os.O_RDWR)\n"
        "fcntl.flock(fd, fcntl.LOCK_EX)\nprint('locked', flush=True)\ntime.sleep(30)\n")],
        stdout=subprocess.PIPE)
    try:
        assert holder.stdout.readline().strip() == b"locked"
        second = subprocess.run(_command("plan", "paper-15x5", "-o", motion, "--json"),
                                capture_output=True)
        assert second.returncode == 2
        assert "another run" in json.loads(second.stdout)["error"]
        assert not motion.exists()
    finally:
        holder.kill()
        holder.wait()


def _cpu_seconds(pid: int) -> float:
    """User and system CPU time of process ``pid`` so far (Linux /proc)."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


@pytest.mark.parametrize("cpu_seconds", [0.15, 0.4, 0.8])
def test_an_interrupted_start_up_is_one_line(tmp_path, cpu_seconds):
    # Ctrl-C as a terminal sends it: with SIGINT's default action (a job started in the
    # background of a non-interactive shell inherits SIGINT ignored, and so would the command).
    run = subprocess.Popen(_command("plan", "paper-15x5", "-o", tmp_path / "m"),
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # Interrupted while it imports its libraries (compiled ones among them) or starts
    # planning: after so much of its own CPU time, whatever the load of the machine. Not
    # sooner: the interpreter's own start-up (its site packages, 0.03-0.1 s) ends a Ctrl-C in
    # Python's traceback before any of the command's code has run.
    while _cpu_seconds(run.pid) < cpu_seconds and run.poll() is None:
        time.sleep(0.01)
    run.send_signal(signal.SIGINT)
    _, err = run.communicate(timeout=60)
    assert run.returncode == 130, err
    assert err.decode().strip().splitlines() == ["stepover: interrupted"]
    assert not os.path.exists(tmp_path / "m")
