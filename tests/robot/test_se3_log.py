"""The batched logarithm of rigid motions and its Jacobian (robot/se3_log.py) against
Pinocchio's exponential, logarithm and Jlog6, and against finite differences: on random
poses, near the identity (where the series take over) and near a half turn."""

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.robot.se3_log import SERIES_BELOW, jlog6, log3, log6, right_jacobian_inverse


def poses(seed: int = 0) -> list[pin.SE3]:
    """Random poses; small motions on both sides of SERIES_BELOW; rotations within 1e-9 to
    1e-2 rad of a half turn."""
    rng = np.random.default_rng(seed)
    out = [pin.SE3.Random() for _ in range(200)]
    for scale in (1e-9, 1e-5, 1e-3, 0.5 * SERIES_BELOW, 2 * SERIES_BELOW, 0.1, 1.0):
        out += [pin.exp6(pin.Motion(rng.normal(size=6) * scale)) for _ in range(30)]
    for gap in np.geomspace(1e-9, 1e-2, 30):
        axis = rng.normal(size=3)
        out.append(pin.exp6(pin.Motion(np.r_[rng.normal(size=3),
                                             axis / np.linalg.norm(axis) * (np.pi - gap)])))
    return out


def arrays(motions: list[pin.SE3]) -> tuple[np.ndarray, np.ndarray]:
    return (np.array([m.rotation for m in motions]), np.array([m.translation for m in motions]))


def test_exp_of_the_log_is_the_pose():
    motions = poses()
    xi = log6(*arrays(motions))
    back = np.array([pin.exp6(pin.Motion(x)).homogeneous for x in xi])
    assert np.abs(back - np.array([m.homogeneous for m in motions])).max() < 1e-14
    assert (np.linalg.norm(xi[:, 3:], axis=1) <= np.pi + 1e-12).all()


def test_log_is_pinocchios():
    motions = poses(1)
    xi = log6(*arrays(motions))
    theirs = np.array([pin.log6(m).vector for m in motions])
    assert np.abs(xi - theirs).max() < 1e-10 * max(1.0, np.abs(theirs).max())


def test_log3_of_a_rotation_about_an_axis_is_that_axis_times_the_angle():
    angles = np.array([0.0, 1e-12, 1e-6, 0.3, 2.0, np.pi - 1e-7])
    axis = np.array([2.0, -1.0, 0.5]) / np.linalg.norm([2.0, -1.0, 0.5])
    rot = np.array([pin.exp3(axis * a) for a in angles])
    assert np.abs(log3(rot) - angles[:, None] * axis).max() < 1e-12


def finite_differences(motion: pin.SE3, step: float = 1e-6) -> np.ndarray:
    """d log6(M exp(delta)) / d delta by central differences of Pinocchio's log6 (6, 6)."""
    out = np.empty((6, 6))
    for i in range(6):
        delta = np.zeros(6)
        delta[i] = step
        ahead = pin.log6(motion * pin.exp6(pin.Motion(delta))).vector
        behind = pin.log6(motion * pin.exp6(pin.Motion(-delta))).vector
        out[:, i] = (ahead - behind) / (2 * step)
    return out


def test_jlog6_is_the_derivative_of_the_log():
    """Away from a half turn (where the log jumps), against central differences."""
    motions = [m for m in poses(2) if np.linalg.norm(pin.log3(m.rotation)) < 3.0][::3]
    ours = jlog6(*arrays(motions))
    for m, jacobian in zip(motions, ours):
        assert np.abs(jacobian - finite_differences(m)).max() < 1e-7


def test_jlog6_is_pinocchios():
    """Within 2e-9: Pinocchio's series near the identity is that far from the derivative
    (at theta = 7e-4 rad, 1e-9 against central differences where ours is within 4e-13)."""
    motions = poses(3)
    ours = jlog6(*arrays(motions))
    theirs = np.array([pin.Jlog6(m) for m in motions])
    assert np.abs(ours - theirs).max() < 2e-9 * max(1.0, np.abs(theirs).max())


@pytest.mark.parametrize("scale", [1e-8, 1e-3, 0.5, 2.0])
def test_the_jacobian_inverse_keeps_its_motion(scale):
    """J_r(xi)^-1 xi = xi: moving along the motion itself moves its log by as much."""
    xi = np.random.default_rng(4).normal(size=(50, 6)) * scale
    xi[:, 3:] = np.clip(xi[:, 3:], -1.0, 1.0)
    kept = np.einsum("nij,nj->ni", right_jacobian_inverse(xi), xi)
    assert np.abs(kept - xi).max() < 1e-12 * max(1.0, np.abs(xi).max())
