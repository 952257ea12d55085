"""The adaptive step-over: the profile's swing settings shaped by the obstacle and the robot.

The paper tunes its step-over parameters by hand around one obstacle ("fine tuning of several
parameters and some online adaptation of trajectories", section IV). These adaptations make
the same settings fit other obstacles; each leaves alone a swing it does not need to change, so
the effective profile written beside a motion plans the same motion again:

- **Foot rotations clear of the ground** (``step_over.adapt_rotations``). The rotations
  omega_1, omega_2 of eq. (6) put the toe tip on the near top corner at P1 and the heel on
  the far one at P2; over a low obstacle a toe-up foot then swings its heel through the
  ground (the paper's 20 deg over a 0.05 m obstacle: 10.8 mm deep), and a heel that only
  grazes it drags the measured ZMP off the stance foot. The rotation on the side of the
  swing where the lowest sole corner comes below ``step_over.sole_lift`` times the ankle
  point's height is scaled towards flat (bisection), then the other one if that is not
  enough, until none does (the paper's own swings keep 0.70).
- **The root through the landing from the legs' reach** (``step_over.root_drop``). The root
  goes down to Z_hDS over the first step-over step and back up over the second (section IV);
  while the front foot lands and carries the robot, the hip, following the CoM, is still
  behind it, and the leg overstretches. Where a knee comes within 5 deg of q_min, the root
  of both step-over steps is lowered by what that leg needs, eq. (H).
- **Swing timing from the joint speeds, foot pitch from the ankle range**
  (``step_over.adaptation_rounds``). The time factors of
  section III-B are fixed ratios, while the joint travel of each part of the swing changes
  with the obstacle (over a low obstacle the trailing knee unfolds near the straight leg,
  where a little foot height takes a large knee angle). When a leg joint turns faster than the
  reserve verify demands during a step-over step, each of the four parts of that swing gets
  the duration its fastest leg joint needs, eq. (R): T_i' = T_i u_i / u_aim, with u_i the
  part's peak speed as a fraction of the joint's limit; the time left is shared in proportion
  to the old durations. When the swinging leg's ankle pitch leaves its range (over 0.20 m
  the trailing ankle passes HRP-2's -75 deg behind the obstacle), a foot rotation takes a
  Newton step on it, eq. (A). When the second leg's shank or calf reaches into the safety
  box between lift-off and P1 (its foot still behind the obstacle, the hip passing over it,
  the knee folding as the foot rises), that swing gets the lift point
  ``step_over.lift_point`` (planner/foot_splines.py: lift_point). Then the
  motion is planned again, up to that many times.
- **A tall obstacle's timing and waist turn** (``step_over.tall``). From ``tall.height`` on,
  the step-over steps last ``tall.single_support`` and the waist turns by ``tall.waist_yaw``
  (``for_obstacle``), before the double support is searched. The parameter search starts
  from these values with the rule switched off (``with_rules_spent``), so its own single
  support and waist turn are planned as it chose them.
- **A wide obstacle's ZMP lead** (``step_over.wide``). From ``wide.width`` on, the ZMP of the
  step-over single supports is led by ``wide.zmp_lead`` (``step_over.zmp_lead``: forward
  on the rear foot while the first leg swings, back on the front foot while the second
  swings), so that the hip comes nearer to the landing foot and stays nearer to the lifting
  one (``for_obstacle``); likewise switched off under the search's own ZMP lead.

Frames: the swings are world-frame knots (trajectories.swing_knots_in_world); heights are
above the ground z = 0.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from ..config.profile import LegSwingSettings, Profile, TowerSettings
from ..config.robot_config import LEG_ROLES, Sole
from ..robot import Robot, root_rotation, solve_leg
from ..robot.geometry import leg_and_sole_segments, sole_corners_in_world, sole_rotation
from ..robot.leg_ik import hip_from_ankle
from .bounds import joint_speeds
from .collision import SafetyBox, segment_box_depth
from .foot_splines import split_times, swing_trajectory
from .footsteps import FootstepPlan, Step
from .trajectories import FeetMotion, swing_knots_in_world

LEGS = {"over1": "leading", "over2": "trailing"}
"""The step-over steps and the profile's settings of the leg each one swings."""
BISECTION_STEPS = 16
"""Halvings of the rotation scale: 2**-16 of the profile's rotation, 0.0003 deg of the
paper's 20 deg (each halving rebuilds the swing's splines)."""
ANKLE_MARGIN = 0.2
"""Eq. (A) aims 20 % past the ankle's excess: the preview-controlled root also moves a
little with the new swing (chosen)."""
ANKLE_STEP = np.radians(15.0)
"""rad: the largest change of a foot rotation in one round of eq. (A) (chosen)."""
DELTA = 1e-4
"""rad: the finite difference of eq. (A)."""
MIN_SLOPE = 1e-3
"""d q_ankle / d omega below which no rotation moves the ankle (eq. (A) gives up)."""
KNEE_MARGIN = np.radians(5.0)
"""rad: eq. (H) lowers the root until every knee stays this far above q_min (chosen: the
preview-controlled root moves a little with the new height)."""
DROP_STEP = 0.03
"""m: the most eq. (H) lowers the root in one round (chosen: a leg the IK cannot reach gives
no reliable geometry, so one round moves by little more than the last centimetres)."""
OVERUSE_STEP = 2.0
"""The most eq. (R) lengthens a part in one round (chosen, for the same reason)."""
SPEED_AIM = 0.97
"""u_aim / reserve of eq. (R): a retimed part aims a little under the reserve, since its
neighbours' new durations also change its spline (chosen)."""


