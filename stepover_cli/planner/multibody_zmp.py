"""The multibody ZMP of a planned motion (paper section II, Fig. 1).

From the whole rigid-body model (every link's mass and inertia, Pinocchio): the rate of the
centroidal momentum, dh_G = (m c'', dL_G/dt) about the CoM, gives the contact force
f = m (c'' + g e_z) and the moment about the CoM dL_G/dt; the ZMP on the ground z = 0 is where
the horizontal moment of the contact wrench vanishes:

    p_x = c_x - (c_z f_x + dL_y) / f_z,    p_y = c_y - (c_z f_y - dL_x) / f_z.

For the cart-table model (dL = 0, f_z = m g) this is eq. (1): p = c - z_c c'' / g.
Velocities and accelerations come from central differences of the configuration series.
The root is differenced on R^3 x SO(3) (position and rotation apart), not with
``pin.difference``, whose free-flyer difference is the SE(3) logarithm: it couples the root's
translation with its rotation, another finite difference, which moves the multibody ZMP of
the bundled samples by 1e-7 m.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from scipy.spatial.transform import Rotation

from ..constants import GRAVITY
from ..robot.model import Robot


def velocities(q: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Pinocchio velocities v (N, nv) and accelerations a (N, nv) of a q series (N, nq).

    The root's linear and angular velocities are expressed in the root frame (Pinocchio's
    free-flyer convention); joint rates are plain derivatives. Central differences inside,
    one-sided at the ends.
    """
    n = len(q)
    rot = Rotation.from_quat(q[:, 3:7])
    linear_world = np.gradient(q[:, :3], dt, axis=0)
    prev = np.r_[0, np.arange(n - 1)]
    nxt = np.r_[np.arange(1, n), n - 1]
    span = (nxt - prev) * dt
    angular = (rot[prev].inv() * rot[nxt]).as_rotvec() / span[:, None]
    angular = rot[prev].apply(angular)  # world frame
    v = np.empty((n, q.shape[1] - 1))
    v[:, :3] = rot.inv().apply(linear_world)
    v[:, 3:6] = rot.inv().apply(angular)
    v[:, 6:] = np.gradient(q[:, 7:], dt, axis=0)
    return v, np.gradient(v, dt, axis=0)


def multibody_zmp(robot: Robot, q: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """The multibody ZMP (N, 2) on the ground and the CoM (N, 3), world frame."""
    v, a = velocities(q, dt)
    model = robot.model
    data = model.createData()
    mass = robot.mass
    out = np.empty((len(q), 6))
    com = np.empty((len(q), 3))
    for k in range(len(q)):
        out[k] = pin.computeCentroidalMomentumTimeVariation(model, data, q[k], v[k], a[k]).vector
        com[k] = data.com[0]
    force = out[:, :3] + mass * np.array([0.0, 0.0, GRAVITY])
    moment = out[:, 3:]
    zmp = np.column_stack([
        com[:, 0] - (com[:, 2] * force[:, 0] + moment[:, 1]) / force[:, 2],
        com[:, 1] - (com[:, 2] * force[:, 1] - moment[:, 0]) / force[:, 2],
    ])
    return zmp, com
