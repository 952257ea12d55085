"""Collision geometry of the feasibility study: eqs. (2)-(4) and the coal clearance."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from stepover_cli.errors import InputError
from stepover_cli.planner.collision import (
    oriented_area,
    safety_box,
    segment_box_depth,
    segment_box_distance,
    segment_box_penetration,
    segments_hit_box,
    segments_intersect_2d,
    segments_near_box,
    to_obstacle_frame,
)


def _p(*xz: float) -> np.ndarray:
    return np.array(xz, dtype=float)


def test_oriented_area_is_twice_the_signed_triangle_area():
    unit_right_triangle = oriented_area(_p(0, 0), _p(1, 0), _p(0, 1))
    assert unit_right_triangle == pytest.approx(1.0)
    assert oriented_area(_p(0, 0), _p(0, 1), _p(1, 0)) == pytest.approx(-1.0)
    assert oriented_area(_p(0, 0), _p(1, 1), _p(3, 3)) == 0.0


def test_oriented_area_does_not_depend_on_translation():
    a, b, c = _p(0.1, 0.2), _p(0.7, -0.3), _p(0.4, 0.9)
    shift = _p(12.0, -5.0)
    assert oriented_area(a + shift, b + shift, c + shift) == pytest.approx(oriented_area(a, b, c))


@pytest.mark.parametrize(
    ("l1", "l2", "o1", "o2", "expected"),
    [
        pytest.param((0, 0), (2, 2), (0, 2), (2, 0), True, id="crossing"),
        pytest.param((0, 0), (1, 1), (1, 1), (2, 0), True, id="touching-end-points"),
        pytest.param((0, 0), (2, 0), (1, 0), (1, 3), True, id="touching-end-on-interior"),
        pytest.param((0, 0), (2, 0), (0, 1), (2, 1), False, id="parallel-non-collinear"),
        pytest.param((0, 0), (2, 0), (1, 0), (3, 0), True, id="collinear-overlapping"),
        pytest.param((0, 0), (1, 1), (2, 2), (3, 3), False, id="collinear-disjoint"),
        pytest.param((0, 0), (1, 0), (2, -1), (2, 1), False, id="disjoint"),
        pytest.param((0, 0), (1, 1), (0, 3), (3, 0), False, id="disjoint-lines-cross-outside"),
    ],
)
def test_segments_intersect_2d_cases(l1, l2, o1, o2, expected):
    assert bool(segments_intersect_2d(_p(*l1), _p(*l2), _p(*o1), _p(*o2))) is expected
    assert bool(segments_intersect_2d(_p(*o1), _p(*o2), _p(*l2), _p(*l1))) is expected


def test_segments_intersect_2d_vectorizes_over_many_segments():
    o1, o2 = _p(0.0, -1.0), _p(0.0, 1.0)
    heights = np.linspace(-2.0, 2.0, 9)
    l1 = np.column_stack([np.full(9, -1.0), heights])
    l2 = np.column_stack([np.full(9, 1.0), heights])
    np.testing.assert_array_equal(segments_intersect_2d(l1, l2, o1, o2), np.abs(heights) <= 1.0)


# A yawed, off-centre obstacle of the paper's size class: 15 cm high, 5 cm wide, 1 m long,
# margins 3 cm: the safety box spans x in [-5.5, 5.5] cm, y in [-53, 53] cm, z in [0, 18] cm.
BOX = safety_box((0.42, -0.13), np.deg2rad(20.0), 0.15, 0.05, 1.0, 0.03, 0.03)


def _world(points_obstacle) -> np.ndarray:
    """Obstacle-frame points to the world frame, written out with the yaw's cosine and sine."""
    p = np.atleast_2d(np.asarray(points_obstacle, dtype=float))
    c, s = np.cos(BOX.yaw), np.sin(BOX.yaw)
    x = BOX.position_xy[0] + c * p[:, 0] - s * p[:, 1]
    y = BOX.position_xy[1] + s * p[:, 0] + c * p[:, 1]
    return np.column_stack([x, y, p[:, 2]])


