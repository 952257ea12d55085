"""The HRP-2-class model: generated files, mass properties, geometry, loading, standing."""

from pathlib import Path

import numpy as np
import pinocchio as pin
import pybullet as p
import pytest
import trimesh
import yourdfpy
from pybullet_utils.bullet_client import BulletClient

from stepover_cli.robot.urdf_builder import (
    box_solid,
    build_meshes,
    build_urdf,
    composite_inertial,
    cylinder_solid,
    load_params,
)

ROBOT_DIR = Path(__file__).resolve().parents[2] / "robots" / "hrp2"
URDF_PATH = ROBOT_DIR / "hrp2.urdf"
REBUILD = "run `stepover robot build robots/hrp2/` and commit the result"

JOINT_ORDER = (
    [f"RLEG_JOINT{i}" for i in range(6)]
    + [f"LLEG_JOINT{i}" for i in range(6)]
    + ["CHEST_JOINT0", "CHEST_JOINT1", "HEAD_JOINT0", "HEAD_JOINT1"]
    + [f"RARM_JOINT{i}" for i in range(7)]
    + [f"LARM_JOINT{i}" for i in range(7)]
)
# Half-sitting of HRP-2 in degrees (jrl-walkgen), in JOINT_ORDER.
HALF_SITTING_DEG = np.array(
    [0, 0, -26, 50, -24, 0] * 2
    + [0, 0, 0, 0]
    + [15, -10, 0, -30, 0, 0, 10]
    + [15, 10, 0, -30, 0, 0, 10],
    dtype=float,
)
# Guan et al.'s leg layout in the shank frame, (x, z), m; one polyline for the shin, one for
# the calf, both listed clockwise (seen with x to the right and z up) so that the outward normal
# of a segment running along d = (dx, dz) is (-dz, dx).
SHIN = np.array(
    [
        [0.118 * np.cos(np.pi / 3), 0.118 * np.sin(np.pi / 3)],
        [0.118 * np.cos(np.pi / 6), 0.118 * np.sin(np.pi / 6)],
        [0.118, 0.0],
        [0.0772, -0.2253],
    ]
)
CALF = np.array([[-0.0772, -0.2492], [-0.0163, -0.0939], [-0.0322, -0.0183]])
PROFILE_TOLERANCE = 0.005  # m


@pytest.fixture(scope="module")
def model():
    return pin.buildModelFromUrdf(str(URDF_PATH), pin.JointModelFreeFlyer())


@pytest.fixture(scope="module")
def urdf():
    return yourdfpy.URDF.load(str(URDF_PATH), build_scene_graph=False, load_meshes=False)


def half_sitting(model: pin.Model) -> np.ndarray:
    """Half-sitting configuration, root placed so that the soles lie flat on z = 0."""
    q = pin.neutral(model)
    for name, angle in zip(JOINT_ORDER, np.deg2rad(HALF_SITTING_DEG), strict=True):
        q[model.joints[model.getJointId(name)].idx_q] = angle
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    soles = [data.oMf[model.getFrameId(f"{side}LEG_SOLE")].translation for side in "RL"]
    q[:3] -= np.mean(soles, axis=0)
    return q


def frame_positions(model: pin.Model, q: np.ndarray, names: list[str]) -> np.ndarray:
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return np.array([data.oMf[model.getFrameId(name)].translation for name in names])


def test_committed_files_match_model_yaml():
    params = load_params(ROBOT_DIR / "model.yaml")
    assert URDF_PATH.read_text(encoding="utf-8") == build_urdf(params), (
        f"hrp2.urdf is out of date with model.yaml: {REBUILD}"
    )
    for relative_path, text in build_meshes(params).items():
        assert (ROBOT_DIR / relative_path).read_text(encoding="utf-8") == text, (
            f"{relative_path} is out of date with model.yaml: {REBUILD}"
        )


def test_total_mass_is_58_kg(model):
    assert pin.computeTotalMass(model) == pytest.approx(58.0, abs=1e-9)


def test_com_at_half_sitting_is_preview_height_above_ankle_midpoint(model):
    q = half_sitting(model)
    com = pin.centerOfMass(model, model.createData(), q)
    ankles = frame_positions(model, q, ["RLEG_JOINT5", "LLEG_JOINT5"])
    assert com[2] == pytest.approx(0.814, abs=0.01)
    assert np.linalg.norm(com[:2] - ankles[:, :2].mean(axis=0)) < 0.01


def test_waist_height_at_half_sitting(model):
    expected = 0.105 + 0.30 * np.cos(np.deg2rad(26)) + 0.30 * np.cos(np.deg2rad(24)) + 0.015
    assert half_sitting(model)[2] == pytest.approx(expected, abs=1e-9)


