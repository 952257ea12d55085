"""The legs against each other: segment distances, the soles side by side or overlapping,
the guard's messages and the profile's stance width."""

import coal
import numpy as np
import pytest

from stepover_cli.errors import InfeasibleError, InputError
from stepover_cli.planner.leg_clearance import (
    check_leg_clearance,
    check_stance_width,
    leg_clearance,
    segment_distances,
)
from stepover_cli.robot.geometry import SegmentId, Segments, rotation_about, sole_segments


def coal_distance(a0, a1, b0, b1) -> float:
    """The distance of two segments as coal computes it: zero-radius capsules."""
    shapes = []
    for start, end in ((a0, a1), (b0, b1)):
        axis = (end - start) / np.linalg.norm(end - start)
        helper = np.array([1.0, 0.0, 0.0]) if abs(axis[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        x = np.cross(helper, axis)
        x /= np.linalg.norm(x)
        rotation = np.column_stack([x, np.cross(axis, x), axis])
        shapes.append((coal.Capsule(0.0, float(np.linalg.norm(end - start))),
                       coal.Transform3s(rotation, 0.5 * (start + end))))
    request = coal.DistanceRequest()
    request.gjk_tolerance = 1e-12
    return coal.distance(*shapes[0], *shapes[1], request, coal.DistanceResult())


def test_segment_distances_agree_with_coal():
    rng = np.random.default_rng(7)
    a0, a1, b0, b1 = rng.uniform(-0.3, 0.3, (4, 200, 3))
    ours = segment_distances(a0, a1, b0, b1)
    theirs = [coal_distance(*p) for p in zip(a0, a1, b0, b1)]
    np.testing.assert_allclose(ours, theirs, atol=1e-7)


@pytest.mark.parametrize(("b0", "b1", "expected"), [
    ((0.5, -1.0, 0.0), (0.5, 1.0, 0.0), 0.0),        # crossing in the plane z = 0
    ((0.5, -1.0, 0.2), (0.5, 1.0, 0.2), 0.2),        # crossing 0.2 m above
    ((0.2, 0.3, 0.0), (0.8, 0.3, 0.0), 0.3),         # parallel, 0.3 m aside
    ((1.5, 0.0, 0.0), (2.5, 0.0, 0.0), 0.5),         # on the same line, 0.5 m gap
    ((1.3, 0.4, 0.0), (2.0, 1.0, 0.0), 0.5),         # end point to end point: 3-4-5
])
def test_segment_distances_of_known_pairs(b0, b1, expected):
    a0, a1 = np.array([0.0, 0.0, 0.0]), np.array([1.0, 0.0, 0.0])
    assert segment_distances(a0, a1, np.array(b0), np.array(b1)) == pytest.approx(expected)


def soles(hrp2, right_xy, left_xy, right_yaw=0.0, left_yaw=0.0):
    """Both soles flat on the ground at the footholds given, one sample."""
    xyz = np.array([[[*right_xy, 0.0], [*left_xy, 0.0]]])
    rot = rotation_about("z", np.array([[right_yaw, left_yaw]]))
    return sole_segments(hrp2.config.sole, xyz, rot)


def test_soles_side_by_side_are_the_step_width_less_a_sole_width_apart(hrp2):
    clearance = leg_clearance(soles(hrp2, (0.0, -0.095), (0.0, 0.095)), np.array([1.5]))
    assert clearance.distance == pytest.approx(0.19 - hrp2.config.sole.width)
    assert (clearance.right.side, clearance.right.part) == ("right", "sole")
    assert (clearance.left.side, clearance.left.part) == ("left", "sole")
    assert clearance.time == 1.5


def test_a_sole_landing_on_the_other_is_refused_naming_both(hrp2):
    """The right sole 1.8 cm left of the left one, as a sideways walk put it."""
    clearance = leg_clearance(soles(hrp2, (0.05, 0.113), (0.0, 0.095), 0.3), np.array([4.2]))
    assert clearance.distance == 0.0
    with pytest.raises(InfeasibleError, match=r"the right sole .* of the left sole .* "
                                              r"at t = 4\.200 s"):
        check_leg_clearance(clearance, 0.02)


def test_closest_pair_is_found_among_many_samples(hrp2):
    """The feet drawing together over 50 samples: the closest is the last."""
    n = 50
    gap = np.linspace(0.3, 0.17, n)
    xyz = np.zeros((n, 2, 3))
    xyz[:, 0, 1], xyz[:, 1, 1] = -gap / 2, gap / 2
    segments = sole_segments(hrp2.config.sole, xyz, np.tile(np.eye(3), (n, 2, 1, 1)))
    clearance = leg_clearance(segments, np.arange(n) * 0.005)
    assert clearance.distance == pytest.approx(0.17 - hrp2.config.sole.width)
    assert clearance.time == pytest.approx((n - 1) * 0.005)
    check_leg_clearance(clearance, 0.02)


def test_stance_width_narrower_than_the_soles_is_an_input_error(hrp2):
    sole = hrp2.config.sole
    with pytest.raises(InputError, match="walking.step_width: expected at least 0.160 m"):
        check_stance_width(sole, 0.0001, 0.02, "profile 'narrow'")
    check_stance_width(sole, 0.19, 0.02, "profile 'paper'")


def test_closest_pair_is_the_one_of_every_pair_computed_exactly():
    """Random legs of 12 segments each over 200 samples, drifting together: the bounds pick
    the same pair, time and distance as the exact distance of every pair."""
    rng = np.random.default_rng(3)
    n, s = 200, 12
    drift = np.linspace(0.0, 0.12, n)[:, None, None]
    start = rng.uniform(-0.15, 0.15, (n, 2 * s, 3))
    start[:, :s, 1] -= 0.2
    start[:, s:, 1] += 0.2
    start[:, :s, 1:2] += drift[:, :, :1]
    end = start + rng.normal(scale=0.05, size=start.shape)
    ids = tuple(SegmentId(side, "shin", i + 1) for side in ("right", "left") for i in range(s))
    times = np.arange(n) * 0.005
    clearance = leg_clearance(Segments(start, end, ids), times)
    every = segment_distances(start[:, :s, None], end[:, :s, None], start[:, None, s:],
                              end[:, None, s:])
    k, i, j = np.unravel_index(np.argmin(every), every.shape)
    assert clearance.distance == every[k, i, j]
    assert (clearance.right, clearance.left, clearance.time) == (ids[i], ids[s + j], times[k])
