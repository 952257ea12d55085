"""Swing-foot clamped cubic splines: eqs. (6)-(9) of the paper and the geometry they promise."""

import dataclasses

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.interpolate import CubicSpline

from stepover_cli.config.profile import LegSwingSettings
from stepover_cli.errors import StepoverError
from stepover_cli.planner.foot_splines import (
    StepOverGeometry,
    control_points,
    normal_step_knots,
    speed_spaced_values,
    speed_weights,
    step_over_knots,
    swing_trajectory,
    touchdown_speeds,
)

# The worked case: the paper's 0.15 m x 0.05 m obstacle with 0.03 m margins, step 0.48 m.
X_ADS, D_AH, D_AT = 0.48, 0.10, 0.14
O_W, S_W, O_H, S_H = 0.05, 0.03, 0.15, 0.03
OMEGA1, OMEGA2 = np.radians(20.0), np.radians(10.0)
HRP2_TIME_FACTORS = (2.0, 3.7, 1.0, 3.0)  # HRP-2's generator: lift-off-P1-cap-P2-touch-down
LEADING = LegSwingSettings(HRP2_TIME_FACTORS, OMEGA1, OMEGA2)
N_TOUCHDOWN, N_CAP = 6, 4  # eq. (8)'s points on [t2, t3] and on each side of the cap
SWING = 1.5  # s, the paper's step-over single support
CAP = 0.25  # m
LATERAL = 0.19  # m, HRP-2's step width

FIRST_LEG = StepOverGeometry(
    x_near=X_ADS - D_AH - 2 * S_W - O_W,
    x_far=X_ADS - D_AH,
    top=O_H + S_H,
    heel_to_ankle=D_AH,
    ankle_to_tip=D_AT,
)
SECOND_LEG = StepOverGeometry(
    x_near=-D_AH - 2 * S_W - O_W,
    x_far=-D_AH,
    top=O_H + S_H,
    heel_to_ankle=D_AH,
    ankle_to_tip=D_AT,
)
LEGS = {
    "first leg": (FIRST_LEG, (0.0, LATERAL), (X_ADS, LATERAL)),
    "second leg": (SECOND_LEG, (-X_ADS, -LATERAL), (0.0, -LATERAL)),
}
SAMPLES = np.arange(0.0, SWING + 0.5e-3, 1e-3)  # 1 ms


def first_leg_knots(**overrides):
    arguments = {"swing_height_cap": CAP, "heel_on_far_face": True,
                 "n_touchdown": N_TOUCHDOWN, "n_cap": N_CAP} | overrides
    return step_over_knots(
        0.0, SWING, (0.0, LATERAL), (X_ADS, LATERAL), FIRST_LEG, LEADING, **arguments
    )


def sole_points(positions, pitch, geometry, count=41):
    """(x, z) of points along the pitched sole, heel to toe: arrays (N, count)."""
    along = np.linspace(-geometry.heel_to_ankle, geometry.ankle_to_tip, count)
    omega = -pitch[:, None]
    return (
        positions[:, 0, None] + along * np.cos(omega),
        positions[:, 2, None] + along * np.sin(omega),
    )


def test_control_points_match_eq6_worked_case():
    (x_p1, z_p1), (x_p2, z_p2) = control_points(FIRST_LEG, OMEGA1, OMEGA2)
    # eq. (6a)-(6d) with the numbers of the worked case
    assert x_p1 == pytest.approx(0.48 - 0.10 - 2 * 0.03 - 0.05 - 0.14 * np.cos(OMEGA1), abs=1e-12)
    assert z_p1 == pytest.approx(0.15 + 0.03 - 0.14 * np.sin(OMEGA1), abs=1e-12)
    assert x_p2 == pytest.approx(0.48 - 0.10 + 0.10 * np.cos(OMEGA2), abs=1e-12)
    assert z_p2 == pytest.approx(0.15 + 0.03 + 0.10 * np.sin(OMEGA2), abs=1e-12)
    # the same, evaluated by hand: cos 20 = 0.939693, sin 20 = 0.342020, cos 10 = 0.984808,
    # sin 10 = 0.173648
    assert (x_p1, z_p1) == pytest.approx((0.138443, 0.132117), abs=1e-6)
    assert (x_p2, z_p2) == pytest.approx((0.478481, 0.197365), abs=1e-6)


