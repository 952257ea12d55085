"""The PyBullet world of the verification: a ground plane, the obstacle and the robot.

PyBullet runs in DIRECT mode (no window). Contact parameters, applied to every body:

- friction: Bullet combines the friction of two touching bodies as their product, so the
  ground and the obstacle carry the profile's coefficient and every robot link 1.0: the
  coefficient between sole and ground is the profile's;
- restitution 0 (a foot does not bounce), no rolling or spinning friction;
- no linear or angular damping on the links (PyBullet adds 0.04 by default): the only
  forces on the robot are gravity, its motors and its contacts;
- the constraint solver is Bullet's Dantzig LCP solver, which solves the contacts and the
  joint motors exactly at each step, regularised by a constraint force mixing of 1e-6 (the
  four contact points of a flat box foot make the problem degenerate otherwise). The default
  iterative solver (PGS, 50 iterations) leaves a residual that sets the stiff-servo robot's
  box feet rocking edge to edge at about 12 Hz in single support: measured on the paper-15x5
  motion, ZMP 63 mm RMS from the planner's multibody ZMP in single support, against 0.3 mm
  with the LCP solver (and 2.6 mm with PGS at 200 iterations, at twice the cost).

The URDF's inertias are used as written (``URDF_USE_INERTIA_FROM_FILE``), a link without one
as massless (simulable_urdf.py). PyBullet reports
the root link by its inertial frame (its CoM); ``root_inertial`` converts it to the WAIST
frame of the plan. The masses PyBullet loads must be the planner's (Pinocchio's), body by
body (``mass_differences``): the two URDF parsers differ on a <mass> value that is not a plain
number (PyBullet reads its leading digits, Pinocchio's parser drops the link's inertial).

The robot collides with itself (``URDF_USE_SELF_COLLISION``), except a link with its parent
(``URDF_USE_SELF_COLLISION_EXCLUDE_PARENT``: the two bodies of a joint meet at the joint by
construction) and the bodies of one multi-axis joint with each other. A joint whose origin is
its parent link's origin makes that link a mere connector between intersecting axes (HRP-2's
hips, ankles, shoulders, elbows, wrists, chest and neck); the bodies on either side of the
whole joint (thigh and waist across the hip, shank and foot across the ankle) meet at the
joint as a parent and child do, and their convex collision shapes overlap by construction:
at half-sitting in the hips and shoulders, at a strong ankle pitch in the ankles, where the
real robot's joint limits keep its shells apart. Any pair still in contact at half-sitting is
left out as well (none on HRP-2): it would report a contact at every instant of every motion.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from xml.etree import ElementTree

import numpy as np
import pinocchio as pin

from ..config.robot_config import SIDES, RobotConfig, Sole
from ..constants import GRAVITY
from ..errors import InputError
from ..motion.record import ObstacleRecord
from ..robot.geometry import rpy_to_matrix, sole_corners_in_world
from ..robot.posture import matrix_from_quaternion, quaternion_from_matrix
from .bullet import pybullet, silenced
from .simulable_urdf import simulable_urdf

CONSTRAINT_FORCE_MIXING = 1e-6
"""Regularisation of the LCP solver (PyBullet's globalCFM)."""
ROBOT_LINK_FRICTION = 1.0
"""Friction of the robot's links: the product with the ground's is the ground's coefficient."""
GROUND_VISUAL_SIZE = 20.0
"""m, side of the grey square drawn as the ground in the snapshots."""
OBSTACLE_RGBA = (0.85, 0.45, 0.15, 1.0)
MASS_TOLERANCE = 1e-6
"""Relative: a body's mass in PyBullet and in Pinocchio agree to this share of the larger."""
URDF_FLAGS = (pybullet.URDF_USE_INERTIA_FROM_FILE | pybullet.URDF_USE_SELF_COLLISION
              | pybullet.URDF_USE_SELF_COLLISION_EXCLUDE_PARENT)


@dataclass(frozen=True, eq=False)
class World:
    """A loaded simulation: ``client`` the physics server (every pybullet call's
    physicsClientId), ``robot``, ``ground`` and ``obstacle`` its bodies.

    Joint arrays follow the .pos column order. ``soles`` and ``feet`` are PyBullet link
    indices, right then left: the links of the sole frames (beneath the ankles) and the foot
    links that carry the sole boxes; ``sole_offsets`` (2, 3) the sole frames' origins in those
    links' frames (zero for a sole frame of the URDF, robot.yaml's ``sole.offset`` for one the
    planner makes on a foot link). ``masses`` are the link masses (kg), root first, in PyBullet's
    link order (-1, 0, 1, ...). ``root_inertial`` is the root's CoM frame in the WAIST frame
    (position, quaternion x y z w). ``unchecked`` names the link pairs (besides a link and
    its parent) left out of the self-collision: the bodies of a multi-axis joint and the pairs
    in contact at half-sitting. ``sole`` is the foot's footprint rectangle (the ground),
    ``support`` its support polygon's (the ZMP), both in the sole frame (robot.yaml).
    """

    client: int
    robot: int
    ground: int
    obstacle: int
    joints: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    velocity_limit: np.ndarray
    effort_limit: np.ndarray
    soles: tuple[int, int]
    feet: tuple[int, int]
    sole_offsets: np.ndarray
    masses: np.ndarray
    root_inertial: tuple[np.ndarray, np.ndarray]
    link_names: tuple[str, ...]
    unchecked: tuple[tuple[str, str], ...]
    sole: Sole
    support: Sole
    time_step: float

    @property
    def mass(self) -> float:
        """Total mass of the robot, kg."""
        return float(self.masses.sum())

    @property
    def weight(self) -> float:
        """The robot's weight, N."""
        return self.mass * GRAVITY

    def close(self) -> None:
        """Disconnect from the physics server."""
        pybullet.disconnect(physicsClientId=self.client)


def build_world(urdf_path, config: RobotConfig, obstacle: ObstacleRecord, friction: float,
                time_step: float) -> World:
    """Connect a DIRECT PyBullet server and load the ground, the obstacle and the robot.

    ``obstacle`` is plan.json's: footprint centre ``position`` (x, y) and ``yaw`` in the
    world frame, ``height``, ``width`` (along the walking direction) and ``length`` (m): the
    box of its real size, not of its safety margins.
    """
    p = pybullet
    with simulable_urdf(urdf_path) as loaded_urdf, silenced(1):
        client = p.connect(p.DIRECT)
        p.setGravity(0.0, 0.0, -GRAVITY, physicsClientId=client)
        p.setTimeStep(time_step, physicsClientId=client)
        p.setPhysicsEngineParameter(constraintSolverType=p.CONSTRAINT_SOLVER_LCP_DANTZIG,
                                    globalCFM=CONSTRAINT_FORCE_MIXING, physicsClientId=client)
        ground = _ground(client, friction)
        box = _obstacle(client, obstacle, friction)
        try:
            robot = p.loadURDF(str(loaded_urdf), flags=URDF_FLAGS, physicsClientId=client)
        except p.error as exc:
            p.disconnect(physicsClientId=client)
            raise InputError(urdf_path, "", "a URDF that PyBullet can load", str(exc)) from None
    count = p.getNumJoints(robot, physicsClientId=client)
    info = [p.getJointInfo(robot, j, physicsClientId=client) for j in range(count)]
    names = {i[1].decode(): j for j, i in enumerate(info)}
    link_names = tuple(i[12].decode() for i in info)
    bodies = (p.getBodyInfo(robot, physicsClientId=client)[0].decode(),) + link_names
    loaded = {name: p.getDynamicsInfo(robot, link, physicsClientId=client)[0]
              for name, link in zip(bodies, range(-1, count))}
    try:
        check_masses(urdf_path, loaded)
    except InputError:
        p.disconnect(physicsClientId=client)
        raise
    missing = [n for n in config.joint_names if n not in names]
    if missing:
        p.disconnect(physicsClientId=client)
        raise InputError(urdf_path, "", f"the joints of {config.path}", f"no joint {missing[0]}")
    joints = np.array([names[n] for n in config.joint_names])
    played = [info[j] for j in joints]
    soles, feet, offsets = _sole_links(config, link_names, info, urdf_path)
    for link in range(-1, count):
        p.changeDynamics(robot, link, lateralFriction=ROBOT_LINK_FRICTION, restitution=0.0,
                         rollingFriction=0.0, spinningFriction=0.0, linearDamping=0.0,
                         angularDamping=0.0, jointDamping=0.0, physicsClientId=client)
    dynamics = [p.getDynamicsInfo(robot, link, physicsClientId=client)
                for link in range(-1, count)]
    index = {name: i - 1 for i, name in enumerate(bodies)}
    unchecked = sorted(tuple(sorted(pair, key=index.get)) for pair in joint_bodies(urdf_path))
    for a, b in unchecked:
        p.setCollisionFilterPair(robot, robot, index[a], index[b], 0, physicsClientId=client)
    all_links = ("root",) + link_names
    unchecked += [(all_links[a + 1], all_links[b + 1]) for a, b in _exclude_overlaps(
        client, robot, {names[n]: angle for n, angle in config.half_sitting().items()})]
    return World(client=client, robot=robot, ground=ground, obstacle=box, joints=joints,
                 lower=np.array([i[8] for i in played]), upper=np.array([i[9] for i in played]),
                 velocity_limit=np.array([i[11] for i in played]),
                 effort_limit=np.array([i[10] for i in played]), soles=soles, feet=feet,
                 sole_offsets=offsets,
                 masses=np.array([d[0] for d in dynamics]),
                 root_inertial=(np.array(dynamics[0][3]), np.array(dynamics[0][4])),
                 link_names=all_links, unchecked=tuple(unchecked), sole=config.sole,
                 support=config.support_polygon,
                 time_step=time_step)


def _sole_links(config: RobotConfig, link_names: tuple[str, ...], info: list, urdf_path
                ) -> tuple[tuple[int, int], tuple[int, int], np.ndarray]:
    """The PyBullet links of the sole frames and of the feet, right then left, and the sole
    frames' origins (2, 3) in the former's frames: a sole frame of the URDF is a link of its
    own on the foot link; one robot.yaml makes (``Leg.sole``) is an offset on the foot link."""
    soles, feet, offsets = [], [], []
    for side in SIDES:
        leg = config.leg(side)
        name = leg.sole.link if leg.sole is not None else leg.sole_frame
        if name not in link_names:
            raise InputError(urdf_path, "", f"the sole link of {config.path}", name)
        link = link_names.index(name)
        soles.append(link)
        feet.append(link if leg.sole is not None else info[link][16])
        offsets.append(leg.sole.offset if leg.sole is not None else (0.0, 0.0, 0.0))
    return tuple(soles), tuple(feet), np.array(offsets, dtype=float)


def sole_frames(world: World, states) -> tuple[np.ndarray, np.ndarray]:
    """The sole frames' positions (2, 3) and orientations (2, 4, quaternions x y z w) in the
    world frame from PyBullet's link states of ``world.soles`` (link frame position and
    orientation, entries 4 and 5)."""
    xyz = np.array([s[4] for s in states], dtype=float)
    quat = np.array([s[5] for s in states], dtype=float)
    return xyz + np.einsum("nij,nj->ni", matrix_from_quaternion(quat), world.sole_offsets), quat


@dataclass(frozen=True)
class _Joint:
    """A URDF joint: its type, parent and child links, origin in the parent link frame (m)."""

    type: str
    parent: str
    child: str
    origin_xyz: tuple[float, ...]

    @classmethod
    def read(cls, element: ElementTree.Element) -> _Joint:
        origin = element.find("origin")
        xyz = origin.get("xyz", "0 0 0") if origin is not None else "0 0 0"
        return cls(element.get("type"), element.find("parent").get("link"),
                   element.find("child").get("link"), tuple(float(v) for v in xyz.split()))


@dataclass(frozen=True)
class MassDifference:
    """One of Pinocchio's bodies whose mass PyBullet loads otherwise: its links (the link
    of its joint and the links fixed to it, which Pinocchio merges), and the two masses, kg."""

    links: tuple[str, ...]
    bullet: float
    pinocchio: float

    def __str__(self) -> str:
        return (f"{'+'.join(self.links)} {self.bullet:.6g} kg in PyBullet, "
                f"{self.pinocchio:.6g} kg in Pinocchio")


def mass_differences(bullet: Mapping[str, float], pinocchio: Mapping[tuple[str, ...], float]
                     ) -> tuple[MassDifference, ...]:
    """The bodies whose masses differ by more than MASS_TOLERANCE (relative). ``pinocchio``
    maps each of Pinocchio's bodies (its links' names) to its mass (kg), ``bullet`` each link
    PyBullet loads (by name) to its own: a body's PyBullet mass is its links' sum, and a link
    of PyBullet's in none of Pinocchio's bodies is a body of mass 0 there."""
    known = {link for links in pinocchio for link in links}
    bodies = dict(pinocchio) | {(link,): 0.0 for link in bullet if link not in known}
    differences = []
    for links, mass in bodies.items():
        loaded = math.fsum(bullet.get(link, 0.0) for link in links)
        if not math.isclose(loaded, mass, rel_tol=MASS_TOLERANCE, abs_tol=0.0):
            differences.append(MassDifference(links=links, bullet=loaded, pinocchio=mass))
    return tuple(differences)


def pinocchio_bodies(urdf_path) -> dict[tuple[str, ...], float]:
    """Pinocchio's bodies of the URDF (a free-flyer root, as the planner's model): for each
    joint, the links it carries (its child link and the links fixed to it, merged into one
    body) and their mass, kg."""
    with silenced(2):  # the parser's own report of a mass it drops: check_masses names it
        model = pin.buildModelFromUrdf(str(urdf_path), pin.JointModelFreeFlyer())
    links: dict[int, list[str]] = {}
    for frame in model.frames:
        if frame.type == pin.FrameType.BODY:
            links.setdefault(frame.parentJoint, []).append(frame.name)
    return {tuple(names): float(model.inertias[joint].mass) for joint, names in links.items()}


def check_masses(urdf_path, bullet: Mapping[str, float]) -> None:
    """InputError naming the URDF and the links whose masses PyBullet (``bullet``, kg by
    link name) loads otherwise than Pinocchio reads them (``mass_differences``), with both
    figures and the whole robot's."""
    pinocchio = pinocchio_bodies(urdf_path)
    differences = mass_differences(bullet, pinocchio)
    if differences:
        links = [link for d in differences for link in d.links]
        raise InputError(urdf_path, f"link{'s' if len(links) > 1 else ''} {', '.join(links)}",
                         f"the same mass in PyBullet as in Pinocchio, to {MASS_TOLERANCE:g} "
                         f"relative (the robot {math.fsum(bullet.values()):.6g} kg in PyBullet, "
                         f"{math.fsum(pinocchio.values()):.6g} kg in Pinocchio; a <mass> value "
                         "that is not a plain number is read by PyBullet only)",
                         "; ".join(str(d) for d in differences))


def joint_bodies(urdf_path) -> set[frozenset[str]]:
    """The pairs of links (names) that are bodies of one multi-axis joint: across each chain
    of joints that start at their parent link's origin, every two of the links from the
    chain's top (the parent of its first connector link) down to the chain's last child, a
    link and its parent excepted (PyBullet leaves those out already)."""
    joints = [_Joint.read(element) for element in ElementTree.parse(urdf_path).findall("joint")]
    carrying = {j.child: j for j in joints}

    def at_parent_origin(joint: _Joint) -> bool:
        return joint.type != "fixed" and not any(joint.origin_xyz)

    pairs = set()
    for joint in filter(at_parent_origin, joints):
        chain = [joint.child, joint.parent]
        while chain[-1] in carrying and at_parent_origin(carrying[chain[-1]]):
            chain.append(carrying[chain[-1]].parent)
        if chain[-1] in carrying:
            chain.append(carrying[chain[-1]].parent)
        pairs.update(frozenset((a, b)) for i, a in enumerate(chain) for b in chain[i + 2:])
    return pairs


def _exclude_overlaps(client: int, robot: int, posture: dict[int, float]
                      ) -> tuple[tuple[int, int], ...]:
    """Turn off the collision of the link pairs in contact at ``posture`` (joint index to
    angle, rad; the others at 0) and return them (PyBullet link indices, root -1)."""
    p = pybullet
    for joint, angle in posture.items():
        p.resetJointState(robot, joint, angle, 0.0, physicsClientId=client)
    p.performCollisionDetection(physicsClientId=client)
    pairs = tuple(sorted({tuple(sorted((c[3], c[4])))
                          for c in p.getContactPoints(robot, robot, physicsClientId=client)}))
    for a, b in pairs:
        p.setCollisionFilterPair(robot, robot, a, b, 0, physicsClientId=client)
    for joint in posture:
        p.resetJointState(robot, joint, 0.0, 0.0, physicsClientId=client)
    return pairs


def _ground(client: int, friction: float) -> int:
    """The ground plane z = 0 (world frame), drawn as a grey square."""
    p = pybullet
    visual = p.createVisualShape(p.GEOM_BOX, rgbaColor=(0.6, 0.6, 0.6, 1.0),
                                 halfExtents=(GROUND_VISUAL_SIZE / 2,) * 2 + (0.001,),
                                 visualFramePosition=(0.0, 0.0, -0.001), physicsClientId=client)
    ground = p.createMultiBody(0.0, p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client),
                               visual, physicsClientId=client)
    p.changeDynamics(ground, -1, lateralFriction=friction, restitution=0.0,
                     physicsClientId=client)
    return ground


