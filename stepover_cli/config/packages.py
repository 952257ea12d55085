"""Files of installed robot-model packages, named as package://PACKAGE/PATH URIs.

Robot descriptions installed with pip (example-robot-data and the other packages built with
cmeel) put their files under ``<site-packages>/cmeel.prefix/share/<package>/``; ROS-style
installs under ``<prefix>/share/<package>/``. A robot.yaml may name its URDF by such a URI,
so that it refers to the installed package on any machine rather than to a path of one.
"""

from __future__ import annotations

import sys
from pathlib import Path

SCHEME = "package://"


def share_folders() -> list[Path]:
    """The folders holding installed packages' share trees, in search order."""
    folders = [Path(entry) / "cmeel.prefix" / "share" for entry in sys.path if entry]
    folders.append(Path(sys.prefix) / "share")
    return [f for f in dict.fromkeys(folders) if f.is_dir()]


def resolve(uri: str) -> Path | None:
    """The installed file a package:// URI names, or None when no package holds it."""
    package, _, rest = uri[len(SCHEME):].partition("/")
    for folder in share_folders():
        candidate = folder / package / rest
        if candidate.is_file():
            return candidate.resolve()
    return None


def named_file(given: str) -> Path:
    """The file ``given`` names: the installed file of a package:// URI, else (or when no
    package holds it) ``given`` as a path."""
    if given.startswith(SCHEME):
        return resolve(given) or Path(given)
    return Path(given)


def uri_of(path: Path) -> str | None:
    """The package:// URI of a file inside an installed package's share tree, else None."""
    path = path.resolve()
    for folder in share_folders():
        try:
            inside = path.relative_to(folder.resolve())
        except ValueError:
            continue
        return SCHEME + inside.as_posix()
    return None


def mesh_file(urdf: Path, filename: str) -> Path | None:
    """The file a URDF's mesh ``filename`` names, or None: relative to the URDF's folder, or
    a package:// URI in a folder of that name above the URDF (as PyBullet finds it) or in an
    installed package."""
    if not filename.startswith(SCHEME):
        found = urdf.parent / filename
        return found.resolve() if found.is_file() else None
    package, _, rest = filename[len(SCHEME):].partition("/")
    for folder in urdf.resolve().parents:
        if folder.name == package and (folder / rest).is_file():
            return folder / rest
    return resolve(filename)