def test_flat_foot_touches_the_box_corners():
    (x_p1, z_p1), (x_p2, z_p2) = control_points(FIRST_LEG, 0.0, 0.0)
    assert x_p1 + D_AT == pytest.approx(FIRST_LEG.x_near, abs=1e-15)
    assert z_p1 == FIRST_LEG.top
    assert x_p2 - D_AH == pytest.approx(FIRST_LEG.x_far, abs=1e-15)
    assert z_p2 == FIRST_LEG.top


@given(
    omega1=st.floats(np.radians(-30.0), np.radians(45.0)),
    omega2=st.floats(np.radians(-30.0), np.radians(45.0)),
)
def test_rotated_foot_keeps_toe_on_o2_and_heel_on_o3(omega1, omega2):
    (x_p1, z_p1), (x_p2, z_p2) = control_points(FIRST_LEG, omega1, omega2)
    toe = (x_p1 + D_AT * np.cos(omega1), z_p1 + D_AT * np.sin(omega1))
    heel = (x_p2 - D_AH * np.cos(omega2), z_p2 - D_AH * np.sin(omega2))
    assert toe == pytest.approx((FIRST_LEG.x_near, FIRST_LEG.top), abs=1e-12)
    assert heel == pytest.approx((FIRST_LEG.x_far, FIRST_LEG.top), abs=1e-12)


SWING_SPEED = st.one_of(st.just(0.0), st.floats(1e-6, 2.0))
"""m/s: at rest, or a speed a swing can have (not a subnormal number whose thirds round)."""


@given(v_start=SWING_SPEED, v_end=SWING_SPEED, n=st.integers(2, 30),
       sign=st.sampled_from([1.0, -1.0]))
def test_speed_weights_sum_to_one_and_are_linear(v_start, v_end, n, sign):
    if v_start == 0.0 and v_end == 0.0:
        return
    weights = speed_weights(sign * v_start, sign * v_end, n)
    assert weights.shape == (n,)
    assert weights.sum() == pytest.approx(1.0, abs=1e-12)
    assert np.all(weights >= 0.0)
    np.testing.assert_allclose(np.diff(weights, 2), 0.0, atol=1e-12)
    # the linear profile runs from V_d(0) = v_s to V_d(n) = v_e, so V_w(n) : V_w(1) is
    # v_e : (v_s + (v_e - v_s) / n)
    assert weights[-1] * (v_start + (v_end - v_start) / n) == pytest.approx(
        weights[0] * v_end, abs=1e-12
    )


@pytest.mark.parametrize(
    "v_start, v_end, n", [(1.0, -1.0, 4), (0.0, 0.0, 3), (-0.5, 0.0, 1), (1.0, 1.0, 0)]
)
def test_speed_weights_refuse_speeds_changing_sign_or_vanishing(v_start, v_end, n):
    with pytest.raises(StepoverError):
        speed_weights(v_start, v_end, n)


def test_speed_spaced_values_steps_follow_the_speed_profile():
    z_start, z_end, v_start, v_end, n = 0.197, 0.0, -0.42, -0.06, 7
    values = speed_spaced_values(z_start, z_end, v_start, v_end, n)
    v_d = (v_end - v_start) * np.arange(1, n + 1) / n + v_start  # eq. (8a)
    steps = np.abs(np.diff(np.concatenate(([z_start], values))))
    np.testing.assert_allclose(steps / v_d, steps[0] / v_d[0], rtol=1e-12)
    assert steps.sum() == pytest.approx(abs(z_end - z_start), abs=1e-15)
    assert values[-1] == z_end
    assert np.all(np.diff(values) < 0.0)


