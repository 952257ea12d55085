"""Swing-foot, hip, waist and arm trajectories over the whole motion (sections III-B and IV).

Feet: clamped cubic splines for every swing (foot_splines), the step-over swings built on the
control points P1, P2 of eq. (6) in the stance foot's step frame, then mapped to the world.
Hip height, waist rotation (with the chest counter-rotating so the upper body keeps facing the
walking direction) and the backward arm motion: third-order polynomials with position and
velocity boundary conditions (polynomials.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..robot.leg_ik import rot_y, rot_z
from .collision import SafetyBox, to_obstacle_frame
from .feasibility import Foothold
from .foot_splines import (
    StepOverGeometry,
    SwingKnots,
    control_points,
    normal_step_knots,
    split_times,
    step_over_knots,
    swing_trajectory,
)
from .footsteps import FootstepPlan, Step
from .polynomials import piecewise_profile


@dataclass(frozen=True)
class SwingSettings:
    """What the swing splines need (lengths in m, angles in rad)."""

    heel_to_ankle: float
    ankle_to_tip: float
    step_height: float
    omega1: float
    omega2: float
    trailing_omega1: float
    trailing_omega2: float
    cap_above_box: float
    time_factors: tuple[float, float, float, float]
    trailing_time_factors: tuple[float, float, float, float]
    touchdown_points: int
    cap_points: int


@dataclass(frozen=True)
class FeetMotion:
    """Per side ("right", "left"): the sole point beneath the ankle (N, 3), the foot pitch about
    its y axis (N,) and its yaw (N,), world frame; and for every swing its step, knots and, for
    the step-over swings, the control points P1, P2 and the cap point (world)."""

    position: dict[str, np.ndarray]
    pitch: dict[str, np.ndarray]
    yaw: dict[str, np.ndarray]
    knots: tuple[tuple[Step, SwingKnots, dict], ...]

    def rotation(self, side: str) -> np.ndarray:
        """Foot rotations (N, 3, 3): Rz(yaw) Ry(pitch)."""
        return rot_z(self.yaw[side]) @ rot_y(self.pitch[side])


def _step_frame(stance: Foothold):
    c, s = math.cos(stance.yaw), math.sin(stance.yaw)
    return np.array([[c, -s], [s, c]]), stance.xy


def step_over_geometry(step: Step, box: SafetyBox, settings: SwingSettings) -> StepOverGeometry:
    """The safety box in the step frame of ``step``'s stance foot (feet square to the box)."""
    stance_x = to_obstacle_frame(np.array([step.stance.x, step.stance.y, 0.0]), box)[0]
    return StepOverGeometry(x_near=-box.half_width_x - stance_x, x_far=box.half_width_x - stance_x,
                            top=box.height_z, heel_to_ankle=settings.heel_to_ankle,
                            ankle_to_tip=settings.ankle_to_tip)


def swing_knots(step: Step, box: SafetyBox, settings: SwingSettings
                ) -> tuple[SwingKnots, dict[str, tuple[float, ...]]]:
    """The knots of one swing in the world frame and, for a step-over swing, its control
    points P1, cap and P2 as (t, x, y, z), world frame (empty for a normal step)."""
    if step.kind not in ("over1", "over2"):
        return normal_step_knots(step.t_start, step.t_end, tuple(step.start.xy),
                                 tuple(step.end.xy), settings.step_height,
                                 yaw_start=step.start.yaw, yaw_end=step.end.yaw), {}
    rot, origin = _step_frame(step.stance)
    start = rot.T @ (step.start.xy - origin)
    end = rot.T @ (step.end.xy - origin)
    geometry = step_over_geometry(step, box, settings)
    leading = step.kind == "over1"
    omega1, omega2 = ((settings.omega1, settings.omega2) if leading else
                      (settings.trailing_omega1, settings.trailing_omega2))
    factors = settings.time_factors if leading else settings.trailing_time_factors
    (_, z1), (_, z2) = control_points(geometry, omega1, omega2)
    # The cap point limits the swing to the highest of the box top and P1, P2, plus a margin.
    cap = max(box.height_z, z1, z2) + settings.cap_above_box
    local = step_over_knots(step.t_start, step.t_end, tuple(start), tuple(end), geometry,
                            omega1, omega2, swing_height_cap=cap,
                            n_touchdown=settings.touchdown_points, n_cap=settings.cap_points,
                            time_factors=factors, heel_on_far_face=True)
    xy = np.column_stack([local.x, local.y]) @ rot.T + origin
    knots = SwingKnots(times=local.times, x=xy[:, 0], y=xy[:, 1], z=local.z,
                       pitch=local.pitch, yaw=local.yaw + step.stance.yaw)
    marks = {}
    for name, t in zip(("P1", "cap", "P2"), split_times(step.t_start, step.t_end, factors)):
        k = int(np.argmin(np.abs(knots.times - t)))
        marks[name] = (float(knots.times[k]), float(knots.x[k]), float(knots.y[k]),
                       float(knots.z[k]))
    return knots, marks


