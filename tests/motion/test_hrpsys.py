"""hrpsys SequencePlayer files: the shipped SampleRobot samples, round trips, errors, frames."""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest

from stepover_cli.motion.hrpsys import (
    HrpsysFormatError,
    read_pos,
    read_sequence,
    read_waist,
    read_zmp,
    write_pos,
    write_sequence,
    write_waist,
    write_zmp,
    zmp_in_root_frame,
)

SAMPLES = Path(__file__).resolve().parents[3] / "shared" / "reference" / "hrpsys-samples"
SAMPLE = SAMPLES / "samplerobot-gopos000"
SAMPLE_ROBOT_JOINTS = 29
SAMPLE_PERIOD = 0.002

needs_samples = pytest.mark.skipif(
    not SAMPLES.is_dir(),
    reason="hrpsys SampleRobot samples (shared/reference/hrpsys-samples beside the clone) absent",
)


@needs_samples
@pytest.mark.parametrize(
    ("suffix", "reader", "dim"),
    [
        (".pos", lambda p: read_pos(p, SAMPLE_ROBOT_JOINTS), SAMPLE_ROBOT_JOINTS),
        (".zmp", read_zmp, 3),
        (".waist", read_waist, 6),
    ],
)
def test_samplerobot_files_parse(suffix, reader, dim):
    path = SAMPLE.with_suffix(suffix)
    times, values = reader(path)
    assert times.shape == (1999,)
    assert values.shape == (1999, dim)
    assert times[0] == 0.0
    np.testing.assert_allclose(np.diff(times), SAMPLE_PERIOD, atol=1e-9)
    inferred_times, inferred_values = read_sequence(path)
    np.testing.assert_array_equal(inferred_values, values)
    np.testing.assert_array_equal(inferred_times, times)


@needs_samples
def test_samplerobot_zmp_is_given_in_the_waist_frame():
    _, zmp = read_zmp(SAMPLE.with_suffix(".zmp"))
    _, waist = read_waist(SAMPLE.with_suffix(".waist"))
    assert np.all(np.abs(zmp[:, 2] + waist[:, 2]) < 0.01)


@needs_samples
def test_samplerobot_zmp_in_world_maps_to_the_file_frame():
    # the world ZMP of the sample lies on the ground (z = 0); mapping it back into the root
    # frame must give the .zmp file's values to within the file's printed precision
    _, zmp_root = read_zmp(SAMPLE.with_suffix(".zmp"))
    _, waist = read_waist(SAMPLE.with_suffix(".waist"))
    zmp_world = _root_to_world(zmp_root, waist[:, :3], waist[:, 3:])
    assert np.all(np.abs(zmp_world[:, 2]) < 0.005)
    np.testing.assert_allclose(
        zmp_in_root_frame(zmp_world, waist[:, :3], waist[:, 3:]), zmp_root, atol=1e-12
    )


