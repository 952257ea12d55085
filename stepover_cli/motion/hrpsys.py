"""Motion files played by hrpsys SequencePlayer (loadPattern): .pos, .zmp, .waist.

Each file is plain text: a time (s), then a fixed number `dim` of values, then the next
time, and so on, whitespace separated. SequencePlayer reads tokens, not lines, and takes
the difference of consecutive times as the interval to interpolate over, so times must
increase strictly. The writer puts one sample on a line.

- .pos: joint angles (rad) in the robot model's joint order.
- .zmp: the reference ZMP (m) in the root (waist) link frame; z is about minus the
  waist height above the ground.
- .waist: root link position (m) and roll, pitch, yaw (rad) in the world frame.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..robot.geometry import rpy_to_matrix
from .text_table import format_table

ZMP_DIM = 3
WAIST_DIM = 6
TIME_FORMAT = "%.12g"
"""Times with 12 significant digits: 0.005-step times print as exact decimals (0.005, 1.23)
and keep 1 ns resolution up to 1000 s."""


class HrpsysFormatError(ValueError):
    """A motion file that SequencePlayer could not play, or data that cannot be written as one.

    The message is one line and names the file.
    """

    def __init__(self, path: str | os.PathLike, message: str):
        self.path = str(path)
        self.message = message
        super().__init__(f"{self.path}: {message}")


def _parse_numbers(path: Path, text: str) -> np.ndarray:
    """All whitespace-separated tokens of `text` as floats, (K,)."""
    tokens = text.split()
    try:
        return np.array(tokens, dtype=np.float64)
    except ValueError:
        bad = next(i for i, token in enumerate(tokens) if not _is_number(token))
        raise HrpsysFormatError(path, f"token {bad + 1} is not a number: {tokens[bad]!r}") from None


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def read_sequence(path: str | os.PathLike, dim: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Read a SequencePlayer file: times (N,) in s and values (N, dim).

    Parsed as SequencePlayer does: a stream of whitespace-separated numbers, each sample a
    time followed by exactly `dim` values, however the lines wrap.

    Args:
        path: the file.
        dim: values per sample; None takes it from the first line's token count minus one.

    Raises:
        HrpsysFormatError: a token is not a number, the count of numbers is not a multiple
            of dim + 1, the times do not increase strictly, a value is not finite, or the
            file holds no sample.
    """
    path = Path(path)
    text = path.read_text()
    first_line = next((line for line in text.splitlines() if line.strip()), "")
    if dim is None:
        dim = len(first_line.split()) - 1
    if dim < 1:
        raise HrpsysFormatError(path, "no sample: expected a time followed by values")
    numbers = _parse_numbers(path, text)
    if numbers.size == 0 or numbers.size % (dim + 1):
        raise HrpsysFormatError(path, _count_problem(text, numbers.size, dim))
    samples = numbers.reshape(-1, dim + 1)
    not_finite = ~np.isfinite(samples).all(axis=1)
    if not_finite.any():
        raise HrpsysFormatError(path, f"sample {np.argmax(not_finite) + 1} has a non-finite value")
    times, values = samples[:, 0], samples[:, 1:]
    not_increasing = np.diff(times) <= 0.0
    if not_increasing.any():
        k = int(np.argmax(not_increasing))
        raise HrpsysFormatError(
            path,
            f"times must increase strictly: sample {k + 2} at {times[k + 1]!r} s "
            f"follows {times[k]!r} s",
        )
    return times, values


def _count_problem(text: str, count: int, dim: int) -> str:
    """Why ``count`` numbers do not make samples of 1 time + ``dim`` values: the first line
    that holds another count, where the samples are one a line."""
    for number, line in enumerate(text.splitlines(), start=1):
        tokens = len(line.split())
        if tokens and tokens != dim + 1:
            return (f"line {number} has {tokens} numbers, expected 1 time + {dim} values "
                    f"({count} numbers in all)")
    return f"{count} numbers is not a whole count of samples of 1 time + {dim} values"