def for_obstacle(profile: Profile, obstacle_height: float, obstacle_width: float) -> Profile:
    """``profile`` with its step-over's single support and waist turn those of
    ``step_over.tall`` when the obstacle is at least ``tall.height`` high
    (``obstacle_height``, O_h, m), and its ZMP lead that of ``step_over.wide`` when it is at
    least ``wide.width`` wide (``obstacle_width``, O_w, m), then the towering blend over one
    higher than ``towering.blend_from`` (``towered``); unchanged otherwise.

    The paper tunes its parameters by hand around the 0.15 m obstacle and notes that "some
    rules for proper parameter selection still have to be developed" (section IV); these are
    two such rules. Over 0.20 m, with the 1.5 s and 25 deg of the 0.15 m motion, the rear
    shank comes inside the safety box in the double support (the waist, turned further,
    takes the rear hip back) and the second leg's joints all reach the speed reserve (a
    longer swing gives eq. (R) the time it needs). Over a wide obstacle the step over it is
    long (0.50 m over 0.20 m with the margins, against 0.40 m over 0.05 m) and the hip, with
    the ZMP in the middle of each stance foot, is still about 0.45 m behind the first foot
    when it lands and as far ahead of the second when it lifts off: both legs overstretch
    (section IV: the hip must lead through the landing); the ZMP led forward on the rear
    foot and held back on the front one brings the hip nearer to both
    (footsteps.zmp_reference)."""
    over, tall, wide = profile.step_over, profile.step_over.tall, profile.step_over.wide
    if tall.height is not None and obstacle_height >= tall.height:
        over = dataclasses.replace(over, single_support=tall.single_support,
                                   waist_yaw=tall.waist_yaw)
    if wide.width is not None and obstacle_width >= wide.width:
        over = dataclasses.replace(over, zmp_lead=wide.zmp_lead)
    ruled = profile if over == profile.step_over else dataclasses.replace(profile,
                                                                           step_over=over)
    return towered(ruled, obstacle_height)


def towered(profile: Profile, obstacle_height: float) -> Profile:
    """``profile`` with its step-over values blended towards ``step_over.towering``'s for an
    obstacle higher than ``towering.blend_from`` (``obstacle_height``, O_h, m): each value
    v = v_0 + w (v_T - v_0), w = (O_h - blend_from) / (height - blend_from) held at 1 above
    ``towering.height``, v_0 the profile's own (the second leg's lift point, when the
    profile has none, the adaptive motion's ``step_over.lift_point``, which every obstacle
    this tall takes), and the search's shortest step raised by as much
    (``feasibility.step_length_extra``); unchanged at or below ``blend_from``. The rules are
    then spent (``tall.height``, ``wide.width``, ``towering.height`` null), so that the
    result, written beside the motion, plans the same motion again.

    The paper reached 0.20 m with "fine tuning of several parameters" (section IV); a taller
    obstacle needs more of the same at once: a longer and slower step, the hip rising
    through the second step and the ZMP led on both feet, the waist, chest and arms
    turned further. One set of these found for the tallest obstacle and blended in with the
    height keeps the motion continuous in the obstacle, where a threshold would jump."""
    over, feas, tower = profile.step_over, profile.feasibility, profile.step_over.towering
    if not tower.blends(obstacle_height):
        return profile
    w = min((obstacle_height - tower.blend_from) / (tower.height - tower.blend_from), 1.0)
    if over.trailing.lift[2] == 0.0:
        over = dataclasses.replace(over, trailing=dataclasses.replace(over.trailing,
                                                                      lift=over.lift_point))
    values = {f.name: _blend(getattr(over if hasattr(over, f.name) else feas, f.name),
                             getattr(tower, f.name), w, f.metadata.get("deg", False))
              for f in dataclasses.fields(TowerSettings) if f.name not in TOWER_RULE}
    over = dataclasses.replace(
        over, **{k: v for k, v in values.items() if hasattr(over, k)},
        tall=dataclasses.replace(over.tall, height=None),
        wide=dataclasses.replace(over.wide, width=None),
        towering=dataclasses.replace(tower, height=None))
    feas = dataclasses.replace(feas, **{k: v for k, v in values.items() if hasattr(feas, k)})
    return dataclasses.replace(profile, step_over=over, feasibility=feas)


