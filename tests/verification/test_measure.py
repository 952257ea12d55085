"""The measurements of the verification on hand-made cases with known answers."""

import math

import numpy as np
import pytest

from stepover_cli.robot.geometry import rpy_to_matrix
from stepover_cli.verification.measure import (
    TORQUE_WINDOW,
    contact_rows,
    contact_wrenches,
    moving_average,
    polygon_margin,
    roll_pitch_yaw,
    slip,
    support_margin,
    utilisation,
    window_any,
    window_samples,
    zmp_from_wrench,
)
from stepover_cli.verification.playback import Stabilizer, interpolate

RIGHT, LEFT, KNEE = 5, 12, 3


def contact(link, point, normal_force, friction=(0.0, 0.0)):
    """A PyBullet contact point of the robot (A) on the ground (B), ground normal up, the
    friction directions along x and y."""
    return (0, 1, 0, link, -1, point, point, (0.0, 0.0, 1.0), 0.0, normal_force,
            friction[0], (1.0, 0.0, 0.0), friction[1], (0.0, 1.0, 0.0))


def contact_wrench(points, feet):
    return contact_wrenches(contact_rows([points], 0), feet, 1)[0]


def test_wrenches_are_summed_per_step():
    rows = contact_rows([[contact(RIGHT, (0.0, 0.0, 0.0), 10.0)], [],
                         [contact(RIGHT, (0.0, 0.0, 0.0), 20.0)] * 2], 0)
    np.testing.assert_allclose(contact_wrenches(rows, (RIGHT, LEFT), 3)[:, 0, 2], [10, 0, 40])


def test_zmp_of_point_forces_is_their_centre_of_pressure():
    points = [contact(RIGHT, (0.1, -0.1, 0.0), 300.0), contact(LEFT, (0.2, 0.1, 0.0), 100.0)]
    wrench = contact_wrench(points, (RIGHT, LEFT))
    assert wrench[0, 2] == pytest.approx(300.0) and wrench[1, 2] == pytest.approx(100.0)
    zmp = zmp_from_wrench(wrench.sum(axis=0))
    np.testing.assert_allclose(zmp, [(0.1 * 300 + 0.2 * 100) / 400, (-0.1 * 300 + 0.1 * 100) / 400])


def test_friction_at_ground_level_does_not_move_the_zmp_but_pushes_the_robot():
    points = [contact(RIGHT, (0.3, 0.0, 0.0), 500.0, friction=(40.0, -20.0))]
    wrench = contact_wrench(points, (RIGHT, LEFT))
    np.testing.assert_allclose(wrench[0, :3], [40.0, -20.0, 500.0])
    np.testing.assert_allclose(zmp_from_wrench(wrench[0]), [0.3, 0.0], atol=1e-12)


def test_contacts_of_other_links_are_kept_apart():
    wrench = contact_wrench([contact(KNEE, (0.5, 0.0, 0.0), 200.0)], (RIGHT, LEFT))
    assert wrench[:2].sum() == 0.0 and wrench[2, 2] == pytest.approx(200.0)


def test_no_zmp_without_vertical_force():
    assert np.isnan(zmp_from_wrench(np.zeros(6))).all()


def square(half):
    return np.array([[-half, -half], [half, -half], [half, half], [-half, half]], dtype=float)


@pytest.mark.parametrize("point, margin", [((0.0, 0.0), 0.1), ((0.08, 0.0), 0.02),
                                           ((0.0, -0.095), 0.005), ((0.13, 0.0), -0.03)])
def test_margin_is_the_distance_to_the_nearest_edge(point, margin):
    corners = square(0.1)[None]
    assert polygon_margin(corners, np.array([point]))[0] == pytest.approx(margin)


def test_margin_ignores_points_inside_the_hull_and_their_order():
    rng = np.random.default_rng(0)
    corners = np.vstack([square(0.1), rng.uniform(-0.09, 0.09, (4, 2))])
    rng.shuffle(corners)
    assert polygon_margin(corners[None], np.array([[0.0, 0.05]]))[0] == pytest.approx(0.05)


def test_double_support_polygon_spans_both_feet():
    """Two 0.2 m square soles 0.4 m apart: between them the ZMP is inside the hull of both,
    outside either sole alone."""
    right, left = square(0.1) + (0.0, -0.2), square(0.1) + (0.0, 0.2)
    corners = np.stack([right, left])[None].repeat(3, axis=0)
    contact_flags = np.array([[True, True], [True, False], [False, False]])
    margin = support_margin(np.zeros((3, 2)), corners, contact_flags)
    assert margin[0] == pytest.approx(0.1)
    assert margin[1] == pytest.approx(-0.1)
    assert np.isnan(margin[2])


