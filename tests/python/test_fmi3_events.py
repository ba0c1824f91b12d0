"""FMI 3.0 early return and intermediate update through fmpy: the clog returns early at its
breakthrough (fmi3DoStep with eventHandlingNeeded, the break made in Event Mode), the robot
calls the master back at its internal steps and returns early where the master asks; the
coupled runs of leachate_studies.fmi3_master against the monolithic reference; and the
refusals in Intermediate Update Mode, which change nothing."""
import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

from conftest import FMU_DIR
from leachate_studies import fmi3_master as m3
from leachate_studies.clog_coupling import passes, reference

CLOG3 = str(FMU_DIR / "fmi3" / "ClogContact.fmu")
ROBOT3 = str(FMU_DIR / "fmi3" / "LeachateRobot.fmu")


def test_fmpy_simulate_gets_the_breakthrough_as_an_event_at_its_instant():
    # the tip pushed 20 µm per 10 ms step into the clog (2e5 N/m): 200 N between two points
    t = np.arange(0.0, 1.0001, 0.01)
    signal = np.array(list(zip(t, 2.756 + 0.002 * t, np.full_like(t, 0.002))),
                      dtype=[("time", float), ("x_tip", float), ("v_tip", float)])
    r = simulate_fmu(CLOG3, stop_time=1.0, output_interval=0.01, input=signal,
                     early_return_allowed=True, use_event_mode=True,
                     output=["broken", "F_contact.x", "breakthrough_time"])
    bt = float(r["breakthrough_time"][-1])
    # fmpy records the point the step returned at twice: before and after Event Mode
    at = np.flatnonzero(np.isclose(r["time"], bt, atol=1e-12))
    assert len(at) >= 2, (bt, r["time"][:5])
    assert not r["broken"][at[0]] and r["broken"][at[-1]]
    # the first communication point whose tip makes 200 N (held inputs: F = k·δ + d·v)
    f = 2e5 * (2.756 + 0.002 * t - 2.756) + 500.0 * 0.002
    assert bt == pytest.approx(t[np.argmax(f >= 200.0)], abs=1e-12)
    # without early return the break shows one step later, at the step's end
    r2 = simulate_fmu(CLOG3, stop_time=1.0, output_interval=0.01, input=signal,
                      output=["breakthrough_time"])
    assert float(r2["breakthrough_time"][-1]) == pytest.approx(bt + 0.01, abs=1e-9)


def test_the_tlm_clog_stops_at_its_break_inside_the_step_and_the_robot_follows():
    out, rows = m3.events_run(stop=10.0, h=0.01)
    assert out["events"] == 1
    assert passes(out, 0.01), out
    # the break is a communication point of its own, between two of the grid
    bt = out["breakthrough_s"]
    assert np.any(np.abs(rows[:, 0] - bt) < 1e-12)
    assert abs(bt / 0.01 - round(bt / 0.01)) > 1e-6


def test_intermediate_updates_couple_the_plain_contact_at_the_robots_steps():
    ref = reference()
    out, _ = m3.intermediate_run(stop=10.0, h=0.01)
    # the plain coupling that breaks 206-215 N through the FMI 2.0 masters at this step
    assert passes(out, 0.01), out
    assert abs(out["peak_N"] - ref["peak_force"]) < 0.2, out
    assert abs(out["breakthrough_s"] - ref["breakthrough_time"]) < 1e-3, out
    assert out["events"] == 1 and out["intermediate_updates"] > 1000


def _robot(callback, required=("tcp.x", "F_tool.x")):
    r = m3.Fmu3(ROBOT3, "robot", intermediate=callback, required=required)
    r.start({}, 2.0)
    return r


def test_early_return_where_the_master_asks_inside_the_last_piece():
    asked = {}

    def cb(_env, t, _set, _get, _finished, can_return, requested, when):
        if "at" not in asked and t > 0.003:
            # an instant before this intermediate point: the piece is taken again to it
            asked["at"], asked["t"] = 0.5 * (t + asked.get("last", 0.0)), t
            requested[0], when[0] = True, asked["at"]
        asked["last"] = t
    r = _robot(cb)
    r.set({"F_tool.x": -100.0})
    _, _, early, last = r.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert early and last == asked["at"] < asked["t"]
    x = r.get("tcp.x")[0]
    # a twin without callback, stepped straight to that instant
    twin = m3.Fmu3(ROBOT3, "twin")
    twin.start({}, 2.0)
    twin.set({"F_tool.x": -100.0})
    twin.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=last)
    assert abs(x - twin.get("tcp.x")[0]) < 1e-9
    # and the run goes on from there
    _, _, early, last2 = r.fmu.doStep(currentCommunicationPoint=last, communicationStepSize=0.01)
    assert last2 == pytest.approx(last + 0.01, abs=1e-12)
    for f in (r, twin):
        f.close()


