"""Speed of ``stepover verify`` on the paper-15x5 sample: seconds of wall time per second of
motion (target: under 1 on one core), for the whole verification (simulation, measurements,
report and figures).

Run: python bench/bench_verify.py
"""

import tempfile
import time
from pathlib import Path

from stepover_cli import plan
from stepover_cli.config import resolve_profile
from stepover_cli.verification import verify_motion

SAMPLE = Path(__file__).resolve().parents[1] / "samples" / "paper-15x5.yaml"


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        motion = Path(folder) / "paper-15x5"
        duration = plan(SAMPLE, output=motion).motion.duration
        settings = resolve_profile("paper").verify
        start = time.perf_counter()
        report = verify_motion(motion, progress=False)
        wall = time.perf_counter() - start
    simulated = settings.settle_time + report.run["simulated_time"]
    print(f"verify paper-15x5: {duration:.2f} s of motion, {simulated:.2f} s simulated at "
          f"{settings.sim_rate:.0f} Hz, {wall:.2f} s wall")
    print(f"{wall / duration:.3f} s of wall time per second of motion "
          f"({wall / simulated:.3f} per simulated second); passed: {report.passed}")


if __name__ == "__main__":
    main()
