"""The pattern generator of Fig. 1, from the obstacle to the motion.

feasibility (III-A) -> footsteps -> reference: ZMP reference, feet, root, waist and arm
trajectories (III-B, IV) -> preview stages: stage 1, whole-body IK, multibody ZMP, stage 2 on
the ZMP error, whole-body IK -> guards (joint limits, clearance to the obstacle and between
the legs, soles above the ground). Each stage is a public
function; ``plan_motion`` chains them. Pure: no file I/O.
"""

from __future__ import annotations

import dataclasses
from collections import Counter
from dataclasses import dataclass

import numpy as np

from ..config import Obstacle, Profile
from ..config.profile import PreviewSettings
from ..config.robot_config import Sole
from ..errors import InfeasibleError, InputError, SolverError, StepoverError
from ..robot import LegSolution, Robot
from ..robot.geometry import SOLE_CORNERS, Segments, leg_and_sole_segments
from ..robot.leg_ik import BOUND_TOLERANCE
from ..robot.posture import com_positions, half_sitting_joints, stand
from .adaptation import adapted_rotations, for_obstacle, refined, towering_heights
from .bounds import (
    Assessment,
    Margin,
    clearance_margin,
    ground_margins,
    inverse_dynamics,
    joint_range_margins,
    joint_speed_margins,
    joint_speeds,
    joint_torque_margins,
    knee_margins,
    reach_margins,
    signed_box_clearance,
    stance,
    support_margin,
)
from .collision import (
    SafetyBox,
    safety_box,
    segment_box_distance,
    segment_box_distance_bounds,
    segment_box_penetration,
    segments_hit_box,
    segments_near_box,
)
from .delta_ds import delta_table
from .feasibility import (
    CrossingFrame,
    DeltaTable,
    DoubleSupport,
    FeasibilityProblem,
    minimal_step_length,
    search,
)
from .footsteps import FootstepPlan, Timing, plan_footsteps, zmp_reference
from .leg_clearance import (
    LEG_VOLUME_CLEARANCE,
    check_leg_clearance,
    check_leg_volumes,
    check_stance_width,
    leg_clearance,
    leg_volume_clearance,
)
from .motion import Motion
from .multibody_zmp import multibody_zmp, velocities
from .preview_control import PreviewGains, PreviewResult, correct, preview_gains, track
from .trajectories import BodyMotion, FeetMotion, body_motion, feet_motion
from .walking_path import check_on_path, crossing_lateral
from .whole_body import check_fit, check_legs, solve_whole_body

CONTACT_TOLERANCE = 1e-3
"""m: a point this close to the safety box's surface counts as touching, not entering."""
CLEARANCE_PERIOD = 0.02
"""s: the clearance to the boxes is measured on samples this far apart (the entry into the
safety box is tested on every sample)."""
DIFFERENCE_REACH = 2
"""Samples back that the multibody ZMP of a sample depends on: its acceleration is the central
difference of the velocities, each the central difference of the configurations."""
GROUND_TOLERANCE = 1e-4
"""m: a sole corner this little below the ground counts as on it (a swing sole turning about
its heel or toe at lift-off dips by micrometres between the samples of its splines)."""


@dataclass(frozen=True, eq=False)
class Plan:
    """Everything the planner decided: the motion and the decisions behind it."""

    obstacle: Obstacle
    profile: Profile
    box: SafetyBox
    crossing: CrossingFrame
    delta_table: DeltaTable
    double_support: DoubleSupport
    footsteps: FootstepPlan
    feet: FeetMotion
    body: BodyMotion
    motion: Motion
    min_clearance_box: float
    min_clearance_box_where: str
    min_clearance_obstacle: float
    min_clearance_obstacle_where: str
    min_leg_clearance: float
    min_leg_clearance_where: str


@dataclass(frozen=True)
class Standing:
    """The robot standing half-sitting: the root height above the ground (m) of normal
    walking, how far the whole-body CoM is ahead of the root (m, along the feet) and the
    CoM's height above the ground (m)."""

    root_height: float
    com_ahead_of_root: float
    com_height: float


@dataclass(frozen=True, eq=False)
class Reference:
    """What the preview stages track and follow, on the sample times ``times`` (N,): the
    desired ZMP (N, 2), the feet and the body motion, world frame."""

    times: np.ndarray
    zmp: np.ndarray
    feet: FeetMotion
    body: BodyMotion

    def cropped(self, keep) -> Reference:
        """The reference at the samples ``keep`` (a slice or an index array)."""
        return Reference(times=self.times[keep], zmp=self.zmp[keep],
                         feet=self.feet.cropped(keep), body=self.body.cropped(keep))


