"""Atomic output: a file or a whole directory appears complete or not at all.

Every writer of the project goes through here: the new content is staged beside its target
(same file system) and renamed into place only once complete; a failure removes the staging
and leaves any previous content as it was.
"""

from __future__ import annotations

import fcntl
import os
import shutil
import signal
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO

from .errors import InputError


@contextmanager
def atomic_file(path: str | os.PathLike, binary: bool = False) -> Iterator[IO]:
    """A stream to write ``path`` through: it replaces ``path`` when the block ends without
    an error (mode 0o644), and is removed otherwise."""
    path = Path(path)
    handle, staging = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(handle, "wb" if binary else "w", encoding=None if binary else "utf-8",
                       newline=None if binary else "") as stream:
            yield stream
        os.chmod(staging, 0o644)
        os.replace(staging, path)
    except BaseException:
        Path(staging).unlink(missing_ok=True)
        raise


def write_text(path: str | os.PathLike, text: str) -> None:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    with atomic_file(path) as stream:
        stream.write(text)


def check_writable(target: str | os.PathLike) -> None:
    """InputError unless ``target`` can be written: a file can be made in its folder (or in
    the nearest folder that exists, where the rest is still to be made). Checked before long
    work, so a read-only output fails at once rather than after the planning or simulation."""
    folder = Path(target).absolute().parent
    while not folder.exists():
        folder = folder.parent
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as exc:
        raise InputError(target, "", f"an output in a folder this run can write ({folder})",
                         exc.strerror) from None


@contextmanager
def exclusive(target: Path) -> Iterator[None]:
    """Hold the lock of ``target`` (a lock file ``.<name>.lock`` beside it, removed on
    release): a second writer of the same target gets InputError at once instead of mixing
    its output with the first one's."""
    lock_path = target.parent / f".{target.name}.lock"
    while True:
        handle = os.open(lock_path, os.O_CREAT | os.O_RDWR, 0o644)
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            os.close(handle)
            raise InputError(target, "", "an output no other stepover run is writing",
                             "another run holds its lock") from None
        if _same_file(handle, lock_path):
            break
        os.close(handle)
    try:
        yield
    finally:
        lock_path.unlink(missing_ok=True)
        os.close(handle)


def _same_file(handle: int, path: Path) -> bool:
    """Whether the locked ``handle`` is still the file at ``path`` (a releasing writer may
    have removed it between our open and our lock)."""
    try:
        return os.stat(path).st_ino == os.fstat(handle).st_ino
    except FileNotFoundError:
        return False


def _remove_leftovers(target: Path) -> None:
    """Staging and old copies of ``target`` left by a run that was killed outright."""
    for pattern in (f".{target.name}.staging-*", f".{target.name}.old-*"):
        for path in target.parent.glob(pattern):
            shutil.rmtree(path, ignore_errors=True)


@contextmanager
def replaced_directory(target: str | os.PathLike) -> Iterator[Path]:
    """A fresh staging directory that replaces ``target`` as a whole when the block ends
    without an error: the previous ``target`` (if any) is moved aside, the staging renamed
    into place, then the previous one removed. On an error (an interrupt included) the
    staging is removed and ``target`` is left as it was. The target is locked meanwhile."""
    target = Path(target)
    target.parent.mkdir(parents=True, exist_ok=True)
    with exclusive(target):
        _remove_leftovers(target)
        with _staged(target) as staging:
            yield staging


@contextmanager
def _staged(target: Path) -> Iterator[Path]:
    staging = Path(tempfile.mkdtemp(prefix=f".{target.name}.staging-", dir=target.parent))
    try:
        yield staging
        os.chmod(staging, 0o755)
        with signals_held():
            _swap(staging, target)
    finally:
        shutil.rmtree(staging, ignore_errors=True)


def _swap(staging: Path, target: Path) -> None:
    """Rename ``staging`` to ``target``, the previous ``target`` moved aside then removed."""
    if not target.exists():
        os.replace(staging, target)
        return
    old = Path(tempfile.mkdtemp(prefix=f".{target.name}.old-", dir=target.parent))
    os.replace(target, old / target.name)
    os.replace(staging, target)
    shutil.rmtree(old, ignore_errors=True)


@contextmanager
def signals_held() -> Iterator[None]:
    """SIGINT and SIGTERM held back, delivered when the block ends: for work an interrupt
    must not cut in two (between the renames of a swap there would be no target at all; in
    a compiled library's initialisation an interrupt turns into an ImportError)."""
    held = {signal.SIGINT, signal.SIGTERM}
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, held)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
