"""Third-order transitions for the root (hip) height, waist and arms (paper section IV)."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from stepover_cli.planner.polynomials import cubic_transition, piecewise_profile

Z_WALK, Z_HDS = 0.814, 0.70  # m: HRP-2's walking CoM height and a lowered double support one


@given(
    t_start=st.floats(-2.0, 2.0),
    duration=st.floats(0.05, 3.0),
    value_start=st.floats(-1.0, 1.0),
    value_end=st.floats(-1.0, 1.0),
    velocity_start=st.floats(-2.0, 2.0),
    velocity_end=st.floats(-2.0, 2.0),
)
def test_transition_meets_its_boundary_conditions(
    t_start, duration, value_start, value_end, velocity_start, velocity_end
):
    t_end = t_start + duration
    args = (t_start, t_end, value_start, value_end, velocity_start, velocity_end)
    ends = np.array([t_start, t_end])
    np.testing.assert_allclose(cubic_transition(ends, *args), [value_start, value_end], atol=1e-9)
    # The values inside are a cubic: the cubic through four of them has the end velocities.
    inside = np.linspace(t_start, t_end, 4)
    fitted = np.polynomial.Polynomial.fit(inside, cubic_transition(inside, *args), 3)
    np.testing.assert_allclose(fitted.deriv()(ends), [velocity_start, velocity_end], atol=1e-7)


def test_transition_is_a_cubic():
    """Third finite differences of a cubic on a uniform grid are constant."""
    t = np.linspace(0.2, 1.4, 61)
    values = cubic_transition(t, 0.2, 1.4, 0.3, -0.5, 0.7, 1.1)
    third = np.diff(values, 3)
    np.testing.assert_allclose(third, third[0], atol=1e-12)
    assert abs(third[0]) > 1e-8


@given(
    value_start=st.floats(-1.0, 1.0),
    value_end=st.floats(-1.0, 1.0),
    duration=st.floats(0.05, 3.0),
)
def test_rest_to_rest_transition_is_monotone_and_held_outside(value_start, value_end, duration):
    t = np.linspace(-1.0, duration + 1.0, 2001)
    values = cubic_transition(t, 0.0, duration, value_start, value_end)
    direction = 1.0 if value_end >= value_start else -1.0
    assert np.all(np.diff(values) * direction >= -1e-12)
    np.testing.assert_array_equal(values[t <= 0.0], value_start)
    np.testing.assert_allclose(values[t >= duration], value_end, atol=1e-12)


def test_peak_rate_of_rest_to_rest_transition_is_three_halves_the_mean():
    """A rest-to-rest cubic peaks at mid-interval with 1.5 times the mean rate."""
    t = np.linspace(1.0, 2.5, 3001)
    rates = np.gradient(cubic_transition(t, 1.0, 2.5, Z_WALK, Z_HDS), t)
    mean_rate = (Z_HDS - Z_WALK) / 1.5
    assert rates.min() == pytest.approx(1.5 * mean_rate, rel=1e-6)
    assert t[rates.argmin()] == pytest.approx(1.75, abs=1e-3)


def test_joint_vectors_move_together():
    t = np.array([0.0, 0.5, 1.0])
    values = cubic_transition(t, 0.0, 1.0, [0.0, 1.0], [0.4, -1.0])
    assert values.shape == (3, 2)
    np.testing.assert_allclose(values[1], [0.2, 0.0], atol=1e-15)


def test_hip_profile_goes_down_for_the_first_step_and_back_up_for_the_second():
    segments = [(2.0, 3.5, Z_HDS), (3.54, 5.04, Z_WALK)]
    t = np.arange(0.0, 6.0, 1e-3)
    hip = piecewise_profile(t, segments, Z_WALK)
    np.testing.assert_allclose(hip[t <= 2.0], Z_WALK, atol=1e-15)
    np.testing.assert_allclose(hip[(t >= 3.5) & (t <= 3.54)], Z_HDS, atol=1e-12)
    np.testing.assert_allclose(hip[t >= 5.04], Z_WALK, atol=1e-12)
    lowering, raising = (t >= 2.0) & (t <= 3.5), (t >= 3.54) & (t <= 5.04)
    assert np.all(np.diff(hip[lowering]) <= 1e-15)
    assert np.all(np.diff(hip[raising]) >= -1e-15)
    assert hip.min() == pytest.approx(Z_HDS, abs=1e-12)
    assert hip.max() == pytest.approx(Z_WALK, abs=1e-12)
    # smooth: no jump anywhere (C1 profile sampled at 1 ms)
    assert np.abs(np.diff(hip)).max() < 1.6 * (Z_WALK - Z_HDS) / 1.5 * 1e-3


def test_waist_and_arm_profiles_take_joint_vectors():
    yaw = np.radians(25.0)
    segments = [(1.0, 2.0, [yaw, 0.1]), (3.0, 4.0, [0.0, 0.0])]
    t = np.array([0.0, 1.5, 2.5, 5.0])
    profile = piecewise_profile(t, segments, [0.0, 0.0])
    assert profile.shape == (4, 2)
    np.testing.assert_allclose(profile[0], 0.0, atol=1e-15)
    np.testing.assert_allclose(profile[1], [yaw / 2, 0.05], atol=1e-12)
    np.testing.assert_allclose(profile[2], [yaw, 0.1], atol=1e-12)
    np.testing.assert_allclose(profile[3], 0.0, atol=1e-12)


def test_profile_without_segments_holds_the_initial_value():
    np.testing.assert_array_equal(piecewise_profile(np.linspace(0, 1, 5), [], 0.7), 0.7)


def test_overlapping_segments_are_refused():
    with pytest.raises(ValueError, match="overlap"):
        piecewise_profile(np.linspace(0, 3, 7), [(0.0, 2.0, 1.0), (1.5, 3.0, 0.0)], 0.0)


def test_empty_interval_is_refused():
    with pytest.raises(ValueError, match="t_end > t_start"):
        cubic_transition(np.zeros(3), 1.0, 1.0, 0.0, 1.0)
