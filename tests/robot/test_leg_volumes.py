"""The legs' collision volumes (robot/leg_volumes.py) and the planner's guard on them
(planner/leg_clearance.py), on HRP-2 and on the bundled TALOS, and the TALOS sample planned:
its legs' volumes apart and its ZMP inside the support polygon."""

import numpy as np
import pinocchio as pin
import pytest
from scipy.spatial import ConvexHull

from stepover_cli import plan
from stepover_cli.config import resolve_robot
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.leg_clearance import (
    LEG_VOLUME_CLEARANCE,
    check_leg_volumes,
    leg_volume_clearance,
)
from stepover_cli.robot import load_robot
from stepover_cli.robot.geometry import leg_and_sole_segments, sole_corners_xy
from stepover_cli.robot.leg_volumes import leg_volumes

from .conftest import motion_q

POSES = 60
"""Random configurations on which the volumes' boxes are checked."""
SAMPLE = "talos-10x5"


def exact_distances(robot, q):
    """Distances (N, Or, Ol) between every right-leg and left-leg volume at q (N, nq)."""
    volumes = leg_volumes(robot)
    data, placements = robot.model.createData(), volumes.geometry.createData()
    out = np.empty((len(q), len(volumes.objects["right"]), len(volumes.objects["left"])))
    for k, qk in enumerate(q):
        pin.forwardKinematics(robot.model, data, qk)
        pin.updateGeometryPlacements(robot.model, data, volumes.geometry, placements)
        for i in range(out.shape[1]):
            for j in range(out.shape[2]):
                out[k, i, j] = pin.computeDistance(volumes.geometry, placements,
                                                   volumes.pair(i, j)).min_distance
    return out


def random_poses(robot, n, seed=0):
    """n configurations: the root turned at random, every joint at random in its range."""
    rng = np.random.default_rng(seed)
    model = robot.model
    low, high = model.lowerPositionLimit[7:], model.upperPositionLimit[7:]
    q = np.tile(pin.neutral(model), (n, 1))
    q[:, 7:] = rng.uniform(low, high, (n, len(low)))
    q[:, :3] = rng.uniform(-0.5, 0.5, (n, 3))
    for k in range(n):
        q[k, 3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(*rng.uniform(-1, 1, 3))).coeffs()
    return q


@pytest.mark.parametrize("name", ["hrp2", "talos"])
def test_each_volume_lies_in_its_box(name):
    robot = load_robot(resolve_robot(name))
    q = random_poses(robot, POSES)
    volumes = leg_volumes(robot)
    segments = leg_and_sole_segments(robot, q)
    frames = volumes.frames(segments, q)
    centre_r, half_r = volumes.boxes(frames, "right")
    centre_l, half_l = volumes.boxes(frames, "left")
    gap = np.linalg.norm(np.maximum(0.0, np.abs(centre_l[:, None] - centre_r[:, :, None])
                                    - half_l[:, None] - half_r[:, :, None]), axis=-1)
    exact = np.maximum(exact_distances(robot, q), 0.0)  # < 0: one inside the other
    assert (gap <= exact + 1e-9).all()
    assert (gap > 0.0).any()  # the boxes keep some pairs apart: they prune
    k, i, j = np.indices(exact.shape).reshape(3, -1)
    separation = volumes.separations(frames, k, i, j)
    assert (separation <= exact[k, i, j] + 1e-9).all()
    assert (separation > gap[k, i, j] + 1e-3).any()  # oriented boxes bound closer


@pytest.fixture(scope="module")
def talos_plan():
    return plan(SAMPLE)


def test_talos_legs_keep_their_volumes_apart(talos_plan):
    q = motion_q(talos_plan)[::5]
    closest = exact_distances(talos_plan.robot, q).min()
    assert LEG_VOLUME_CLEARANCE <= closest < 0.012  # the thighs stand 12 mm apart


def test_guard_finds_the_closest_volumes_and_refuses_closer_than_asked(talos_plan):
    robot, q = talos_plan.robot, motion_q(talos_plan)
    times = talos_plan.plan.motion.times
    segments = leg_and_sole_segments(robot, q)
    found = leg_volume_clearance(robot, q, segments, times, 0.02)
    brute = exact_distances(robot, q[::5]).min()
    assert found.distance <= brute + 1e-9
    assert {found.right, found.left} == {"leg_right_3_link", "leg_left_3_link"}
    check_leg_volumes(found, LEG_VOLUME_CLEARANCE)
    with pytest.raises(InfeasibleError, match="leg_right_3_link"):
        check_leg_volumes(found, found.distance + 1e-3)


def test_talos_zmp_stays_inside_the_support_polygon(talos_plan):
    robot, motion = talos_plan.robot, talos_plan.plan.motion
    sole = robot.config.sole
    inside = []
    for k in range(0, len(motion.times), 10):
        corners = [sole_corners_xy(sole, motion.feet_position[s][k, :2], motion.feet_yaw[s][k])
                   for s in ("right", "left") if motion.feet_position[s][k, 2] < 1e-4
                   and abs(motion.feet_pitch[s][k]) < 1e-6]
        hull = ConvexHull(np.concatenate(corners))
        zmp = motion.zmp_multibody_stage2[k]
        inside.append((hull.equations[:, :2] @ zmp + hull.equations[:, 2]).max())
    assert max(inside) < 0.0