def _rot_x(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _rot_y(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def _rot_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _root_to_world(p_root, waist_xyz, waist_rpy):
    """p_world = p_waist + Rz(yaw) Ry(pitch) Rx(roll) p_root, one sample at a time."""
    rotations = [_rot_z(y) @ _rot_y(p) @ _rot_x(r) for r, p, y in waist_rpy]
    return np.array([w + rot @ p for w, rot, p in zip(waist_xyz, rotations, p_root, strict=True)])


def test_zmp_in_root_frame_undoes_a_yawed_waist():
    # waist 0.6 m above (1, 2), turned 90 deg left: a ZMP 0.1 m ahead of the robot in
    # world x is 0.1 m to its right, i.e. at root y = -0.1
    zmp_world = np.array([[1.1, 2.0, 0.0], [1.0, 2.1, 0.0]])
    waist_xyz = np.array([[1.0, 2.0, 0.6]] * 2)
    waist_rpy = np.array([[0.0, 0.0, np.pi / 2]] * 2)
    np.testing.assert_allclose(
        zmp_in_root_frame(zmp_world, waist_xyz, waist_rpy),
        [[0.0, -0.1, -0.6], [0.1, 0.0, -0.6]],
        atol=1e-12,
    )


def test_zmp_in_root_frame_uses_roll_then_pitch_then_yaw_about_fixed_axes():
    rng = np.random.default_rng(7)
    p_root = rng.normal(size=(50, 3))
    waist_xyz = rng.normal(size=(50, 3))
    waist_rpy = rng.uniform(-1.0, 1.0, size=(50, 3))
    p_world = _root_to_world(p_root, waist_xyz, waist_rpy)
    np.testing.assert_allclose(zmp_in_root_frame(p_world, waist_xyz, waist_rpy), p_root, atol=1e-12)


def _motion(n=400, dim=7, dt=0.005):
    rng = np.random.default_rng(3)
    times = np.arange(n) * dt
    values = np.cumsum(rng.normal(scale=0.01, size=(n, dim)), axis=0) + rng.uniform(-2, 2, dim)
    return times, values


def test_write_then_read_round_trips_and_is_byte_identical(tmp_path):
    times, values = _motion()
    first, second = tmp_path / "a.pos", tmp_path / "b.pos"
    write_pos(first, times, values)
    write_pos(second, times, values)
    assert first.read_bytes() == second.read_bytes()
    text = first.read_text()
    assert text.endswith("\n")
    assert len(text.splitlines()) == times.size
    assert [line.split()[0] for line in text.splitlines()[:4]] == ["0", "0.005", "0.01", "0.015"]
    assert text.splitlines()[246].split()[0] == "1.23"
    read_times, read_values = read_pos(first, values.shape[1])
    np.testing.assert_allclose(read_times, times, atol=1e-12)
    np.testing.assert_allclose(read_values, values, atol=1e-9)
    assert sorted(tmp_path.iterdir()) == [first, second]


def test_zmp_and_waist_writers_round_trip(tmp_path):
    times, values = _motion(dim=6)
    write_zmp(tmp_path / "m.zmp", times, values[:, :3])
    write_waist(tmp_path / "m.waist", times, values)
    np.testing.assert_allclose(read_zmp(tmp_path / "m.zmp")[1], values[:, :3], atol=1e-9)
    np.testing.assert_allclose(read_waist(tmp_path / "m.waist")[1], values, atol=1e-9)


def test_wrapped_lines_parse_like_one_sample_a_line(tmp_path):
    times, values = _motion(n=20, dim=5)
    original = tmp_path / "m.pos"
    write_sequence(original, times, values)
    tokens = original.read_text().split()
    wrapped = tmp_path / "wrapped.pos"
    wrapped.write_text("\n".join(" \t".join(tokens[i : i + 4]) for i in range(0, len(tokens), 4)))
    expected = read_sequence(original)
    got = read_sequence(wrapped, dim=5)
    np.testing.assert_array_equal(got[0], expected[0])
    np.testing.assert_array_equal(got[1], expected[1])


@pytest.mark.parametrize(
    ("text", "dim", "reason"),
    [
        pytest.param("0 1 2\n0.005 1 x\n", 2, "not a number", id="non-numeric"),
        pytest.param("0 1 2\n0.005 1\n", 2, "line 2 has 2 numbers", id="count"),
        pytest.param("0 1 2\n0.005 1 2\n0.005 1 2\n", 2, "increase strictly", id="repeated-time"),
        pytest.param("0.01 1 2\n0.005 1 2\n", 2, "increase strictly", id="decreasing-time"),
        pytest.param("0 1 2\n0.005 nan 2\n", 2, "non-finite", id="nan"),
        pytest.param("0 1 inf\n", None, "non-finite", id="inf"),
        pytest.param("", None, "no sample", id="empty"),
    ],
)
def test_read_errors_name_the_file(tmp_path, text, dim, reason):
    path = tmp_path / "broken.zmp"
    path.write_text(text)
    with pytest.raises(HrpsysFormatError, match=reason) as caught:
        read_sequence(path, dim)
    message = str(caught.value)
    assert "\n" not in message
    assert str(path) in message
    assert isinstance(caught.value, ValueError)


def test_read_zmp_rejects_a_file_of_another_dimension(tmp_path):
    times, values = _motion(n=6, dim=6)
    path = tmp_path / "m.zmp"
    write_sequence(path, times, values)
    with pytest.raises(HrpsysFormatError, match="m.zmp"):
        read_zmp(path)


@pytest.mark.parametrize(
    ("times", "values"),
    [
        pytest.param(np.array([0.0, 0.0]), np.zeros((2, 3)), id="repeated-time"),
        pytest.param(np.array([0.0, 0.005]), np.array([[0, 0, np.nan]] * 2), id="nan"),
        pytest.param(np.array([0.0, 0.005]), np.zeros((2, 4)), id="wrong-dim"),
    ],
)
def test_failed_write_leaves_no_file(tmp_path, times, values):
    path = tmp_path / "m.zmp"
    path.write_text("0 1 2 3\n")
    with pytest.raises(HrpsysFormatError, match="m.zmp"):
        write_zmp(path, times, values)
    assert path.read_text() == "0 1 2 3\n"
    assert list(tmp_path.iterdir()) == [path]


def test_a_sequence_file_holds_numpy_savetxt_text(tmp_path):
    """The one-pass writer prints what np.savetxt prints, digit for digit, also for values
    that need an exponent or a sign."""
    times = np.arange(1, 51) * 0.005
    values = np.random.default_rng(1).normal(size=(50, 4)) * 10.0 ** np.arange(-9, 11, 5)
    values[0] = [0.0, -0.0, 1e-300, -123456.789]
    write_sequence(tmp_path / "m.pos", times, values)
    expected = io.StringIO()
    np.savetxt(expected, np.column_stack([times, values]), fmt="%.12g", delimiter=" ")
    assert (tmp_path / "m.pos").read_text() == expected.getvalue()
