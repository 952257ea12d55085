"""package:// URIs of installed robot-model packages (example-robot-data's TALOS)."""

from pathlib import Path

import pytest

from stepover_cli.config import load_robot_config, packages
from stepover_cli.errors import InputError

TALOS = "package://example-robot-data/robots/talos_data/robots/talos_reduced.urdf"


def test_an_installed_file_and_its_uri_name_each_other():
    path = packages.resolve(TALOS)
    assert path is not None and path.is_file() and path.name == "talos_reduced.urdf"
    assert packages.uri_of(path) == TALOS
    assert packages.uri_of(Path(__file__)) is None
    assert packages.resolve("package://example-robot-data/robots/no_such.urdf") is None


def test_a_robot_yaml_may_name_its_urdf_by_package(tmp_path):
    written = (Path(__file__).resolve().parents[2] / "robots" / "hrp2" / "robot.yaml")
    text = written.read_text().replace("urdf: hrp2.urdf", f"urdf: {TALOS}")
    (tmp_path / "robot.yaml").write_text(text)
    assert load_robot_config(tmp_path / "robot.yaml").urdf_path == packages.resolve(TALOS)
    (tmp_path / "robot.yaml").write_text(text.replace("talos_reduced", "missing"))
    with pytest.raises(InputError, match=r"robot\.yaml.*urdf.*installed package"):
        load_robot_config(tmp_path / "robot.yaml")
