"""The actuators' physical limits through fmpy: a tool force beyond what a joint can drive, and a
supply that fails. The chambers stay between the make-up valves' floor and the relief valves'
ceiling, nothing returns an error, a falling arm comes to rest on its end stops, and the energy
books close."""
import ctypes
import math

import numpy as np
import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.logging import addLoggerProxy

from oracles.energy import Books, Params

_KEEP_ALIVE = []


def _robot(path, start=None):
    """An initialised LeachateRobot instance, its variables by name and its log."""
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    log = []

    def logger(_env, _name, status, category, message):
        log.append((status, category.decode(), message.decode()))

    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(logger)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    _KEEP_ALIVE.append((cb, logger))
    addLoggerProxy(ctypes.byref(cb))
    f = FMU2Slave(guid=md.guid, unzipDirectory=extract(path), modelIdentifier="LeachateRobot",
                  instanceName="limits")
    f.instantiate(loggingOn=True, callbacks=cb)
    for name, value in (start or {}).items():
        if isinstance(value, int) and not isinstance(value, bool):
            f.setInteger([vr[name]], [value])
        else:
            f.setReal([vr[name]], [float(value)])
    f.setupExperiment(startTime=0.0)
    f.enterInitializationMode()
    f.exitInitializationMode()
    return f, vr, log


def _run(f, vr, stop, events, record, h=0.01):
    """Steps to `stop`; `events` are (time, name, value); returns the recorded outputs."""
    refs = [vr[n] for n in record]
    rows = []
    pending = sorted(events)
    for k in range(int(round(stop / h))):
        t = k * h
        while pending and pending[0][0] <= t + 1e-9:
            _, name, value = pending.pop(0)
            f.setReal([vr[name]], [value])
        f.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(f.getReal(refs))
    return np.array(rows)


def _param(f, vr, name):
    return f.getReal([vr[name]])[0]


PRESETS = [pytest.param(0, id="paper"), pytest.param(1, id="realistic")]


@pytest.mark.parametrize("preset", PRESETS)
def test_a_tool_force_beyond_the_motoring_capacity_keeps_the_chambers_in_range(robot_fmu, preset):
    # 2000 N along +X while the arm holds its start pose: J3's static load then exceeds what
    # its motor can drive (η·N·D_m·(p_s − p_t)) but not what it withstands back-driven
    # (N·D_m·(p_s − p_t)/η). The arm yields while the valve builds pressure, then holds; in
    # either preset (the realistic one adds dry friction, backlash and an underlapped valve).
    f, vr, log = _robot(robot_fmu, {"trajectory": 0, "preset": preset})
    chambers = [f"p_{c}[{j}]" for c in "AB" for j in range(1, 6)]
    rec = _run(f, vr, 25.0, [(5.0, "F_tool.x", 2000.0)], chambers + ["q[3]", "theta_cmd[3]", "p_load[3]"])
    p_t, dp_m = _param(f, vr, "actuator[3].p_tank"), _param(f, vr, "actuator[3].dp_makeup")
    p_r, dp_r = _param(f, vr, "actuator[3].p_relief"), _param(f, vr, "actuator[3].dp_relief")
    n, d, eta = (_param(f, vr, f"actuator[3].{x}") for x in ("N", "D_m", "eta"))
    f.terminate()
    f.freeInstance()
    p = rec[:, :10]
    # the make-up valves are the floor (rated flow at p_t − Δp_m), the relief valves the ceiling
    assert p.min() >= p_t - dp_m, p.min()
    assert p.max() <= p_t + p_r + dp_r, p.max()
    assert (rec[:, 0:5] - rec[:, 5:10]).max() <= p_r + dp_r
    q3, cmd3, pl3 = rec[:, 10], rec[:, 11], rec[:, 12]
    yield_deg = np.degrees(np.abs(q3 - cmd3)).max()
    assert 0.2 < yield_deg < 2.0, yield_deg
    assert math.degrees(abs(q3[-1] - cmd3[-1])) < 0.5
    if preset == 0:
        # the load J3 holds at the end, at rest (friction zero): N·D_m·|p_L|, between the
        # motoring and the back-driven capacity. (The realistic preset's dry friction,
        # backlash and integrator hunt slowly about the command instead: p_L swings between
        # about 15 and 20 MPa, the yield above is the same.)
        held = n * d * abs(pl3[-1])
        supply = 21e6 - p_t
        assert eta * n * d * supply < held < n * d * supply / eta, (held, eta * n * d * supply)
    assert not [m for m in log if m[0] >= 3], log


