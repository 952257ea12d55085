"""plan.json as one typed record: the decisions behind a motion, read and written here only.

Every field is a frozen dataclass field, world frame, lengths in m, times in s, angles in rad
unless the name ends in ``_deg``. `PlanRecord.from_dict` checks every type and names the
field path of the first mismatch (``footsteps[3].t_end``); `PlanRecord.to_dict` gives the
JSON mapping, with the field names DESIGN.md keeps stable.

Support phases come from the footsteps alone: a footstep with t_end > t_start swings its foot
from lift-off t_start to touch-down t_end (the foot is in the air strictly between them); the
other foot stands meanwhile (single support); between two swings both feet stand (double
support). The two initial footholds have t_start = t_end = 0.
"""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from ..config.robot_config import Sole
from ..errors import InputError
from ..robot.geometry import sole_corners_xy

FORMAT = "stepover-plan/2"
SOURCE = "plan.json"
SIDES = ("right", "left")
Point2 = tuple[float, float]
Point3 = tuple[float, float, float]


@dataclass(frozen=True)
class RobotRef:
    """The robot planned with: its name, its URDF and robot.yaml (absolute, or relative to the
    motion directory) and the sha256 of the URDF's bytes (written as ``robot_fingerprint``)."""

    name: str
    urdf: str
    config: str
    fingerprint: str


@dataclass(frozen=True)
class FilesRecord:
    """Names of the motion files inside the motion directory."""

    pos: str
    zmp: str
    waist: str
    timeseries: str


@dataclass(frozen=True)
class InputsRecord:
    """What ``stepover plan`` was given: the obstacle file's name, the robot and the profile
    (names, or paths as given)."""

    obstacle_file: str
    robot: str
    profile: str


@dataclass(frozen=True)
class SafetyMargin:
    """Margins added to the obstacle for its safety box: on top (``height``) and on each face
    across the walking direction (``width``), m."""

    height: float
    width: float


@dataclass(frozen=True)
class ObstacleRecord:
    """The obstacle: centre of its footprint on the ground ``position`` and ``yaw`` about z
    (world frame); ``height`` O_h, ``width`` O_w (along the walking direction), ``length``
    (lateral)."""

    position: Point2
    yaw: float
    height: float
    width: float
    length: float
    safety_margin: SafetyMargin


@dataclass(frozen=True)
class SafetyBoxRecord:
    """The safety box the swings clear: half sizes across (x) and along (y) the obstacle,
    height z; ``crossing_lateral`` the lateral offset of the crossing in the obstacle frame."""

    half_width_x: float
    half_length_y: float
    height: float
    crossing_lateral: float


@dataclass(frozen=True)
class FootholdRecord:
    """A foot placed on the ground: sole point beneath the ankle and yaw, world frame."""

    side: str
    position: Point2
    yaw: float


@dataclass(frozen=True)
class DeltaTableRecord:
    """Delta_DS (section III-B) tabulated against the step length, m."""

    step_length: tuple[float, ...]
    delta_ds: tuple[float, ...]


@dataclass(frozen=True)
class FeasibilityRecord:
    """The double support over the obstacle found by the feasibility study (section III):
    step length, hip (root) height, Delta_DS, the two footholds, the waist, the knee angles
    and the clearance of each leg-layout segment to the safety box (m)."""

    step_length: float
    hip_height: float
    delta_ds: float
    rear: FootholdRecord
    front: FootholdRecord
    waist_position: Point2
    waist_yaw: float
    knee_rear_deg: float
    knee_front_deg: float
    clearance: Mapping[str, float]
    delta_ds_table: DeltaTableRecord


@dataclass(frozen=True)
class FootstepRecord:
    """A footstep: ``side``'s foot leaves the ground at ``t_start`` and lands at ``position``,
    ``yaw`` (world frame) at ``t_end``; a double support of ``double_support`` s follows
    (None for the two initial footholds). ``kind``: initial, approach, pre, over1, over2,
    post or recovery."""

    side: str
    kind: str
    position: Point2
    yaw: float
    t_start: float
    t_end: float
    double_support: float | None

    @property
    def swings(self) -> bool:
        """Whether the foot moves (the initial footholds do not)."""
        return self.t_end > self.t_start


