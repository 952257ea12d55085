"""The batched forward kinematics against Pinocchio's, sample by sample."""

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.robot.posture import (
    com_positions,
    frame_placements,
    kinematic_tree,
    mass_moment,
)


@pytest.fixture(scope="module")
def configurations(hrp2):
    """Random configurations: any root pose, every joint anywhere in +/-1.5 rad."""
    rng = np.random.default_rng(4)
    n, model = 200, hrp2.model
    quat = rng.normal(size=(n, 4))
    return np.column_stack([rng.uniform(-2, 2, (n, 3)),
                            quat / np.linalg.norm(quat, axis=1, keepdims=True),
                            rng.uniform(-1.5, 1.5, (n, model.nq - 7))])


def test_centre_of_mass_is_pinocchios(hrp2, configurations):
    data = hrp2.model.createData()
    expected = [pin.centerOfMass(hrp2.model, data, q, False) for q in configurations]
    np.testing.assert_allclose(com_positions(hrp2, configurations), expected, atol=1e-12)


def test_frame_placements_are_pinocchios(hrp2, configurations):
    model, data = hrp2.model, hrp2.model.createData()
    frames = [leg.sole_frame for leg in hrp2.legs.values()] + [model.getFrameId("HEAD_LINK1")]
    xyz, rot = frame_placements(hrp2, configurations, frames)
    for k, q in enumerate(configurations):
        pin.framesForwardKinematics(model, data, q)
        for j, f in enumerate(frames):
            np.testing.assert_allclose(xyz[k, j], data.oMf[f].translation, atol=1e-12)
            np.testing.assert_allclose(rot[k, j], data.oMf[f].rotation, atol=1e-12)


def test_a_legs_mass_moment_is_its_subtrees_mass_at_its_centre(hrp2, configurations):
    """Pinocchio's subtree centre of mass of the hip's first joint (in that joint's frame):
    the whole leg."""
    model, data = hrp2.model, hrp2.model.createData()
    hip = model.getJointId(hrp2.config.right_leg.joints[0])
    moment = mass_moment(hrp2, configurations, kinematic_tree(hrp2).subtree(hip))
    for k, q in enumerate(configurations):
        pin.centerOfMass(model, data, q, True)
        np.testing.assert_allclose(moment[k], data.mass[hip] * data.oMi[hip].act(data.com[hip]),
                                   atol=1e-12)
