"""The upper-body joints by role, found from their axes: turning the chest yaw turns the
upper body about the vertical, turning a shoulder pitch swings the hand in the sagittal
plane, whatever place robot.yaml lists them in."""

import dataclasses
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.config import Profile, load_robot_config, resolve_robot
from stepover_cli.errors import InputError
from stepover_cli.planner.robot_fit import fitted
from stepover_cli.robot import load_robot

HRP2_DIR = Path(__file__).resolve().parents[2] / "robots" / "hrp2"


def turned(robot, joint: str, angle: float, frame: str) -> tuple[pin.SE3, pin.SE3]:
    """The placement of ``frame`` at zero angles and with ``joint`` turned by ``angle``."""
    model = robot.model
    data = model.createData()
    out = []
    for a in (0.0, angle):
        q = pin.neutral(model)
        q[model.joints[model.getJointId(joint)].idx_q] = a
        pin.framesForwardKinematics(model, data, q)
        out.append(data.oMf[model.getFrameId(frame)].copy())
    return out[0], out[1]


def reversed_upper_body(config: dict) -> None:
    """The chest and the arms listed from the other end (their angles with them)."""
    for group in ("chest", "right_arm", "left_arm"):
        config[group] = config[group][::-1]
        config["half_sitting_deg"][group] = config["half_sitting_deg"][group][::-1]


def test_chest_and_shoulders_listed_out_of_order_keep_their_roles(hrp2_yaml):
    robot = load_robot(load_robot_config(hrp2_yaml(reversed_upper_body)))
    assert robot.chest_joint("yaw") == "CHEST_JOINT0"
    assert robot.chest_joint("pitch") == "CHEST_JOINT1"
    assert robot.shoulder_pitch_joints == ("RARM_JOINT0", "LARM_JOINT0")
    before, after = turned(robot, robot.chest_joint("yaw"), 0.3, "HEAD_LINK1")
    assert after.rotation[:, 2] == pytest.approx(before.rotation[:, 2], abs=1e-12)   # about z
    heading = np.arctan2(after.rotation[1, 0], after.rotation[0, 0])
    assert heading == pytest.approx(0.3, abs=1e-12)
    for shoulder, hand in zip(robot.shoulder_pitch_joints, ("RARM_LINK6", "LARM_LINK6")):
        before, after = turned(robot, shoulder, 0.5, hand)
        assert after.translation[1] == pytest.approx(before.translation[1], abs=1e-12)
        assert after.translation[0] < before.translation[0]  # positive pitch: hand backwards
        assert abs(after.translation[0] - before.translation[0]) > 0.1


def test_a_chest_with_two_yaw_joints_is_refused(hrp2_yaml):
    def two_yaws(config):
        config["chest"] = ["CHEST_JOINT0", "HEAD_JOINT0"]

    with pytest.raises(InputError, match=r"chest: expected at most one joint turning about z "
                                         r"\(yaw\) and one about y \(pitch\).*2 chest joints "
                                         r"turn about z \(CHEST_JOINT0, HEAD_JOINT0\)"):
        load_robot(load_robot_config(hrp2_yaml(two_yaws)))


def yaw_only_chest(config):
    """HRP-2 with a chest of its yaw joint alone (Romeo's: TrunkYaw); the pitch joint in no
    group, held at its zero."""
    config["chest"] = ["CHEST_JOINT0"]
    config["half_sitting_deg"]["chest"] = [0.0]


def test_a_chest_with_only_a_yaw_turns_the_waist_back_and_refuses_a_chest_pitch(hrp2_yaml):
    """The yaw-only chest counter-rotates the upper body (the head keeps facing the feet
    while the root turns); a profile pitching the chest is refused for it, naming the field,
    and the planner's upper body refuses a chest-pitch profile rather than drop it."""
    from stepover_cli.planner.pipeline import upper_body_joints
    from stepover_cli.planner.trajectories import BodyMotion

    robot = load_robot(load_robot_config(hrp2_yaml(yaw_only_chest)))
    assert robot.chest_joint("yaw") == "CHEST_JOINT0" and robot.chest_joint("pitch") is None
    fitted(Profile(), robot)                                      # the paper's pitch: 0
    fitted(Profile(), robot, 0.20)                # below the towering rule's blend
    with pytest.raises(InputError, match=r"step_over\.towering\.chest_pitch_deg: expected 0"):
        fitted(Profile(), robot, 0.22)
    pitched = Profile()
    pitched = dataclasses.replace(pitched, step_over=dataclasses.replace(
        pitched.step_over, chest_pitch=np.radians(5.0)))
    with pytest.raises(InputError, match=r"step_over\.chest_pitch_deg: expected 0: hrp2's "
                                         r"chest has no pitch joint.*got 5\.0$"):
        fitted(pitched, robot)
    n, turn = 3, np.array([0.0, 0.2, 0.4])
    body = BodyMotion(root_height=np.full(n, 0.6), root_yaw=turn, waist_rotation=turn,
                      chest_yaw=-turn, chest_pitch=np.zeros(n), arm_pitch=np.zeros(n))
    joints = upper_body_joints(robot, body, n)
    model, data = robot.model, robot.model.createData()
    for k in range(n):
        q = pin.neutral(model)
        q[3:7] = pin.Quaternion(pin.utils.rpyToMatrix(0.0, 0.0, turn[k])).coeffs()
        q[robot.pos_index] = joints[k]
        pin.framesForwardKinematics(model, data, q)
        head = data.oMf[model.getFrameId("HEAD_LINK1")].rotation
        assert np.arctan2(head[1, 0], head[0, 0]) == pytest.approx(0.0, abs=1e-12)
    with pytest.raises(ValueError, match="no chest pitch joint"):
        upper_body_joints(robot, dataclasses.replace(body, chest_pitch=np.full(n, 0.1)), n)


