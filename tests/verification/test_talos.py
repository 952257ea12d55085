"""The bundled TALOS (example-robot-data's talos_reduced_box.urdf) verified in PyBullet on
its 0.10 m x 0.05 m sample: it stays up, its legs never touch and every check passes."""

import pytest

from stepover_cli import plan
from stepover_cli.verification import verify_motion


@pytest.fixture(scope="module")
def talos_report(tmp_path_factory):
    directory = tmp_path_factory.mktemp("talos") / "motion"
    plan("talos-10x5", output=directory)
    return verify_motion(directory, progress=False)


def test_talos_sample_passes_every_check(talos_report):
    assert talos_report.passed, [c.name for c in talos_report.failed()]


def test_talos_thighs_never_touch_and_the_simulated_robot_is_the_planned_one(talos_report):
    checks = {c.name: c for c in talos_report.checks}
    assert checks["self collision"].value == 0.0
    assert checks["obstacle contact"].value == 0.0
    assert talos_report.run["robot_weight"] == pytest.approx(90.272 * 9.80665, rel=1e-3)


def test_talos_steps_over_its_tallest_sample_with_the_waist_its_hips_allow():
    """0.20 m: the tall rule turns the waist further, by TALOS's profile no more than its rear
    hip yaw can follow (20 deg inwards); the legs stay out of the safety box, above q_min."""
    import math

    import numpy as np

    result = plan("talos-20x5")
    assert result.profile.step_over.tall.waist_yaw == pytest.approx(math.radians(15.0))
    assert result.plan.min_clearance_box >= 0.0
    knee_min = result.robot.config.knee_min
    assert min(np.min(k) for k in result.motion.knee.values()) >= knee_min