@dataclass(frozen=True, eq=False)
class Stages:
    """The outcome of the preview stages: whole-body q (N, nq), the leg IK by side, the
    multibody ZMP before (zmp1) and after (zmp2) the second stage, the multibody CoM (N, 3),
    the cart-table CoM of stage 1 (N, 2), world frame; and the largest CoM-fit miss (N,), m,
    of the IK passes."""

    q: np.ndarray
    legs: dict[str, LegSolution]
    zmp1: np.ndarray
    zmp2: np.ndarray
    com: np.ndarray
    com_stage1: np.ndarray
    miss: np.ndarray

    def cropped(self, keep) -> Stages:
        """The stages at the samples ``keep`` (a slice or an index array)."""
        return Stages(q=self.q[keep], legs={s: leg.cropped(keep) for s, leg in self.legs.items()},
                      zmp1=self.zmp1[keep], zmp2=self.zmp2[keep], com=self.com[keep],
                      com_stage1=self.com_stage1[keep], miss=self.miss[keep])


@dataclass(frozen=True)
class Clearances:
    """The smallest distance (m) from the shanks and soles to the safety box and to the
    obstacle during the step-over steps, and between the legs over the whole motion, and
    which segments when."""

    box: float
    box_where: str
    obstacle: float
    obstacle_where: str
    legs: float
    legs_where: str


def crossing_frame(obstacle: Obstacle, profile: Profile, sole: Sole) -> CrossingFrame:
    """The obstacle's safety box and where along it the robot crosses
    (planner/walking_path.py: crossing_lateral)."""
    box = safety_box(obstacle.position, obstacle.yaw, obstacle.height, obstacle.width,
                     obstacle.length, profile.margins.height, profile.margins.width)
    return CrossingFrame(box=box, lateral=crossing_lateral(
        obstacle, profile.margins.width, sole, profile.walking.step_width))


def standing(robot: Robot) -> Standing:
    """The half-sitting robot standing at the world origin."""
    start = stand(robot, half_sitting_joints(robot))
    com = com_positions(robot, start[None])[0]
    return Standing(root_height=float(start[2]), com_ahead_of_root=float(com[0] - start[0]),
                    com_height=float(com[2]))


def gains(settings: PreviewSettings) -> PreviewGains:
    """The preview-control gains of the profile's cart-table model and weights."""
    return preview_gains(settings.com_height, settings.dt, settings.preview_time,
                         settings.q_error, settings.r_input)


def delta_ds_table(robot: Robot, profile: Profile, preview: PreviewGains, box: SafetyBox,
                   com_ahead_of_root: float) -> DeltaTable:
    """The delta_DS look-up table of eq. (5) over the searched step lengths, or the
    profile's fallback value when the table is off."""
    feas = profile.feasibility
    minimal = minimal_step_length(box, robot.config.sole)
    if not feas.delta_ds_table:
        return DeltaTable((minimal,), (feas.delta_ds_fallback,))
    support = robot.config.support_polygon
    offset = support.centre_x if profile.step_over.zmp_at_sole_centre else 0.0
    lengths = np.linspace(min(minimal, feas.step_length_max), feas.step_length_max,
                          feas.step_length_increments + 1)
    return delta_table(preview, lengths, profile.step_over.single_support,
                       profile.step_over.double_support, offset, com_ahead_of_root)


def feasibility_problem(robot: Robot, profile: Profile, crossing: CrossingFrame,
                        walking_root_height: float, table: DeltaTable) -> FeasibilityProblem:
    """The section III-A search over the robot's sole and the profile's settings."""
    return FeasibilityProblem(
        crossing=crossing, sole=robot.config.sole, knee_min=robot.config.knee_min,
        walking=profile.walking, waist_yaw=profile.step_over.waist_yaw,
        walking_root_height=walking_root_height, settings=profile.feasibility, delta_ds=table)


def footsteps(ds: DoubleSupport, profile: Profile) -> FootstepPlan:
    """The step sequence over the double support ``ds`` with the profile's timings."""
    walk, over = profile.walking, profile.step_over
    return plan_footsteps(ds, walk.step_length, walk.step_width, walk.turn_max,
                          Timing(walk.single_support, walk.double_support),
                          Timing(over.single_support, over.double_support),
                          walk.start_duration, walk.end_duration, walk.recovery_steps)


