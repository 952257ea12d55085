"""The step-over envelope's targets (the adaptive step-over), measured as a user measures them:
``stepover envelope --verify`` on the shipped HRP-2 model and paper profile, a local Dask
cluster of the CPU count.

Prints, for each target, how many of its obstacles plan and verify, the wall time, and every
cell that does not with its outcome and binding bound:
  - every obstacle 0.02-0.15 m high and 0.02-0.10 m wide, yawed -30, 0 and +30 deg and
    offset sideways by -0.10, 0 and +0.10 m;
  - the paper's simulation result, 0.20 m x 0.05 m;
  - beyond the paper: 0.25 m x 0.05 m, and boxes 0.20 m wide up to 0.10 m high;
  - the towering rule's blend between them: 0.21-0.25 m x 0.02-0.05 m.

Run: python bench/bench_envelope.py [OUTPUT_FOLDER]   (cells already in the folder are kept)
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGETS = (
    ("0.02-0.15 m x 0.02-0.10 m, yaw -30/0/30 deg, offset -0.10/0/0.10 m",
     ["--heights", "0.02,0.05,0.10,0.15", "--widths", "0.02,0.05,0.10",
      "--yaw-deg", "-30,0,30", "--lateral", "-0.1,0,0.1"]),
    ("the paper's simulation result, 0.20 m x 0.05 m", ["--heights", "0.20", "--widths", "0.05"]),
    ("0.25 m x 0.05 m", ["--heights", "0.25", "--widths", "0.05"]),
    ("the towering blend, 0.21-0.25 m x 0.02-0.05 m",
     ["--heights", "0.21,0.22,0.23,0.24,0.25", "--widths", "0.02,0.035,0.05"]),
    ("0.20 m wide, up to 0.10 m high", ["--heights", "0.02,0.05,0.10", "--widths", "0.20"]),
)


def run(folder: Path, options: list[str]) -> tuple[dict, float]:
    start = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "stepover_cli", "envelope", *options,
                           "--verify", "-o", str(folder), "--json"],
                          capture_output=True, text=True, check=False)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"stepover envelope failed ({done.returncode}): {done.stdout}"
                         f"{done.stderr}")
    return json.loads((folder / "envelope.json").read_text()), seconds


def report(title: str, summary: dict, seconds: float) -> None:
    results = summary["results"]
    verified = [r for r in results if r["outcome"] == "verified"]
    print(f"{title}: {len(verified)} of {len(results)} plan and verify "
          f"({seconds:.0f} s, {summary['computed']} computed)")
    for r in results:
        if r["outcome"] != "verified":
            print(f"    {r['height']:.2f} x {r['width']:.2f} m, yaw {r['yaw_deg']:+.0f} deg, "
                  f"offset {r['lateral']:+.2f} m: {r['outcome']}, {r['bound'] or '-'}")


def main() -> None:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(tempfile.mkdtemp(prefix="envelope"))
    for index, (title, options) in enumerate(TARGETS):
        summary, seconds = run(root / f"target{index}", options)
        report(title, summary, seconds)


if __name__ == "__main__":
    main()
