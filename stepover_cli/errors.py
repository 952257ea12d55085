"""The errors the command line turns into exit codes (DESIGN.md: 2 bad input, 3 infeasible)."""

from __future__ import annotations


class InputError(ValueError):
    """Bad input: names the file, the field path and what was expected (exit code 2)."""

    def __init__(self, source: str, field: str, expected: str, got: object = None):
        self.source = str(source)
        self.field = field
        self.expected = expected
        self.got = got
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f"{self.source}: {self.field}" if self.field else self.source
        tail = "" if self.got is None else f", got {self.got!r}"
        return f"{where}: expected {self.expected}{tail}"


class InfeasibleError(RuntimeError):
    """The obstacle cannot be stepped over; the message is the binding reason (exit code 3)."""
