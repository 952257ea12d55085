"""Running the cells of an envelope as Dask tasks: a local cluster by default, or the workers
of any Dask scheduler; each result is written as it arrives, so a run that stops resumes."""

from __future__ import annotations

import hashlib
import json
import logging
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path

from ..atomic import check_writable, exclusive, write_text
from ..errors import InputError
from ..progress import progress_bar
from .cells import CellResult, Setup, run_cell
from .grid import Cell

CONNECT_TIMEOUT = "5s"
"""How long to try to reach a Dask scheduler named by address."""
WORKER_TIMEOUT = "30s"
"""How long to wait for the scheduler's first worker."""


@dataclass(frozen=True)
class Engine:
    """Where the cells ran: ``kind`` "local" (a cluster this run started) or "scheduler"
    (an existing one), the scheduler's address and the number of workers."""

    kind: str
    scheduler: str
    workers: int


@dataclass(frozen=True)
class Envelope:
    """The cells in grid order, where they ran and how many were computed by this run (the
    others were read back from an earlier run into the same folder)."""

    results: tuple[CellResult, ...]
    engine: Engine | None
    computed: int


def setup_key(setup: Setup) -> str:
    """The fingerprint of what decides a cell's result: the robot (its config and URDF
    bytes), the profile (every value) and whether it was verified."""
    urdf = Path(setup.robot.urdf_path).read_bytes()
    profile = replace(setup.profile, path="")
    text = repr((replace(setup.robot, path=""), hashlib.sha256(urdf).hexdigest(), profile,
                 setup.verify))
    return hashlib.sha256(text.encode()).hexdigest()


def run_envelope(grid: tuple[Cell, ...], setup: Setup, workers: int, scheduler: str | None,
                 progress: bool | None) -> Envelope:
    """Compute the cells of ``grid`` not yet in ``setup.output`` (same setup) on Dask."""
    out = Path(setup.output)
    check_writable(out / "cells")
    (out / "cells").mkdir(parents=True, exist_ok=True)
    with exclusive(out):
        key = setup_key(setup)
        done = {c.name: r for c in grid if (r := _previous(out, c, key)) is not None}
        todo = [c for c in grid if c.name not in done]
        engine = None
        if todo:
            with _client(workers, scheduler) as (client, engine), \
                    progress_bar(progress, "envelope") as update:
                _compute(client, todo, setup, key, done, lambda: update and update(
                    len(done) / len(grid)))
        return Envelope(tuple(done[c.name] for c in grid), engine, len(todo))


def _compute(client, todo: list[Cell], setup: Setup, key: str, done: dict, tick) -> None:
    from distributed import as_completed

    futures = client.map(run_cell, todo, setup=setup, pure=False)
    for _, result in as_completed(futures, with_results=True):
        write_text(_result_path(Path(setup.output), result.cell),
                   json.dumps({"setup": key, "result": result.to_dict()}, sort_keys=True))
        done[result.cell.name] = result
        tick()


def _result_path(out: Path, cell: Cell) -> Path:
    return out / "cells" / f"{cell.name}.json"


def _previous(out: Path, cell: Cell, key: str) -> CellResult | None:
    """The result of ``cell`` an earlier run with the same setup left, if any."""
    path = _result_path(out, cell)
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    if not isinstance(data, dict) or data.get("setup") != key:
        return None
    return CellResult.from_dict(data.get("result"), str(path))


@contextmanager
def _client(workers: int, scheduler: str | None) -> Iterator[tuple[object, Engine]]:
    """A Dask client: of the scheduler at ``scheduler``, or of a local cluster of
    ``workers`` single-threaded worker processes started (and stopped) here."""
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            client = Client(scheduler, timeout=CONNECT_TIMEOUT)
        except (OSError, TimeoutError) as exc:
            raise InputError("--scheduler", "", "the address of a running Dask scheduler "
                             "(tcp://HOST:PORT)", f"{scheduler}: {exc}") from None
        with client:
            try:
                client.wait_for_workers(1, timeout=WORKER_TIMEOUT)
            except TimeoutError:
                raise InputError("--scheduler", "", "a scheduler with at least one worker",
                                 scheduler) from None
            yield client, Engine("scheduler", scheduler, len(client.scheduler_info()["workers"]))
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                      dashboard_address=None, silence_logs=logging.ERROR) as cluster, \
            Client(cluster) as client:
        yield client, Engine("local", cluster.scheduler_address, workers)