def padding(settings: PreviewSettings, preview: PreviewGains) -> int:
    """Samples planned standing still before t = 0 and then cut off: each preview stage
    reacts to what it sees one window ahead, so the cascade of stages needs (stages) windows
    of standing (section II: "2NL future ZMP points")."""
    stages = 1 + (settings.second_stage_passes if settings.second_stage else 0)
    return stages * preview.preview_steps


def sample_times(steps: FootstepPlan, settings: PreviewSettings, pad: int) -> np.ndarray:
    """The sample times (s) from ``pad`` samples before t = 0 to the end of ``steps``."""
    n = int(round(steps.duration / settings.dt)) + 1
    return np.round(np.arange(-pad, n) * settings.dt, 9)


def reference(robot: Robot, profile: Profile, box: SafetyBox, ds: DoubleSupport,
              steps: FootstepPlan, walking_root_height: float, pad: int) -> Reference:
    """The ZMP reference, the feet and the body on the samples from ``pad`` samples before
    t = 0 to the end of ``steps`` (sections III-B and IV)."""
    pre, walk, over, sole = profile.preview, profile.walking, profile.step_over, robot.config.sole
    times = sample_times(steps, pre, pad)
    zmp = zmp_reference(steps, times, robot.config.support_polygon.centre_x,
                        over.zmp_at_sole_centre, walk.zmp_shift, over.zmp_lead)
    feet = feet_motion(steps, times, box, sole, walk.step_height, over)
    body = body_motion(steps, times, feet, walking_root_height, ds.root_height - over.root_drop,
                       ds.waist_yaw - box.yaw, over.chest_pitch,
                       over.arm_pitch_back if over.arm_motion else 0.0, over.hip_rise)
    return Reference(times=times, zmp=zmp, feet=feet, body=body)


def preview_stages(robot: Robot, preview: PreviewGains, settings: PreviewSettings,
                   ref: Reference, stage1: PreviewResult, body: BodyMotion,
                   kept_from: int = 0) -> Stages:
    """Fig. 1: stage 1's CoM (``stage1 = track(preview, ref.zmp)``) through the whole-body IK
    to the multibody ZMP, then the second stage on the error Delta-ZMP = ZMP_multibody -
    ZMP_ref, its Delta-CoM subtracted from the CoM, and the IK again
    (``settings.second_stage_passes`` times on the remaining error). ``body`` is the
    reference's or a variant of it (the arms held, for Fig. 5).

    The samples before ``kept_from`` are planned for the preview stages to look ahead through
    and are cut off afterwards: the last pass solves the samples from DIFFERENCE_REACH before
    ``kept_from`` on (the multibody ZMP's differences reach that far back, so every kept
    sample is what solving them all gives), and before them the Stages hold the previous
    pass's motion."""
    joints = upper_body_joints(robot, body, len(ref.times))
    solution = solve_whole_body(robot, stage1.com, body.root_height, body.root_yaw, ref.feet,
                                joints, None)
    miss = solution.miss
    zmp1, com = multibody_zmp(robot, solution.q, settings.dt, solution.com)
    zmp, target = zmp1, stage1
    passes = settings.second_stage_passes if settings.second_stage else 0
    for done in range(1, passes + 1):
        previous, target = target, correct(preview, target, zmp - ref.zmp)
        part = slice(max(0, kept_from - DIFFERENCE_REACH) if done == passes else 0, None)
        start = solution.start_for(target.com - previous.com).cropped(part)
        solution = solution.replaced(part, solve_whole_body(
            robot, target.com[part], body.root_height[part], body.root_yaw[part],
            ref.feet.cropped(part), joints[part], start))
        miss = np.maximum(miss, solution.miss)
        solved = multibody_zmp(robot, solution.q[part], settings.dt, solution.com[part])
        valid = slice(kept_from - part.start if part.start else 0, None)
        zmp, com = zmp.copy(), com.copy()
        zmp[part][valid], com[part][valid] = solved[0][valid], solved[1][valid]
    return Stages(q=solution.q, legs=solution.legs, zmp1=zmp1, zmp2=zmp, com=com,
                  com_stage1=stage1.com, miss=miss)


