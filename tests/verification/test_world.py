"""The PyBullet world: the robot collides with itself, but not at rest and not across the
bodies of one joint; it is refused when PyBullet would simulate another robot than the
planner's (a mass PyBullet reads otherwise)."""

import numpy as np
import pytest

from stepover_cli.config import resolve_robot
from stepover_cli.errors import InputError
from stepover_cli.motion.record import ObstacleRecord, SafetyMargin
from stepover_cli.verification.bullet import pybullet
from stepover_cli.verification.simulable_urdf import check_simulable
from stepover_cli.verification.world import (
    MASS_TOLERANCE,
    MassDifference,
    build_world,
    joint_bodies,
    mass_differences,
    place_robot,
)

OBSTACLE = ObstacleRecord(position=(0.8, 0.0), yaw=0.0, height=0.15, width=0.05, length=1.0,
                          safety_margin=SafetyMargin(0.03, 0.03))


@pytest.fixture(scope="module")
def world():
    config = resolve_robot("hrp2")
    obstacle = ObstacleRecord(position=(0.8, 0.0), yaw=0.0, height=0.15, width=0.05,
                              length=1.0, safety_margin=SafetyMargin(0.03, 0.03))
    built = build_world(config.urdf_path, config, obstacle, 0.8, 0.001)
    yield built, config
    built.close()


def own_contacts(world, config, turn: dict[str, float]) -> set[tuple[str, str]]:
    """The pairs of the robot's links in contact at half-sitting with ``turn`` added (rad)."""
    posture = config.half_sitting()
    q = np.array([posture.get(n, 0.0) + turn.get(n, 0.0) for n in config.joint_names])
    place_robot(world, q, np.array([0.0, 0.0, 0.65]), np.zeros(3))
    pybullet.performCollisionDetection(physicsClientId=world.client)
    return {tuple(sorted((world.link_names[c[3] + 1], world.link_names[c[4] + 1])))
            for c in pybullet.getContactPoints(world.robot, world.robot,
                                               physicsClientId=world.client)}


def test_nothing_touches_at_half_sitting(world):
    assert own_contacts(*world, {}) == set()


def test_feet_turned_in_until_the_toes_cross_collide(world):
    contacts = own_contacts(*world, {"RLEG_JOINT0": 0.6, "LLEG_JOINT0": -0.6})
    assert ("LLEG_LINK5", "RLEG_LINK5") in contacts


def test_only_bodies_of_one_joint_are_left_unchecked(world):
    """The legs are always checked against each other and against the arms; what is left out
    lies within one multi-axis joint: the hip (waist, thigh), the ankle (shank, foot)."""
    built, config = world
    for a, b in built.unchecked:
        assert a[:4] == b[:4] or "WAIST" in (a, b) or "CHEST_LINK1" in (a, b), (a, b)
    pairs = joint_bodies(config.urdf_path)
    assert frozenset(("RLEG_LINK3", "RLEG_LINK5")) in pairs
    assert frozenset(("WAIST", "LLEG_LINK2")) in pairs
    assert frozenset(("RLEG_LINK2", "RLEG_LINK4")) not in pairs


def test_the_simulated_robot_weighs_what_the_planned_one_does(world, hrp2):
    built, _ = world
    assert built.mass == pytest.approx(hrp2.mass, abs=1e-9)


def test_talos_from_its_package_loads_with_its_meshes_and_mass():
    """TALOS's URDF (example-robot-data) names its meshes by package:// URIs."""
    import pinocchio as pin

    from stepover_cli.config import packages

    urdf = packages.resolve("package://example-robot-data/robots/talos_data/robots/"
                            "talos_reduced.urdf")
    check_simulable(urdf)
    client = pybullet.connect(pybullet.DIRECT)
    try:
        robot = pybullet.loadURDF(str(urdf), flags=pybullet.URDF_USE_INERTIA_FROM_FILE,
                                  physicsClientId=client)
        links = range(-1, pybullet.getNumJoints(robot, physicsClientId=client))
        mass = sum(pybullet.getDynamicsInfo(robot, k, physicsClientId=client)[0] for k in links)
    finally:
        pybullet.disconnect(physicsClientId=client)
    model = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    assert mass == pytest.approx(pin.computeTotalMass(model), abs=1e-6)


