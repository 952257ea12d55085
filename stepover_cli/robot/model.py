"""The robot as the planner sees it: a Pinocchio model with a free-flyer root and its frames.

Configuration vectors follow Pinocchio's free-flyer convention: q = (x, y, z, quaternion
x y z w of the root in the world frame, joint angles in the model's order). ``pos_index``
maps the .pos column order of robot.yaml onto q.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin

from ..config.robot_config import LEG_ROLES, SIDES, RobotConfig
from ..errors import InputError
from .roles import RoleJoint, chest_roles, leg_roles, role_joint, shoulder_pitch

ANKLE_HEIGHT_TOLERANCE = 1e-6
"""m: robot.yaml's ankle_height and the URDF's ankle-to-sole distance agree to this."""
KNEE = LEG_ROLES.index("knee")
"""Column of the knee in a leg's angles."""
COINCIDENT = 1e-9
"""m: joint centres this close count as one point (the closed-form IK's layout test)."""
CLOSED_FORM_CHAIN = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")
"""The joint order from the root to the sole that the closed-form IK assumes."""
CLOSED_FORM_AXES = ("JointModelRZ", "JointModelRX", "JointModelRY", "JointModelRY",
                    "JointModelRY", "JointModelRX")
"""The joint axes of the closed-form IK in CLOSED_FORM_CHAIN order (Pinocchio's joint types)."""
ROUND_TRIP_POSES = 200
"""Random leg poses of the closed form's round trip at load."""
ROUND_TRIP_TOLERANCE = 1e-9
"""m and rad: the closed form is used only if every round-trip pose comes back this close."""
ROUND_TRIP_SEED = 0
"""Seed of the round trip's poses: a robot loads the same way every time."""
ROUND_TRIP_ANGLE = 1.2
"""rad: round-trip poses keep every joint within this of zero (away from the hip roll's
gimbal lock at 90 deg), inside its range."""
ROUND_TRIP_KNEE = (0.1, 2.5)
"""rad: the knee range of the round-trip poses, inside the knee's range (a straight or fully
folded knee has no unique solution)."""


@dataclass(frozen=True, eq=False)
class LegChain:
    """The leg alone, as Pinocchio sees it in the root (waist) frame: a fixed-base model of
    its six joints (every other joint locked), its sole frame, and for each of its joints
    (chain order, root to sole) the column of that joint in ``LEG_ROLES`` order."""

    model: pin.Model
    sole_frame: int
    roles: tuple[int, ...]


@dataclass(frozen=True, eq=False)
class LegGeometry:
    """The dimensions of one leg, measured on the model at zero joint angles.

    ``hip_joint_offset`` is the hip joints' centre in the root (waist) frame; ``thigh`` and
    ``shank`` the
    hip-pitch-axis-to-knee and knee-to-ankle lengths; ``ankle_height`` the ankle axes above the
    sole. ``closed_form`` says whether the closed-form inverse kinematics holds for this leg:
    its joints ordered and turning as it assumes, the hip axes and the ankle axes meeting in
    points with the links straight along z, and a round trip through it on random poses
    exact (``closed_form_refusal`` says why not, "" when it holds). ``chain`` is the leg
    for the numerical IK.
    """

    side: str
    joint_q: tuple[int, ...]
    joint_v: tuple[int, ...]
    hip_joint_offset: np.ndarray
    thigh: float
    shank: float
    ankle_height: float
    sole_frame: int
    shank_frame: int
    closed_form: bool
    lower: np.ndarray
    upper: np.ndarray
    chain: LegChain
    closed_form_refusal: str


@dataclass(frozen=True, eq=False)
class Robot:
    """A loaded robot: its configuration, Pinocchio model (with the sole frames robot.yaml
    makes, ``Leg.sole``), and the indices the planner uses; the chest joints by role and the
    shoulder pitches (robot/roles.py: by their axes, not their place in robot.yaml).

    Immutable and shareable: every kinematics call makes its own ``pin.Data``."""

    config: RobotConfig
    model: pin.Model
    pos_index: np.ndarray
    legs: dict[str, LegGeometry]
    mass: float
    chest: dict[str, RoleJoint]
    """The chest joints by role ("yaw", "pitch"); a role the chest has no joint for is left
    out (the step-over's waist turn or chest pitch then needs 0, planner/robot_fit.py)."""
    shoulder_pitches: tuple[RoleJoint, ...]
    """The shoulder-pitch joints, right then left; () when an arm (or its shoulder's pitch
    joint) is missing (the step-over's arm swing then needs ``step_over.arm_motion: false``,
    planner/robot_fit.py)."""

    def chest_joint(self, role: str) -> str | None:
        """The name of the chest joint of ``role`` ("yaw" or "pitch"), None when the chest
        has none."""
        joint = self.chest.get(role)
        return joint.name if joint is not None else None

    @property
    def shoulder_pitch_joints(self) -> tuple[str, ...]:
        """The names of ``shoulder_pitches``."""
        return tuple(joint.name for joint in self.shoulder_pitches)

    @property
    def v_index(self) -> np.ndarray:
        """Indices in the velocity vector v of the joints in .pos column order."""
        model = self.model
        return np.array([model.joints[model.getJointId(n)].idx_v for n in self.joint_names])

    @property
    def joint_names(self) -> tuple[str, ...]:
        """The joint names in .pos column order."""
        return self.config.joint_names


