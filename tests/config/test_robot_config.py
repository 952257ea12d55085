"""robot.yaml's fields for robots other than HRP-2: each leg's own half-sitting, a sole
frame made on a link, a support polygon smaller than the footprint, a leg layout derived
from the shank's collision geometry; their errors name the file and the field."""

import math
import subprocess
import sys
from pathlib import Path
from xml.etree import ElementTree

import numpy as np
import pytest
import yaml

from stepover_cli.config import load_robot_config
from stepover_cli.errors import InputError
from stepover_cli.planner.bounds import support_margin
from stepover_cli.planner.trajectories import FeetMotion

HRP2_DIR = Path(__file__).resolve().parents[2] / "robots" / "hrp2"
RIGHT = [1.0, -2.0, -26.0, 50.0, -24.0, 2.0]
LEFT = [-1.0, 2.0, -27.0, 52.0, -25.0, -2.0]


def per_side(config):
    hs = config["half_sitting_deg"]
    del hs["leg"]
    hs["right_leg"], hs["left_leg"] = RIGHT, LEFT


def test_each_leg_its_own_half_sitting(hrp2_yaml):
    robot = load_robot_config(hrp2_yaml(per_side))
    angles = robot.half_sitting()
    for side, want in (("right", RIGHT), ("left", LEFT)):
        got = [angles[j] for j in robot.leg(side).joints]
        assert got == pytest.approx([math.radians(a) for a in want])


def test_one_leg_list_is_both_legs():
    robot = load_robot_config(HRP2_DIR / "robot.yaml")
    angles = robot.half_sitting()
    assert [angles[j] for j in robot.right_leg.joints] == [angles[j] for j in
                                                          robot.left_leg.joints]


def without_head_and_arms(config):
    for group in ("head", "right_arm", "left_arm"):
        del config[group], config["half_sitting_deg"][group]


def test_head_and_arms_may_be_left_out(hrp2_yaml):
    """A robot without a head or arms leaves their groups out (robot init writes none): they
    are empty, and their joints, still in joint_names, stand at zero."""
    robot = load_robot_config(hrp2_yaml(without_head_and_arms))
    assert robot.head == robot.right_arm == robot.left_arm == ()
    assert robot.half_sitting_deg.head == ()
    angles = robot.half_sitting()
    assert "HEAD_JOINT0" in robot.joint_names and "HEAD_JOINT0" not in angles
    assert angles["RLEG_JOINT3"] > 0.0


@pytest.mark.parametrize("change, field, words", [
    (lambda c: c["half_sitting_deg"].update(right_leg=RIGHT), "half_sitting_deg.leg",
     "not both"),
    (lambda c: (per_side(c), c["half_sitting_deg"].pop("left_leg")),
     "half_sitting_deg.left_leg", "six angles"),
    (lambda c: (per_side(c), c["half_sitting_deg"].update(left_leg=LEFT[:5])),
     "half_sitting_deg.left_leg", "6 angles"),
    (lambda c: c["right_leg"].pop("sole_frame"), "right_leg.sole_frame",
     "or a sole: {link: NAME, offset: [x, y, z]}"),
    (lambda c: c["right_leg"].update(sole={"link": "RLEG_LINK5", "offset": [0.0, -0.105]}),
     "right_leg.sole.offset", "3 values"),
    (lambda c: c.update(support={"length": 0.26, "width": 0.14, "heel_to_ankle": 0.12,
                                 "ankle_to_tip": 0.14}), "support", "inside the sole's"),
    (lambda c: c.update(support={"length": 0.2, "width": 0.1, "heel_to_ankle": 0.05,
                                 "ankle_to_tip": 0.1}), "support.length",
     "heel_to_ankle + ankle_to_tip"),
    (lambda c: c["half_sitting_deg"].pop("head"), "half_sitting_deg.head", "2 angles"),
])
def test_errors_name_the_file_and_the_field(hrp2_yaml, change, field, words):
    path = hrp2_yaml(change)
    with pytest.raises(InputError) as err:
        load_robot_config(path)
    message = str(err.value)
    assert message.startswith(f"{path}: {field}: expected") and words in message, message


def test_a_sole_frame_made_on_a_link_is_named_after_its_leg(hrp2_yaml):
    def mounted(config):
        for side in ("right", "left"):
            del config[f"{side}_leg"]["sole_frame"]
            config[f"{side}_leg"]["sole"] = {"link": "LINK", "offset": [0.0, 0.0, -0.1]}

    robot = load_robot_config(hrp2_yaml(mounted))
    assert robot.right_leg.sole_frame == "right_leg_sole"
    assert robot.left_leg.sole.offset == (0.0, 0.0, -0.1)


