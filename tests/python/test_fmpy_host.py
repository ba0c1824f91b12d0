"""Both FMUs through fmpy: validation, simulate_fmu, the low-level FMU2Slave API,
state serialisation, reset, several instances and threads."""
import hashlib
import math
import re
import threading
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from conftest import fmu_path

_KEEP_ALIVE = []


def test_fmpy_validate_reports_nothing(any_fmu):
    problems = validate_fmu(any_fmu)
    assert problems == [], problems


def test_model_description_is_complete(any_fmu):
    md = read_model_description(any_fmu, validate=True)
    cs = md.coSimulation
    assert cs.canHandleVariableCommunicationStepSize
    assert cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess and not cs.needsExecutionTool
    assert md.variableNamingConvention == "structured"
    units = {u.name for u in md.unitDefinitions}
    for v in md.modelVariables:
        if v.unit:
            assert v.unit in units, v.name
    outputs = [v for v in md.modelVariables if v.causality == "output"]
    assert [o.variable for o in md.outputs] == outputs


def test_guid_is_the_sha256_of_the_description_bytes(any_fmu):
    """Recomputed here with hashlib from the file in the archive, sharing no code with
    the exporter: the GUID is the SHA-256 of modelDescription.xml with guid="" ."""
    with zipfile.ZipFile(any_fmu) as z:
        text = z.read("modelDescription.xml")
    m = re.search(rb'guid="(\{[0-9a-f-]+\})"', text)
    assert m, "no guid attribute"
    blank = text[:m.start(1)] + text[m.end(1):]
    h = hashlib.sha256(blank).hexdigest()[:32]
    expected = "{%s-%s-%s-%s-%s}" % (h[:8], h[8:12], h[12:16], h[16:20], h[20:32])
    assert m.group(1).decode() == expected


# Defaults written down independently of the code: the reconstructed robot of
# docs/paper.md (SI units) and ClogContact's documented defaults.
DOCUMENTED = {
    "LeachateRobot": {
        "robot.L2": 1.50, "robot.L3": 1.65, "robot.L5": 0.70,
        "robot.mass.link2": 18.0, "robot.mass.J3_actuator": 15.0, "robot.mass.link3": 15.0,
        "robot.mass.J4_actuator": 8.0, "robot.mass.J5_motor": 5.0, "robot.mass.drill": 13.0,
        "joint[1].stiffness": 2.00e6, "joint[2].stiffness": 2.00e6, "joint[3].stiffness": 1.20e6,
        "joint[4].stiffness": 0.60e6, "joint[5].stiffness": 0.111e6,
        "joint[2].min": math.radians(20.0), "joint[2].max": math.radians(100.0),
        "joint[3].min": math.radians(60.0), "joint[3].max": math.radians(180.0),
        "p_supply": 21e6, "actuator[2].p_tank": 0.3e6, "actuator[2].N": 100.0,
        "actuator[2].eta": 0.85, "actuator[2].D_m": 32e-6 / (2 * math.pi),
        "actuator[2].Q_N": 10e-3 / 60, "actuator[2].dp_N": 7e6, "actuator[2].V_t": 0.5e-3,
        "actuator[2].beta": 1.4e9, "actuator[2].C_tm": 5e-13, "actuator[2].tau_v": 0.010,
        "actuator[2].deadband": 0.015,
        "traj.start.x": 2.656, "traj.end.x": 2.856, "traj.start.y": 0.150, "traj.start.z": 0.389,
        "traj.duration": 40.0, "temperature": 293.15,
    },
    "ClogContact": {
        "x_clog": 2.756, "stiffness": 2.0e5, "damping": 500.0, "breakthrough_force": 200.0,
        "friction_force": 20.0, "friction_velocity": 1e-3, "length": 0.05, "x_tip": 2.656,
    },
}