def _obstacle(client: int, obstacle: ObstacleRecord, friction: float) -> int:
    """The obstacle: a static box standing on the ground at its world pose."""
    p = pybullet
    half = (obstacle.width / 2, obstacle.length / 2, obstacle.height / 2)
    x, y = obstacle.position
    box = p.createMultiBody(
        0.0, p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client),
        p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=OBSTACLE_RGBA,
                            physicsClientId=client),
        basePosition=(x, y, half[2]),
        baseOrientation=p.getQuaternionFromEuler((0.0, 0.0, obstacle.yaw)),
        physicsClientId=client)
    p.changeDynamics(box, -1, lateralFriction=friction, restitution=0.0, physicsClientId=client)
    return box


def inertial_from_root(world: World, root_xyz: np.ndarray, root_rot: np.ndarray):
    """PyBullet's base pose (CoM frame position, quaternion x y z w) from the WAIST frame
    pose (position (3,), rotation (3, 3))."""
    offset, orientation = world.root_inertial
    rotation = root_rot @ matrix_from_quaternion(orientation[None])[0]
    return root_xyz + root_rot @ offset, quaternion_from_matrix(rotation[None])[0]


def root_from_inertial(world: World, base_xyz: np.ndarray, base_quat: np.ndarray):
    """WAIST frame positions (N, 3) and rotations (N, 3, 3) from PyBullet's base poses
    (N, 3), (N, 4)."""
    offset, orientation = world.root_inertial
    rotation = matrix_from_quaternion(base_quat) @ matrix_from_quaternion(orientation[None])[0].T
    return base_xyz - rotation @ offset, rotation


