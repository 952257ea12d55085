"""Speed of ``stepover verify`` on the paper-15x5 sample: seconds of wall time per second of
motion, for the whole command (a fresh process: start-up, simulation, measurements, checks,
report and figures), min and median of several runs, with the target beside it, and the
process's CPU time (which other work on a shared machine inflates less); then where the
time goes, stage by stage, in the process (min and median of each stage, wall).

Run: python bench/bench_verify.py [RUNS]
"""

import resource
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from functools import wraps
from pathlib import Path

from stepover_cli import plan
from stepover_cli.verification import playback, run
from stepover_cli.verification.bullet import pybullet

ROOT = Path(__file__).resolve().parents[1]
SAMPLE = ROOT / "samples" / "paper-15x5.yaml"
TARGET = 0.5
"""s of wall time per second of motion, the whole command (issue 10)."""
STAGES = (("read motion", run, "read_motion"), ("build world", run, "build_world"),
          ("settle", playback, "settle"), ("simulate", run, "simulate"),
          ("measure", run, "signals"), ("checks", run, "evaluate"),
          ("figures, report", run, "write_report"))
"""The stages timed in the process: each a function of the verification, looked up by name
at call time; "simulate" is reported without its "settle"."""
STEP = "stepSimulation"
"""PyBullet's step, timed inside "settle" and "simulate" (calls counted)."""


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def whole_command(motion: Path, runs: int) -> tuple[list[float], list[float]]:
    """Wall and CPU times (s) of ``python -m stepover_cli verify MOTION`` in a fresh process."""
    wall, cpu = [], []
    for _ in range(runs):
        start, used = time.perf_counter(), _children_cpu()
        subprocess.run([sys.executable, "-m", "stepover_cli", "verify", str(motion)], cwd=ROOT,
                       check=True, capture_output=True)
        wall.append(time.perf_counter() - start)
        cpu.append(_children_cpu() - used)
    return wall, cpu


def start_up(runs: int) -> list[float]:
    """Wall times (s) of a fresh process importing what ``stepover verify`` imports first."""
    code = "import stepover_cli.cli, stepover_cli.api, stepover_cli.verification.run"
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], cwd=ROOT, check=True)
        times.append(time.perf_counter() - start)
    return times


def counted(calls: list, function):
    """``function``, appending to ``calls`` at each call."""
    def wrapper(*args, **kwargs):
        calls.append(None)
        return function(*args, **kwargs)
    return wrapper


def stages(motion: Path, runs: int) -> dict[str, list[float]]:
    """Per-stage wall times (s) of ``runs`` in-process verifications, and their totals."""
    spent: dict[str, list[float]] = defaultdict(list)
    originals = {(module, name): getattr(module, name) for _, module, name in STAGES}

    def timed(label, function):
        @wraps(function)
        def wrapper(*args, **kwargs):
            start = time.perf_counter()
            try:
                return function(*args, **kwargs)
            finally:
                spent[label][-1] += time.perf_counter() - start
        return wrapper

    step, calls = pybullet.stepSimulation, []
    try:
        for label, module, name in STAGES + ((STEP, pybullet, STEP),):
            setattr(module, name, timed(label, getattr(module, name)))
        pybullet.stepSimulation = counted(calls, pybullet.stepSimulation)
        for _ in range(runs):
            for label, _, _ in STAGES + ((STEP, None, None),):
                spent[label].append(0.0)
            start = time.perf_counter()
            run.verify_motion(motion, progress=False)
            spent["total"].append(time.perf_counter() - start)
            spent["simulate"][-1] -= spent["settle"][-1]
    finally:
        for (module, name), function in originals.items():
            setattr(module, name, function)
        pybullet.stepSimulation = step
    spent["step calls"] = [len(calls) / runs]
    spent["other"] = [t - sum(spent[label][i] for label, _, _ in STAGES)
                      for i, t in enumerate(spent["total"])]
    return spent


def main() -> None:
    runs = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    with tempfile.TemporaryDirectory() as folder:
        motion = Path(folder) / "paper-15x5"
        duration = plan(SAMPLE, output=motion).motion.duration
        command, cpu = whole_command(motion, runs)
        imports = start_up(runs)
        spent = stages(motion, runs)
    best, middle = min(command), statistics.median(command)
    print(f"verify paper-15x5 ({duration:.2f} s of motion), whole command, {runs} runs: "
          f"min {best:.2f} s, median {middle:.2f} s")
    print(f"wall per second of motion: min {best / duration:.3f}, median "
          f"{middle / duration:.3f} (target <= {TARGET}): "
          f"{'met' if middle / duration <= TARGET else 'NOT met'}")
    print(f"CPU per second of motion: min {min(cpu) / duration:.3f}, median "
          f"{statistics.median(cpu) / duration:.3f}")
    print(f"  {'start-up and imports':22s} min {min(imports):6.3f} s  median "
          f"{statistics.median(imports):6.3f} s  (fresh process)")
    for label in [s[0] for s in STAGES] + ["other", "total"]:
        times = spent[label]
        print(f"  {label:22s} min {min(times):6.3f} s  median {statistics.median(times):6.3f} s"
              f"  ({statistics.median(times) / duration:.3f} per second of motion)")
    steps, times = spent["step calls"][0], spent[STEP]
    print(f"  of settle and simulate: {STEP} {steps:.0f} calls x "
          f"{1e6 * min(times) / steps:.0f} us (min) = {min(times):.3f} s, median "
          f"{statistics.median(times):.3f} s")


if __name__ == "__main__":
    main()
