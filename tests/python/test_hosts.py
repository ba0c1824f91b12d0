"""fmpy and a C master compiled against the FMI 2.0 headers run the paper scenario and
agree to 1e-9 (relative for values above 1), a thousandth of the integrator's default
tolerance: the error-controlled steps follow the last bits of the communication points each
host sends (fmpy 2e-12, libcosim's nanosecond clock 1.3e-10 of p_load measured); tests/tests/other_hosts.rs compares fmi-rs with the same C master)."""
import json
import pathlib
import subprocess

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu

from conftest import ROOT, fmu_path

OUTPUTS = ["tcp_error.x", "tcp_error.y", "tcp_error.z", "p_load[2]"]


def c_master(tmp_path):
    meta = json.loads(subprocess.run(["cargo", "metadata", "--format-version", "1"], cwd=ROOT,
                                     capture_output=True, check=True, text=True).stdout)
    inc = next(pathlib.Path(p["manifest_path"]).parent / "src" / "c" / "include"
               for p in meta["packages"] if p["name"] == "fmi-rs")
    exe = tmp_path / "c_master"
    subprocess.run(["cc", "-O2", "-o", str(exe), str(ROOT / "tests" / "c" / "c_master.c"), "-I", str(inc), "-ldl"],
                   check=True)
    return exe


def test_fmpy_and_the_c_master_agree(tmp_path):
    path = fmu_path("LeachateRobot")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipdir = extract(path)
    out = subprocess.run([str(c_master(tmp_path)), unzipdir, "LeachateRobot", md.guid, "run", "40", "0.01",
                          ",".join(str(vr[n]) for n in OUTPUTS)], capture_output=True, text=True, check=True)
    c = np.array([[float(x) for x in line.split(",")] for line in out.stdout.splitlines()])
    r = simulate_fmu(path, stop_time=40.0, output_interval=0.01, output=OUTPUTS)
    assert len(r) == len(c) == 4001
    for i, name in enumerate(OUTPUTS):
        scale = np.maximum(1.0, np.abs(c[:, i + 1]))
        assert np.max(np.abs(r[name] - c[:, i + 1]) / scale) <= 1e-9, name
