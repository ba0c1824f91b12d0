"""The robot and the clog through their FMI 3.0 FMUs, with what FMI 3.0 adds to a master.

* ``events`` (TLM coupling, Gauss-Seidel): the clog is instantiated with Event Mode and early
  return; its fmi3DoStep returns at the instant the force reaches F_b with
  eventHandlingNeeded. The master steps the robot to that instant (a shorter communication
  step), handles the event (fmi3EnterEventMode, fmi3UpdateDiscreteStates, fmi3EnterStepMode)
  and goes on from there.
* ``intermediate`` (plain coupling): the robot calls the master back at the end of each of
  its internal integration steps (fmi3IntermediateUpdateCallback). There the master steps the
  clog to that instant, gives it the tool's position and velocity and gives the robot the
  contact force: the contact is coupled at the robot's own step, not the communication step.
  When the clog returns early at its breakthrough, the master asks the robot to return early
  at the same instant (the robot integrates its last piece again to it), and handles the
  clog's event there.

Both are judged like the FMI 2.0 runs (:func:`leachate_studies.clog_coupling.judge`), against
the monolithic reference; the rows are the communication points, the event's included.
"""
from __future__ import annotations

import time as _time

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

from .fmus import FMU_DIR

ROBOT3 = FMU_DIR / "fmi3" / "LeachateRobot.fmu"
CLOG3 = FMU_DIR / "fmi3" / "ClogContact.fmu"


class Fmu3:
    """One FMI 3.0 Co-Simulation instance, its variables by name."""

    def __init__(self, path, name, event_mode=False, early_return=True, intermediate=None, required=()):
        md = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.kind = {v.name: v.type for v in md.modelVariables}
        self.event_mode = event_mode
        self.fmu = FMU3Slave(guid=md.guid, unzipDirectory=extract(str(path)),
                             modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate(eventModeUsed=event_mode, earlyReturnAllowed=early_return,
                             intermediateUpdate=intermediate,
                             requiredIntermediateVariables=[self.vr[n] for n in required] or None)

    def start(self, params: dict, stop: float):
        for k, v in params.items():
            if self.kind[k] == "Int32":
                self.fmu.setInt32([self.vr[k]], [int(v)])
            else:
                self.fmu.setFloat64([self.vr[k]], [float(v)])
        self.fmu.enterInitializationMode(startTime=0.0, stopTime=stop)
        self.fmu.exitInitializationMode()
        if self.event_mode:
            self.handle_event()

    def handle_event(self):
        """In Event Mode (after initialisation or an early return with eventHandlingNeeded):
        the event iteration, then back to Step Mode."""
        while self.fmu.updateDiscreteStates()[0]:
            pass
        self.fmu.enterStepMode()

    def event(self):
        """After an early return with eventHandlingNeeded: into Event Mode, and through it."""
        self.fmu.enterEventMode()
        self.handle_event()

    def get(self, *names):
        return self.fmu.getFloat64([self.vr[n] for n in names])

    def set(self, values: dict):
        self.fmu.setFloat64([self.vr[n] for n in values], [float(v) for v in values.values()])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def _grid_step(t, h, stop):
    """The step from t to the next point of the regular grid k·h (an early return leaves t
    between two), never past the stop time."""
    k = np.floor(t / h + 1e-9) + 1
    return min(k * h, stop) - t


def _finish(robot, clog, rows, t0):
    """The end of a coupled run: its wall time, the clog's peak force and breakthrough
    time, both instances closed, the rows as an array."""
    wall = _time.perf_counter() - t0
    peak, bt = clog.get("peak_force", "breakthrough_time")
    robot.close()
    clog.close()
    return wall, peak, bt, np.asarray(rows)


def events_run(stop=10.0, h=0.01):
    """TLM coupling under Gauss-Seidel with the clog's early return at its breakthrough."""
    from .clog_coupling import judge, line_energy, parameters
    p = parameters("tlm", "gauss-seidel")
    robot = Fmu3(ROBOT3, "robot")
    clog = Fmu3(CLOG3, "clog", event_mode=True)
    robot.start(p["robot"], stop)
    clog.start(p["clog"], stop)
    zc = clog.get("tlm.Zc")[0]
    robot.set({"tlm.Zc": zc})
    rows, t, events = [], 0.0, 0
    t0 = _time.perf_counter()

    def record(t):
        f, work, wave_c = clog.get("F_contact.x", "work", "tlm.wave")
        ext, wave_r = robot.get("energy.external", "tlm.wave")
        rows.append([t, f, -ext, work, wave_r, wave_c])
    record(t)
    while t < stop - 1e-9:
        step = _grid_step(t, h, stop)
        clog.set({"tlm.c": robot.get("tlm.wave")[0]})
        event, _, early, reached = clog.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        # the robot goes as far as the clog went, with the clog's wave of that stretch
        robot.set({"tlm.c": clog.get("tlm.wave")[0]})
        if reached > t:
            robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=reached - t)
        t = reached if early else t + step
        if event:
            events += 1
            clog.event()
        record(t)
    wall, peak, bt, rows = _finish(robot, clog, rows, t0)
    # the robot's wave in flight at each point carries what the robot put into it over the
    # step that ended there (a shorter step after it takes up less: the coupling's loss)
    lengths = np.diff(rows[:, 0], prepend=rows[0, 0] - h)
    e = line_energy([rows[:, 4]], zc, lengths)
    out = judge(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], peak, bt, h, e)
    out.update(wall_s=wall, events=events, points=len(rows))
    return out, rows