def test_safety_box_grows_the_obstacle_by_the_margins():
    assert BOX.half_width_x == pytest.approx(0.055)
    assert BOX.half_length_y == pytest.approx(0.53)
    assert BOX.height_z == pytest.approx(0.18)
    np.testing.assert_allclose(
        BOX.corners_xz, [[-0.055, 0.0], [-0.055, 0.18], [0.055, 0.18], [0.055, 0.0]]
    )


@pytest.mark.parametrize(
    ("size", "margins"), [((0.0, 0.05, 1.0), (0.03, 0.03)), ((0.15, 0.05, 1.0), (-0.01, 0.03))]
)
def test_safety_box_rejects_bad_sizes(size, margins):
    with pytest.raises(InputError, match="positive sizes|margins"):
        safety_box((0.0, 0.0), 0.0, *size, *margins)


def test_to_obstacle_frame_inverts_the_obstacle_pose():
    points = np.array([[0.0, 0.0, 0.0], [0.055, 0.53, 0.18], [-0.2, 0.1, 0.3]])
    np.testing.assert_allclose(to_obstacle_frame(_world(points), BOX), points, atol=1e-12)
    # the footprint centre is the origin, and the obstacle's x axis is the yawed world x
    direction = to_obstacle_frame(_world([[1.0, 0.0, 0.0]]), BOX) - to_obstacle_frame(
        _world([[0.0, 0.0, 0.0]]), BOX
    )
    np.testing.assert_allclose(direction, [[1.0, 0.0, 0.0]], atol=1e-12)


@pytest.mark.parametrize(
    ("a", "b", "expected"),
    [
        pytest.param((0.01, 0.2, 0.30), (0.01, 0.2, 0.10), True, id="vertical-through-top"),
        pytest.param((-0.3, 0.1, 0.181), (0.3, 0.1, 0.181), False, id="just-above-top"),
        pytest.param((-0.2, 0.0, 0.05), (-0.03, 0.0, 0.08), True, id="through-near-face"),
        pytest.param((0.2, 0.0, 0.05), (-0.03, 0.0, 0.08), True, id="through-far-face"),
        pytest.param((-0.2, 0.55, 0.05), (0.2, 0.55, 0.05), False, id="beside-laterally"),
        pytest.param((-0.2, -0.6, 0.05), (0.2, -0.54, 0.10), False, id="beside-other-end"),
        pytest.param((0.01, 0.0, 0.05), (-0.01, 0.3, 0.12), True, id="wholly-inside"),
        pytest.param((0.0, -0.8, 0.1), (0.0, 0.8, 0.1), True, id="along-length-through-ends"),
        pytest.param((-0.2, 0.0, 0.40), (0.2, 0.0, 0.40), False, id="high-above"),
        pytest.param((-0.1, 0.0, 0.30), (0.1, 0.0, 0.10), True, id="diagonal-over-top-edge"),
    ],
)
def test_segments_hit_box_on_a_yawed_box(a, b, expected):
    for start, end in ((a, b), (b, a)):
        hit = segments_hit_box(_world(start), _world(end), BOX)
        assert hit.shape == (1,)
        assert bool(hit[0]) is expected


def random_segments(seed: int, scale: float) -> tuple[np.ndarray, np.ndarray]:
    """3000 segments (start, end; 3000 x 3 each, obstacle frame): starts spread over and
    around the box, ends a normal step of ``scale`` (m) away."""
    rng = np.random.default_rng(seed)
    low, high = np.array([-0.25, -0.8, -0.05]), np.array([0.25, 0.8, 0.35])
    a = rng.uniform(low, high, size=(3000, 3))
    return a, a + rng.normal(scale=scale, size=(3000, 3))