@pytest.mark.parametrize("name", ["hrp2", "talos"])
def test_the_bundled_robots_load_the_masses_pinocchio_reads(name):
    """HRP-2 (its sole links fixed to the ankles, merged by Pinocchio) and TALOS from its
    package: the world is built, the robot weighs in PyBullet what Pinocchio's model does."""
    import pinocchio as pin

    config = resolve_robot(name)
    built = build_world(config.urdf_path, config, OBSTACLE, 0.8, 0.001)
    built.close()
    model = pin.buildModelFromUrdf(str(config.urdf_path), pin.JointModelFreeFlyer())
    assert built.mass == pytest.approx(pin.computeTotalMass(model), rel=MASS_TOLERANCE)


def test_a_mass_pybullet_reads_otherwise_than_pinocchio_is_refused_naming_the_link(tmp_path):
    """HRP-2's right shank's mass written "1.8 kg": PyBullet reads 1.8 kg, Pinocchio's URDF
    parser drops the link's inertial (0 kg). verify refuses the URDF, naming the link and
    both masses, and the whole robot's (58 kg and 56.2 kg)."""
    config = resolve_robot("hrp2")
    text = config.urdf_path.read_text()
    start = text.index('<link name="RLEG_LINK3">')
    urdf = tmp_path / "robot.urdf"
    urdf.write_text(text[:start] + text[start:].replace('<mass value="1.8"/>',
                                                        '<mass value="1.8 kg"/>', 1))
    (tmp_path / "meshes").symlink_to(config.urdf_path.parent / "meshes")
    with pytest.raises(InputError) as err:
        build_world(urdf, config, OBSTACLE, 0.8, 0.001)
    message = str(err.value)
    assert message.startswith(f"{urdf}: link RLEG_LINK3: expected the same mass"), message
    assert "RLEG_LINK3 1.8 kg in PyBullet, 0 kg in Pinocchio" in message
    assert "58 kg in PyBullet, 56.2 kg in Pinocchio" in message and "\n" not in message


def test_masses_are_compared_body_by_body_as_pinocchio_merges_fixed_links():
    """A body Pinocchio merges (a foot and the sole link fixed to it) weighs its PyBullet
    links' sum; a body off by more than the tolerance, or a link PyBullet loads that is in
    none of Pinocchio's bodies, is named with both masses."""
    pinocchio = {("WAIST",): 6.5, ("RLEG_LINK5", "RLEG_SOLE"): 0.8}
    bullet = {"WAIST": 6.5, "RLEG_LINK5": 0.75, "RLEG_SOLE": 0.05}
    assert mass_differences(bullet, pinocchio) == ()
    near = dict(bullet, WAIST=6.5 * (1.0 + 0.5 * MASS_TOLERANCE))
    assert mass_differences(near, pinocchio) == ()
    off = dict(bullet, RLEG_SOLE=0.05 + 3.0 * MASS_TOLERANCE)
    assert mass_differences(off, pinocchio) == (
        MassDifference(("RLEG_LINK5", "RLEG_SOLE"), pytest.approx(0.8 + 3.0 * MASS_TOLERANCE),
                       0.8),)
    extra = dict(bullet, HAND=1.0)
    assert mass_differences(extra, pinocchio) == (MassDifference(("HAND",), 1.0, 0.0),)


def test_sole_frames_made_on_the_ankle_links_are_where_the_urdfs_were(tmp_path):
    """HRP-2 rebuilt without sole links, its sole frames made on the ankle links
    (robot.yaml's sole: {link, offset}): placed at the same posture, the simulated sole
    frames are where HRP-2's sole links are, and the robot stands at the same height (to a
    micrometre: the two simulations round apart by nanometres)."""
    from stepover_cli.config import load_robot_config
    from stepover_cli.verification.world import sole_frames
    from tests.robot.conftest import soleless_robot_dir

    obstacle = ObstacleRecord(position=(0.8, 0.0), yaw=0.0, height=0.15, width=0.05,
                              length=1.0, safety_margin=SafetyMargin(0.03, 0.03))
    placed = []
    for config in (resolve_robot("hrp2"),
                   load_robot_config(soleless_robot_dir(tmp_path) / "robot.yaml")):
        built = build_world(config.urdf_path, config, obstacle, 0.8, 0.001)
        posture = config.half_sitting()
        q = np.array([posture[n] + 0.1 for n in config.joint_names])
        shift = place_robot(built, q, np.array([0.0, 0.0, 0.65]), np.array([0.0, 0.1, 0.2]))
        states = pybullet.getLinkStates(built.robot, list(built.soles),
                                        physicsClientId=built.client)
        placed.append((shift, *sole_frames(built, states)))
        built.close()
    (shift, xyz, quat), (made_shift, made_xyz, made_quat) = placed
    assert made_shift == pytest.approx(shift, abs=1e-6)
    assert made_xyz == pytest.approx(xyz, abs=1e-6) and made_quat == pytest.approx(quat, abs=1e-6)