def load_robot(config: RobotConfig) -> Robot:
    """Build the Pinocchio model of ``config``'s URDF with a free-flyer root; each leg gets
    the closed-form IK where it holds (``LegGeometry.closed_form``), else the numerical one."""
    try:
        model = pin.buildModelFromUrdf(str(config.urdf_path), pin.JointModelFreeFlyer())
    except (RuntimeError, ValueError) as exc:
        raise InputError(config.urdf_path, "", "a URDF that Pinocchio can load", str(exc)) from None
    for name in config.joint_names:
        if not model.existJointName(name):
            raise InputError(config.path, "joint_names", "joints of the URDF", name)
    for side in SIDES:
        _add_sole_frame(model, config, side)
    pos_index = np.array([model.joints[model.getJointId(n)].idx_q for n in config.joint_names])
    legs = {side: _leg_geometry(model, config, side) for side in SIDES}
    for side, leg in legs.items():
        if abs(leg.ankle_height - config.ankle_height) > ANKLE_HEIGHT_TOLERANCE:
            raise InputError(config.path, "ankle_height",
                             f"the URDF's ankle-to-sole height ({leg.ankle_height:.4f} m, "
                             f"{side} leg)", config.ankle_height)
    legs = {side: _with_solver(leg) for side, leg in legs.items()}
    chest, shoulders = _upper_body_roles(model, config)
    return Robot(config=config, model=model, pos_index=pos_index, legs=legs,
                 mass=float(pin.computeTotalMass(model)), chest=chest,
                 shoulder_pitches=shoulders)


def _add_sole_frame(model: pin.Model, config: RobotConfig, side: str) -> None:
    """Make the ``side`` leg's sole frame in ``model`` where robot.yaml gives it as a link
    and an offset (``Leg.sole``): an operational frame on the link's joint, at the offset in
    the link's frame, the link's axes."""
    leg = config.leg(side)
    if leg.sole is None:
        return
    field = f"{side}_leg.sole"
    if not model.existBodyName(leg.sole.link):
        raise InputError(config.path, f"{field}.link", "a link of the URDF", leg.sole.link)
    if model.existFrame(leg.sole_frame):
        raise InputError(config.path, f"{side}_leg.sole_frame", "the name of the frame "
                         "sole makes, not one of the URDF's", leg.sole_frame)
    link = model.getFrameId(leg.sole.link, pin.FrameType.BODY)
    parent = model.frames[link]
    placement = parent.placement * pin.SE3(np.eye(3), np.asarray(leg.sole.offset, dtype=float))
    model.addFrame(pin.Frame(leg.sole_frame, parent.parentJoint, link, placement,
                             pin.FrameType.OP_FRAME))


def _upper_body_roles(model: pin.Model, config: RobotConfig) -> tuple[dict[str, RoleJoint],
                                                                      tuple[RoleJoint, ...]]:
    """The chest joints by role (those it has) and the two shoulder pitches (or ()), from
    their axes at zero angles (robot/roles.py); InputError when two chest joints turn about
    one role's axis."""
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))

    def ids(names):
        return [model.getJointId(n) for n in names]

    try:
        chest = chest_roles(model, data, ids(config.chest))
    except ValueError as exc:
        raise InputError(config.path, "chest", "at most one joint turning about z (yaw) and "
                         "one about y (pitch) at zero angles", str(exc)) from None
    shoulders = [shoulder_pitch(model, data, ids(config.right_arm)),
                 shoulder_pitch(model, data, ids(config.left_arm))]
    found = tuple(role_joint(model, data, j) for j in shoulders if j is not None)
    return ({role: role_joint(model, data, j) for role, j in chest.items()},
            found if len(found) == 2 else ())


