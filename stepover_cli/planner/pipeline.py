"""The pattern generator of Fig. 1, from the obstacle to the motion.

feasibility (III-A) -> footsteps and ZMP reference -> feet, hip, waist and arm trajectories
(III-B, IV) -> preview control stage 1 -> whole-body IK -> multibody ZMP -> stage 2 on the
ZMP error -> whole-body IK -> checks. Pure: no file I/O.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..config import Obstacle, Profile
from ..errors import InfeasibleError
from ..robot import IKError, Robot
from ..robot.posture import com_positions, frame_placements, half_sitting_joints, stand
from .collision import SafetyBox, safety_box, segment_box_distance, segments_hit_box
from .delta_ds import delta_table
from .feasibility import (
    CrossingFrame,
    DeltaTable,
    DoubleSupport,
    FeasibilityProblem,
    Infeasible,
    layout_in_world,
    minimal_step_length,
    search,
)
from .footsteps import FootstepPlan, Timing, plan_footsteps, zmp_reference
from .motion import Motion
from .multibody_zmp import multibody_zmp
from .preview_control import PreviewGains, correct, preview_gains, track
from .trajectories import BodyMotion, FeetMotion, SwingSettings, body_motion, feet_motion
from .whole_body import check_legs, solve_whole_body

CONTACT_TOLERANCE = 1e-3
"""m: a point this close to the safety box's surface counts as touching, not entering."""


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


def crossing_frame(obstacle: Obstacle, profile: Profile, sole_width: float) -> CrossingFrame:
    """The obstacle's safety box and where the robot's path (world y = 0) crosses it."""
    box = safety_box(obstacle.position, obstacle.yaw, obstacle.height, obstacle.width,
                     obstacle.length, profile.margins.height, profile.margins.width)
    lateral = -obstacle.position[1] / np.cos(obstacle.yaw)
    room = max(0.0, 0.5 * obstacle.length - 0.5 * profile.walking.step_width - 0.5 * sole_width)
    return CrossingFrame(box=box, lateral=float(np.clip(lateral, -room, room)))


def swing_settings(robot: Robot, profile: Profile) -> SwingSettings:
    """What the swing splines need, from the robot's sole and the profile."""
    sole, over = robot.config.sole, profile.step_over
    return SwingSettings(
        heel_to_ankle=sole.heel_to_ankle, ankle_to_tip=sole.ankle_to_tip,
        step_height=profile.walking.step_height, omega1=over.omega1, omega2=over.omega2,
        trailing_omega1=over.trailing_omega1, trailing_omega2=over.trailing_omega2,
        cap_above_box=over.swing_cap_above_box, time_factors=over.time_factors,
        trailing_time_factors=over.trailing_time_factors,
        touchdown_points=over.touchdown_points, cap_points=over.cap_points)


def feasibility_problem(robot: Robot, profile: Profile, crossing: CrossingFrame,
                        walking_height: float, table: DeltaTable) -> FeasibilityProblem:
    """The numbers of the section III-A search, taken from the robot and the profile."""
    sole, feas = robot.config.sole, profile.feasibility
    return FeasibilityProblem(
        crossing=crossing, heel_to_ankle=sole.heel_to_ankle, ankle_to_tip=sole.ankle_to_tip,
        step_width=profile.walking.step_width, walking_hip_height=walking_height,
        hip_height_span=feas.hip_height_span, step_length_max=feas.step_length_max,
        step_length_increments=feas.step_length_increments,
        hip_height_increments=feas.hip_height_increments, knee_min=robot.config.knee_min,
        waist_yaw=profile.step_over.waist_yaw, front_side=profile.walking.first_leg,
        delta_ds=table)


def _delta_table(robot: Robot, profile: Profile, gains: PreviewGains, minimal: float,
                 com_ahead: float) -> DeltaTable:
    feas = profile.feasibility
    if not feas.delta_ds_table:
        return DeltaTable((minimal,), (feas.delta_ds_fallback,))
    offset = robot.config.sole.centre_x if profile.step_over.zmp_at_sole_centre else 0.0
    lengths = np.linspace(min(minimal, feas.step_length_max), feas.step_length_max,
                          feas.step_length_increments + 1)
    return delta_table(gains, lengths, profile.step_over.single_support,
                       profile.step_over.double_support, offset, com_ahead)


