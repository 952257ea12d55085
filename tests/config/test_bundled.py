"""Bundled robots, profiles and samples: found by name from anywhere, paths still work."""

import pytest

from stepover_cli.config import (
    load_obstacle,
    names,
    resolve_obstacle,
    resolve_profile,
    resolve_robot,
)
from stepover_cli.config.bundled import is_name
from stepover_cli.errors import InputError


def test_every_bundled_sample_loads_and_names_a_bundled_robot_and_profile():
    for name in names("samples"):
        spec = load_obstacle(resolve_obstacle(name))
        assert spec.obstacle.height > 0
        assert spec.robot in names("robots")
        assert spec.profile in names("profiles")


def test_names_resolve_from_another_working_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert resolve_robot("hrp2").urdf_path.is_file()
    assert resolve_profile("paper").name == "paper"
    assert resolve_obstacle("paper-15x5").is_file()


def test_defaults_are_the_bundled_robot_and_profile(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert resolve_robot(None).name == "hrp2"
    assert resolve_profile(None).name == "paper"


def test_an_own_file_by_path_wins_over_a_bundled_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "paper.yaml").write_text("name: mine\n")
    assert resolve_profile("paper.yaml").name == "mine"
    assert resolve_profile("paper").name == "paper"


def test_a_robot_folder_by_path(tmp_path):
    folder = resolve_robot("hrp2").urdf_path.parent
    assert resolve_robot(str(folder)).name == "hrp2"


@pytest.mark.parametrize("resolve", [resolve_robot, resolve_profile, resolve_obstacle])
def test_an_unknown_name_lists_the_bundled_ones(resolve):
    with pytest.raises(InputError, match="bundled"):
        resolve("no-such-thing")


def test_what_counts_as_a_name():
    assert is_name("paper-15x5")
    assert not is_name("samples/paper-15x5")
    assert not is_name("paper.yaml")
    assert not is_name("..")
