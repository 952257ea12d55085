"""plan.json's typed record: round trip, field-level errors, and the support phases checked
against the planned motion's geometry."""

import copy
import hashlib
import json

import numpy as np
import pytest
from scipy.spatial import ConvexHull
from scipy.spatial.transform import Rotation

from stepover_cli.errors import InputError
from stepover_cli.motion.readers import read_motion
from stepover_cli.motion.record import SIDES, PlanRecord


@pytest.fixture(scope="module")
def motion(paper_plan):
    return read_motion(paper_plan[1])


@pytest.fixture(scope="module")
def document(paper_plan):
    return json.loads((paper_plan[1] / "plan.json").read_text())


@pytest.fixture(scope="module")
def sole(paper_plan):
    return paper_plan[0].robot.config.sole


def inside(polygon: np.ndarray, points: np.ndarray, tolerance: float = 1e-9) -> bool:
    """Whether every point (n, 2) lies in the convex polygon (m, 2)."""
    equations = ConvexHull(polygon).equations
    return bool((points @ equations[:, :2].T + equations[:, 2] <= tolerance).all())


def area(polygon: np.ndarray) -> float:
    return ConvexHull(polygon).volume


# --- the file ------------------------------------------------------------------------------

def test_record_to_dict_and_back_is_the_same_record(motion):
    record = motion.record
    assert PlanRecord.from_dict(record.to_dict()) == record
    assert PlanRecord.from_dict(json.loads(json.dumps(record.to_dict()))) == record


def test_a_parameter_set_to_null_reads_back(document):
    """A profile may switch a rule off with null (``step_over.tall.height: null``): plan.json
    records the parameter as null, and the record reads it back as None."""
    changed = copy.deepcopy(document)
    changed["parameters"]["step_over.tall.height"] = {"source": "profile", "value": None}
    record = PlanRecord.from_dict(changed)
    assert record.parameters["step_over.tall.height"].value is None
    assert PlanRecord.from_dict(record.to_dict()) == record


def test_plan_json_names_the_urdf_by_its_sha256(document, motion):
    urdf = motion.path / motion.record.robot.urdf
    digest = hashlib.sha256(urdf.read_bytes()).hexdigest()
    assert document["format"] == "stepover-plan/2"
    assert document["robot_fingerprint"] == digest
    assert set(document["robot"]) == {"name", "urdf", "config"}


def test_swings_refer_to_their_footstep_without_repeating_its_times(document, motion):
    """A swing's spline runs from its footstep's lift-off to its touch-down, where the foot
    reaches the footstep's position; the times are written once, in the footstep."""
    record = motion.record
    assert len(record.swings) == len(record.moving_steps())
    for entry, swing in zip(document["swings"], record.swings):
        assert set(entry) == {"footstep", "knots", "control_points"}
        step = record.footsteps[swing.footstep]
        assert swing.knots.times[0] == pytest.approx(step.t_start)
        assert swing.knots.times[-1] == pytest.approx(step.t_end)
        assert (swing.knots.x[-1], swing.knots.y[-1]) == pytest.approx(step.position)
        assert swing.knots.z[0] == pytest.approx(0.0) and swing.knots.z[-1] == pytest.approx(0.0)
    assert set(record.swing("over1").control_points) == {"P1", "cap", "P2"}


def _set(document, path, value):
    *parents, last = path
    target = document
    for key in parents:
        target = target[key]
    if value is KeyError:
        del target[last]
    else:
        target[last] = value


@pytest.mark.parametrize(("path", "value", "message"), [
    (("footsteps", 3, "t_end"), "x", "footsteps[3].t_end: expected a number, got 'x'"),
    (("obstacle", "height"), KeyError, "obstacle.height: expected a number (missing field)"),
    (("obstacle", "position"), [0.8, 0.0, 0.0], "obstacle.position: expected a list of 2"),
    (("joint_names", 2), 3, "joint_names[2]: expected a string, got 3"),
    (("dt",), True, "dt: expected a number, got True"),
    (("swings", 0, "footstep"), 0, "swings[0].footstep: expected the index of a footstep"),
    (("swings", 0, "footstep"), 1.0, "swings[0].footstep: expected an integer"),
    (("footsteps", 2, "side"), "middle", "footsteps[2].side: expected 'right' or 'left'"),
    (("summary", "hip"), 0.6, "summary.hip: expected no such field"),
    (("robot_fingerprint",), 7, "robot_fingerprint: expected a string, got 7"),
    (("robot_fingerprint",), KeyError, "robot_fingerprint: expected a string (missing field)"),
    (("format",), "stepover-plan/1", "format: expected 'stepover-plan/2'"),
])
def test_a_malformed_plan_names_the_field(document, path, value, message):
    broken = copy.deepcopy(document)
    _set(broken, path, value)
    with pytest.raises(InputError) as caught:
        PlanRecord.from_dict(broken, "plan.json")
    assert str(caught.value).startswith(f"plan.json: {message}")
    assert caught.value.exit_code == 2