def test_segments_hit_box_agrees_with_coal_distance_on_random_segments():
    a, b = random_segments(20060101, 0.15)
    hit = segments_hit_box(_world(a), _world(b), BOX)
    distance = segment_box_distance(_world(a), _world(b), BOX)
    assert 0.1 < hit.mean() < 0.9
    disagree = hit != (distance == 0.0)
    assert np.all(distance[disagree] < 1e-9)


def test_segments_hit_box_agrees_with_coal_on_segments_grazing_the_top():
    heights = BOX.height_z + np.array([-1e-6, 1e-6, 1e-3])
    a = np.column_stack([np.full(3, -0.3), np.zeros(3), heights])
    b = np.column_stack([np.full(3, 0.3), np.zeros(3), heights])
    np.testing.assert_array_equal(segments_hit_box(_world(a), _world(b), BOX), [True, False, False])
    np.testing.assert_allclose(
        segment_box_distance(_world(a), _world(b), BOX), [0.0, 1e-6, 1e-3], atol=1e-9
    )


def test_segment_box_distance_of_known_segments():
    # a vertical segment 10 cm beyond the far face, 1 cm above the ground to 5 cm above the
    # top: its nearest point is on the face, 0.155 - 0.055 = 0.10 m away
    # a horizontal segment over the top edge of the near face, 4 cm above and 3 cm in front
    # of the edge (x = -0.085, z = 0.22): distance sqrt(0.03^2 + 0.04^2) = 0.05 m
    # a segment beside the lateral end pointing away from it: distance from its end point
    # (0.06, 0.60, 0.20) to the corner (0.055, 0.53, 0.18)
    a = np.array([[0.155, 0.1, 0.01], [-0.085, -0.2, 0.22], [0.06, 0.60, 0.20]])
    b = np.array([[0.155, 0.1, 0.23], [-0.085, 0.2, 0.22], [0.16, 0.90, 0.40]])
    expected = [0.10, 0.05, np.linalg.norm([0.005, 0.07, 0.02])]
    distance = segment_box_distance(_world(a), _world(b), BOX)
    np.testing.assert_allclose(distance, expected, atol=1e-9)
    assert not np.any(segments_hit_box(_world(a), _world(b), BOX))


def test_segment_box_distance_is_zero_inside_and_through():
    a = np.array([[0.0, 0.0, 0.05], [-0.3, 0.0, 0.1]])
    b = np.array([[0.01, 0.1, 0.06], [0.3, 0.0, 0.1]])
    np.testing.assert_array_equal(segment_box_distance(_world(a), _world(b), BOX), [0.0, 0.0])


def test_segments_near_box_holds_every_segment_that_touches_the_box():
    """The bounding-box prefilter of the entry test: every segment coal finds touching the
    box is near it, and a segment far from the box in its own axis-aligned extent is not."""
    a, b = random_segments(11, 0.1)
    near = segments_near_box(_world(a), _world(b), BOX)
    distance = segment_box_distance(_world(a), _world(b), BOX)
    assert 0.1 < near.mean() < 0.9
    assert np.all(near[distance < 1e-9])
    assert np.all(segments_hit_box(_world(a[~near]), _world(b[~near]), BOX) == False)  # noqa: E712
    above = np.array([[0.0, 0.0, BOX.height_z + 0.01]])
    assert not segments_near_box(_world(above), _world(above + [0.1, 0.0, 0.0]), BOX)[0]


def test_segment_box_depth_is_how_far_the_entry_test_sees_a_segment_inside():
    """A segment reaches deeper than t into the safety box exactly when it enters the box
    shrunk by t on every face but the ground (the guard's touching tolerance), on random
    segments above the ground."""
    a, b = random_segments(20261217, 0.15)
    a[:, 2], b[:, 2] = np.abs(a[:, 2]), np.abs(b[:, 2])
    depth = segment_box_depth(_world(a), _world(b), BOX)
    assert 0.1 < (depth > 0.0).mean() < 0.9
    for t in (1e-4, 1e-3, 0.01, 0.03):
        shrunk = dataclasses.replace(BOX, half_width_x=BOX.half_width_x - t,
                                     half_length_y=BOX.half_length_y - t,
                                     height_z=BOX.height_z - t)
        np.testing.assert_array_equal(depth > t, segments_hit_box(_world(a), _world(b), shrunk))