def test_interpolation_is_linear_between_samples_and_holds_after_the_end():
    times = np.array([0.0, 0.005, 0.010])
    values = np.array([[0.0], [1.0], [3.0]])
    q, qd = interpolate(times, values, np.array([0.002, 0.0075, 0.010, 0.5]))
    np.testing.assert_allclose(q[:, 0], [0.4, 2.0, 3.0, 3.0])
    np.testing.assert_allclose(qd[:, 0], [200.0, 400.0, 400.0, 0.0])


def test_moving_average_keeps_constants_and_spreads_an_impulse():
    np.testing.assert_allclose(moving_average(np.full(7, 2.0), 5), 2.0)
    impulse = np.zeros(9)
    impulse[4] = 5.0
    np.testing.assert_allclose(moving_average(impulse, 5)[2:7], 1.0)
    assert moving_average(impulse, 5)[[0, 1, 7, 8]].sum() == 0.0
    flags = window_any(impulse > 0, 5)
    assert flags.tolist() == [False, False, True, True, True, True, True, False, False]


@pytest.mark.parametrize("period", [0.005, 0.0025])
def test_an_impact_counts_by_its_impulse_in_the_torque_window(period):
    """The same 2 N m s delivered within one sample or spread over three, at 200 and 400
    samples a second: the torque use's mean over its window is the impulse over the
    window's length (25 ms) either way."""
    impulse = 2.0
    times = np.arange(40) * period
    window = window_samples(TORQUE_WINDOW, times)
    sharp, spread = np.zeros((40, 1)), np.zeros((40, 1))
    sharp[20] = impulse / period
    spread[19:22] = impulse / (3 * period)
    for torque in (sharp, spread):
        peak = moving_average(torque, window).max()
        assert peak == pytest.approx(impulse / TORQUE_WINDOW)


def test_roll_pitch_yaw_undoes_the_waist_rotation():
    """R = Rz(yaw) Ry(pitch) Rx(roll), the .waist convention, read back from the matrix."""
    rpy = np.array([[0.3, -0.2, 2.5], [-1.0, 1.2, -3.0], [0.0, 0.0, 0.0], [0.01, 0.02, -0.03]])
    np.testing.assert_allclose(roll_pitch_yaw(rpy_to_matrix(rpy)), rpy, atol=1e-12)


def test_slip_counts_only_drift_while_in_contact():
    times = np.linspace(0.0, 1.0, 11)
    xy = np.column_stack([np.linspace(0.0, 0.05, 11), np.zeros(11)])
    in_contact = times <= 0.4
    assert slip(times, xy, in_contact, 0.0, np.inf) == pytest.approx(0.02)
    assert slip(times, xy, in_contact, 0.2, 1.0) == pytest.approx(0.01)
    assert slip(times, xy, in_contact, 0.5, 1.0) == 0.0


def test_utilisation_is_zero_in_the_middle_and_one_at_the_limits():
    lower, upper = np.array([-1.0, 0.0]), np.array([1.0, 2.0])
    use = utilisation(np.array([[0.0, 1.0], [-1.0, 2.0], [0.5, 0.5]]), lower, upper)
    np.testing.assert_allclose(use, [[0.0, 0.0], [1.0, 1.0], [0.5, 0.5]])


def test_stabilizer_moves_the_pressure_back_towards_the_plan():
    """A ZMP ahead of the plan lifts the stance toes (negative pitch), one to the left lifts
    the left edge (positive roll); the foot in the air is not driven."""
    stabilizer = Stabilizer(gain=2.0, time_constant=0.2, limit=math.radians(3))
    stance = np.array([True, False])
    ahead = stabilizer.rate(np.zeros((2, 2)), np.array([0.01, 0.0]), np.zeros(2), stance)
    np.testing.assert_allclose(ahead, [[-0.02, 0.0], [0.0, 0.0]])
    left = stabilizer.rate(np.zeros((2, 2)), np.array([0.0, 0.01]), np.zeros(2), stance)
    np.testing.assert_allclose(left, [[0.0, 0.02], [0.0, 0.0]])


def test_stabilizer_works_in_the_foot_frame_and_relaxes():
    stabilizer = Stabilizer(gain=2.0, time_constant=0.2, limit=math.radians(3))
    turned = stabilizer.rate(np.zeros((2, 2)), np.array([0.01, 0.0]),
                             np.array([math.pi / 2, 0.0]), np.array([True, False]))
    np.testing.assert_allclose(turned, [[0.0, -0.02], [0.0, 0.0]], atol=1e-12)
    relax = stabilizer.rate(np.full((2, 2), 0.01), np.zeros(2), np.zeros(2),
                            np.array([False, False]))
    np.testing.assert_allclose(relax, -0.05)
