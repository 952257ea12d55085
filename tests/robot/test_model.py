"""The robot model: which leg IK each leg gets, decided from its chain and checked by a round
trip; the leg chain against the whole model."""

import numpy as np
import pytest

from stepover_cli.config.robot_config import load_robot_config
from stepover_cli.errors import InputError
from stepover_cli.robot import load_robot, root_rotation
from stepover_cli.robot.geometry import rpy_to_matrix
from stepover_cli.robot.model import (
    ROUND_TRIP_TOLERANCE,
    chain_placements,
    closed_form_round_trip,
    round_trip_poses,
)
from stepover_cli.robot.posture import configuration, frame_placements, half_sitting_joints

from .conftest import JVRC1_ORDER

MISSED_BY_ORDER = 0.05
"""m: a straight leg with JVRC-1's hip order, solved as if it were HRP-2's, misses by more
than this (the 281 mm of issue 12 on JVRC-1 itself)."""


@pytest.mark.parametrize("side", ["right", "left"])
def test_hrp2_gets_the_closed_form_and_its_round_trip_holds(hrp2, side):
    leg = hrp2.legs[side]
    assert leg.closed_form and leg.closed_form_refusal == ""
    miss, inside = closed_form_round_trip(leg, round_trip_poses(leg))
    assert miss < ROUND_TRIP_TOLERANCE and inside


def test_a_leg_built_in_hrp2_order_by_the_builder_gets_the_closed_form(tmp_path):
    """The builder's own HRP-2 order with straight legs: the same decision as robots/hrp2."""
    from .conftest import HRP2_ORDER, reordered_robot

    robot = reordered_robot(tmp_path, HRP2_ORDER, 0.0)
    assert all(leg.closed_form for leg in robot.legs.values())


@pytest.mark.parametrize("fixture", ["straight_pitch_first", "jvrc1_ordered"])
def test_a_hip_ordered_pitch_roll_yaw_is_refused_the_closed_form(fixture, request):
    """Each joint turns about its role's axis (and, straight, the leg passes the old layout
    test), but the chain runs pitch, roll, yaw: the closed form is not used, and says why."""
    robot = request.getfixturevalue(fixture)
    for leg in robot.legs.values():
        assert not leg.closed_form
        assert "hip pitch, hip roll, hip yaw" in leg.closed_form_refusal
        assert tuple(leg.chain.roles) == tuple(
            ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll").index(r)
            for r in JVRC1_ORDER)


def test_the_round_trip_alone_would_refuse_the_pitch_first_straight_leg(straight_pitch_first):
    """The round trip is a judge of its own: solved as HRP-2's, the pitch-first leg's soles
    land far from where Pinocchio placed them."""
    leg = straight_pitch_first.legs["left"]
    miss, _ = closed_form_round_trip(leg, round_trip_poses(leg))
    assert miss > MISSED_BY_ORDER


@pytest.mark.parametrize("fixture", ["hrp2", "jvrc1_ordered"])
def test_the_leg_chain_places_the_sole_as_the_whole_model_does(fixture, request):
    """The leg alone in the root frame, moved by the root pose, is the whole model's sole."""
    robot = request.getfixturevalue(fixture)
    rng = np.random.default_rng(5)
    n = 50
    q = configuration(robot, rng.uniform(-0.5, 0.5, (n, 3)),
                      rpy_to_matrix(rng.uniform(-1, 1, (n, 3))),
                      np.tile(half_sitting_joints(robot), (n, 1)))
    for leg in robot.legs.values():
        angles = rng.uniform(leg.lower, leg.upper, (n, 6))
        q[:, list(leg.joint_q)] = angles
        xyz, rot = frame_placements(robot, q, [leg.sole_frame])
        local_xyz, local_rot = chain_placements(leg.chain, angles)
        root = root_rotation(q)
        assert np.abs(q[:, :3] + np.einsum("nij,nj->ni", root, local_xyz) - xyz[:, 0]).max() < 1e-12
        assert np.abs(root @ local_rot - rot[:, 0]).max() < 1e-12


def test_a_leg_whose_joints_are_not_its_chain_is_refused(hrp2_yaml):
    """robot.yaml's leg joints must be the six joints from the root to the sole."""
    def chest_first(config):
        config["right_leg"]["joints"][0] = "CHEST_JOINT0"

    path = hrp2_yaml(chest_first)
    with pytest.raises(InputError, match=r"right_leg\.joints: expected the six one-angle "
                                         r"joints .* got \['RLEG_JOINT0'"):
        load_robot(load_robot_config(path))
