"""Where the FMUs and the outputs are, by default.

Inside a checkout (``pip install -e studies``) that is the checkout's ``target/fmu`` and
``target/studies``; elsewhere ``./target/fmu`` and ``./target/studies``. ``LEACHATE_FMU_DIR``
points at another folder of FMUs, and every study takes ``--fmu`` and ``--out``.
"""
from __future__ import annotations

import os
import pathlib


def _root() -> pathlib.Path:
    here = pathlib.Path(__file__).resolve()
    for parent in here.parents:
        if (parent / "Cargo.toml").exists() and (parent / "studies" / "pyproject.toml").exists():
            return parent
    return pathlib.Path.cwd()


ROOT = _root()
FMU_DIR = pathlib.Path(os.environ.get("LEACHATE_FMU_DIR", ROOT / "target" / "fmu"))
ROBOT_FMU = FMU_DIR / "LeachateRobot.fmu"
CLOG_FMU = FMU_DIR / "ClogContact.fmu"
OUT = ROOT / "target" / "studies"
