"""Atomic output: complete or absent, never mixed; one writer at a time."""

import pytest

from stepover_cli.atomic import atomic_file, replaced_directory, write_text
from stepover_cli.errors import InputError


def test_a_failed_file_write_leaves_the_old_content_and_no_temporary(tmp_path):
    path = tmp_path / "a.txt"
    write_text(path, "old")
    with pytest.raises(RuntimeError), atomic_file(path) as stream:
        stream.write("new, half")
        raise RuntimeError("crash")
    assert path.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]


def test_a_directory_is_replaced_as_a_whole(tmp_path):
    target = tmp_path / "motion"
    with replaced_directory(target) as staging:
        (staging / "old.pos").write_text("1")
        (staging / "verify").mkdir()
    with replaced_directory(target) as staging:
        (staging / "new.pos").write_text("2")
    assert sorted(p.name for p in target.iterdir()) == ["new.pos"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["motion"]


@pytest.mark.parametrize("error", [RuntimeError, KeyboardInterrupt])
def test_an_interrupted_directory_write_keeps_the_previous_one(tmp_path, error):
    target = tmp_path / "motion"
    with replaced_directory(target) as staging:
        (staging / "a.pos").write_text("1")
    with pytest.raises(error), replaced_directory(target) as staging:
        (staging / "b.pos").write_text("2")
        raise error()
    assert sorted(p.name for p in target.iterdir()) == ["a.pos"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["motion"]


def test_a_second_writer_of_the_same_target_is_refused(tmp_path):
    target = tmp_path / "motion"
    with replaced_directory(target) as staging:
        (staging / "first").write_text("1")
        with pytest.raises(InputError, match="another run"), replaced_directory(target):
            pass
    assert sorted(p.name for p in target.iterdir()) == ["first"]


def test_leftovers_of_a_killed_run_are_removed_by_the_next(tmp_path):
    target = tmp_path / "motion"
    (tmp_path / ".motion.staging-dead").mkdir()
    (tmp_path / ".motion.staging-dead" / "half.pos").write_text("partial")
    with replaced_directory(target) as staging:
        (staging / "a.pos").write_text("1")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["motion"]
