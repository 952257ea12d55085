"""Where each parameter of the effective profile came from: plan.json's ``parameters``.

Three profiles in turn: the one given, the one the search chose (the one given again when
no search ran) and the effective one the planner made of it (the adaptive motion and the
chosen double support, planner/adaptation.py and pipeline.py). A field's source is the last
of them to change it: ``"adapted"``, else ``"searched"``, else ``"profile"``.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from ...config.profile import Profile


def parameter_sources(profile_given: Profile, searched: Profile, effective: Profile
                      ) -> dict[str, dict[str, Any]]:
    """Every field of the ``effective`` profile by dotted name (``step_over.leading.omega1``):
    its value in SI units (radians; a tuple as a list) and its source."""
    given, chosen = dict(_fields(profile_given, "")), dict(_fields(searched, ""))
    out = {}
    for name, value in _fields(effective, ""):
        source = ("adapted" if value != chosen[name] else
                  "searched" if chosen[name] != given[name] else "profile")
        out[name] = {"value": list(value) if isinstance(value, tuple) else value,
                     "source": source}
    return out


def _fields(settings: Any, prefix: str) -> list[tuple[str, Any]]:
    """(dotted name, value) of every leaf field, in the profile's order (``path`` left out:
    the loader sets it)."""
    out = []
    for f in dataclasses.fields(settings):
        if not f.compare:
            continue
        value = getattr(settings, f.name)
        name = f"{prefix}{f.name}"
        out += _fields(value, name + ".") if dataclasses.is_dataclass(value) else [(name, value)]
    return out