def test_a_robot_without_chest_joints_refuses_the_waist_turn(hrp2_yaml):
    """No chest yaw to turn the upper body back: the paper's 25 deg waist turn is refused,
    then its tall obstacles' 35 deg; with both at 0 the profile fits."""
    def no_chest(config):
        config["chest"] = []
        del config["half_sitting_deg"]["chest"]

    robot = load_robot(load_robot_config(hrp2_yaml(no_chest)))
    assert robot.chest == {}
    profile = Profile()
    with pytest.raises(InputError, match=r"step_over\.waist_yaw_deg: expected 0: hrp2's "
                                         r"chest has no yaw joint"):
        fitted(profile, robot)
    over = dataclasses.replace(profile.step_over, waist_yaw=0.0)
    with pytest.raises(InputError, match=r"step_over\.tall\.waist_yaw_deg: expected 0"):
        fitted(dataclasses.replace(profile, step_over=over), robot)
    over = dataclasses.replace(over, tall=dataclasses.replace(over.tall, waist_yaw=0.0))
    fitted(dataclasses.replace(profile, step_over=over), robot)


def tilted_joint_model(axis: np.ndarray) -> tuple[pin.Model, pin.Data, int]:
    """A root and one revolute joint turning about ``axis`` (3,), at zero angles."""
    model = pin.Model()
    joint = model.addJoint(0, pin.JointModelRevoluteUnaligned(*axis), pin.SE3.Identity(), "j")
    model.appendBodyToJoint(joint, pin.Inertia.FromSphere(1.0, 0.1), pin.SE3.Identity())
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    return model, data, joint


@pytest.mark.parametrize("tilt_deg, about, axis", [
    (10.0, "x", "x"),     # G1's hip roll: 10.0 deg off x, in the x-z plane
    (26.5, "y", "y"),     # Romeo's shoulder pitch, 26.5 deg off y
    (29.0, "z", "z"),
    (31.0, "x", None),    # 31 deg off x is 59 deg off the next axis: not clearly nearer x
    (45.0, "y", None),
])
def test_a_tilted_axis_turns_about_its_nearest_world_axis_when_clearly_nearest(
        tilt_deg, about, axis):
    """An axis tilted ``tilt_deg`` off ``about`` (towards the next axis) takes that axis's
    role up to 30 deg (then twice as near to it as to any other), none beyond; the sign
    says which way a positive angle turns, the tilt is measured."""
    from stepover_cli.robot.roles import role_joint, world_axis

    k = "xyz".index(about)
    tilt = np.radians(tilt_deg)
    for sign in (1.0, -1.0):
        direction = np.zeros(3)
        direction[k], direction[(k + 1) % 3] = sign * np.cos(tilt), np.sin(tilt)
        model, data, joint = tilted_joint_model(direction)
        assert world_axis(model, data, joint) == axis
        if axis is not None:
            found = role_joint(model, data, joint)
            assert found.sign == sign and found.tilt_deg == pytest.approx(tilt_deg, abs=1e-9)


def test_talos_has_no_shoulder_pitch_and_the_arm_swing_is_refused():
    """TALOS's shoulder joints turn about z and x; its first joint about y is the elbow,
    0.27 m below the shoulder. The paper profile's arm swing is refused on it, the talos
    profile (arm_motion: false) fits it."""
    from stepover_cli.config import resolve_profile

    talos = load_robot(resolve_robot("talos"))
    assert talos.shoulder_pitch_joints == ()
    assert {role: joint.name for role, joint in talos.chest.items()} == {
        "yaw": "torso_1_joint", "pitch": "torso_2_joint"}
    with pytest.raises(InputError, match=r"step_over\.arm_motion: expected false: talos's "
                                         r"shoulders have no pitch joint"):
        fitted(Profile(), talos)
    profile, _ = fitted(resolve_profile("talos"), talos)
    assert not profile.step_over.arm_motion


def test_leg_joints_listed_out_of_their_roles_order_are_refused(hrp2_yaml):
    """robot.yaml lists a leg hip yaw, roll, pitch, knee, ankle pitch, roll; HRP-2's right
    leg with its hip pitch and knee swapped would bound the hip by the knee's q_min."""
    def swapped(config):
        joints = config["right_leg"]["joints"]
        joints[2], joints[3] = joints[3], joints[2]

    with pytest.raises(InputError, match=r"right_leg\.joints: expected the joints in the order "
                                         r"hip yaw, hip roll, hip pitch, knee"):
        load_robot(load_robot_config(hrp2_yaml(swapped)))
