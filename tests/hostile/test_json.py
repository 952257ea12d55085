"""With --json every exit of every command prints exactly one JSON object on stdout."""

import json

import pytest


@pytest.mark.parametrize("args, code", [
    (["plan", "no-such-sample"], 2),
    (["plan", "paper-15x5", "--robot", "nobody"], 2),
    (["plan", "paper-15x5", "--frobnicate"], 2),
    (["verify", "/no/such/motion"], 2),
    (["plot", "/no/such/motion"], 2),
    (["plot", "/no/such/motion", "--format", "jpeg"], 2),
    (["gains", "--com-height", "inf"], 2),
    (["gains", "-o", "/proc/no/gains.ini"], 2),
    (["robot", "build", "/no/such/robot"], 2),
    (["samples"], 0),
    (["gains"], 0),
])
def test_one_object_on_every_exit(stepover, args, code):
    result = stepover(*args, "--json")
    assert result.exit_code == code
    lines = [line for line in result.stdout.splitlines() if line.strip()]
    assert len(lines) == 1
    info = json.loads(lines[0])
    assert isinstance(info, dict)
    if code:
        assert info["exit_code"] == code and info["error"]
