"""The robots, profiles and sample obstacles shipped inside the package.

They live at the top of the repository (robots/, profiles/, samples/) and reach the package
as ``stepover_cli/data/`` (links in a checkout, copies in a wheel), read through
``importlib.resources``. A name is looked up here; anything else is a path.
"""

from __future__ import annotations

from importlib.resources import files
from pathlib import Path

DEFAULT_ROBOT = "hrp2"
DEFAULT_PROFILE = "paper"
YAML_SUFFIXES = (".yaml", ".yml")


def data_dir(kind: str) -> Path:
    """The bundled folder ``kind`` (``robots``, ``profiles`` or ``samples``)."""
    return Path(str(files("stepover_cli") / "data" / kind))


def names(kind: str) -> tuple[str, ...]:
    """The names of the bundled robots (folders with a robot.yaml), profiles or samples
    (YAML files), sorted."""
    folder = data_dir(kind)
    if kind == "robots":
        return tuple(sorted(p.parent.name for p in folder.glob("*/robot.yaml")))
    return tuple(sorted(p.stem for p in folder.iterdir() if p.suffix in YAML_SUFFIXES))


def robot_file(name: str) -> Path:
    """robots/<name>/robot.yaml of the bundled robot ``name`` (it may not exist)."""
    return data_dir("robots") / name / "robot.yaml"


def profile_file(name: str) -> Path:
    """profiles/<name>.yaml of the bundled profile ``name`` (it may not exist)."""
    return data_dir("profiles") / f"{name}.yaml"


def sample_file(name: str) -> Path:
    """samples/<name>.yaml of the bundled sample obstacle ``name`` (it may not exist)."""
    return data_dir("samples") / f"{name}.yaml"


def is_name(text: str) -> bool:
    """A bare name (no folder part, no YAML suffix): looked up among the bundled files."""
    path = Path(text)
    return path.name == text and path.suffix not in YAML_SUFFIXES and text not in ("", ".", "..")
