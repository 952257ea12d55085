"""`stepover robot init`: what a humanoid's URDF says about the robot, checked against the
hand-written HRP-2 robot.yaml, on TALOS (example-robot-data), and refused where it cannot
hold."""

import math
import subprocess
import sys
from dataclasses import replace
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


def example_robot(*parts: str) -> Path:
    """A file of the installed example-robot-data package (a dependency), under robots/."""
    share = [Path(p) / "cmeel.prefix" / "share" / "example-robot-data" / "robots" for p in sys.path]
    folder = next((f for f in share if f.is_dir()), None)
    if folder is None:
        pytest.fail("example-robot-data is a dependency: its robots are not installed")
    return folder.joinpath(*parts)


G1 = ("g1_description", "urdf", "g1_29dof_rev_1_0.urdf")
ROMEO = ("romeo_description", "urdf", "romeo_small.urdf")
ROMEO_SRDF = ("romeo_description", "srdf", "romeo.srdf")
ICUB = ("icub_description", "robots", "icub_reduced.urdf")
ICUB_SRDF = ("icub_description", "srdf", "icub.srdf")
G1_LEG = [f"{{}}_{j}_joint" for j in ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch",
                                      "ankle_roll")]
ROMEO_LEG = [f"{{}}{j}" for j in ("HipYaw", "HipRoll", "HipPitch", "KneePitch", "AnklePitch",
                                  "AnkleRoll")]


@pytest.fixture(scope="module", params=["g1", "romeo"])
def humanoid(request, tmp_path_factory):
    """Unitree G1 and Aldebaran's Romeo (example-robot-data) through robot init: its
    discovery and the robot the planner loads from the robot.yaml written."""
    from stepover_cli.api import init_robot
    from stepover_cli.robot import load_robot

    urdf, srdf, leg, sides = {
        "g1": (example_robot(*G1), None, G1_LEG, {"right": "right", "left": "left"}),
        "romeo": (example_robot(*ROMEO), example_robot(*ROMEO_SRDF), ROMEO_LEG,
                  {"right": "R", "left": "L"})}[request.param]
    out = tmp_path_factory.mktemp(request.param) / "robot"
    found = init_robot(urdf, out, srdf, name=request.param)
    robot = load_robot(load_robot_config(out / "robot.yaml"))
    return request.param, found, robot, {s: [j.format(p) for j in leg] for s, p in sides.items()}


def test_g1_and_romeo_go_through_robot_init_with_their_legs_by_role(humanoid):
    """Each leg's joints by role, as their names say; the soles the lowest frames of the
    robot at zero angles, straight beneath the ankles, the left one on the +y side."""
    name, found, robot, legs = humanoid
    model, data = robot.model, robot.model.createData()
    pin.framesForwardKinematics(model, data, pin.neutral(model))
    lowest = min(data.oMf[f].translation[2] for f in range(len(model.frames)))
    for side, joints in legs.items():
        assert list(robot.config.leg(side).joints) == joints
        leg = robot.legs[side]
        sole = data.oMf[leg.sole_frame].translation
        ankle = data.oMi[model.getJointId(robot.config.leg(side).joint("ankle_roll"))].translation
        assert sole[2] == pytest.approx(lowest, abs=1e-3)
        assert sole[:2] == pytest.approx(ankle[:2], abs=1e-6)
        assert np.sign(sole[1]) == (1.0 if side == "left" else -1.0)
        assert ankle[2] - sole[2] == pytest.approx(robot.config.ankle_height, abs=1e-6)


def test_g1_s_tilted_hips_are_reported_and_solved_numerically(humanoid):
    """G1's hip roll and yaw axes are tilted 10.0 deg off x and z (its design): their roles
    still follow, the tilt is a guess to check, and the closed-form IK, whose axes are
    aligned, gives way to the numerical one; its three waist joints give the chest's yaw and
    pitch, the roll in between held. Romeo's chest is a yaw alone: no chest pitch, said."""
    name, found, robot, _ = humanoid
    reasons = [g.reason for g in found.guesses]
    if name == "g1":
        for side in ("right", "left"):
            assert any(f"{side}_hip_roll_joint (hip roll) turns about an axis 10.0 deg off x"
                       in r for r in reasons)
            assert not robot.legs[side].closed_form
        assert {r: j.name for r, j in robot.chest.items()} == {
            "yaw": "waist_yaw_joint", "pitch": "waist_pitch_joint"}
        assert any(r.startswith("waist_roll_joint: no role") for r in reasons)
        assert not robot.config.head and any(g.field == "head" for g in found.guesses)
    else:
        assert {r: j.name for r, j in robot.chest.items()} == {"yaw": "TrunkYaw"}
        assert any("no chest joint turns about y" in r for r in reasons)
    assert robot.shoulder_pitch_joints == {
        "g1": ("right_shoulder_pitch_joint", "left_shoulder_pitch_joint"),
        "romeo": ("RShoulderPitch", "LShoulderPitch")}[name]


def test_the_shoulder_pitch_found_swings_the_arm_backwards(humanoid):
    """The arm swing turns each shoulder pitch along its axis (16 deg off y on G1, 26.5 on
    Romeo): from half-sitting, +0.3 rad of the swing takes the arm's last link backwards."""
    from stepover_cli.robot.posture import half_sitting_joints

    _, _, robot, _ = humanoid
    model, data = robot.model, robot.model.createData()
    arms = (robot.config.right_arm, robot.config.left_arm)
    for joint, arm in zip(robot.shoulder_pitches, arms):
        hand = model.frames[[f for f in range(len(model.frames))
                             if model.frames[f].parentJoint == model.getJointId(arm[-1])][0]]
        xs = []
        for swing in (0.0, 0.3):
            q = pin.neutral(model)
            q[robot.pos_index] = half_sitting_joints(robot)
            q[model.joints[model.getJointId(joint.name)].idx_q] += joint.sign * swing
            pin.framesForwardKinematics(model, data, q)
            xs.append(data.oMf[model.getFrameId(hand.name)].translation[0])
        assert xs[1] < xs[0] - 0.03, joint.name


