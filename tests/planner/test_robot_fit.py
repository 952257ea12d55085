"""The profile's figures of the robot: z_c, the step width and the double-support search
ranges taken from the robot where the profile leaves them, and a warning where the profile's
disagrees."""

import dataclasses

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.config import Profile, resolve_profile, resolve_robot
from stepover_cli.errors import InputError
from stepover_cli.planner.robot_fit import (
    COM_HEIGHT_TOLERANCE,
    RANGE_TOLERANCE,
    STEP_WIDTH_TOLERANCE,
    com_height,
    fitted,
    leg_length,
    stance_width,
)
from stepover_cli.robot import load_robot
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


def with_ranges(profile, **values):
    return dataclasses.replace(profile, feasibility=dataclasses.replace(profile.feasibility,
                                                                        **values))


@pytest.fixture(scope="module")
def talos():
    return load_robot(resolve_robot("talos"))


def hip_to_ankle(robot, side: str) -> float:
    """The straight leg measured on the model: hip-pitch axis to ankle-pitch axis (m) at zero
    angles, where the leg hangs straight."""
    model = robot.model
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    leg = robot.config.leg(side)
    hip, ankle = (data.oMi[model.getJointId(leg.joint(r))].translation
                  for r in ("hip_pitch", "ankle_pitch"))
    return float(np.linalg.norm(hip - ankle))


def test_null_ranges_are_hrp2s_on_hrp2_and_scaled_to_talos_legs(hrp2, talos):
    """HRP-2's legs, 0.30 m thigh and shank (Kaneko et al. 2004), give back the paper
    profile's 0.60 m and 0.095 m; TALOS's straight 0.705 m legs 0.705 m and 0.1116 m."""
    nulls = with_ranges(Profile(), step_length_max=None, root_height_span=None)
    own, warnings = fitted(nulls, hrp2)
    assert own.feasibility.step_length_max == pytest.approx(0.60, abs=1e-9)
    assert own.feasibility.root_height_span == pytest.approx(0.095, abs=1e-9)
    assert own == fitted(Profile(), hrp2)[0] and warnings == ()
    straight = hip_to_ankle(talos, "right")
    assert leg_length(talos) == pytest.approx(straight, abs=1e-9)
    assert straight == pytest.approx(0.705, abs=1e-3)
    scaled, warnings = fitted(with_ranges(resolve_profile("talos"), step_length_max=None,
                                          root_height_span=None), talos)
    assert scaled.feasibility.step_length_max == pytest.approx(straight, abs=1e-9)
    assert scaled.feasibility.root_height_span == pytest.approx(0.095 / 0.60 * straight,
                                                                abs=1e-9)
    assert warnings == ()


def test_a_range_far_from_the_robots_is_reported_and_a_pinned_step_past_it_refused(talos):
    """TALOS's profile keeps HRP-2's ranges, 15 % under its own: not reported; half the
    robot's is. A double support pinned longer than the robot's longest step is refused."""
    profile = resolve_profile("talos")
    kept, warnings = fitted(profile, talos)
    assert kept.feasibility.step_length_max == 0.60 and warnings == ()
    short = 0.5 * leg_length(talos)
    assert short < (1 - RANGE_TOLERANCE) * leg_length(talos)
    _, warnings = fitted(with_ranges(profile, step_length_max=short), talos)
    assert len(warnings) == 1 and "feasibility.step_length_max 0.353 m is 50 %" in warnings[0]
    with pytest.raises(InputError, match=r"feasibility\.step_length: expected a pinned step no "
                                         r"longer than feasibility\.step_length_max \(0\.705 m\)"):
        fitted(with_ranges(profile, step_length_max=None, step_length=0.75), talos)