@given(
    z_start=st.floats(-1.0, 1.0),
    z_end=st.floats(-1.0, 1.0),
    v_start=st.floats(0.0, 2.0),
    v_end=st.floats(0.01, 2.0),
    n=st.integers(1, 20),
)
def test_speed_spaced_values_are_monotone_and_end_exactly(z_start, z_end, v_start, v_end, n):
    values = speed_spaced_values(z_start, z_end, v_start, v_end, n)
    assert values[-1] == z_end
    steps = np.diff(np.concatenate(([z_start], values))) * np.sign(z_end - z_start)
    assert np.all(steps >= -1e-15)


def test_touchdown_speeds_are_eq9():
    assert touchdown_speeds(0.2, 1.0, 1.5) == pytest.approx((-0.4, 0.0))


def test_touchdown_points_shrink_linearly_to_the_ground():
    """Eq. (8) with eq. (9)'s speeds: height steps decrease linearly and end at zero."""
    values = speed_spaced_values(0.2, 0.0, *touchdown_speeds(0.2, 1.0, 1.5), 5)
    steps = -np.diff(np.concatenate(([0.2], values)))
    np.testing.assert_allclose(steps, 0.2 * np.array([4, 3, 2, 1, 0]) / 10, atol=1e-15)


def test_step_over_timing_and_control_points_are_knots():
    knots = first_leg_knots()
    (x_p1, z_p1), (x_p2, z_p2) = control_points(FIRST_LEG, OMEGA1, OMEGA2)
    t1, tc, t2 = SWING * np.array([2.0, 5.7, 6.7]) / 9.7
    for time, x, z, pitch in ((t1, x_p1, z_p1, -OMEGA1), (t2, x_p2, z_p2, -OMEGA2)):
        k = np.flatnonzero(np.isclose(knots.times, time, atol=1e-12))
        assert k.size == 1
        assert (knots.x[k[0]], knots.z[k[0]]) == pytest.approx((x, z), abs=1e-12)
        assert knots.pitch[k[0]] == pytest.approx(pitch, abs=1e-12)
    cap = np.flatnonzero(np.isclose(knots.times, tc, atol=1e-12))
    assert knots.z[cap] == pytest.approx(CAP)
    assert knots.z.max() == pytest.approx(CAP)
    assert (knots.x[-1], knots.y[-1], knots.z[-1]) == pytest.approx((X_ADS, LATERAL, 0.0))
    assert np.all(np.abs(np.diff(knots.z)) > 1e-9), "two equal height knots in a row"


def test_extra_height_knots_rise_slowing_and_fall_speeding():
    knots = first_leg_knots(n_cap=6)
    t1, tc, t2 = SWING * np.array([2.0, 5.7, 6.7]) / 9.7
    rise = (knots.times >= t1 - 1e-12) & (knots.times <= tc + 1e-12)
    fall = (knots.times >= tc - 1e-12) & (knots.times <= t2 + 1e-12)
    rise_rate = np.diff(knots.z[rise]) / np.diff(knots.times[rise])
    fall_rate = np.diff(knots.z[fall]) / np.diff(knots.times[fall])
    assert np.all(rise_rate > 0.0) and np.all(np.diff(rise_rate) < 0.0)
    assert np.all(fall_rate < 0.0) and np.all(np.diff(fall_rate) < 0.0)