def guards(robot: Robot, obstacle: Obstacle, box: SafetyBox, q: np.ndarray, times: np.ndarray,
           steps: FootstepPlan, profile: Profile) -> Clearances:
    """The bounds of the final motion: every joint in range and under its speed limit with
    the reserve verify demands (``profile.verify.joint_utilisation_max``), no shank or sole
    segment inside the safety box, no sole corner below the ground, the legs
    ``profile.margins.leg_clearance`` (m) apart at every sample and their collision volumes
    LEG_VOLUME_CLEARANCE apart; InfeasibleError naming the first broken."""
    check_joint_limits(robot, q, times, profile.verify.joint_utilisation_max)
    obstacle_box = safety_box(obstacle.position, obstacle.yaw, obstacle.height, obstacle.width,
                              obstacle.length, 0.0, 0.0)
    bodies = leg_and_sole_segments(robot, q)
    (to_box, box_where), (to_obstacle, obstacle_where) = motion_clearance(
        bodies.of_parts(("shin", "calf", "sole")), times, [box, obstacle_box], steps)
    check_soles_above_ground(bodies, times, GROUND_TOLERANCE)
    legs = leg_clearance(bodies, times)
    check_leg_clearance(legs, profile.margins.leg_clearance)
    check_leg_volumes(leg_volume_clearance(robot, q, bodies, times, LEG_VOLUME_CLEARANCE),
                      LEG_VOLUME_CLEARANCE)
    return Clearances(to_box, box_where, to_obstacle, obstacle_where, legs.distance, legs.where)


def plan_motion(robot: Robot, obstacle: Obstacle, profile: Profile) -> Plan:
    """Plan the step over ``obstacle``, with the profile's tall, wide and towering rules
    (planner/adaptation.py: for_obstacle; a refused towering blend gives way to the next
    taller one, towering_heights); raises InfeasibleError with the binding reason, and
    InputError when the profile's feet standing side by side would touch."""
    check_stance_width(robot.config.sole, profile.walking.step_width,
                       profile.margins.leg_clearance, profile.source)
    check_on_path(obstacle, profile.walking.step_width)
    still, preview = standing(robot), gains(profile.preview)
    refusals: list[StepoverError] = []
    for height in towering_heights(profile.step_over.towering, obstacle.height):
        try:
            return _plan_ruled(robot, obstacle, for_obstacle(profile, height, obstacle.width),
                               still, preview)
        except (InfeasibleError, SolverError) as exc:
            refusals.append(exc)
    closest = _closest(refusals)
    if len(refusals) == 1 or not isinstance(closest, InfeasibleError):
        raise closest
    raise InfeasibleError(f"{closest} (the closest of the towering step-overs blended for "
                          f"{len(refusals)} heights from {obstacle.height:.3f} m up)",
                          bound=closest.bound, joint=closest.joint, margin=closest.margin)


def _closest(refusals: list[StepoverError]) -> StepoverError:
    """The refusal that came closest: the largest normalised margin of its worst violation
    (planner/bounds.py), the first of equals; the last one when none has a margin."""
    assessed = [e for e in refusals if getattr(e, "margin", None) is not None]
    return max(assessed, key=lambda e: e.margin) if assessed else refusals[-1]


def _plan_ruled(robot: Robot, obstacle: Obstacle, profile: Profile, still: Standing,
                preview: PreviewGains) -> Plan:
    """``plan_motion`` with ``profile``'s tall, wide and towering rules applied, the robot
    standing as ``still`` and the preview gains ``preview`` (the profile's)."""
    check_zmp_lead(robot.config.support_polygon, profile)
    crossing = crossing_frame(obstacle, profile, robot.config.sole)
    table = delta_ds_table(robot, profile, preview, crossing.box, still.com_ahead_of_root)
    problem = feasibility_problem(robot, profile, crossing, still.root_height, table)
    candidates = search(robot, problem, profile.feasibility.motion_attempts)
    # Fig. 1's feedback (d)-(g) to the step-over planner: a double support that is feasible
    # but whose motion breaks a bound (a swing knee overstretching, say) or defeats the CoM
    # fit gives way to the next configuration of the search.
    failures = []
    for ds in candidates:
        floor = max((m for _, e in failures if (m := getattr(e, "margin", None)) is not None),
                    default=-np.inf)
        try:
            return _plan_over(robot, obstacle, profile, crossing, table, ds, preview,
                              still.root_height, floor)
        except (InfeasibleError, SolverError) as exc:
            failures.append((ds, exc))
    raise _no_motion(failures)


def _no_motion(failures: list[tuple[DoubleSupport, StepoverError]]) -> StepoverError:
    """The error of a search whose every double support failed: the failures counted by
    the bound they broke, and the attempt that came closest (the largest normalised margin
    of its worst violation, planner/bounds.py; else the last one)."""
    counts = Counter(getattr(exc, "bound", None) or "solver failure" for _, exc in failures)
    exc = _closest([e for _, e in failures])
    ds = next(d for d, e in failures if e is exc)
    tally = ", ".join(f"{n} {kind}" for kind, n in counts.most_common())
    text = (f"no feasible double support gives a feasible motion ({len(failures)} tried: "
            f"{tally}); the closest, step {ds.step_length:.3f} m, root {ds.root_height:.3f} m: "
            f"{exc}")
    if all(isinstance(e, SolverError) for _, e in failures):
        return SolverError(text)
    return InfeasibleError(text, bound=getattr(exc, "bound", None),
                           joint=getattr(exc, "joint", None), margin=getattr(exc, "margin", None))


