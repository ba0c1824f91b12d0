"""Reference results inside the FMUs (FMI-LS-REF) and the FMI cross-check folders `make fmu`
writes: fmpy's own validator of a vendor folder accepts them, fmpy re-simulates each FMU from
its `_ref.opt` (and `_in.csv`) and the cross-check rule passes (and rejects a damaged reference),
the re-simulation matches the reference to rounding, and the robot's reference agrees with the
independent RK4 solution of the same run."""
import pathlib
import tomllib
import xml.etree.ElementTree as ET
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file

from conftest import FMU_DIR, ROOT, SHIPPED

CROSS_CHECK = ROOT / "target" / "fmu" / "cross-check" / "fmus" / "2.0" / "cs" / "linux64" / "fmu-src"
LS_REF = "extra/org.fmi-standard.fmi-ls-ref"
LS = "{http://fmi-standard.org/fmi-ls-manifest}"


def bundle(name) -> pathlib.Path:
    """The cross-check folder of this release (a target folder may keep older releases')."""
    version = tomllib.loads((ROOT / "Cargo.toml").read_text())["workspace"]["package"]["version"]
    d = CROSS_CHECK / version / name
    if not d.is_dir():
        pytest.fail(f"no cross-check folder {d}: run `make fmu` first")
    return d


def replay(name):
    """fmpy's run of the FMU as the cross-check prescribes, and the reference."""
    d = bundle(name)
    opts = read_ref_opt_file(str(d / f"{name}_ref.opt"))
    ref = read_csv(str(d / f"{name}_ref.csv"))
    inputs = read_csv(str(d / f"{name}_in.csv")) if (d / f"{name}_in.csv").exists() else None
    res = simulate_fmu(str(d / f"{name}.fmu"), start_time=opts["StartTime"], stop_time=opts["StopTime"],
                       step_size=opts["StepSize"], output_interval=opts["StepSize"],
                       relative_tolerance=opts["RelTol"], input=inputs, output=list(ref.dtype.names[1:]))
    return opts, ref, res


@pytest.mark.parametrize("name", SHIPPED)
def test_the_cross_check_folder_passes_fmpys_vendor_validation(name):
    d = bundle(name)
    assert validate_test_fmu(str(d)) == []
    assert (d / "ReadMe.md").exists()


@pytest.mark.parametrize("name", SHIPPED)
def test_the_fmu_carries_its_reference_results(name):
    d = bundle(name)
    with zipfile.ZipFile(FMU_DIR / f"{name}.fmu") as z:
        root = ET.fromstring(z.read(f"{LS_REF}/fmi-ls-manifest.xml"))
        assert root.tag == "fmiReferences"
        assert root.attrib[f"{LS}fmi-ls-name"] == "org.fmi-standard.fmi-ls-ref"
        assert root.attrib[f"{LS}fmi-ls-version"] and root.attrib[f"{LS}fmi-ls-description"]
        related = {r.attrib["source"]: r.attrib for r in root.findall("Related")}
        assert related[f"{name}_ref.csv"]["role"] == "result"
        # the manifest lists every CSV of the reference folder, in the FMU and beside it
        folder = {n.rsplit("/", 1)[1] for n in z.namelist() if n.startswith(LS_REF + "/") and n.endswith(".csv")}
        assert set(related) == folder == {p.name for p in d.glob("*.csv")}
        for source, attrib in related.items():
            assert attrib["type"] == "text/csv"
            # the files in the FMU are those of the cross-check folder
            assert z.read(f"{LS_REF}/{source}") == (d / source).read_bytes()
    ref = read_csv(str(d / f"{name}_ref.csv"))
    assert 1 <= len(ref.dtype.names) - 1 <= 10


@pytest.mark.parametrize("name", SHIPPED)
def test_fmpy_reproduces_the_reference_by_the_cross_check_rule_and_to_rounding(name):
    opts, ref, res = replay(name)
    assert validate_result(res, ref, opts["StartTime"], opts["StopTime"]) is None
    # the same model code, the same communication grid: the same numbers, up to rounding
    np.testing.assert_allclose(res["time"], ref["time"], rtol=0, atol=1e-9)
    # (the packager's run is the model compiled into the packager, fmpy's the zig-linked
    # library: the last bits of a difference of large numbers, tcp − tcp_ref, may differ)
    for n in ref.dtype.names[1:]:
        assert np.abs(res[n] - ref[n]).max() <= 1e-12 * np.abs(ref[n]).max() + 1e-13, n


def test_the_cross_check_rule_rejects_a_wrong_reference():
    """The rule is not vacuous: the clog's reference with its breakthrough 0.5 s late fails it."""
    opts, ref, res = replay("ClogContact")
    late = ref.copy()
    t = ref["time"]
    late["F_contact.x"] = np.interp(t - 0.5, t, ref["F_contact.x"])
    msg = validate_result(res, late, opts["StartTime"], opts["StopTime"])
    assert msg is not None and "F_contact.x" in msg, msg


def test_the_robot_reference_agrees_with_the_independent_rk4_solution():
    """The reference is the FMU's own run; the RK4 solution of the same run (explicit, 1e-5 s,
    no code path of the production integrator, models/leachate-robot/tests/reference) says it is
    within the accuracy the model README claims (1 µm)."""
    ref = read_csv(str(bundle("LeachateRobot") / "LeachateRobot_ref.csv"))
    rk4 = np.loadtxt(ROOT / "models" / "leachate-robot" / "tests" / "reference" / "paper_line.csv",
                     delimiter=",", comments="#")
    assert np.allclose(rk4[:, 0], ref["time"], atol=1e-9)
    for i, axis in enumerate("xyz"):
        err_um = np.abs(ref[f"tcp_error.{axis}"] * 1e6 - rk4[:, 1 + i]).max()
        assert err_um < 1.0, (axis, err_um)