def feet_motion(plan: FootstepPlan, times: np.ndarray, box: SafetyBox,
                settings: SwingSettings) -> FeetMotion:
    """Both feet over ``times``: on their footholds, or on their swing splines."""
    position, pitch, yaw, knots = {}, {}, {}, []
    for side, foot in plan.initial.items():
        position[side] = np.tile([foot.x, foot.y, 0.0], (len(times), 1))
        pitch[side] = np.zeros(len(times))
        yaw[side] = np.full(len(times), foot.yaw)
    for step in plan.steps:
        k, marks = swing_knots(step, box, settings)
        knots.append((step, k, marks))
        inside = (times >= step.t_start) & (times <= step.t_end)
        after = times > step.t_end
        p, a, y = swing_trajectory(k).evaluate(times[inside])
        position[step.side][inside], pitch[step.side][inside], yaw[step.side][inside] = p, a, y
        position[step.side][after] = [step.end.x, step.end.y, 0.0]
        pitch[step.side][after] = 0.0
        yaw[step.side][after] = step.end.yaw
    return FeetMotion(position=position, pitch=pitch, yaw=yaw, knots=tuple(knots))


@dataclass(frozen=True)
class BodyMotion:
    """Hip height (root z, N), root yaw (N) in the world frame, the waist's rotation relative
    to the feet (N), chest yaw and pitch joint angles (N), and the added shoulder pitch (N)."""

    hip_height: np.ndarray
    root_yaw: np.ndarray
    waist_rotation: np.ndarray
    chest_yaw: np.ndarray
    chest_pitch: np.ndarray
    arm_pitch: np.ndarray


def body_motion(plan: FootstepPlan, times: np.ndarray, feet: FeetMotion, walking_height: float,
                step_over_height: float, waist_rotation: float, chest_pitch: float,
                arm_pitch_back: float) -> BodyMotion:
    """Section IV: the hip goes down to Z_hDS during the first step-over step and back up
    during the second; the waist turns by ``waist_rotation`` (signed) and back with the same
    timing while the chest counter-rotates; the arms swing back by ``arm_pitch_back``."""
    over1, over2 = plan.step("over1"), plan.step("over2")

    def profile(peak: float, rest: float = 0.0) -> np.ndarray:
        return piecewise_profile(times, [(over1.t_start, over1.t_end, peak),
                                         (over2.t_start, over2.t_end, rest)], rest)

    turn = profile(waist_rotation)
    feet_yaw = np.angle(np.exp(1j * feet.yaw["right"]) + np.exp(1j * feet.yaw["left"]))
    return BodyMotion(hip_height=profile(step_over_height, walking_height),
                      root_yaw=np.unwrap(feet_yaw) + turn, waist_rotation=turn, chest_yaw=-turn,
                      chest_pitch=profile(chest_pitch), arm_pitch=profile(arm_pitch_back))
