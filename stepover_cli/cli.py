"""The ``stepover`` command: a thin shell over the Python API (load inputs, call, write)."""

from __future__ import annotations

import json
import math
import signal
import sys
from importlib import import_module
from pathlib import Path

import click

from .errors import InfeasibleError, InputError, StepoverError

EXIT_VERIFY_FAILED = 1


MAX_COM_HEIGHT = 10.0
"""m: the largest CoM height `stepover gains` takes (a humanoid's is about 1 m)."""
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130
"""128 + SIGINT; a SIGTERM leaves with 128 + 15 (Interrupted carries its own code)."""


class Interrupted(Exception):
    """SIGINT or SIGTERM arrived: unwinds like any error, so staging folders are removed."""

    def __init__(self, signum: int):
        self.exit_code = 128 + signum
        super().__init__("interrupted")


def _interrupt(signum: int, _frame) -> None:
    raise Interrupted(signum)


def preload(*modules: str) -> None:
    """Import the modules a command needs with SIGINT and SIGTERM held back: compiled
    libraries (Pinocchio, PyBullet, SciPy) turn an interrupt during their initialisation into
    an ImportError; held, the interrupt arrives just after, as an interrupt."""
    from .atomic import signals_held

    with signals_held():
        for module in modules:
            import_module(module, __package__)


def emit_json(payload: dict) -> None:
    """Print exactly one JSON object on stdout."""
    click.echo(json.dumps(payload, sort_keys=True))


def _failure(exc: BaseException) -> tuple[str, int, dict]:
    """The one line, the exit code and the JSON object of a run that ended with ``exc``."""
    if isinstance(exc, InfeasibleError):
        return f"infeasible: {exc}", exc.exit_code, {"feasible": False, "reason": str(exc)}
    if isinstance(exc, StepoverError):
        return str(exc), exc.exit_code, {"error": str(exc)}
    if isinstance(exc, click.UsageError):
        command = exc.ctx.command_path if exc.ctx is not None else "stepover"
        where = command.partition(" ")[2]
        message = (f"{where}: " if where else "") + (f"{exc.format_message()} "
                                                     f"(see '{command} --help')")
        return message, EXIT_USAGE, {"error": message}
    if isinstance(exc, click.ClickException):
        return exc.format_message(), EXIT_USAGE, {"error": exc.format_message()}
    if isinstance(exc, Interrupted):
        return "interrupted", exc.exit_code, {"error": "interrupted"}
    if isinstance(exc, (KeyboardInterrupt, click.Abort)):
        return "interrupted", EXIT_INTERRUPTED, {"error": "interrupted"}
    if isinstance(exc, OSError):
        where = f"{exc.filename}: " if exc.filename else ""
        message = f"{where}{exc.strerror or exc}"
        return message, EXIT_USAGE, {"error": message}
    raise exc


class Group(click.Group):
    """The command group: every way a run ends is one line on stderr (or one JSON object on
    stdout with ``--json``) and an exit code (DESIGN.md), never a traceback."""

    def main(self, args=None, prog_name=None, **extra):  # noqa: D102 (click's signature)
        args = list(sys.argv[1:] if args is None else args)
        previous = signal.signal(signal.SIGTERM, _interrupt)
        try:
            code = super().main(args=args, prog_name=prog_name or "stepover",
                                standalone_mode=False, **extra)
        except (Exception, KeyboardInterrupt) as exc:  # noqa: BLE001 (each kind mapped below)
            message, code, payload = _failure(exc)
            if "--json" in args:
                emit_json(dict(payload, exit_code=code))
            click.echo(f"stepover: {message}", err=True)
        finally:
            signal.signal(signal.SIGTERM, previous)
        sys.exit(code if isinstance(code, int) else 0)

    def invoke(self, ctx: click.Context):
        """Ctrl-C becomes Interrupted here, before click would print its own blank line."""
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            pass
        raise Interrupted(signal.SIGINT)


@click.group(cls=Group, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="stepover")
def main() -> None:
    """Plan, verify and plot a humanoid's dynamic step over a large obstacle."""


