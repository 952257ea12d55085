"""The project's errors: one base, one subclass per exit code (DESIGN.md).

Raise them where the cause is known; the command line turns each into one line on stderr
and its ``exit_code``, never a traceback.
"""

from __future__ import annotations

import math

MAX_QUOTED = 80
"""Characters of a value quoted in a message at most (a long value is cut)."""


def quote(value: object) -> str:
    """``value`` as a message shows it: plain numbers, at most MAX_QUOTED characters."""
    if hasattr(value, "item") and getattr(value, "ndim", 1) == 0:
        value = value.item()
    text = repr(value)
    return text if len(text) <= MAX_QUOTED else text[: MAX_QUOTED - 3] + "..."


class StepoverError(Exception):
    """Base of every error the project raises on purpose; ``exit_code`` is the CLI's."""

    exit_code = 1


class InputError(StepoverError, ValueError):
    """Bad input: names the file, the field path and what was expected (exit code 2)."""

    exit_code = 2

    def __init__(self, source: object, field: str, expected: str, got: object = None):
        self.source = str(source)
        self.field = field
        self.expected = expected
        self.got = got
        super().__init__(str(self))

    def __str__(self) -> str:
        where = f"{self.source}: {self.field}" if self.field else self.source
        tail = "" if self.got is None else f", got {quote(self.got)}"
        return f"{where}: expected {self.expected}{tail}"


class InfeasibleError(StepoverError):
    """The obstacle cannot be stepped over; the message is the binding reason (exit code 3).

    ``bound`` (the kind of bound, e.g. "joint speed") and ``joint`` (the joint or body it
    concerns) name the binding bound for callers that show it apart from the message; None
    when the raiser does not say. ``margin`` is the normalised margin of the worst violation
    when the whole motion was assessed (below 0; planner/bounds.py), else None.
    """

    exit_code = 3

    def __init__(self, *args: object, bound: str | None = None, joint: str | None = None,
                 margin: float | None = None):
        super().__init__(*args)
        self.bound = bound
        self.joint = joint
        self.margin = margin


class SolverError(StepoverError):
    """The planner's own solver failed (an IK or CoM fit did not converge): a limitation of
    the planner, not a property of the obstacle (exit code 4)."""

    exit_code = 4


class IKSolverError(SolverError):
    """The numerical leg IK did not bring a sole to its target (exit code 4): a limitation of
    the solver, not a property of the obstacle. Names the leg, the first sample it missed
    (index, and time in s when known), the miss (``miss`` m, ``turn`` rad), how many samples
    it missed, and what held it (``cause``, e.g. a joint at a limit; "" when nothing did).

    The constructor's arguments are the exception's ``args``, so it pickles as it is.
    """

    def __init__(self, leg: str, sample: int, time: float | None, miss: float, turn: float,
                 missed: int = 1, cause: str = ""):
        super().__init__(leg, sample, time, miss, turn, missed, cause)
        self.leg, self.sample, self.time = leg, sample, time
        self.miss, self.turn, self.missed, self.cause = miss, turn, missed, cause

    def __str__(self) -> str:
        when = f"sample {self.sample}" + ("" if self.time is None else f" (t = {self.time:.3f} s)")
        more = f" and {self.missed - 1} later samples" if self.missed > 1 else ""
        held = f", {self.cause}" if self.cause else ""
        return (f"the {self.leg} leg's numerical IK misses its sole target by "
                f"{self.miss * 1000:.3f} mm and {math.degrees(self.turn):.3f} deg at {when}"
                f"{more}{held}")