def _frame(model: pin.Model, name: str, source: str, field_name: str) -> int:
    if not model.existFrame(name):
        raise InputError(source, field_name, "a frame of the URDF", name)
    return model.getFrameId(name)


def _leg_geometry(model: pin.Model, config: RobotConfig, side: str) -> LegGeometry:
    leg = config.leg(side)
    data = model.createData()
    q0 = pin.neutral(model)
    pin.framesForwardKinematics(model, data, q0)
    ids = [model.getJointId(n) for n in leg.joints]
    centre = {role: data.oMi[i].translation for role, i in zip(LEG_ROLES, ids)}
    sole = _frame(model, leg.sole_frame, config.path, f"{side}_leg.sole_frame")
    shank = _frame(model, leg.shank_link, config.path, f"{side}_leg.shank_link")
    sole_xyz = data.oMf[sole].translation
    root = data.oMi[1].translation
    chain = _leg_chain(model, ids, sole, config.path, side)
    refusal = _layout_refusal(model, ids, chain, centre, sole_xyz)
    return LegGeometry(
        side=side,
        joint_q=tuple(model.joints[i].idx_q for i in ids),
        joint_v=tuple(model.joints[i].idx_v for i in ids),
        hip_joint_offset=centre["hip_roll"] - root,
        thigh=float(np.linalg.norm(centre["knee"] - centre["hip_pitch"])),
        shank=float(np.linalg.norm(centre["ankle_pitch"] - centre["knee"])),
        ankle_height=float(np.linalg.norm(centre["ankle_roll"] - sole_xyz)),
        sole_frame=sole,
        shank_frame=shank,
        closed_form=not refusal,
        lower=np.array([model.lowerPositionLimit[model.joints[i].idx_q] for i in ids]),
        upper=np.array([model.upperPositionLimit[model.joints[i].idx_q] for i in ids]),
        chain=chain,
        closed_form_refusal=refusal,
    )


def _leg_chain(model: pin.Model, ids: list[int], sole: int, source: str, side: str) -> LegChain:
    """The leg's LegChain; InputError unless the joints from the root to the sole frame are
    the leg's six joints, each a one-angle joint (in any order)."""
    path = [int(j) for j in model.supports[model.frames[sole].parentJoint]][2:]
    if sorted(path) != sorted(ids) or any(model.joints[j].nq != 1 for j in ids):
        raise InputError(source, f"{side}_leg.joints", "the six one-angle joints of the chain "
                         "from the root to the sole frame, in any order",
                         [model.names[j] for j in path])
    _check_roles(model, ids, path, source, side)
    locked = [j for j in range(1, model.njoints) if j not in ids]
    alone = pin.buildReducedModel(model, locked, pin.neutral(model))
    return LegChain(model=alone, sole_frame=alone.getFrameId(model.frames[sole].name),
                    roles=tuple(ids.index(j) for j in path))


def _check_roles(model: pin.Model, ids: list[int], path: list[int], source: str,
                 side: str) -> None:
    """InputError unless robot.yaml lists the leg's joints (``ids``) in LEG_ROLES order, as
    their axes and their order from the root (``path``) give their roles (robot/roles.py)."""
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    found = leg_roles(model, data, path)
    if found is None or [found[r] for r in LEG_ROLES] != ids:
        raise InputError(source, f"{side}_leg.joints", "the joints in the order hip yaw, hip "
                         "roll, hip pitch, knee, ankle pitch, ankle roll, as their axes at zero "
                         "angles give them (one about z, two about x, three about y, from the "
                         "root)", [model.names[j] for j in ids])


def _layout_refusal(model: pin.Model, ids: list[int], chain: LegChain, centre: dict,
                    sole_xyz: np.ndarray) -> str:
    """Why the leg's layout is not the closed form's ("" when it is): its joints in
    CLOSED_FORM_CHAIN order from the root, turning about CLOSED_FORM_AXES, the three hip
    axes through one point and the two ankle axes through another, straight above the sole."""
    order = tuple(LEG_ROLES[r] for r in chain.roles)
    if order != CLOSED_FORM_CHAIN:
        return (f"its joints run {_roles(order)} from the root, the closed form needs "
                f"{_roles(CLOSED_FORM_CHAIN)}")
    axes = tuple(model.joints[i].shortname() for i in ids)
    if axes != CLOSED_FORM_AXES:
        return (f"its joints are {', '.join(axes)}, the closed form needs "
                f"{', '.join(CLOSED_FORM_AXES)}")

    def same(roles, point, dims=slice(None)) -> bool:
        return all(np.allclose(centre[r][dims], point[dims], atol=COINCIDENT) for r in roles)

    hip = centre["hip_yaw"]
    if not (same(("hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"), hip,
                 slice(0, 2))
            and same(("hip_pitch",), centre["hip_roll"])
            and same(("ankle_roll",), centre["ankle_pitch"])
            and np.allclose(sole_xyz[:2], hip[:2], atol=COINCIDENT)):
        return ("its hip or ankle axes do not meet in a point, or its knee and ankle are not "
                "straight below the hip")
    return ""


