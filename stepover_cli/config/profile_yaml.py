"""A Profile written back as profile YAML: the effective profile beside a motion (DESIGN.md).

Every field in the nesting and order of ``profiles/paper.yaml``; a field held in radians is
written under its ``_deg`` name in degrees. Numbers are written as the shortest text that
reads back as the same float (``repr``, with a point: ``1.0e-09``), angles as the number of
degrees whose conversion to radians gives the field's value bit for bit, so ``load_profile``
of the text equals the profile and planning with it reproduces the motion files.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import yaml

from .profile import Profile

INDENT = "  "
ULP_STEPS = 8
"""Floats tried on each side of degrees(x) for those whose radians are x (one to three do)."""


def profile_to_yaml(profile: Profile) -> str:
    """The YAML text of ``profile`` (every field; the loader-set ``path`` left out)."""
    lines = ["# The effective profile of this motion: planning the same obstacle with it",
             "# reproduces the motion files. Angles in the fields named *_deg, degrees."]
    lines += _section(profile, 0, "")
    return "\n".join(lines) + "\n"


def _section(settings: Any, depth: int, prefix: str) -> list[str]:
    lines = []
    for f in dataclasses.fields(settings):
        if not f.compare:
            continue
        value = getattr(settings, f.name)
        key = f.name + "_deg" if f.metadata.get("deg") else f.name
        if dataclasses.is_dataclass(value):
            lines.append(f"{INDENT * depth}{key}:")
            lines += _section(value, depth + 1, f"{prefix}{key}.")
        else:
            text = _scalar(value, f.metadata.get("deg", False), prefix + key)
            lines.append(f"{INDENT * depth}{key}: {text}")
    return lines


def _scalar(value: Any, deg: bool, where: str) -> str:
    if value is None:
        return "null"
    if isinstance(value, tuple):
        return "[" + ", ".join(_scalar(v, deg, where) for v in value) + "]"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return _float_text(degrees_reading_back(value, where) if deg else value)
    return yaml.safe_dump(value, default_style='"', allow_unicode=True, width=math.inf).strip()


def _float_text(value: float) -> str:
    """repr, with a point in the mantissa (1.0e-09, not 1e-09): any YAML 1.1 reader, not only
    the profile loader, then reads a float."""
    mantissa, e, exponent = repr(value).partition("e")
    return mantissa + ("" if "." in mantissa or not e else ".0") + e + exponent


def degrees_reading_back(radians: float, where: str) -> float:
    """The float d near degrees(radians) with math.radians(d) == radians exactly (the
    loader's conversion) and the shortest text (30.0, not 29.999999999999996); ValueError
    naming ``where`` when no float of degrees gives it (an angle the loader never makes)."""
    first = math.degrees(radians)
    candidates = [first]
    up = down = first
    for _ in range(ULP_STEPS):
        up, down = math.nextafter(up, math.inf), math.nextafter(down, -math.inf)
        candidates += [up, down]
    exact = [d for d in candidates if math.radians(d) == radians]
    if exact:
        return min(exact, key=lambda d: len(repr(d)))
    raise ValueError(f"{where}: {radians!r} rad is the conversion of no float number of degrees")
