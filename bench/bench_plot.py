"""Plot benchmark: wall time of the whole `stepover plot` command on the paper-15x5 sample
(all figures, start-up included) and the in-process time of each figure.

Target (issue "fast enough to search"): `stepover plot` under 2 s of wall time on a 2-core
machine. Prints min and median of several runs (the machine may be shared), the target beside,
and the CPU time beside the wall time (the command's: its own and its figure workers'; which
other work on a shared machine inflates less).

Run: python bench/bench_plot.py
"""

from __future__ import annotations

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
SAMPLE = ROOT / "samples" / "paper-15x5.yaml"
RUNS = 7
TARGET_COMMAND = 2.0


def summary(times: list[float]) -> str:
    return f"min {min(times):6.3f} s  median {statistics.median(times):6.3f} s"


def _children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def whole_command(motion: Path) -> None:
    times, cpu = [], []
    for _ in range(RUNS):
        start, used = time.perf_counter(), _children_cpu()
        proc = subprocess.run([sys.executable, "-m", "stepover_cli", "plot", str(motion)],
                              cwd=ROOT, capture_output=True, text=True)
        times.append(time.perf_counter() - start)
        cpu.append(_children_cpu() - used)
        if proc.returncode:
            sys.exit(f"stepover plot failed ({proc.returncode}): {proc.stderr}")
    print(f"stepover plot paper-15x5, all figures, {RUNS} runs: {summary(times)}  "
          f"(target <= {TARGET_COMMAND:.1f} s)")
    print(f"  CPU of the command and its workers: {summary(cpu)}")


def per_figure(motion: Path) -> None:
    from stepover_cli.motion.readers import read_motion
    from stepover_cli.plot.render import DRAWERS, Job
    from stepover_cli.plot.scene import load_scene
    from stepover_cli.robot import load_robot

    start = time.perf_counter()
    scene = load_scene(read_motion(motion))
    robot = load_robot(scene.robot)
    print(f"in-process, one process: read the motion, scene and robot "
          f"{1000 * (time.perf_counter() - start):7.1f} ms")
    with tempfile.TemporaryDirectory() as folder:
        job = Job(scene, robot, Path(folder), "png")
        for name in DRAWERS:
            times, cpu = [], []
            for _ in range(RUNS):
                start, used = time.perf_counter(), time.process_time()
                job.draw(name)
                times.append(time.perf_counter() - start)
                cpu.append(time.process_time() - used)
            print(f"  {name:14s} build, draw, save, describe  {summary(times)}  "
                  f"CPU {summary(cpu)}")


def main() -> None:
    from stepover_cli import plan

    print("load average (1, 5, 15 min): " + " ".join(f"{v:.2f}" for v in os.getloadavg()))
    with tempfile.TemporaryDirectory() as folder:
        motion = Path(folder) / "paper-15x5"
        plan(SAMPLE, output=motion)
        whole_command(motion)
        per_figure(motion)


if __name__ == "__main__":
    main()
