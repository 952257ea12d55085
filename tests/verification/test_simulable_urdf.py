"""PyBullet loads the robot the planner planned: a link without an inertial is massless in
both (the URDF specification's default), a massless root or a missing mesh is refused."""

from pathlib import Path

import pinocchio as pin
import pytest

from stepover_cli.config import packages, resolve_robot
from stepover_cli.errors import InputError
from stepover_cli.verification.bullet import pybullet
from stepover_cli.verification.simulable_urdf import check_simulable, simulable_urdf

HAND = '<link name="RARM_LINK6">'
"""HRP-2's right hand link (0.2 kg)."""


def _bullet_masses(urdf: Path) -> dict[str, float]:
    """The mass PyBullet loads for each link of ``urdf`` (kg, by link name, the root's too)."""
    client = pybullet.connect(pybullet.DIRECT)
    try:
        robot = pybullet.loadURDF(str(urdf), flags=pybullet.URDF_USE_INERTIA_FROM_FILE,
                                  physicsClientId=client)
        names = [pybullet.getBodyInfo(robot, physicsClientId=client)[0].decode()] + [
            pybullet.getJointInfo(robot, j, physicsClientId=client)[12].decode()
            for j in range(pybullet.getNumJoints(robot, physicsClientId=client))]
        return {name: pybullet.getDynamicsInfo(robot, k, physicsClientId=client)[0]
                for k, name in zip(range(-1, len(names) - 1), names)}
    finally:
        pybullet.disconnect(physicsClientId=client)


def _pinocchio_mass(urdf: Path) -> float:
    return pin.computeTotalMass(pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer()))


@pytest.fixture
def handless_hrp2(tmp_path) -> Path:
    """HRP-2's URDF in a folder of its own (its meshes linked), the right hand's inertial
    left out."""
    source = resolve_robot("hrp2").urdf_path
    text = source.read_text()
    hand = text.index(HAND)
    start, end = text.index("<inertial>", hand), text.index("</inertial>", hand)
    urdf = tmp_path / "robot.urdf"
    urdf.write_text(text[:start] + text[end + len("</inertial>"):])
    (tmp_path / "meshes").symlink_to(source.parent / "meshes")
    return urdf


def test_a_link_without_an_inertial_is_massless_in_pybullet_as_in_pinocchio(handless_hrp2):
    hrp2 = resolve_robot("hrp2").urdf_path
    assert _bullet_masses(handless_hrp2)["RARM_LINK6"] == 1.0, "PyBullet's own default"
    with simulable_urdf(handless_hrp2) as loaded:
        masses = _bullet_masses(loaded)
    assert masses["RARM_LINK6"] == 0.0
    assert sum(masses.values()) == pytest.approx(_pinocchio_mass(handless_hrp2), abs=1e-9)
    assert _pinocchio_mass(handless_hrp2) == pytest.approx(_pinocchio_mass(hrp2) - 0.2)
    assert not loaded.exists(), "the copy outlives its use"


def test_a_robot_whose_links_all_have_inertials_loads_from_its_own_file():
    urdf = resolve_robot("hrp2").urdf_path
    with simulable_urdf(urdf) as loaded:
        assert loaded == urdf


def test_unitree_g1_from_its_package_weighs_in_pybullet_what_pinocchio_reads():
    """G1's sensor links (IMUs, cameras) have no inertial; its meshes are found from the copy."""
    urdf = packages.resolve("package://example-robot-data/robots/g1_description/urdf/"
                            "g1_29dof_rev_1_0.urdf")
    if urdf is None:
        pytest.skip("example-robot-data without Unitree G1")
    check_simulable(urdf)
    with simulable_urdf(urdf) as loaded:
        masses = _bullet_masses(loaded)
    assert sum(masses.values()) == pytest.approx(_pinocchio_mass(urdf), abs=1e-6)
    assert masses["imu_in_pelvis"] == 0.0


@pytest.mark.parametrize("change, words", [
    (lambda text: text.replace("<inertial>", "<!-- -->", 1).replace("</inertial>", "", 1),
     r"link WAIST.*<inertial> on the root link.*fixes a massless base"),
    (lambda text: text.replace("meshes/shank_knee.obj", "meshes/no_such.obj"),
     r"link RLEG_LINK3.*collision meshes that exist.*meshes/no_such\.obj"),
])
def test_a_urdf_that_would_not_simulate_the_planned_robot_is_named(tmp_path, change, words):
    source = resolve_robot("hrp2").urdf_path
    urdf = tmp_path / "robot.urdf"
    urdf.write_text(change(source.read_text()))
    (tmp_path / "meshes").symlink_to(source.parent / "meshes")
    with pytest.raises(InputError, match=words):
        check_simulable(urdf)
    with pytest.raises(InputError, match=words), simulable_urdf(urdf):
        pass