def place_robot(world: World, q: np.ndarray, root_xyz: np.ndarray, root_rpy: np.ndarray) -> float:
    """Put the robot at joint angles ``q`` (.pos order, rad), root at the WAIST pose given, then
    shifted vertically so that the lowest sole corner touches the ground; at rest.

    Returns the vertical shift applied, m.
    """
    p, client, robot = pybullet, world.client, world.robot
    for joint, angle in zip(world.joints, q):
        p.resetJointState(robot, int(joint), float(angle), 0.0, physicsClientId=client)
    rotation = rpy_to_matrix(root_rpy)[0]
    p.resetBasePositionAndOrientation(robot, *inertial_from_root(world, root_xyz, rotation),
                                      physicsClientId=client)
    states = p.getLinkStates(robot, list(world.soles), computeForwardKinematics=1,
                             physicsClientId=client)
    xyz, quat = sole_frames(world, states)
    lowest = min(sole_corners_in_world(world.sole, xyz[i], matrix_from_quaternion(quat[i:i + 1])[0]
                                       )[:, 2].min() for i in range(len(states)))
    shifted = np.asarray(root_xyz, dtype=float) - (0.0, 0.0, lowest)
    p.resetBasePositionAndOrientation(robot, *inertial_from_root(world, shifted, rotation),
                                      physicsClientId=client)
    p.resetBaseVelocity(robot, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0), physicsClientId=client)
    return -float(lowest)
