"""The README's commands and its Python example run as written (from a scratch directory)."""

import re
import shlex
from pathlib import Path

import pytest
from click.testing import CliRunner

from stepover_cli.cli import main

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text(encoding="utf-8")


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