def plan_motion(robot: Robot, obstacle: Obstacle, profile: Profile) -> Plan:
    """Plan the step over ``obstacle``; raises InfeasibleError with the binding reason."""
    sole = robot.config.sole
    crossing = crossing_frame(obstacle, profile, sole.width)
    start = stand(robot, half_sitting_joints(robot))
    walking_height = float(start[2])
    com_ahead = float(com_positions(robot, start[None])[0, 0] - start[0])
    pre = profile.preview
    gains = preview_gains(pre.com_height, pre.dt, pre.preview_time, pre.q_error, pre.r_input)
    minimal = minimal_step_length(crossing.box, sole.heel_to_ankle, sole.ankle_to_tip)
    table = _delta_table(robot, profile, gains, minimal, com_ahead)
    problem = feasibility_problem(robot, profile, crossing, walking_height, table)
    try:
        candidates = search(robot, problem, profile.feasibility.motion_attempts)
    except Infeasible as exc:
        raise InfeasibleError(str(exc)) from None
    walk, over = profile.walking, profile.step_over
    # Fig. 1's feedback (d)-(g) to the step-over planner: a double support that is feasible
    # but whose motion breaks a bound (a swing knee overstretching, say) gives way to the next
    # configuration of the search.
    failures = []
    for ds in candidates:
        try:
            steps = plan_footsteps(ds, walk.step_length, walk.step_width,
                                   Timing(walk.single_support, walk.double_support),
                                   Timing(over.single_support, over.double_support),
                                   walk.start_duration, walk.end_duration, walk.recovery_steps)
            return _generate(robot, profile, obstacle, crossing, table, ds, steps, gains,
                             walking_height)
        except InfeasibleError as exc:
            failures.append(f"step {ds.step_length:.3f} m, hip {ds.hip_height:.3f} m: {exc}")
    raise InfeasibleError(f"no feasible double support gives a feasible motion "
                          f"({len(failures)} tried); " + "; ".join(failures[-2:]))


def _generate(robot, profile, obstacle, crossing, table, ds, steps, gains, walking_height) -> Plan:
    pre, over, sole = profile.preview, profile.step_over, robot.config.sole
    n = int(round(steps.duration / pre.dt)) + 1
    # Each preview stage reacts to what it sees one window ahead, so the cascade of stages
    # needs (stages) windows of standing still before t = 0 (section II: "2NL future ZMP
    # points"); they are planned, then cut off.
    stages = 1 + (pre.second_stage_passes if pre.second_stage else 0)
    pad = stages * gains.preview_steps
    times = np.round(np.arange(-pad, n) * pre.dt, 9)
    zmp_ref = zmp_reference(steps, times, sole.centre_x, over.zmp_at_sole_centre)
    feet = feet_motion(steps, times, crossing.box, swing_settings(robot, profile))
    rotation = ds.waist_yaw - crossing.box.yaw
    body = body_motion(steps, times, feet, walking_height, ds.hip_height, rotation,
                       over.chest_pitch, over.arm_pitch_back if over.arm_motion else 0.0)
    stage1 = track(gains, zmp_ref)
    try:
        result = preview_stages(robot, gains, pre, zmp_ref, stage1, body, feet,
                                upper_body_joints(robot, body, len(times)))
        check_legs(robot, result.legs, times)
        no_arms = None
        if over.record_without_arms and over.arm_motion:
            still = dataclasses.replace(body, arm_pitch=np.zeros_like(body.arm_pitch))
            no_arms = preview_stages(robot, gains, pre, zmp_ref, stage1, still, feet,
                                     upper_body_joints(robot, still, len(times))).q[:, :2]
    except IKError as exc:
        raise InfeasibleError(f"the planned motion breaks a leg bound: {exc}") from None
    q, legs, zmp1, zmp2, com = result.q, result.legs, result.zmp1, result.zmp2, result.com
    keep = slice(pad, None)
    times, q, zmp_ref, zmp1, zmp2, com = times[keep], q[keep], zmp_ref[keep], zmp1[keep], \
        zmp2[keep], com[keep]
    stage1_com = stage1.com[keep]
    legs = {side: dataclasses.replace(sol, angles=sol.angles[keep], reachable=sol.reachable[keep],
                                      reach=sol.reach[keep]) for side, sol in legs.items()}
    feet = crop_feet(feet, keep)
    body = BodyMotion(*(getattr(body, f.name)[keep] for f in dataclasses.fields(body)))
    check_joint_limits(robot, q, times)
    obstacle_box = safety_box(obstacle.position, obstacle.yaw, obstacle.height, obstacle.width,
                              obstacle.length, 0.0, 0.0)
    (to_box, box_where), (to_obstacle, obstacle_where) = motion_clearance(
        robot, q, times, [crossing.box, obstacle_box], steps)
    motion = Motion(
        times=times, joints=q[:, robot.pos_index], root_xyz=q[:, :3].copy(),
        root_rpy=np.column_stack([np.zeros(n), np.zeros(n), body.root_yaw]),
        zmp_ref=zmp_ref, zmp_multibody_stage1=zmp1, zmp_multibody_stage2=zmp2,
        com_stage1=stage1_com, com=com, feet_position=feet.position, feet_pitch=feet.pitch,
        feet_yaw=feet.yaw, hip_height=body.hip_height, waist_rotation=body.waist_rotation,
        knee={side: legs[side].knee for side in legs},
        root_no_arms=None if no_arms is None else no_arms[keep])
    return Plan(obstacle=obstacle, profile=profile, box=crossing.box, crossing=crossing,
                delta_table=table, double_support=ds, footsteps=steps, feet=feet, body=body,
                motion=motion, min_clearance_box=to_box, min_clearance_box_where=box_where,
                min_clearance_obstacle=to_obstacle, min_clearance_obstacle_where=obstacle_where)


