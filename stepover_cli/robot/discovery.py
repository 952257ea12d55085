"""What a humanoid's URDF says about the robot the planner needs: `stepover robot init`.

From the kinematic tree (Pinocchio, free-flyer root, every joint at zero) and the links'
collision geometry (yourdfpy, trimesh), everything robot.yaml holds is found or guessed:

- the legs: the two chains from the root to the lowest links on either side of the x-z plane,
  six revolute joints each, whose roles follow from their axes in the world frame and their
  order from the root (one about z: hip yaw; about x, first and last: hip and ankle roll;
  about y, in order: hip pitch, knee, ankle pitch), any chain order;
- the sole frame (a link named like "sole" fixed below the ankle; without one, a frame made
  on the foot link beneath the ankle at the lowest point of the foot's collision geometry,
  robot.yaml's ``sole: {link, offset}``), the ankle height above it, the sole rectangle (the
  foot's collision geometry bounded in the sole frame), the shank link (the knee's child)
  and the leg layout of eqs. (2)-(4) (the convex outline of the shank's collision geometry
  in its sagittal plane, split at its top and bottom into the front shin and the rear calf
  polylines: config/leg_layout.py, which the robot.yaml loader runs too when ``leg_layout``
  is left out);
- the head and the arms (the chains to the highest leaf near the x-z plane and to the leaf
  farthest out on either side; a robot may lack any of them, reported) and the chest (the
  joints their chains share, 0 to 3 or more: its yaw and pitch found by axis, joints without
  a role held at half-sitting; a role it lacks reported with the step-over motion it takes
  away);
- the half-sitting posture (an SRDF group state when given, each leg its own angles where the
  two legs' differ; else the legs bent so that the ankle is beneath the hip at
  HALF_SITTING_REACH of the straight leg, foot flat, the upper body at zero), its CoM height,
  and the masses (links without an inertial named).

Every value found by a rule that may not hold for the robot is reported as a guess to check.
All positions are in the world frame of the robot at zero joint angles (x forward, z up), m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from xml.etree import ElementTree

import coal
import numpy as np
import pinocchio as pin
import yourdfpy
from scipy.spatial import ConvexHull, QhullError

from ..config import packages
from ..config.collision_geometry import collision_points, read_description
from ..config.leg_layout import layout_fields, shank_leg_layout
from ..config.robot_config import LEG_ROLES
from ..errors import InputError
from .roles import (
    AXIS_TILT_MAX_DEG,
    AXIS_TILT_REPORT_DEG,
    WORLD_AXES,
    axis_in_world,
    chest_roles,
    leg_roles,
    role_joint,
    shoulder_pitch,
    world_axis,
)

MIDLINE = 0.05
"""m: a leaf of the upper body this close to the x-z plane ends the head's chain, one further
out an arm's (HRP-2's, TALOS's, Romeo's heads end on the plane; their hands, G1's and iCub's
at 0.11-0.25 m to the side)."""
SAME_ANGLE_DEG = 1e-3
"""deg: the two legs' half-sitting angles this close are one ``leg`` list in robot.yaml."""
HALF_SITTING_REACH = 0.9
"""The hip-to-ankle distance at half-sitting over the straight leg's: HRP-2's half-sitting
(knee 50 deg, 0.3 m thigh and shank) gives 0.906, TALOS's (SRDF: knee 0.859 rad, 0.38 and
0.325 m) 0.909."""
KNEE_MIN_DEG = 15.0
"""q_min, the paper's knee-overstretch bound for HRP-2, proposed for any robot (to check)."""
SOLE_OFF_CENTRE = 0.005
"""m: a foot whose collision geometry is this far off-centre sideways is reported."""
ARM_CLEARANCE = 0.05
"""m: an arm's body nearer than this to a leg or the waist at half-sitting is reported
(HRP-2's half-sitting keeps its arms 87 mm from its waist and thighs; hanging straight down
they are 8.5 mm from the thighs, and touch them in simulation once the robot walks)."""
FLAT_TOLERANCE = 0.0005
"""m: the points of a foot's collision geometry this close to its lowest stand on the ground."""
FLAT_SHARE = 0.9
"""A foot standing on less than this share of its bounding rectangle is reported: in
simulation it rocks on the patch it stands on (the mesh foot of example-robot-data's
talos_reduced.urdf stands on 61 % of its rectangle and rocks heel to toe; the feet of its
talos_reduced_box.urdf are flat boxes)."""
SOLE_DEPTH = 0.001
"""m: a foot's collision geometry reaching this far below (or stopping this far above) the
sole frame is reported: the simulated robot then stands that much higher (or lower) than
planned."""


