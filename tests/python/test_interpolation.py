"""Interpolated inputs and output derivatives through fmpy's FMI 2.0 calls
(fmi2SetRealInputDerivatives, fmi2GetRealOutputDerivatives) on LeachateRobot: what the
description states, what the calls give, and the refusals, which change nothing."""
import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave


_KEEP_ALIVE = []


def _started(path, steps=500, name="robot", messages=None):
    md = read_model_description(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(path),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    if messages is None:
        fmu.instantiate()
    else:
        from ctypes import byref
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
        from fmpy.logging import addLoggerProxy

        def logger(_env, _name, status, _category, message):
            messages.append((status, message.decode()))
        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(logger)
        # fmpy keeps the Python logger in a process-wide slot: it must outlive the test
        _KEEP_ALIVE.append((callbacks, logger))
        addLoggerProxy(byref(callbacks))
        fmu.instantiate(loggingOn=True, callbacks=callbacks)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    for k in range(steps):
        fmu.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
    return {v.name: v.valueReference for v in md.modelVariables}, fmu


def test_the_description_states_what_the_calls_do(robot_fmu, clog_fmu):
    cs = read_model_description(robot_fmu).coSimulation
    assert cs.canInterpolateInputs and cs.maxOutputDerivativeOrder == 1
    cs = read_model_description(clog_fmu).coSimulation
    assert cs.canInterpolateInputs and cs.maxOutputDerivativeOrder == 1


def test_the_clog_breaks_at_its_instant_inside_a_step_from_interpolated_inputs(clog_fmu):
    # the tip enters at 0.2 m/s from 0.1 mm before the face: k·δ + d·v = 200 N after 3 ms
    vr, fmu = _started(clog_fmu, steps=0, name="clog")
    x_c, k, d = (fmu.getReal([vr[n]])[0] for n in ("x_clog", "stiffness", "damping"))
    fmu.setReal([vr["x_tip"], vr["v_tip"]], [x_c - 1e-4, 0.2])
    fmu.setRealInputDerivatives([vr["x_tip"]], [1], [0.2])
    # F_contact.x changes at ∂F/∂x·ẋ (in contact: −k·ẋ)
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.001)
    assert fmu.getRealOutputDerivatives([vr["F_contact.x"]], [1])[0] == pytest.approx(-k * 0.2, rel=1e-12)
    fmu.doStep(currentCommunicationPoint=0.001, communicationStepSize=0.009)
    t_b = (200.0 - d * 0.2 + k * 1e-4) / (k * 0.2)
    assert fmu.getBoolean([vr["broken"]])[0]
    assert fmu.getReal([vr["breakthrough_time"]])[0] == pytest.approx(t_b, abs=1e-12)
    assert fmu.getReal([vr["peak_force"]])[0] == pytest.approx(200.0, rel=1e-12)
    # the TLM wave is held over a step by design: its derivative is refused
    with pytest.raises(FMICallException):
        fmu.setRealInputDerivatives([vr["tlm.c"]], [1], [1.0])
    fmu.terminate()
    fmu.freeInstance()


def test_the_tools_position_changes_at_the_velocity_it_reports(robot_fmu):
    # d tcp/dt along the model's motion against tcp_velocity = J(q)·q̇, computed apart
    vr, fmu = _started(robot_fmu)
    pos = [vr[f"tcp.{a}"] for a in "xyz"]
    vel = fmu.getReal([vr[f"tcp_velocity.{a}"] for a in "xyz"])
    d = fmu.getRealOutputDerivatives(pos, [1, 1, 1])
    assert max(abs(v) for v in vel) > 1e-3, vel  # the tool is moving along the line
    np.testing.assert_allclose(d, vel, rtol=1e-6, atol=1e-9)
    # and q[i] changes at the rate the state says
    q = [vr[f"q[{i}]"] for i in range(1, 6)]
    qd = fmu.getReal([vr[f"x.qd[{i}]"] for i in range(1, 6)])
    np.testing.assert_allclose(fmu.getRealOutputDerivatives(q, [1] * 5), qd, rtol=1e-6, atol=1e-12)
    fmu.terminate()
    fmu.freeInstance()


def test_an_input_derivative_ramps_the_input_over_the_step(robot_fmu):
    vr, fmu = _started(robot_fmu)
    fmu.setRealInputDerivatives([vr["F_tool.x"]], [1], [400.0])
    fmu.doStep(currentCommunicationPoint=5.0, communicationStepSize=0.1)
    assert fmu.getReal([vr["F_tool.x"]])[0] == pytest.approx(40.0, abs=1e-9)
    # it holds until set again
    fmu.doStep(currentCommunicationPoint=5.1, communicationStepSize=0.1)
    assert fmu.getReal([vr["F_tool.x"]])[0] == pytest.approx(80.0, abs=1e-9)
    fmu.setRealInputDerivatives([vr["F_tool.x"]], [1], [0.0])
    fmu.doStep(currentCommunicationPoint=5.2, communicationStepSize=0.1)
    assert fmu.getReal([vr["F_tool.x"]])[0] == pytest.approx(80.0, abs=1e-9)
    fmu.terminate()
    fmu.freeInstance()


@pytest.mark.parametrize("call", [
    ("in", ["F_tool.x"], [2], [1.0], "order 2"),            # first order only
    ("in", ["tcp.x"], [1], [1.0], "not an input"),
    ("in", ["q_target[1]"], [1], [1.0], "only F_tool"),     # held over a step
    ("in", ["tlm.c"], [1], [1.0], "only F_tool"),
    ("in", ["F_tool.x"], [1], [float("nan")], "is NaN"),
    ("in", ["F_tool.x", "q_target[1]"], [1, 1], [50.0, 1.0], "only F_tool"),  # all or nothing
    ("out", ["tcp.x"], [2], None, "maxOutputDerivativeOrder is 1"),
    ("out", ["F_tool.x"], [1], None, "not an output"),
    ("out", ["tcp_error_max.x"], [1], None, "running maximum"),
])
def test_a_refused_derivative_call_is_an_error_that_changes_nothing(robot_fmu, call):
    kind, names, orders, values, words = call
    log, messages = [], []
    vr, fmu = _started(robot_fmu, steps=100, name="refused", messages=messages)
    _, twin = _started(robot_fmu, steps=100, name="twin")
    vrs = [vr[n] for n in names]
    with pytest.raises(FMICallException):
        if kind == "in":
            fmu.setRealInputDerivatives(vrs, orders, values)
        else:
            fmu.getRealOutputDerivatives(vrs, orders)
    # an error with its reason (fmi2Error = 3)
    errors = [m for s, m in messages if s == 3]
    assert errors and words in errors[-1], messages
    # the refusal left both instances alike: the next steps agree bit for bit
    outs = [vr[f"tcp.{a}"] for a in "xyz"] + [vr["F_tool.x"]]
    for m in (fmu, twin):
        m.doStep(currentCommunicationPoint=1.0, communicationStepSize=0.1)
        log.append(m.getReal(outs))
    assert log[0] == log[1]
    for m in (fmu, twin):
        m.terminate()
        m.freeInstance()
