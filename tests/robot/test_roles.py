"""The upper-body joints by role, found from their axes: turning the chest yaw turns the
upper body about the vertical, turning a shoulder pitch swings the hand in the sagittal
plane, whatever place robot.yaml lists them in."""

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


def test_a_chest_without_a_pitch_joint_is_refused(hrp2_yaml):
    def two_yaws(config):
        config["chest"] = ["CHEST_JOINT0", "HEAD_JOINT0"]

    with pytest.raises(InputError, match=r"chest: expected one joint turning about z \(yaw\) "
                                         r"and one about y \(pitch\)"):
        load_robot(load_robot_config(hrp2_yaml(two_yaws)))


def test_talos_has_no_shoulder_pitch_and_the_arm_swing_is_refused():
    """TALOS's shoulder joints turn about z and x; its first joint about y is the elbow,
    0.27 m below the shoulder. The paper profile's arm swing is refused on it, the talos
    profile (arm_motion: false) fits it."""
    from stepover_cli.config import resolve_profile

    talos = load_robot(resolve_robot("talos"))
    assert talos.shoulder_pitch_joints == ()
    assert talos.chest == {"yaw": "torso_1_joint", "pitch": "torso_2_joint"}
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
