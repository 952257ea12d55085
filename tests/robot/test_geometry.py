"""The robot's geometry in the world: rotations, sole corners, leg-layout and sole segments."""

import math

import numpy as np
import pinocchio as pin
import pytest
from hypothesis import given
from hypothesis import strategies as st

from stepover_cli.robot.geometry import (
    SOLE_CORNERS,
    heading,
    leg_and_sole_segments,
    leg_segments,
    rotate_xy,
    rotation_about,
    rpy_to_matrix,
    sole_corners_in_world,
    sole_corners_xy,
    sole_heel_and_toe,
    sole_rotation,
    yaw_rotation,
)
from stepover_cli.robot.posture import half_sitting_joints, stand

ANGLE = st.floats(-math.pi, math.pi)


@given(a=ANGLE, b=ANGLE)
def test_yaw_rotation_is_orthonormal_and_composes(a, b):
    r = yaw_rotation(a)
    np.testing.assert_allclose(r @ r.T, np.eye(2), atol=1e-15)
    assert np.linalg.det(r) == pytest.approx(1.0)
    np.testing.assert_allclose(yaw_rotation(a) @ yaw_rotation(b), yaw_rotation(a + b),
                               atol=1e-12)
    point = np.array([0.3, -0.2])
    np.testing.assert_allclose(rotate_xy(point, a), yaw_rotation(a) @ point, atol=1e-15)
    np.testing.assert_allclose(rotate_xy(rotate_xy(point, a), -a), point, atol=1e-15)


def test_quarter_turn_takes_x_to_y():
    np.testing.assert_allclose(rotate_xy([1.0, 0.0], math.pi / 2), [0.0, 1.0], atol=1e-15)
    np.testing.assert_allclose(heading(math.pi), [-1.0, 0.0], atol=1e-15)


@given(roll=st.floats(-1.5, 1.5), pitch=st.floats(-1.5, 1.5), yaw=ANGLE)
def test_rpy_to_matrix_is_pinocchios(roll, pitch, yaw):
    ours = rpy_to_matrix(np.array([[roll, pitch, yaw]]))[0]
    np.testing.assert_allclose(ours, pin.rpy.rpyToMatrix(roll, pitch, yaw), atol=1e-15)
    np.testing.assert_allclose(rotation_about("z", yaw)[:2, :2], yaw_rotation(yaw))


def test_sole_corners_in_world_at_a_known_pose(hrp2):
    sole = hrp2.config.sole
    # The foot at (1, 2, 0) turned a quarter turn: its toe points along +y.
    corners = sole_corners_in_world(sole, np.array([1.0, 2.0, 0.0]),
                                    rotation_about("z", math.pi / 2))
    half = 0.5 * sole.width
    expected = [[1.0 + half, 2.0 - sole.heel_to_ankle, 0.0],
                [1.0 + half, 2.0 + sole.ankle_to_tip, 0.0],
                [1.0 - half, 2.0 + sole.ankle_to_tip, 0.0],
                [1.0 - half, 2.0 - sole.heel_to_ankle, 0.0]]
    np.testing.assert_allclose(corners, expected, atol=1e-15)
    np.testing.assert_allclose(sole_corners_xy(sole, [1.0, 2.0], math.pi / 2), corners[:, :2],
                               atol=1e-15)


def test_pitched_sole_lifts_its_toe(hrp2):
    """Pitch about +y by -omega lifts the toe by d_at sin(omega) (section III-B)."""
    sole = hrp2.config.sole
    omega = math.radians(20)
    heel, toe = sole_heel_and_toe(sole, np.zeros(3), sole_rotation(-omega, 0.0))
    assert toe[2] == pytest.approx(sole.ankle_to_tip * math.sin(omega))
    assert heel[2] == pytest.approx(-sole.heel_to_ankle * math.sin(omega))
    assert np.linalg.norm(toe - heel) == pytest.approx(sole.length)


@pytest.fixture(scope="module")
def standing_q(hrp2):
    return stand(hrp2, half_sitting_joints(hrp2))[None]


def test_segments_say_side_part_and_index(hrp2, standing_q):
    segments = leg_segments(hrp2, standing_q)
    layout = hrp2.config.leg_layout
    shins = [i for i in segments.ids if i.part == "shin"]
    assert [i.index for i in shins if i.side == "right"] == list(range(1, len(layout.shin)))
    assert {i.part for i in segments.ids} == {"shin", "calf", "thigh"}
    assert segments.of_side("left").sum() == segments.of_side("right").sum()
    labels = [i.label for i in segments.ids]
    assert "right shin 1" in labels and "left thigh" in labels
    # The left leg's segments lie on the left (+y) of the robot standing at the origin.
    assert (segments.start[0, segments.of_side("left"), 1] > 0).all()
    assert (segments.start[0, segments.of_side("right"), 1] < 0).all()


def test_standing_soles_lie_flat_on_the_ground(hrp2, standing_q):
    segments = leg_and_sole_segments(hrp2, standing_q).of_parts(("shin", "calf", "sole"))
    soles = np.array([i.part == "sole" for i in segments.ids])
    assert soles.sum() == 8
    np.testing.assert_allclose(segments.start[0, soles, 2], 0.0, atol=1e-9)
    # The edges of one sole close up: each ends where the next starts.
    right = soles & segments.of_side("right")
    a, b = segments.start[0, right], segments.end[0, right]
    np.testing.assert_allclose(np.roll(a, -1, axis=0), b, atol=1e-15)
    names = {i.label for i in segments.ids if i.part == "sole"}
    assert {"right sole outer edge", "left sole outer edge", "right sole toe"} <= names
    # The outer edge of the right sole is its -y side.
    outer = [j for j, i in enumerate(segments.ids) if i.label == "right sole outer edge"][0]
    inner = [j for j, i in enumerate(segments.ids) if i.label == "right sole inner edge"][0]
    assert segments.start[0, outer, 1] < segments.start[0, inner, 1]


def test_shanks_stand_above_the_soles(hrp2, standing_q):
    segments = leg_and_sole_segments(hrp2, standing_q).of_parts(("shin", "calf", "sole"))
    shank = np.array([i.part in ("shin", "calf") for i in segments.ids])
    assert segments.start[0, shank, 2].min() > 0.0


def test_leg_and_sole_segments_hold_shanks_thighs_and_named_sole_corners(hrp2, standing_q):
    """One pass gives every body; each sole edge starts at the corner of its name: the right
    foot's outer heel lies behind the ankle on its outer (-y) side."""
    segments = leg_and_sole_segments(hrp2, standing_q)
    assert {i.part for i in segments.ids} == {"shin", "calf", "thigh", "sole"}
    sole = hrp2.config.sole
    for j, segment in enumerate(segments.ids):
        if segment.part != "sole":
            continue
        corner = SOLE_CORNERS[segment.side][segment.index - 1]
        x, y, _ = segments.start[0, j]
        ankle_y = -0.095 if segment.side == "right" else 0.095
        assert x == pytest.approx(-sole.heel_to_ankle if "heel" in corner else sole.ankle_to_tip,
                                  abs=1e-6)
        outward = np.sign(ankle_y)
        assert np.sign(y - ankle_y) == (outward if "outer" in corner else -outward)
