"""A URDF's collision geometry as points: the vertices of each link's <collision> shapes
(boxes, cylinders, spheres and meshes, through yourdfpy and trimesh), in the link's frame.

yourdfpy and trimesh (0.6 s of imports, with SciPy's spatial module) are imported when a
URDF is first read here: a robot.yaml that gives its leg layout never needs them."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..errors import InputError
from . import packages

if TYPE_CHECKING:
    import trimesh
    import yourdfpy


def read_description(urdf: Path) -> yourdfpy.URDF:
    """The URDF's links and joints as yourdfpy reads them, no mesh loaded. InputError naming
    the URDF when it is not one (yourdfpy's TypeError or ValueError, lxml's SyntaxError)."""
    import yourdfpy

    try:
        return yourdfpy.URDF.load(str(urdf), build_scene_graph=False, load_meshes=False,
                                  build_collision_scene_graph=False, load_collision_meshes=False)
    except (OSError, SyntaxError, TypeError, ValueError) as exc:
        raise InputError(urdf, "", "a URDF file yourdfpy can read", str(exc)) from None


def has_collision_geometry(robot: yourdfpy.URDF, link: str) -> bool:
    """Whether ``link`` is a link of the URDF with at least one <collision> shape."""
    return link in robot.link_map and bool(robot.link_map[link].collisions)


def collision_points(urdf: Path, robot: yourdfpy.URDF, links: tuple[str, ...]) -> np.ndarray:
    """The vertices (M, 3) of the links' collision geometry, each in its own link's frame
    (the links given share one frame: a foot's, a shank's). InputError naming the URDF and
    the links when they have none, or a mesh file that is not found."""
    meshes = [_mesh(urdf, c.geometry).apply_transform(
        c.origin if c.origin is not None else np.eye(4))
        for name in links for c in robot.link_map[name].collisions]
    if not meshes:
        raise InputError(urdf, ", ".join(links), "collision geometry on the link", "none")
    return np.concatenate([m.vertices for m in meshes])


def _mesh(urdf: Path, geometry: yourdfpy.Geometry) -> trimesh.Trimesh:
    import trimesh

    if geometry.box is not None:
        return trimesh.creation.box(extents=geometry.box.size)
    if geometry.cylinder is not None:
        return trimesh.creation.cylinder(radius=geometry.cylinder.radius,
                                         height=geometry.cylinder.length)
    if geometry.sphere is not None:
        return trimesh.creation.icosphere(radius=geometry.sphere.radius)
    path = packages.mesh_file(urdf, geometry.mesh.filename)
    if path is None:
        raise InputError(urdf, geometry.mesh.filename,
                         "a mesh file found beside the URDF or in its package", "none")
    mesh = trimesh.load(str(path), force="mesh")
    scale = geometry.mesh.scale
    return mesh.apply_scale(scale if scale is not None else 1.0)