def test_refusals_in_intermediate_update_mode_change_nothing():
    refused = []
    calls = {"n": 0}

    def bad(_env, t, set_requested, _get, _finished, _can, _req, _when):
        calls["n"] += 1
        f = holder["r"]
        for what, call in [
            ("set an output", lambda: f.fmu.setFloat64([f.vr["tcp.x"]], [1.0])),
            ("set an unregistered input", lambda: f.fmu.setFloat64([f.vr["p_supply"]], [1e7])),
            ("read an unregistered output", lambda: f.fmu.getFloat64([f.vr["tcp.z"]])),
            ("a step inside a step", lambda: f.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)),
            ("save the state", lambda: f.fmu.getFMUState()),
            ("set a NaN", lambda: f.fmu.setFloat64([f.vr["F_tool.x"]], [float("nan")])),
            ("reset", lambda: f.fmu.reset()),
            ("terminate", lambda: f.fmu.terminate()),
            ("enter Event Mode", lambda: f.fmu.enterEventMode()),
        ]:
            try:
                call()
            except FMICallException:
                refused.append(what)
        # freeing the instance in the middle of its own step is refused too (no status to
        # see: the instance goes on, as the comparison below shows)
        f.fmu.fmi3FreeInstance(f.fmu.component)
    holder = {}
    holder["r"] = r = _robot(bad)
    twin = _robot(lambda *a: None)
    for k in range(3):
        for f in (r, twin):
            f.fmu.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
    assert calls["n"] > 0 and len(refused) == 9 * calls["n"], refused[:10]
    names = ["tcp.x", "tcp.y", "tcp.z", "q_meas[3]"] if "q_meas[3]" in r.vr else ["tcp.x", "tcp.y", "tcp.z"]
    assert r.get(*names) == twin.get(*names)
    for f in (r, twin):
        f.close()


def test_a_parameter_cannot_be_registered_as_an_intermediate_variable(capfd):
    with pytest.raises(Exception, match="instantiate"):
        m3.Fmu3(ROBOT3, "robot", intermediate=lambda *a: None, required=("compensation",))
    assert "'compensation', which has no intermediateUpdate" in capfd.readouterr().out


def test_an_earlier_end_is_ignored_when_early_return_is_not_allowed():
    seen = []

    def cb(_env, t, _set, _get, _finished, can_return, requested, when):
        seen.append(can_return)
        requested[0], when[0] = True, 0.5 * t
    r = m3.Fmu3(ROBOT3, "robot", early_return=False, intermediate=cb, required=("tcp.x",))
    r.start({}, 2.0)
    _, _, early, last = r.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.01)
    assert seen and not any(seen)
    assert not early and last == 0.01
    r.close()


def test_a_later_end_inside_the_step_is_reached_exactly():
    def cb(_env, t, _set, _get, _finished, _can, requested, when):
        requested[0], when[0] = True, 0.0123
    r = _robot(cb)
    _, _, early, last = r.fmu.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.02)
    assert early and last == 0.0123
    r.close()


def _clog_to_the_break(event_mode):
    """A TLM clog driven by a constant wave until its step stops at the breakthrough."""
    c = m3.Fmu3(CLOG3, "clog", event_mode=event_mode)
    c.start({"impedance": 1e4, "x_tip": 2.75, "x_clog": 2.756}, 10.0)
    c.set({"tlm.c": 300.0})
    t = 0.0
    for _ in range(1000):
        event, _, early, last = c.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
        t = last
        if early:
            return c, event, t
    raise AssertionError("no breakthrough")


def test_without_event_mode_the_clog_breaks_and_returns_just_after():
    c, event, t = _clog_to_the_break(event_mode=False)
    assert not event
    broken = c.fmu.getBoolean([c.vr["broken"]])[0]
    assert broken and c.get("breakthrough_time")[0] == t
    assert abs(t / 0.01 - round(t / 0.01)) > 1e-6, "inside a step"
    c.close()


def test_a_pending_break_restores_only_into_an_instance_with_event_mode():
    c, event, t = _clog_to_the_break(event_mode=True)
    assert event and not c.fmu.getBoolean([c.vr["broken"]])[0]
    assert c.get("F_contact.x")[0] == pytest.approx(-200.0, abs=1e-6), "the left limit: intact at F_b"
    blob = c.fmu.serializeFMUState(c.fmu.getFMUState())
    plain = m3.Fmu3(CLOG3, "plain")
    plain.start({"impedance": 1e4, "x_tip": 2.75, "x_clog": 2.756}, 10.0)
    with pytest.raises(FMICallException):
        plain.fmu.setFMUState(plain.fmu.deserializeFMUState(blob))
    twin = m3.Fmu3(CLOG3, "twin", event_mode=True)
    twin.start({"impedance": 1e4, "x_tip": 2.75, "x_clog": 2.756}, 10.0)
    twin.fmu.setFMUState(twin.fmu.deserializeFMUState(blob))
    with pytest.raises(FMICallException):
        twin.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
    twin.event()
    assert twin.fmu.getBoolean([twin.vr["broken"]])[0] and twin.get("breakthrough_time")[0] == t
    for f in (c, plain, twin):
        f.close()


