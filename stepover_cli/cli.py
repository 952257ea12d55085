"""The ``stepover`` command: a thin shell over the Python API (load inputs, call, write)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from .errors import InfeasibleError, InputError

EXIT_OK, EXIT_VERIFY_FAILED, EXIT_BAD_INPUT, EXIT_INFEASIBLE = 0, 1, 2, 3


def fail(message: str, code: int) -> None:
    """Print one line on stderr and leave with ``code``."""
    click.echo(f"stepover: {message}", err=True)
    sys.exit(code)


def emit_json(payload: dict) -> None:
    """Print exactly one JSON object on stdout."""
    click.echo(json.dumps(payload, sort_keys=True))


class Group(click.Group):
    """Turns the project's errors into one line and an exit code, never a traceback."""

    def invoke(self, ctx: click.Context):
        try:
            return super().invoke(ctx)
        except InputError as exc:
            fail(str(exc), EXIT_BAD_INPUT)
        except InfeasibleError as exc:
            fail(f"infeasible: {exc}", EXIT_INFEASIBLE)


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
@click.argument("obstacle", type=click.Path(dir_okay=False, path_type=Path))
@click.option("-o", "--output", "output", type=click.Path(file_okay=False, path_type=Path),
              default=Path("motion"), show_default=True, help="Motion directory to write.")
@click.option("--robot", help="Robot name (robots/<name>/) or path to robot.yaml.")
@click.option("--profile", help="Profile name (profiles/<name>.yaml) or path.")
@click.option("--name", "basename", help="Basename of the .pos/.zmp/.waist files.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def plan(obstacle, output, robot, profile, basename, as_json):
    """Plan the step over OBSTACLE (a YAML file) and write the motion directory."""
    from .api import plan as plan_api

    try:
        result = plan_api(obstacle, output=output, robot=robot, profile=profile, name=basename)
    except InfeasibleError as exc:
        if as_json:
            emit_json({"feasible": False, "reason": str(exc)})
        raise
    info = dict(result.summary, output=str(output),
                files=sorted(p.name for p in result.files))
    if as_json:
        emit_json(info)
        return
    click.echo(f"feasible: step length {info['step_length']:.3f} m, hip height "
               f"{info['hip_height']:.3f} m, motion {info['duration']:.2f} s")
    click.echo(f"ZMP error max {info['zmp_error_max_stage1'] * 1000:.1f} mm before, "
               f"{info['zmp_error_max_stage2'] * 1000:.1f} mm after the second stage")
    click.echo(f"min knee {info['min_knee_deg']:.1f} deg; min clearance "
               f"{info['min_clearance'] * 1000:.1f} mm to the obstacle "
               f"({info['min_clearance_safety_box'] * 1000:.1f} mm to its safety box)")
    click.echo(f"wrote {output}/")


@main.command()
@click.argument("motion_dir", type=click.Path(file_okay=False, path_type=Path))
@click.option("--profile", help="Profile name or path (default: the one used to plan).")
@click.option("--stabilizer/--no-stabilizer", default=None, help="ZMP feedback at the ankles.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def verify(motion_dir, profile, stabilizer, as_json):
    """Play MOTION_DIR in a PyBullet dynamic simulation and check it."""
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
@click.option("--com-height", type=float, help="CoM height z_c in metres (default: profile's).")
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path),
              help="Write to FILE instead of stdout.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object on stdout.")
def gains(profile, com_height, output, as_json):
    """Print the preview-control gains in the layout of PreviewControlParameters.ini."""
    from .config import resolve_profile
    from .planner.preview_control import format_gains_ini, preview_gains

    settings = resolve_profile(profile).preview
    if com_height is not None and com_height <= 0:
        raise InputError("--com-height", "", "a positive height in metres", com_height)
    gains_ = preview_gains(com_height or settings.com_height, settings.dt, settings.preview_time,
                           settings.q_error, settings.r_input)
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
    from .robot.urdf_builder import write_robot

    urdf = write_robot(robot_dir)
    if as_json:
        emit_json({"urdf": str(urdf)})
    else:
        click.echo(str(urdf))