@dataclass(frozen=True, eq=False)
class _Round:
    """One round of the adaptive motion: its profile, steps, reference, preview stages (not
    cropped), the refusal of its legs or CoM fit (None when they hold) and, when it was
    assessed, its margins to every bound (``assessment``)."""

    profile: Profile
    steps: FootstepPlan
    ref: Reference
    stage1: PreviewResult
    stages: Stages
    refused: StepoverError | None
    found: Assessment | None = None

    @property
    def margin(self) -> float:
        """The worst normalised margin of the assessed round."""
        return self.found.objective


def _one_round(robot: Robot, profile: Profile, crossing: CrossingFrame, ds: DoubleSupport,
               preview: PreviewGains, walking_root_height: float, pad: int) -> _Round:
    """The motion over ``ds`` with ``profile`` (the foot rotations kept above the ground
    first), its legs and CoM fit checked."""
    steps = footsteps(ds, profile)
    profile = adapted_rotations(steps, crossing.box, robot.config.sole,
                                sample_times(steps, profile.preview, pad), profile,
                                GROUND_TOLERANCE)
    ref = reference(robot, profile, crossing.box, ds, steps, walking_root_height, pad)
    stage1 = track(preview, ref.zmp)
    stages = preview_stages(robot, preview, profile.preview, ref, stage1, ref.body, pad)
    try:
        check_legs(robot, stages.legs, ref.times)
        check_fit(stages.miss, ref.times)
        refused = None
    except (InfeasibleError, SolverError) as exc:
        refused = exc
    return _Round(profile, steps, ref, stage1, stages, refused)


def _plan_over(robot: Robot, obstacle: Obstacle, profile: Profile, crossing: CrossingFrame,
               table: DeltaTable, ds: DoubleSupport, preview: PreviewGains,
               walking_root_height: float, floor: float) -> Plan:
    """The motion over the double support ``ds``, every stage in turn, with the adaptive
    motion (planner/adaptation.py): the foot rotations kept above the ground, and the root,
    the swings' timing and their foot rotations refined from the planned motion up to
    ``step_over.adaptation_rounds`` times. A round that does not raise the worst normalised
    margin (``assessment``) above that of the best round before it, or above ``floor`` (the
    best of the motions over the double supports tried before), ends the rounds, and the
    best round is kept: refining a motion no better than one already refused chases, most
    often, the artefacts of a leg at full reach (speed and torque spikes of its IK). A first
    round no better than ``floor`` is not refined at all.
    The Plan's profile is the effective one: adapted, with ``ds`` pinned."""
    pad = padding(profile.preview, preview)
    keep = slice(pad, None)
    rounds = profile.step_over.adaptation_rounds
    best = None

    def assessed_round(this: _Round) -> _Round:
        return dataclasses.replace(this, found=assessment(
            robot, this.profile, crossing.box, this.ref.cropped(keep),
            this.stages.cropped(keep), this.steps))

    for round_ in range(rounds + 1):
        this = _one_round(robot, profile, crossing, ds, preview, walking_root_height, pad)
        if round_ == 0 and floor > -np.inf:
            this = assessed_round(this)
            if not this.margin > floor:
                best = this
                break
        better = (refined(robot, this.steps, crossing.box, this.ref.feet.cropped(keep),
                          this.ref.times[keep], this.stages.q[keep], this.profile,
                          BOUND_TOLERANCE, GROUND_TOLERANCE, CONTACT_TOLERANCE)
                  if round_ < rounds else None)
        if better is None and (best is None or round_ < rounds):
            best = this
            break
        this = assessed_round(this) if this.found is None else this
        improved = best is None or this.margin > best.margin
        if improved:
            best = this
        if not improved or this.margin <= floor or better is None:
            break
        profile = better
    profile, steps, ref, stage1, stages = (best.profile, best.steps, best.ref, best.stage1,
                                           best.stages)
    if isinstance(best.refused, InfeasibleError):
        found = best.found or assessment(robot, profile, crossing.box, ref.cropped(keep),
                                         stages.cropped(keep), steps)
        raise refusal(found, best.refused) from None
    if best.refused is not None:
        raise best.refused
    profile = pinned(profile, ds)
    pre, over = profile.preview, profile.step_over
    no_arms = None
    if over.record_without_arms and over.arm_motion:
        held = dataclasses.replace(ref.body, arm_pitch=np.zeros_like(ref.body.arm_pitch))
        without = preview_stages(robot, preview, pre, ref, stage1, held, pad)
        check_fit(without.miss, ref.times)
        no_arms = without.q[keep, :2]
    ref, stages = ref.cropped(keep), stages.cropped(keep)
    try:
        clearances = guards(robot, obstacle, crossing.box, stages.q, ref.times, steps, profile)
    except InfeasibleError as exc:
        raise assessed(robot, profile, crossing.box, ref, stages, steps, exc) from None
    return Plan(obstacle=obstacle, profile=profile, box=crossing.box, crossing=crossing,
                delta_table=table, double_support=ds, footsteps=steps, feet=ref.feet,
                body=ref.body, motion=motion_record(robot, ref, stages, no_arms),
                min_clearance_box=clearances.box, min_clearance_box_where=clearances.box_where,
                min_clearance_obstacle=clearances.obstacle,
                min_clearance_obstacle_where=clearances.obstacle_where,
                min_leg_clearance=clearances.legs, min_leg_clearance_where=clearances.legs_where)