@dataclass(frozen=True)
class Guess:
    """A value of robot.yaml found by a rule that may not hold: the field, and why."""

    field: str
    reason: str


@dataclass(frozen=True)
class Discovery:
    """robot.yaml's mapping for a URDF, the guesses to check, and figures to report: the
    total mass (kg), the CoM height at half-sitting (m) and the links without an inertial."""

    robot_yaml: dict
    guesses: tuple[Guess, ...]
    mass: float
    com_height: float
    massless_links: tuple[str, ...]


@dataclass(frozen=True)
class _Foot:
    """One leg's end: its sole frame, its shank link, the ankle axes' height above the sole
    (m) and the links of the foot besides the sole frame; ``mount`` the link and offset (m, in
    the link's frame) of a sole frame the URDF lacks, made in the model (None: the URDF's)."""

    sole_frame: str
    shank_link: str
    ankle_height: float
    foot_links: tuple[str, ...]
    mount: tuple[str, tuple[float, float, float]] | None = None


@dataclass(frozen=True)
class _Tree:
    """The model at zero joint angles: placements of joints and frames, world frame."""

    model: pin.Model
    data: pin.Data
    source: Path

    def joint_xyz(self, joint: int) -> np.ndarray:
        return self.data.oMi[joint].translation

    def axis(self, joint: int) -> str:
        """The world axis ("x", "y", "z") the 1-dof revolute ``joint`` turns about
        (roles.world_axis); InputError naming the joint when it turns about none of them."""
        axis = world_axis(self.model, self.data, joint)
        if axis is None:
            world = axis_in_world(self.model, self.data, joint)
            raise InputError(self.source, self.model.names[joint],
                             "a revolute joint turning about the robot's x, y or z axis at "
                             f"zero angles (within {AXIS_TILT_MAX_DEG:g} deg)",
                             "another joint" if world is None else
                             f"axis {np.round(world, 3).tolist()}")
        return axis

    def axis_sign(self, joint: int) -> float:
        world = axis_in_world(self.model, self.data, joint)
        return float(np.sign(world[WORLD_AXES.index(self.axis(joint))]))

    def chain(self, joint: int) -> list[int]:
        """The 1-dof joints from the root to ``joint``, root side first."""
        joints = []
        while joint > 1:
            if self.model.joints[joint].nv == 1:
                joints.append(joint)
            joint = self.model.parents[joint]
        return joints[::-1]

    def leaves(self) -> list[int]:
        parents = set(self.model.parents[2:])
        return [j for j in range(2, self.model.njoints) if j not in parents]

    def frames_on(self, joint: int) -> list[pin.Frame]:
        return [f for f in self.model.frames if f.parentJoint == joint]


