"""URDF generator for the HRP-2-class humanoid model.

The model is described by one YAML file (``robots/hrp2/model.yaml``): joint offsets, axes,
limits, link masses and collision shapes. :func:`build_urdf` turns it into URDF text with
yourdfpy's URDF classes; :func:`build_meshes` gives the convex OBJ meshes the URDF refers to;
:func:`write_robot` writes both next to the YAML file.

Frames: every link frame is axis-aligned with the WAIST frame at zero joint angles (x forward,
y left, z up). Sided chains are given for the left side; the right side is their mirror image
in the x-z plane.

Mass properties: a link's mass is spread over its shapes in proportion to their volumes
(uniform density). Each shape's inertia comes from the closed-form solid formulas (box,
cylinder, sphere) or from the volume integral of its mesh (trimesh), and the shapes are summed
about the link's centre of mass with the parallel-axis theorem,
``I = sum_i R_i J_i R_i^T + m_i (|d_i|^2 E - d_i d_i^T)``.
"""

from __future__ import annotations

import io
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh
import yourdfpy
from scipy.spatial.transform import Rotation

from ..atomic import write_text
from ..config.yaml_input import read_yaml
from ..errors import InputError

MODEL_FILE = "model.yaml"
HEADER = (
    "<!-- Generated from model.yaml by `stepover robot build robots/hrp2/`; do not edit: "
    "change model.yaml and rebuild. -->\n"
)
DECIMALS = 12
# Inertial of a frame link: without one, PyBullet would give the link 1 kg.
MASSLESS = yourdfpy.Inertial(origin=np.eye(4), mass=0.0, inertia=np.zeros((3, 3)))


@dataclass(frozen=True)
class Solid:
    """Mass geometry of one homogeneous shape, in the shape's own frame.

    Attributes:
        volume: Volume in m^3.
        centroid: Centroid in the shape frame, m, shape (3,).
        gyration: Inertia per unit mass about the centroid, shape-frame axes, m^2, (3, 3).
    """

    volume: float
    centroid: np.ndarray
    gyration: np.ndarray


def load_params(path: str | Path) -> dict:
    """Read a robot model description (the YAML file documented in robots/hrp2/model.yaml)."""
    return read_yaml(Path(path))


def build_urdf(params: dict) -> str:
    """Build the URDF text of the model; the same params always give the same text.

    Args:
        params: The model description, as returned by :func:`load_params`.

    Returns:
        The URDF document (XML, UTF-8 declaration, indented).
    """
    urdf = yourdfpy.URDF(
        robot=_robot(params),
        build_scene_graph=False,
        load_meshes=False,
        filename_handler=yourdfpy.filename_handler_null,
    )
    buffer = io.BytesIO()
    urdf.write_xml().write(buffer, xml_declaration=True, encoding="UTF-8", pretty_print=True)
    declaration, body = buffer.getvalue().decode("utf-8").split("\n", 1)
    return f"{declaration}\n{HEADER}{body}"


def build_meshes(params: dict) -> dict[str, str]:
    """Build the OBJ text of every prism shape, keyed by its path relative to the URDF."""
    return {
        _mesh_filename(params, shape["prism"]): _prism_mesh(shape["prism"]).export(file_type="obj")
        for shape in _all_shapes(params)
        if "prism" in shape
    }


def write_robot(robot_dir: Path) -> Path:
    """Write the URDF and its meshes from ``robot_dir/model.yaml``.

    Args:
        robot_dir: Directory holding model.yaml; the URDF (named by the ``urdf_file`` field)
            and the meshes (under ``mesh_dir``) are written there.

    Returns:
        Path of the written URDF.
    """
    robot_dir = Path(robot_dir)
    params = load_params(robot_dir / MODEL_FILE)
    try:
        files = dict(build_meshes(params))
        files[params["urdf_file"]] = build_urdf(params)
    except (KeyError, TypeError, ValueError) as exc:
        raise InputError(robot_dir / MODEL_FILE, str(exc).strip("'\""),
                         "a model description like robots/hrp2/model.yaml") from None
    for relative_path, text in files.items():
        target = robot_dir / relative_path
        target.parent.mkdir(parents=True, exist_ok=True)
        write_text(target, text)
    return robot_dir / params["urdf_file"]


def box_solid(size: np.ndarray) -> Solid:
    """Solid box of edge lengths ``size`` = (a, b, c), m: J = diag(b²+c², a²+c², a²+b²) / 12."""
    a, b, c = size
    return Solid(
        volume=float(a * b * c),
        centroid=np.zeros(3),
        gyration=np.diag([b**2 + c**2, a**2 + c**2, a**2 + b**2]) / 12.0,
    )


