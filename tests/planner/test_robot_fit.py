"""The profile's figures of the robot: z_c taken from the robot where the profile leaves it,
and a warning where the profile's disagrees."""

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.config import Profile
from stepover_cli.planner.robot_fit import COM_HEIGHT_TOLERANCE, com_height, fitted
from stepover_cli.robot.posture import half_sitting_joints, stand


def with_com_height(value):
    profile = Profile()
    return dataclasses.replace(profile, preview=dataclasses.replace(profile.preview,
                                                                    com_height=value))


def test_the_robots_com_height_is_its_mass_centre_above_the_soles_at_half_sitting(hrp2):
    """Recomputed from the link masses and their CoMs (Pinocchio's per-link inertias), the
    robot standing on the ground at half-sitting."""
    q = stand(hrp2, half_sitting_joints(hrp2))
    model = hrp2.model
    data = model.createData()
    pin.forwardKinematics(model, data, q)
    masses = np.array([i.mass for i in model.inertias])
    centres = np.array([data.oMi[j].act(model.inertias[j].lever) for j in range(model.njoints)])
    assert com_height(hrp2) == pytest.approx((masses @ centres)[2] / masses.sum(), abs=1e-12)
    assert abs(com_height(hrp2) - 0.814) <= COM_HEIGHT_TOLERANCE   # the paper's, for HRP-2


def test_a_null_com_height_is_the_robots_and_a_distant_one_is_reported(hrp2):
    resolved, warnings = fitted(with_com_height(None), hrp2)
    assert resolved.preview.com_height == com_height(hrp2) and warnings == ()
    kept, warnings = fitted(Profile(), hrp2)
    assert kept == Profile() and warnings == ()
    far, warnings = fitted(with_com_height(0.90), hrp2)
    assert far.preview.com_height == 0.90
    assert len(warnings) == 1 and "preview.com_height 0.900 m" in warnings[0]
    assert "null" in warnings[0]