def discover(urdf: Path, srdf: Path | None = None) -> Discovery:
    """robot.yaml's content for the humanoid ``urdf`` (and its half-sitting from ``srdf``).
    InputError naming the URDF and what it lacks when it is not a humanoid with 6-joint legs
    the planner can use."""
    tree = _load(urdf)
    guesses: list[Guess] = []
    legs = {side: _leg(tree, side) for side in ("right", "left")}
    _check_facing(tree, legs)
    guesses += _leg_tilts(tree, legs)
    upper = _upper_body(tree, legs, guesses)
    described = read_description(urdf)
    feet = {side: _foot(urdf, described, tree, side, legs[side]) for side in legs}
    tree = _with_sole_frames(tree, feet)
    guesses += [Guess(f"{side}_leg.sole", f"no link named like 'sole' beneath the ankle: a "
                      f"frame made on {f.mount[0]} at the lowest point of its collision "
                      "geometry beneath the ankle") for side, f in feet.items() if f.mount]
    sole, sole_guesses = _sole(urdf, described, feet["right"])
    guesses += sole_guesses
    layout = layout_fields(shank_leg_layout(urdf, described, feet["right"].shank_link))
    guesses.append(Guess("leg_layout", "the convex outline of the right shank's collision "
                         "geometry in its sagittal plane (left out, the loader derives the "
                         "same)"))
    half_sitting = _half_sitting(tree, legs, upper, srdf, guesses)
    standing_q = _half_sitting_q(tree, legs, upper, half_sitting)
    near = _arms_near_the_body(urdf, tree, legs, upper, standing_q)
    if near:
        guesses.append(Guess("half_sitting_deg", f"the arms come within {ARM_CLEARANCE:g} m "
                             f"of the legs or the waist ({', '.join(near[:2])}): turn them "
                             "away, or they touch when the robot walks"))
    names = tuple(tree.model.names[j] for j in range(2, tree.model.njoints)
                  if tree.model.joints[j].nv == 1)
    robot_yaml = {
        "name": urdf.stem, "urdf": str(urdf), "joint_names": list(names),
        **{f"{side}_leg": {"joints": [tree.model.names[legs[side][r]] for r in LEG_ROLES],
                           "shank_link": feet[side].shank_link, **_sole_fields(feet[side])}
           for side in legs},
        **{group: [tree.model.names[j] for j in joints] for group, joints in upper.items()
           if joints},
        "sole": sole, "ankle_height": round(feet["right"].ankle_height, 9),
        "leg_layout": layout, "knee_min_deg": KNEE_MIN_DEG,
        "half_sitting_deg": _half_sitting_fields(half_sitting),
    }
    guesses.append(Guess("knee_min_deg", f"the paper's {KNEE_MIN_DEG:g} deg for HRP-2"))
    return Discovery(robot_yaml=_plain(robot_yaml), guesses=tuple(guesses),
                     mass=float(pin.computeTotalMass(tree.model)),
                     com_height=_com_height(tree, feet["right"].sole_frame, standing_q),
                     massless_links=_massless_links(described))


def _plain(value):
    """``value`` with numpy numbers as Python floats, for YAML and JSON."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return float(value) if isinstance(value, np.floating) else value


def _load(urdf: Path) -> _Tree:
    try:
        model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    except (RuntimeError, ValueError) as exc:
        raise InputError(urdf, "", "a URDF that Pinocchio can load", str(exc)) from None
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    return _Tree(model=model, data=data, source=urdf)


def _leg(tree: _Tree, side: str) -> dict[str, int]:
    """The leg's joints by role: the chain to the lowest leaf on ``side``."""
    sign = 1.0 if side == "left" else -1.0
    leaves = [j for j in tree.leaves() if sign * tree.joint_xyz(j)[1] > 0.0]
    if not leaves:
        raise InputError(tree.source, "", f"a {side} leg (a chain of joints on the robot's "
                         f"{side} side)", "none")
    foot = min(leaves, key=lambda j: tree.joint_xyz(j)[2])
    chain = tree.chain(foot)
    names = [tree.model.names[j] for j in chain]
    if len(chain) != 6:
        raise InputError(tree.source, f"{side} leg", "six revolute joints from the root to the "
                         "foot", f"{len(chain)}: {', '.join(names)}")
    by_axis = {a: [j for j in chain if tree.axis(j) == a] for a in WORLD_AXES}
    counts = tuple(len(by_axis[a]) for a in WORLD_AXES)
    if counts != (2, 3, 1):
        raise InputError(tree.source, f"{side} leg", "one joint about z (hip yaw), two about x "
                         "(hip and ankle roll) and three about y (hip pitch, knee, ankle pitch)",
                         ", ".join(f"{n} about {tree.axis(j)}" for n, j in zip(names, chain)))
    return leg_roles(tree.model, tree.data, chain)


