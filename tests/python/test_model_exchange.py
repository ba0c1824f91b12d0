"""Model Exchange through fmpy: each shipped FMU carries <ModelExchange> beside
<CoSimulation> in one binary; fmpy's CVODE integrating LeachateRobot (an integrator that
shares no code with the FMU's own) agrees with the FMU's Co-Simulation on Table 6 and on
the transient scenarios, and with the stored RK4 references; ClogContact's breakthrough is
a state event located where the force reaches F_b, not at the next communication point."""
import ctypes

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Model

from conftest import ROOT, fmu_path
from leachate_studies.model_exchange import TRANSIENTS, compare, run

REFERENCE = ROOT / "models" / "leachate-robot" / "tests" / "reference"


def test_every_shipped_fmu_has_both_interfaces(any_fmu):
    md = read_model_description(any_fmu, validate=True)
    assert md.modelExchange is not None and md.coSimulation is not None
    assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier


def test_the_robot_declares_its_states_and_derivatives(robot_fmu):
    md = read_model_description(robot_fmu)
    assert md.numberOfContinuousStates == 51
    names = [u.variable.name for u in md.derivatives]
    assert names[0] == "der(x.q[1])" and names[-1] == "der(x.energy.friction)"
    # every derivative declares what it depends on: the arm's angles only on their rates
    first = md.derivatives[0]
    assert [d.name for d in first.dependencies] == ["x.qd[1]"]


@pytest.mark.parametrize("hydraulics", [False, True])
def test_table6_is_the_same_in_model_exchange_and_co_simulation(robot_fmu, hydraulics):
    for comp in (0, 1, 2):
        sv = {"hydraulics": hydraulics, "compensation": comp}
        cs = run("CoSimulation", sv, fmu=robot_fmu)
        me = run("ModelExchange", sv, fmu=robot_fmu)
        table_cs = np.abs(cs.error).max(axis=0)
        table_me = np.abs(me.error).max(axis=0)
        assert np.abs(table_cs - table_me).max() <= 1e-6, (sv, table_cs, table_me)  # 1e-3 mm
        assert compare(cs, me) <= 1e-6, sv  # every point within 1 µm
        assert me.cvode["steps"] > 100


@pytest.mark.parametrize("name", sorted(TRANSIENTS))
def test_transients_in_model_exchange_match_co_simulation_and_rk4(robot_fmu, name):
    duration, events = TRANSIENTS[name]
    me = run("ModelExchange", events=events, stop=duration, fmu=robot_fmu)
    cs = run("CoSimulation", events=events, stop=duration, fmu=robot_fmu)
    assert compare(cs, me) <= 1e-6, f"{name}: {compare(cs, me) * 1e6:.3f} µm"
    ref = np.loadtxt(REFERENCE / f"{name}.csv", delimiter=",", comments="#")[:, 1:] * 1e-6
    n = min(len(ref), len(me.error))
    dev = np.abs(me.error[:n] - ref[:n]).max()
    assert dev <= 1e-6, f"{name}: CVODE vs RK4 {dev * 1e6:.3f} µm"
    assert np.abs(ref).max() > 1e-4  # the transient is there


def test_the_clog_breaks_at_the_state_event(clog_fmu):
    # the tip at 0.5 mm/s from 1 mm before the face: k·δ + d·v = F_b at
    # t = (1 mm + (F_b − d·v)/k)/v
    k, d, fb, v = 2.0e5, 500.0, 200.0, 5e-4
    face = 2.756
    t_break = (1e-3 + (fb - d * v) / k) / v
    signal = np.array([(0.0, face - 1e-3, v), (10.0, face - 1e-3 + 10.0 * v, v)],
                      dtype=[("time", np.float64), ("x_tip", np.float64), ("v_tip", np.float64)])
    out = ["breakthrough_time", "peak_force", "broken"]
    me = simulate_fmu(clog_fmu, fmi_type="ModelExchange", stop_time=6.0, output_interval=0.01,
                      input=signal, output=out, relative_tolerance=1e-10)
    cs = simulate_fmu(clog_fmu, fmi_type="CoSimulation", stop_time=6.0, output_interval=0.01,
                      input=signal, output=out)
    assert me["broken"][-1] and cs["broken"][-1]
    assert abs(me["breakthrough_time"][-1] - t_break) < 1e-6, (me["breakthrough_time"][-1], t_break)
    # Co-Simulation latches it at the end of the step whose held inputs reach F_b: up to
    # two communication steps late (the coupling issue)
    late = cs["breakthrough_time"][-1] - t_break
    assert 0.0 < late <= 0.02 + 1e-9, late
    assert abs(me["peak_force"][-1] - fb) < 1e-3


