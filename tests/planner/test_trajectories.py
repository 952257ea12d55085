"""The root (hip) height of section IV: down to Z_hDS over the first step-over step, back up
over the second, and the rise of step_over.hip_rise through the second."""

import numpy as np
import pytest

from stepover_cli.config import resolve_profile
from stepover_cli.planner.feasibility import Foothold
from stepover_cli.planner.footsteps import Step
from stepover_cli.planner.polynomials import piecewise_profile
from stepover_cli.planner.trajectories import root_height

FOOT = Foothold("right", 0.0, 0.0, 0.0)
OVER1 = Step("over1", "right", FOOT, FOOT, FOOT, 5.0, 6.5, 0.04)
OVER2 = Step("over2", "left", FOOT, FOOT, FOOT, 6.54, 8.04, 0.04)
TIMES = np.round(np.arange(4.0, 9.0, 0.005), 9)
WALKING, DOUBLE = 0.664, 0.63


def test_without_a_rise_the_root_is_the_papers_two_cubics():
    expected = piecewise_profile(TIMES, [(OVER1.t_start, OVER1.t_end, DOUBLE),
                                         (OVER2.t_start, OVER2.t_end, WALKING)], WALKING)
    np.testing.assert_array_equal(root_height(TIMES, OVER1, OVER2, WALKING, DOUBLE,
                                              (0.0, 0.3)), expected)


@pytest.mark.parametrize("rise, fraction", [(0.08, 0.28), (0.02, 0.7)])
def test_the_root_rises_to_its_peak_at_rest_and_lands_at_the_walking_height(rise, fraction):
    """Z_hDS at the second lift-off, Z_hDS + rise at the fraction of the step, resting
    there (zero slope), the walking height at touch-down; never above the peak nor below
    Z_hDS through the second step, and continuous (no step of more than a cubic's slope
    allows between samples)."""
    z = root_height(TIMES, OVER1, OVER2, WALKING, DOUBLE, (rise, fraction))
    peak = OVER2.t_start + fraction * (OVER2.t_end - OVER2.t_start)
    at = {t: z[np.argmin(np.abs(TIMES - t))] for t in (OVER2.t_start, peak, OVER2.t_end)}
    assert at[OVER2.t_start] == pytest.approx(DOUBLE)
    assert at[peak] == pytest.approx(DOUBLE + rise, abs=1e-9)
    assert at[OVER2.t_end] == pytest.approx(WALKING)
    second = (TIMES >= OVER2.t_start) & (TIMES <= OVER2.t_end)
    assert z[second].max() == pytest.approx(max(DOUBLE + rise, WALKING), abs=1e-9)
    assert z[second].min() >= DOUBLE - 1e-12
    around = root_height(np.array([peak - 1e-6, peak + 1e-6]), OVER1, OVER2, WALKING, DOUBLE,
                         (rise, fraction))
    assert abs(np.diff(around)[0]) / 2e-6 < 1e-4
    steepest = 1.5 * max(rise / (peak - OVER2.t_start),
                         abs(DOUBLE + rise - WALKING) / (OVER2.t_end - peak),
                         (WALKING - DOUBLE) / (OVER1.t_end - OVER1.t_start))
    assert np.abs(np.diff(z)).max() <= steepest * 0.005 * (1 + 1e-9)
    np.testing.assert_array_equal(z[TIMES <= OVER2.t_start],
                                  root_height(TIMES, OVER1, OVER2, WALKING, DOUBLE,
                                              (0.0, 0.5))[TIMES <= OVER2.t_start])


def test_a_rise_fraction_outside_the_step_is_refused(tmp_path):
    from stepover_cli.config.profile import load_profile
    from stepover_cli.errors import InputError

    path = tmp_path / "p.yaml"
    for fraction in (1.0, 0.0):
        path.write_text(f"name: p\nstep_over:\n  hip_rise: [0.05, {fraction}]\n")
        with pytest.raises(InputError, match=r"p\.yaml.*step_over\.hip_rise"):
            load_profile(path)
    assert resolve_profile("paper").step_over.hip_rise[0] == 0.0
