"""Speed of ``stepover plan``: the planner in-process, its stages, and the whole command.

Prints, each beside its target (min and median of several runs, wall time and CPU time: the
machine may be shared, and on a loaded one the CPU time is the steadier figure; a command's
CPU time is its process's, user and system):
  - ``plan(sample)`` in-process after the imports (target <= 0.25 s on paper-15x5), and
    ``plan_motion`` alone (without reading the inputs and loading the robot), with one
    OpenBLAS thread as the command runs, and ``plan_motion`` with OpenBLAS's own default;
  - the cumulative time of each public stage of the pipeline in one profiled
    ``plan(sample, output=...)`` (cProfile, so the stages are found by name in the run
    itself and the breakdown follows the pipeline as it is);
  - ``python -m stepover_cli plan SAMPLE -o DIR`` as a subprocess (target <= 1.0 s), its
    start-up in layers (IMPORT_LAYERS: the interpreter, the libraries, SciPy, the package)
    and ``--help`` (target <= 0.3 s).

Run: python bench/bench_plan.py
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as the command runs (stepover_cli.entry)

import cProfile  # noqa: E402
import pstats  # noqa: E402
import resource  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from stepover_cli.api import plan  # noqa: E402
from stepover_cli.config import (  # noqa: E402
    load_obstacle,
    resolve_obstacle,
    resolve_profile,
    resolve_robot,
)
from stepover_cli.errors import InfeasibleError  # noqa: E402
from stepover_cli.planner.pipeline import plan_motion  # noqa: E402
from stepover_cli.robot import load_robot  # noqa: E402

SAMPLE = "paper-15x5"
OTHER_SAMPLES = ("yawed-15x5", "paper-20x5")
RUNS = 7
COMMAND_RUNS = 5
TARGET_IN_PROCESS = 0.25
TARGET_COMMAND = 1.0
TARGET_HELP = 0.3
STAGES = (
    ("planner/feasibility.py", "search"),
    ("planner/pipeline.py", "reference"),
    ("planner/preview_control.py", "track"),
    ("planner/pipeline.py", "preview_stages"),
    ("planner/whole_body.py", "solve_whole_body"),
    ("robot/posture.py", "com_positions"),
    ("robot/__init__.py", "solve_leg"),
    ("planner/multibody_zmp.py", "multibody_zmp"),
    ("planner/multibody_zmp.py", "velocities"),
    ("planner/preview_control.py", "correct"),
    ("planner/pipeline.py", "guards"),
    ("planner/pipeline.py", "check_joint_limits"),
    ("robot/geometry.py", "leg_and_sole_segments"),
    ("robot/posture.py", "frame_placements"),
    ("planner/pipeline.py", "motion_clearance"),
    ("planner/leg_clearance.py", "leg_clearance"),
    ("robot/model.py", "load_robot"),
    ("motion/writers.py", "write_motion"),
)
"""The public stage functions reported, (file in the package, function name)."""
DEFAULT_THREADS = f"""
import time
from stepover_cli.config import load_obstacle, resolve_obstacle, resolve_profile, resolve_robot
from stepover_cli.planner.pipeline import plan_motion
from stepover_cli.robot import load_robot
spec = load_obstacle(resolve_obstacle({SAMPLE!r}))
robot, profile = load_robot(resolve_robot(spec.robot)), resolve_profile(spec.profile)
for run in range({RUNS} + 1):
    start, cpu = time.perf_counter(), time.process_time()
    plan_motion(robot, spec.obstacle, profile)
    if run:
        print(time.perf_counter() - start, time.process_time() - cpu)