def test_segment_box_depth_of_known_segments():
    """A vertical segment 1 cm into the top, 2 cm from the near face: 1 cm deep. A segment
    at 45 deg across the near top edge, z - top = (x + hx) - 2 mm in the obstacle frame: its
    deepest point is 1 mm from both the top and the near face, where it is farther than the
    3 cm margins from the obstacle itself (a corner sliver). A segment outside: 0."""
    hx, top = BOX.half_width_x, BOX.height_z
    a = np.array([[-hx + 0.02, 0.0, top - 0.01], [-hx - 0.05, 0.0, top - 0.002 - 0.05],
                  [-hx - 0.01, 0.0, 0.0]])
    b = np.array([[-hx + 0.02, 0.0, top + 0.1], [-hx + 0.05, 0.0, top - 0.002 + 0.05],
                  [-hx - 0.01, 0.0, top]])
    np.testing.assert_allclose(segment_box_depth(_world(a), _world(b), BOX), [0.01, 0.001, 0.0],
                               atol=1e-12)


def test_segment_box_penetration_keeps_growing_past_the_half_width():
    """A shank lying across the whole box at height z must rise top - z to leave it: the
    penetration grows as it sinks, where the deepest point's depth stops at the half-width."""
    hx, top = BOX.half_width_x, BOX.height_z
    z = np.array([top - 0.01, top - 0.05, top - 0.08, top - 0.12])
    a = np.column_stack([np.full(4, -hx - 0.2), np.zeros(4), z])
    b = np.column_stack([np.full(4, hx + 0.2), np.zeros(4), z])
    np.testing.assert_allclose(segment_box_penetration(_world(a), _world(b), BOX), top - z,
                               atol=1e-12)
    np.testing.assert_allclose(segment_box_depth(_world(a), _world(b), BOX),
                               np.minimum(top - z, hx), atol=1e-12)


def test_segment_box_penetration_is_the_shortest_separating_translation():
    """On random segments above the ground: zero exactly where the segment misses the box;
    never less than the deepest point's depth; no translation shorter than it, in any
    direction that does not go into the ground, takes an entering segment out of the box;
    and one of its separating axes, taken that far and a little more, does."""
    a, b = random_segments(20261218, 0.15)
    a[:, 2], b[:, 2] = np.abs(a[:, 2]), np.abs(b[:, 2])
    pen = segment_box_penetration(_world(a), _world(b), BOX)
    hits = segments_hit_box(_world(a), _world(b), BOX)
    np.testing.assert_array_equal(pen > 0.0, hits)
    assert np.all(pen >= segment_box_depth(_world(a), _world(b), BOX) - 1e-12)
    inside = np.flatnonzero(pen > 0.005)[:200]
    rng = np.random.default_rng(7)
    directions = rng.normal(size=(64, 3))
    directions[:, 2] = np.abs(directions[:, 2])
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    for k in inside:
        shift = 0.99 * pen[k] * directions
        assert segments_hit_box(_world(a[k] + shift), _world(b[k] + shift), BOX).all()
    up = np.array([0.0, 0.0, 1.0])
    lifted = segments_hit_box(_world(a[inside] + (pen[inside, None] + 1e-6) * up),
                              _world(b[inside] + (pen[inside, None] + 1e-6) * up), BOX)
    deep_in_z = pen[inside] >= BOX.height_z - np.minimum(a[inside, 2], b[inside, 2]) - 1e-9
    assert not lifted[deep_in_z].any()
