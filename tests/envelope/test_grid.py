"""The envelope's grid: every combination, named cells, lists parsed from the options."""

import math

import pytest

from stepover_cli.envelope.grid import (
    DEFAULT_HEIGHTS,
    DEFAULT_WIDTHS,
    MAX_CELLS,
    Cell,
    cells,
    parse_list,
)
from stepover_cli.errors import InputError


def test_every_combination_once_heights_slowest():
    grid = cells((0.1, 0.2), (0.05, 0.1, 0.3), (0.0, 30.0), (0.0,))
    assert len(grid) == 12 and len(set(grid)) == 12
    assert [c.height for c in grid[:6]] == [0.1, 0.1, 0.1, 0.2, 0.2, 0.2]
    assert len({c.name for c in grid}) == 12


def test_a_cell_is_the_obstacle_it_names():
    cell = Cell(0.15, 0.05, yaw_deg=-30.0, lateral=0.1)
    obstacle = cell.obstacle()
    assert (obstacle.height, obstacle.width) == (0.15, 0.05)
    assert obstacle.yaw == pytest.approx(math.radians(-30.0))
    assert obstacle.position[1] == 0.1 and obstacle.position[0] > 0
    assert cell.name == "h0.150-w0.050-yaw-30.0-y+0.100"


@pytest.mark.parametrize("text, positive", [("0.1,abc", True), ("", True), ("-0.1", True),
                                            ("nan", False), ("1,,inf", False)])
def test_bad_lists_name_the_option(text, positive):
    with pytest.raises(InputError, match="--heights"):
        parse_list(text, "--heights", positive)


def test_lists_and_defaults():
    assert parse_list("0.05, 0.10,0.2", "--widths", True) == (0.05, 0.10, 0.2)
    assert parse_list(None, "--widths", True) is None
    assert parse_list("-30,0,30", "--yaw-deg", False) == (-30.0, 0.0, 30.0)
    default = cells()
    assert {c.height for c in default} == set(DEFAULT_HEIGHTS)
    assert {c.width for c in default} == set(DEFAULT_WIDTHS)
    assert {(c.yaw_deg, c.lateral) for c in default} == {(0.0, 0.0)}


def test_a_grid_too_large_is_refused():
    with pytest.raises(InputError, match="cells"):
        cells(tuple(range(1, MAX_CELLS + 2)), (0.05,))