def assessment(robot: Robot, profile: Profile, box: SafetyBox, ref: Reference, stages: Stages,
               steps: FootstepPlan) -> Assessment:
    """The margins of a (cropped) motion to the bounds planner/bounds.py normalises: joint
    ranges; joint speeds and torques, from inverse dynamics, with the reserve verify demands;
    knees; leg reach; the shanks and soles against the safety ``box``; soles above the
    ground; the legs' clearance; the multibody ZMP after the second stage inside the support
    polygon of the standing soles."""
    times, q = ref.times, stages.q
    reserve = profile.verify.joint_utilisation_max
    v, a = velocities(robot.model, q, float(times[1] - times[0]))
    standing = stance(steps, times)
    torques = inverse_dynamics(robot, q, v, a, standing, stages.zmp2).torques
    bodies = leg_and_sole_segments(robot, q)
    legs = leg_clearance(bodies, times)
    return Assessment(
        joint_range_margins(robot, q, times) + joint_speed_margins(robot, v, times, reserve)
        + joint_torque_margins(robot, torques, times, reserve)
        + knee_margins(robot, stages.legs, times) + reach_margins(robot, stages.legs, times)
        + (box_margin(bodies.of_parts(("shin", "calf", "sole")), times, box, profile),)
        + ground_margins(bodies, times, GROUND_TOLERANCE)
        + (clearance_margin("leg clearance", [legs.distance], [legs.where], [legs.time],
                            profile.margins.leg_clearance, _clearance_scale(robot, profile)),
           support_margin(robot.config.support_polygon, stages.zmp2, ref.feet, standing,
                          times)))


def box_margin(segments: Segments, times: np.ndarray, box: SafetyBox, profile: Profile
               ) -> Margin:
    """The safety box's margin (planner/bounds.py) of ``segments`` at ``times``: their signed
    clearance to ``box`` (minus how deep they are inside it,
    ``collision.segment_box_penetration``), CONTACT_TOLERANCE of touching
    allowed as ``guards`` allows it, over the larger safety margin. Only the segments whose
    distance bounds allow it to be the smallest are measured exactly (``motion_clearance``)."""
    lower, upper = segment_box_distance_bounds(segments.start, segments.end, box)
    near = lower <= upper.min()
    to_box = np.full(lower.shape, np.inf)
    to_box[near] = segment_box_distance(segments.start[near], segments.end[near], box)
    depth = np.zeros(lower.shape)
    inside = to_box == 0.0
    depth[inside] = segment_box_penetration(segments.start[inside], segments.end[inside], box)
    signed = signed_box_clearance(to_box, depth)
    k, j = np.unravel_index(np.argmin(signed), signed.shape)
    return clearance_margin("safety box", [signed[k, j]], [segments.ids[j].label], [times[k]],
                            -CONTACT_TOLERANCE, max(profile.margins.width,
                                                    profile.margins.height))


def assessed(robot: Robot, profile: Profile, box: SafetyBox, ref: Reference, stages: Stages,
             steps: FootstepPlan, exc: InfeasibleError) -> InfeasibleError:
    """The error of a motion a guard refused (``exc``), as the worst violation over the
    whole motion (``assessment``), with its normalised margin; ``exc`` itself when none of
    those is broken (the guard's bound is another), else noted beside the worst."""
    return refusal(assessment(robot, profile, box, ref, stages, steps), exc)


