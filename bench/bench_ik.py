"""Speed of the numerical leg IK: Unitree G1's plan, whose legs only the numerical IK solves.

Prints, min and median of RUNS runs, CPU (process) and wall time (the machine may be shared;
on a loaded one the CPU time is the steadier figure):
  - ``plan("g1-10x5")`` in-process after the imports and a first plan (robot loaded);
  - the part of it spent in the numerical IK (``solve_numerical``, every call), and the leg
    chain evaluations (Pinocchio's sole placement and Jacobian) it made.

Run: python bench/bench_ik.py
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as the command runs (stepover_cli.entry)

import statistics  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import pinocchio as pin  # noqa: E402

import stepover_cli.robot as robot_layer  # noqa: E402
import stepover_cli.robot.leg_ik as leg_ik  # noqa: E402
from stepover_cli.api import plan  # noqa: E402

SAMPLE = "g1-10x5"
RUNS = 5


class Meter:
    """CPU time inside the numerical IK and the chain evaluations it made, per plan."""

    def __init__(self):
        self.seconds, self.evaluations = 0.0, 0
        solve, evaluate = leg_ik.solve_numerical, leg_ik._evaluate

        def timed_solve(*args, **kwargs):
            start = time.process_time()
            try:
                return solve(*args, **kwargs)
            finally:
                self.seconds += time.process_time() - start

        def counted_evaluate(model, data, frame, theta, rows, sole, jacobian):
            self.evaluations += len(rows)
            return evaluate(model, data, frame, theta, rows, sole, jacobian)

        robot_layer.solve_numerical = timed_solve
        leg_ik._evaluate = counted_evaluate

    def reset(self) -> None:
        self.seconds, self.evaluations = 0.0, 0


def figures(values: list[float]) -> str:
    return f"min {min(values):.2f} s, median {statistics.median(values):.2f} s"


def main() -> None:
    meter = Meter()
    plan(SAMPLE)
    cpu, wall, ik, evaluations = [], [], [], 0
    for _ in range(RUNS):
        meter.reset()
        start_cpu, start_wall = time.process_time(), time.perf_counter()
        plan(SAMPLE)
        cpu.append(time.process_time() - start_cpu)
        wall.append(time.perf_counter() - start_wall)
        ik.append(meter.seconds)
        evaluations = meter.evaluations
    print(f"plan({SAMPLE!r}) (Unitree G1, numerical leg IK), {RUNS} runs, Pinocchio "
          f"{pin.__version__}:")
    print(f"  CPU  {figures(cpu)}")
    print(f"  wall {figures(wall)}")
    print(f"  of which the numerical leg IK (CPU) {figures(ik)}; "
          f"{evaluations} leg chain evaluations per plan")


if __name__ == "__main__":
    main()
