"""fmu-check on an FMU made by another exporter: PythonFMU (pinned in requirements.txt)
builds a small integrator FMU here, and the checker runs on it end to end. The FMU's
binary needs libpython in the process, which fmu-check preloads. The deviations it
finds are listed in the project's notes; three that PythonFMU 0.7.0 shows are asserted, with
their class (deviation or robustness finding), so the test fails if the checker stops seeing
them."""
import json
import pathlib
import subprocess
import sysconfig

import pytest

from conftest import ROOT

SLAVE = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class Integrator(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 1.0
        self.y = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input))
        self.register_variable(Real("y", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.y += self.u * step_size
        return True
'''


@pytest.fixture(scope="module")
def pythonfmu_fmu(tmp_path_factory):
    """The integrator above, built by PythonFMU once for the module's tests."""
    d = tmp_path_factory.mktemp("pythonfmu")
    src = d / "Integrator.py"
    src.write_text(SLAVE)
    venv_bin = pathlib.Path(ROOT) / ".venv" / "bin"
    subprocess.run([str(venv_bin / "pythonfmu"), "build", "-f", str(src), "-d", str(d)],
                   check=True, capture_output=True)
    return d / "Integrator.fmu"


def test_fmu_check_runs_on_a_pythonfmu_fmu_and_reports_its_deviations(tmp_path, pythonfmu_fmu):
    fmu = pythonfmu_fmu
    libpython = pathlib.Path(sysconfig.get_config_var("LIBDIR")) / sysconfig.get_config_var("INSTSONAME")
    report = tmp_path / "report.json"
    out = subprocess.run([str(pathlib.Path(ROOT) / "target" / "release" / "fmu-check"), str(fmu),
                          "--sequences", "200", "--json", str(report), "--preload", str(libpython)],
                         capture_output=True, text=True, timeout=600)
    assert out.returncode == 1, out.stdout + out.stderr  # deviations found, checker intact
    r = json.loads(report.read_text())
    by = {f["check"]: f for f in r["findings"]}
    assert by["life-cycle"]["passed"], by["life-cycle"]
    assert not by["wrong GUID refused"]["passed"]
    assert not by["illegal call sequence"]["passed"]
    # u = NaN is accepted and the next step returns fmi2OK with y = NaN
    assert not by["non-finite inputs"]["passed"], by["non-finite inputs"]
    assert "non-finite output" in by["non-finite inputs"]["detail"]
    # a wrong GUID taken breaks a rule for correct use (deviation); a call out of sequence
    # or a NaN taken is the answer to wrong use, which the standard leaves open (robustness)
    assert by["wrong GUID refused"]["class"] == "deviation"
    assert by["illegal call sequence"]["class"] == "robustness"
    assert by["non-finite inputs"]["class"] == "robustness"
    assert r["deviations"] + r["robustness"] == sum(not f["passed"] for f in r["findings"])
    assert r["deviations"] == sum(f["class"] == "deviation" for f in r["findings"]) >= 1
    # the progress lines say what the summary says: WARN for a robustness finding, not FAIL
    label = {"pass": "PASS", "deviation": "FAIL", "robustness": "WARN", "not checked": "SKIP"}
    for f in r["findings"]:
        assert f"fmu-check: {label[f['class']]} {f['check']}:" in out.stderr, (f, out.stderr[-3000:])
    # and no finding is the checker's own assertion
    assert not any("assertion" in f["detail"] for f in r["findings"]), r["findings"]


def test_a_binary_that_does_not_load_is_said_with_the_loaders_words(pythonfmu_fmu):
    # PythonFMU's binary expects libpython in the process: without --preload it cannot load
    out = subprocess.run([str(pathlib.Path(ROOT) / "target" / "release" / "fmu-check"),
                          str(pythonfmu_fmu), "--sequences", "10"],
                         capture_output=True, text=True, timeout=600)
    said = out.stdout + out.stderr
    assert out.returncode != 0, said
    assert "does not load" in said and "undefined symbol" in said, said
    assert "--preload" in said, said
