"""The multibody ZMP from Pinocchio's dynamics, against hand-derived values and the
centroidal momentum rate."""

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.constants import GRAVITY
from stepover_cli.planner.multibody_zmp import multibody_zmp, velocities
from stepover_cli.robot.posture import com_positions, half_sitting_joints, stand

DT = 0.005


def test_motionless_posture_zmp_is_com_ground_projection(hrp2):
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2), yaw=0.3), (50, 1))
    q[:, :2] += [0.2, -0.1]
    zmp, com = multibody_zmp(hrp2, q, DT)
    assert np.abs(zmp - com[:, :2]).max() < 1e-12
    assert np.abs(com - com_positions(hrp2, q[:1])).max() < 1e-12


def test_uniformly_accelerated_translation_matches_cart_table(hrp2):
    """Whole robot translated with x'' = a: p_x = c_x - c_z a / g (eq. 1, no angular momentum)."""
    accel = 1.5
    t = np.arange(200) * DT
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2)), (len(t), 1))
    q[:, 0] += 0.5 * accel * t**2
    zmp, com = multibody_zmp(hrp2, q, DT)
    inner = slice(2, -2)
    expected = com[inner, 0] - com[inner, 2] * accel / GRAVITY
    assert zmp[inner, 0] == pytest.approx(expected, abs=1e-9)
    assert np.abs(zmp[inner, 1] - com[inner, 1]).max() < 1e-9


def test_swinging_arm_moves_zmp_against_its_acceleration(hrp2):
    """An arm swung forward with the body still pushes the ZMP backwards at the start."""
    t = np.arange(120) * DT
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2)), (len(t), 1))
    names = list(hrp2.joint_names)
    shoulder = hrp2.pos_index[[names.index(j) for j in hrp2.shoulder_pitch_joints]]
    q[:, shoulder] -= (0.6 * (1 - np.cos(np.pi * t / t[-1])))[:, None]
    zmp, com = multibody_zmp(hrp2, q, DT)
    early = slice(3, 20)
    assert (zmp[early, 0] < com[early, 0] - 1e-3).all()


def test_velocities_of_a_yawing_root_are_in_the_root_frame(hrp2):
    t = np.arange(100) * DT
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2)), (len(t), 1))
    rate = 0.4
    from scipy.spatial.transform import Rotation

    q[:, 3:7] = Rotation.from_euler("z", (rate * t)[:, None]).as_quat()
    q[:, 0] += 0.2 * t
    v, a = velocities(hrp2.model, q, DT)
    assert v[5:-5, 5] == pytest.approx(rate, abs=1e-9)
    local_x = 0.2 * np.cos(rate * t)
    assert v[5:-5, 0] == pytest.approx(local_x[5:-5], abs=1e-6)


def test_the_root_wrench_gives_the_zmp_of_the_centroidal_momentum_rate(hrp2):
    """A walking-like series (legs, chest and arms turning, the root moving and yawing): the
    ZMP of the root joint's RNEA wrench is that of the centroidal momentum rate about the CoM,
    p = c - (c_z f + (dL_y, -dL_x)) / f_z, with f = m (c'' + g e_z)."""
    rng = np.random.default_rng(4)
    t = np.arange(80) * DT
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2)), (len(t), 1))
    moving = list(hrp2.legs["right"].joint_q + hrp2.legs["left"].joint_q)
    q[:, moving] += 0.1 * np.sin(np.outer(t, rng.uniform(2.0, 6.0, len(moving))))
    q[:, :3] += np.column_stack([0.3 * t, 0.05 * np.sin(4 * t), 0.02 * np.cos(3 * t)])
    q[:, 3:7] = np.column_stack([np.zeros((len(t), 2)), np.sin(0.2 * t), np.cos(0.2 * t)])
    zmp, com = multibody_zmp(hrp2, q, DT)
    v, a = velocities(hrp2.model, q, DT)
    data = hrp2.model.createData()
    for k in range(0, len(t), 9):
        rate = pin.computeCentroidalMomentumTimeVariation(hrp2.model, data, q[k], v[k], a[k])
        c = data.com[0].copy()
        f = rate.linear + hrp2.mass * np.array([0.0, 0.0, GRAVITY])
        expected = [c[0] - (c[2] * f[0] + rate.angular[1]) / f[2],
                    c[1] - (c[2] * f[1] - rate.angular[0]) / f[2]]
        assert zmp[k] == pytest.approx(expected, abs=1e-9)
        assert com[k] == pytest.approx(c, abs=1e-12)
    assert hrp2.model.gravity.linear == pytest.approx([0.0, 0.0, -GRAVITY])


def test_the_steps_are_pinocchios_differences_to_the_bit(hrp2):
    """The series differenced by parts (the root on its own, the joints on a line as plain
    differences) is what pin.difference gives step by step on the whole model."""
    rng = np.random.default_rng(9)
    q = np.tile(stand(hrp2, half_sitting_joints(hrp2)), (30, 1))
    q[:, 7:] += np.cumsum(rng.normal(scale=0.01, size=(30, hrp2.model.nq - 7)), axis=0)
    q[:, :3] += np.cumsum(rng.normal(scale=0.01, size=(30, 3)), axis=0)
    yaw = np.cumsum(rng.normal(scale=0.05, size=30))
    q[:, 3:7] = np.column_stack([np.zeros((30, 2)), np.sin(yaw / 2), np.cos(yaw / 2)])
    v, _ = velocities(hrp2.model, q, DT)
    steps = np.array([pin.difference(hrp2.model, q[k], q[k + 1]) for k in range(29)])
    np.testing.assert_array_equal(v[1:-1], (steps[1:] + steps[:-1]) / (2 * DT))