TOWER_RULE = ("height", "blend_from")
"""The fields of ``step_over.towering`` that say where it applies; every other one is a value
of the step-over (or of ``feasibility``) of the same name that ``towered`` blends."""


def _blend(own, target, w: float, deg: bool):
    """own + w (target - own), field by field through settings and tuples; an angle (``deg``,
    rad) as profile.yaml holds it exactly (``_in_degrees``); None (the robot's) stays None."""
    if own is None:
        return None
    if dataclasses.is_dataclass(own):
        return dataclasses.replace(own, **{
            f.name: _blend(getattr(own, f.name), getattr(target, f.name), w,
                           f.metadata.get("deg", False)) for f in dataclasses.fields(own)})
    if isinstance(own, tuple):
        return tuple(_blend(a, b, w, deg) for a, b in zip(own, target))
    value = float(own + w * (target - own))
    return _in_degrees(value) if deg else value


TOWERING_STEPS = 10
"""Steps of the towering blend from ``blend_from`` to ``height``: a refused blend gives way to
the next taller one (``towering_heights``; chosen: 5 mm apart over 0.20-0.25 m)."""


def towering_heights(tower: TowerSettings, obstacle_height: float) -> list[float]:
    """The obstacle heights (m) whose towering blends are planned in turn for an obstacle
    ``obstacle_height`` (O_h) high: O_h itself, then, in the blend, every TOWERING_STEPS-th
    of it above O_h up to ``tower.height``. A taller obstacle's step-over also clears this
    one (its safety box is the real one's) with more room: where the blend for O_h breaks a
    bound by a little (the bounds are not monotone in every value), one of those usually
    keeps them all (Fig. 1's feedback, along the blend)."""
    if not tower.blends(obstacle_height) or obstacle_height >= tower.height:
        return [obstacle_height]
    step = (tower.height - tower.blend_from) / TOWERING_STEPS
    taller = [tower.blend_from + k * step for k in range(1, TOWERING_STEPS + 1)]
    return [obstacle_height] + [h for h in taller if h > obstacle_height + 1e-9]


def with_rules_spent(profile: Profile, obstacle_height: float, obstacle_width: float
                     ) -> Profile:
    """``for_obstacle``'s profile with each rule that applied switched off (``tall.height``,
    ``wide.width`` null): it plans the same motion as ``profile``, and a value set in it in
    place of a rule's (the parameter search's single support, waist turn or ZMP lead) is
    planned as set, not overwritten by the rule (``obstacle_height`` O_h, ``obstacle_width``
    O_w, m)."""
    tall, wide = profile.step_over.tall, profile.step_over.wide
    ruled = for_obstacle(profile, obstacle_height, obstacle_width)
    adapted = ruled.step_over
    if tall.height is not None and obstacle_height >= tall.height:
        adapted = dataclasses.replace(adapted, tall=dataclasses.replace(tall, height=None))
    if wide.width is not None and obstacle_width >= wide.width:
        adapted = dataclasses.replace(adapted, wide=dataclasses.replace(wide, width=None))
    spent = dataclasses.replace(ruled, step_over=adapted)
    return profile if spent == profile else spent


