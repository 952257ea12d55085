import numpy as np
import pytest

from stepover_cli.planner.cubic_splines import hermite, spline

KNOTS = np.array([0.0, 0.3, 0.45, 0.9, 1.2])


def test_a_spline_passes_its_knots_with_its_end_slopes_and_is_c2_inside():
    values = np.column_stack([np.sin(3 * KNOTS), KNOTS**2])
    curve = spline(KNOTS, values, [0.5, 0.0], [-1.0, 0.0])
    np.testing.assert_allclose(curve(KNOTS), values, atol=1e-14)
    np.testing.assert_allclose(curve(KNOTS[[0, -1]], 1), [[0.5, 0.0], [-1.0, 0.0]], atol=1e-13)
    inner, step = KNOTS[1:-1], 1e-9
    for nu in (1, 2):
        np.testing.assert_allclose(curve(inner - step, nu), curve(inner + step, nu), atol=1e-6)


def test_a_spline_through_a_cubic_with_its_end_slopes_is_that_cubic():
    def cubic(t, nu=0):
        return [2 * t**3 - t**2 + 0.5 * t - 1, 6 * t**2 - 2 * t + 0.5, 12 * t - 2][nu]

    curve = spline(KNOTS, cubic(KNOTS), cubic(KNOTS[0], 1), cubic(KNOTS[-1], 1))
    t = np.linspace(-0.2, 1.4, 50)
    for nu in (0, 1, 2):
        np.testing.assert_allclose(curve(t, nu), cubic(t, nu), atol=1e-11)


def test_a_hermite_piece_meets_its_end_values_and_slopes():
    piece = hermite([1.0, 3.0], [2.0, -1.0], [0.0, 4.0])
    assert piece(np.array([1.0, 3.0])) == pytest.approx([2.0, -1.0])
    assert piece(np.array([1.0, 3.0]), 1) == pytest.approx([0.0, 4.0])