@pytest.mark.parametrize("side", "RL")
def test_leg_segment_lengths_and_axis_intersections(model, side):
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = pin.randomConfiguration(model)
        q[:3] = rng.uniform(-1.0, 1.0, 3)
        hip_yaw, hip_roll, hip_pitch, knee, ankle_pitch, ankle_roll, sole = frame_positions(
            model, q, [f"{side}LEG_JOINT{i}" for i in range(6)] + [f"{side}LEG_SOLE"]
        )
        assert np.allclose([hip_yaw, hip_roll], hip_pitch, atol=1e-12)
        assert np.allclose(ankle_pitch, ankle_roll, atol=1e-12)
        assert np.linalg.norm(knee - hip_pitch) == pytest.approx(0.30, abs=1e-12)
        assert np.linalg.norm(ankle_pitch - knee) == pytest.approx(0.30, abs=1e-12)
        assert np.linalg.norm(sole - ankle_roll) == pytest.approx(0.105, abs=1e-12)


def test_soles_flat_and_019_m_apart_at_half_sitting(model):
    q = half_sitting(model)
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    right, left = (data.oMf[model.getFrameId(f"{side}LEG_SOLE")] for side in "RL")
    assert np.allclose(right.rotation, np.eye(3), atol=1e-12)
    assert np.allclose(left.rotation, np.eye(3), atol=1e-12)
    assert np.allclose(left.translation - right.translation, [0.0, 0.19, 0.0], atol=1e-12)


@pytest.mark.parametrize("side", "RL")
def test_foot_box_is_the_sole(urdf, side):
    (collision,) = urdf.link_map[f"{side}LEG_LINK5"].collisions
    length, width, _ = collision.geometry.box.size
    centre = collision.origin[:3, 3]
    sole_z = urdf.joint_map[f"{side}LEG_SOLE_JOINT"].origin[2, 3]
    half_height = collision.geometry.box.size[2] / 2.0
    assert (length, width) == pytest.approx((0.24, 0.14))
    assert np.allclose(collision.origin[:3, :3], np.eye(3))
    assert centre[2] - half_height == pytest.approx(sole_z, abs=1e-12)
    assert centre[0] - length / 2.0 == pytest.approx(-0.10, abs=1e-12)  # heel to ankle
    assert centre[0] + length / 2.0 == pytest.approx(0.14, abs=1e-12)  # ankle to tip


def test_thirty_revolute_joints_in_pos_order_with_limits(urdf):
    assert urdf.actuated_joint_names == JOINT_ORDER
    for name in JOINT_ORDER:
        joint = urdf.joint_map[name]
        assert joint.type == "revolute"
        assert joint.limit.lower < joint.limit.upper
        assert joint.limit.velocity > 0.0
        assert joint.limit.effort > 0.0
    lower, upper = np.array(
        [[urdf.joint_map[n].limit.lower, urdf.joint_map[n].limit.upper] for n in JOINT_ORDER]
    ).T
    half = np.deg2rad(HALF_SITTING_DEG)
    assert np.all((lower <= half) & (half <= upper)), "half-sitting within the limits"


@pytest.mark.parametrize(
    ("joint", "needed_deg"),
    [
        ("LEG_JOINT0", (-45, 45)),
        ("LEG_JOINT1", (-25, 25)),
        ("LEG_JOINT2", (-120, 40)),
        ("LEG_JOINT3", (0, 140)),
        ("LEG_JOINT4", (-70, 40)),
        ("LEG_JOINT5", (-25, 25)),
        ("ARM_JOINT0", (-180, 60)),
    ],
)
@pytest.mark.parametrize("side", "RL")
def test_joint_ranges_cover_what_the_planner_needs(urdf, joint, needed_deg, side):
    limit = urdf.joint_map[side + joint].limit
    lower, upper = np.deg2rad(needed_deg)
    assert limit.lower <= lower + 1e-12
    assert limit.upper >= upper - 1e-12


def test_chest_yaw_range(urdf):
    limit = urdf.joint_map["CHEST_JOINT0"].limit
    assert limit.lower <= -np.pi / 4 + 1e-12
    assert limit.upper >= np.pi / 4 - 1e-12


def test_inertias_are_physical(model):
    for inertia in model.inertias[1:]:
        assert inertia.mass > 0.0
        moments = np.linalg.eigvalsh(inertia.inertia)
        assert moments.min() > 0.0
        assert np.all(moments <= moments.sum() - moments + 1e-15), "triangle inequality"


