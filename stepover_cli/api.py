"""The Python API: the same results as the command line.

    from stepover_cli import plan, verify
    result = plan("paper-15x5", output="motion/")     # a bundled sample, or a YAML path
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from .atomic import check_writable
from .config import (
    Profile,
    RobotConfig,
    load_obstacle,
    resolve_obstacle,
    resolve_profile,
    resolve_robot,
)
from .errors import InputError

if TYPE_CHECKING:
    from .planner.pipeline import Plan
    from .planner.search.optimise import SearchResult
    from .robot import Robot


@dataclass(frozen=True, eq=False)
class PlanResult:
    """A planned motion: the Plan (motion and decisions), the summary, where it went, the
    profile it was planned with (the effective one), the parameter search (or None) and the
    warnings on the profile's figures against the robot's (planner/robot_fit.py)."""

    plan: Plan
    robot: Robot
    summary: dict
    files: tuple[Path, ...]
    profile: Profile
    search: SearchResult | None
    warnings: tuple[str, ...] = ()

    @property
    def motion(self):
        return self.plan.motion


def plan(obstacle_file: str | Path, output: str | Path | None = None,
         robot: str | RobotConfig | None = None, profile: str | Profile | None = None,
         name: str | None = None, search_budget: int | None = None,
         progress: Callable[[float], None] | None = None) -> PlanResult:
    """Plan the step over the obstacle of ``obstacle_file`` (a path, or the name of a bundled
    sample); write it to ``output`` if given.

    ``robot`` and ``profile`` default to the obstacle file's, then to the bundled hrp2 and
    paper. Raises InputError (bad input) or InfeasibleError (the obstacle cannot be stepped
    over).
    """
    from .motion.plan_file import summary
    from .motion.writers import check_replaceable, write_motion
    from .planner.search.choose import plan_choosing
    from .robot import load_robot

    obstacle_file = resolve_obstacle(obstacle_file)
    spec = load_obstacle(obstacle_file)
    robot_config = robot if isinstance(robot, RobotConfig) else resolve_robot(
        robot or _beside(obstacle_file, spec.robot))
    profile_given = profile if profile is not None else _beside(obstacle_file, spec.profile)
    profile_values = (profile_given if isinstance(profile_given, Profile)
                      else resolve_profile(profile_given))
    if search_budget is not None:
        profile_values = with_search_budget(profile_values, search_budget)
    if output is not None:
        basename = motion_name(name, spec.name, obstacle_file)
        check_replaceable(Path(output))
        check_writable(output)
    loaded = load_robot(robot_config)
    chosen = plan_choosing(loaded, spec.obstacle, profile_values, progress)
    files: tuple[Path, ...] = ()
    if output is not None:
        inputs = {"obstacle_file": Path(obstacle_file).name, "robot": robot_config.name,
                  "profile": profile_values.name if isinstance(profile_given, Profile | None)
                  else str(profile_given)}
        files = tuple(write_motion(chosen, loaded, Path(output), basename, inputs))
    return PlanResult(plan=chosen.plan, robot=loaded, summary=summary(chosen.plan),
                      files=files, profile=chosen.profile, search=chosen.search,
                      warnings=chosen.warnings)


def with_search_budget(profile: Profile, budget: int) -> Profile:
    """``profile`` with ``search.budget`` = ``budget`` (``--search-budget``), checked as the
    profile's own field is."""
    from .config.profile import MAX_SEARCH_BUDGET

    if isinstance(budget, bool) or not 0 <= budget <= MAX_SEARCH_BUDGET:
        raise InputError("--search-budget", "", f"a number of trials from 0 to "
                         f"{MAX_SEARCH_BUDGET}", budget)
    return dataclasses.replace(profile, search=dataclasses.replace(profile.search,
                                                                   budget=budget))


NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
"""A motion name: a plain file stem of at most 100 characters, so <name>.pos stays inside the
motion directory on every file system."""


def motion_name(given: str | None, in_file: str | None, obstacle_file: Path) -> str:
    """The basename of the .pos/.zmp/.waist files: ``--name``, else the obstacle file's
    ``name``, else the file's stem; InputError unless it is a plain file stem."""
    source, field, value = (("--name", "", given) if given is not None else
                            (obstacle_file, "name", in_file) if in_file is not None else
                            (obstacle_file, "", Path(obstacle_file).stem))
    if not NAME_PATTERN.fullmatch(value):
        raise InputError(source, field, "a plain file name of letters, digits, '.', '_' and "
                         "'-' (at most 100 characters, no folder)", value)
    return value