def refusal(found: Assessment, exc: InfeasibleError) -> InfeasibleError:
    """``assessed``'s error from the motion's assessment ``found``."""
    if not found.violations:
        return exc
    worst = found.worst
    also = "" if exc.bound in {m.kind for m in found.violations} else f" (also: {exc})"
    return InfeasibleError(found.reason() + also, bound=worst.kind, joint=worst.subject,
                           margin=worst.margin)


def _clearance_scale(robot: Robot, profile: Profile) -> float:
    """m: what normalises the legs' clearance: the profile's minimum, or half the sole's width
    when the profile asks for none."""
    return profile.margins.leg_clearance or 0.5 * robot.config.sole.width


def motion_record(robot: Robot, ref: Reference, stages: Stages,
                  root_no_arms: np.ndarray | None) -> Motion:
    """The Motion of the (cropped) reference and stages."""
    body, feet, q = ref.body, ref.feet, stages.q
    n = len(ref.times)
    return Motion(
        times=ref.times, joints=q[:, robot.pos_index], root_xyz=q[:, :3].copy(),
        root_rpy=np.column_stack([np.zeros(n), np.zeros(n), body.root_yaw]),
        zmp_ref=ref.zmp, zmp_multibody_stage1=stages.zmp1, zmp_multibody_stage2=stages.zmp2,
        com_stage1=stages.com_stage1, com=stages.com, feet_position=feet.position,
        feet_pitch=feet.pitch, feet_yaw=feet.yaw, root_height=body.root_height,
        waist_rotation=body.waist_rotation,
        knee={side: leg.knee for side, leg in stages.legs.items()}, root_no_arms=root_no_arms)


def upper_body_joints(robot: Robot, body: BodyMotion, n: int) -> np.ndarray:
    """Half-sitting for every joint, with the chest and shoulder-pitch profiles (.pos order),
    each along its joint's axis (robot/roles.py: a joint turning about -z turns the chest's
    yaw by minus its angle); the legs are left to the inverse kinematics. ValueError when a
    profile moves a role the robot has no joint for (planner/robot_fit.py refuses such a
    profile first)."""
    joints = np.tile(half_sitting_joints(robot), (n, 1))
    names = list(robot.joint_names)
    arms = [(joint, body.arm_pitch, "shoulder pitch") for joint in robot.shoulder_pitches]
    moves = [(robot.chest.get("yaw"), body.chest_yaw, "chest yaw"),
             (robot.chest.get("pitch"), body.chest_pitch, "chest pitch"),
             *(arms or [(None, body.arm_pitch, "shoulder pitch")])]
    for joint, angles, role in moves:
        if joint is not None:
            joints[:, names.index(joint.name)] += joint.sign * angles
        elif np.any(angles):
            raise ValueError(f"{robot.config.name} has no {role} joint for the motion's {role}")
    return joints


def pinned(profile: Profile, ds: DoubleSupport) -> Profile:
    """``profile`` with the double support ``ds`` pinned: planning with it tries ``ds`` alone."""
    return dataclasses.replace(profile, feasibility=dataclasses.replace(
        profile.feasibility, step_length=ds.step_length, root_height=ds.root_height))


def check_zmp_lead(support: Sole, profile: Profile) -> None:
    """InputError naming ``step_over.zmp_lead`` (or ``step_over.wide.zmp_lead``) when the
    ZMP it leads leaves the ``support`` polygon (sole frame: forward of the tip on the rear
    foot, behind the heel on the front one)."""
    over = profile.step_over
    base = support.centre_x if over.zmp_at_sole_centre else 0.0
    forward, back = over.zmp_lead
    if base + forward < support.ankle_to_tip and base - back > -support.heel_to_ankle:
        return
    field = ("step_over.wide.zmp_lead" if over.zmp_lead == over.wide.zmp_lead != (0.0, 0.0)
             else "step_over.zmp_lead")
    raise InputError(profile.source, field,
                     f"a lead keeping the ZMP on the support polygon (at most "
                     f"{support.ankle_to_tip - base:.3f} m forward, "
                     f"{support.heel_to_ankle + base:.3f} m back)", over.zmp_lead)


