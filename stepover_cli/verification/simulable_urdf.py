"""The URDF PyBullet loads: the robot's own, or a copy that reads as Pinocchio reads it.

A link without an ``<inertial>`` has zero mass and zero inertia by the URDF specification
(wiki.ros.org/urdf/XML/link: "optional: defaults to a zero mass and zero inertia if not
specified"), which is how Pinocchio, and so the planner, reads it; PyBullet gives such a link
1 kg instead (Unitree G1's URDF has four sensor links without one, Romeo's 26). The robot is
then loaded from a temporary copy where each such link has its zero inertial written out,
with every mesh path made absolute so that the copy finds the meshes from its own folder.
"""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from xml.etree import ElementTree

from ..config import packages
from ..errors import InputError

ZERO_INERTIA = {name: "0" for name in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")}


def check_simulable(urdf_path) -> None:
    """InputError naming the link when the URDF would not simulate the robot the planner
    planned (``_check``)."""
    _check(ElementTree.parse(urdf_path).getroot(), Path(urdf_path))


def _check(root: ElementTree.Element, urdf_path: Path) -> None:
    """InputError naming the link of the URDF ``root`` (read from ``urdf_path``): a root link
    without an <inertial> (a massless base is fixed in place by PyBullet), or a collision
    mesh that is not found (relative to the URDF's folder, or a package:// URI in a folder
    above it or an installed package), which PyBullet reports only as "Cannot load URDF
    file"."""
    children = {joint.find("child").get("link") for joint in root.findall("joint")}
    for link in root.findall("link"):
        name = link.get("name")
        if name not in children and link.find("inertial") is None:
            raise InputError(urdf_path, f"link {name}", "an <inertial> on the root link "
                             "(PyBullet fixes a massless base in place)", "none")
        for mesh in link.findall("collision/geometry/mesh"):
            filename = mesh.get("filename", "")
            if packages.mesh_file(urdf_path, filename) is None:
                raise InputError(urdf_path, f"link {name}", "collision meshes that exist",
                                 filename)


@contextmanager
def simulable_urdf(urdf_path) -> Iterator[Path]:
    """The path of the URDF to load into PyBullet while the context lasts: ``urdf_path``
    itself when every link has an <inertial>, else a temporary copy (module docstring).
    InputError first when it would not simulate the planned robot (``check_simulable``)."""
    urdf_path = Path(urdf_path)
    tree = ElementTree.parse(urdf_path)
    _check(tree.getroot(), urdf_path)
    bare = [link for link in tree.getroot().findall("link") if link.find("inertial") is None]
    if not bare:
        yield urdf_path
        return
    for link in bare:
        inertial = ElementTree.SubElement(link, "inertial")
        ElementTree.SubElement(inertial, "mass", value="0")
        ElementTree.SubElement(inertial, "inertia", ZERO_INERTIA)
    for mesh in tree.getroot().iter("mesh"):
        found = packages.mesh_file(urdf_path, mesh.get("filename", ""))
        if found is not None:
            mesh.set("filename", str(found))
    with tempfile.TemporaryDirectory(prefix="stepover-urdf-") as folder:
        copy = Path(folder) / urdf_path.name
        tree.write(copy, encoding="utf-8", xml_declaration=True)
        yield copy
