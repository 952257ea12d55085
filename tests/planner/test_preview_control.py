"""Preview control of the ZMP (Kajita 2003) on the cart-table model, paper section II."""

import numpy as np
import pytest

from stepover_cli.planner.preview_control import (
    GRAVITY,
    PreviewResult,
    correct,
    format_gains_ini,
    preview_gains,
    track,
)

COM_HEIGHT = 0.814  # m, HRP-2 (shared reference figures)
DT = 0.005  # s
PREVIEW_TIME = 1.6  # s
Q_ERROR, R_INPUT = 1.0, 1e-6  # Kajita's weights, those of HRP-2's generator


@pytest.fixture(scope="module")
def gains():
    return preview_gains(COM_HEIGHT, DT, PREVIEW_TIME, Q_ERROR, R_INPUT)


def _model(com_height, dt):
    A = np.array([[1.0, dt, dt**2 / 2], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    B = np.array([[dt**3 / 6], [dt**2 / 2], [dt]])
    C = np.array([[1.0, 0.0, -com_height / 9.81]])
    return A, B, C


def _incremental(com_height, dt):
    """Katayama's (e, dX) system written out from the model, not taken from the module."""
    A, B, C = _model(com_height, dt)
    A_aug = np.zeros((4, 4))
    A_aug[0, 0] = 1.0
    A_aug[0, 1:] = (C @ A)[0]
    A_aug[1:, 1:] = A
    B_aug = np.vstack([C @ B, B])
    return A_aug, B_aug


def _riccati_by_iteration(A, B, Q, R):
    """Fixed point of the Riccati difference equation, iterated from P = Q in the Joseph
    form P <- (A - B K)' P (A - B K) + K' R K + Q, K = (R + B' P B)^-1 B' P A."""
    P = Q.copy()
    for _ in range(20_000):
        K = (B.T @ P @ A) / (R + (B.T @ P @ B)[0, 0])
        closed_loop = A - B @ K
        P_next = closed_loop.T @ P @ closed_loop + R * K.T @ K + Q
        P_next = (P_next + P_next.T) / 2
        if np.max(np.abs(P_next - P)) <= 1e-14 * np.max(np.abs(P_next)):
            return P_next
        P = P_next
    raise AssertionError("Riccati difference equation did not converge")


def _walking_reference(standing_time=1.8):
    """ZMP under alternating footholds (+-0.095 m in y, 0.2 m steps in x), 0.8 s per step,
    0.02 s linear transitions, after a standing phase longer than the preview window."""
    footholds = [(0.0, 0.0)] + [(0.2 * k, 0.095 * (-1) ** k) for k in range(1, 9)] + [(1.6, 0.0)]
    footholds = np.array(footholds)
    switches = standing_time + 0.8 * np.arange(len(footholds) - 1)
    t = np.arange(round((switches[-1] + 2.0) / DT)) * DT
    knots = np.concatenate([[0.0], np.column_stack([switches, switches + 0.02]).ravel()])
    values = np.concatenate(
        [footholds[:1], np.stack([footholds[:-1], footholds[1:]], axis=1).reshape(-1, 2)]
    )
    ref = np.column_stack([np.interp(t, knots, values[:, axis]) for axis in range(2)])
    return t, ref, switches


def test_model_matrices_are_the_cart_table(gains):
    A, B, C = _model(COM_HEIGHT, DT)
    np.testing.assert_allclose(gains.A, A, rtol=0, atol=1e-15)
    np.testing.assert_allclose(gains.B, B[:, 0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(gains.C, C[0], rtol=0, atol=1e-15)
    assert gains.preview_steps == 320


def test_gains_equal_the_riccati_difference_iteration(gains):
    A_aug, B_aug = _incremental(COM_HEIGHT, DT)
    Q = np.diag([1.0, 0.0, 0.0, 0.0])
    R = 1e-6
    P = _riccati_by_iteration(A_aug, B_aug, Q, R)
    scale = 1.0 / (R + (B_aug.T @ P @ B_aug)[0, 0])
    K = scale * (B_aug.T @ P @ A_aug)[0]
    closed_loop = A_aug - B_aug @ K[None, :]
    # Kajita 2003: G_p(1) = -G_i, G_p(j) = scale B~' X(j-1), X(j) = A~c' X(j-1),
    # X(1) = -A~c' P I~.
    preview = [-K[0]]
    X = -closed_loop.T @ P[:, :1]
    for _ in range(1, 320):
        preview.append(scale * (B_aug.T @ X)[0, 0])
        X = closed_loop.T @ X
    np.testing.assert_allclose(gains.integral_gain, K[0], rtol=1e-8)
    np.testing.assert_allclose(gains.state_gain, K[1:], rtol=1e-8)
    np.testing.assert_allclose(gains.preview_gains, preview, rtol=1e-8)


def test_preview_gains_are_the_optimal_feedback_on_a_reference_buffer():
    """With the future reference increments stored in the state (a shift register), the
    plain LQ gain on that buffer is the preview gain: an independent formulation."""
    dt, preview_time = 0.02, 0.4
    steps = round(preview_time / dt)
    A_aug, B_aug = _incremental(COM_HEIGHT, dt)
    n = 4 + steps
    A_ext = np.zeros((n, n))
    A_ext[:4, :4] = A_aug
    A_ext[0, 4] = -1.0  # e_{k+1} = ... - (p_ref,k+1 - p_ref,k)
    A_ext[4:-1, 5:] = np.eye(steps - 1)
    B_ext = np.vstack([B_aug, np.zeros((steps, 1))])
    Q_ext = np.zeros((n, n))
    Q_ext[0, 0] = 1.0
    P = _riccati_by_iteration(A_ext, B_ext, Q_ext, 1e-6)
    K = (B_ext.T @ P @ A_ext)[0] / (1e-6 + (B_ext.T @ P @ B_ext)[0, 0])
    result = preview_gains(COM_HEIGHT, dt, preview_time, Q_ERROR, R_INPUT)
    np.testing.assert_allclose(result.integral_gain, K[0], rtol=1e-8)
    np.testing.assert_allclose(result.state_gain, K[1:4], rtol=1e-8)
    np.testing.assert_allclose(result.preview_gains, K[4:], rtol=1e-8)


def test_gains_match_the_published_hrp2_parameters(gains):
    """jrl-walkgen's src/data/PreviewControlParameters.ini (z_c 0.814, T 0.005, 1.6 s):
    Kx = 72719 21550 177.01, Ks = 618.7, F = 618.7 777.51 952.26 1082.3 ... 5.1163 5.0282
    (five significant digits), F(i) = -G_p(i+1)."""
    np.testing.assert_allclose(gains.state_gain, [72719, 21550, 177.01], rtol=5e-5)
    np.testing.assert_allclose(gains.integral_gain, 618.7, rtol=5e-5)
    np.testing.assert_allclose(-gains.preview_gains[:4], [618.7, 777.51, 952.26, 1082.3], rtol=5e-5)
    np.testing.assert_allclose(-gains.preview_gains[-2:], [5.1163, 5.0282], rtol=5e-5)


def test_closed_loop_is_stable(gains):
    A_aug, B_aug = _incremental(COM_HEIGHT, DT)
    K = np.concatenate([[gains.integral_gain], gains.state_gain])
    radius = np.max(np.abs(np.linalg.eigvals(A_aug - B_aug @ K[None, :])))
    assert radius < 0.99


def test_gains_are_cached_and_read_only(gains):
    assert preview_gains(COM_HEIGHT, DT, PREVIEW_TIME, Q_ERROR, R_INPUT) is gains
    with pytest.raises(ValueError):
        gains.preview_gains[0] = 0.0


def test_step_is_tracked_without_steady_state_error_and_previewed(gains):
    t = np.arange(round(6.0 / DT)) * DT
    ref = np.where(t >= 2.0, 0.1, 0.0)
    result = track(gains, ref)
    assert abs(result.zmp[-1] - 0.1) < 1e-6
    assert abs(result.com[-1] - 0.1) < 1e-6
    assert abs(result.com_velocity[-1]) < 1e-6
    assert abs(result.com_acceleration[-1]) < 1e-5
    before = t < 2.0
    # Preview: the CoM is a third of the way there when the step comes (0.036 m at 1.9 s).
    assert result.com[round(1.9 / DT)] > 0.03
    assert result.com[round(1.0 / DT)] > 0.0
    # To accelerate the CoM forward the ZMP has first to move behind it (c'' = g/z_c (c - p)).
    assert -0.01 < result.zmp[before].min() < 0.0
    assert result.zmp.max() < 0.11


def test_output_satisfies_the_cart_table_equation(gains):
    _, ref, _ = _walking_reference()
    result = track(gains, ref)
    np.testing.assert_allclose(
        result.zmp, result.com - COM_HEIGHT / GRAVITY * result.com_acceleration, atol=1e-12
    )
    # Piecewise-constant jerk: central differences differ from c'' by T/6 (u_k - u_{k-1}) and
    # from c' by T^2/12 (u_k + u_{k-1}).
    jerk = np.max(np.abs(np.diff(result.com_acceleration, axis=0))) / DT
    second = (result.com[2:] - 2 * result.com[1:-1] + result.com[:-2]) / DT**2
    first = (result.com[2:] - result.com[:-2]) / (2 * DT)
    assert np.max(np.abs(second - result.com_acceleration[1:-1])) <= DT / 3 * jerk
    assert np.max(np.abs(first - result.com_velocity[1:-1])) <= DT**2 / 6 * jerk


def test_walking_reference_is_tracked_away_from_transitions(gains):
    t, ref, switches = _walking_reference()
    result = track(gains, ref)
    error = np.max(np.abs(result.zmp - ref), axis=1)
    distance = np.min(np.abs(t[:, None] - (switches[None, :] + 0.01)), axis=1) - 0.01
    near = distance <= 0.05
    # Measured: 1.6 mm away from the transitions, 3.2 cm within them.
    assert error[~near].max() < 0.003
    assert error[near].max() < 0.05
    # Lateral CoM sways between the feet, well inside +-0.095 m.
    sway = result.com[t > 2.5, 1]
    assert 0.01 < sway.max() < 0.095 and -0.095 < sway.min() < -0.01


def test_track_applies_kajitas_law_sample_by_sample(gains):
    """u_k = -G_i sum_{i<=k} (C X_i - p_ref,i) - G_x X_k - sum_j G_p(j) p_ref,k+j, applied
    literally (reference starting at the origin, held at its last value)."""
    _, ref, _ = _walking_reference(standing_time=0.3)
    ref = ref[: round(3.0 / DT)]
    A, B, C = _model(COM_HEIGHT, DT)
    held = np.vstack([ref, np.repeat(ref[-1:], gains.preview_steps, axis=0)])
    X = np.zeros((3, 2))
    error_sum = np.zeros(2)
    com = []
    for k in range(ref.shape[0]):
        com.append(X[0].copy())
        error_sum += (C @ X)[0] - ref[k]
        future = held[k + 1 : k + 1 + gains.preview_steps]
        u = -gains.integral_gain * error_sum - gains.state_gain @ X - gains.preview_gains @ future
        X = A @ X + B @ u[None, :]
    np.testing.assert_allclose(track(gains, ref).com, com, rtol=0, atol=1e-12)


def test_tracking_does_not_depend_on_the_world_origin(gains):
    _, ref, _ = _walking_reference()
    offset = np.array([1.5, -0.7])
    moved = track(gains, ref + offset)
    result = track(gains, ref)
    np.testing.assert_allclose(moved.com, result.com + offset, rtol=0, atol=1e-9)
    np.testing.assert_allclose(moved.com_acceleration, result.com_acceleration, atol=1e-9)


def test_one_axis_equals_the_column_of_two(gains):
    _, ref, _ = _walking_reference()
    both = track(gains, ref)
    single = track(gains, ref[:, 1])
    assert single.com.shape == (ref.shape[0],)
    np.testing.assert_allclose(single.com, both.com[:, 1], rtol=0, atol=1e-12)


def test_initial_state_is_followed_to_the_reference(gains):
    ref = np.zeros((round(4.0 / DT), 2))
    start = np.array([[0.02, -0.01], [0.05, 0.0], [0.0, 0.0]])
    result = track(gains, ref, initial_state=start)
    np.testing.assert_allclose(result.com[0], start[0])
    np.testing.assert_allclose(result.com_velocity[0], start[1])
    assert np.max(np.abs(result.com[-1])) < 1e-4


def test_correct_with_zero_error_is_stage_one(gains):
    _, ref, _ = _walking_reference()
    stage1 = track(gains, ref)
    corrected = correct(gains, stage1, np.zeros_like(ref))
    for field in ("com", "com_velocity", "com_acceleration", "zmp"):
        np.testing.assert_array_equal(getattr(corrected, field), getattr(stage1, field))


def test_correct_with_constant_error_shifts_the_com_back(gains):
    _, ref, _ = _walking_reference()
    stage1 = track(gains, ref)
    error = np.array([0.01, -0.02])
    corrected = correct(gains, stage1, np.broadcast_to(error, ref.shape))
    assert isinstance(corrected, PreviewResult)
    np.testing.assert_allclose(corrected.com[-1], stage1.com[-1] - error, atol=1e-6)
    np.testing.assert_allclose(corrected.zmp[-1] + error, ref[-1], atol=1e-6)
    # The correction starts from rest: the robot's initial state is kept.
    np.testing.assert_allclose(corrected.com[0], stage1.com[0], atol=1e-12)


def test_gains_ini_round_trips_in_jrl_walkgen_order(gains):
    text = format_gains_ini(gains)
    lines = text.splitlines()
    assert len(lines) == 3 + 3 + 1 + gains.preview_steps
    values = [float(line) for line in lines]
    assert values[:3] == [COM_HEIGHT, DT, PREVIEW_TIME]
    assert values[3:6] == list(gains.state_gain)
    assert values[6] == gains.integral_gain
    assert values[7:] == list(-gains.preview_gains)
    # jrl-walkgen applies +Ks sum(p_ref - p) and +F p_ref: all positive, F(0) = Ks.
    assert min(values[3:]) > 0.0
    assert values[7] == pytest.approx(values[6], rel=1e-12)