def check_joint_limits(robot: Robot, q: np.ndarray, times: np.ndarray, reserve: float) -> None:
    """Every joint inside its URDF range and under ``reserve`` (a fraction) of its URDF
    velocity limit (the paper's HRP-2 reached its motors' speed limits at 0.20 m; verify
    demands the same reserve); InfeasibleError naming the first that is not."""
    idx = robot.pos_index
    model = robot.model
    angles = q[:, idx]
    bad = (angles < model.lowerPositionLimit[idx] - BOUND_TOLERANCE) | (
        angles > model.upperPositionLimit[idx] + BOUND_TOLERANCE)
    if bad.any():
        k, j = np.argwhere(bad)[0]
        raise InfeasibleError(f"{robot.joint_names[j]} leaves its range at t = {times[k]:.3f} s "
                              f"({np.degrees(angles[k, j]):.1f} deg)", bound="joint range",
                              joint=robot.joint_names[j])
    limit = model.velocityLimit[robot.v_index]
    speed = joint_speeds(robot, q, times)
    bad = speed > reserve * limit
    if bad.any():
        k, j = np.unravel_index(np.argmax(speed / limit), speed.shape)
        raise InfeasibleError(f"{robot.joint_names[j]} turns at {speed[k, j]:.2f} rad/s, over "
                              f"{100 * reserve:.0f} % of its {limit[j]:.2f} rad/s limit, at "
                              f"t = {times[k]:.3f} s", bound="joint speed",
                              joint=robot.joint_names[j])


def check_soles_above_ground(segments: Segments, times: np.ndarray, tolerance: float) -> None:
    """InfeasibleError when a sole corner (the start point of each sole edge of ``segments``,
    world frame, at ``times`` s) goes more than ``tolerance`` (m) below the ground z = 0,
    naming the side, the corner, the depth and the time."""
    soles = np.flatnonzero([i.part == "sole" for i in segments.ids])
    z = segments.start[:, soles, 2]
    k, j = np.unravel_index(np.argmin(z), z.shape)
    if z[k, j] < -tolerance:
        side, index = segments.ids[soles[j]].side, segments.ids[soles[j]].index
        raise InfeasibleError(f"the {side} sole's {SOLE_CORNERS[side][index - 1]} corner goes "
                              f"{-1000 * z[k, j]:.1f} mm below the ground at t = {times[k]:.3f} s",
                              bound="ground", joint=f"{side} sole")


def motion_clearance(segments: Segments, times: np.ndarray, boxes: list[SafetyBox],
                     steps: FootstepPlan) -> list[tuple[float, str]]:
    """The smallest distance from ``segments`` (the shanks' leg layout and the soles, at
    ``times``) to each box during the step-over steps (m, and which segment when; sampled
    every CLEARANCE_PERIOD); InfeasibleError if any segment enters the first box (the safety
    box) anywhere in the motion (every sample).

    Only the segments whose bounds allow it are tested exactly: those whose bounding box
    meets the safety box for the entry (`segments_near_box`), those whose lower bound
    (`segment_box_distance_bounds`) is within the smallest upper bound for the clearance; the
    others cannot enter the box or hold the minimum, so the results are those of testing
    every segment.
    """
    a, b = segments.start, segments.end
    box = boxes[0]
    inner = dataclasses.replace(box, half_width_x=box.half_width_x - CONTACT_TOLERANCE,
                                half_length_y=box.half_length_y - CONTACT_TOLERANCE,
                                height_z=box.height_z - CONTACT_TOLERANCE)
    near = segments_near_box(a, b, inner)
    hits = np.zeros(a.shape[:2], dtype=bool)
    hits[near] = segments_hit_box(a[near], b[near], inner)
    if hits.any():
        k, j = np.argwhere(hits)[0]
        raise InfeasibleError(f"the {segments.ids[j].label} enters the obstacle's safety box at "
                              f"t = {times[k]:.3f} s", bound="safety box",
                              joint=segments.ids[j].label)
    stride = max(1, int(round(CLEARANCE_PERIOD / (times[1] - times[0]))))
    window = (times >= steps.step("over1").t_start) & (times <= steps.step("over2").t_end)
    window &= np.arange(len(times)) % stride == 0
    sampled = segments[window]
    out = []
    for target in boxes:
        lower, upper = segment_box_distance_bounds(sampled.start, sampled.end, target)
        binding = lower <= upper.min()
        d = np.full(lower.shape, np.inf)
        d[binding] = segment_box_distance(sampled.start[binding], sampled.end[binding], target)
        k, j = np.unravel_index(np.argmin(d), d.shape)
        out.append((float(d[k, j]), f"{segments.ids[j].label} at t = {times[window][k]:.3f} s"))
    return out