@pytest.mark.parametrize("preset", PRESETS)
def test_a_supply_failure_lands_the_arm_on_its_end_stops(robot_fmu, preset):
    f, vr, log = _robot(robot_fmu, {"preset": preset})
    qs = [f"q[{j}]" for j in range(1, 6)]
    vel = ["tcp_velocity.x", "tcp_velocity.y", "tcp_velocity.z"]
    # J2 sinks onto its lower stop within seconds; J5, a direct drive, swings the drill down
    # through its open valve until it hangs (q5 ≈ 0) and is at rest well before 60 s (1.4 mm/s at 40 s)
    rec = _run(f, vr, 60.0, [(10.0, "p_supply", 0.0)], qs + vel + ["Q_supply", "Q_return"])
    lo = np.array([_param(f, vr, f"joint[{j}].min") for j in range(1, 6)])
    hi = np.array([_param(f, vr, f"joint[{j}].max") for j in range(1, 6)])
    f.terminate()
    f.freeInstance()
    q = rec[-1, :5]
    # at rest, inside the range up to the stops' compression
    slack = math.radians(0.5)
    assert np.all(q >= lo - slack) and np.all(q <= hi + slack), np.degrees(q)
    # paper preset: at rest. Realistic: held by its motors' and bearings' stuck modes (a
    # regularised dry friction let J3 and J5 creep at about 0.1 mm/s at the tool here)
    creep = 1e-5 if preset == 0 else 1e-6
    assert np.abs(rec[-100:, 5:8]).max() < creep, ("still moving", np.abs(rec[-100:, 5:8]).max())
    # J2 rests on its lower stop
    assert abs(q[1] - lo[1]) < slack, math.degrees(q[1])
    stops = [m[2] for m in log if "end stop" in m[2]]
    assert any(m.startswith("J2 reached its lower end stop") for m in stops), log
    assert len(stops) == len(set(s.split(" by ")[0] for s in stops)), "each stop warned once"
    assert any("cannot hold its load" in m[2] for m in log)
    assert not [m for m in log if m[0] >= 3], log
    # with no supply no oil is drawn from it; before the failure it was
    assert rec[:900, 8].max() > 0.0 and abs(rec[-1, 8]) < 1e-6


ENERGY = ["supplied", "external", "input_steps", "throttling", "leakage", "relief", "makeup",
          "reducer_friction", "motor_viscous", "joint_damping", "end_stops", "friction", "kinetic",
          "potential", "elastic", "oil", "balance"]
LOSSES = ["throttling", "leakage", "relief", "makeup", "reducer_friction", "motor_viscous",
          "joint_damping", "end_stops", "friction"]


@pytest.mark.parametrize("preset", PRESETS)
@pytest.mark.parametrize("case, stop, events", [
    ("paper line", 40.0, []),
    ("2000 N on X", 20.0, [(10.0, "F_tool.x", 2000.0)]),
    ("supply failure", 60.0, [(10.0, "p_supply", 0.0)]),
])
def test_the_energy_books_close_and_no_loss_is_ever_negative(robot_fmu, case, stop, events, preset):
    f, vr, log = _robot(robot_fmu, {"preset": preset})
    books = Books(Params(f, vr), preset)
    states = [f"x.{n}[{j}]" for n in ("q", "qd", "theta", "omega", "p_A", "p_B")
              for j in range(1, 6)]
    record = [f"energy.{n}" for n in ENERGY] + states

    def stored(row):
        q, qd, theta, omega, p_a, p_b = (np.array(row[k * 5:(k + 1) * 5]) for k in range(6))
        return books.stored(q, qd, theta, omega, p_a, p_b)

    start = stored(f.getReal([vr[n] for n in states]))
    rec = _run(f, vr, stop, events, record)
    f.terminate()
    f.freeInstance()
    col = {n: rec[:, i] for i, n in enumerate(ENERGY)}
    supplied = col["supplied"][-1]
    assert supplied > 100.0, supplied
    # the stored energy recomputed here from the states (the documented formulas and
    # Pinocchio's mass matrix and potential), never the FMU's own: each part agrees with the
    # FMU's report, and the books close with it
    mine = [stored(row[len(ENERGY):]) for row in rec]
    for part in ("kinetic", "potential", "elastic", "oil"):
        got = np.array([m[part] for m in mine])
        assert np.abs(got - col[part]).max() <= 1e-9 * supplied, (part, case)
    stored_now = np.array([sum(m.values()) for m in mine])
    losses = sum(col[n] for n in LOSSES)
    closure = (col["supplied"] + col["external"] + col["input_steps"] - losses
               - (stored_now - sum(start.values())))
    print(f"{case}, preset {preset}: books closed to {abs(closure[-1]) / supplied:.1e} of the "
          f"supplied energy at the end, {np.abs(closure).max() / supplied:.1e} at worst")
    assert abs(closure[-1]) <= 1e-6 * supplied, (case, closure[-1], supplied)
    assert np.abs(closure).max() <= 1e-5 * supplied, (case, np.abs(closure).max(), supplied)
    # and the FMU's own balance says the same
    assert np.abs(closure - col["balance"]).max() <= 1e-9 * supplied
    # every loss integral starts at 0 and never falls (beyond the interpolation's rounding)
    for n in LOSSES:
        assert col[n].min() >= -1e-9, (n, col[n].min())
        assert np.diff(col[n]).min() >= -1e-8, (n, np.diff(col[n]).min())
    # dry friction is an effect of the realistic preset only
    assert (col["friction"][-1] > 1.0) == (preset == 1), col["friction"][-1]
