"""Typed reading of YAML mappings into frozen dataclasses.

Each dataclass field declares what it accepts through its metadata:

- ``check``: ``"positive"``, ``"non_negative"``, ``"fraction"`` (0..1) or ``None``;
- ``deg``: the YAML key is the field name plus ``_deg`` and holds degrees; the field holds
  radians (DESIGN.md: degrees only in YAML fields whose name says ``_deg``);
- ``minimum``, ``maximum``: the smallest and largest values an integer field takes (every
  count a user sets is bounded, so no input makes the planner loop or allocate without end);
- ``doc``: a few words on the expected value, used in error messages.

Errors name the file, the dotted field path and what was expected; unknown keys are errors.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import types
import typing
from typing import Any, Literal, TypeVar, get_args, get_origin

from ..errors import InputError

T = TypeVar("T")


def spec(default: Any = dataclasses.MISSING, *, check: str | None = None, deg: bool = False,
         minimum: int = 0, maximum: int | None = None, doc: str = "") -> Any:
    """A dataclass field with a validation rule (see the module docstring)."""
    meta = {"check": check, "deg": deg, "minimum": minimum, "maximum": maximum, "doc": doc}
    if isinstance(default, (list, dict)):
        raise TypeError("use tuples or nested dataclasses for defaults")
    if deg and isinstance(default, (int, float)):
        default = math.radians(default)
    return dataclasses.field(default=default, metadata=meta)


def from_mapping(cls: type[T], data: Any, source: str, path: str, base: Any = None) -> T:
    """Build the frozen dataclass ``cls`` from ``data``, validating every field. A field
    ``data`` leaves out takes its value in ``base`` (an instance of ``cls``) when given, else
    the field's default; a nested section given in part keeps the rest of its default."""
    if not isinstance(data, dict):
        raise InputError(source, path, "a mapping", data)
    hints = _type_hints(cls)
    keys = {}
    for f in dataclasses.fields(cls):
        if f.init:
            keys[f.name + "_deg" if f.metadata.get("deg") else f.name] = f
    unknown = sorted(set(data) - set(keys))
    if unknown:
        raise InputError(source, _join(path, str(unknown[0])),
                         f"one of the known fields ({', '.join(sorted(keys))})", "unknown field")
    values = {}
    for key, f in keys.items():
        where = _join(path, key)
        default = getattr(base, f.name) if base is not None else _default(f)
        if key in data:
            values[f.name] = _convert(hints[f.name], data[key], f, source, where, default)
        elif default is not dataclasses.MISSING:
            values[f.name] = default
        else:
            raise InputError(source, where, f"a value ({_describe(f, hints[f.name])}); the "
                             "field is missing")
    return cls(**values)


@functools.cache
def _type_hints(cls: type) -> dict[str, Any]:
    """The resolved annotations of the dataclass ``cls`` (resolved once: they are code)."""
    return typing.get_type_hints(cls)


def _default(f: dataclasses.Field) -> Any:
    """The field's default value (made by its factory), or MISSING."""
    if f.default_factory is not dataclasses.MISSING:
        return f.default_factory()
    return f.default


def _join(path: str, key: str) -> str:
    return f"{path}.{key}" if path else key


def _describe(f: dataclasses.Field, hint: Any) -> str:
    if f.metadata.get("doc"):
        return f.metadata["doc"]
    unit = "degrees" if f.metadata.get("deg") else ""
    check = f.metadata.get("check")
    words = {"positive": "a positive number", "non_negative": "a number >= 0",
             "fraction": "a number between 0 and 1"}
    base = words.get(check, _type_name(hint))
    return f"{base} in {unit}" if unit else base


def _type_name(hint: Any) -> str:
    if dataclasses.is_dataclass(hint):
        needed = [f.name for f in dataclasses.fields(hint) if f.init
                  and f.default is dataclasses.MISSING
                  and f.default_factory is dataclasses.MISSING]
        return "a mapping with " + ", ".join(needed) if needed else "a mapping"
    origin = get_origin(hint)
    if origin is Literal:
        return "one of " + ", ".join(repr(a) for a in get_args(hint))
    if origin is tuple:
        return "a list"
    return {float: "a number", int: "an integer", str: "a string", bool: "true or false"}.get(
        hint, getattr(hint, "__name__", str(hint)))


def _convert(hint: Any, value: Any, f: dataclasses.Field | None, source: str, where: str,
             default: Any = dataclasses.MISSING) -> Any:
    origin = get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        options = [a for a in get_args(hint) if a is not type(None)]
        if value is None:
            return None
        return _convert(options[0], value, f, source, where)
    if dataclasses.is_dataclass(hint):
        base = default if dataclasses.is_dataclass(default) else None
        return from_mapping(hint, value, source, where, base)
    if origin is Literal:
        if value not in get_args(hint):
            raise InputError(source, where, _type_name(hint), value)
        return value
    if origin is tuple:
        return _convert_tuple(hint, value, f, source, where)
    if hint is bool:
        if not isinstance(value, bool):
            raise InputError(source, where, "true or false", value)
        return value
    if hint is str:
        if not isinstance(value, str) or not value:
            raise InputError(source, where, "a non-empty string", value)
        return value
    if hint is int:
        minimum = f.metadata.get("minimum", 0) if f is not None else 0
        maximum = f.metadata.get("maximum") if f is not None else None
        wrong = isinstance(value, bool) or not isinstance(value, int) or value < minimum
        if wrong or (maximum is not None and value > maximum):
            bound = f"from {minimum} to {maximum}" if maximum is not None else f">= {minimum}"
            raise InputError(source, where, f"an integer {bound}", value)
        return value
    if hint is float:
        return _convert_number(value, f, source, where)
    raise TypeError(f"unsupported field type {hint!r}")


def _convert_number(value: Any, f: dataclasses.Field | None, source: str, where: str) -> float:
    meta = f.metadata if f is not None else {}
    expected = _describe(f, float) if f is not None else "a number"
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise InputError(source, where, expected, value)
    check = meta.get("check")
    maximum = meta.get("maximum")
    bad = ((check == "positive" and value <= 0) or (check == "non_negative" and value < 0)
           or (check == "fraction" and not 0 <= value <= 1)
           or (maximum is not None and value > maximum))
    if bad:
        raise InputError(source, where, expected, value)
    return math.radians(value) if meta.get("deg") else float(value)


def _convert_tuple(hint: Any, value: Any, f: dataclasses.Field | None, source: str,
                   where: str) -> tuple:
    """A list: every item checked like the field (its ``check`` applies to each number)."""
    args = get_args(hint)
    if not isinstance(value, (list, tuple)):
        raise InputError(source, where, "a list", value)
    if len(args) == 2 and args[1] is Ellipsis:
        items = [(args[0], v) for v in value]
    else:
        if len(value) != len(args):
            raise InputError(source, where, f"a list of {len(args)} values", value)
        items = list(zip(args, value))
    return tuple(_convert(h, v, f, source, f"{where}[{i}]") for i, (h, v) in enumerate(items))
