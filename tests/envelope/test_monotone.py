"""The envelope is monotone: an obstacle no larger in any dimension than one that plans also
plans, on the shipped HRP-2 model with the paper profile.

Each example plans a larger obstacle and a smaller one beside it on the same path; the
examples are derandomised so a run of the suite is repeatable. The listed ones: a low box as
wide as one that plans (0.02 m under 0.05 m x 0.20 m, refused until the wide-obstacle rule),
and the paper's 0.20 m simulation result thinned to 0.02 m (refused for 0.1 mm of shin in
the safety box with 1.7 s tall-obstacle steps)."""

from functools import cache

from hypothesis import HealthCheck, assume, example, given, settings
from hypothesis import strategies as st

from stepover_cli.config import Obstacle, resolve_profile
from stepover_cli.errors import InfeasibleError
from stepover_cli.planner.search.choose import plan_choosing

OBSTACLE_X = 0.80
"""m: where the obstacle's footprint is centred on the walking path (world x), as the
samples and the envelope's cells."""


@cache
def refusal(robot, height: float, width: float, length: float) -> str | None:
    """Why the obstacle is refused, None when it plans."""
    obstacle = Obstacle(height=height, width=width, length=length, position=(OBSTACLE_X, 0.0))
    try:
        plan_choosing(robot, obstacle, resolve_profile("paper"))
    except InfeasibleError as exc:
        return str(exc)
    return None


dimension = st.floats(0.0, 1.0)
"""A fraction of the larger obstacle's extent in one dimension."""


@settings(max_examples=1, deadline=None, derandomize=True,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(height=st.floats(0.02, 0.20), width=st.floats(0.02, 0.20), length=st.floats(0.3, 1.5),
       scale=st.tuples(dimension, dimension, dimension))
@example(height=0.05, width=0.20, length=1.0, scale=(0.0, 1.0, 1.0))
@example(height=0.20, width=0.05, length=1.0, scale=(1.0, 0.0, 1.0))
def test_an_obstacle_no_larger_than_one_that_plans_also_plans(hrp2, height, width, length,
                                                              scale):
    larger = (round(height, 3), round(width, 3), round(length, 3))
    assume(refusal(hrp2, *larger) is None)
    least = (0.02, 0.02, 0.3)
    smaller = tuple(round(low + s * (extent - low), 3)
                    for low, s, extent in zip(least, scale, larger))
    assert refusal(hrp2, *smaller) is None, (
        f"{smaller} (height, width, length, m) is refused while {larger} plans: "
        f"{refusal(hrp2, *smaller)}")
