"""The FMI 3.0 FMUs (target/fmu/fmi3/, the same binaries through the FMI 3.0 front end)
through fmpy: validated; the robot's joint vectors are arrays; Co-Simulation and Model
Exchange give the FMI 2.0 runs' Table 6 and transients; the clog's breakthrough is a
located state event in FMI 3.0 Model Exchange too."""
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

from conftest import FMU_DIR, SHIPPED, fmu_path
from leachate_studies.model_exchange import TRANSIENTS, compare, run


def fmu3(name):
    p = FMU_DIR / "fmi3" / f"{name}.fmu"
    if not p.exists():
        pytest.fail(f"{p} is missing: run `make fmu` first")
    return str(p)


@pytest.mark.parametrize("name", SHIPPED)
def test_fmpy_validates_the_fmi3_fmu(name):
    assert validate_fmu(fmu3(name)) == []
    md = read_model_description(fmu3(name))
    assert md.fmiVersion == "3.0"
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.instantiationToken != read_model_description(fmu_path(name)).guid


@pytest.mark.parametrize("path", ["target/fmu-test/fmi3/GlueProbe.fmu",
                                  "tests/cargo-fmu/cylinder/target/fmu/fmi3/HydraulicCylinder.fmu"])
def test_fmpy_validates_the_fmi3_twins_of_the_fixture_and_the_cargo_fmu_crate(path):
    from conftest import ROOT
    p = ROOT / path
    if not p.exists():
        pytest.fail(f"{p} is missing: run `make fmu` first")
    assert validate_fmu(str(p)) == []


def test_the_robot_vectors_are_arrays():
    md = read_model_description(fmu3("LeachateRobot"))
    by_name = {v.name: v for v in md.modelVariables}
    for name in ("q", "theta", "p_load", "q_target"):
        assert [d.start for d in by_name[name].dimensions] == [5], name
    assert "q[1]" not in by_name  # the array replaces its FMI 2.0 scalars
    r = simulate_fmu(fmu3("LeachateRobot"), stop_time=0.5, output=["q", "tcp.x"])
    assert r["q"].shape == (len(r), 5)
    r2 = simulate_fmu(fmu_path("LeachateRobot"), stop_time=0.5,
                      output=[f"q[{i}]" for i in range(1, 6)])
    assert np.array_equal(r["q"][-1], [r2[f"q[{i}]"][-1] for i in range(1, 6)])


@pytest.mark.parametrize("fmi_type", ["CoSimulation", "ModelExchange"])
def test_table6_through_fmi3_equals_fmi2(fmi_type):
    for sv in ({"hydraulics": False, "compensation": 0}, {"hydraulics": True, "compensation": 2}):
        a = run(fmi_type, sv, fmu=fmu3("LeachateRobot"))
        b = run(fmi_type, sv, fmu=fmu_path("LeachateRobot"))
        assert compare(a, b) <= 1e-6, (fmi_type, sv)  # 1e-3 mm, every output point
        assert np.abs(np.abs(a.error).max(axis=0) - np.abs(b.error).max(axis=0)).max() <= 1e-6


def test_fmi3_model_exchange_matches_fmi3_co_simulation_on_a_transient():
    duration, events = TRANSIENTS["force_pulse"]
    me = run("ModelExchange", events=events, stop=duration, fmu=fmu3("LeachateRobot"))
    cs = run("CoSimulation", events=events, stop=duration, fmu=fmu3("LeachateRobot"))
    assert compare(cs, me) <= 1e-6


def test_the_fmi3_clog_breaks_at_the_state_event():
    md = read_model_description(fmu3("ClogContact"))
    assert md.numberOfEventIndicators == 3
    k, d, fb, v, face = 2.0e5, 500.0, 200.0, 5e-4, 2.756
    t_break = (1e-3 + (fb - d * v) / k) / v
    signal = np.array([(0.0, face - 1e-3, v), (10.0, face - 1e-3 + 10.0 * v, v)],
                      dtype=[("time", np.float64), ("x_tip", np.float64), ("v_tip", np.float64)])
    me = simulate_fmu(fmu3("ClogContact"), fmi_type="ModelExchange", stop_time=6.0,
                      output_interval=0.01, input=signal, relative_tolerance=1e-10,
                      output=["breakthrough_time", "broken"])
    assert me["broken"][-1]
    assert abs(me["breakthrough_time"][-1] - t_break) < 1e-6
