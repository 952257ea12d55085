"""Feasibility of the double support over the obstacle (paper section III-A, Fig. 2).

The search starts at the minimal step length and the normal walking root height, lengthens the
step and lowers the root piecewise, and keeps the first configuration in which both legs reach
their footholds, both knees stay at or above q_min, the leg joints stay in range and no
leg-layout segment of either shank meets the obstacle's safety box (eqs. (2)-(4)).

Frames: the obstacle frame has its origin at the centre of the obstacle's footprint, x across
the obstacle (the crossing direction), y along its length, z up. Footholds are sole points
right beneath the ankles; the paper's "hip" height Z_hDS is the root (waist) link origin's
height, here ``root_height``.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from ..config.profile import FeasibilitySettings, WalkingSettings
from ..config.robot_config import LEG_ROLES, Sole
from ..errors import InfeasibleError
from ..robot import Robot, root_rotation, solve_leg
from ..robot.geometry import leg_segments, rotate_xy, rotation_about
from ..robot.leg_ik import BOUND_TOLERANCE
from ..robot.posture import configuration, half_sitting_joints
from .collision import SafetyBox, segment_box_distance, segments_hit_box

PINNED_TOLERANCE = 1e-9
"""m: a pinned step this little under the minimal one is the minimal one (its text rounds)."""


@dataclass(frozen=True)
class Foothold:
    """A foot placed on the ground: sole point beneath the ankle (x, y) and yaw, world frame."""

    side: str
    x: float
    y: float
    yaw: float

    @property
    def xy(self) -> np.ndarray:
        return np.array([self.x, self.y])


@dataclass(frozen=True)
class DeltaTable:
    """delta_DS of eq. (5) against the step length X_aDS (linear interpolation, held at ends)."""

    step_lengths: tuple[float, ...]
    deltas: tuple[float, ...]

    def __call__(self, step_length: float) -> float:
        return float(np.interp(step_length, self.step_lengths, self.deltas))


@dataclass(frozen=True)
class CrossingFrame:
    """Where the robot crosses: the obstacle frame and the lateral coordinate y_c of the
    crossing line in it (planner/walking_path.py: crossing_lateral; square to the path, the
    robot's path line y = 0 where it meets the obstacle's mid-line)."""

    box: SafetyBox
    lateral: float

    def transform_obstacle_to_world(self, xy_in_obstacle: np.ndarray) -> np.ndarray:
        """Points (..., 2) of the obstacle frame's ground plane to the world frame."""
        return rotate_xy(xy_in_obstacle, self.box.yaw) + np.asarray(self.box.position_xy)


@dataclass(frozen=True)
class DoubleSupport:
    """The chosen configuration of Fig. 2: step length X_aDS, root height Z_hDS (the paper's
    hip height: the root link origin above the ground) and the rest.

    ``rear`` stands before the obstacle, ``front`` beyond it with its heel on the safety
    boundary (point o_4). ``waist_xy`` and ``waist_yaw`` are in the world frame; knee angles
    (rad) and clearances (m, per leg-layout segment) are those of this configuration.
    """

    step_length: float
    root_height: float
    delta_ds: float
    rear: Foothold
    front: Foothold
    waist_xy: tuple[float, float]
    waist_yaw: float
    knee_rear: float
    knee_front: float
    clearance: dict[str, float]


@dataclass(frozen=True)
class FeasibilityProblem:
    """What the search needs: the crossing, the robot's sole and knee bound, the walking
    settings (step width, first leg), the waist yaw of the double support (rad), the root
    height of normal walking (m), the search settings and the delta_DS table."""

    crossing: CrossingFrame
    sole: Sole
    knee_min: float
    walking: WalkingSettings
    waist_yaw: float
    walking_root_height: float
    settings: FeasibilitySettings
    delta_ds: DeltaTable

    @property
    def front_side(self) -> str:
        """The leg that stands beyond the obstacle in the double support (the first over):
        ``walking.first_leg``; with ``auto``, the right leg over an obstacle turned to the left
        (the box's yaw >= 0, world frame), the left one over one turned to the right (the
        other way round, the foot turning in the approach's last step sweeps its heel onto
        the other sole)."""
        if self.walking.first_leg != "auto":
            return self.walking.first_leg
        return "right" if self.crossing.box.yaw >= 0.0 else "left"

    @property
    def minimal_step_length(self) -> float:
        """O_w + 2 S_w + d_ah + d_at: both feet just outside the safety box."""
        return minimal_step_length(self.crossing.box, self.sole)


