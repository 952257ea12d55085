"""The envelope as a table: envelope.csv (one row a cell) and envelope.json (the cells, the
engine they ran on and the counts by outcome)."""

from __future__ import annotations

import csv
import io
import json
from collections import Counter
from dataclasses import fields
from pathlib import Path

from ..atomic import write_text
from .cells import OUTCOMES, CellResult, Setup
from .run import Envelope

COLUMNS = tuple(f.name for f in fields(CellResult))


def to_csv(results: tuple[CellResult, ...]) -> str:
    """The CSV text: a header, then one row a cell in grid order (empty where unknown)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(COLUMNS)
    for result in results:
        row = result.to_dict()
        writer.writerow(["" if row[c] is None else _cell(row[c]) for c in COLUMNS])
    return buffer.getvalue()


def _cell(value) -> str:
    if isinstance(value, float):
        return f"{value:.6g}"
    return str(value)


def summary(envelope: Envelope, setup: Setup) -> dict:
    """envelope.json's mapping (also the command's --json object)."""
    counts = Counter(r.outcome for r in envelope.results)
    engine = envelope.engine
    return {
        "robot": setup.robot.name, "profile": setup.profile.name, "verify": setup.verify,
        "engine": None if engine is None else {"kind": engine.kind,
                                               "scheduler": engine.scheduler,
                                               "workers": engine.workers},
        "cells": len(envelope.results), "computed": envelope.computed,
        "outcomes": {o: counts.get(o, 0) for o in OUTCOMES},
        "results": [r.to_dict() for r in envelope.results],
    }


def write_tables(folder: Path, envelope: Envelope, setup: Setup) -> tuple[Path, Path]:
    """Write envelope.csv and envelope.json into ``folder``; their paths."""
    csv_path, json_path = folder / "envelope.csv", folder / "envelope.json"
    write_text(csv_path, to_csv(envelope.results))
    write_text(json_path, json.dumps(summary(envelope, setup), indent=1, sort_keys=True) + "\n")
    return csv_path, json_path