@pytest.mark.parametrize(
    "knots",
    [
        first_leg_knots(),
        first_leg_knots(n_touchdown=9, n_cap=2, yaw_start=0.1, yaw_end=-0.2),
        normal_step_knots(0.0, 0.78, (-0.1, 0.095), (0.13, 0.12), 0.05, 0.0, 0.3),
    ],
    ids=["step-over", "step-over, more points", "normal step"],
)
def test_splines_pass_through_knots_and_start_and_stop_at_rest(knots):
    trajectory = swing_trajectory(knots)
    positions, pitch, yaw = trajectory.evaluate(knots.times)
    np.testing.assert_allclose(positions, np.column_stack((knots.x, knots.y, knots.z)), atol=1e-12)
    np.testing.assert_allclose(pitch, knots.pitch, atol=1e-12)
    np.testing.assert_allclose(yaw, knots.yaw, atol=1e-12)
    ends = knots.times[[0, -1]]
    np.testing.assert_allclose(trajectory.position(ends, 1), 0.0, atol=1e-12)
    np.testing.assert_allclose(trajectory.pitch(ends, 1), 0.0, atol=1e-12)
    np.testing.assert_allclose(trajectory.yaw(ends, 1), 0.0, atol=1e-12)


def test_extra_points_keep_pitch_on_7c_and_x_through_its_control_points():
    """Pitch knots at the extra times lie on the plain (7c) spline; x passes through the
    (7a) data, and on the descent it neither overshoots the foothold nor moves backwards."""
    knots = first_leg_knots()
    (x_p1, _), (x_p2, _) = control_points(FIRST_LEG, OMEGA1, OMEGA2)
    t1, tc, t2 = SWING * np.array([2.0, 5.7, 6.7]) / 9.7
    plain_pitch = CubicSpline([0, t1, t2, SWING], [0, -OMEGA1, -OMEGA2, 0], bc_type="clamped")
    trajectory = swing_trajectory(knots)
    positions, pitch, _ = trajectory.evaluate(SAMPLES)
    np.testing.assert_allclose(pitch, plain_pitch(SAMPLES), atol=1e-12)
    at = trajectory.evaluate(np.array([0.0, t1, t2, SWING]))[0][:, 0]
    np.testing.assert_allclose(at, [0.0, x_p1, x_p2, X_ADS], atol=1e-12)
    descent = positions[SAMPLES >= t2, 0]
    assert descent.max() <= X_ADS + 1e-4
    assert np.diff(descent).min() >= -1e-4


@pytest.mark.parametrize("leg", LEGS, ids=list(LEGS))
@pytest.mark.parametrize("omegas_deg", [(20.0, 10.0), (0.0, 0.0), (30.0, 20.0)])
def test_step_over_swing_clears_the_safety_box(leg, omegas_deg):
    geometry, start, end = LEGS[leg]
    leg_settings = LegSwingSettings(HRP2_TIME_FACTORS, *np.radians(omegas_deg))
    knots = step_over_knots(0.0, SWING, start, end, geometry, leg_settings, swing_height_cap=CAP,
                            n_touchdown=N_TOUCHDOWN, n_cap=N_CAP, heel_on_far_face=True)
    positions, pitch, _ = swing_trajectory(knots).evaluate(SAMPLES)
    x, z = sole_points(positions, pitch, geometry)
    # The clamped spline through the descent knots ripples by a fraction of a millimetre where
    # the approach meets the descent; a foot that enters the box does so by centimetres.
    ripple = 5e-4
    inside = ((x > geometry.x_near + ripple) & (x < geometry.x_far - ripple)
              & (z < geometry.top - ripple))
    assert not inside.any(), f"sole inside the box at t = {SAMPLES[inside.any(axis=1)]}"
    assert positions[:, 2].min() >= -1e-9


@pytest.mark.parametrize("n_touchdown", [4, 5, 6, 8, 12])
def test_swing_stays_above_ground_and_lands_descending(n_touchdown):
    knots = first_leg_knots(n_touchdown=n_touchdown)
    trajectory = swing_trajectory(knots)
    positions, _, _ = trajectory.evaluate(SAMPLES)
    assert positions[:, 2].min() >= -1e-9
    t2 = SWING * 6.7 / 9.7
    landing = positions[SAMPLES >= t2, 2]
    assert np.all(np.diff(landing) <= 1e-12)
    assert trajectory.position(SWING, 1)[2] == pytest.approx(0.0, abs=1e-12)


