"""PyBullet's import banner stays off the terminal."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_importing_the_verification_prints_nothing():
    run = subprocess.run([sys.executable, "-c", "import stepover_cli.verification.run"],
                         cwd=ROOT, capture_output=True, text=True, check=True)
    assert (run.stdout, run.stderr) == ("", "")


def test_verify_prints_one_line_on_stderr(tmp_path):
    """``stepover verify`` on a folder with no motion: its error is the only line."""
    code = ("import sys; from stepover_cli.cli import main; "
            f"sys.argv = ['stepover', 'verify', {str(tmp_path)!r}]; main()")
    run = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True,
                         text=True)
    assert run.returncode == 2
    assert run.stdout == ""
    assert len(run.stderr.splitlines()) == 1, run.stderr
