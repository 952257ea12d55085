"""Reading the YAML of the input files safely: bounded size, UTF-8, no aliases, no
duplicate keys, and numbers with an exponent read as numbers (``1e-9``, as YAML 1.2 does).

A hostile or mistyped file gets an InputError naming the file and the line, never a hang, a
memory blow-up or a silently dropped value.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from ..errors import InputError, quote

MAX_INPUT_BYTES = 1 << 20
"""The largest input file read (1 MiB): a robot.yaml or a profile is a few kB."""

EXPONENT_NUMBER = re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$")
"""Numbers like 1e-9 or 2.5E3, which YAML 1.1 (PyYAML) would read as strings."""


class RefusedYAML(yaml.MarkedYAMLError):
    """Valid YAML that input files may not use; ``expected`` says what they must be."""

    def __init__(self, expected: str, mark):
        super().__init__(problem=expected, problem_mark=mark)
        self.expected = expected


class InputLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """PyYAML's safe loader without duplicate keys, with YAML 1.2 exponents: libyaml's parser
    where PyYAML has it (some ten times faster), else PyYAML's own. Aliases are refused
    before it composes anything (``refuse_aliases``)."""

    def construct_mapping(self, node, deep=False):
        seen = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                raise RefusedYAML(f"each key once, got {quote(key)} again",
                                  key_node.start_mark)
            seen[key] = key_node
        return super().construct_mapping(node, deep=deep)


InputLoader.add_implicit_resolver("tag:yaml.org,2002:float", EXPONENT_NUMBER,
                                  list("-+0123456789."))


def refuse_aliases(text: str) -> None:
    """RefusedYAML at the first alias (*name) of ``text``: an alias needs a '*', and only a
    text with one is parsed for them (its events, nothing composed)."""
    if "*" not in text:
        return
    for event in yaml.parse(text, Loader=InputLoader):
        if isinstance(event, yaml.AliasEvent):
            raise RefusedYAML("YAML without aliases (*name)", event.start_mark)


def read_yaml(path: str | Path) -> dict:
    """The mapping at the top of the YAML file ``path``; InputError naming the file (and
    the line) for a file that is unreadable, too large, not UTF-8, not valid YAML, uses
    aliases or repeats a key."""
    path = Path(path)
    try:
        with open(path, "rb") as stream:
            raw = stream.read(MAX_INPUT_BYTES + 1)
    except OSError as exc:
        raise InputError(path, "", "a readable YAML file", exc.strerror) from None
    if len(raw) > MAX_INPUT_BYTES:
        raise InputError(path, "", f"a YAML file of at most {MAX_INPUT_BYTES >> 10} KiB")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(path, "", f"UTF-8 text (byte {exc.start + 1} is not)") from None
    try:
        refuse_aliases(text)
        data = yaml.load(text, Loader=InputLoader)
    except yaml.YAMLError as exc:
        raise InputError(path, "", _expected(exc)) from None
    if data is None:
        return {}
    if not isinstance(data, dict):
        raise InputError(path, "", "a mapping at the top level", type(data).__name__)
    return data


def _expected(exc: yaml.YAMLError) -> str:
    """What a YAML error says was expected, with its line."""
    mark = getattr(exc, "problem_mark", None)
    line = f" (line {mark.line + 1})" if mark is not None else ""
    return f"{exc.expected if isinstance(exc, RefusedYAML) else 'valid YAML'}{line}"