def _check_facing(tree: _Tree, legs: dict[str, dict[str, int]]) -> None:
    """InputError unless the robot faces the root frame's +x and its knees flex at positive
    angles: each knee, bent from zero towards the farther end of its range (its flexion),
    takes the ankle backwards (-x), as a knee does, at positive angles, as the knee bound
    q_min reads them. A robot whose knees take the ankle forwards faces -x (iCub's root frame
    points backwards: its SRDF stands it turned 180 deg about z); its sides, read from the
    root's y, would swap, so it is refused rather than planned walking backwards."""
    for side, leg in legs.items():
        knee = leg["knee"]
        idx = tree.model.joints[knee].idx_q
        low, high = tree.model.lowerPositionLimit[idx], tree.model.upperPositionLimit[idx]
        flexion = 1.0 if abs(high) >= abs(low) else -1.0
        axis = axis_in_world(tree.model, tree.data, knee)
        shank = tree.joint_xyz(leg["ankle_pitch"]) - tree.joint_xyz(knee)
        ankle_moves = np.cross(flexion * axis, shank)
        if ankle_moves[0] > 0.0:
            raise InputError(tree.source, f"{side} leg", "a robot facing the +x axis of its "
                             "root frame (its knees bending the ankle backwards, to -x)",
                             f"{tree.model.names[knee]} flexes the ankle forwards, to +x: the "
                             "robot faces -x of its root frame")
        if flexion < 0.0:
            span = " to ".join(f"{math.degrees(a) + 0.0:.0f}" for a in (low, high))
            raise InputError(tree.source, f"{side} leg", "a knee flexing at positive angles "
                             "(the knee bound q_min and the IK read the knee's angle as its "
                             "flexion)", f"{tree.model.names[knee]} flexes at negative angles "
                             f"(range {span} deg)")


def _leg_tilts(tree: _Tree, legs: dict[str, dict[str, int]]) -> list[Guess]:
    """The guesses on the legs' joint axes tilted off the world axes of their roles."""
    return [g for side, leg in legs.items()
            for g in _tilt_guesses(tree, f"{side}_leg.joints",
                                   {r.replace("_", " "): leg[r] for r in LEG_ROLES})]


def _foot(urdf: Path, described: yourdfpy.URDF, tree: _Tree, side: str,
          leg: dict[str, int]) -> _Foot:
    """The sole frame below the leg's last joint (a link named like "sole"; else one to
    make on the foot link, ``_sole_mount``), the ankle height, the shank link."""
    last = max(leg.values())
    soles = [f for f in tree.model.frames if "sole" in f.name.lower()
             and f.parentJoint == last and f.type == pin.FrameType.BODY]
    shank = [f.name for f in tree.frames_on(leg["knee"]) if f.type == pin.FrameType.BODY][0]
    ankle = tree.joint_xyz(leg["ankle_roll"])
    if soles:
        sole = soles[0]
        sole_xyz = tree.data.oMf[tree.model.getFrameId(sole.name)].translation
        return _Foot(sole_frame=sole.name, shank_link=shank,
                     ankle_height=float(np.linalg.norm(ankle - sole_xyz)),
                     foot_links=tuple(f.name for f in tree.frames_on(last)
                                      if f.type == pin.FrameType.BODY and f.name != sole.name))
    link, offset, depth = _sole_mount(urdf, described, tree, last, side)
    return _Foot(sole_frame=f"{side}_leg_sole", shank_link=shank, ankle_height=depth,
                 foot_links=(link,), mount=(link, offset))