def _beside(obstacle_file: str | Path, reference: str | None) -> str | None:
    """A robot or profile named in an obstacle file: a relative path there is relative to
    the obstacle file's folder; a name stays a name."""
    if reference is None:
        return None
    candidate = Path(obstacle_file).parent / reference
    return str(candidate) if candidate.exists() else reference


def verify(motion_dir: str | Path, profile: str | None = None, stabilizer: bool | None = None,
           progress: bool | None = None):
    """Simulate and check a motion directory (``stepover verify``); returns the VerifyReport."""
    from .verification.run import verify_motion

    return verify_motion(motion_dir, profile=profile, stabilizer=stabilizer, progress=progress)


def plot(motion_dir: str | Path, output: str | Path | None = None, fmt: str = "png"):
    """Draw the figures of a motion directory (``stepover plot``); returns the PlotResult."""
    from .plot import plot_motion

    return plot_motion(motion_dir, output=output, fmt=fmt)


@dataclass(frozen=True, eq=False)
class EnvelopeResult:
    """An envelope run: its cells (``envelope.results``), where they ran, the files written
    (envelope.csv, envelope.json, envelope.png) and the JSON summary."""

    envelope: object
    files: tuple[Path, ...]
    summary: dict


def envelope(output: str | Path, heights=None, widths=None, yaws_deg=None, laterals=None,
             robot: str | None = None, profile: str | None = None, verify: bool = False,
             workers: int | None = None, scheduler: str | None = None,
             progress: bool | None = None) -> EnvelopeResult:
    """Plan (and verify) every obstacle of the grid on Dask (``stepover envelope``): a local
    cluster of ``workers`` processes (default: the CPU count), or the scheduler at
    ``scheduler``. Cells already in ``output`` with the same robot, profile and ``verify``
    are not computed again."""
    import os

    from .envelope.cells import Setup
    from .envelope.grid import cells
    from .envelope.map import write_map
    from .envelope.run import run_envelope
    from .envelope.table import summary, write_tables

    if workers is not None and workers < 1:
        raise InputError("--workers", "", "a number of workers >= 1", workers)
    setup = Setup(robot=resolve_robot(robot), profile=resolve_profile(profile), verify=verify,
                  output=str(Path(output)))
    grid = cells(heights, widths, yaws_deg, laterals)
    result = run_envelope(grid, setup, workers or os.cpu_count() or 1, scheduler, progress)
    files = (*write_tables(Path(output), result, setup),
             write_map(Path(output) / "envelope.png", result.results))
    return EnvelopeResult(envelope=result, files=files, summary=summary(result, setup))


def init_robot(urdf: str | Path, output: str | Path, srdf: str | Path | None = None,
               name: str | None = None):
    """Write ``output``/robot.yaml for the humanoid ``urdf`` (robot/discovery.py), the URDF
    referred to where it is (by its package:// URI when an installed package holds it), and
    load it back as the planner would: a robot.yaml that does
    not load is not left behind. Returns the Discovery."""
    import os

    import yaml

    from .atomic import write_text
    from .config import load_robot_config, packages
    from .robot import load_robot
    from .robot.discovery import discover

    urdf, output = packages.named_file(str(urdf)), Path(output)
    if not urdf.is_file():
        raise InputError(urdf, "", "an existing URDF file", str(urdf))
    found = discover(urdf, None if srdf is None else packages.named_file(str(srdf)))
    check_writable(output / "robot.yaml")
    output.mkdir(parents=True, exist_ok=True)
    mapping = dict(found.robot_yaml, name=name or found.robot_yaml["name"],
                   urdf=packages.uri_of(urdf) or os.path.relpath(urdf.resolve(),
                                                                 output.resolve()))
    header = [f"# robot.yaml for {urdf.name}, written by `stepover robot init`.",
              "# Check these values, found by rules that may not hold for this robot:"]
    header += [f"#   {g.field}: {g.reason}" for g in found.guesses]
    target = output / "robot.yaml"
    write_text(target, "\n".join(header) + "\n" + yaml.safe_dump(
        mapping, sort_keys=False, default_flow_style=None, width=96))
    try:
        load_robot(load_robot_config(target))
    except BaseException:
        target.unlink(missing_ok=True)
        raise
    return found

