"""`make demo`'s script runs, prints Table 6 and the verdict, and writes the Fig 13 plot."""
import pathlib
import subprocess
import sys

from conftest import ROOT, fmu_path


def test_paper_scenario_demo_runs():
    fmu_path("LeachateRobot")
    out = subprocess.run([sys.executable, str(ROOT / "examples" / "paper_scenario.py")],
                         capture_output=True, text=True, check=True, timeout=300).stdout
    assert "Table 6" in out
    assert "the ±0.1 mm claim holds" in out
    rows = [l for l in out.splitlines() if l.startswith(("ideal ", "hydraulic "))]
    assert len(rows) == 6
    png = pathlib.Path(ROOT / "target" / "demo" / "fig13_errors.png")
    assert png.exists() and png.stat().st_size > 10_000