def _sole_mount(urdf: Path, described: yourdfpy.URDF, tree: _Tree, last: int, side: str
                ) -> tuple[str, tuple[float, float, float], float]:
    """Where to make the sole frame of a foot without a sole link: on the link of the leg's
    last joint, beneath the ankle (the joint's centre) at the lowest point of the link's
    collision geometry, world z. Returns the link, the offset (m, in the link's frame) and
    the ankle's height above that point (m)."""
    bodies = [f for f in tree.frames_on(last) if f.type == pin.FrameType.BODY]
    if not bodies:
        raise InputError(tree.source, f"{side} leg", f"a link on {tree.model.names[last]} "
                         "(the foot)", "none")
    link = bodies[0]
    placement = tree.data.oMf[tree.model.getFrameId(link.name, pin.FrameType.BODY)]
    points = collision_points(urdf, described, (link.name,))
    world = points @ placement.rotation.T + placement.translation
    ankle = tree.joint_xyz(last)
    sole_in_world = np.array([ankle[0], ankle[1], world[:, 2].min()])
    offset = placement.actInv(sole_in_world)
    return (link.name, tuple(round(float(v), 9) for v in offset),
            float(ankle[2] - sole_in_world[2]))


def _with_sole_frames(tree: _Tree, feet: dict[str, _Foot]) -> _Tree:
    """``tree`` with the sole frames the feet's ``mount`` make (Pinocchio operational frames,
    as robot/model.py makes them from robot.yaml), its placements recomputed."""
    if not any(f.mount for f in feet.values()):
        return tree
    model = tree.model
    for foot in feet.values():
        if foot.mount is not None:
            link = model.getFrameId(foot.mount[0], pin.FrameType.BODY)
            parent = model.frames[link]
            model.addFrame(pin.Frame(foot.sole_frame, parent.parentJoint, link,
                                     parent.placement * pin.SE3(np.eye(3), np.array(
                                         foot.mount[1])), pin.FrameType.OP_FRAME))
    data = model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    return _Tree(model=model, data=data, source=tree.source)


def _sole_fields(foot: _Foot) -> dict:
    """robot.yaml's sole fields of a leg: the URDF's sole frame, or the frame to make."""
    if foot.mount is None:
        return {"sole_frame": foot.sole_frame}
    return {"sole_frame": foot.sole_frame,
            "sole": {"link": foot.mount[0], "offset": list(foot.mount[1])}}


def _upper_body(tree: _Tree, legs: dict, guesses: list[Guess]) -> dict[str, list[int]]:
    """The chest, head and arm chains, any of them possibly empty: the leaves that are not
    feet; an arm the one farthest out on its side beyond MIDLINE, the head the highest of
    those within MIDLINE of the x-z plane; the chest the joints their chains share (0 to 3
    and more: its yaw and pitch found by axis, robot/roles.py), or the one chain on the
    midline of a robot without arms. Each missing part, chest role
    or shoulder pitch is a guess naming the step-over motion it takes away."""
    leg_joints = {j for leg in legs.values() for j in leg.values()}
    others = [j for j in tree.leaves() if not set(tree.chain(j)) & leg_joints]
    sides = {"right": -1.0, "left": 1.0}
    ends = {f"{side}_arm": max((j for j in others if sign * tree.joint_xyz(j)[1] > MIDLINE),
                               key=lambda j: abs(tree.joint_xyz(j)[1]), default=None)
            for side, sign in sides.items()}
    ends["head"] = max((j for j in others if abs(tree.joint_xyz(j)[1]) <= MIDLINE),
                       key=lambda j: tree.joint_xyz(j)[2], default=None)
    chains = {g: tree.chain(j) for g, j in ends.items() if j is not None}
    if list(chains) == ["head"]:
        chains = {"chest": chains["head"]}
        guesses.append(Guess("chest", "one chain above the root, on the midline, no arms: "
                             "taken as the chest, no head"))
    common = ([j for j in next(iter(chains.values())) if all(j in c for c in chains.values())]
              if len(chains) > 1 else chains.get("chest", []))
    groups = {"chest": common, **{g: [j for j in chains.get(g, []) if j not in common]
                                  for g in ("head", "right_arm", "left_arm")}}
    guesses += [Guess(g, f"none found (no chain to a leaf {where}): " + lost)
                for g, where, lost in (
                    ("head", f"within {MIDLINE:g} m of the x-z plane beside the "
                     "chest's", "no head joint to hold"),
                    ("right_arm", f"more than {MIDLINE:g} m to the right", "no arm swing "
                     "(set step_over.arm_motion: false)"),
                    ("left_arm", f"more than {MIDLINE:g} m to the left", "no arm swing "
                     "(set step_over.arm_motion: false)"))
                if not groups[g]]
    guesses += _chest_guesses(tree, common)
    for side in sides:
        arm = groups[f"{side}_arm"]
        pitch = shoulder_pitch(tree.model, tree.data, arm)
        if arm and pitch is None:
            guesses.append(Guess(f"{side}_arm", "its shoulder has no pitch joint (none of its "
                                 "joints at the shoulder turns about y): the step-over's arm "
                                 "swing needs one (set step_over.arm_motion: false)"))
        elif pitch is not None:
            guesses += _tilt_guesses(tree, f"{side}_arm", {"shoulder pitch": pitch})
    return groups