def test_touchdown_points_soften_the_landing():
    """Eq. (8)-(9) points lower the vertical acceleration at touch-down (the paper's aim)."""
    (_, z_p1), (_, z_p2) = control_points(FIRST_LEG, OMEGA1, OMEGA2)
    t1, tc, t2 = SWING * np.array([2.0, 5.7, 6.7]) / 9.7
    plain = CubicSpline([0.0, t1, tc, t2, SWING], [0.0, z_p1, CAP, z_p2, 0.0], bc_type="clamped")
    shaped = swing_trajectory(first_leg_knots()).position(SWING, 2)[2]
    assert abs(shaped) < 0.2 * abs(plain(SWING, 2))


@pytest.mark.parametrize(
    "knots",
    [
        first_leg_knots(yaw_start=0.3, yaw_end=-0.1),
        step_over_knots(
            0.0,
            SWING,
            (0.0, 0.1),
            (X_ADS, 0.25),
            FIRST_LEG,
            LEADING,
            swing_height_cap=CAP,
            n_touchdown=N_TOUCHDOWN,
            n_cap=N_CAP,
            yaw_start=-0.2,
            yaw_end=0.4,
        ),
        normal_step_knots(0.0, 0.78, (0.0, 0.3), (0.23, 0.2), 0.05, 0.2, -0.25),
    ],
    ids=["step-over, constant y", "step-over, y and yaw change", "normal step"],
)
def test_lateral_position_and_yaw_are_monotone(knots):
    positions, _, yaw = swing_trajectory(knots).evaluate(SAMPLES)
    for values, start, end in (
        (positions[:, 1], knots.y[0], knots.y[-1]),
        (yaw, knots.yaw[0], knots.yaw[-1]),
    ):
        steps = np.diff(values) * (1.0 if end >= start else -1.0)
        assert np.all(steps >= -1e-12)
        assert values[-1] == pytest.approx(end, abs=1e-12)


def test_normal_step_rises_to_its_height_half_way():
    knots = normal_step_knots(0.0, 0.78, (-0.115, 0.095), (0.115, 0.095), 0.05)
    trajectory = swing_trajectory(knots)
    positions, pitch, _ = trajectory.evaluate(np.array([0.39]))
    assert positions[0] == pytest.approx((0.0, 0.095, 0.05), abs=1e-12)
    times = np.arange(0.0, 0.78, 1e-3)
    positions, pitch, _ = trajectory.evaluate(times)
    assert np.all(np.diff(positions[:, 0]) >= 0.0)
    assert positions[:, 2].min() >= -1e-12
    assert positions[:, 2].max() == pytest.approx(0.05, abs=1e-6)
    np.testing.assert_array_equal(pitch, 0.0)


def test_outside_the_swing_the_foot_rests_at_its_ends():
    knots = first_leg_knots()
    trajectory = swing_trajectory(knots)
    positions, pitch, yaw = trajectory.evaluate(np.array([-1.0, -1e-3, SWING + 1e-3, 9.0]))
    np.testing.assert_allclose(positions[:2], [[0.0, LATERAL, 0.0]] * 2, atol=1e-15)
    np.testing.assert_allclose(positions[2:], [[X_ADS, LATERAL, 0.0]] * 2, atol=1e-15)
    np.testing.assert_allclose(pitch, 0.0, atol=1e-15)
    # At rest: the pose does not change over a millisecond before lift-off or after landing.
    for t in (-1.0, SWING + 1e-3):
        before, after = trajectory.evaluate(np.array([t, t + 1e-3]))[:2]
        np.testing.assert_array_equal(np.diff(before, axis=0), 0.0)
        np.testing.assert_array_equal(np.diff(after), 0.0)


def test_cap_below_the_control_points_is_refused():
    _, (_, z_p2) = control_points(FIRST_LEG, OMEGA1, OMEGA2)
    with pytest.raises(ValueError, match="swing_height_cap"):
        first_leg_knots(swing_height_cap=z_p2 - 1e-3)


