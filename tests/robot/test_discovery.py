"""`stepover robot init`: what a humanoid's URDF says about the robot, checked against the
hand-written HRP-2 robot.yaml, on TALOS (example-robot-data), and refused where it cannot
hold."""

import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import shapely

from stepover_cli.config import load_robot_config
from stepover_cli.config.yaml_input import read_yaml
from stepover_cli.errors import InputError
from stepover_cli.robot.discovery import HALF_SITTING_REACH, discover

ROOT = Path(__file__).resolve().parents[2]
HRP2 = ROOT / "robots" / "hrp2"


def talos_files() -> tuple[Path, Path]:
    share = [Path(p) / "cmeel.prefix" / "share" / "example-robot-data" / "robots" / "talos_data"
             for p in sys.path]
    folder = next((f for f in share if f.is_dir()), None)
    if folder is None:
        pytest.fail("example-robot-data is a dependency: TALOS's URDF is not installed")
    return folder / "robots" / "talos_reduced.urdf", folder / "srdf" / "talos.srdf"


@pytest.fixture(scope="module")
def hrp2_found():
    return discover(HRP2 / "hrp2.urdf")


def test_hrp2_as_its_robot_yaml_describes_it(hrp2_found):
    """Every field robot.yaml states as a fact of the URDF is found again: the legs' joints in
    their roles, the shank links and soles, the sole rectangle, the ankle height, the chest,
    head and arms."""
    written = read_yaml(HRP2 / "robot.yaml")
    found = hrp2_found.robot_yaml
    for field in ("right_leg", "left_leg", "chest", "head", "right_arm", "left_arm"):
        assert found[field] == written[field], field
    assert found["sole"] == pytest.approx(written["sole"])
    assert found["ankle_height"] == pytest.approx(written["ankle_height"])
    assert set(found["joint_names"]) == set(written["joint_names"])
    assert hrp2_found.mass == pytest.approx(58.0)
    assert hrp2_found.massless_links == ()


def test_the_shank_outline_holds_the_hand_written_leg_layout(hrp2_found):
    """The leg layout of robot.yaml (Guan et al.'s points) lies within the outline found
    from the shank's collision geometry, or within its 2 mm simplification of it, and the
    outline's front (shin) is ahead of its back (calf)."""
    layout = hrp2_found.robot_yaml["leg_layout"]
    outline = shapely.Polygon(layout["shin"] + layout["calf"][1:-1])
    written = read_yaml(HRP2 / "robot.yaml")["leg_layout"]
    for point in written["shin"] + written["calf"]:
        assert outline.buffer(0.002).contains(shapely.Point(point)), point
    assert np.mean(np.array(layout["shin"])[:, 0]) > 0.0 > np.mean(np.array(layout["calf"])[:, 0])
    assert layout["shin"][-1] == layout["calf"][0] and layout["calf"][-1] == layout["shin"][0]


def test_the_computed_half_sitting_stands_the_ankle_beneath_the_hip_foot_flat(hrp2_found):
    robot = hrp2_found.robot_yaml
    model = pin.buildModelFromUrdf(str(HRP2 / "hrp2.urdf"), pin.JointModelFreeFlyer())
    data = model.createData()
    q = pin.neutral(model)
    for name, deg in zip(robot["right_leg"]["joints"], robot["half_sitting_deg"]["leg"]):
        q[model.joints[model.getJointId(name)].idx_q] = math.radians(deg)
    pin.framesForwardKinematics(model, data, q)
    hip = data.oMi[model.getJointId(robot["right_leg"]["joints"][2])].translation
    ankle = data.oMi[model.getJointId(robot["right_leg"]["joints"][4])].translation
    sole = data.oMf[model.getFrameId(robot["right_leg"]["sole_frame"])]
    assert ankle[:2] == pytest.approx(hip[:2], abs=1e-6)  # angles kept to 1e-6 deg
    assert np.linalg.norm(hip - ankle) == pytest.approx(HALF_SITTING_REACH * 0.6, abs=1e-6)
    assert sole.rotation == pytest.approx(np.eye(3), abs=1e-6)
    assert 0.75 < hrp2_found.com_height < 0.85


def test_talos_from_its_urdf_and_srdf():
    """TALOS (PAL Robotics; example-robot-data): the same leg roles in the same order, its
    soles and shanks, its half-sitting from the SRDF, 90.27 kg; its arms begin with a joint
    about z, which is reported (the step-over's arm swing turns the first arm joint)."""
    urdf, srdf = talos_files()
    found = discover(urdf, srdf)
    robot = found.robot_yaml
    assert robot["left_leg"]["joints"] == [f"leg_left_{i}_joint" for i in range(1, 7)]
    assert robot["right_leg"]["sole_frame"] == "right_sole_link"
    assert robot["right_leg"]["shank_link"] == "leg_right_4_link"
    assert robot["chest"] == ["torso_1_joint", "torso_2_joint"]
    assert robot["ankle_height"] == pytest.approx(0.107)
    assert robot["half_sitting_deg"]["leg"][3] == pytest.approx(math.degrees(0.859395))
    assert found.mass == pytest.approx(90.272192)
    assert {g.field for g in found.guesses} >= {"right_arm", "left_arm", "sole", "leg_layout"}
    assert not any("arms come within" in g.reason for g in found.guesses)   # SRDF's posture
    assert 0.8 < found.com_height < 0.95