def _chest_guesses(tree: _Tree, chest: list[int]) -> list[Guess]:
    """The chest's guesses: a yaw or pitch joint it lacks (the step-over's waist turn or
    chest pitch then not used), its joints without a role (held at half-sitting), its role
    axes tilted; InputError when two chest joints turn about one role's axis."""
    try:
        roles = chest_roles(tree.model, tree.data, chest)
    except ValueError as exc:
        raise InputError(tree.source, "chest", "at most one joint about z (yaw) and one about "
                         "y (pitch) between the root and the head and arms", str(exc)) from None
    guesses = []
    if "yaw" not in roles:
        guesses.append(Guess("chest", "no chest joint turns about z: the step-over's waist "
                             "turn is not used (set step_over.waist_yaw_deg: 0 and "
                             "step_over.tall.waist_yaw_deg: 0)"))
    if "pitch" not in roles:
        guesses.append(Guess("chest", "no chest joint turns about y: the step-over's chest "
                             "pitch is not used (keep step_over.chest_pitch_deg: 0)"))
    idle = [tree.model.names[j] for j in chest if j not in roles.values()]
    if idle:
        guesses.append(Guess("chest", f"{', '.join(idle)}: no role in the step-over (neither "
                             "its yaw nor its pitch), held at half-sitting"))
    return guesses + _tilt_guesses(tree, "chest", {f"chest {r}": j for r, j in roles.items()})


def _tilt_guesses(tree: _Tree, field: str, joints: dict[str, int]) -> list[Guess]:
    """A guess per joint of ``joints`` (by role) whose axis is more than
    AXIS_TILT_REPORT_DEG off the world axis its role is read from (robot/roles.py)."""
    guesses = []
    for role, j in joints.items():
        found = role_joint(tree.model, tree.data, j)
        if found.tilt_deg > AXIS_TILT_REPORT_DEG:
            guesses.append(Guess(field, f"{found.name} ({role}) turns about an axis "
                                 f"{found.tilt_deg:.1f} deg off {tree.axis(j)}, its role that "
                                 "of the nearest world axis: turned by the planner as such, it "
                                 "also moves its link about the others"))
    return guesses


def _sole(urdf: Path, robot: yourdfpy.URDF, foot: _Foot) -> tuple[dict, list[Guess]]:
    """The sole rectangle: the foot's collision geometry bounded in x and y in the foot
    link's frame (its origin at the ankle, above the sole frame's)."""
    points = collision_points(urdf, robot, foot.foot_links)
    (x_min, y_min), (x_max, y_max) = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
    guesses = [Guess("sole", "the bounding rectangle of the foot's collision geometry")]
    if abs(y_max + y_min) > SOLE_OFF_CENTRE:
        guesses.append(Guess("sole.width", f"the foot's geometry is {abs(y_max + y_min) / 2:.3f}"
                             " m off-centre sideways; the planner's sole is centred"))
    guesses += _sole_contact(points, foot, (x_max - x_min) * (y_max - y_min))
    heel, tip = round(-x_min, 6), round(x_max, 6)
    return {"length": round(heel + tip, 6), "width": round(y_max - y_min, 6),
            "heel_to_ankle": heel, "ankle_to_tip": tip}, guesses


