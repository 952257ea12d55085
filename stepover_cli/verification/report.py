"""The verification report in MOTION_DIR/verify/: report.json, report.md, timeseries.csv and
the figures, written into a staging folder and moved in whole."""

from __future__ import annotations

import io
import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import replaced_directory
from .checks import Check
from .signals import Signals

FIGURES = (("ZMP, measured against planned", "zmp.png"),
           ("Vertical contact force per foot", "contact_forces.png"),
           ("Torque use per joint group", "torque_use.png"),
           ("The simulated robot passing the obstacle (every 0.64 s)", "snapshots.png"))
SIGNIFICANT = 9
"""Significant digits of the figures in report.json."""


def _number(value):
    """A JSON-ready number: rounded, NaN and infinities as None."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (float, np.floating)):
        return float(f"{value:.{SIGNIFICANT}g}") if math.isfinite(value) else None
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, dict):
        return {k: _number(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_number(v) for v in value]
    return value


@dataclass(frozen=True)
class VerifyReport:
    """The verdict: ``passed`` when every check passes; ``settings`` the simulation's (rate,
    gains, friction, stabilizer, times, versions); ``run`` facts of the run (simulated time,
    fall, touch-downs, tracking); ``files`` written in MOTION_DIR/verify/."""

    passed: bool
    checks: tuple[Check, ...]
    settings: dict
    run: dict = field(default_factory=dict)
    files: tuple[Path, ...] = ()

    def failed(self) -> tuple[Check, ...]:
        """The checks that failed."""
        return tuple(c for c in self.checks if not c.passed)

    def to_dict(self) -> dict:
        """The content of report.json (deterministic: no time stamps, no absolute paths)."""
        return _number({"format": "stepover-verify/1", "passed": self.passed,
                        "failed": [c.name for c in self.failed()],
                        "checks": [asdict(c) for c in self.checks],
                        "settings": self.settings, "run": self.run,
                        "files": sorted(p.name for p in self.files)})


def timeseries_csv(s: Signals, joint_names: list[str]) -> str:
    """The measured signals, one row per sample (world frame, SI)."""
    columns = {"t": s.times}
    for i, name in enumerate(("x", "y", "z")):
        columns[f"root_{name}"] = s.root_xyz[:, i]
    for i, name in enumerate(("roll", "pitch", "yaw")):
        columns[f"root_{name}"] = s.root_rpy[:, i]
    for i, name in enumerate("xyz"):
        columns[f"com_{name}"] = s.com[:, i]
    for i, name in enumerate("xy"):
        columns[f"zmp_{name}"] = s.zmp[:, i]
        columns[f"zmp_ref_{name}"] = s.zmp_ref[:, i]
    columns["support_margin"] = s.margin
    for f, side in enumerate(("right", "left")):
        for i, name in enumerate("xyz"):
            columns[f"{side}_force_{name}"] = s.foot_force[:, f, i]
        columns[f"{side}_contact"] = s.contact[:, f].astype(float)
        for i, name in enumerate("xyz"):
            columns[f"{side}_sole_{name}"] = s.sole_xyz[:, f, i]
    columns["clearance"] = s.clearance
    for j, name in enumerate(joint_names):
        columns[f"tau_{name}"] = s.tau[:, j]
    buffer = io.StringIO()
    np.savetxt(buffer, np.column_stack(list(columns.values())), fmt="%.9g", delimiter=",",
               header=",".join(columns), comments="")
    return buffer.getvalue()


def _value(check: Check) -> str:
    if not math.isfinite(check.value):
        return "n/a"
    text = f"{check.value:.4g}"
    if check.unit == "rad":
        text += f" ({math.degrees(check.value):.2f} deg)"
    return text


def markdown(report: VerifyReport, motion_name: str) -> str:
    """report.md: the verdict, the checks as a table, the settings and the figures."""
    verdict = "PASSED" if report.passed else "FAILED: " + ", ".join(c.name for c in
                                                                    report.failed())
    lines = [f"# Verification of {motion_name}", "", f"**{verdict}**", "",
             "| check | measured | bound | unit | result | what |", "|---|---|---|---|---|---|"]
    for c in report.checks:
        sign = "<=" if c.bound == "max" else ">="
        lines.append(f"| {c.name} | {_value(c)} | {sign} {c.threshold:.4g} | {c.unit} | "
                     f"{'pass' if c.passed else '**FAIL**'} | {c.detail} |")
    lines += ["", "## Simulation", "", "| setting | value |", "|---|---|"]
    lines += [f"| {key} | {value} |" for key, value in _flat(report.settings)]
    lines += ["", "## Run", "", "| figure | value |", "|---|---|"]
    lines += [f"| {key} | {value} |" for key, value in _flat(report.run)]
    lines += ["", "## Figures", ""]
    lines += [f"- [{title}]({name})\n\n  ![{title}]({name})" for title, name in FIGURES]
    lines += ["", "Measured time series: [timeseries.csv](timeseries.csv); the same report for "
              "programs: [report.json](report.json)", ""]
    return "\n".join(lines)


def _flat(mapping: dict, prefix: str = ""):
    for key, value in mapping.items():
        if isinstance(value, dict):
            yield from _flat(value, f"{prefix}{key}.")
        else:
            yield f"{prefix}{key}", _number(value)


def write_report(directory: Path, report: VerifyReport, title: str, contents: dict[str, str],
                 draw) -> tuple[Path, ...]:
    """Write ``directory`` (MOTION_DIR/verify) whole: report.json, report.md, the text files of
    ``contents`` (name -> text) and the figures ``draw(staging)`` makes; an existing folder is
    replaced only once the new one is complete. Returns the final paths."""
    directory = Path(directory)
    with replaced_directory(directory) as staging:
        names = [p.name for p in draw(staging)]
        for name, text in contents.items():
            (staging / name).write_text(text, encoding="utf-8")
            names.append(name)
        names += ["report.json", "report.md"]
        final = tuple(directory / n for n in sorted(names))
        done = VerifyReport(report.passed, report.checks, report.settings, report.run, final)
        (staging / "report.json").write_text(json.dumps(done.to_dict(), indent=1, sort_keys=True)
                                             + "\n", encoding="utf-8")
        (staging / "report.md").write_text(markdown(done, title), encoding="utf-8")
    return final