def adapted_rotations(steps: FootstepPlan, box: SafetyBox, sole: Sole, times: np.ndarray,
                      profile: Profile, tolerance: float) -> Profile:
    """``profile`` with each step-over leg's omega_1 (or omega_2) scaled towards flat where,
    on the sample ``times`` (s) of its swing, its lowest sole corner comes more than
    ``tolerance`` (m) below ``step_over.sole_lift`` times the height of the ankle point:
    omega_1 first when the worst sample is before the cap point, omega_2 first after it, the
    other one too when that is not enough; unchanged when no sample is."""
    over = profile.step_over
    if not over.adapt_rotations:
        return profile
    for kind, name in LEGS.items():
        over = _with_leg(over, name, _grounded(steps.step(kind), box, sole, times, over, name,
                                               tolerance))
    return dataclasses.replace(profile, step_over=over)


def _grounded(step: Step, box: SafetyBox, sole: Sole, times: np.ndarray, over, name: str,
              tolerance: float) -> LegSwingSettings:
    """The settings of the leg ``name`` swinging in ``step`` with the rule of
    ``adapted_rotations`` applied: unchanged when its sole keeps its lift."""
    leg = getattr(over, name)
    short, when = _shortfall(step, box, sole, times, over, name, leg)
    if short <= tolerance:
        return leg
    cap = split_times(step.t_start, step.t_end, leg.time_factors)[1]
    for which in ("omega1", "omega2") if when < cap else ("omega2", "omega1"):
        leg = _scaled_rotation(step, box, sole, times, over, name, which, tolerance)
        over = _with_leg(over, name, leg)
        if _shortfall(step, box, sole, times, over, name, leg)[0] <= tolerance:
            break
    return leg


def _shortfall(step: Step, box: SafetyBox, sole: Sole, times: np.ndarray, over, name: str,
               leg: LegSwingSettings) -> tuple[float, float]:
    """How far (m) the lowest sole corner of ``step``'s swing with ``leg``'s settings comes
    below ``over.sole_lift`` times the ankle point's height at worst, and when (s)."""
    knots, _ = swing_knots_in_world(step, box, sole, 0.0, _with_leg(over, name, leg))
    inside = times[(times >= step.t_start) & (times <= step.t_end)]
    position, pitch, yaw = swing_trajectory(knots).evaluate(inside)
    lowest = sole_corners_in_world(sole, position, sole_rotation(pitch, yaw))[..., 2].min(1)
    short = over.sole_lift * position[:, 2] - lowest
    k = int(np.argmax(short))
    return float(short[k]), float(inside[k])


def _scaled_rotation(step: Step, box: SafetyBox, sole: Sole, times: np.ndarray, over,
                     name: str, which: str, tolerance: float) -> LegSwingSettings:
    """The leg's settings with its rotation ``which`` at the largest scale in [0, 1] (to
    2**-BISECTION_STEPS) at which the sole keeps its lift; flat if none does (then the
    other rotation is the cause too: eq. (7c)'s clamped spline through a large omega_1
    overshoots past P2)."""
    leg = getattr(over, name)

    def scaled(scale: float) -> LegSwingSettings:
        return dataclasses.replace(leg, **{which: _in_degrees(scale * getattr(leg, which))})

    low, high = 0.0, 1.0
    for _ in range(BISECTION_STEPS):
        middle = 0.5 * (low + high)
        short, _ = _shortfall(step, box, sole, times, over, name, scaled(middle))
        low, high = (middle, high) if short <= tolerance else (low, middle)
    return scaled(low)


def _in_degrees(angle: float) -> float:
    """``angle`` (rad) as the loader converts a number of degrees, so profile.yaml holds it
    exactly (config/profile_yaml.py)."""
    return math.radians(math.degrees(angle))


def _with_leg(over, name: str, leg: LegSwingSettings):
    return dataclasses.replace(over, **{name: leg})


def refined(robot: Robot, steps: FootstepPlan, box: SafetyBox, feet: FeetMotion,
            times: np.ndarray, q: np.ndarray, profile: Profile, tolerance: float,
            ground_tolerance: float, contact_tolerance: float) -> Profile | None:
    """``profile`` with the root lowered where the planned motion ``q`` (N, nq) at ``times``
    (s), with the ``feet``, overstretches a leg (eq. (H)), the step-over swings it shows too
    fast re-timed (eq. (R)), those whose ankle pitch leaves its range re-rotated (eq. (A)),
    and the second leg given the profile's lift point where its shank reaches more than
    ``contact_tolerance`` (m) into the safety ``box`` before P1; None when the motion needs
    none of them."""
    over = profile.step_over
    drop = min(_reach_drop(robot, steps, times, q, feet, tolerance), DROP_STEP)
    over = dataclasses.replace(over, root_drop=over.root_drop + drop)
    use = _leg_speed_use(robot, q, times)
    for kind, name in LEGS.items():
        step = steps.step(kind)
        leg = getattr(over, name)
        if kind == "over2":
            leg = _lifted(robot, step, box, leg, over.lift_point, times, q,
                          contact_tolerance) or leg
        timed = _retimed(step, leg, times, use, profile) or leg
        turned = _rerotated(robot, step, box, over, name, times, q, tolerance,
                            ground_tolerance)
        if turned is not None:
            timed = dataclasses.replace(timed, omega1=turned.omega1, omega2=turned.omega2)
        over = _with_leg(over, name, timed)
    return None if over == profile.step_over else dataclasses.replace(profile, step_over=over)


