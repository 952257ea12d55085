"""Plan benchmark: wall time of `stepover plan` on each sample and in-process time per stage.

Targets (issue "stepover plan"): the whole plan of paper-15x5 under 1 s of wall time including
start-up, the in-process planning under 0.2 s. Prints the measured figures.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SAMPLES = ("paper-15x5", "yawed-15x5", "paper-20x5")


def best(fn, repeat=3):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        value = fn()
        times.append(time.perf_counter() - start)
    return min(times), value


def wall_times() -> None:
    exe = Path(sys.executable).with_name("stepover")
    for name in SAMPLES:
        with tempfile.TemporaryDirectory() as out:
            start = time.perf_counter()
            proc = subprocess.run([str(exe), "plan", str(ROOT / "samples" / f"{name}.yaml"),
                                   "-o", out], capture_output=True, text=True)
            wall = time.perf_counter() - start
        print(f"stepover plan {name:12s} wall {wall:6.2f} s  exit {proc.returncode}")


def stages() -> None:
    from stepover_cli.config import load_obstacle, resolve_profile, resolve_robot
    from stepover_cli.planner import pipeline as P
    from stepover_cli.planner.preview_control import track
    from stepover_cli.robot import load_robot

    spec = load_obstacle(ROOT / "samples" / "paper-15x5.yaml")
    t_load, robot = best(lambda: load_robot(resolve_robot(spec.robot)), 1)
    profile = resolve_profile(spec.profile)
    t_total, plan = best(lambda: P.plan_motion(robot, spec.obstacle, profile))
    ds, crossing = plan.double_support, plan.crossing
    walking_root_height = P.standing(robot).root_height
    gains = P.gains(profile.preview)
    problem = P.feasibility_problem(robot, profile, crossing, walking_root_height,
                                    plan.delta_table)
    t_feas, _ = best(lambda: P.search(robot, problem, 1))
    t_steps, steps = best(lambda: P.footsteps(ds, profile))
    pad = P.padding(profile.preview, gains)
    t_ref, ref = best(lambda: P.reference(robot, profile, crossing.box, ds, steps,
                                          walking_root_height, pad))
    t_stage1, stage1 = best(lambda: track(gains, ref.zmp))
    t_stages, result = best(lambda: P.preview_stages(robot, gains, profile.preview, ref, stage1,
                                                     ref.body), 1)
    keep = slice(pad, None)
    t_guards, _ = best(lambda: P.guards(robot, spec.obstacle, crossing.box, result.q[keep],
                                        ref.times[keep], steps), 1)
    print(f"in-process plan of paper-15x5 ({plan.motion.duration:.1f} s of motion): "
          f"{t_total:.3f} s (robot load {t_load:.3f} s, not included)")
    for label, value in (("feasibility search", t_feas), ("footsteps", t_steps),
                         ("reference: ZMP, foot splines, body", t_ref),
                         ("preview stage 1", t_stage1),
                         ("IK + multibody ZMP + stage 2 passes", t_stages),
                         ("guards: joint limits, clearance", t_guards)):
        print(f"  {label:38s} {value * 1000:8.1f} ms")


if __name__ == "__main__":
    wall_times()
    stages()
