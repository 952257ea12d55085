"""Hostile input, run through the command line as a user would."""

import json

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main


class Outcome:
    """One run of ``stepover``: exit code, stderr lines, the JSON object (with --json)."""

    def __init__(self, result):
        self.exit_code = result.exit_code
        self.stderr_lines = result.stderr.strip().splitlines()
        self.stdout = result.stdout
        self.exception = result.exception

    @property
    def json(self) -> dict:
        return json.loads(self.stdout)


@pytest.fixture
def stepover():
    """Run ``stepover ARGS``; asserts there was no traceback and at most one stderr line."""

    def run(*args) -> Outcome:
        result = CliRunner().invoke(main, [str(a) for a in args])
        outcome = Outcome(result)
        assert "Traceback" not in result.output
        assert not isinstance(result.exception, Exception) or isinstance(
            result.exception, SystemExit), result.exception
        assert len(outcome.stderr_lines) <= 1, outcome.stderr_lines
        return outcome

    return run


@pytest.fixture
def obstacle_file(tmp_path):
    """Write an obstacle file (the paper's box unless told otherwise, plus ``extra`` lines)."""

    def write(height=0.15, width=0.05, x=0.8, y=0.0, yaw_deg=0.0, extra="", name="o.yaml"):
        path = tmp_path / name
        path.write_text(f"obstacle: {{height: {height}, width: {width}, length: 1.0, "
                        f"position: [{x}, {y}], yaw_deg: {yaw_deg}}}\n{extra}")
        return path

    return write