def _reach_drop(robot: Robot, steps: FootstepPlan, times: np.ndarray, q: np.ndarray,
                feet: FeetMotion, tolerance: float) -> float:
    """Eq. (H): how much lower (m) the root must go through the step-over steps for every
    leg's knee to stay KNEE_MARGIN above q_min, 0 when it does.

    A leg with thigh L1 and shank L2 bent at q_k spans d(q_k) = sqrt(L1^2 + L2^2 + 2 L1 L2
    cos q_k) from hip to ankle. Lowering the root (its rotation is a yaw) by delta takes the
    hip-to-ankle vector (d_xy, d_z) to (d_xy, d_z - delta), so a leg over d(q_min + margin)
    needs delta = d_z - sqrt(d(q_min + margin)^2 - |d_xy|^2); the largest over the samples
    of over1 and over2 (world frame)."""
    window = (times >= steps.step("over1").t_start) & (times <= steps.step("over2").t_end)
    knee = robot.config.knee_min + KNEE_MARGIN
    drop = 0.0
    for side, leg in robot.legs.items():
        span = np.sqrt(leg.thigh**2 + leg.shank**2 + 2 * leg.thigh * leg.shank * np.cos(knee))
        d = hip_from_ankle(leg, q[window, :3], root_rotation(q[window]),
                           feet.position[side][window], feet.rotation(side)[window])
        flat = np.linalg.norm(d[:, :2], axis=1)
        over = np.linalg.norm(d, axis=1) > span + tolerance
        if over.any():
            reachable = np.sqrt(np.maximum(span**2 - flat[over]**2, 0.0))
            drop = max(drop, float((d[over, 2] - reachable).max()))
    return drop


def _lifted(robot: Robot, step: Step, box: SafetyBox, leg: LegSwingSettings,
            lift_point: tuple[float, float, float], times: np.ndarray, q: np.ndarray,
            tolerance: float) -> LegSwingSettings | None:
    """``leg`` with the lift point ``lift_point`` when it has none and, in the motion ``q``
    at ``times`` (s), the shank or calf of the leg swinging in ``step`` reaches more than
    ``tolerance`` (m) into the safety box between lift-off and P1 (while its foot is still
    behind the obstacle); else None."""
    if leg.lift[2] > 0.0 or lift_point[2] == 0.0:
        return None
    t1 = split_times(step.t_start, step.t_end, leg.time_factors)[0]
    window = (times >= step.t_start) & (times <= t1)
    shanks = leg_and_sole_segments(robot, q[window]).of_parts(("shin", "calf"))
    mine = [j for j, i in enumerate(shanks.ids) if i.side == step.side]
    depth = segment_box_depth(shanks.start[:, mine], shanks.end[:, mine], box)
    return dataclasses.replace(leg, lift=lift_point) if depth.max(initial=0.0) > tolerance \
        else None


def _leg_speed_use(robot: Robot, q: np.ndarray, times: np.ndarray) -> np.ndarray:
    """|speed| / limit (N, leg joints) of both legs' joints in the motion ``q`` at ``times``."""
    legs = np.flatnonzero(np.isin(robot.pos_index,
                                  [i for leg in robot.legs.values() for i in leg.joint_q]))
    return joint_speeds(robot, q, times)[:, legs] / robot.model.velocityLimit[robot.v_index][legs]


