"""The Python API's plan as the command runs it: only what planning needs is imported."""

import subprocess
import sys

NOT_FOR_PLANNING = ("trimesh", "yourdfpy", "matplotlib", "pybullet", "optuna", "distributed")
"""Libraries of robot init and of a derived leg layout (trimesh, yourdfpy), of plot and verify
(matplotlib, PyBullet), of the parameter search (Optuna) and of the envelope (Dask): a plan
of a bundled sample with a search budget of 0 loads none of them."""


def test_planning_a_sample_imports_no_library_it_does_not_use(tmp_path):
    script = (f"import sys\nfrom stepover_cli import plan\n"
              f"plan('paper-15x5', output={str(tmp_path / 'motion')!r})\n"
              f"print(' '.join(m for m in {NOT_FOR_PLANNING!r} if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          check=True)
    assert done.stdout.split() == []
    assert (tmp_path / "motion" / "paper-15x5.pos").is_file()