def test_fmi3_output_derivatives_are_the_fmi2_ones_with_arrays_expanded():
    from conftest import fmu_path
    from leachate_studies.runner import Runner
    r2 = Runner(fmu_path("LeachateRobot"), "r2")
    r2.start({}, 2.0)
    r3 = m3.Fmu3(ROBOT3, "r3")
    r3.start({}, 2.0)
    for k in range(20):
        r2.set({"F_tool.x": -50.0})
        r3.set({"F_tool.x": -50.0})
        r2.fmu.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
        r3.fmu.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
    # fmpy's getOutputDerivatives sizes its values by the references (scalars only): the
    # array q needs the call itself, with a value per element
    from ctypes import c_double, c_int32, c_uint32
    vrs = (c_uint32 * 2)(r3.vr["tcp.x"], r3.vr["q"])
    values = (c_double * 6)()
    r3.fmu.fmi3GetOutputDerivatives(r3.fmu.component, vrs, 2, (c_int32 * 2)(1, 1), values, 6)
    d3 = list(values)
    d2 = r2.fmu.getRealOutputDerivatives([r2.vr("tcp.x")] + [r2.vr(f"q[{i}]") for i in range(1, 6)], [1] * 6)
    assert d3 == d2 and len(d3) == 6 and any(abs(x) > 0 for x in d3[1:])
    with pytest.raises(FMICallException):
        r3.fmu.getOutputDerivatives([r3.vr["tcp.x"]], [2])
    r3.close()
    r2.close()


def test_output_derivatives_in_intermediate_update_mode_for_registered_outputs_only():
    got = {"ok": 0, "refused": 0}

    def cb(_env, t, _set, _get, _finished, _can, _req, _when):
        f = holder["r"]
        got["ok"] += len(f.fmu.getOutputDerivatives([f.vr["tcp.x"]], [1]))
        try:
            f.fmu.getOutputDerivatives([f.vr["tcp.z"]], [1])
        except FMICallException:
            got["refused"] += 1
    holder = {}
    holder["r"] = r = _robot(cb)
    r.set({"F_tool.x": -50.0})
    for k in range(3):
        r.fmu.doStep(currentCommunicationPoint=0.01 * k, communicationStepSize=0.01)
    assert got["ok"] > 0 and got["refused"] == got["ok"]
    r.close()


def test_a_step_discarded_after_intermediate_updates_goes_back_whole():
    # GlueProbe (x' = u) calls back every 0.025 s; mode 6 discards a piece ending after
    # 0.5 s, after changing itself. A step 0.4 -> 0.6 shows the host 0.425 ... 0.5, then fails:
    # the FMU must be where it was at 0.4, not at 0.5 and not half-way into the failed piece.
    from ctypes import byref
    from fmpy.fmi3 import fmi3Boolean, fmi3Float64
    from conftest import ROOT
    probe = ROOT / "target" / "fmu-test" / "fmi3" / "GlueProbe.fmu"
    seen = []

    def cb(_env, t, _set, _get, _finished, _can, _req, _when):
        seen.append((t, f.get("x")[0]))
    f = m3.Fmu3(probe, "probe", intermediate=cb, required=("x",))
    twin = m3.Fmu3(probe, "twin", intermediate=lambda *a: None, required=("x",))
    f.start({"mode": 6, "fail_time": 0.5}, 1.0)
    twin.start({}, 1.0)
    for k in range(4):
        for g in (f, twin):
            g.fmu.doStep(currentCommunicationPoint=0.1 * k, communicationStepSize=0.1)
    before = (f.get("x")[0], f.fmu.getInt32([f.vr["steps"]])[0])
    seen.clear()
    flags = [fmi3Boolean(True) for _ in range(3)]
    last = fmi3Float64(-1.0)
    with pytest.raises(FMICallException) as e:
        f.fmu.fmi3DoStep(f.fmu.component, 0.4, 0.2, fmi3Boolean(True),
                         *(byref(b) for b in flags), byref(last))
    assert e.value.status == 2  # fmi3Discard
    # the pieces the host saw, up to the failed one
    assert [round(t, 9) for t, _ in seen] == [0.425, 0.45, 0.475, 0.5]
    assert seen[-1][1] == pytest.approx(0.5, abs=1e-12)
    assert last.value == pytest.approx(0.4, abs=1e-12)
    assert [b.value for b in flags] == [False, False, False]
    # back at 0.4, the step counter too
    assert (f.get("x")[0], f.fmu.getInt32([f.vr["steps"]])[0]) == before
    assert before[0] == pytest.approx(0.4, abs=1e-12)
    # still in Step Mode: a shorter step from 0.4 is taken, and ends where a twin does
    for g in (f, twin):
        _, _, early, t = g.fmu.doStep(currentCommunicationPoint=0.4, communicationStepSize=0.1)
        assert not early and t == pytest.approx(0.5, abs=1e-12)
    assert f.get("x") == twin.get("x")
    assert f.fmu.getInt32([f.vr["steps"]]) == twin.fmu.getInt32([twin.vr["steps"]])
    for g in (f, twin):
        g.close()