def test_foot_inertia_is_the_solid_box(model, urdf):
    (collision,) = urdf.link_map["RLEG_LINK5"].collisions
    a, b, c = collision.geometry.box.size
    inertia = model.inertias[model.getJointId("RLEG_JOINT5")]
    expected = inertia.mass / 12.0 * np.diag([b**2 + c**2, a**2 + c**2, a**2 + b**2])
    assert np.allclose(inertia.inertia, expected, rtol=1e-9, atol=0.0)
    assert np.allclose(inertia.lever, collision.origin[:3, 3], atol=1e-12)


def test_upper_arm_inertia_is_the_solid_cylinder(model, urdf):
    (collision,) = urdf.link_map["LARM_LINK2"].collisions
    r, h = collision.geometry.cylinder.radius, collision.geometry.cylinder.length
    inertia = model.inertias[model.getJointId("LARM_JOINT2")]
    transverse = inertia.mass * (3 * r**2 + h**2) / 12.0
    expected = np.diag([transverse, transverse, inertia.mass * r**2 / 2.0])
    assert np.allclose(inertia.inertia, expected, rtol=1e-9, atol=0.0)


def test_composite_of_two_half_boxes_is_the_whole_box():
    whole = box_solid(np.array([0.3, 0.2, 0.1]))
    half = box_solid(np.array([0.15, 0.2, 0.1]))
    origins = np.stack([np.eye(4), np.eye(4)])
    origins[:, 0, 3] = [-0.075, 0.075]
    com, inertia = composite_inertial(2.0, [half, half], origins)
    assert np.allclose(com, 0.0, atol=1e-15)
    assert np.allclose(inertia, 2.0 * whole.gyration, rtol=1e-12)


def test_composite_rotates_shapes():
    cylinder = cylinder_solid(0.05, 0.4)
    along_x = np.eye(4)
    along_x[:3, :3] = [[0, 0, 1], [0, 1, 0], [-1, 0, 0]]  # shape z axis onto link x axis
    _, inertia = composite_inertial(3.0, [cylinder], along_x[None])
    assert np.allclose(np.diag(inertia), 3.0 * np.diag(cylinder.gyration)[[2, 1, 0]])


def test_non_convex_prism_profile_is_refused():
    params = load_params(ROBOT_DIR / "model.yaml")
    knee = params["chains"][0]["joints"][3]
    knee["shapes"] = [
        {"prism": {"mesh": "calf", "width": 0.1, "profile_xz": np.vstack([SHIN, CALF]).tolist()}}
    ]
    with pytest.raises(ValueError, match="not a convex polygon"):
        build_urdf(params)


def shank_section(urdf: yourdfpy.URDF, link: str) -> np.ndarray:
    """Points (x, z) along the outlines of the link's collision shapes cut by the plane y = 0."""
    outlines = []
    for collision in urdf.link_map[link].collisions:
        geometry = collision.geometry
        if geometry.box is not None:
            solid = trimesh.creation.box(extents=geometry.box.size)
        else:
            solid = trimesh.load(ROBOT_DIR / geometry.mesh.filename, force="mesh")
        solid.apply_transform(collision.origin)
        section = solid.section(plane_origin=[0.0, 0.0, 0.0], plane_normal=[0.0, 1.0, 0.0])
        for polyline in section.discrete:
            outlines.append(resample(polyline[:, [0, 2]], 0.0005))
    return np.concatenate(outlines)


def resample(polyline: np.ndarray, step: float) -> np.ndarray:
    """Points every ``step`` metres (or closer) along a polyline."""
    starts, ends = polyline[:-1], polyline[1:]
    counts = np.maximum(np.ceil(np.linalg.norm(ends - starts, axis=1) / step), 1).astype(int)
    return np.concatenate(
        [
            a + np.linspace(0.0, 1.0, n, endpoint=False)[:, None] * (b - a)
            for a, b, n in zip(starts, ends, counts, strict=True)
        ]
        + [polyline[-1:]]
    )


@pytest.mark.parametrize("side", "RL")
def test_shank_profile_follows_the_leg_layout(urdf, side):
    outline = shank_section(urdf, f"{side}LEG_LINK3")
    for polyline in (SHIN, CALF):
        for a, b in zip(polyline[:-1], polyline[1:], strict=True):
            direction = (b - a) / np.linalg.norm(b - a)
            outward = np.array([-direction[1], direction[0]])
            along = (outline - a) @ direction
            beside = (along >= 0.0) & (along <= np.linalg.norm(b - a))
            sticking_out = (outline[beside] - a) @ outward
            assert sticking_out.max() <= PROFILE_TOLERANCE, f"shape in front of {a}-{b}"
            samples = a + np.linspace(0.0, 1.0, 50)[:, None] * (b - a)
            gaps = np.linalg.norm(samples[:, None, :] - outline[None], axis=2).min(axis=1)
            assert gaps.max() <= PROFILE_TOLERANCE, f"profile does not reach {a}-{b}"
    assert outline[:, 1].min() == pytest.approx(-0.30, abs=1e-9), "shank ends at the ankle"


