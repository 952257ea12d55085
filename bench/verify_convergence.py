"""Convergence of the verification's simulation settings: every check's figure at candidate
rates against a 2 kHz, 200-iteration reference, on the paper-15x5 sample and on the broken
motions of tests/verification/test_verify_faults.py (built by the same functions of
tests/verification/conftest.py), with the tolerance of each check and whether the verdicts
agree.

The servo's position gain is scaled with the time step so that its time constant dt / kp
(3.3 ms: kp = 0.5 at 600 Hz, 0.3 at 1 kHz) stays that of the profile: a POSITION_CONTROL
motor asks for kp (q_d - q) / dt, so the same kp at another rate is another servo, not a
finer simulation. The reference also asks the solver for 200 iterations: the LCP (Dantzig)
solver is exact at each step and does not iterate, so its figures are those of the default
(checked: 1, 50 and 200 iterations give the same checks and timeseries.csv, to the
bit).

Criteria, per motion and candidate rate: every check's verdict the reference's; every figure
within its tolerance on the motions that stay up without a contact between the robot's own
links (the sample, the fast wrist); the others (a fall, the feet pushing each other) are
chaotic after the fault: their figures are listed, and the fall time compared.

Run: python bench/verify_convergence.py [RATE_HZ ...]      (default 600 1000)
"""

import shutil
import sys
import tempfile
import time
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

from stepover_cli import plan
from stepover_cli.config import resolve_profile
from stepover_cli.verification import run, verify_motion
from stepover_cli.verification.bullet import pybullet

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from tests.verification.conftest import BROKEN, broken  # noqa: E402

REFERENCE_RATE = 2000.0
REFERENCE_ITERATIONS = 200
FELL = "fell at"
"""The key of a run's fall time (s, None when it stayed up) among its checks."""
STEADY = ("sample", "fast-wrist")
"""The motions whose figures must converge: up to the end, no self contact."""
TOLERANCE = {
    "root height error": 0.005, "root tilt": 0.01, "final stance": 0.0, "obstacle contact": 0.05,
    "obstacle clearance": 0.002, "self collision": 0.05, "foot contact lost": 0.05,
    "support margin": 0.005, "ZMP error RMS": 0.002, "ZMP error max": 0.01,
    "sole below ground": 0.001, "stance slip": 0.002, "final foot error": 0.005,
    "touch-down force": 0.1, "knee angle": 0.01,
}
"""Largest |candidate - reference| of each check, in its unit; joint use checks: 2 points of
position use, 5 of velocity and torque use (%)."""
USE_TOLERANCE = {"position": 2.0, "velocity": 5.0, "torque": 5.0}


def motions(sample: Path) -> dict[str, Path]:
    """The sample and its broken copies, by the builders of tests/verification/conftest.py
    that test_verify_faults.py verifies."""
    return {"sample": sample} | {name: broken(sample, name) for name in BROKEN}


def at_rate(rate: float):
    """The paper profile simulated at ``rate`` Hz, the servo's time constant kept."""
    profile = resolve_profile("paper")
    gain = profile.verify.position_gain * profile.verify.sim_rate / rate
    return replace(profile, verify=replace(profile.verify, sim_rate=rate, position_gain=gain))


@contextmanager
def solver_iterations(count: int):
    """Worlds built inside the block ask the solver for ``count`` iterations."""
    build = run.build_world

    def built(*args, **kwargs):
        world = build(*args, **kwargs)
        pybullet.setPhysicsEngineParameter(numSolverIterations=count,
                                           physicsClientId=world.client)
        return world

    run.build_world = built
    try:
        yield
    finally:
        run.build_world = build


def verified(directory: Path, rate: float) -> tuple[dict, float]:
    """The checks (by name) of ``directory`` simulated at ``rate`` Hz, and the CPU time (s);
    the reference rate with the reference's solver iterations."""
    iterations = REFERENCE_ITERATIONS if rate == REFERENCE_RATE else None
    start = time.process_time()
    with solver_iterations(iterations) if iterations else _nothing():
        report = verify_motion(directory, profile=at_rate(rate), progress=False)
    spent = time.process_time() - start
    shutil.rmtree(directory / "verify")
    return {c.name: c for c in report.checks} | {FELL: report.run["fell_at"]}, spent


@contextmanager
def _nothing():
    yield


def tolerance(name: str) -> float:
    return TOLERANCE.get(name, USE_TOLERANCE.get(name.split()[-1], 0.0))


def _cell(check) -> str:
    return f"{check.value:.4g} {'pass' if check.passed else 'FAIL'}"


def table(runs: dict, rates: list[float]) -> None:
    """Every check of every motion at the reference and the candidate rates."""
    print(f"| motion | check | {REFERENCE_RATE:.0f} Hz | "
          + " | ".join(f"{r:.0f} Hz" for r in rates) + " | tolerance |")
    print("|---|---|---|" + "---|" * len(rates) + "---|")
    for (name, rate), checks in runs.items():
        if rate != REFERENCE_RATE:
            continue
        for check, ref in checks.items():
            if check == FELL:
                continue
            print(f"| {name} | {check} | {_cell(ref)} | "
                  + " | ".join(_cell(runs[name, r][check]) for r in rates)
                  + f" | {tolerance(check):g} {ref.unit} |")


def summary(runs: dict, rates: list[float]) -> bool:
    """Per motion and rate: verdicts that differ, figures outside tolerance, fall time;
    whether every criterion holds at every rate."""
    print("| motion | rate | verdicts differing | figures outside tolerance | fell at (s) |")
    print("|---|---|---|---|---|")
    agree = True
    for (name, rate), checks in runs.items():
        if rate == REFERENCE_RATE:
            continue
        ref = runs[name, REFERENCE_RATE]
        named = [c for c in checks if c != FELL]
        flipped = [c for c in named if checks[c].passed != ref[c].passed]
        outside = [c for c in named if abs(checks[c].value - ref[c].value) > tolerance(c)]
        agree &= not flipped and (name not in STEADY or not outside)
        fell = [ref[FELL], checks[FELL]]
        print(f"| {name} | {rate:.0f} Hz | {', '.join(flipped) or 'none'} | "
              f"{', '.join(outside) or 'none'}{'' if name in STEADY else ' (not required)'} | "
              + " against ".join("-" if t is None else f"{t:.3f}" for t in fell[::-1]) + " |")
    return agree


def main() -> None:
    rates = [float(r) for r in sys.argv[1:]] or [600.0, 1000.0]
    with tempfile.TemporaryDirectory() as folder:
        sample = Path(folder) / "paper-15x5"
        plan(ROOT / "samples" / "paper-15x5.yaml", output=sample)
        runs, cpu = {}, {}
        for name, directory in motions(sample).items():
            for rate in [REFERENCE_RATE, *rates]:
                runs[name, rate], cpu[name, rate] = verified(directory, rate)
    table(runs, rates)
    print()
    agree = summary(runs, rates)
    print(f"\nsame verdicts everywhere, steady motions within tolerance: {agree}")
    for rate in [REFERENCE_RATE, *rates]:
        print(f"{rate:.0f} Hz: verify CPU " + ", ".join(
            f"{name} {cpu[name, r]:.1f} s" for name, r in cpu if r == rate))


if __name__ == "__main__":
    main()