def minimal_step_length(box: SafetyBox, sole: Sole) -> float:
    """O_w + 2 S_w + d_ah + d_at (m): the shortest step with both feet outside the box."""
    return 2 * box.half_width_x + sole.heel_to_ankle + sole.ankle_to_tip


def _grid(problem: FeasibilityProblem) -> tuple[np.ndarray, np.ndarray]:
    """The step lengths and root heights searched: a pinned one alone (``settings.step_length``,
    ``settings.root_height``), else the section III-A grid, its steps from the minimal one
    plus ``settings.step_length_extra`` (at most ``step_length_max``) up."""
    settings = problem.settings
    shortest = min(problem.minimal_step_length + settings.step_length_extra,
                   settings.step_length_max)
    lengths = np.linspace(shortest, settings.step_length_max,
                          settings.step_length_increments + 1)
    heights = problem.walking_root_height - np.linspace(0.0, settings.root_height_span,
                                                        settings.root_height_increments + 1)
    if settings.step_length is not None:
        lengths = np.array([settings.step_length])
    if settings.root_height is not None:
        heights = np.array([settings.root_height])
    return lengths, heights


def footholds(problem: FeasibilityProblem, step_length: float) -> tuple[Foothold, Foothold]:
    """Rear and front footholds for a step length: the front heel on o_4 (world frame)."""
    box, crossing = problem.crossing.box, problem.crossing
    front_x = box.half_width_x + problem.sole.heel_to_ankle
    sign = 1.0 if problem.front_side == "left" else -1.0
    half = 0.5 * problem.walking.step_width
    front = crossing.transform_obstacle_to_world(
        np.array([front_x, crossing.lateral + sign * half]))
    rear = crossing.transform_obstacle_to_world(
        np.array([front_x - step_length, crossing.lateral - sign * half]))
    rear_side = "right" if problem.front_side == "left" else "left"
    return (Foothold(rear_side, *rear, box.yaw), Foothold(problem.front_side, *front, box.yaw))


def _configurations(robot: Robot, problem: FeasibilityProblem, lengths: np.ndarray,
                    heights: np.ndarray):
    """Whole-body q (N, nq) of every (step length, root height) pair and its leg IK solutions.

    The root ("hip") is at X_hDS = delta_DS X_aDS from the rear ankle (eq. 5) and Y_hDS = 0
    (midway between the feet laterally), yawed by the waist rotation that brings the front
    hip forward.
    """
    n = len(lengths)
    crossing = problem.crossing
    front_x = crossing.box.half_width_x + problem.sole.heel_to_ankle
    deltas = np.array([problem.delta_ds(length) for length in lengths])
    waist_in_obstacle = np.column_stack([front_x - lengths + deltas * lengths,
                                         np.full(n, crossing.lateral)])
    yaw = crossing.box.yaw
    sign = 1.0 if problem.front_side == "left" else -1.0
    waist_yaw = yaw - sign * problem.waist_yaw
    root = np.column_stack([crossing.transform_obstacle_to_world(waist_in_obstacle), heights])
    q = configuration(robot, root, rotation_about("z", np.full(n, waist_yaw)),
                      np.tile(half_sitting_joints(robot), (n, 1)))
    sole_rot = rotation_about("z", np.full(n, yaw))
    unique, inverse = np.unique(lengths, return_inverse=True)
    pairs = [footholds(problem, length) for length in unique]
    solutions = {}
    for index, role in ((0, "rear"), (1, "front")):
        xy = np.array([pair[index].xy for pair in pairs])[inverse]
        side = pairs[0][index].side
        sole = np.column_stack([xy, np.zeros(n)])
        solutions[role] = solve_leg(robot, side, q, root_rotation(q), sole, sole_rot)
        q[:, list(robot.legs[side].joint_q)] = solutions[role].angles
    return q, solutions, deltas, waist_yaw