def _sole_contact(points: np.ndarray, foot: _Foot, area: float) -> list[Guess]:
    """Guesses on how the foot's collision geometry (``points`` (M, 3) in the foot link's
    frame, origin at the ankle, the sole frame ``foot.ankle_height`` below it) stands on
    flat ground: on a patch smaller than FLAT_SHARE of its bounding rectangle (``area``, m^2),
    or lower or higher than the sole frame by more than SOLE_DEPTH."""
    lowest = float(points[:, 2].min())
    standing = points[points[:, 2] <= lowest + FLAT_TOLERANCE, :2]
    try:
        share = ConvexHull(standing).volume / area
    except (QhullError, ValueError):
        share = 0.0
    guesses = []
    if share < FLAT_SHARE:
        guesses.append(Guess("sole", f"the foot's collision geometry stands on {share:.0%} of "
                             f"its rectangle (within {1000 * FLAT_TOLERANCE:g} mm of its lowest "
                             "point): in simulation the foot rocks on it; prefer a URDF whose "
                             "feet collide as flat boxes"))
    depth = -foot.ankle_height - lowest
    if abs(depth) > SOLE_DEPTH:
        guesses.append(Guess("ankle_height", f"the foot's collision geometry reaches "
                             f"{1000 * abs(depth):.1f} mm {'below' if depth > 0 else 'above'} "
                             "the sole frame: the simulated robot stands that much "
                             f"{'higher' if depth > 0 else 'lower'} than planned"))
    return guesses


def _half_sitting(tree: _Tree, legs: dict, upper: dict, srdf: Path | None,
                  guesses: list[Guess]) -> dict:
    """Half-sitting angles (deg) by group: the SRDF's "half_sitting" state, else the legs
    bent to HALF_SITTING_REACH (the ankle beneath the hip, the foot flat) and the rest 0."""
    names = tree.model.names
    if srdf is not None:
        angles = _srdf_state(srdf)
    else:
        angles = _bent_legs(tree, legs)
        guesses.append(Guess("half_sitting_deg", f"the legs bent to {HALF_SITTING_REACH:g} of "
                             "their straight length, the upper body at zero"))
    groups = {f"{side}_leg": [angles.get(names[legs[side][r]], 0.0) for r in LEG_ROLES]
              for side in ("right", "left")}
    groups.update({g: [angles.get(names[j], 0.0) for j in joints] for g, joints in upper.items()})
    return {g: [round(math.degrees(a), 6) for a in v] for g, v in groups.items()}


def _half_sitting_fields(half_sitting: dict) -> dict:
    """robot.yaml's half_sitting_deg: one ``leg`` list when the two legs' angles agree to
    SAME_ANGLE_DEG, else ``right_leg`` and ``left_leg``; the upper-body groups as they are."""
    right, left = half_sitting["right_leg"], half_sitting["left_leg"]
    upper = {g: v for g, v in half_sitting.items() if not g.endswith("_leg") and v}
    if np.allclose(right, left, atol=SAME_ANGLE_DEG, rtol=0.0):
        return {"leg": right, **upper}
    return {"right_leg": right, "left_leg": left, **upper}


def _srdf_state(srdf: Path) -> dict[str, float]:
    """The joint angles (rad) of the SRDF's group state "half_sitting"."""
    try:
        root = ElementTree.parse(srdf).getroot()
    except (OSError, ElementTree.ParseError) as exc:
        raise InputError(srdf, "", "a readable SRDF file", str(exc)) from None
    state = root.find("group_state[@name='half_sitting']")
    if state is None:
        raise InputError(srdf, "group_state", "a group state named half_sitting", "none")
    return {j.get("name"): float(j.get("value").split()[0]) for j in state.findall("joint")
            if len(j.get("value", "").split()) == 1}


