"""A sole frame the URDF lacks, made from robot.yaml's ``sole: {link, offset}``: HRP-2 rebuilt
without its sole links stands, reaches and plans as HRP-2 with them."""

import numpy as np
import pinocchio as pin
import pytest

from stepover_cli.config import Profile
from stepover_cli.config.obstacle import Obstacle
from stepover_cli.errors import InputError
from stepover_cli.planner.pipeline import plan_motion
from stepover_cli.planner.robot_fit import fitted
from stepover_cli.robot.discovery import discover
from stepover_cli.robot.posture import frame_placements, half_sitting_joints, stand

from .conftest import SOLE_OFFSET


def random_configurations(robot, count: int, seed: int) -> np.ndarray:
    """Configurations (count, nq) with every joint uniform in its range, the root placed at
    random."""
    model = robot.model
    rng = np.random.default_rng(seed)
    low = np.nan_to_num(model.lowerPositionLimit, neginf=-1.0)
    high = np.nan_to_num(model.upperPositionLimit, posinf=1.0)
    return np.array([pin.normalize(model, rng.uniform(np.maximum(low, -1.0),
                                                      np.minimum(high, 1.0)))
                     for _ in range(count)])


def test_the_made_sole_frame_is_where_the_urdfs_was(soleless_hrp2, hrp2):
    """On random configurations the frame made on the ankle link 0.105 m below it has the
    placement of HRP-2's own sole link (both robots have the same joints in the same order)."""
    q = random_configurations(hrp2, 20, seed=3)
    for side in ("right", "left"):
        made = soleless_hrp2.model.frames[soleless_hrp2.legs[side].sole_frame]
        assert made.type == pin.FrameType.OP_FRAME and made.name == f"{side}_leg_sole"
        xyz, rot = frame_placements(soleless_hrp2, q, [soleless_hrp2.legs[side].sole_frame])
        want_xyz, want_rot = frame_placements(hrp2, q, [hrp2.legs[side].sole_frame])
        assert np.abs(xyz - want_xyz).max() < 1e-12 and np.abs(rot - want_rot).max() < 1e-12
    assert soleless_hrp2.legs["right"].ankle_height == pytest.approx(0.105, abs=1e-12)
    assert soleless_hrp2.legs["right"].closed_form


def test_a_sole_frame_made_on_a_missing_link_or_over_a_urdf_frame_is_refused(tmp_path):
    import yaml

    from stepover_cli.config import load_robot_config
    from stepover_cli.robot import load_robot

    from .conftest import soleless_robot_dir

    directory = soleless_robot_dir(tmp_path)
    config = yaml.safe_load((directory / "robot.yaml").read_text())
    config["right_leg"]["sole"]["link"] = "RLEG_LINK9"
    (directory / "robot.yaml").write_text(yaml.safe_dump(config))
    with pytest.raises(InputError, match=r"right_leg\.sole\.link: expected a link of the URDF"):
        load_robot(load_robot_config(directory / "robot.yaml"))
    config["right_leg"]["sole"]["link"] = "RLEG_LINK5"
    config["right_leg"]["sole_frame"] = "RLEG_LINK4"
    (directory / "robot.yaml").write_text(yaml.safe_dump(config))
    with pytest.raises(InputError, match=r"right_leg\.sole_frame: expected the name of the "
                                         r"frame sole makes"):
        load_robot(load_robot_config(directory / "robot.yaml"))


def test_robot_init_makes_the_sole_frame_a_urdf_without_sole_links_lacks(soleless_hrp2):
    """Without a link named like "sole", robot init places the sole frame on the ankle link
    beneath the ankle, at the bottom of the foot's collision box: HRP-2's 0.105 m."""
    found = discover(soleless_hrp2.config.urdf_path)
    for side, prefix in (("right", "R"), ("left", "L")):
        leg = found.robot_yaml[f"{side}_leg"]
        assert leg["sole"]["link"] == f"{prefix}LEG_LINK5"
        assert leg["sole"]["offset"] == pytest.approx(SOLE_OFFSET, abs=1e-9)
        assert leg["sole_frame"] == f"{side}_leg_sole"
    assert found.robot_yaml["ankle_height"] == pytest.approx(0.105, abs=1e-9)
    assert any(g.field == "right_leg.sole" for g in found.guesses)
    assert 0.75 < found.com_height < 0.85


def test_a_robot_whose_sole_frames_are_made_plans_as_the_one_with_sole_links(soleless_hrp2,
                                                                             hrp2):
    """A 0.10 m x 0.05 m obstacle: the same double support and the same joint angles, to
    the solvers' rounding, as HRP-2's with its URDF's sole links."""
    obstacle = Obstacle(height=0.10, width=0.05, length=1.0, position=(0.8, 0.0), yaw=0.0)
    made = plan_motion(soleless_hrp2, obstacle, fitted(Profile(), soleless_hrp2)[0])
    own = plan_motion(hrp2, obstacle, fitted(Profile(), hrp2)[0])
    assert made.double_support.step_length == pytest.approx(own.double_support.step_length)
    assert np.abs(made.motion.joints - own.motion.joints).max() < 1e-9
    standing = stand(soleless_hrp2, half_sitting_joints(soleless_hrp2))
    soles, _ = frame_placements(soleless_hrp2, standing[None],
                                [soleless_hrp2.legs[s].sole_frame for s in ("right", "left")])
    assert soles[0, :, 2] == pytest.approx(0.0, abs=1e-9)   # standing on its made soles
