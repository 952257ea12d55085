"""The README's commands and its Python example run as written (from a scratch directory)."""

import re
import shlex
from pathlib import Path

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")

pytestmark = pytest.mark.usefixtures("shared_simulation")
"""The README verifies the sample as tests/verification does: one simulation of it a run."""


def blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README, flags=re.S)


def usage_commands() -> list[list[str]]:
    text = next(b for b in blocks("") if b.lstrip().startswith("stepover plan"))
    commands = []
    for line in text.splitlines():
        words = shlex.split(line.split("#", 1)[0])
        if words and words[0] == "stepover":
            commands.append(words[1:])
    return commands


@pytest.fixture
def scratch(tmp_path, monkeypatch):
    """A working directory with copies of the repository's samples, robots and profiles (the
    README's `stepover robot build robots/hrp2/` rewrites its copy)."""
    import shutil

    for name in ("samples", "robots", "profiles"):
        shutil.copytree(ROOT / name, tmp_path / name)
    monkeypatch.chdir(tmp_path)
    return tmp_path


def test_usage_block_commands_succeed(scratch):
    commands = usage_commands()
    assert [c[0] for c in commands] == ["plan", "verify", "plot", "gains", "samples", "robot"]
    for args in commands:
        result = CliRunner().invoke(main, args)
        assert result.exit_code == 0, (args, result.output)
    assert (scratch / "motion" / "verify" / "report.md").is_file()
    assert (scratch / "motion" / "plots" / "fig4_zmp_com.png").is_file()


def test_python_example_runs(scratch, capsys):
    code = blocks("python")[0]
    exec(compile(code, "README.md", "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    assert printed[2].startswith("True")
    assert "inside the support polygon" in printed[3]


def test_readme_lists_the_paper_profile_as_it_is():
    assert blocks("yaml")[0] == (ROOT / "profiles" / "paper.yaml").read_text(encoding="utf-8")


def test_ci_snippet_runs_as_written_on_a_fresh_folder(tmp_path):
    """The README's CI snippet in a folder of two obstacle files: one that plans (the yawed
    sample) and one that cannot be stepped over; `stepover` as installed beside Python."""
    import json
    import os
    import shutil
    import subprocess
    import sys

    snippet = blocks("sh")[0]
    (tmp_path / "samples").mkdir()
    shutil.copy(ROOT / "samples" / "yawed-15x5.yaml", tmp_path / "samples")
    (tmp_path / "samples" / "wall.yaml").write_text(
        "obstacle: {height: 0.60, width: 0.05, length: 1.0, position: [0.8, 0.0]}\n")
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    done = subprocess.run(["bash", "-c", snippet], cwd=tmp_path, env=env, capture_output=True)
    assert done.returncode == 0, done.stderr
    results = tmp_path / "results"
    assert json.loads((results / "wall.plan.json").read_text())["feasible"] is False
    assert json.loads((results / "yawed-15x5.verify.json").read_text())["passed"] is True
    assert not (results / "wall.verify.json").exists()
