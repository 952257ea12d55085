"""Convergence of the verification's simulation settings: every check's figure at a candidate
rate against a 2 kHz reference, on the paper-15x5 sample and on the broken motions of
tests/verification/test_verify_faults.py (built the same way), with the tolerance of each
check and whether the verdicts agree.

The servo's position gain is scaled with the time step so that its time constant dt / kp
(3.3 ms at 1 kHz, kp = 0.3) stays that of the profile: a POSITION_CONTROL motor asks for
kp (q_d - q) / dt, so the same kp at another rate is another servo, not a finer simulation.
The LCP (Dantzig) solver is exact at each step: its iteration count does not enter.

Run: python bench/verify_convergence.py [RATE_HZ ...]      (default 400)
"""

import shutil
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

from stepover_cli import plan
from stepover_cli.config import resolve_profile
from stepover_cli.verification import verify_motion

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from tests.verification.conftest import (  # noqa: E402
    copy_motion,
    move_obstacle,
    speed_up,
    stand_still,
    swing_joints,
    turn_joints,
)

REFERENCE_RATE = 2000.0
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
    """The sample and its broken copies, as tests/verification/test_verify_faults.py makes them."""
    built = {"sample": sample}
    built["twice-as-fast"] = copy_motion(sample, "twice-as-fast")
    speed_up(built["twice-as-fast"], 2.0)
    built["obstacle-closer"] = copy_motion(sample, "obstacle-closer")
    move_obstacle(built["obstacle-closer"], -0.10)
    built["fast-wrist"] = copy_motion(sample, "fast-wrist")
    swing_joints(built["fast-wrist"], ["RARM_JOINT4"], 0.2, 5.0, 3.0, 4.0)
    built["waving-arms"] = copy_motion(sample, "waving-arms")
    swing_joints(built["waving-arms"], ["RARM_JOINT0", "LARM_JOINT0"], 0.5, 1.2, 4.8, 6.0)
    built["feet-crossed"] = copy_motion(sample, "feet-crossed")
    stand_still(built["feet-crossed"], 3.0)
    turn_joints(built["feet-crossed"], {"RLEG_JOINT0": 0.6, "LLEG_JOINT0": -0.6}, 1.0, 2.5)
    return built


def at_rate(rate: float):
    """The paper profile simulated at ``rate`` Hz, the servo's time constant kept."""
    profile = resolve_profile("paper")
    gain = profile.verify.position_gain * profile.verify.sim_rate / rate
    return replace(profile, verify=replace(profile.verify, sim_rate=rate, position_gain=gain))


def tolerance(name: str) -> float:
    return TOLERANCE.get(name, USE_TOLERANCE.get(name.split()[-1], 0.0))


def main() -> None:
    rates = [float(r) for r in sys.argv[1:]] or [400.0]
    with tempfile.TemporaryDirectory() as folder:
        sample = Path(folder) / "paper-15x5"
        plan(ROOT / "samples" / "paper-15x5.yaml", output=sample)
        runs = {}
        for name, directory in motions(sample).items():
            for rate in [REFERENCE_RATE, *rates]:
                report = verify_motion(directory, profile=at_rate(rate), progress=False)
                runs[name, rate] = {c.name: c for c in report.checks}
                shutil.rmtree(directory / "verify")
    print(f"| motion | check | {REFERENCE_RATE:.0f} Hz | "
          + " | ".join(f"{r:.0f} Hz" for r in rates) + " | tolerance | within, same verdict |")
    print("|---|---|---|" + "---|" * len(rates) + "---|---|")
    agree = True
    for (name, rate), checks in runs.items():
        if rate != REFERENCE_RATE:
            continue
        for check, ref in checks.items():
            others = [runs[name, r][check] for r in rates]
            ok = all(abs(o.value - ref.value) <= tolerance(check) and o.passed == ref.passed
                     for o in others)
            agree &= ok
            print(f"| {name} | {check} | {ref.value:.4g} {'pass' if ref.passed else 'FAIL'} | "
                  + " | ".join(f"{o.value:.4g} {'pass' if o.passed else 'FAIL'}"
                               for o in others)
                  + f" | {tolerance(check):g} {ref.unit} | {'yes' if ok else 'NO'} |")
    print(f"all within tolerance with the same verdicts: {agree}")


if __name__ == "__main__":
    main()