@pytest.mark.filterwarnings("ignore:.*Scene.dump:DeprecationWarning")  # inside yourdfpy
def test_overall_size_at_half_sitting(model):
    scene_urdf = yourdfpy.URDF.load(
        str(URDF_PATH),
        build_scene_graph=False,
        build_collision_scene_graph=True,
        load_collision_meshes=True,
    )
    q = half_sitting(model)
    scene_urdf.update_cfg(dict(zip(JOINT_ORDER, np.deg2rad(HALF_SITTING_DEG), strict=True)))
    lower, upper = scene_urdf.collision_scene.bounds + [0.0, 0.0, q[2]]
    assert lower[2] == pytest.approx(0.0, abs=1e-9)
    assert upper[2] == pytest.approx(1.539, abs=0.005)  # height, Kaneko et al. 2004
    assert upper[1] - lower[1] == pytest.approx(0.621, abs=0.005)  # width
    assert upper[0] - lower[0] == pytest.approx(0.355, abs=0.005)  # depth


def test_loads_in_pinocchio_with_collision_geometry(model, urdf):
    geometry = pin.buildGeomFromUrdf(
        model, str(URDF_PATH), pin.COLLISION, package_dirs=[str(ROBOT_DIR)]
    )
    assert geometry.ngeoms == sum(len(link.collisions) for link in urdf.robot.links)
    shins = [geometry.getGeometryId(f"{side}LEG_LINK3_1") for side in "RL"]
    geometry.addCollisionPair(pin.CollisionPair(*shins))
    q = half_sitting(model)
    data, geometry_data = model.createData(), geometry.createData()
    pin.computeDistances(model, data, geometry, geometry_data, q)
    # Parallel shins, 0.10 m wide, on legs 0.19 m apart.
    assert geometry_data.distanceResults[0].min_distance == pytest.approx(0.09, abs=1e-6)


@pytest.fixture()
def bullet():
    client = BulletClient(connection_mode=p.DIRECT)
    yield client
    client.disconnect()


def test_stands_in_pybullet_at_half_sitting(model, bullet):
    bullet.setGravity(0.0, 0.0, -9.81)
    bullet.setTimeStep(0.001)
    ground = bullet.createMultiBody(0.0, bullet.createCollisionShape(p.GEOM_PLANE))
    bullet.changeDynamics(ground, -1, lateralFriction=0.8)
    robot = bullet.loadURDF(
        str(URDF_PATH), [0.0, 0.0, half_sitting(model)[2]], flags=p.URDF_USE_INERTIA_FROM_FILE
    )
    start_height = bullet.getBasePositionAndOrientation(robot)[0][2]  # of the WAIST's CoM
    infos = [bullet.getJointInfo(robot, i) for i in range(bullet.getNumJoints(robot))]
    joints = {info[1].decode(): info for info in infos}
    links = {info[12].decode(): info[0] for info in infos}
    masses = [bullet.getDynamicsInfo(robot, i)[0] for i in [-1, *links.values()]]
    assert sum(masses) == pytest.approx(58.0, abs=1e-9)

    indices = [joints[name][0] for name in JOINT_ORDER]
    efforts = [joints[name][10] for name in JOINT_ORDER]
    targets = np.deg2rad(HALF_SITTING_DEG)
    for index, angle in zip(indices, targets, strict=True):
        bullet.resetJointState(robot, index, angle)
    for side in "RL":
        bullet.changeDynamics(robot, links[f"{side}LEG_LINK5"], lateralFriction=1.0)
    for _ in range(3000):
        bullet.setJointMotorControlArray(
            robot, indices, p.POSITION_CONTROL, targetPositions=targets, forces=efforts
        )
        bullet.stepSimulation()

    position, orientation = bullet.getBasePositionAndOrientation(robot)
    up = np.reshape(bullet.getMatrixFromQuaternion(orientation), (3, 3))[:, 2]
    assert position[2] == pytest.approx(start_height, abs=0.005)
    assert np.degrees(np.arccos(up[2])) < 2.0
    for side in "RL":
        state = bullet.getLinkState(robot, links[f"{side}LEG_SOLE"])
        sole_up = np.reshape(bullet.getMatrixFromQuaternion(state[5]), (3, 3))[:, 2]
        assert abs(state[4][2]) < 0.002, "sole on the ground"
        assert np.degrees(np.arccos(sole_up[2])) < 0.5, "sole flat"
