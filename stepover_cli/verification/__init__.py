"""``stepover verify``: the planned motion played in a PyBullet dynamic simulation and judged
by measured figures (fall, obstacle, balance, feet, joints); the report in MOTION_DIR/verify/.

    from stepover_cli.verification import verify_motion
    report = verify_motion("motion/")
    report.passed, report.failed()

The names are imported on first use: PyBullet is imported when a verification runs, not with
the package.
"""

from __future__ import annotations

from importlib import import_module

__all__ = ["Check", "VerifyReport", "verify_motion"]
_MODULES = {"Check": ".checks", "VerifyReport": ".report", "verify_motion": ".run"}


def __getattr__(name: str):
    if name not in _MODULES:
        raise AttributeError(name)
    return getattr(import_module(_MODULES[name], __name__), name)