def test_icub_s_root_facing_backwards_is_refused_not_swapped():
    """iCub's root frame points backwards (its SRDF stands it turned 180 deg about z, and its
    knees flex the ankle towards the root's +x): robot init refuses it, one error naming
    the leg, rather than take its left leg, on the root's -y side, for the right one."""
    from xml.etree import ElementTree

    state = ElementTree.parse(example_robot(*ICUB_SRDF)).getroot().find(
        "group_state[@name='half_sitting']/joint[@name='root_joint']")
    x, y, z, w = (float(v) for v in state.get("value").split()[3:])
    assert abs(z) == pytest.approx(1.0) and w == pytest.approx(0.0)     # 180 deg about z
    with pytest.raises(InputError, match=r"right leg: expected a robot facing the \+x axis of "
                                         r"its root frame.*l_knee flexes the ankle forwards"):
        discover(example_robot(*ICUB), example_robot(*ICUB_SRDF))


def test_a_robot_without_head_and_arms_goes_through_robot_init_and_plans(tmp_path):
    """HRP-2 built by the project's URDF builder with its legs and chest alone: robot init
    finds no head and no arms (reported, the arm swing with them) and the chest's yaw and
    pitch; the paper profile's arm swing is refused for it, and without it a 0.05 m x 0.05 m
    obstacle plans: the .pos columns are the legs and the chest, the chest yaw turns the
    upper body back against the waist rotation (the chest link keeps the feet's heading),
    and the motion keeps the knee bound and the safety box."""
    import yaml

    from stepover_cli import plan
    from stepover_cli.api import init_robot
    from stepover_cli.config import Profile
    from stepover_cli.robot.urdf_builder import load_params, write_robot

    params = load_params(HRP2 / "model.yaml")
    params["chains"] = [c for c in params["chains"] if c["prefix"] in ("LEG", "CHEST")]
    params.update(name="trunk", urdf_file="trunk.urdf")
    (tmp_path / "model.yaml").write_text(yaml.safe_dump(params), encoding="utf-8")
    found = init_robot(write_robot(tmp_path), tmp_path / "robot")
    assert {"head", "right_arm", "left_arm"} <= {g.field for g in found.guesses}
    config = load_robot_config(tmp_path / "robot" / "robot.yaml")
    assert config.chest == ("CHEST_JOINT0", "CHEST_JOINT1") and not config.right_arm
    obstacle = tmp_path / "low.yaml"
    obstacle.write_text("obstacle: {height: 0.05, width: 0.05, length: 1.0, position: [0.8, "
                        "0.0]}\n", encoding="utf-8")
    with pytest.raises(InputError, match=r"step_over\.arm_motion: expected false"):
        plan(obstacle, robot=config, profile=Profile())
    profile = Profile()
    profile = replace(profile, step_over=replace(profile.step_over, arm_motion=False))
    result = plan(obstacle, robot=config, profile=profile)
    motion = result.motion
    assert len(motion.joints[0]) == len(config.joint_names) == 14
    assert np.ptp(motion.waist_rotation) > np.radians(20.0)
    model, data = result.robot.model, result.robot.model.createData()
    chest_yaw = []
    for k in range(0, len(motion.times), 20):
        q = pin.neutral(model)
        q[:3] = motion.root_xyz[k]
        q[3:7] = pin.Quaternion(pin.utils.rpyToMatrix(*motion.root_rpy[k])).coeffs()
        q[result.robot.pos_index] = motion.joints[k]
        pin.framesForwardKinematics(model, data, q)
        rot = data.oMf[model.getFrameId("CHEST_LINK1")].rotation
        feet = np.angle(np.exp(1j * motion.feet_yaw["right"][k])
                        + np.exp(1j * motion.feet_yaw["left"][k]))
        chest_yaw.append(np.angle(np.exp(1j * (np.arctan2(rot[1, 0], rot[0, 0]) - feet))))
    assert np.abs(chest_yaw).max() < 1e-9
    knee = min(leg.min() for leg in motion.knee.values())
    assert knee >= config.knee_min
    assert result.plan.min_clearance_box >= 0.0


def test_a_knee_flexing_at_negative_angles_is_refused(tmp_path):
    """HRP-2 with its knees turning about -y, their range mirrored: the same leg, the same
    flexion backwards, but at negative angles, which the knee bound q_min (the knee's angle
    at least 15 deg) would read as a straight knee: robot init refuses it, naming the knee."""
    from tests.robot.conftest import hrp2_variant

    def flipped_knee(leg):
        knee = leg["joints"][3]
        knee["axis"] = [0, -1, 0]
        knee["limit_deg"] = [-knee["limit_deg"][1], -knee["limit_deg"][0]]

    built = hrp2_variant(tmp_path, "flipped", flipped_knee, lambda config: None)
    with pytest.raises(InputError, match=r"right leg: expected a knee flexing at positive "
                                         r"angles.*RLEG_JOINT3 flexes at negative angles "
                                         r"\(range -150 to 0 deg\)"):
        discover(built / "flipped.urdf")