@dataclass(frozen=True, eq=False)
class Stages:
    """The outcome of the preview stages: whole-body q (N, nq), the leg IK, the multibody ZMP
    before (zmp1) and after (zmp2) the second stage and the multibody CoM; world frame."""

    q: np.ndarray
    legs: dict
    zmp1: np.ndarray
    zmp2: np.ndarray
    com: np.ndarray


def preview_stages(robot: Robot, gains: PreviewGains, settings, zmp_ref: np.ndarray, stage1,
                   body: BodyMotion, feet: FeetMotion, joints: np.ndarray) -> Stages:
    """Fig. 1: stage 1's CoM through the whole-body IK to the multibody ZMP, then the second
    stage on the error Delta-ZMP = ZMP_multibody - ZMP_ref, its Delta-CoM subtracted from the
    CoM, and the IK again (``settings.second_stage_passes`` times on the remaining error)."""
    q, legs = solve_whole_body(robot, stage1.com, body.hip_height, body.root_yaw, feet, joints)
    zmp1, com = multibody_zmp(robot, q, settings.dt)
    zmp, target = zmp1, stage1
    for _ in range(settings.second_stage_passes if settings.second_stage else 0):
        previous, target = target, correct(gains, target, zmp - zmp_ref)
        guess = q[:, :2] + (target.com - previous.com)
        q, legs = solve_whole_body(robot, target.com, body.hip_height, body.root_yaw, feet,
                                   joints, root_guess=guess)
        zmp, com = multibody_zmp(robot, q, settings.dt)
    return Stages(q=q, legs=legs, zmp1=zmp1, zmp2=zmp, com=com)


def crop_feet(feet: FeetMotion, keep: slice) -> FeetMotion:
    """The feet motion restricted to the samples ``keep``."""
    return FeetMotion(position={s: v[keep] for s, v in feet.position.items()},
                      pitch={s: v[keep] for s, v in feet.pitch.items()},
                      yaw={s: v[keep] for s, v in feet.yaw.items()}, knots=feet.knots)


def upper_body_joints(robot: Robot, body: BodyMotion, n: int) -> np.ndarray:
    """Half-sitting for every joint, with the chest and shoulder-pitch profiles (.pos order);
    the legs are left to the inverse kinematics."""
    joints = np.tile(half_sitting_joints(robot), (n, 1))
    names = list(robot.joint_names)
    config = robot.config
    joints[:, names.index(config.chest[0])] += body.chest_yaw
    joints[:, names.index(config.chest[1])] += body.chest_pitch
    for arm in (config.right_arm, config.left_arm):
        joints[:, names.index(arm[0])] += body.arm_pitch
    return joints


