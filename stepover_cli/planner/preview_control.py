"""Two-stage preview control of the ZMP on the cart-table model (paper section II, Fig. 1).

The pattern generator of the paper is Kajita's preview control of the ZMP (Kajita et al.,
ICRA 2003, the paper's ref. [9]). Per horizontal axis of the world frame, the CoM of the
cart-table model moves at the constant height z_c and its ZMP is, eq. (1a)-(1b),

    p = c - z_c / g * c''.

With the jerk u as input and sampling period T the model is discrete and exact
(piecewise-constant jerk):

    X_{k+1} = A X_k + B u_k,   X_k = (c, c', c'')_k,   p_k = C X_k,
    A = [[1, T, T^2/2], [0, 1, T], [0, 0, 1]],  B = (T^3/6, T^2/2, T),  C = (1, 0, -z_c/g).

The gains minimise sum Qe e_k^2 + R (u_k - u_{k-1})^2 with e_k = p_k - p_ref,k on the
incremental (error, state-increment) system of Katayama et al. as used by Kajita, and give
the control law

    u_k = -G_i sum_{i<=k} e_i - G_x X_k - sum_{j=1..NL} G_p(j) p_ref,k+j.

Stage 1 of Fig. 1 tracks the ZMP reference and gives the CoM; stage 2 tracks the error
between the multibody ZMP and the reference with the same model and its CoM deviation is
subtracted from the stage-1 CoM (:func:`correct`).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import scipy.linalg
from numpy.lib.stride_tricks import sliding_window_view

from ..constants import GRAVITY
from ..errors import InputError

SETTINGS = "the profile"
"""The source named by an InputError on a preview setting."""

@dataclass(frozen=True, eq=False)
class PreviewGains:
    """Cart-table model and preview-control gains of one sampling period (read-only arrays).

    Attributes:
        com_height: z_c, m, constant CoM height above the ground.
        dt: T, s, sampling period.
        preview_time: s, length of the preview window.
        q_error: Qe, weight on the ZMP tracking error (m^-2).
        r_input: R, weight on the jerk increment (s^6 m^-2).
        A: (3, 3) state matrix of the cart-table model.
        B: (3,) input vector (jerk to state).
        C: (3,) output vector (state to ZMP), eq. (1).
        integral_gain: G_i, s^-3 (jerk per metre of accumulated ZMP error).
        state_gain: G_x, (3,), on (c, c', c''), (s^-3, s^-2, s^-1).
        preview_gains: G_p(j), j = 1..NL, (NL,), s^-3, on the future ZMP reference.
    """

    com_height: float
    dt: float
    preview_time: float
    q_error: float
    r_input: float
    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    integral_gain: float
    state_gain: np.ndarray
    preview_gains: np.ndarray

    @property
    def preview_steps(self) -> int:
        """NL, the number of future ZMP reference samples in the preview window."""
        return self.preview_gains.shape[0]


@dataclass(frozen=True, eq=False)
class PreviewResult:
    """Cart-table trajectory sampled at t_k = k T, world frame, one column per axis (x, y)
    ((N,) arrays when one axis was tracked).

    Attributes:
        com: (N, 2) CoM position c, m.
        com_velocity: (N, 2) c', m/s.
        com_acceleration: (N, 2) c'', m/s^2.
        zmp: (N, 2) cart-table ZMP C X_k = c - z_c/g c'', m, eq. (1).
    """

    com: np.ndarray
    com_velocity: np.ndarray
    com_acceleration: np.ndarray
    zmp: np.ndarray


def cart_table_model(com_height: float, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(A, B, C) of the discrete cart-table model, jerk input, eq. (1) sampled at dt."""
    A = np.array([[1.0, dt, dt**2 / 2.0], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    B = np.array([dt**3 / 6.0, dt**2 / 2.0, dt])
    C = np.array([1.0, 0.0, -com_height / GRAVITY])
    return A, B, C


def augmented_system(A: np.ndarray, B: np.ndarray, C: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(A~, B~) of the incremental system with state (e_k, X_k - X_{k-1}) (Katayama et al.).

    A~ = [[1, C A], [0, A]], B~ = (C B, B); the ZMP error is its first state.
    """
    A_aug = np.block([[np.ones((1, 1)), (C @ A)[None, :]], [np.zeros((3, 1)), A]])
    B_aug = np.concatenate([[C @ B], B])
    return A_aug, B_aug


def _matrix_powers(M: np.ndarray, count: int) -> np.ndarray:
    """M^j for j = 0..count-1, (count, n, n), built by doubling."""
    powers = np.eye(M.shape[0])[None]
    while powers.shape[0] < count:
        powers = np.concatenate([powers, powers @ (powers[-1] @ M)])
    return powers[:count]


@lru_cache(maxsize=32)
def _cached_gains(
    com_height: float, dt: float, preview_time: float, q_error: float, r_input: float
) -> PreviewGains:
    A, B, C = cart_table_model(com_height, dt)
    A_aug, B_aug = augmented_system(A, B, C)
    Q_aug = np.zeros((4, 4))
    Q_aug[0, 0] = q_error
    P = scipy.linalg.solve_discrete_are(A_aug, B_aug[:, None], Q_aug, np.array([[r_input]]))
    inv_gain = 1.0 / (r_input + B_aug @ P @ B_aug)
    K = inv_gain * (B_aug @ P @ A_aug)
    closed_loop = A_aug - np.outer(B_aug, K)
    steps = round(preview_time / dt)
    preview = -inv_gain * (_matrix_powers(closed_loop.T, steps) @ P[:, 0] @ B_aug)
    arrays = (A, B, C, K[1:], preview)
    for array in arrays:
        array.setflags(write=False)
    return PreviewGains(
        com_height=com_height,
        dt=dt,
        preview_time=preview_time,
        q_error=q_error,
        r_input=r_input,
        A=A,
        B=B,
        C=C,
        integral_gain=float(K[0]),
        state_gain=K[1:],
        preview_gains=preview,
    )


def preview_gains(
    com_height: float,
    dt: float,
    preview_time: float,
    q_error: float,
    r_input: float,
) -> PreviewGains:
    """Preview-control gains of Kajita 2003 for the cart-table model (paper section II).

    P solves the discrete algebraic Riccati equation of the incremental system
    (A~, B~, Q~ = diag(Qe, 0, 0, 0), R); with lambda = 1 / (R + B~' P B~),

        [G_i, G_x] = lambda B~' P A~,
        G_p(j) = -lambda B~' (A~c')^(j-1) P I~,   A~c = A~ - B~ [G_i, G_x],  I~ = (1, 0, 0, 0),

    for j = 1..NL, NL = round(preview_time / dt); G_p(1) = -G_i. Kajita's and the HRP-2
    pattern generator's weights are Qe = 1 and R = 1e-6 (z_c = 0.814 m, T = 0.005 s, 1.6 s
    preview). Results are cached per argument set. InputError names the preview setting
    that is out of range.
    """
    values = {"com_height": com_height, "dt": dt, "q_error": q_error, "r_input": r_input}
    for name, value in values.items():
        if not value > 0.0:
            raise InputError(SETTINGS, f"preview.{name}", "a positive number", value)
    if round(preview_time / dt) < 1:
        raise InputError(SETTINGS, "preview.preview_time", f"at least one period ({dt} s)",
                         preview_time)
    return _cached_gains(
        float(com_height), float(dt), float(preview_time), float(q_error), float(r_input)
    )


def _preview_feedforward(gains: PreviewGains, zmp_ref: np.ndarray) -> np.ndarray:
    """sum_{j=1..NL} G_p(j) p_ref,k+j for every k, (N, 2); the reference holds its last value."""
    steps = gains.preview_steps
    held = np.concatenate([zmp_ref[1:], np.repeat(zmp_ref[-1:], steps, axis=0)])
    windows = sliding_window_view(held, steps, axis=0)[: zmp_ref.shape[0]]
    return windows @ gains.preview_gains


def track(
    gains: PreviewGains, zmp_ref: np.ndarray, initial_state: np.ndarray | None = None
) -> PreviewResult:
    """Cart-table CoM whose ZMP tracks zmp_ref under Kajita's preview control (section II).

    Args:
        gains: from :func:`preview_gains`.
        zmp_ref: (N, 2) reference ZMP (x, y), m, world frame, at t_k = k T; or (N,), one axis
            (the result then has (N,) arrays). Beyond the end it is held at its last value.
        initial_state: (3, 2) or (3,) (c, c', c'') at t_0; default: at rest above zmp_ref[0].

    The law u_k = -G_i sum_{i<=k} (C X_i - p_ref,i) - G_x X_k - sum_j G_p(j) p_ref,k+j drives
    X_{k+1} = A X_k + B u_k, both axes at once. It runs in the frame centred at zmp_ref[0]:
    the error sum then starts as that of a robot standing in equilibrium over zmp_ref[0],
    and the CoM does not depend on where the world origin is (with a finite preview
    G_x,c + sum_j G_p(j) != 0, so in absolute coordinates a robot at rest away from the origin
    would get a jerk). The reference should stay at zmp_ref[0] for the first preview window:
    what the controller sees of the future at t_0 it reacts to at once.
    """
    shape = np.shape(zmp_ref)
    ref = np.asarray(zmp_ref, dtype=float).reshape(shape[0], -1)
    origin = ref[0]
    if initial_state is None:
        state0 = np.zeros((3, ref.shape[1]))
    else:
        state0 = np.asarray(initial_state, dtype=float).reshape(3, ref.shape[1]).copy()
        state0[0] -= origin
    relative_ref = ref - origin
    feedforward = _preview_feedforward(gains, relative_ref)
    states = _closed_loop_states(gains, relative_ref, feedforward, state0)
    states[:, 0] += origin
    zmp = np.tensordot(states, gains.C, axes=([1], [0]))
    return PreviewResult(
        com=states[:, 0].reshape(shape),
        com_velocity=states[:, 1].reshape(shape),
        com_acceleration=states[:, 2].reshape(shape),
        zmp=zmp.reshape(shape),
    )


def _closed_loop_states(
    gains: PreviewGains, ref: np.ndarray, feedforward: np.ndarray, state0: np.ndarray
) -> np.ndarray:
    """States X_k, (N, 3, axes), of the closed loop in (s_{k-1}, X_k), s the error sum.

    With s_k = s_{k-1} + C X_k - p_ref,k the law is u_k = -G_i s_{k-1} - (G_i C + G_x) X_k
    + G_i p_ref,k - f_k, f_k the preview feedforward, so z_{k+1} = M z_k + d_k with d_k
    computed for the whole series beforehand.
    """
    A, B, C, g_i = gains.A, gains.B, gains.C, gains.integral_gain
    M = np.zeros((4, 4))
    M[0, 0] = 1.0
    M[0, 1:] = C
    M[1:, 0] = -g_i * B
    M[1:, 1:] = A - np.outer(B, g_i * C + gains.state_gain)
    drive = np.empty((ref.shape[0], 4, ref.shape[1]))
    drive[:, 0] = -ref
    drive[:, 1:] = B[None, :, None] * (g_i * ref - feedforward)[:, None, :]
    z0 = np.vstack([np.zeros((1, ref.shape[1])), state0])
    return _lifted_simulation(M, drive, z0)[:, 1:]


def _lifted_simulation(
    M: np.ndarray, drive: np.ndarray, z0: np.ndarray, block: int = 32
) -> np.ndarray:
    """z_0..z_{N-1} of z_{k+1} = M z_k + d_k, drive (N, n, axes), z0 (n, axes).

    The system is lifted over blocks of m samples: z_{bm+i} = M^i z_{bm} + y_{b,i} with the
    forced response y_{b,i} = sum_{l<i} M^(i-1-l) d_{bm+l} computed for all blocks at once
    (one block-Toeplitz matrix product); only the N/m block starts
    z_{(b+1)m} = M^m z_{bm} + y_{b,m} are a loop.
    """
    count, n, axes = drive.shape
    blocks = -(-count // block)
    padded = np.zeros((blocks, block, n, axes))
    padded.reshape(-1, n, axes)[:count] = drive
    powers = _matrix_powers(M, block + 1)
    lag = np.arange(block + 1)[:, None] - 1 - np.arange(block)[None, :]
    toeplitz = np.where((lag >= 0)[..., None, None], powers[np.maximum(lag, 0)], 0.0)
    toeplitz = toeplitz.transpose(0, 2, 1, 3).reshape((block + 1) * n, block * n)
    inputs = padded.transpose(1, 2, 0, 3).reshape(block * n, blocks * axes)
    forced = (toeplitz @ inputs).reshape(block + 1, n, blocks, axes).transpose(2, 0, 1, 3)
    starts = np.empty((blocks, n, axes))
    z = z0
    for b in range(blocks):
        starts[b] = z
        z = powers[block] @ z + forced[b, block]
    states = powers[None, :block] @ starts[:, None] + forced[:, :block]
    return states.reshape(blocks * block, n, axes)[:count]


def correct(gains: PreviewGains, com_stage1: PreviewResult, zmp_error: np.ndarray) -> PreviewResult:
    """Second preview stage of Fig. 1 (section II): CoM corrected for the multibody ZMP error.

    zmp_error = ZMP_multibody - ZMP_ref, (N, 2), m, world frame, sampled like com_stage1. The
    same cart-table preview control tracks it from rest at zero, giving (dCoM, dCoM', dCoM'');
    the result is the stage-1 trajectory minus these, and its zmp is the cart-table ZMP of
    the corrected CoM.
    """
    error = np.asarray(zmp_error, dtype=float)
    delta = track(gains, error, initial_state=np.zeros((3,) + error.shape[1:]))
    return PreviewResult(
        com=com_stage1.com - delta.com,
        com_velocity=com_stage1.com_velocity - delta.com_velocity,
        com_acceleration=com_stage1.com_acceleration - delta.com_acceleration,
        zmp=com_stage1.zmp - delta.zmp,
    )


def format_gains_ini(gains: PreviewGains) -> str:
    """The gains in the layout of jrl-walkgen's ``PreviewControlParameters.ini``.

    jrl-walkgen's ``PreviewControl::ReadPrecomputedFile`` (src/PreviewControl/
    PreviewControl.cpp) reads, whitespace-separated: z_c, T, the preview time, Kx (3 values),
    Ks, then F(i) for i = 0..NL-1, NL = (int)(preview time / T); and
    ``OneIterationOfPreview`` applies them as

        u_k = -Kx X_k + Ks sum (p_ref - p) + sum_{i=0..NL-1} F(i) ZMPPositions[lindex + i],

    lindex being the sample after X_k (its error sum adds p_ref[lindex] - C X_{k+1}). In
    this module's convention that is Kx = G_x, Ks = G_i and F(i) = -G_p(i+1) (hence
    F(0) = Ks), which is what is written: all positive for HRP-2, Kx = (72719, 21550,
    177.01), Ks = 618.7, as in the file shipped with jrl-walkgen (src/data/). One value a
    line (the reader skips any whitespace), each the shortest decimal that reads back to the
    same double; the C++ reader keeps the gains as float, and counts NL by truncation, so
    the preview time should be a multiple of T.
    """
    values = np.concatenate(
        [
            [gains.com_height, gains.dt, gains.preview_time],
            gains.state_gain,
            [gains.integral_gain],
            -gains.preview_gains,
        ]
    )
    return "".join(f"{float(value)!r}\n" for value in values)