def intermediate_run(stop=10.0, h=0.01):
    """Plain coupling at the robot's internal steps, through its intermediate updates; the
    clog's breakthrough ends the robot's step early at its instant."""
    from .clog_coupling import judge, parameters
    p = parameters("plain")
    clog = Fmu3(CLOG3, "clog", event_mode=True)
    clog.start(p["clog"], stop)
    at = {"clog": 0.0, "event": None, "updates": 0, "error": None}
    robot = None

    def clog_to(t):
        """Steps the clog from its time to t (its inputs held); the time of a breakthrough
        it returned early at, or None."""
        if t <= at["clog"]:
            return None
        event, _, early, reached = clog.fmu.doStep(currentCommunicationPoint=at["clog"],
                                                   communicationStepSize=t - at["clog"])
        at["clog"] = reached if early else t
        if event:
            at["event"] = reached
            return reached
        return None

    def exchange():
        x, v = robot.get("tcp.x", "tcp_velocity.x")
        clog.set({"x_tip": x, "v_tip": v})
        robot.set({"F_tool.x": clog.get("F_contact.x")[0]})

    def on_update(_env, t, set_requested, get_allowed, finished, can_return_early, requested, when):
        try:
            at["updates"] += 1
            if not (get_allowed and finished):
                return
            e = clog_to(t)
            if e is not None and can_return_early:
                requested[0] = True
                when[0] = e
                return
            if set_requested:
                exchange()
        except Exception as ex:  # a callback cannot raise into the FMU: kept, raised after
            at["error"] = at["error"] or ex

    robot = Fmu3(ROBOT3, "robot", intermediate=on_update,
                 required=("tcp.x", "tcp_velocity.x", "F_tool.x", "energy.external"))
    robot.start(p["robot"], stop)
    rows, t, events = [], 0.0, 0
    t0 = _time.perf_counter()

    def record(t):
        f, work = clog.get("F_contact.x", "work")
        rows.append([t, f, -robot.get("energy.external")[0], work])
    exchange()
    record(t)
    while t < stop - 1e-9:
        step = _grid_step(t, h, stop)
        _, _, early, reached = robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=step)
        if at["error"] is not None:
            raise at["error"]
        t = reached if early else t + step
        clog_to(t)
        if at["event"] is not None:
            # the clog stopped at its breakthrough, and the robot with it
            events += 1
            clog.event()
            at["event"] = None
        exchange()
        record(t)
    wall, peak, bt, rows = _finish(robot, clog, rows, t0)
    out = judge(rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], peak, bt, h)
    out.update(wall_s=wall, events=events, points=len(rows), intermediate_updates=at["updates"])
    return out, rows