def cylinder_solid(radius: float, length: float) -> Solid:
    """Solid cylinder along z: J = diag((3r² + h²)/12, (3r² + h²)/12, r²/2)."""
    transverse = (3.0 * radius**2 + length**2) / 12.0
    return Solid(
        volume=float(np.pi * radius**2 * length),
        centroid=np.zeros(3),
        gyration=np.diag([transverse, transverse, radius**2 / 2.0]),
    )


def sphere_solid(radius: float) -> Solid:
    """Solid sphere: J = 2 r² / 5 about every axis."""
    return Solid(
        volume=float(4.0 / 3.0 * np.pi * radius**3),
        centroid=np.zeros(3),
        gyration=np.eye(3) * 0.4 * radius**2,
    )


def mesh_solid(mesh: trimesh.Trimesh) -> Solid:
    """Homogeneous solid bounded by a closed mesh (trimesh's volume integrals)."""
    return Solid(
        volume=float(mesh.volume),
        centroid=np.asarray(mesh.center_mass),
        gyration=np.asarray(mesh.moment_inertia) / mesh.density / mesh.volume,
    )


def composite_inertial(
    mass: float, solids: list[Solid], origins: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Centre of mass and inertia of a link made of homogeneous solids of one density.

    Args:
        mass: Link mass, kg, spread over the solids in proportion to their volumes.
        solids: The solids, each in its shape frame.
        origins: Poses of the shape frames in the link frame, (n, 4, 4).

    Returns:
        The centre of mass in the link frame (m, (3,)) and the inertia about it in link-frame
        axes (kg m², (3, 3)), by the parallel-axis theorem.
    """
    volumes = np.array([solid.volume for solid in solids])
    masses = mass * volumes / volumes.sum()
    rotations, translations = origins[:, :3, :3], origins[:, :3, 3]
    centroids = np.einsum("nij,nj->ni", rotations, [s.centroid for s in solids]) + translations
    com = masses @ centroids / mass
    offsets = centroids - com
    gyrations = np.stack([solid.gyration for solid in solids])
    rotated = np.einsum("nij,njk,nlk->nil", rotations, gyrations, rotations)
    shift = np.einsum("ni,ni->n", offsets, offsets)[:, None, None] * np.eye(3) - np.einsum(
        "ni,nj->nij", offsets, offsets
    )
    inertia = np.einsum("n,nij->ij", masses, rotated + shift)
    return com, inertia


def shape_solid(shape: dict) -> Solid:
    """Mass geometry of one shape of the model description, in its shape frame."""
    if "box" in shape:
        return box_solid(np.asarray(shape["box"], dtype=float))
    if "cylinder" in shape:
        radius, length = shape["cylinder"]
        return cylinder_solid(radius, length)
    if "sphere" in shape:
        return sphere_solid(shape["sphere"])
    return mesh_solid(_prism_mesh(shape["prism"]))


def _prism_mesh(prism: dict) -> trimesh.Trimesh:
    """Convex prism: the polygon ``profile_xz`` (x, z), extruded over ``width`` along y."""
    profile = np.asarray(prism["profile_xz"], dtype=float)
    half_width = prism["width"] / 2.0
    vertices = np.concatenate(
        [
            np.column_stack([profile[:, 0], np.full(len(profile), y), profile[:, 1]])
            for y in (-half_width, half_width)
        ]
    )
    hull = trimesh.convex.convex_hull(vertices)
    x, z = profile.T
    area = 0.5 * abs(x @ np.roll(z, -1) - z @ np.roll(x, -1))
    if not np.isclose(hull.volume, area * prism["width"], rtol=1e-9, atol=0.0):
        raise ValueError(f"prism {prism['mesh']!r}: profile_xz is not a convex polygon in order")
    return hull


def _mesh_filename(params: dict, prism: dict) -> str:
    return f"{params['mesh_dir']}/{prism['mesh']}.obj"


def _all_shapes(params: dict) -> Iterator[dict]:
    yield from params["root"]["shapes"]
    for chain in params["chains"]:
        for joint in chain["joints"]:
            yield from joint["shapes"]


def _pose(xyz: np.ndarray, rpy: np.ndarray) -> np.ndarray:
    """Homogeneous transform of a URDF origin (rpy: fixed-axis roll, pitch, yaw, rad)."""
    pose = np.eye(4)
    pose[:3, :3] = Rotation.from_euler("xyz", rpy).as_matrix()
    pose[:3, 3] = xyz
    return pose


def _mirrored_pose(xyz: list, rpy_deg: list, side_sign: float) -> np.ndarray:
    """Pose given for the left side, reflected in the x-z plane when ``side_sign`` < 0."""
    position_sign = np.array([1.0, side_sign, 1.0])
    angle_sign = np.array([side_sign, 1.0, side_sign])
    return _clean(
        _pose(np.asarray(xyz, dtype=float) * position_sign, np.deg2rad(rpy_deg) * angle_sign)
    )


def _shape_pose(shape: dict, side_sign: float) -> np.ndarray:
    return _mirrored_pose(shape.get("xyz", [0.0] * 3), shape.get("rpy_deg", [0.0] * 3), side_sign)


def _geometry(params: dict, shape: dict) -> yourdfpy.Geometry:
    if "box" in shape:
        return yourdfpy.Geometry(box=yourdfpy.Box(size=np.asarray(shape["box"], dtype=float)))
    if "cylinder" in shape:
        radius, length = shape["cylinder"]
        return yourdfpy.Geometry(cylinder=yourdfpy.Cylinder(radius=radius, length=length))
    if "sphere" in shape:
        return yourdfpy.Geometry(sphere=yourdfpy.Sphere(radius=shape["sphere"]))
    return yourdfpy.Geometry(mesh=yourdfpy.Mesh(filename=_mesh_filename(params, shape["prism"])))


def _clean(values: np.ndarray) -> np.ndarray:
    """Round away floating-point noise (and negative zeros) so the URDF text stays readable."""
    return np.round(values, DECIMALS) + 0.0


def _link(params: dict, name: str, body: dict, color: str, side_sign: float) -> yourdfpy.Link:
    """A massive link: inertial from its shapes, a visual and a collision per shape."""
    shapes = body["shapes"]
    poses = np.stack([_shape_pose(shape, side_sign) for shape in shapes])
    com, inertia = composite_inertial(body["mass"], [shape_solid(s) for s in shapes], poses)
    material = yourdfpy.Material(
        name=color, color=yourdfpy.Color(rgba=np.asarray(params["colors"][color], dtype=float))
    )
    geometries = [_geometry(params, shape) for shape in shapes]
    return yourdfpy.Link(
        name=name,
        inertial=yourdfpy.Inertial(
            origin=_pose(_clean(com), np.zeros(3)),
            mass=float(body["mass"]),
            inertia=_clean(inertia),
        ),
        visuals=[
            yourdfpy.Visual(name=f"{name}_{k}", origin=pose, geometry=geometry, material=material)
            for k, (pose, geometry) in enumerate(zip(poses, geometries, strict=True))
        ],
        collisions=[
            yourdfpy.Collision(name=f"{name}_{k}", origin=pose, geometry=geometry)
            for k, (pose, geometry) in enumerate(zip(poses, geometries, strict=True))
        ],
    )


def _joint_limit(joint: dict, side_sign: float) -> yourdfpy.Limit:
    """Joint limit in rad; the mirror image flips roll (x) and yaw (z) angles, not pitch (y)."""
    lower, upper = np.deg2rad(joint["limit_deg"])
    if side_sign < 0 and joint["axis"][1] == 0:
        lower, upper = -upper, -lower
    return yourdfpy.Limit(
        effort=float(joint["effort"]),
        velocity=float(joint["velocity"]),
        lower=float(lower),
        upper=float(upper),
    )


def _chain(
    params: dict, chain: dict, side: str, side_sign: float
) -> tuple[list[yourdfpy.Link], list[yourdfpy.Joint]]:
    """Links and joints of one chain on one side (``side`` is "" for the unsided chains)."""
    links, joints = [], []
    parent = chain["parent"]
    for index, joint in enumerate(chain["joints"]):
        link_name = f"{side}{chain['prefix']}_LINK{index}"
        links.append(_link(params, link_name, joint, joint.get("color", chain["color"]), side_sign))
        joints.append(
            yourdfpy.Joint(
                name=f"{side}{chain['prefix']}_JOINT{index}",
                type="revolute",
                parent=parent,
                child=link_name,
                origin=_mirrored_pose(joint["xyz"], [0.0] * 3, side_sign),
                axis=np.asarray(joint["axis"], dtype=float),
                limit=_joint_limit(joint, side_sign),
            )
        )
        parent = link_name
    if "end_frame" in chain:
        frame = chain["end_frame"]
        frame_name = f"{side}{chain['prefix']}_{frame['name']}"
        links.append(yourdfpy.Link(name=frame_name, inertial=MASSLESS))
        joints.append(
            yourdfpy.Joint(
                name=f"{frame_name}_JOINT",
                type="fixed",
                parent=parent,
                child=frame_name,
                origin=_mirrored_pose(frame["xyz"], [0.0] * 3, side_sign),
            )
        )
    return links, joints


def _robot(params: dict) -> yourdfpy.Robot:
    root = params["root"]
    links = [_link(params, root["link"], root, root["color"], 1.0)]
    joints = []
    for chain in params["chains"]:
        sides = params["sides"].items() if chain["sided"] else [("", 1.0)]
        for side, side_sign in sides:
            chain_links, chain_joints = _chain(params, chain, side, side_sign)
            links += chain_links
            joints += chain_joints
    return yourdfpy.Robot(name=params["name"], links=links, joints=joints)