@dataclass(frozen=True)
class KnotsRecord:
    """The knots of a swing spline (eqs. (7)-(8)): times (s), the sole point beneath the ankle
    x, y, z (m), the foot pitch and yaw (rad), world frame."""

    times: tuple[float, ...]
    x: tuple[float, ...]
    y: tuple[float, ...]
    z: tuple[float, ...]
    pitch: tuple[float, ...]
    yaw: tuple[float, ...]


@dataclass(frozen=True)
class ControlPoint:
    """A named point of a step-over swing (P1, cap, P2): its time (s) and position (world)."""

    time: float
    position: Point3


@dataclass(frozen=True)
class SwingRecord:
    """The spline of the swing of footstep ``footstep`` (an index into the footsteps) and,
    for the step-over swings, its control points by name."""

    footstep: int
    knots: KnotsRecord
    control_points: Mapping[str, ControlPoint]


@dataclass(frozen=True)
class SummaryRecord:
    """The figures a user reads first (the CLI's summaries): the double support over the
    obstacle, the motion's duration, the multibody ZMP error before and after the second
    preview stage (m), the smallest knee angle and the smallest clearances (m) with where
    they occur: to the obstacle and its safety box during the step-over steps, and between
    the legs (soles, shank outlines, thighs) over the whole motion."""

    feasible: bool
    step_length: float
    hip_height: float
    duration: float
    zmp_error_max_stage1: float
    zmp_error_max_stage2: float
    zmp_error_rms_stage1: float
    zmp_error_rms_stage2: float
    min_knee_deg: float
    min_clearance: float
    min_clearance_where: str
    min_clearance_safety_box: float
    min_clearance_safety_box_where: str
    min_leg_clearance: float
    min_leg_clearance_where: str

    def to_dict(self) -> dict:
        return _encode(self)


@dataclass(frozen=True)
class ParameterRecord:
    """A parameter of the effective profile (profile.yaml beside plan.json): its value (SI:
    radians, m, s; a list for a tuple) and where it came from: "profile" (as given),
    "adapted" (set by the planner before any search) or "searched" (chosen by the search)."""

    value: bool | int | float | str | tuple[float, ...] | None
    source: str


@dataclass(frozen=True)
class SearchRecord:
    """The parameter search behind the motion (planner/search): trials run, the objective of
    the one kept (>= 0: every bound holds), which trial it was, the budget, seed and sampler."""

    trials: int
    objective: float
    best_trial: int
    budget: int
    seed: int
    sampler: str


