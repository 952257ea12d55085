"""Imports point down only: config -> robot -> planner -> motion -> verification, plot ->
envelope -> api -> cli (DESIGN.md); the leaf modules (errors, constants, atomic, progress)
import nothing above them."""

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "stepover_cli"
LAYERS = {"errors": 0, "constants": 0, "progress": 0, "atomic": 1, "config": 2, "robot": 3,
          "planner": 4,
          "motion": 5, "verification": 6, "plot": 6, "envelope": 7, "api": 8,
          "cli": 9, "entry": 10, "__main__": 11}


def unit_of(path: Path) -> str:
    """The layer unit a module belongs to: its subpackage, or its own name at the top."""
    parts = path.relative_to(PACKAGE).with_suffix("").parts
    return parts[0]


def imported_units(path: Path) -> set[str]:
    """The project units a module imports (relative imports resolved against its package)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    depth = len(path.relative_to(PACKAGE).parts) - 1
    units = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level:
            up = node.level - 1
            base = list(path.relative_to(PACKAGE).parts[:depth - up]) if up <= depth else None
            if base is None:
                continue
            target = base + (node.module.split(".") if node.module else [])
            if target:
                units.add(target[0])
            else:
                units.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("stepover_cli."):
            units.add(node.module.split(".")[1])
    return units & set(LAYERS)


def test_every_module_imports_only_its_own_unit_or_lower_layers():
    wrong = []
    for path in sorted(PACKAGE.rglob("*.py")):
        unit = unit_of(path)
        if unit not in LAYERS:
            continue
        for other in imported_units(path) - {unit}:
            if LAYERS[other] >= LAYERS[unit]:
                wrong.append(f"{path.relative_to(PACKAGE)} imports {other}")
    assert not wrong


def test_the_checker_sees_the_imports_of_a_module():
    tree = PACKAGE / "planner" / "pipeline.py"
    assert {"config", "robot", "errors"} <= imported_units(tree)