def _failures(robot: Robot, problem: FeasibilityProblem, q: np.ndarray, solutions: dict
              ) -> list[list[str]]:
    """For every configuration, the constraints it breaks (empty when it is feasible)."""
    n = len(q)
    out: list[list[str]] = [[] for _ in range(n)]
    for role, sol in solutions.items():
        side = _side_of(problem, role)
        leg = robot.legs[side]
        outside = ((sol.angles < leg.lower - BOUND_TOLERANCE)
                   | (sol.angles > leg.upper + BOUND_TOLERANCE))
        for k in range(n):
            if not sol.reachable[k]:
                out[k].append(f"the {role} leg cannot reach its foothold")
            elif sol.knee[k] < problem.knee_min:
                out[k].append(f"the {role} knee would straighten past q_min "
                              f"({np.degrees(sol.knee[k]):.1f} deg)")
            elif outside[k].any():
                joint = int(np.argmax(outside[k]))
                out[k].append(f"the {role} {LEG_ROLES[joint].replace('_', ' ')} "
                              f"({robot.config.leg(side).joints[joint]}) leaves its range")
    segments = leg_segments(robot, q)
    hits = segments_hit_box(*segments.flat(), problem.crossing.box).reshape(n, -1)
    for k in range(n):
        for j in np.flatnonzero(hits[k]):
            segment = segments.ids[j]
            role = "front" if segment.side == problem.front_side else "rear"
            out[k].append(f"the {role} {segment.part} collides with the obstacle")
    return [sorted(set(f)) for f in out]


def _side_of(problem: FeasibilityProblem, role: str) -> str:
    other = "right" if problem.front_side == "left" else "left"
    return problem.front_side if role == "front" else other


class Infeasible(InfeasibleError):
    """No configuration of the search passes; the message is the binding reason."""

    def __init__(self, reason: str):
        super().__init__(reason, bound="double support")


def search(robot: Robot, problem: FeasibilityProblem, limit: int) -> list[DoubleSupport]:
    """Search step lengths (increasing) and root heights (decreasing) for feasible double
    supports, section III-A; the first ``limit`` of them in search order. Raises Infeasible
    with the binding reason when there is none."""
    lengths, heights = _grid(problem)
    if problem.minimal_step_length > problem.settings.step_length_max:
        raise Infeasible(f"the obstacle with its margins needs a step of at least "
                         f"{problem.minimal_step_length:.3f} m, longer than the "
                         f"{problem.settings.step_length_max:.2f} m allowed")
    if lengths[0] < problem.minimal_step_length - PINNED_TOLERANCE:
        raise Infeasible(f"the pinned step of {lengths[0]:.3f} m is shorter than the "
                         f"{problem.minimal_step_length:.3f} m the obstacle with its margins "
                         "needs")
    ll, hh = (g.ravel() for g in np.meshgrid(lengths, heights, indexing="ij"))
    q, solutions, deltas, waist_yaw = _configurations(robot, problem, ll, hh)
    failures = _failures(robot, problem, q, solutions)
    feasible = [k for k, f in enumerate(failures) if not f][:limit]
    if not feasible:
        raise Infeasible(_reason(failures, ll, hh))
    segments = leg_segments(robot, q[feasible])
    distances = segment_box_distance(*segments.flat(), problem.crossing.box)
    distances = distances.reshape(len(feasible), -1)
    out = []
    for row, k in enumerate(feasible):
        rear, front = footholds(problem, ll[k])
        out.append(DoubleSupport(
            step_length=float(ll[k]), root_height=float(hh[k]), delta_ds=float(deltas[k]),
            rear=rear, front=front, waist_xy=tuple(float(v) for v in q[k, :2]),
            waist_yaw=float(waist_yaw), knee_rear=float(solutions["rear"].knee[k]),
            knee_front=float(solutions["front"].knee[k]),
            clearance={segment.label: float(d)
                       for segment, d in zip(segments.ids, distances[row])}))
    return out


def _reason(failures: list[list[str]], lengths: np.ndarray, heights: np.ndarray) -> str:
    """One line: the constraint that binds over the whole search, with its range."""
    counts = Counter(f for fs in failures for f in fs)
    top = ", ".join(f"{what} in {count} of {len(failures)}" for what, count in
                    counts.most_common(3))
    longest = [f for f, length in zip(failures, lengths) if length == lengths.max()]
    everywhere = set.intersection(*(set(f) for f in longest))
    binding = (f"; at the longest step {lengths.max():.3f} m "
               + " and ".join(sorted(everywhere)) + " at every root height") if everywhere else ""
    return (f"no double support over the obstacle for step lengths {lengths.min():.3f}-"
            f"{lengths.max():.3f} m and root heights {heights.max():.3f}-{heights.min():.3f} m: "
            f"{top} configurations{binding}")