def _checked_samples(path: Path, times: np.ndarray, values: np.ndarray, dim: int | None):
    """times (N,) and values (N, dim) stacked as (N, 1 + dim) after checking they can be played."""
    times = np.asarray(times, dtype=float)
    values = np.asarray(values, dtype=float)
    if times.ndim != 1 or values.ndim != 2 or values.shape[0] != times.size or times.size == 0:
        raise HrpsysFormatError(
            path,
            f"expected times (N,) and values (N, dim) with N >= 1, got {times.shape} "
            f"and {values.shape}",
        )
    if dim is not None and values.shape[1] != dim:
        raise HrpsysFormatError(path, f"expected {dim} values a sample, got {values.shape[1]}")
    if not (np.isfinite(times).all() and np.isfinite(values).all()):
        raise HrpsysFormatError(path, "times and values must be finite")
    if np.any(np.diff(times) <= 0.0):
        raise HrpsysFormatError(path, "times must increase strictly")
    return np.column_stack([times, values])


def write_sequence(
    path: str | os.PathLike,
    times: np.ndarray,
    values: np.ndarray,
    precision: int = 12,
    dim: int | None = None,
) -> None:
    """Write a SequencePlayer file: one sample a line, the time (s) then the values.

    Times are printed with `TIME_FORMAT`, values with `precision` significant digits
    (`%.<precision>g`; the default 12 keeps 1e-9 resolution for magnitudes below 1000), so
    the same arrays always give byte-identical files. The arrays are checked before the file
    is opened; the file is written in place (the motion directory's writer stages the whole
    directory, see `stepover_cli.motion.writers`).

    Args:
        path: the file to write.
        times: sample times (N,) in s, strictly increasing.
        values: samples (N, dim).
        precision: significant digits of the values.
        dim: if given, the number of values a sample must have.

    Raises:
        HrpsysFormatError: the arrays do not make a playable file.
    """
    path = Path(path)
    samples = _checked_samples(path, times, values, dim)
    formats = [TIME_FORMAT] + [f"%.{precision}g"] * (samples.shape[1] - 1)
    with open(path, "w", encoding="ascii", newline="\n") as stream:
        stream.write(format_table(samples, formats, " "))


def write_pos(path: str | os.PathLike, times: np.ndarray, q: np.ndarray) -> None:
    """Write a .pos file: joint angles q (N, n_joints) in rad, in the robot's joint order."""
    write_sequence(path, times, q)


def write_zmp(path: str | os.PathLike, times: np.ndarray, zmp_root: np.ndarray) -> None:
    """Write a .zmp file: the reference ZMP (N, 3) in m, in the root (waist) link frame.

    See `zmp_in_root_frame` to obtain it from the world-frame ZMP and the waist pose.
    """
    write_sequence(path, times, zmp_root, dim=ZMP_DIM)


def write_waist(path: str | os.PathLike, times: np.ndarray, xyz_rpy: np.ndarray) -> None:
    """Write a .waist file: root position (m) and roll, pitch, yaw (rad), (N, 6), world frame."""
    write_sequence(path, times, xyz_rpy, dim=WAIST_DIM)


def read_pos(path: str | os.PathLike, joint_count: int) -> tuple[np.ndarray, np.ndarray]:
    """Read a .pos file: times (N,) in s, joint angles (N, joint_count) in rad, joint order."""
    return read_sequence(path, joint_count)


def read_zmp(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a .zmp file: times (N,) in s, reference ZMP (N, 3) in m in the root link frame."""
    return read_sequence(path, ZMP_DIM)


def read_waist(path: str | os.PathLike) -> tuple[np.ndarray, np.ndarray]:
    """Read a .waist file: times (N,) in s, root xyz (m) and roll-pitch-yaw (rad), world frame."""
    return read_sequence(path, WAIST_DIM)


def zmp_in_root_frame(
    zmp_world: np.ndarray, waist_xyz: np.ndarray, waist_rpy: np.ndarray
) -> np.ndarray:
    """The ZMP in the root (waist) link frame, as a .zmp file holds it.

    p^root = R_waist^T (p^world - p_waist), with R_waist = Rz(yaw) Ry(pitch) Rx(roll): hrpsys
    (OpenHRP's hrp::rotFromRpy) turns by the roll about the fixed world x axis first, then by
    the pitch about world y, then by the yaw about world z.

    Args:
        zmp_world: ZMP (N, 3) in the world frame (m).
        waist_xyz: root link position (N, 3) in the world frame (m).
        waist_rpy: root link roll, pitch, yaw (N, 3) in rad.

    Returns:
        ZMP (N, 3) in the root link frame (m).
    """
    offset = np.asarray(zmp_world, dtype=float) - np.asarray(waist_xyz, dtype=float)
    return np.einsum("nji,nj->ni", rpy_to_matrix(np.asarray(waist_rpy, dtype=float)), offset)