def _roles(roles: tuple[str, ...]) -> str:
    return ", ".join(role.replace("_", " ") for role in roles)


def _with_solver(leg: LegGeometry) -> LegGeometry:
    """``leg`` with the closed form kept only if a round trip through it holds: random poses
    inside the joint ranges, their sole placed by Pinocchio, solved in closed form and placed
    again, must come back within ROUND_TRIP_TOLERANCE with angles inside the ranges."""
    if not leg.closed_form:
        return leg
    refusal = _round_trip_refusal(leg)
    return replace(leg, closed_form=not refusal, closed_form_refusal=refusal)


def _round_trip_refusal(leg: LegGeometry) -> str:
    """Why the round trip of ``_with_solver`` fails ("" when it holds)."""
    poses = round_trip_poses(leg)
    if poses is None:
        return "its knee does not bend forwards (positive angles), as the closed form's does"
    miss, inside = closed_form_round_trip(leg, poses)
    if miss > ROUND_TRIP_TOLERANCE:
        return (f"a round trip through the closed form on {len(poses)} random poses misses "
                f"by up to {miss * 1000:.3f} mm")
    if not inside:
        return "the closed form leaves the joint ranges on poses inside them"
    return ""


def round_trip_poses(leg: LegGeometry) -> np.ndarray | None:
    """ROUND_TRIP_POSES random leg angles (N, 6), ``LEG_ROLES`` order, inside the joint
    ranges, ROUND_TRIP_ANGLE and ROUND_TRIP_KNEE (seeded: ROUND_TRIP_SEED); None when the
    knee's range holds no ROUND_TRIP_KNEE angle."""
    low = np.maximum(leg.lower, -ROUND_TRIP_ANGLE)
    high = np.minimum(leg.upper, ROUND_TRIP_ANGLE)
    low[KNEE] = max(leg.lower[KNEE], ROUND_TRIP_KNEE[0])
    high[KNEE] = min(leg.upper[KNEE], ROUND_TRIP_KNEE[1])
    if (low > high).any():
        return None
    return np.random.default_rng(ROUND_TRIP_SEED).uniform(low, high, (ROUND_TRIP_POSES, 6))


def closed_form_round_trip(leg: LegGeometry, angles: np.ndarray) -> tuple[float, bool]:
    """The round trip of the closed form through the leg angles (N, 6), ``LEG_ROLES``
    order: their soles placed by Pinocchio (the leg chain, root frame), solved in closed
    form, placed again. Returns the largest difference of the two placements (m, and the
    rotation matrices' entries), infinite where the closed form finds a pose out of
    reach, and whether every angle of the closed form lies inside the joint ranges."""
    from .leg_ik import solve_closed_form  # the IK builds on this module's LegGeometry

    xyz, rot = chain_placements(leg.chain, angles)
    n = len(angles)
    solution = solve_closed_form(leg, np.zeros((n, 3)), np.tile(np.eye(3), (n, 1, 1)), xyz, rot)
    back_xyz, back_rot = chain_placements(leg.chain, solution.angles)
    miss = max(np.abs(back_xyz - xyz).max(), np.abs(back_rot - rot).max())
    inside = ((solution.angles >= leg.lower - ROUND_TRIP_TOLERANCE)
              & (solution.angles <= leg.upper + ROUND_TRIP_TOLERANCE)).all()
    return (float(miss) if solution.reachable.all() else np.inf), bool(inside)


def chain_placements(chain: LegChain, angles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The sole's positions (N, 3) and rotations (N, 3, 3) in the root frame for leg angles
    (N, 6) in ``LEG_ROLES`` order (Pinocchio's forward kinematics of the leg chain)."""
    data = chain.model.createData()
    xyz = np.empty((len(angles), 3))
    rot = np.empty((len(angles), 3, 3))
    for k, theta in enumerate(np.asarray(angles)[:, list(chain.roles)]):
        pin.forwardKinematics(chain.model, data, theta)
        placement = pin.updateFramePlacement(chain.model, data, chain.sole_frame)
        xyz[k], rot[k] = placement.translation, placement.rotation
    return xyz, rot
