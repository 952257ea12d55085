"""The approach curve and its strides: the chord when straight, a circular arc when the goal
lies on the arc, and never more turn per step than the bound."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.approach import (
    centre_points,
    largest_turn,
    path_length,
    stride_count,
    stride_fractions,
)

TURN_MAX = math.radians(15.0)


def test_a_straight_approach_is_the_chord_walked_in_equal_strides():
    goal = np.array([0.69, 0.0])
    points, yaws = centre_points(goal, 0.0, stride_fractions(3))
    assert points == pytest.approx(np.array([[0.23, 0.0], [0.46, 0.0], [0.69, 0.0], [0.69, 0.0]]),
                                   abs=1e-16)
    assert np.all(points[:, 1] == 0.0)
    assert np.array_equal(yaws, np.zeros(4))
    assert stride_count(goal, 0.0, 0.23, TURN_MAX, 1e-9) == 3


@pytest.mark.parametrize("turn_deg", [-40.0, -15.0, 10.0, 30.0, 60.0])
def test_a_goal_on_the_arc_is_reached_along_the_arc(turn_deg):
    """The arc of radius R from the origin (heading 0) to heading phi ends at
    R (sin |phi|, sign(phi) (1 - cos phi)): the curve's points stay on that circle (within
    the cubic's approximation of an arc, 1e-4 R up to 60 deg) and its heading grows steadily
    from 0 to phi, the circle's tangent direction at each point."""
    phi, radius = math.radians(turn_deg), 1.2
    goal = radius * np.array([abs(math.sin(phi)), math.copysign(1.0 - math.cos(phi), phi)])
    centre = np.array([0.0, math.copysign(radius, phi)])
    u = np.linspace(0.0, 1.0, 41)
    points, yaws = centre_points(goal, phi, u)
    assert np.linalg.norm(points - centre, axis=1) == pytest.approx(radius, abs=1e-4 * radius)
    assert points[0] == pytest.approx([0.0, 0.0], abs=1e-15)
    assert points[-1] == pytest.approx(goal, abs=1e-15)
    assert yaws[0] == pytest.approx(0.0, abs=1e-15) and yaws[-1] == pytest.approx(phi)
    assert np.all(np.sign(phi) * np.diff(yaws) > 0.0)
    assert path_length(goal, phi) == pytest.approx(radius * abs(phi), rel=1e-3)
    radial = (points - centre) / radius
    tangent = np.column_stack([np.cos(yaws), np.sin(yaws)])
    assert np.abs(np.einsum("ij,ij->i", radial, tangent)).max() < 1e-3


@settings(max_examples=60, deadline=None)
@given(distance=st.floats(0.3, 2.0), bearing_deg=st.floats(-45.0, 45.0),
       yaw_deg=st.floats(-45.0, 45.0), step_length=st.floats(0.1, 0.3),
       turn_deg=st.floats(10.0, 30.0))
def test_no_step_turns_a_foot_further_than_the_bound(distance, bearing_deg, yaw_deg,
                                                     step_length, turn_deg):
    """Whatever the goal ahead (within 45 deg of the start heading, turned by up to 45 deg
    either way, S-curves included), the strides chosen keep every foot's turn from one
    placement to the next within the bound (the feet alternating, both starting at heading
    0), the last two placements are side by side at the goal with its heading, and no stride
    is longer than the step length along the curve."""
    bearing, yaw, turn = (math.radians(a) for a in (bearing_deg, yaw_deg, turn_deg))
    goal = distance * np.array([math.cos(bearing), math.sin(bearing)])
    strides = stride_count(goal, yaw, step_length, turn, 1e-9)
    points, yaws = centre_points(goal, yaw, stride_fractions(strides))
    placements = np.concatenate([[0.0, 0.0], yaws])
    assert np.abs(np.angle(np.exp(1j * np.diff(placements[0::2])))).max() <= turn + 1e-12
    assert np.abs(np.angle(np.exp(1j * np.diff(placements[1::2])))).max() <= turn + 1e-12
    assert points[-1] == pytest.approx(goal) and points[-2] == pytest.approx(goal)
    assert yaws[-1] == pytest.approx(yaw)
    assert path_length(goal, yaw) / strides <= step_length * (1.0 + 1e-9)


def test_the_largest_turn_counts_each_foot_from_its_own_last_placement():
    # right 10, left 30, right 25: the right foot turned 10 then 15, the left 30.
    assert largest_turn(np.radians([10.0, 30.0, 25.0])) == pytest.approx(math.radians(30.0))
    assert largest_turn(np.radians([179.0, -179.0])) == pytest.approx(math.radians(179.0))


def test_a_turn_that_no_walk_can_keep_is_refused():
    with pytest.raises(InfeasibleError, match="turn_max"):
        stride_count(np.array([0.5, 0.0]), math.radians(170.0), 0.23, math.radians(0.5), 1e-9)