def test_start_values_match_the_documented_defaults(any_fmu):
    """The XML's start values, and what the binary reports in initialisation mode,
    against the documented figures (not against the code that produced both)."""
    md, fmu = _slave(any_fmu)
    expected = DOCUMENTED[md.modelName]
    by_name = {v.name: v for v in md.modelVariables}
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, want in expected.items():
        v = by_name[name]
        assert float(v.start) == pytest.approx(want, rel=1e-9), f"{name}: XML start {v.start}"
        got = fmu.getReal([v.valueReference])[0]
        assert got == pytest.approx(want, rel=1e-9), f"{name}: binary {got}"
    fmu.exitInitializationMode()
    fmu.terminate()
    fmu.freeInstance()


# fmpy's read_model_description builds an lxml XMLSchema, which is not thread-safe: two threads
# reading at once can fail, and leave lxml failing for the rest of the process.
_READ_LOCK = threading.Lock()


def _slave(path, name="instance"):
    with _READ_LOCK:
        md = read_model_description(path)
    unzipdir = extract(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
    fmu.instantiate()
    return md, fmu


def test_start_values_in_xml_equal_the_binary_defaults(any_fmu):
    md, fmu = _slave(any_fmu)
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    checked = 0
    for v in md.modelVariables:
        if v.start is None:
            continue
        if v.type == "Real":
            got = fmu.getReal([v.valueReference])[0]
            assert got == float(v.start), v.name
        elif v.type == "Integer":
            assert fmu.getInteger([v.valueReference])[0] == int(v.start), v.name
        elif v.type == "Boolean":
            assert fmu.getBoolean([v.valueReference])[0] == (v.start in (True, "true", "1")), v.name
        elif v.type == "String":
            assert fmu.getString([v.valueReference])[0].decode() == v.start, v.name
        checked += 1
    assert checked > 5
    fmu.exitInitializationMode()
    fmu.terminate()
    fmu.freeInstance()


def test_clog_breaks_through_near_its_limit_in_simulate_fmu(clog_fmu):
    # Push the tip into the clog at 1 mm/s with an input table; the force ramps at k*v
    # until it reaches 200 N, then drops to sliding friction.
    t = np.linspace(0, 2, 201)
    x0 = 2.756
    signals = np.array(list(zip(t, x0 - 0.0005 + 0.001 * t, np.full_like(t, 0.001))),
                       dtype=[("time", float), ("x_tip", float), ("v_tip", float)])
    r = simulate_fmu(clog_fmu, stop_time=2.0, output_interval=0.01, input=signals,
                     output=["F_contact.x", "broken", "peak_force", "breakthrough_time"])
    assert r["broken"][-1]
    assert 200.0 <= r["peak_force"][-1] < 203.0, r["peak_force"][-1]
    # before breakthrough: spring-damper force; after: friction 20 N * tanh(1)
    after = r["F_contact.x"][r["time"] > r["breakthrough_time"][-1] + 0.02]
    assert np.allclose(after, -20.0 * np.tanh(1.0), atol=1e-9)


def _run(fmu, vrs, n=300, h=0.01, t0=0.0):
    out = []
    x_tip, v_tip, force = vrs
    for k in range(n):
        t = t0 + k * h
        fmu.setReal([x_tip, v_tip], [2.755 + 0.002 * t, 0.002])
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        out.append(fmu.getReal([force])[0])
    return out


def _vrs(md):
    byname = {v.name: v.valueReference for v in md.modelVariables}
    return byname["x_tip"], byname["v_tip"], byname["F_contact.x"]


def _init(fmu):
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()


def test_serialized_state_continues_bit_identically_in_a_fresh_instance(clog_fmu):
    md, a = _slave(clog_fmu, "a")
    vrs = _vrs(md)
    _init(a)
    _run(a, vrs, 100)
    state = a.getFMUstate()
    blob = a.serializeFMUstate(state)
    a.freeFMUstate(state)
    ref = _run(a, vrs, 200, t0=1.0)
    _, b = _slave(clog_fmu, "b")
    s2 = b.deSerializeFMUstate(blob)
    b.setFMUstate(s2)
    b.freeFMUstate(s2)
    again = _run(b, vrs, 200, t0=1.0)
    assert np.array_equal(np.array(ref), np.array(again))
    for f in (a, b):
        f.terminate()
        f.freeInstance()


def test_reset_then_rerun_is_identical(clog_fmu):
    md, f = _slave(clog_fmu)
    vrs = _vrs(md)
    _init(f)
    first = _run(f, vrs)
    f.reset()
    _init(f)
    second = _run(f, vrs)
    assert first == second
    f.terminate()
    f.freeInstance()


def test_two_interleaved_instances_equal_one_alone(clog_fmu):
    md, alone = _slave(clog_fmu, "alone")
    vrs = _vrs(md)
    _init(alone)
    ref = _run(alone, vrs)
    _, a = _slave(clog_fmu, "a")
    _, b = _slave(clog_fmu, "b")
    _init(a)
    _init(b)
    ra, rb = [], []
    for k in range(300):
        ra += _run(a, vrs, 1, t0=k * 0.01)
        rb += _run(b, vrs, 1, t0=k * 0.01)
    assert ra == ref and rb == ref


def test_one_instance_per_thread_equals_serial(clog_fmu):
    md, s = _slave(clog_fmu, "serial")
    vrs = _vrs(md)
    _init(s)
    ref = _run(s, vrs, 1000)
    results = {}

    def work(i):
        _, f = _slave(clog_fmu, f"thread{i}")
        _init(f)
        results[i] = _run(f, vrs, 1000)
        f.terminate()
        f.freeInstance()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert all(results[i] == ref for i in range(4))


def test_percent_signs_in_names_and_messages_reach_the_logger_intact(clog_fmu):
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    from fmpy.logging import addLoggerProxy
    from ctypes import byref

    md = read_model_description(clog_fmu)
    unzipdir = extract(clog_fmu)
    messages = []

    def logger(component_env, instance_name, status, category, message):
        messages.append((instance_name.decode(), status, category.decode(), message.decode()))

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(logger)
    # fmpy's native proxy keeps the Python logger in a process-wide slot: the callback
    # must outlive this test, or fmpy's next log call jumps into a freed closure.
    _KEEP_ALIVE.append((callbacks, logger))
    addLoggerProxy(byref(callbacks))
    name = "clog 100%s %n %d"
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="ClogContact", instanceName=name)
    fmu.instantiate(loggingOn=True, callbacks=callbacks)
    byname = {v.name: v.valueReference for v in md.modelVariables}
    fmu.setString([byname["label"]], ["grid 100%s full"])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    fmu.setReal([byname["x_tip"]], [2.756 + 0.002])  # 400 N > 200 N: breaks in this step
    fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    with pytest.raises(FMICallException):
        fmu.doStep(currentCommunicationPoint=5.0, communicationStepSize=0.01)
    fmu.terminate()
    fmu.freeInstance()
    assert all(m[0] == name for m in messages), messages
    breakthrough = [m for m in messages if m[2] == "logContact"]
    assert breakthrough and "grid 100%s full: breakthrough" in breakthrough[0][3], messages
    errors = [m for m in messages if m[1] == 3]
    assert errors and "does not match" in errors[0][3]


def test_error_is_reported_as_status_not_crash(clog_fmu):
    md, f = _slave(clog_fmu)
    _init(f)
    with pytest.raises(FMICallException):
        f.doStep(currentCommunicationPoint=0.0, communicationStepSize=-0.01)
    # the instance is still usable
    f.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    f.terminate()
    f.freeInstance()


def test_clog_directional_derivative_through_fmpy(clog_fmu):
    md, f = _slave(clog_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    _init(f)
    f.setReal([vr["x_tip"], vr["v_tip"]], [2.7565, 0.002])  # in contact, intact
    d = f.getDirectionalDerivative([vr["F_contact.x"]], [vr["x_tip"], vr["v_tip"]], [1.0, 0.0])
    k = f.getReal([vr["stiffness"]])[0]
    assert d[0] == -k
    assert md.coSimulation.providesDirectionalDerivative
    f.terminate()
    f.freeInstance()