"""
"""plan_motion timed in a process of its own, where OpenBLAS picks its thread count."""


IMPORT_LAYERS = (
    ("the interpreter's own start-up", ("sys",)),
    ("+ numpy, Pinocchio, coal, PyYAML, click", ("numpy", "pinocchio", "coal", "yaml", "click")),
    ("+ scipy.linalg and scipy.interpolate", ("numpy", "pinocchio", "coal", "yaml", "click",
                                              "scipy.linalg", "scipy.interpolate")),
    ("+ the package's modules of the plan command", (
        "stepover_cli.cli", "stepover_cli.api", "stepover_cli.planner.pipeline",
        "stepover_cli.motion.writers")),
)
"""What the plan command's start-up is made of: each line imports its modules in a fresh
process (the interpreter and the libraries are a floor the package cannot lower)."""


def cpu_time() -> float:
    """CPU time (s), user and system, of this process and of its finished children."""
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def timings(function, runs: int) -> list[tuple[float, float]]:
    """Wall and CPU times (s) of ``runs`` calls of ``function``."""
    out = []
    for _ in range(runs):
        start, cpu = time.perf_counter(), cpu_time()
        function()
        out.append((time.perf_counter() - start, cpu_time() - cpu))
    return out


def line(label: str, runs: list[tuple[float, float]], target: float | None = None) -> str:
    """``label``: min and median of the wall and the CPU times of ``runs``, and the target
    if any."""
    wall, cpu = zip(*runs)
    text = (f"{label:52s} min {min(wall):6.3f} s  median {statistics.median(wall):6.3f} s  "
            f"(CPU {min(cpu):6.3f}, {statistics.median(cpu):6.3f} s)")
    return text + (f"  (target <= {target:.2f} s)" if target is not None else "")


def command(*args: str) -> list[float]:
    """Wall and CPU times of ``python -m stepover_cli ARGS`` run from the repository root."""
    def run():
        subprocess.run([sys.executable, "-m", "stepover_cli", *args], cwd=ROOT, check=True,
                       capture_output=True)
    return timings(run, COMMAND_RUNS)


def in_process() -> None:
    spec = load_obstacle(resolve_obstacle(SAMPLE))
    robot = load_robot(resolve_robot(spec.robot))
    profile = resolve_profile(spec.profile)
    plan(SAMPLE)
    print(line(f"plan({SAMPLE!r}) in-process, after the imports",
               timings(lambda: plan(SAMPLE), RUNS), TARGET_IN_PROCESS))
    print(line("  of which plan_motion",
               timings(lambda: plan_motion(robot, spec.obstacle, profile), RUNS)))
    default = subprocess.run(
        [sys.executable, "-c", DEFAULT_THREADS], cwd=ROOT, check=True, capture_output=True,
        text=True, env={k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"})
    print(line("  plan_motion with OpenBLAS's default threads",
               [tuple(map(float, row.split())) for row in default.stdout.splitlines()
                if row.strip()]))
    for name in OTHER_SAMPLES:
        print(line(f"plan({name!r}) in-process{' (refused)' if refused(name) else ''}",
                   timings(lambda n=name: refused(n), 2)))


def refused(name: str) -> bool:
    """Plan the sample ``name``; whether the planner refuses it (InfeasibleError, exit 3:
    paper-20x5 is beyond HRP-2's legs, every candidate double support tried)."""
    try:
        plan(name)
    except InfeasibleError:
        return True
    return False


def stages() -> None:
    with tempfile.TemporaryDirectory() as folder:
        profiler = cProfile.Profile()
        profiler.enable()
        plan(SAMPLE, output=Path(folder) / SAMPLE)
        profiler.disable()
    stats = pstats.Stats(profiler).stats

    def cumulative(path: str, function: str) -> tuple[int, float] | None:
        found = [(calls, seconds) for (file, _, name), (_, calls, _, seconds, _)
                 in stats.items() if name == function and file.endswith(path)]
        return found[0] if found else None

    print(f"stages of one profiled plan({SAMPLE!r}, output=...), cumulative (profiling slows "
          f"Python code; the whole call {cumulative('api.py', 'plan')[1]:.3f} s):")
    for path, function in STAGES:
        label = f"{path.removesuffix('.py').replace('/', '.')}.{function}"
        found = cumulative(path, function)
        print(f"  {label:56s} " + ("(not called)" if found is None else
                                    f"{found[1] * 1000:7.1f} ms  {found[0]:5d} calls"))


def whole_command() -> None:
    with tempfile.TemporaryDirectory() as folder:
        print(line(f"python -m stepover_cli plan {SAMPLE} -o DIR",
                   command("plan", SAMPLE, "-o", str(Path(folder) / SAMPLE)), TARGET_COMMAND))
    print(line("python -m stepover_cli --help", command("--help"), TARGET_HELP))
    for label, modules in IMPORT_LAYERS:
        print(line(f"  {label}", timings(lambda modules=modules: subprocess.run(
            [sys.executable, "-c", "import " + ", ".join(modules)], cwd=ROOT, check=True),
            COMMAND_RUNS)))

if __name__ == "__main__":
    in_process()
    stages()
    whole_command()
