"""Swing-foot, root, waist and arm trajectories over the whole motion (sections III-B, IV).

Feet: clamped cubic splines for every swing (foot_splines), the step-over swings built on the
control points P1, P2 of eq. (6) in the stance foot's step frame, then mapped to the world.
Root (waist) height (the paper's hip height), waist rotation (with the chest counter-rotating
so the upper body keeps facing the walking direction) and the backward arm motion:
third-order polynomials with position and velocity boundary conditions (polynomials.py).
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..config.profile import StepOverSettings
from ..config.robot_config import Sole
from ..robot.geometry import rotate_xy, sole_rotation, yaw_rotation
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
class FeetMotion:
    """Per side ("right", "left"): the sole point beneath the ankle (N, 3), the foot pitch about
    its y axis (N,) and its yaw (N,), world frame; and for every swing its step, knots and, for
    the step-over swings, the control points P1, P2 and the cap point (world frame)."""

    position: dict[str, np.ndarray]
    pitch: dict[str, np.ndarray]
    yaw: dict[str, np.ndarray]
    knots: tuple[tuple[Step, SwingKnots, dict], ...]

    def rotation(self, side: str) -> np.ndarray:
        """Foot rotations (N, 3, 3) in the world frame: Rz(yaw) Ry(pitch)."""
        return sole_rotation(self.pitch[side], self.yaw[side])

    def cropped(self, keep) -> FeetMotion:
        """The feet at the samples ``keep`` (a slice or an index array); the knots stay."""
        return FeetMotion(position={s: v[keep] for s, v in self.position.items()},
                          pitch={s: v[keep] for s, v in self.pitch.items()},
                          yaw={s: v[keep] for s, v in self.yaw.items()}, knots=self.knots)


def transform_world_to_step(stance: Foothold, xy_in_world: np.ndarray) -> np.ndarray:
    """Ground points (..., 2) of the world frame in the step frame of the ``stance`` foot."""
    return rotate_xy(np.asarray(xy_in_world) - stance.xy, -stance.yaw)


def transform_step_to_world(stance: Foothold, xy_in_step: np.ndarray) -> np.ndarray:
    """Ground points (N, 2) of the ``stance`` foot's step frame in the world frame:
    p R(yaw)^T + stance, as a matrix product over the points."""
    return np.asarray(xy_in_step) @ yaw_rotation(stance.yaw).T + stance.xy


def step_over_geometry(step: Step, box: SafetyBox, sole: Sole) -> StepOverGeometry:
    """The safety box in the step frame of ``step``'s stance foot (feet square to the box)."""
    stance_x = to_obstacle_frame(np.array([step.stance.x, step.stance.y, 0.0]), box)[0]
    return StepOverGeometry(x_near=-box.half_width_x - stance_x, x_far=box.half_width_x - stance_x,
                            top=box.height_z, heel_to_ankle=sole.heel_to_ankle,
                            ankle_to_tip=sole.ankle_to_tip)


def swing_knots_in_world(step: Step, box: SafetyBox, sole: Sole, step_height: float,
                         over: StepOverSettings
                         ) -> tuple[SwingKnots, dict[str, tuple[float, ...]]]:
    """The knots of one swing in the world frame and, for a step-over swing, its control
    points P1, cap and P2 as (t, x, y, z), world frame (empty for a normal step).

    A normal step rises to ``step_height``; a step-over swing is planned in the stance foot's
    step frame with the settings of its leg (``over.leading`` for the first leg over the
    obstacle, ``over.trailing`` for the second) and mapped to the world frame.
    """
    if step.kind not in ("over1", "over2"):
        return normal_step_knots(step.t_start, step.t_end, tuple(step.start.xy),
                                 tuple(step.end.xy), step_height,
                                 yaw_start=step.start.yaw, yaw_end=step.end.yaw), {}
    start_in_step = transform_world_to_step(step.stance, step.start.xy)
    end_in_step = transform_world_to_step(step.stance, step.end.xy)
    geometry = step_over_geometry(step, box, sole)
    leg = over.leading if step.kind == "over1" else over.trailing
    (_, z1), (_, z2) = control_points(geometry, leg.omega1, leg.omega2)
    # The cap point limits the swing to the highest of the box top and P1, P2, plus a margin.
    cap = max(box.height_z, z1, z2) + over.swing_cap_above_box
    in_step = step_over_knots(step.t_start, step.t_end, tuple(start_in_step), tuple(end_in_step),
                              geometry, leg, swing_height_cap=cap,
                              n_touchdown=over.touchdown_points, n_cap=over.cap_points,
                              heel_on_far_face=True)
    xy = transform_step_to_world(step.stance, np.column_stack([in_step.x, in_step.y]))
    knots = SwingKnots(times=in_step.times, x=xy[:, 0], y=xy[:, 1], z=in_step.z,
                       pitch=in_step.pitch, yaw=in_step.yaw + step.stance.yaw)
    marks = {}
    for name, t in zip(("P1", "cap", "P2"), split_times(step.t_start, step.t_end,
                                                        leg.time_factors)):
        k = int(np.argmin(np.abs(knots.times - t)))
        marks[name] = (float(knots.times[k]), float(knots.x[k]), float(knots.y[k]),
                       float(knots.z[k]))
    return knots, marks


