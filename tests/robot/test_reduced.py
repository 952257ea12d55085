"""The reduced models: the joints a series holds still locked, the frames' carrying chains."""

import numpy as np
import pinocchio as pin

from stepover_cli.robot.posture import com_positions, frame_placements, half_sitting_joints, stand
from stepover_cli.robot.reduced import carrying, locked_where_still

ARMS_AND_CHEST = ("CHEST_JOINT0", "LARM_JOINT0", "RARM_JOINT0")


def series(robot, n=60, seed=5):
    """Half-sitting with the legs, the chest yaw and the shoulder pitches moving, the root
    drifting forward and turning: every other joint held still."""
    rng = np.random.default_rng(seed)
    q = np.tile(stand(robot, half_sitting_joints(robot)), (n, 1))
    moving = [robot.model.joints[robot.model.getJointId(name)].idx_q for name in ARMS_AND_CHEST]
    moving += [i for leg in robot.legs.values() for i in leg.joint_q]
    q[:, moving] += np.cumsum(rng.normal(scale=0.02, size=(n, len(moving))), axis=0)
    q[:, 0] += np.linspace(0.0, 0.3, n)
    yaw = np.linspace(0.0, 0.4, n)
    q[:, 3:7] = np.column_stack([np.zeros(n), np.zeros(n), np.sin(yaw / 2), np.cos(yaw / 2)])
    return q


def test_locked_where_still_keeps_exactly_the_moving_joints(hrp2):
    q = series(hrp2)
    part = locked_where_still(hrp2, q)
    kept = {part.model.names[j] for j in range(2, part.model.njoints)}
    legs = {name for name in hrp2.joint_names if "LEG" in name}
    assert kept == legs | set(ARMS_AND_CHEST)
    assert part.model.nq == 7 + len(kept)
    np.testing.assert_array_equal(q[:, part.q_index][:, 7:], q[:, [
        hrp2.model.joints[hrp2.model.getJointId(part.model.names[j])].idx_q
        for j in range(2, part.model.njoints)]])


def test_a_moving_column_stays_unlocked_though_the_series_holds_it(hrp2):
    """The IK's legs are solved after the model is chosen: given as moving, a knee the
    series holds still is kept."""
    q = series(hrp2)
    q[:, hrp2.legs["right"].joint_q[3]] = 0.5
    locked = locked_where_still(hrp2, q)
    kept = locked_where_still(hrp2, q, hrp2.legs["right"].joint_q)
    assert kept.model.nq == locked.model.nq + 1
    assert hrp2.legs["right"].joint_q[3] in kept.q_index
    assert hrp2.legs["right"].joint_q[3] not in locked.q_index


def test_the_reduced_model_has_the_same_mass_and_com(hrp2):
    q = series(hrp2)
    part = locked_where_still(hrp2, q)
    assert abs(pin.computeTotalMass(part.model) - hrp2.mass) < 1e-12
    np.testing.assert_allclose(com_positions(hrp2, q, part), com_positions(hrp2, q), atol=1e-14)


def test_the_reduced_model_has_the_same_centroidal_momentum_rate(hrp2):
    q = series(hrp2)
    part = locked_where_still(hrp2, q)
    full, reduced = hrp2.model.createData(), part.model.createData()
    rng = np.random.default_rng(2)
    v, a = rng.normal(size=(2, len(q), hrp2.model.nv))
    held = np.setdiff1d(np.arange(hrp2.model.nv), part.v_index)
    v[:, held] = a[:, held] = 0.0
    for k in range(0, len(q), 7):
        expected = pin.computeCentroidalMomentumTimeVariation(hrp2.model, full, q[k], v[k],
                                                              a[k]).vector
        got = pin.computeCentroidalMomentumTimeVariation(
            part.model, reduced, q[k, part.q_index], v[k, part.v_index],
            a[k, part.v_index]).vector
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-11 * hrp2.mass)


def test_frames_carried_by_their_chain_alone_are_placed_to_the_bit(hrp2):
    q = series(hrp2)
    frames = [leg.shank_frame for leg in hrp2.legs.values()] + [
        leg.sole_frame for leg in hrp2.legs.values()]
    assert carrying(hrp2, tuple(frames)).model.nq == 7 + 12
    xyz, rot = frame_placements(hrp2, q, frames)
    data = hrp2.model.createData()
    for k in range(len(q)):
        pin.framesForwardKinematics(hrp2.model, data, q[k])
        for j, f in enumerate(frames):
            np.testing.assert_array_equal(xyz[k, j], data.oMf[f].translation)
            np.testing.assert_array_equal(rot[k, j], data.oMf[f].rotation)
