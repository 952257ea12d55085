"""The profile's figures of the robot: z_c taken from the robot where the profile leaves it,
and a warning where the profile's disagrees."""

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.config import Profile
from stepover_cli.planner.robot_fit import (
    COM_HEIGHT_TOLERANCE,
    STEP_WIDTH_TOLERANCE,
    com_height,
    fitted,
    stance_width,
)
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


def with_step_width(value):
    profile = Profile()
    return dataclasses.replace(profile, walking=dataclasses.replace(profile.walking,
                                                                    step_width=value))


def test_a_null_step_width_is_the_distance_between_the_soles_at_half_sitting(hrp2):
    """HRP-2's soles stand beneath its hips, 0.095 m either side (robots/hrp2/README.md)."""
    resolved, warnings = fitted(with_step_width(None), hrp2)
    assert resolved.walking.step_width == pytest.approx(0.19, abs=1e-9) and warnings == ()
    assert stance_width(hrp2) == pytest.approx(0.19, abs=1e-9)


def test_a_step_width_far_from_the_robots_is_reported(hrp2):
    near, warnings = fitted(with_step_width(0.19 + 0.9 * STEP_WIDTH_TOLERANCE), hrp2)
    assert warnings == ()
    far, warnings = fitted(with_step_width(0.30), hrp2)
    assert far.walking.step_width == 0.30
    assert len(warnings) == 1 and "walking.step_width 0.300 m is 110 mm" in warnings[0]