@dataclass(frozen=True)
class PlanRecord:
    """The content of plan.json. ``joint_names`` is the column order of the .pos file, ``dt``
    its sampling period and ``duration`` the motion's length (s)."""

    format: str
    robot: RobotRef
    joint_names: tuple[str, ...]
    dt: float
    duration: float
    files: FilesRecord
    inputs: InputsRecord
    obstacle: ObstacleRecord
    safety_box: SafetyBoxRecord
    feasibility: FeasibilityRecord
    footsteps: tuple[FootstepRecord, ...]
    swings: tuple[SwingRecord, ...]
    summary: SummaryRecord
    parameters: Mapping[str, ParameterRecord]
    search: SearchRecord | None

    @classmethod
    def from_dict(cls, data: object, source: object = SOURCE) -> PlanRecord:
        """The record of a plan.json mapping; InputError naming ``source`` and the field path
        on a wrong type, a missing or unknown field, another format or a swing that refers
        to no moving footstep."""
        if not isinstance(data, Mapping):
            raise InputError(source, "", "a JSON object", type(data).__name__)
        fields = dict(data)
        if fields.get("format") != FORMAT:
            raise InputError(source, "format", f"{FORMAT!r} (plan the obstacle again)",
                             fields.get("format"))
        if "robot_fingerprint" not in fields:
            raise InputError(source, "robot_fingerprint", "a string (missing field)")
        fingerprint = _decode(str, fields.pop("robot_fingerprint"), "robot_fingerprint", source)
        if isinstance(fields.get("robot"), Mapping):
            fields["robot"] = {**fields["robot"], "fingerprint": fingerprint}
        record = _decode(cls, fields, "", source)
        record._check_footsteps(source)
        return record

    def to_dict(self) -> dict:
        """The plan.json mapping (the URDF fingerprint as the top-level ``robot_fingerprint``)."""
        data = _encode(self)
        data["robot_fingerprint"] = data["robot"].pop("fingerprint")
        return data

    def _check_footsteps(self, source: object) -> None:
        """InputError on a footstep of no side or ending before it starts, or a swing of a
        footstep that does not move."""
        for i, swing in enumerate(self.swings):
            if not (0 <= swing.footstep < len(self.footsteps)
                    and self.footsteps[swing.footstep].swings):
                raise InputError(source, f"swings[{i}].footstep",
                                 "the index of a footstep with t_end > t_start", swing.footstep)
        for i, step in enumerate(self.footsteps):
            if step.side not in SIDES:
                raise InputError(source, f"footsteps[{i}].side", "'right' or 'left'", step.side)
            if step.t_end < step.t_start:
                raise InputError(source, f"footsteps[{i}].t_end", "a time >= t_start",
                                 step.t_end)

    # --- footsteps and swings by kind ---------------------------------------------------------

    def footstep(self, kind: str) -> FootstepRecord | None:
        """The first footstep of ``kind``, or None."""
        return next((f for f in self.footsteps if f.kind == kind), None)

    def swing(self, kind: str) -> SwingRecord | None:
        """The swing of the first footstep of ``kind``, or None."""
        return next((s for s in self.swings if self.footsteps[s.footstep].kind == kind), None)

    # --- support phases -----------------------------------------------------------------------

    def moving_steps(self) -> tuple[FootstepRecord, ...]:
        """The footsteps that move their foot, in time order."""
        return tuple(sorted((f for f in self.footsteps if f.swings), key=lambda f: f.t_start))

    def stance(self, times: np.ndarray) -> np.ndarray:
        """Which feet stand on the ground at ``times`` (N,) s: (N, 2) bool, right then left.
        A foot is in the air strictly between the lift-off and the touch-down of its swings."""
        times = np.asarray(times, dtype=float)
        stance = np.ones((times.size, len(SIDES)), dtype=bool)
        for step in self.moving_steps():
            stance[:, SIDES.index(step.side)] &= ~((times > step.t_start) & (times < step.t_end))
        return stance

    def single_support(self, side: str) -> np.ndarray:
        """(K, 2) intervals (s) during which ``side`` is the only stance foot: the swings of
        the other foot."""
        return np.array([(f.t_start, f.t_end) for f in self.moving_steps() if f.side != side],
                        dtype=float).reshape(-1, 2)

    def double_support(self) -> np.ndarray:
        """(K + 1, 2) intervals (s) during which both feet stand, for K swings: from 0 to the
        first lift-off, between consecutive swings, from the last touch-down to the end."""
        steps = self.moving_steps()
        starts = [0.0] + [f.t_end for f in steps]
        ends = [f.t_start for f in steps] + [max(self.duration, starts[-1])]
        return np.column_stack([starts, ends]).astype(float)

    def stance_intervals(self, side: str) -> np.ndarray:
        """(K, 2) intervals (s) during which ``side``'s foot stands: from each touch-down (the
        initial foothold at 0) to the next lift-off of the same foot; the last one has no end
        (inf): the robot stays on its final footholds."""
        steps = sorted((f for f in self.footsteps if f.side == side), key=lambda f: f.t_end)
        lift_offs = [f.t_start for f in steps[1:]] + [math.inf]
        return np.array([(f.t_end, lift) for f, lift in zip(steps, lift_offs)],
                        dtype=float).reshape(-1, 2)

    def foothold(self, side: str, t: float) -> FootstepRecord:
        """The footstep ``side``'s foot last landed on at time ``t`` (s)."""
        steps = [f for f in self.footsteps if f.side == side and f.t_end <= t]
        return max(steps, key=lambda f: f.t_end)

    def support_polygon(self, t: float, sole: Sole) -> np.ndarray:
        """The support polygon at ``t`` (s): the convex hull (M, 2) of the rectangles ``sole``
        (robot.yaml's support polygon, RobotConfig.support_polygon) of the feet standing
        then, on their footholds, counter-clockwise, world frame (scipy's qhull, imported
        here: only the figures and the verification ask for the polygon)."""
        from scipy.spatial import ConvexHull

        standing = self.stance(np.array([t]))[0]
        corners = np.vstack([sole_corners_xy(sole, step.position, step.yaw)
                             for step in (self.foothold(side, t) for side, stands
                                          in zip(SIDES, standing) if stands)])
        return corners[ConvexHull(corners).vertices]