def check_joint_limits(robot: Robot, q: np.ndarray, times: np.ndarray) -> None:
    """Every joint inside its URDF range and under its URDF velocity limit (the paper's HRP-2
    reached its motors' speed limits at 0.20 m); InfeasibleError naming the first that is not."""
    idx = robot.pos_index
    model = robot.model
    angles = q[:, idx]
    bad = (angles < model.lowerPositionLimit[idx] - 1e-9) | (
        angles > model.upperPositionLimit[idx] + 1e-9)
    if bad.any():
        k, j = np.argwhere(bad)[0]
        raise InfeasibleError(f"{robot.joint_names[j]} leaves its range at t = {times[k]:.3f} s "
                              f"({np.degrees(angles[k, j]):.1f} deg)")
    limit = model.velocityLimit[robot.v_index]
    speed = np.abs(np.gradient(angles, times, axis=0))
    bad = speed > limit
    if bad.any():
        k, j = np.unravel_index(np.argmax(speed / limit), speed.shape)
        raise InfeasibleError(f"{robot.joint_names[j]} turns at {speed[k, j]:.2f} rad/s, over "
                              f"its {limit[j]:.2f} rad/s limit, at t = {times[k]:.3f} s")


def sole_segments_world(robot: Robot, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """The four edges of each sole rectangle in the world frame: (N, 8, 3) twice, names."""
    frames = [robot.legs[side].sole_frame for side in ("right", "left")]
    return soles_in_world(robot, *frame_placements(robot, q, frames))


def soles_in_world(robot: Robot, xyz: np.ndarray, rot: np.ndarray
                   ) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """The sole edges placed by the sole frames' world positions (N, 2, 3) and rotations
    (N, 2, 3, 3)."""
    pts = np.einsum("nfij,cj->nfci", rot, robot.config.sole.corners()) + xyz[:, :, None, :]
    a = pts.reshape(len(xyz), -1, 3)
    b = np.roll(pts, -1, axis=2).reshape(len(xyz), -1, 3)
    edges = {"right": ("outer edge", "toe", "inner edge", "heel"),
             "left": ("inner edge", "toe", "outer edge", "heel")}
    names = [f"{side} sole {edge}" for side in ("right", "left") for edge in edges[side]]
    return a, b, names


def motion_clearance(robot: Robot, q: np.ndarray, times: np.ndarray, boxes: list[SafetyBox],
                     steps: FootstepPlan) -> list[tuple[float, str]]:
    """The smallest distance from the shanks' leg layout and the soles to each box during the
    step-over steps (m, and which segment when; sampled every 20 ms); InfeasibleError if any
    segment enters the first box (the safety box) anywhere in the motion (every sample)."""
    legs = [robot.legs[side] for side in ("right", "left")]
    xyz, rot = frame_placements(robot, q, [leg.shank_frame for leg in legs]
                                + [leg.sole_frame for leg in legs])
    a1, b1, n1 = layout_in_world(robot, xyz[:, :2], rot[:, :2])
    a2, b2, n2 = soles_in_world(robot, xyz[:, 2:], rot[:, 2:])
    a, b, names = np.concatenate([a1, a2], 1), np.concatenate([b1, b2], 1), n1 + n2
    box = boxes[0]
    inner = dataclasses.replace(box, half_width_x=box.half_width_x - CONTACT_TOLERANCE,
                                half_length_y=box.half_length_y - CONTACT_TOLERANCE,
                                height_z=box.height_z - CONTACT_TOLERANCE)
    # Only segments within reach of the box are tested: the bounding sphere of each against
    # that of the box.
    centre = np.array([*box.position_xy, 0.5 * box.height_z])
    radius = np.linalg.norm([box.half_width_x, box.half_length_y, 0.5 * box.height_z])
    reach = np.linalg.norm(0.5 * (a + b) - centre, axis=-1) - 0.5 * np.linalg.norm(b - a, axis=-1)
    near = reach <= radius
    hits = np.zeros(a.shape[:2], dtype=bool)
    hits[near] = segments_hit_box(a[near], b[near], inner)
    if hits.any():
        k, j = np.argwhere(hits)[0]
        raise InfeasibleError(f"the {names[j]} enters the obstacle's safety box at "
                              f"t = {times[k]:.3f} s")
    window = (times >= steps.step("over1").t_start) & (times <= steps.step("over2").t_end)
    window &= np.arange(len(times)) % 4 == 0
    out = []
    for target in boxes:
        d = segment_box_distance(a[window].reshape(-1, 3), b[window].reshape(-1, 3), target)
        d = d.reshape(-1, a.shape[1])
        k, j = np.unravel_index(np.argmin(d), d.shape)
        out.append((float(d[k, j]), f"{names[j]} at t = {times[window][k]:.3f} s"))
    return out