def test_too_few_touchdown_points_are_refused():
    with pytest.raises(ValueError, match="n_touchdown"):
        first_leg_knots(n_touchdown=3)


def test_plain_7a_spline_overshoots_the_foothold_that_the_heel_mode_avoids():
    """Why the descent follows the foot's rotation: (7a) alone passes the touch-down point."""
    plain = swing_trajectory(first_leg_knots(heel_on_far_face=False)).evaluate(SAMPLES)[0]
    heel = swing_trajectory(first_leg_knots()).evaluate(SAMPLES)[0]
    assert plain[:, 0].max() > X_ADS + 0.01
    assert heel[:, 0].max() <= X_ADS + 1e-4


def test_the_swing_splines_each_column_as_if_alone():
    """One spline of (x, y, z, pitch, yaw) over the knot times: each column is the clamped
    spline through its own knots, as splining it alone gives, derivatives included."""
    knots = first_leg_knots()
    trajectory = swing_trajectory(knots)
    for values, got in ((np.column_stack([knots.x, knots.y, knots.z]), trajectory.position),
                        (knots.pitch, trajectory.pitch), (knots.yaw, trajectory.yaw)):
        alone = CubicSpline(knots.times, values, bc_type="clamped")
        for nu in (0, 1, 2):
            np.testing.assert_allclose(got(SAMPLES, nu), alone(SAMPLES, nu), rtol=0,
                                       atol=1e-12)


TRAILING_LIFT = LegSwingSettings((3.5, 2.0, 1.2, 3.0), np.radians(-20.0), 0.0,
                                 (0.3, 0.06, 0.54))
"""A second leg with the paper profile's lift point: 6 cm behind its lift-off, 0.54 Z_P1 high,
at 0.3 of [t0, t1]."""


def second_leg_knots(leg):
    geometry, start, end = LEGS["second leg"]
    return step_over_knots(0.0, SWING, start, end, geometry, leg, swing_height_cap=CAP,
                           n_touchdown=N_TOUCHDOWN, n_cap=N_CAP, heel_on_far_face=True)


def test_the_lift_point_is_a_knot_the_foot_rises_behind_its_lift_off_through():
    """The foot passes through the lift point at its time, behind where it left the ground,
    then on through P1, the cap and P2 as without it; it only ever goes back on [t0, t1]."""
    geometry, start, _ = LEGS["second leg"]
    with_lift, without = second_leg_knots(TRAILING_LIFT), second_leg_knots(
        dataclasses.replace(TRAILING_LIFT, lift=(0.3, 0.06, 0.0)))
    t1 = SWING * 3.5 / 9.7
    (x_p1, z_p1), (x_p2, z_p2) = control_points(geometry, TRAILING_LIFT.omega1,
                                                TRAILING_LIFT.omega2)
    swing = swing_trajectory(with_lift)
    lift = swing.position(0.3 * t1)
    assert lift[[0, 2]] == pytest.approx((start[0] - 0.06, 0.54 * z_p1), abs=1e-12)
    assert swing.position(t1)[[0, 2]] == pytest.approx((x_p1, z_p1), abs=1e-12)
    assert set(without.times) < set(with_lift.times)
    assert len(with_lift.times) == len(without.times) + 1
    for name in ("z", "pitch"):
        np.testing.assert_allclose(getattr(with_lift, name)[with_lift.times >= t1],
                                   getattr(without, name)[without.times >= t1], atol=1e-12)
    positions = swing.position(SAMPLES)
    assert np.diff(positions[SAMPLES >= t1, 0]).min() >= -1e-4
    assert start[0] - 0.07 < positions[:, 0].min() < start[0] - 0.06 + 1e-12
    assert positions[:, 2].min() >= -1e-9


def test_a_lift_point_at_the_ends_of_its_interval_is_refused():
    for fraction in (0.0, 1.0):
        with pytest.raises(StepoverError, match="lift"):
            second_leg_knots(dataclasses.replace(TRAILING_LIFT, lift=(fraction, 0.06, 0.54)))