def test_a_zmp_on_the_footprint_but_off_the_support_polygon_is_refused(hrp2_yaml):
    """A support polygon 4 cm short of HRP-2's toe and 2 cm narrower each side: a ZMP 3 cm
    behind the toe is inside the footprint and outside the support polygon; the planner's
    support bound (planner/bounds.py) refuses it there, 1 cm outside, and keeps it inside
    the footprint without one."""
    def smaller(config):
        config["support"] = {"length": 0.20, "width": 0.10, "heel_to_ankle": 0.10,
                             "ankle_to_tip": 0.10}

    robot = load_robot_config(hrp2_yaml(smaller))
    assert robot.support_polygon.ankle_to_tip == 0.10 and robot.sole.ankle_to_tip == 0.14
    own = load_robot_config(HRP2_DIR / "robot.yaml")
    assert own.support_polygon == own.sole
    times = np.zeros(1)
    feet = FeetMotion(position={"right": np.array([[0.0, -0.095, 0.0]]),
                                "left": np.array([[0.0, 0.095, 0.0]])},
                      pitch={"right": np.zeros(1), "left": np.zeros(1)},
                      yaw={"right": np.zeros(1), "left": np.zeros(1)}, knots=())
    standing = np.array([[True, False]])
    zmp = np.array([[0.11, -0.095]])            # 3 cm behind the toe, on the sole's axis
    on_support = support_margin(robot.support_polygon, zmp, feet, standing, times)
    on_footprint = support_margin(robot.sole, zmp, feet, standing, times)
    assert on_support.value == pytest.approx(-0.01) and on_support.margin < 0.0
    assert on_footprint.value == pytest.approx(0.03) and on_footprint.margin > 0.0


TALOS_DIR = Path(__file__).resolve().parents[2] / "robots" / "talos"


def without_leg_layout(directory: Path, robot_dir: Path, urdf: str | None = None) -> Path:
    """``robot_dir``'s robot.yaml written into ``directory`` without its leg_layout (its URDF
    ``urdf`` when given)."""
    config = yaml.safe_load((robot_dir / "robot.yaml").read_text(encoding="utf-8"))
    del config["leg_layout"]
    if urdf is not None:
        config["urdf"] = urdf
    path = directory / "robot.yaml"
    path.write_text(yaml.safe_dump(config), encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def talos_derived(tmp_path_factory):
    """TALOS's robot.yaml without its leg_layout, loaded: the layout derived at load."""
    return load_robot_config(without_leg_layout(tmp_path_factory.mktemp("talos"), TALOS_DIR))


def test_a_leg_layout_left_out_is_the_one_robot_init_wrote(talos_derived):
    """robots/talos/robot.yaml's leg_layout was written by `stepover robot init` from the
    right shank's collision geometry; left out, the loader derives the same points."""
    written = load_robot_config(TALOS_DIR / "robot.yaml").leg_layout
    derived = talos_derived.leg_layout
    for part in ("shin", "calf"):
        assert np.shape(getattr(derived, part)) == np.shape(getattr(written, part))
        assert np.array(getattr(derived, part)) == pytest.approx(
            np.array(getattr(written, part)), abs=1e-6)


def test_a_derived_leg_layout_plans_the_same_motion(talos_derived):
    """samples/talos-10x5.yaml planned with the derived layout and with the written one: the
    same joint angles (the layout bounds the shin and calf clearances, eqs. (2)-(4))."""
    from stepover_cli import plan

    derived = plan("talos-10x5", robot=talos_derived).motion
    written = plan("talos-10x5", robot="talos").motion
    assert derived.joints.shape == written.joints.shape
    assert np.abs(derived.joints - written.joints).max() <= 1e-9


def test_a_shank_without_collision_geometry_needs_a_leg_layout(tmp_path):
    """HRP-2's URDF with the right shank's <collision> shapes taken out: robot.yaml without
    leg_layout is refused naming the field and the link, one line, exit 2 on the command
    line."""
    tree = ElementTree.parse(HRP2_DIR / "hrp2.urdf")
    shank = tree.getroot().find("link[@name='RLEG_LINK3']")
    for collision in shank.findall("collision"):
        shank.remove(collision)
    tree.write(tmp_path / "bare-shank.urdf")
    path = without_leg_layout(tmp_path, HRP2_DIR, str(tmp_path / "bare-shank.urdf"))
    with pytest.raises(InputError) as err:
        load_robot_config(path)
    message = str(err.value)
    assert message.startswith(f"{path}: leg_layout: expected") and "RLEG_LINK3" in message
    done = subprocess.run([sys.executable, "-m", "stepover_cli", "plan", "paper-15x5",
                           "--robot", str(path), "-o", str(tmp_path / "motion")],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 2, done.stderr
    assert done.stderr.strip().splitlines() == [f"stepover: {message}"], done.stderr
    assert not (tmp_path / "motion").exists()