def _figure(value) -> str:
    """A check's value or threshold as a person reads it."""
    if isinstance(value, bool) or value is None:
        return str(value)
    if isinstance(value, (int, float)):
        return f"{value:.4g}"
    return str(value)


@main.command()
@click.argument("obstacle")
@click.option("-o", "--output", "output", type=click.Path(file_okay=False, path_type=Path),
              default=Path("motion"), show_default=True, help="Motion directory to write.")
@click.option("--robot", help="Bundled robot name, or path to a robot.yaml or its folder.")
@click.option("--profile", help="Bundled profile name, or path to a profile YAML.")
@click.option("--name", "basename", help="Basename of the .pos/.zmp/.waist files.")
@click.option("--search-budget", type=int, help="Trials of the parameter search when the "
              "profile's motion breaks a bound (default: the profile's search.budget).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def plan(obstacle, output, robot, profile, basename, search_budget, as_json):
    """Plan the step over OBSTACLE (a YAML file, or a bundled sample's name: see `stepover
    samples`) and write the motion directory."""
    preload(".api", ".planner.pipeline", ".planner.search.choose", ".motion.writers")
    from .api import plan as plan_api
    from .progress import progress_bar

    with progress_bar(None, "search") as update:
        result = plan_api(obstacle, output=output, robot=robot, profile=profile,
                          name=basename, search_budget=search_budget, progress=update)
    searched = result.search
    info = dict(result.summary, output=str(output), files=sorted(p.name for p in result.files),
                warnings=list(result.warnings),
                search=None if searched is None else {
                    "trials": len(searched.trials), "objective": searched.best_objective,
                    "seed": searched.seed, "sampler": searched.sampler})
    if as_json:
        emit_json(info)
        return
    for warning in result.warnings:
        click.echo(f"warning: {warning}", err=True)
    click.echo(f"feasible: step length {info['step_length']:.3f} m, hip height "
               f"{info['hip_height']:.3f} m, motion {info['duration']:.2f} s")
    click.echo(f"ZMP error max {info['zmp_error_max_stage1'] * 1000:.1f} mm before, "
               f"{info['zmp_error_max_stage2'] * 1000:.1f} mm after the second stage")
    click.echo(f"min knee {info['min_knee_deg']:.1f} deg; min clearance "
               f"{info['min_clearance'] * 1000:.1f} mm to the obstacle "
               f"({info['min_clearance_safety_box'] * 1000:.1f} mm to its safety box)")
    if searched is not None:
        click.echo(f"parameters searched: {len(searched.trials)} trials ({searched.sampler}, "
                   f"seed {searched.seed}); the effective profile is {output}/profile.yaml")
    click.echo(f"wrote {output}/")


@main.command()
@click.argument("motion_dir", type=click.Path(file_okay=False, path_type=Path))
@click.option("--profile", help="Profile name or path (default: the one used to plan).")
@click.option("--stabilizer/--no-stabilizer", default=None, help="ZMP feedback at the ankles.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def verify(motion_dir, profile, stabilizer, as_json):
    """Play MOTION_DIR in a PyBullet dynamic simulation and check it."""
    preload(".api", ".verification.run")
    from .api import verify as verify_api

    report = verify_api(motion_dir, profile=profile, stabilizer=stabilizer)
    failed = report.failed()
    if as_json:
        emit_json({"passed": report.passed, "checks": report.to_dict()["checks"],
                   "failed": [c.name for c in failed],
                   "report": str(Path(motion_dir) / "verify" / "report.json")})
    else:
        for check in report.checks:
            mark = "pass" if check.passed else "FAIL"
            click.echo(f"{mark}  {check.name}: {_figure(check.value)} {check.unit} "
                       f"(threshold {_figure(check.threshold)} {check.unit})")
        verdict = "passed" if report.passed else f"FAILED: {', '.join(c.name for c in failed)}"
        click.echo(f"verification {verdict}; report: {Path(motion_dir) / 'verify' / 'report.md'}")
    if not report.passed:
        sys.exit(EXIT_VERIFY_FAILED)


@main.command()
@click.argument("motion_dir", type=click.Path(file_okay=False, path_type=Path))
@click.option("-o", "--output", type=click.Path(file_okay=False, path_type=Path),
              help="Figure directory (default: MOTION_DIR/plots).")
@click.option("--format", "fmt", type=click.Choice(["png", "svg", "pdf"]), default="png",
              show_default=True)
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def plot(motion_dir, output, fmt, as_json):
    """Draw the figures of MOTION_DIR (the paper's Figs. 2-5 and more)."""
    preload(".api", ".plot")
    from .api import plot as plot_api

    result = plot_api(motion_dir, output=output, fmt=fmt)
    if as_json:
        emit_json({"figures": {path.stem: str(path) for path in result.files},
                   "missing": list(result.missing)})
        return
    for path in result.files:
        click.echo(str(path))
    for note in result.missing:
        click.echo(f"note: {note}", err=True)


@main.command()
@click.option("--profile", help="Profile name or path.")
@click.option("--com-height", type=float, help="CoM height z_c in metres (default: profile's, "
              "or the robot's where the profile leaves it null).")
@click.option("--robot", help="The robot whose CoM height a null preview.com_height takes "
              "(default: hrp2).")
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path),
              help="Write to FILE instead of stdout.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def gains(profile, com_height, robot, output, as_json):
    """Print the preview-control gains in the layout of PreviewControlParameters.ini."""
    preload(".planner.preview_control")
    from .config import resolve_profile
    from .planner.preview_control import format_gains_ini, preview_gains

    settings = resolve_profile(profile).preview
    if com_height is not None and not 0.0 < com_height <= MAX_COM_HEIGHT:
        raise InputError("gains", "--com-height", f"a height in metres in (0, {MAX_COM_HEIGHT:g}]",
                         com_height)
    z_c = com_height or settings.com_height
    if z_c is None:
        from .config import resolve_robot
        from .planner.robot_fit import com_height as robot_com_height
        from .robot import load_robot

        z_c = robot_com_height(load_robot(resolve_robot(robot or "hrp2")))
    gains_ = preview_gains(z_c, settings.dt, settings.preview_time, settings.q_error,
                           settings.r_input)
    text = format_gains_ini(gains_)
    if output is not None:
        output.write_text(text, encoding="utf-8")
    if as_json:
        emit_json({"com_height": gains_.com_height, "dt": gains_.dt,
                   "preview_time": gains_.preview_time,
                   "state_gain": [float(v) for v in gains_.state_gain],
                   "integral_gain": float(gains_.integral_gain),
                   "preview_gains": [float(v) for v in gains_.preview_gains],
                   "ini": str(output) if output is not None else None})
        return
    if output is None:
        click.echo(text, nl=not text.endswith("\n"))
        return
    click.echo(str(output), err=True)


@main.group()
def robot() -> None:
    """Robot models."""


@robot.command("build")
@click.argument("robot_dir", type=click.Path(file_okay=False, exists=True, path_type=Path))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def robot_build(robot_dir, as_json):
    """Generate ROBOT_DIR's URDF from its model.yaml."""
    preload(".robot.urdf_builder")
    from .robot.urdf_builder import write_robot

    urdf = write_robot(robot_dir)
    if as_json:
        emit_json({"urdf": str(urdf)})
    else:
        click.echo(str(urdf))


@robot.command("init")
@click.argument("urdf")
@click.option("-o", "--output", type=click.Path(file_okay=False, path_type=Path),
              default=Path("robot"), show_default=True, help="Robot directory to write.")
@click.option("--srdf", help="SRDF (a path or a package:// URI) whose group state "
              "'half_sitting' gives the standing posture.")
@click.option("--name", help="The robot's name (default: the URDF's file name).")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def robot_init(urdf, output, srdf, name, as_json):
    """Write a robot directory (robot.yaml referring to URDF, a path or a package:// URI of
    an installed package) for a humanoid with 6-joint legs, and say what was guessed and
    must be checked."""
    preload(".api", ".robot.discovery")
    from .api import init_robot

    found = init_robot(urdf, output, srdf=srdf, name=name)
    info = {"robot_yaml": str(output / "robot.yaml"), "mass": found.mass,
            "com_height": found.com_height, "massless_links": list(found.massless_links),
            "guesses": [{"field": g.field, "reason": g.reason} for g in found.guesses]}
    if as_json:
        emit_json(info)
        return
    click.echo(f"wrote {info['robot_yaml']}: {found.mass:.2f} kg, CoM {found.com_height:.3f} m "
               f"above the soles at half-sitting (set preview.com_height to it in a profile)")
    if found.massless_links:
        click.echo("links without an inertial (massless, as the URDF specification reads "
                   f"them): {', '.join(found.massless_links)}")
    for guess in found.guesses:
        click.echo(f"check {guess.field}: {guess.reason}")


@main.command()
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def samples(as_json):
    """List the bundled sample obstacles (`stepover plan NAME` plans one)."""
    from .config import load_obstacle, names
    from .config.bundled import sample_file

    rows = []
    for name in names("samples"):
        spec = load_obstacle(sample_file(name))
        ob = spec.obstacle
        rows.append({"name": name, "height": ob.height, "width": ob.width, "length": ob.length,
                     "position": list(ob.position), "yaw_deg": round(math.degrees(ob.yaw), 9),
                     "robot": spec.robot, "profile": spec.profile})
    if as_json:
        emit_json({"samples": rows})
        return
    for row in rows:
        click.echo(f"{row['name']:<16} {row['height']:.3f} m high, {row['width']:.3f} m wide, "
                   f"yaw {row['yaw_deg']:g} deg, robot {row['robot'] or 'default'}")


@main.command()
@click.option("--heights", help="Obstacle heights O_h, comma-separated metres "
              "(default 0.05,0.10,0.15,0.18,0.20,0.25).")
@click.option("--widths", help="Obstacle widths O_w, comma-separated metres "
              "(default 0.02,0.05,0.10,0.20,0.30).")
@click.option("--yaw-deg", "yaws", help="Obstacle yaws, comma-separated degrees (default 0).")
@click.option("--lateral", "laterals", help="Sideways offsets of the obstacle's centre, "
              "comma-separated metres (default 0).")
@click.option("--robot", help="Bundled robot name, or path to a robot.yaml or its folder.")
@click.option("--profile", help="Bundled profile name, or path to a profile YAML.")
@click.option("--verify", is_flag=True, help="Also verify every planned cell in simulation.")
@click.option("--workers", type=int, help="Local Dask workers (default: the CPU count).")
@click.option("--scheduler", help="Address of a running Dask scheduler (tcp://HOST:PORT) "
              "instead of a local cluster.")
@click.option("-o", "--output", type=click.Path(file_okay=False, path_type=Path),
              default=Path("envelope"), show_default=True, help="Folder of the results.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def envelope(heights, widths, yaws, laterals, robot, profile, verify, workers, scheduler,
             output, as_json):
    """Plan (and verify) a grid of obstacles on Dask; a table and a map in OUTPUT."""
    preload(".api", ".envelope.run", ".planner.pipeline", "distributed")
    from .api import envelope as envelope_api
    from .envelope.grid import parse_list

    result = envelope_api(
        output, heights=parse_list(heights, "--heights", positive=True),
        widths=parse_list(widths, "--widths", positive=True),
        yaws_deg=parse_list(yaws, "--yaw-deg", positive=False),
        laterals=parse_list(laterals, "--lateral", positive=False),
        robot=robot, profile=profile, verify=verify, workers=workers, scheduler=scheduler)
    info = dict(result.summary, files=[str(p) for p in result.files])
    if as_json:
        info.pop("results")
        emit_json(info)
        return
    counts = ", ".join(f"{n} {o}" for o, n in info["outcomes"].items() if n)
    engine = info["engine"]
    where = (f" on {engine['workers']} {engine['kind']} worker(s) at {engine['scheduler']}"
             if engine else "")
    click.echo(f"{info['cells']} cells ({info['computed']} computed{where}): {counts}")
    for path in result.files:
        click.echo(str(path))