def feet_motion(plan: FootstepPlan, times: np.ndarray, box: SafetyBox, sole: Sole,
                step_height: float, over: StepOverSettings) -> FeetMotion:
    """Both feet over ``times``: on their footholds, or on their swing splines (world frame)."""
    position, pitch, yaw, knots = {}, {}, {}, []
    for side, foot in plan.initial.items():
        position[side] = np.tile([foot.x, foot.y, 0.0], (len(times), 1))
        pitch[side] = np.zeros(len(times))
        yaw[side] = np.full(len(times), foot.yaw)
    for step in plan.steps:
        k, marks = swing_knots_in_world(step, box, sole, step_height, over)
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
    """Root (waist) height above the ground (N) and yaw (N) in the world frame, the waist's
    rotation relative to the feet (N), chest yaw and pitch joint angles (N), and the added
    shoulder pitch (N)."""

    root_height: np.ndarray
    root_yaw: np.ndarray
    waist_rotation: np.ndarray
    chest_yaw: np.ndarray
    chest_pitch: np.ndarray
    arm_pitch: np.ndarray

    def cropped(self, keep) -> BodyMotion:
        """The body motion at the samples ``keep`` (a slice or an index array)."""
        return BodyMotion(**{f.name: getattr(self, f.name)[keep]
                             for f in dataclasses.fields(self)})


def body_motion(plan: FootstepPlan, times: np.ndarray, feet: FeetMotion,
                walking_root_height: float, step_over_root_height: float,
                waist_rotation: float, chest_pitch: float, arm_pitch_back: float,
                hip_rise: tuple[float, float] = (0.0, 0.5)) -> BodyMotion:
    """Section IV: the root ("hip" in the paper) goes down to Z_hDS during the first step-over
    step and back up during the second; the waist turns by ``waist_rotation`` (signed) and
    back with the same timing while the chest counter-rotates; the arms swing back by
    ``arm_pitch_back``.

    With ``hip_rise`` = (rise, fraction), rise > 0, the root goes on up during the second
    step: from Z_hDS at the second leg's lift-off to Z_hDS + rise at that fraction of the
    step, then to the walking height at touch-down, each a rest-to-rest cubic (section IV's
    polynomials with position and velocity boundary conditions): the second leg's knee passes
    over the obstacle higher while the stance leg, the hip nearing its foot, still reaches."""
    over1, over2 = plan.step("over1"), plan.step("over2")

    def profile(peak: float, rest: float = 0.0) -> np.ndarray:
        return piecewise_profile(times, [(over1.t_start, over1.t_end, peak),
                                         (over2.t_start, over2.t_end, rest)], rest)

    turn = profile(waist_rotation)
    feet_yaw = np.angle(np.exp(1j * feet.yaw["right"]) + np.exp(1j * feet.yaw["left"]))
    return BodyMotion(root_height=root_height(times, over1, over2, walking_root_height,
                                              step_over_root_height, hip_rise),
                      root_yaw=np.unwrap(feet_yaw) + turn, waist_rotation=turn, chest_yaw=-turn,
                      chest_pitch=profile(chest_pitch), arm_pitch=profile(arm_pitch_back))


def root_height(times: np.ndarray, over1: Step, over2: Step, walking: float, double_support: float,
                hip_rise: tuple[float, float]) -> np.ndarray:
    """The root height (m above the ground) at ``times`` (s): ``walking`` down to
    ``double_support`` (Z_hDS) over the first step-over step ``over1``, back over the second
    ``over2``, through Z_hDS + rise at the fraction of ``over2`` that ``hip_rise`` =
    (rise, fraction) gives when rise > 0 (``body_motion``)."""
    rise, fraction = hip_rise
    segments = [(over1.t_start, over1.t_end, double_support)]
    if rise > 0.0:
        peak = over2.t_start + fraction * (over2.t_end - over2.t_start)
        segments += [(over2.t_start, peak, double_support + rise), (peak, over2.t_end, walking)]
    else:
        segments.append((over2.t_start, over2.t_end, walking))
    return piecewise_profile(times, segments, walking)
