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

The URDF's inertias are used as written (``URDF_USE_INERTIA_FROM_FILE``). PyBullet reports
the root link by its inertial frame (its CoM); ``root_inertial`` converts it to the WAIST
frame of the plan.
"""

from __future__ import annotations

import ctypes
import os
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np
import pybullet
from pybullet_utils.bullet_client import BulletClient
from scipy.spatial.transform import Rotation

from ..config.robot_config import RobotConfig, Sole
from ..constants import GRAVITY
from ..errors import InputError
from ..motion.record import ObstacleRecord
from ..robot.geometry import sole_corners_in_world

CONSTRAINT_FORCE_MIXING = 1e-6
"""Regularisation of the LCP solver (PyBullet's globalCFM)."""
ROBOT_LINK_FRICTION = 1.0
"""Friction of the robot's links: the product with the ground's is the ground's coefficient."""
GROUND_VISUAL_SIZE = 20.0
"""m, side of the grey square drawn as the ground in the snapshots."""
OBSTACLE_RGBA = (0.85, 0.45, 0.15, 1.0)


@dataclass(frozen=True, eq=False)
class World:
    """A loaded simulation.

    Joint arrays follow the .pos column order. ``soles`` and ``feet`` are PyBullet link
    indices, right then left: the sole frames (beneath the ankles) and the foot links that
    carry the sole boxes. ``masses`` are the link masses (kg), root first, in PyBullet's
    link order (-1, 0, 1, ...). ``root_inertial`` is the root's CoM frame in the WAIST frame
    (position, quaternion x y z w).
    """

    client: BulletClient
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
    masses: np.ndarray
    root_inertial: tuple[np.ndarray, np.ndarray]
    link_names: tuple[str, ...]
    sole: Sole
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
        self.client.disconnect()


def build_world(urdf_path, config: RobotConfig, obstacle: ObstacleRecord, friction: float,
                time_step: float) -> World:
    """Connect a DIRECT PyBullet server and load the ground, the obstacle and the robot.

    ``obstacle`` is plan.json's: footprint centre ``position`` (x, y) and ``yaw`` in the
    world frame, ``height``, ``width`` (along the walking direction) and ``length`` (m): the
    box of its real size, not of its safety margins.
    """
    with quiet_stdout():
        client = BulletClient(connection_mode=pybullet.DIRECT)
        client.setGravity(0.0, 0.0, -GRAVITY)
        client.setTimeStep(time_step)
        client.setPhysicsEngineParameter(
            constraintSolverType=pybullet.CONSTRAINT_SOLVER_LCP_DANTZIG,
            globalCFM=CONSTRAINT_FORCE_MIXING)
        ground = _ground(client, friction)
        box = _obstacle(client, obstacle, friction)
        try:
            robot = client.loadURDF(str(urdf_path), flags=pybullet.URDF_USE_INERTIA_FROM_FILE)
        except pybullet.error as exc:
            client.disconnect()
            raise InputError(urdf_path, "", "a URDF that PyBullet can load", str(exc)) from None
    count = client.getNumJoints(robot)
    names = {client.getJointInfo(robot, j)[1].decode(): j for j in range(count)}
    link_names = tuple(client.getJointInfo(robot, j)[12].decode() for j in range(count))
    missing = [n for n in config.joint_names if n not in names]
    if missing:
        client.disconnect()
        raise InputError(urdf_path, "", f"the joints of {config.path}", f"no joint {missing[0]}")
    joints = np.array([names[n] for n in config.joint_names])
    info = [client.getJointInfo(robot, int(j)) for j in joints]
    soles = tuple(link_names.index(leg.sole_frame) for leg in (config.right_leg, config.left_leg))
    feet = tuple(client.getJointInfo(robot, s)[16] for s in soles)
    for link in range(-1, count):
        client.changeDynamics(robot, link, lateralFriction=ROBOT_LINK_FRICTION, restitution=0.0,
                              rollingFriction=0.0, spinningFriction=0.0, linearDamping=0.0,
                              angularDamping=0.0, jointDamping=0.0)
    dynamics = client.getDynamicsInfo(robot, -1)
    masses = np.array([client.getDynamicsInfo(robot, link)[0] for link in range(-1, count)])
    return World(client=client, robot=robot, ground=ground, obstacle=box, joints=joints,
                 lower=np.array([i[8] for i in info]), upper=np.array([i[9] for i in info]),
                 velocity_limit=np.array([i[11] for i in info]),
                 effort_limit=np.array([i[10] for i in info]), soles=soles, feet=feet,
                 masses=masses, root_inertial=(np.array(dynamics[3]), np.array(dynamics[4])),
                 link_names=("root",) + link_names, sole=config.sole, time_step=time_step)


@contextmanager
def quiet_stdout() -> Iterator[None]:
    """Send what the C library prints on the standard output (PyBullet's banner and solver
    messages) to the null device, so that stdout carries only the program's own output."""
    libc = ctypes.CDLL(None)
    sys.stdout.flush()
    libc.fflush(None)
    saved, null = os.dup(1), os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    try:
        yield
    finally:
        libc.fflush(None)
        os.dup2(saved, 1)
        os.close(saved)
        os.close(null)


def _ground(client: BulletClient, friction: float) -> int:
    """The ground plane z = 0 (world frame), drawn as a grey square."""
    visual = client.createVisualShape(pybullet.GEOM_BOX, rgbaColor=(0.6, 0.6, 0.6, 1.0),
                                      halfExtents=(GROUND_VISUAL_SIZE / 2,) * 2 + (0.001,),
                                      visualFramePosition=(0.0, 0.0, -0.001))
    ground = client.createMultiBody(0.0, client.createCollisionShape(pybullet.GEOM_PLANE),
                                    visual)
    client.changeDynamics(ground, -1, lateralFriction=friction, restitution=0.0)
    return ground


def _obstacle(client: BulletClient, obstacle: ObstacleRecord, friction: float) -> int:
    """The obstacle: a static box standing on the ground at its world pose."""
    half = (obstacle.width / 2, obstacle.length / 2, obstacle.height / 2)
    x, y = obstacle.position
    box = client.createMultiBody(
        0.0, client.createCollisionShape(pybullet.GEOM_BOX, halfExtents=half),
        client.createVisualShape(pybullet.GEOM_BOX, halfExtents=half, rgbaColor=OBSTACLE_RGBA),
        basePosition=(x, y, half[2]),
        baseOrientation=client.getQuaternionFromEuler((0.0, 0.0, obstacle.yaw)))
    client.changeDynamics(box, -1, lateralFriction=friction, restitution=0.0)
    return box


def inertial_from_root(world: World, root_xyz: np.ndarray, root_rotation: Rotation):
    """PyBullet's base pose (CoM frame position, quaternion) from the WAIST frame pose."""
    offset, orientation = world.root_inertial
    rotation = root_rotation * Rotation.from_quat(orientation)
    return root_xyz + root_rotation.apply(offset), rotation.as_quat()


def root_from_inertial(world: World, base_xyz: np.ndarray, base_quat: np.ndarray):
    """WAIST frame positions (N, 3) and rotations from PyBullet's base poses (N, 3), (N, 4)."""
    offset, orientation = world.root_inertial
    rotation = Rotation.from_quat(base_quat) * Rotation.from_quat(orientation).inv()
    return base_xyz - rotation.apply(offset), rotation


def place_robot(world: World, q: np.ndarray, root_xyz: np.ndarray, root_rpy: np.ndarray) -> float:
    """Put the robot at joint angles ``q`` (.pos order, rad), root at the WAIST pose given, then
    shifted vertically so that the lowest sole corner touches the ground; at rest.

    Returns the vertical shift applied, m.
    """
    c = world.client
    for joint, angle in zip(world.joints, q):
        c.resetJointState(world.robot, int(joint), float(angle), 0.0)
    rotation = Rotation.from_euler("xyz", root_rpy)
    c.resetBasePositionAndOrientation(world.robot, *inertial_from_root(world, root_xyz, rotation))
    states = c.getLinkStates(world.robot, list(world.soles), computeForwardKinematics=1)
    lowest = min(sole_corners_in_world(world.sole, np.array(s[4]),
                                       Rotation.from_quat(s[5]).as_matrix())[:, 2].min()
                 for s in states)
    shifted = np.asarray(root_xyz, dtype=float) - (0.0, 0.0, lowest)
    c.resetBasePositionAndOrientation(world.robot, *inertial_from_root(world, shifted, rotation))
    c.resetBaseVelocity(world.robot, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    return -float(lowest)