def _bent_legs(tree: _Tree, legs: dict) -> dict[str, float]:
    """Leg angles (rad) by joint name: with thigh a and shank b, the knee k of
    a^2 + b^2 + 2 a b cos k = d^2, d = HALF_SITTING_REACH (a + b); the hip pitch
    -atan2(b sin k, a + b cos k) puts the ankle beneath the hip, the ankle pitch flattens the
    foot; each angle signed by its joint's axis (about +y or -y)."""
    angles = {}
    for leg in legs.values():
        hip, knee, ankle = (tree.joint_xyz(leg[r]) for r in ("hip_pitch", "knee", "ankle_pitch"))
        a, b = np.linalg.norm(knee - hip), np.linalg.norm(ankle - knee)
        d = HALF_SITTING_REACH * (a + b)
        bend = math.acos(np.clip((d * d - a * a - b * b) / (2 * a * b), -1.0, 1.0))
        thigh = -math.atan2(b * math.sin(bend), a + b * math.cos(bend))
        for role, angle in (("hip_pitch", thigh), ("knee", bend), ("ankle_pitch", -thigh - bend)):
            angles[tree.model.names[leg[role]]] = tree.axis_sign(leg[role]) * angle
    return angles


def _half_sitting_q(tree: _Tree, legs: dict, upper: dict, half_sitting: dict) -> np.ndarray:
    """q of the model at the half-sitting angles (deg by group, robot.yaml's layout), the
    root at the origin."""
    model = tree.model
    q = pin.neutral(model)
    groups = {f"{side}_leg": [legs[side][r] for r in LEG_ROLES] for side in legs}
    groups.update(upper)
    for group, joints in groups.items():
        angles = half_sitting[group]
        for joint, deg in zip(joints, angles):
            q[model.joints[joint].idx_q] = math.radians(deg)
    return q


def _com_height(tree: _Tree, sole_frame: str, q: np.ndarray) -> float:
    """The CoM's height above the sole frame ``sole_frame`` at the configuration q (m)."""
    model, data = tree.model, tree.model.createData()
    com = pin.centerOfMass(model, data, q)
    pin.framesForwardKinematics(model, data, q)
    return float(com[2] - data.oMf[model.getFrameId(sole_frame)].translation[2])


def _arms_near_the_body(urdf: Path, tree: _Tree, legs: dict, upper: dict, q: np.ndarray
                        ) -> list[str]:
    """The pairs of an arm's collision body and a leg's or the root's closer than
    ARM_CLEARANCE (m) at q (coal distances through Pinocchio's geometry model, meshes as
    their convex hulls), "ARM_LINK / LEG_LINK (d mm)", nearest first."""
    model = tree.model
    geometry = pin.buildGeomFromUrdf(model, str(urdf), pin.GeometryType.COLLISION,
                                     package_dirs=[str(urdf.resolve().parent)]
                                     + [str(f) for f in packages.share_folders()])
    arms = {j for group in ("right_arm", "left_arm") for j in upper[group]}
    body = {j for leg in legs.values() for j in leg.values()} | {1}
    objects = geometry.geometryObjects
    for shape in objects:
        if isinstance(shape.geometry, coal.BVHModelBase):
            shape.geometry.buildConvexRepresentation(False)
            shape.geometry = shape.geometry.convex
    for a, arm in enumerate(objects):
        for b, other in enumerate(objects):
            if arm.parentJoint in arms and other.parentJoint in body:
                geometry.addCollisionPair(pin.CollisionPair(a, b))
    results = geometry.createData()
    pin.computeDistances(model, model.createData(), geometry, results, q)
    near = sorted((r.min_distance, objects[p.first].name, objects[p.second].name)
                  for r, p in zip(results.distanceResults, geometry.collisionPairs)
                  if r.min_distance < ARM_CLEARANCE)
    return [f"{arm} / {other} ({1000 * d:.0f} mm)" for d, arm, other in near]


def _massless_links(robot: yourdfpy.URDF) -> tuple[str, ...]:
    """The links without an inertial (massless by the URDF specification)."""
    return tuple(sorted(link.name for link in robot.robot.links if link.inertial is None))
