"""Robots with other leg chains than HRP-2's, built with the project's URDF builder from
HRP-2's description (robots/hrp2/model.yaml), so that no download is needed.

JVRC-1's legs run hip pitch, roll, yaw from the waist (HRP-2's: yaw, roll, pitch) and its
knee sits ahead of the hip and ankle. ``reordered_robot`` builds HRP-2 with its leg joints
in JVRC-1's order, each turning about its role's axis within its role's limits, the knee
``knee_offset`` (m) ahead of the hip and the ankle back below the hip; the links keep HRP-2's
masses and shapes, by their place in the chain.
"""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import yaml

from stepover_cli.config.robot_config import load_robot_config
from stepover_cli.robot import load_robot, root_rotation, solve_leg
from stepover_cli.robot.posture import frame_placements
from stepover_cli.robot.urdf_builder import load_params, write_robot

HRP2_DIR = Path(__file__).resolve().parents[2] / "robots" / "hrp2"
JVRC1_ORDER = ("hip_pitch", "hip_roll", "hip_yaw", "knee", "ankle_pitch", "ankle_roll")
"""JVRC-1's leg joints from the waist to the sole, by role."""
HRP2_ORDER = ("hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll")
"""HRP-2's leg joints from the waist to the sole: the roles of robot.yaml's order."""
JVRC1_KNEE_OFFSET = 0.02
"""m: how far the knee axis of the JVRC-1-ordered leg sits ahead of the hip and ankle."""
ROLE_FIELDS = ("axis", "limit_deg", "velocity", "effort")
"""What a joint takes from its role; the rest (offset, mass, shapes) is its chain place's."""


def hrp2_variant(directory: Path, name: str, edit_params, edit_config) -> Path:
    """HRP-2 built with the project's URDF builder after ``edit_params`` changed its
    model.yaml's leg chain and ``edit_config`` its robot.yaml's mapping (each called with the
    mapping to change): model.yaml, ``name``.urdf and robot.yaml written into ``directory``;
    returns the folder."""
    params = load_params(HRP2_DIR / "model.yaml")
    edit_params(next(chain for chain in params["chains"] if chain["prefix"] == "LEG"))
    params.update(name=name, urdf_file=f"{name}.urdf")
    directory.mkdir(parents=True, exist_ok=True)
    (directory / "model.yaml").write_text(yaml.safe_dump(params), encoding="utf-8")
    write_robot(directory)
    config = yaml.safe_load((HRP2_DIR / "robot.yaml").read_text(encoding="utf-8"))
    config.update(name=name, urdf=f"{name}.urdf")
    edit_config(config)
    (directory / "robot.yaml").write_text(yaml.safe_dump(config), encoding="utf-8")
    return directory


def reordered_robot(directory: Path, order: tuple[str, ...], knee_offset: float):
    """HRP-2 with its legs' joints in ``order`` from the waist and the knee ``knee_offset``
    (m) ahead: its model.yaml, URDF and robot.yaml written into ``directory``, loaded."""
    def reorder(leg):
        by_role = dict(zip(HRP2_ORDER, leg["joints"]))
        joints = [dict(place, **{field: by_role[role][field] for field in ROLE_FIELDS})
                  for place, role in zip(leg["joints"], order)]
        joints[3]["xyz"] = [knee_offset, 0.0, joints[3]["xyz"][2]]
        joints[4]["xyz"] = [-knee_offset, 0.0, joints[4]["xyz"][2]]
        leg["joints"] = joints

    def rename(config):
        for side in "RL":
            names = [f"{side}LEG_JOINT{order.index(role)}" for role in HRP2_ORDER]
            config[f"{'right' if side == 'R' else 'left'}_leg"]["joints"] = names

    built = hrp2_variant(directory, "reordered", reorder, rename)
    return load_robot(load_robot_config(built / "robot.yaml"))


@pytest.fixture(scope="session")
def jvrc1_ordered(tmp_path_factory):
    """HRP-2 with JVRC-1's leg order (hip pitch, roll, yaw) and knee offset."""
    return reordered_robot(tmp_path_factory.mktemp("jvrc1-ordered"), JVRC1_ORDER,
                           JVRC1_KNEE_OFFSET)


@pytest.fixture(scope="session")
def straight_pitch_first(tmp_path_factory):
    """HRP-2 with JVRC-1's leg order but straight legs (no knee offset): each joint turns
    about its role's axis and the leg is straight, yet the closed form does not hold."""
    return reordered_robot(tmp_path_factory.mktemp("straight-pitch-first"), JVRC1_ORDER, 0.0)


SOLE_OFFSET = (0.0, 0.0, -0.105)
"""m: HRP-2's sole frame in its ankle link's frame (robots/hrp2/model.yaml's end_frame)."""


def soleless_robot_dir(directory: Path) -> Path:
    """HRP-2 built without its sole links (RLEG_SOLE, LLEG_SOLE): its model.yaml and URDF
    written into ``directory`` with a robot.yaml that makes each sole frame on the ankle
    link, SOLE_OFFSET below it, as robot.yaml's ``sole: {link, offset}``."""
    def mount(config):
        for side in "RL":
            leg_config = config[f"{'right' if side == 'R' else 'left'}_leg"]
            del leg_config["sole_frame"]
            leg_config["sole"] = {"link": f"{side}LEG_LINK5", "offset": list(SOLE_OFFSET)}

    return hrp2_variant(directory, "soleless", lambda leg: leg.pop("end_frame"), mount)


@pytest.fixture(scope="session")
def soleless_hrp2(tmp_path_factory):
    """HRP-2 without sole links in its URDF, its sole frames made from robot.yaml."""
    directory = soleless_robot_dir(tmp_path_factory.mktemp("soleless"))
    return load_robot(load_robot_config(directory / "robot.yaml"))


def motion_q(result):
    """The configurations q (N, nq) of a planned motion: its root poses and joint angles."""
    robot, motion = result.robot, result.plan.motion
    q = np.tile(pin.neutral(robot.model), (len(motion.times), 1))
    q[:, :3] = motion.root_xyz
    for k, rpy in enumerate(motion.root_rpy):
        q[k, 3:7] = pin.Quaternion(pin.rpy.rpyToMatrix(*rpy)).coeffs()
    q[:, robot.pos_index] = motion.joints
    return q


def sole_round_trip(robot, side: str, q: np.ndarray, start: np.ndarray):
    """The leg IK solved from ``start`` (N, nq) for the soles of ``q`` (N, nq): the solution,
    the target sole poses and the poses the solution's angles put the sole at (world frame,
    positions (N, 3) and rotations (N, 3, 3))."""
    leg = robot.legs[side]
    xyz, rot = frame_placements(robot, q, [leg.sole_frame])
    solution = solve_leg(robot, side, start, root_rotation(start), xyz[:, 0], rot[:, 0])
    solved = start.copy()
    solved[:, list(leg.joint_q)] = solution.angles
    xyz2, rot2 = frame_placements(robot, solved, [leg.sole_frame])
    return solution, (xyz, rot), (xyz2, rot2)
