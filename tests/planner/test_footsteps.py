"""Footsteps and timing (sections III-A and IV) for straight and yawed obstacles."""

import math

import numpy as np
import pytest

from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.feasibility import DoubleSupport, Foothold
from stepover_cli.planner.footsteps import STEP_OVER_KINDS, Timing, plan_footsteps, zmp_reference

WALK, OVER = Timing(0.78, 0.02), Timing(1.5, 0.04)
ZMP_SHIFT = 0.6  # s, the paper profile's


def double_support(yaw=0.0, rear_x=0.5, length=0.45, lateral=0.0):
    c, s = math.cos(yaw), math.sin(yaw)

    def at(x, y):
        return x * c - y * s, x * s + y * c

    rear = Foothold("left", *at(rear_x, lateral + 0.095), yaw)
    front = Foothold("right", *at(rear_x + length, lateral - 0.095), yaw)
    return DoubleSupport(step_length=length, root_height=0.65, delta_ds=0.5, rear=rear,
                         front=front, waist_xy=(0.0, 0.0), waist_yaw=yaw, knee_rear=0.5,
                         knee_front=0.5, clearance={})


def footsteps(ds):
    return plan_footsteps(ds, 0.23, 0.19, math.radians(15), WALK, OVER,
                          2.3, 2.0, 2)


@pytest.mark.parametrize("yaw", [0.0, math.radians(20)])
def test_sequence_timing_and_lengths(yaw):
    ds = double_support(yaw=yaw)
    plan = footsteps(ds)
    kinds = [s.kind for s in plan.steps]
    assert kinds[-5:] == ["pre", "over1", "over2", "post", "recovery"]
    assert kinds.index("pre") == kinds.index("over1") - 1 == kinds.index("over2") - 2
    for step in plan.steps:
        timing = OVER if step.kind in STEP_OVER_KINDS else WALK
        assert step.t_end - step.t_start == pytest.approx(timing.single_support)
        assert step.double_support == timing.double_support
        assert step.side != step.stance.side
    for a, b in zip(plan.steps, plan.steps[1:]):
        assert b.t_start == pytest.approx(a.t_end + a.double_support)
        assert b.side != a.side
    over1, over2 = plan.step("over1"), plan.step("over2")
    assert over1.end == ds.front and over1.stance == ds.rear and over2.start == ds.rear
    # Approach steps: no foot lands more than one nominal step ahead of the other.
    for step in plan.steps[: kinds.index("over1")]:
        assert np.linalg.norm(step.end.xy - step.stance.xy) <= math.hypot(0.23, 0.19) + 1e-9
    final = plan.final
    assert np.linalg.norm(final["right"].xy - final["left"].xy) == pytest.approx(0.19)
    assert final["right"].yaw == pytest.approx(yaw)


def test_zmp_reference_is_continuous_and_starts_and_ends_between_the_feet():
    plan = footsteps(double_support())
    t = np.arange(0.0, plan.duration + 1e-9, 0.005)
    zmp = zmp_reference(plan, t, 0.02, True, ZMP_SHIFT)
    # Piecewise linear: no jump faster than crossing 0.35 m within a 20 ms double support.
    assert np.abs(np.diff(zmp, axis=0)).max() <= 0.35 * 0.005 / 0.02
    assert zmp[0] == pytest.approx([0.0, 0.0])
    final = plan.final
    assert zmp[-1] == pytest.approx(0.5 * (final["right"].xy + final["left"].xy))
    # Still for a whole preview window at the start: the robot starts from rest.
    assert np.abs(zmp[t < 1.6]).max() == 0.0


@pytest.mark.parametrize("yaw", [0.0, math.radians(20)])
def test_zmp_lead_moves_the_step_over_zmp_along_its_stance_foot(yaw):
    """The lead takes over1's ZMP forward along the rear (stance) foot and over2's back
    along the front one, by exactly the lead through each single support; outside the two
    step-over steps and their double supports the reference is unchanged."""
    plan = footsteps(double_support(yaw=yaw))
    t = np.arange(0.0, plan.duration + 1e-9, 0.005)
    centred = zmp_reference(plan, t, 0.02, True, ZMP_SHIFT)
    led = zmp_reference(plan, t, 0.02, True, ZMP_SHIFT, (0.06, 0.04))
    heading = np.array([math.cos(yaw), math.sin(yaw)])
    moved = np.zeros(len(t), dtype=bool)
    for kind, lead in (("over1", 0.06), ("over2", -0.04)):
        step = plan.step(kind)
        inside = (t >= step.t_start) & (t <= step.t_end)
        assert led[inside] - centred[inside] == pytest.approx(
            np.tile(lead * heading, (inside.sum(), 1)), abs=1e-12)
        moved |= (t > step.t_start - OVER.double_support) & (t < step.t_end
                                                              + OVER.double_support)
    assert np.array_equal(led[~moved], centred[~moved])


def test_obstacle_behind_the_start_is_refused():
    with pytest.raises(InfeasibleError, match="too close"):
        footsteps(double_support(rear_x=-0.3))


@pytest.mark.parametrize("lateral", [0.125, -0.28])
def test_a_turning_approach_keeps_the_soles_apart(hrp2, lateral):
    """The yawed sample's double support (20 deg), crossing where the planner crosses it
    (0.125 m to the left: the approach is an arc) and 0.28 m to the right of that (an
    S-curve): every foot lands clear of the standing one. Side by side the soles keep the
    walking gap, 0.19 - 0.14 = 0.05 m; turned by about half of walking.turn_max's 15 deg
    against each other, a toe 0.14 m ahead of the ankle comes 0.14 sin(7.5 deg) = 0.018 m
    closer, which leaves 0.03 m (a foot turned off its way would step crabwise, onto the
    other sole)."""
    from stepover_cli.planner.leg_clearance import leg_clearance
    from stepover_cli.robot.geometry import rotation_about, sole_segments

    plan = footsteps(double_support(yaw=math.radians(20), rear_x=0.52, lateral=lateral))
    for step in plan.steps:
        right, left = (step.end, step.stance) if step.side == "right" else (step.stance, step.end)
        xyz = np.array([[[right.x, right.y, 0.0], [left.x, left.y, 0.0]]])
        rot = rotation_about("z", np.array([[right.yaw, left.yaw]]))
        gap = leg_clearance(sole_segments(hrp2.config.sole, xyz, rot), np.zeros(1)).distance
        assert gap >= 0.03, (step.kind, gap)
