"""The multibody ZMP of a planned motion (paper section II, Fig. 1).

From the whole rigid-body model (every link's mass and inertia, Pinocchio): with no external
force but the contact's, the recursive Newton-Euler algorithm's force on the free-flyer root
joint is the contact wrench, the force f = m (c'' + g e_z) and its moment n_O about the world
origin (from the root frame's (f, n): f_O = R f, n_O = p x R f + R n); the ZMP on the ground
z = 0 is where the horizontal moment of that wrench vanishes:

    p_x = -n_O,y / f_O,z,    p_y = n_O,x / f_O,z,

the same point as from the rate of the centroidal momentum dh_G = (m c'', dL_G/dt):
p_x = c_x - (c_z f_x + dL_y) / f_z, p_y = c_y - (c_z f_y - dL_x) / f_z. For the cart-table
model (dL = 0, f_z = m g) this is eq. (1): p = c - z_c c'' / g. Velocities and accelerations
come from central differences of the configuration series in the tangent space of
Pinocchio's configuration space (``pin.difference``: the free-flyer root on SE(3), the joints
on R).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..robot.model import Robot
from ..robot.posture import com_positions, root_rotation
from ..robot.reduced import locked_where_still
from .runs import run_starts


def velocities(model: pin.Model, q: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Pinocchio velocities v (N, nv) and accelerations a (N, nv) of a q series (N, nq).

    v_k = (q_{k+1} - q_{k-1}) / (2 dt) with the differences taken at q_k on the model's
    configuration space, v_k = (log(q_k^-1 q_{k+1}) - log(q_k^-1 q_{k-1})) / (2 dt): the root's
    linear and angular velocities in the root frame (Pinocchio's free-flyer convention), the
    joint rates plain derivatives; one-sided at the ends. Each step's difference is taken
    once: log(q_k^-1 q_{k-1}) = -log(q_{k-1}^-1 q_k), the logarithm of the inverse motion.
    """
    n = len(q)
    steps = _steps(model, q).reshape(n - 1, model.nv)
    zero = np.zeros((1, model.nv))
    ahead = np.concatenate([steps, zero])
    behind = np.concatenate([zero, -steps])
    span = (np.minimum(np.arange(n) + 1, n - 1) - np.maximum(np.arange(n) - 1, 0)) * dt
    v = (ahead - behind) / span[:, None]
    return v, np.gradient(v, dt, axis=0)


LINE_JOINTS = frozenset({"JointModelRX", "JointModelRY", "JointModelRZ",
                         "JointModelRevoluteUnaligned", "JointModelPX", "JointModelPY",
                         "JointModelPZ", "JointModelPrismaticUnaligned"})
"""Pinocchio's joints of one coordinate on a line (a revolute or a prismatic joint): their
difference is the plain q_1 - q_0."""


def _steps(model: pin.Model, q: np.ndarray) -> np.ndarray:
    """pin.difference(model, q_k, q_{k+1}) (N - 1, nv) for each step of the series q (N, nq).
    A model of a free-flyer root and joints on a line (a robot's, reduced or not) is
    differenced by parts, the root on a model of the root alone and the joints as the plain
    differences Pinocchio takes for them: the same values, a Pinocchio call fewer for
    most of each step."""
    joints = [model.joints[j].shortname() for j in range(2, model.njoints)]
    if (model.njoints < 2 or model.joints[1].shortname() != "JointModelFreeFlyer"
            or not set(joints) <= LINE_JOINTS):
        return np.array([pin.difference(model, q[k], q[k + 1]) for k in range(len(q) - 1)])
    root = pin.Model()
    root.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "root")
    pose = list(q[:, :7])
    moves = np.array([pin.difference(root, a, b) for a, b in zip(pose[:-1], pose[1:])])
    return np.column_stack([moves.reshape(-1, 6), q[1:, 7:] - q[:-1, 7:]])


def multibody_zmp(robot: Robot, q: np.ndarray, dt: float, com: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
    """The multibody ZMP (N, 2) on the ground and the CoM (N, 3), world frame.

    ``com`` is the CoM of q when the caller has it (the whole-body IK's own: Pinocchio's
    centerOfMass of the same configurations), else Pinocchio's. The root joint's wrench is
    Pinocchio's batched RNEA (``pin.rneaInParallel``, one thread) under the model's gravity
    (GRAVITY); a run of samples with the same q, v and a (the robot standing still) has one
    wrench, computed once; the joints the motion holds still are locked
    (robot/reduced.locked_where_still)."""
    part = locked_where_still(robot, q)
    if com is None:
        com = com_positions(robot, q, part)
    model = part.model
    q = q[:, part.q_index]
    v, a = velocities(model, q, dt)
    first = np.flatnonzero(run_starts(q, v, a))
    run = np.repeat(np.arange(len(first)), np.diff(np.append(first, len(q))))
    tau = np.zeros((model.nv, len(first)), order="F")
    pin.rneaInParallel(1, pin.ModelPool(model, 1), *(np.asfortranarray(x[first].T)
                                                     for x in (q, v, a)), tau)
    rotation = root_rotation(q)
    wrench = tau[:6].T[run]
    force = np.einsum("nij,nj->ni", rotation, wrench[:, :3])
    moment = np.cross(q[:, :3], force) + np.einsum("nij,nj->ni", rotation, wrench[:, 3:])
    zmp = np.column_stack([-moment[:, 1] / force[:, 2], moment[:, 0] / force[:, 2]])
    return zmp, com