def test_reading_a_malformed_plan_names_the_file(paper_plan, tmp_path, document):
    import shutil

    directory = tmp_path / "motion"
    shutil.copytree(paper_plan[1], directory)
    broken = copy.deepcopy(document)
    broken["footsteps"][3]["t_end"] = "x"
    (directory / "plan.json").write_text(json.dumps(broken))
    with pytest.raises(InputError, match="footsteps\\[3\\].t_end") as caught:
        read_motion(directory)
    assert caught.value.source == str(directory / "plan.json")


# --- support phases ------------------------------------------------------------------------

def test_at_most_one_foot_swings_at_any_sample(motion):
    stance = motion.record.stance(motion.times)
    assert stance.shape == (len(motion.times), 2)
    assert stance.any(axis=1).all()
    assert (~stance).any(axis=0).all(), "each foot swings at some time"


def test_stance_feet_stand_on_their_footholds(motion):
    """Where the record says a foot stands, the planned sole is on the ground at the footstep
    it last landed on."""
    record, feet = motion.record, motion.motion.feet_position
    stance = record.stance(motion.times)
    for i, side in enumerate(SIDES):
        standing = motion.times[stance[:, i]]
        footholds = np.array([record.foothold(side, t).position for t in standing])
        np.testing.assert_allclose(feet[side][stance[:, i], 2], 0.0, atol=1e-9)
        np.testing.assert_allclose(feet[side][stance[:, i], :2], footholds, atol=1e-9)
        assert np.abs(feet[side][~stance[:, i], 2]).max() > 0.01, "a swing lifts the foot"


def test_support_intervals_partition_the_motion(motion):
    record = motion.record
    intervals = np.vstack([record.single_support("right"), record.single_support("left"),
                           record.double_support()])
    intervals = intervals[np.argsort(intervals[:, 0], kind="stable")]
    assert intervals[0, 0] == 0.0 and intervals[-1, 1] == pytest.approx(record.duration)
    np.testing.assert_array_equal(intervals[1:, 0], intervals[:-1, 1])
    assert (intervals[:, 1] >= intervals[:, 0]).all()
    assert len(record.double_support()) == len(record.moving_steps()) + 1


def test_single_support_is_where_only_that_foot_stands(motion):
    record = motion.record
    stance = record.stance(motion.times)
    for i, side in enumerate(SIDES):
        intervals = record.single_support(side)
        within = ((motion.times[:, None] > intervals[:, 0])
                  & (motion.times[:, None] < intervals[:, 1])).any(axis=1)
        np.testing.assert_array_equal(within, stance[:, i] & ~stance[:, 1 - i])
        stands = record.stance_intervals(side)
        assert np.isinf(stands[-1, 1])
        during = ((motion.times[:, None] >= stands[:, 0])
                  & (motion.times[:, None] <= stands[:, 1])).any(axis=1)
        np.testing.assert_array_equal(during, stance[:, i])


def rectangle(foothold, sole) -> np.ndarray:
    """The sole rectangle (4, 2) of a foothold in the world frame."""
    turned = Rotation.from_euler("z", foothold.yaw).apply(sole.corners())
    return turned[:, :2] + foothold.position


def test_the_support_polygon_holds_the_standing_soles_and_the_planned_zmp(motion, sole):
    """In double support the polygon is the hull of both soles; in single support it is the
    stance sole; the desired ZMP stays inside it at every sample."""
    record = motion.record
    for t0, t1 in record.double_support():
        t = 0.5 * (t0 + t1)
        polygon = record.support_polygon(t, sole)
        soles = np.vstack([rectangle(record.foothold(side, t), sole) for side in SIDES])
        assert inside(polygon, soles)
        assert area(polygon) == pytest.approx(area(soles))
    for side in SIDES:
        for t0, t1 in record.single_support(side):
            polygon = record.support_polygon(0.5 * (t0 + t1), sole)
            stance = rectangle(record.foothold(side, t0), sole)
            assert inside(polygon, stance) and inside(stance, polygon)
            assert area(polygon) == pytest.approx(sole.length * sole.width)
    for t, zmp in zip(motion.times[::10], motion.motion.zmp_ref[::10]):
        assert inside(record.support_polygon(t, sole), zmp[None])
