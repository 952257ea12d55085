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

import numpy as np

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
    from stepover_cli.planner.footsteps import Timing, plan_footsteps, zmp_reference
    from stepover_cli.planner.preview_control import preview_gains, track
    from stepover_cli.planner.trajectories import body_motion, feet_motion
    from stepover_cli.robot import load_robot

    spec = load_obstacle(ROOT / "samples" / "paper-15x5.yaml")
    t_load, robot = best(lambda: load_robot(resolve_robot(spec.robot)), 1)
    profile = resolve_profile(spec.profile)
    t_total, plan = best(lambda: P.plan_motion(robot, spec.obstacle, profile))
    pre, over, walk, sole = profile.preview, profile.step_over, profile.walking, robot.config.sole
    gains = preview_gains(pre.com_height, pre.dt, pre.preview_time, pre.q_error, pre.r_input)
    ds, crossing = plan.double_support, plan.crossing
    problem = P.feasibility_problem(robot, profile, crossing, float(plan.motion.hip_height[0]),
                                    plan.delta_table)
    t_feas, _ = best(lambda: P.search(robot, problem, 1))
    t_steps, steps = best(lambda: plan_footsteps(
        ds, walk.step_length, walk.step_width,
        Timing(walk.single_support, walk.double_support),
        Timing(over.single_support, over.double_support), walk.start_duration,
        walk.end_duration, walk.recovery_steps))
    times = np.arange(int(round(steps.duration / pre.dt)) + 1) * pre.dt
    settings = P.swing_settings(robot, profile)
    t_zmp, zmp = best(lambda: zmp_reference(steps, times, sole.centre_x, True))
    t_feet, feet = best(lambda: feet_motion(steps, times, crossing.box, settings))
    body = body_motion(steps, times, feet, float(plan.motion.hip_height[0]), ds.hip_height,
                       ds.waist_yaw - crossing.box.yaw, over.chest_pitch, over.arm_pitch_back)
    t_stage1, stage1 = best(lambda: track(gains, zmp))
    joints = P.upper_body_joints(robot, body, len(times))
    t_stages, _ = best(lambda: P.preview_stages(robot, gains, pre, zmp, stage1, body, feet,
                                                joints), 1)
    print(f"in-process plan of paper-15x5 ({plan.motion.duration:.1f} s of motion): "
          f"{t_total:.3f} s (robot load {t_load:.3f} s, not included)")
    for label, value in (("feasibility search", t_feas), ("footsteps", t_steps),
                         ("ZMP reference", t_zmp), ("foot splines", t_feet),
                         ("preview stage 1", t_stage1),
                         ("IK + multibody ZMP + stage 2 passes", t_stages)):
        print(f"  {label:38s} {value * 1000:8.1f} ms")


if __name__ == "__main__":
    wall_times()
    stages()
