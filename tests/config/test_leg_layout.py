"""The leg layout from a shank's collision geometry (config/leg_layout.py): an outline that
holds the shank, the shin in front from the top down and the calf behind from the bottom up."""

from pathlib import Path

import numpy as np
import pytest
import shapely

from stepover_cli.config import resolve_robot
from stepover_cli.config.collision_geometry import collision_points, read_description
from stepover_cli.config.leg_layout import LAYOUT_DIGITS, OUTLINE_TOLERANCE, shank_leg_layout

ROUNDING = 10.0 ** -LAYOUT_DIGITS


@pytest.fixture(scope="module", params=["hrp2", "talos"])
def shank(request):
    """A robot's URDF, its description, its right shank link and that link's collision
    vertices in the x-z plane of the shank frame (m)."""
    config = resolve_robot(request.param)
    urdf = Path(config.urdf_path)
    described = read_description(urdf)
    link = config.right_leg.shank_link
    return urdf, described, link, collision_points(urdf, described, (link,))[:, [0, 2]]


def test_the_outline_holds_the_shank_and_lies_on_it(shank):
    """Every vertex of the shank's collision geometry lies within the outline (or within
    the outline's simplification tolerance of it), and every point of the outline on the
    geometry's convex hull (to the points' rounding)."""
    urdf, described, link, xz = shank
    layout = shank_leg_layout(urdf, described, link)
    outline = shapely.Polygon(layout.shin + layout.calf[1:-1])
    assert outline.is_valid
    grown = outline.buffer(OUTLINE_TOLERANCE + ROUNDING)
    assert all(grown.covers(shapely.Point(p)) for p in xz)
    hull = shapely.MultiPoint([tuple(p) for p in xz]).convex_hull
    assert max(hull.exterior.distance(shapely.Point(p)) for p in layout.shin + layout.calf) \
        <= ROUNDING


def test_the_shin_runs_down_the_front_and_the_calf_up_the_back(shank):
    """The shin starts at the shank's top and ends at its bottom (to the simplification
    tolerance), where the calf starts; each descends or climbs all the way; the shin ahead."""
    layout = shank_leg_layout(*shank[:3])
    shin, calf = np.array(layout.shin), np.array(layout.calf)
    assert shin[-1] == pytest.approx(calf[0]) and calf[-1] == pytest.approx(shin[0])
    reach = OUTLINE_TOLERANCE + ROUNDING
    assert shin[0, 1] == pytest.approx(shank[3][:, 1].max(), abs=reach)
    assert shin[-1, 1] == pytest.approx(shank[3][:, 1].min(), abs=reach)
    assert np.all(np.diff(shin[:, 1]) <= ROUNDING) and np.all(np.diff(calf[:, 1]) >= -ROUNDING)
    assert shin[:, 0].mean() > calf[:, 0].mean()
