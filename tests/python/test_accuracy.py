"""LeachateRobot through fmpy's FMU2Slave at the default 0.01 s step and tolerance,
against the stored RK4 references (models/leachate-robot/tests/reference): the
transient scenarios a system-level user drives the FMU with stay within 1 µm, and
the host's tolerance is what the FMU integrates with."""
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from conftest import ROOT, fmu_path

REFERENCE = ROOT / "models" / "leachate-robot" / "tests" / "reference"

# (scenario, duration s, start values, [(time s, input, value)]) as in
# leachate_robot::scenarios
SCENARIOS = {
    "force_step": (20.0, {}, [(10.0, "F_tool.x", 200.0)]),
    "force_pulse": (15.0, {}, [(10.0, "F_tool.x", 200.0), (10.5, "F_tool.x", 0.0)]),
    "supply_drop": (15.0, {}, [(10.0, "p_supply", 5e6)]),
    "temperature_step": (15.0, {}, [(10.0, "temperature", 333.15)]),
    "paper_line": (40.0, {}, []),
}
TRANSIENTS = sorted(n for n in SCENARIOS if n != "paper_line")


def reference(name):
    rows = np.loadtxt(REFERENCE / f"{name}.csv", delimiter=",", comments="#")
    return rows[:, 1:] * 1e-6


def run(name, step=0.01, tolerance=None, maximum=False, start_values=()):
    duration, start, events = SCENARIOS[name]
    start = {**start, **dict(start_values)}
    path = fmu_path("LeachateRobot")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate()
    if tolerance is None:
        fmu.setupExperiment(startTime=0.0)
    else:
        fmu.setupExperiment(tolerance=tolerance, startTime=0.0)
    fmu.enterInitializationMode()
    for n, x in start.items():
        fmu.setReal([vr[n]], [x])
    fmu.exitInitializationMode()
    out = [fmu.getReal([vr["tcp_error.x"], vr["tcp_error.y"], vr["tcp_error.z"]])]
    n = int(round(duration / step))
    pending = list(events)
    for k in range(n):
        t = k * step
        while pending and pending[0][0] <= t + 0.5 * step:
            _, name_in, x = pending.pop(0)
            fmu.setReal([vr[name_in]], [x])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        out.append(fmu.getReal([vr["tcp_error.x"], vr["tcp_error.y"], vr["tcp_error.z"]]))
    if maximum:
        out = fmu.getReal([vr["tcp_error_max.x"], vr["tcp_error_max.y"], vr["tcp_error_max.z"]])
    fmu.terminate()
    fmu.freeInstance()
    return np.array(out)


@pytest.mark.parametrize("name", TRANSIENTS)
def test_transients_through_fmpy_are_within_a_micrometre_of_rk4(name):
    got = run(name)
    ref = reference(name)
    assert got.shape == ref.shape
    dev = np.abs(got - ref).max()
    assert dev <= 1e-6, f"{name}: {dev * 1e6:.3f} µm"
    # and the transient itself is there: millimetres for the force, not a flat line
    assert np.abs(ref).max() > 1e-4


def test_a_loose_host_tolerance_is_used_and_costs_accuracy():
    # on the paper line (0.39 µm at 1e-3, 0.035 µm at the default, native runs); the pulse's
    # transient stays near 1–2 µm even at 1e-3, since the energy integrals share its steps
    ref = reference("paper_line")
    loose = np.abs(run("paper_line", tolerance=1e-3) - ref).max()
    default = np.abs(run("paper_line") - ref).max()
    assert loose > 5 * default, (loose, default)


@pytest.mark.parametrize("step", [0.01, 0.5, 2.0])
def test_the_running_maximum_does_not_depend_on_the_communication_step(step):
    # tcp_error_max samples every tcp_error.sample_period (10 ms) between communication
    # points: the RK4 reference's maximum (10 ms grid) at any step; without the samples,
    # 2 s steps miss the overshoot by millimetres
    ref = np.abs(reference("force_step")).max(axis=0)
    got = run("force_step", step=step, maximum=True)
    assert np.abs(got - ref).max() <= 0.5e-6, (got, ref)
    if step == 2.0:
        coarse = run("force_step", step=step, maximum=True,
                     start_values={"tcp_error.sample_period": 0.0})
        assert ref[0] - coarse[0] > 1e-3, (coarse, ref)