def test_model_exchange_refuses_bad_calls_and_keeps_its_state(robot_fmu):
    md = read_model_description(robot_fmu)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(robot_fmu),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    n = md.numberOfContinuousStates
    ptr = lambda a: a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))  # noqa: E731
    x = np.zeros(n)
    fmu.getContinuousStates(ptr(x), n)
    bad = x.copy()
    bad[3] = np.nan
    with pytest.raises(Exception, match="fmi2SetContinuousStates"):
        fmu.setContinuousStates(ptr(bad), n)
    with pytest.raises(Exception):
        fmu.setContinuousStates(ptr(x), n - 1)  # the wrong count
    after = np.zeros(n)
    fmu.getContinuousStates(ptr(after), n)
    assert np.array_equal(after, x), "a refused call changed the states"
    dx = np.zeros(n)
    fmu.getDerivatives(ptr(dx), n)
    assert np.isfinite(dx).all() and np.abs(dx[:5]).max() < 1e-3  # at rest at the line's start
    fmu.terminate()
    fmu.freeInstance()


def test_the_coupling_outputs_depend_on_states_only(robot_fmu):
    # a host coupling tcp.x / tcp_velocity.x to the clog and F_contact.x back to F_tool.x
    # must see no algebraic loop: the description says so, and the values agree
    md = read_model_description(robot_fmu)
    inputs = {v.name for v in md.modelVariables if v.causality == "input"}
    for u in md.outputs:
        if u.variable.name in ("tcp.x", "tcp_velocity.x", "q[2]", "p_load[2]"):
            deps = {d.name for d in u.dependencies}
            assert deps and not deps & inputs, (u.variable.name, deps & inputs)
    fmu = FMU2Model(guid=md.guid, unzipDirectory=extract(robot_fmu),
                    modelIdentifier=md.modelExchange.modelIdentifier, instanceName="loop")
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.newDiscreteStates()
    fmu.enterContinuousTimeMode()
    before = fmu.getReal([vr["tcp.x"], vr["tcp_velocity.x"]])
    fmu.setReal([vr["F_tool.x"]], [500.0])
    assert fmu.getReal([vr["tcp.x"], vr["tcp_velocity.x"]]) == before
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("event, bound", [
    ((1.0, "p_supply", 0.0), 1e-6),
    # the open gap (models/leachate-robot/README.md): the modes part at a force step
    ((1.0, "F_tool.x", 300.0), 1e-4),
])
def test_the_realistic_modes_are_located_by_cvode_too(robot_fmu, event, bound):
    # the realistic preset holding its pose: CVODE locates the FMU's 15 event indicators
    # (stick/slip of motors and bearings, encoder counts) and the FMU switches at its events;
    # a host that met a mode entered at its indicator's zero and chattered would never finish
    sv = {"preset": 1, "trajectory": 0}
    me = run("ModelExchange", sv, events=[event], stop=3.0, fmu=robot_fmu)
    cs = run("CoSimulation", sv, events=[event], stop=3.0, fmu=robot_fmu)
    assert me.cvode["steps"] > 1000
    assert compare(cs, me) <= bound, f"{event}: {compare(cs, me) * 1e6:.3f} µm"