def test_feet_that_would_rock_or_stand_off_the_sole_frame_are_reported():
    """TALOS's mesh foot (talos_reduced.urdf) stands on 61 % of its rectangle and rocks in
    simulation; the box foot (talos_reduced_box.urdf) stands flat, 3 mm below the sole frame;
    HRP-2's box foot flat on its sole frame."""
    urdf, srdf = talos_files()
    mesh = discover(urdf, srdf).guesses
    box = discover(urdf.with_name("talos_reduced_box.urdf"), srdf).guesses
    hrp2 = discover(HRP2 / "hrp2.urdf").guesses
    assert any("stands on 61% of its rectangle" in g.reason for g in mesh)
    assert not any("stands on" in g.reason for g in box + hrp2)
    assert [g.reason for g in box if g.field == "ankle_height"] == [
        "the foot's collision geometry reaches 3.0 mm below the sole frame: the simulated "
        "robot stands that much higher than planned"]
    assert not any(g.field == "ankle_height" for g in mesh + hrp2)


def test_a_leg_of_five_joints_is_refused(tmp_path):
    text = (HRP2 / "hrp2.urdf").read_text()
    start = text.index('<joint name="RLEG_JOINT5"')
    text = text[:start] + text[start:].replace('type="revolute"', 'type="fixed"', 1)
    urdf = tmp_path / "five.urdf"
    urdf.write_text(text)
    (tmp_path / "meshes").symlink_to(HRP2 / "meshes")
    with pytest.raises(InputError, match=r"right leg.*six revolute joints.*5: RLEG_JOINT0"):
        discover(urdf)


def test_robot_init_writes_a_robot_directory_the_planner_loads(tmp_path):
    out = tmp_path / "my-robot"
    done = subprocess.run([sys.executable, "-m", "stepover_cli", "robot", "init",
                           str(HRP2 / "hrp2.urdf"), "-o", str(out), "--name", "mine"],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert "check leg_layout" in done.stdout and "58.00 kg" in done.stdout
    config = load_robot_config(out / "robot.yaml")
    assert config.name == "mine" and config.urdf_path == (HRP2 / "hrp2.urdf").resolve()


def test_robot_init_of_a_missing_urdf_is_a_one_line_input_error(tmp_path):
    done = subprocess.run([sys.executable, "-m", "stepover_cli", "robot", "init",
                           str(tmp_path / "none.urdf"), "-o", str(tmp_path / "out")],
                          capture_output=True, text=True, check=False)
    assert done.returncode == 2 and len(done.stderr.strip().splitlines()) == 1
    assert "none.urdf" in done.stderr and not (tmp_path / "out").exists()


def test_legs_of_another_joint_order_get_their_roles_from_their_axes(jvrc1_ordered):
    """HRP-2 rebuilt with JVRC-1's leg chain (hip pitch, roll, yaw from the waist; a knee
    offset): every joint gets the role its axis and place give it, as its robot.yaml lists
    them, and the half-sitting found still bends the knee forward with the foot flat."""
    found = discover(jvrc1_ordered.config.urdf_path).robot_yaml
    for side in ("right", "left"):
        assert tuple(found[f"{side}_leg"]["joints"]) == jvrc1_ordered.config.leg(side).joints
    hip_pitch, knee, ankle_pitch = (found["half_sitting_deg"]["leg"][i] for i in (2, 3, 4))
    assert knee > 0.0 > hip_pitch and hip_pitch + knee + ankle_pitch == pytest.approx(0.0)


def test_arms_hanging_against_the_thighs_are_reported(hrp2_found):
    """Without an SRDF the arms hang at zero: HRP-2's hands come 8.5 mm from its thighs
    (its published half-sitting keeps them 87 mm away), which robot init reports."""
    near = [g.reason for g in hrp2_found.guesses if "arms come within" in g.reason]
    assert len(near) == 1 and "RARM_LINK5_0 / RLEG_LINK2_0 (8 mm)" in near[0]


def half_sitting_srdf(path: Path, angles_deg: dict[str, float]) -> Path:
    """An SRDF whose "half_sitting" group state holds ``angles_deg`` (converted to rad)."""
    joints = "\n".join(f'    <joint name="{name}" value="{math.radians(deg)!r}"/>'
                       for name, deg in angles_deg.items())
    path.write_text(f'<robot name="hrp2">\n  <group_state name="half_sitting" group="all">\n'
                    f'{joints}\n  </group_state>\n</robot>\n')
    return path


@pytest.mark.parametrize("left, fields", [
    ([-1.0, 2.0, -27.0, 52.0, -25.0, -2.0], {"right_leg", "left_leg"}),
    ([1.0, -2.0, -26.0, 50.0, -24.0, 2.0], {"leg"}),
])
def test_the_legs_half_sitting_goes_through_robot_init_side_by_side(tmp_path, left, fields):
    """An SRDF posture that is not the same on both legs comes back from robot init and
    robot.yaml leg by leg (to robot.yaml's 1e-6 deg); the same on both is one leg list."""
    from stepover_cli.api import init_robot

    right = [1.0, -2.0, -26.0, 50.0, -24.0, 2.0]
    angles = {**{f"RLEG_JOINT{i}": a for i, a in enumerate(right)},
              **{f"LLEG_JOINT{i}": a for i, a in enumerate(left)}}
    srdf = half_sitting_srdf(tmp_path / "hrp2.srdf", angles)
    init_robot(HRP2 / "hrp2.urdf", tmp_path / "robot", srdf)
    written = read_yaml(tmp_path / "robot" / "robot.yaml")["half_sitting_deg"]
    assert fields <= set(written) and not ({"leg", "right_leg", "left_leg"} - fields) & set(written)
    posture = load_robot_config(tmp_path / "robot" / "robot.yaml").half_sitting()
    for name, deg in angles.items():
        assert math.degrees(posture[name]) == pytest.approx(deg, abs=1e-6), name