def _retimed(step: Step, leg: LegSwingSettings, times: np.ndarray, use: np.ndarray,
             profile: Profile) -> LegSwingSettings | None:
    """``leg`` with its time factors from eq. (R) when a leg joint turns faster than
    ``profile.verify.joint_utilisation_max`` of its limit during ``step``'s swing, else None.
    ``use``: the legs' |joint speed| / limit (N, leg joints) at ``times`` (s)."""
    reserve = profile.verify.joint_utilisation_max
    bounds = (step.t_start, *split_times(step.t_start, step.t_end, leg.time_factors),
              step.t_end)
    peaks = np.array([use[(times >= a) & (times <= b)].max(initial=0.0)
                      for a, b in zip(bounds[:-1], bounds[1:])])
    if peaks.max() <= reserve:
        return None
    overuse = np.minimum(peaks / (SPEED_AIM * reserve), OVERUSE_STEP)
    factors = _factors(np.diff(bounds), overuse, 2 * profile.preview.dt, sum(leg.time_factors))
    return dataclasses.replace(leg, time_factors=factors)


def _factors(durations: np.ndarray, overuse: np.ndarray, shortest: float,
             total: float) -> tuple[float, float, float, float]:
    """Eq. (R): the parts' durations (s) scaled by their over-use (peak / aimed speed), no
    part under ``shortest`` s, the time left shared in proportion to the old durations;
    in proportion to the needs when they exceed the swing. As factors summing to ``total``."""
    swing = durations.sum()
    need = np.maximum(durations * overuse, shortest)
    spare = swing - need.sum()
    new = need + spare * durations / swing if spare > 0.0 else need * swing / need.sum()
    return tuple(float(f) for f in new * total / swing)


def _rerotated(robot: Robot, step: Step, box: SafetyBox, over, name: str, times: np.ndarray,
               q: np.ndarray, tolerance: float, ground_tolerance: float
               ) -> LegSwingSettings | None:
    """The leg's settings with one foot rotation moved by eq. (A) when the swinging leg's
    ankle pitch leaves its range by more than ``tolerance`` (rad) during ``step``'s swing,
    else None.

    Eq. (A): a Newton step on the ankle angle at the worst sample t*, the root held where the
    motion ``q`` has it: omega += e (1 + ANKLE_MARGIN) / (d q_ankle / d omega), e the excess
    and the derivative a finite difference through the swing's knots and the leg's IK (the
    rotation also moves P1 or P2, eq. (6), so the shank turns with the foot), by at most
    ANKLE_STEP. Each rotation's step is taken through the ground rule of
    ``adapted_rotations`` (``ground_tolerance``, m), which scales a rotation back where the
    sole would come too low (over 0.20 m the trailing toe-down omega_2 that the ankle wants
    is held at about -11 deg by the ground at touch-down): the rotation whose step, so held,
    brings the ankle furthest towards its range moves; None when neither does."""
    leg = getattr(over, name)
    column = robot.joint_names.index(robot.config.leg(step.side).joint("ankle_pitch"))
    index = robot.pos_index[column]
    low, high = robot.model.lowerPositionLimit[index], robot.model.upperPositionLimit[index]
    inside = np.flatnonzero((times >= step.t_start) & (times <= step.t_end))
    angle = q[inside, index]
    below, above = low - angle.min(), angle.max() - high
    if max(below, above) <= tolerance:
        return None
    k = inside[np.argmax(low - angle) if below >= above else np.argmax(angle - high)]
    wanted = (below if below >= above else -above) * (1.0 + ANKLE_MARGIN)

    def ankle(settings: LegSwingSettings) -> float:
        knots, _ = swing_knots_in_world(step, box, robot.config.sole, 0.0,
                                        _with_leg(over, name, settings))
        position, pitch, yaw = swing_trajectory(knots).evaluate(times[k:k + 1])
        solution = solve_leg(robot, step.side, q[k:k + 1], root_rotation(q[k:k + 1]),
                             position, sole_rotation(pitch, yaw))
        return float(solution.angles[0, LEG_ROLES.index("ankle_pitch")])

    def held(settings: LegSwingSettings) -> LegSwingSettings:
        if not over.adapt_rotations:
            return settings
        return _grounded(step, box, robot.config.sole, times, _with_leg(over, name, settings),
                         name, ground_tolerance)

    here = ankle(leg)
    best, gain = None, 0.0
    for which in ("omega1", "omega2"):
        slope = (ankle(dataclasses.replace(leg, **{which: getattr(leg, which) + DELTA}))
                 - here) / DELTA
        if abs(slope) < MIN_SLOPE:
            continue
        change = float(np.clip(wanted / slope, -ANKLE_STEP, ANKLE_STEP))
        moved = held(dataclasses.replace(leg, **{which: _in_degrees(getattr(leg, which)
                                                                    + change)}))
        achieved = (ankle(moved) - here) * np.sign(wanted)
        if achieved > gain:
            best, gain = moved, achieved
    return best