# --- typed decoding and encoding ------------------------------------------------------------

KIND_WORDS = {float: "a number", int: "an integer", str: "a string", bool: "true or false"}


def _describe(kind) -> str:
    """What a field of type ``kind`` holds, in the words of an error message."""
    if kind in KIND_WORDS:
        return KIND_WORDS[kind]
    origin = typing.get_origin(kind)
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_describe(a) if a is not type(None) else "null"
                           for a in typing.get_args(kind))
    return "a list" if origin is tuple else "an object"


def _decode(kind, value, path: str, source):
    """``value`` (from JSON) as ``kind``; InputError at ``path`` when it does not fit."""
    def wrong():
        return InputError(source, path, _describe(kind), value)

    origin, args = typing.get_origin(kind), typing.get_args(kind)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        for option in (a for a in args if a is not type(None)):
            try:
                return _decode(option, value, path, source)
            except InputError:
                continue
        raise wrong()
    if dataclasses.is_dataclass(kind):
        if not isinstance(value, Mapping):
            raise wrong()
        return _decode_fields(kind, value, path, source)
    if origin is tuple:
        if not isinstance(value, list):
            raise wrong()
        items = args[:1] * len(value) if args[-1] is Ellipsis else args
        if len(items) != len(value):
            raise InputError(source, path, f"a list of {len(items)}", value)
        return tuple(_decode(a, v, f"{path}[{i}]", source)
                     for i, (a, v) in enumerate(zip(items, value)))
    if origin is Mapping:
        if not isinstance(value, Mapping):
            raise wrong()
        return {k: _decode(args[1], v, _join(path, k), source) for k, v in value.items()}
    if kind is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise wrong()
        return float(value)
    if kind is int and (isinstance(value, bool) or not isinstance(value, int)):
        raise wrong()
    if not isinstance(value, kind):
        raise wrong()
    return value


def _decode_fields(cls: type, value: Mapping, path: str, source):
    hints = typing.get_type_hints(cls)
    unknown = sorted(set(value) - set(hints))
    if unknown:
        raise InputError(source, _join(path, unknown[0]), "no such field (unknown field)",
                         value[unknown[0]])
    missing = [name for name in hints if name not in value]
    if missing:
        raise InputError(source, _join(path, missing[0]), f"{_describe(hints[missing[0]])} "
                         "(missing field)")
    return cls(**{name: _decode(kind, value[name], _join(path, name), source)
                  for name, kind in hints.items()})


def _join(path: str, name: str) -> str:
    return f"{path}.{name}" if path else name


def _encode(value):
    """The JSON form of a record: dataclasses as objects, tuples as lists."""
    if dataclasses.is_dataclass(value):
        return {f.name: _encode(getattr(value, f.name)) for f in dataclasses.fields(value)}
    if isinstance(value, Mapping):
        return {k: _encode(v) for k, v in value.items()}
    if isinstance(value, tuple):
        return [_encode(v) for v in value]
    return value
