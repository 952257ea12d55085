"""``stepover verify``: the planned motion played in a PyBullet dynamic simulation and judged
by measured figures (fall, obstacle, balance, feet, joints); the report in MOTION_DIR/verify/.

    from stepover_cli.verify import verify_motion
    report = verify_motion("motion/")
    report.passed, report.failed()

PyBullet is imported when a verification runs, not with the package.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from ..config import Profile

if TYPE_CHECKING:
    from .checks import Check
    from .report import VerifyReport

__all__ = ["Check", "VerifyReport", "verify_motion"]


def __getattr__(name: str):
    """``Check`` and ``VerifyReport`` on first use (their modules import PyBullet)."""
    if name == "Check":
        from .checks import Check

        return Check
    if name == "VerifyReport":
        from .report import VerifyReport

        return VerifyReport
    raise AttributeError(name)


def verify_motion(directory: str | Path, profile: str | Path | Profile | None = None,
                  stabilizer: bool | None = None, progress: bool | None = None) -> VerifyReport:
    """Simulate the motion of ``directory``, check it, write ``directory/verify/``
    (:func:`stepover_cli.verify.run.verify_motion`)."""
    from .run import verify_motion as run

    return run(directory, profile=profile, stabilizer=stabilizer, progress=progress)
