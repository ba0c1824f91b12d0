"""One FMU instance, re-run case after case (``fmi2Reset`` between cases).

A case is a plain dict, so a study is a list of dicts and every result is reproducible from
its case alone::

    {"id": "stiffness+10", "params": {"comp.stiffness_scale": 1.1, "hydraulics": False},
     "events": [(10.0, {"F_tool.x": -200.0})],      # inputs set before the step at t
     "stop": 40.0, "step": 0.01,                     # defaults (see below for "step")
     "record": ["tcp_error.x", "tcp_error.z"],       # sampled at every communication point
     "windows": {"after": [10.0, 38.0]},             # from ≤ t < to (default: the whole run)
     "stats": ["max_abs", "q95_abs"],                # per window and recorded signal
     "trace": 10}                                    # keep every 10th sample (0: no trace)

Statistics: ``max``, ``min``, ``mean``, ``rms``, ``max_abs``, ``qNN`` (the NN-th percentile)
and ``qNN_abs`` (of |x|). They are computed where the case runs, so a worker returns a few
numbers instead of 4000 rows. With ``record`` and no ``stats`` the whole trace comes back.

Every result carries ``max_mm`` (the FMU's running maximum of |tcp_error| per axis, mm),
``comm_steps`` (doSteps taken), ``wall_s`` and ``status``. The FMU takes that maximum every ``tcp_error.sample_period`` (10 ms)
from its own dense output whatever the communication step, so a case that records nothing and
names no ``step`` is run in communication steps of up to ``LONG_STEP`` seconds, cut at its event
times: a few doSteps instead of 4000, the same maximum (within 0.1 µm of the 10 ms run, for events
on the 10 ms grid: long steps set an event's inputs at its exact time, 0.01 s steps at the first
communication point at or after it). With ``record``, or an FMU that samples less often than every
10 ms (``tcp_error.sample_period`` absent, 0, or set longer by the case), the step is 0.01 s unless
the case names one. A case whose FMU call fails returns
``status: "error"`` and ``error`` (the call, its status and the FMU's own log messages)
instead of raising, and the next case gets a fresh instance.
"""
from __future__ import annotations

import ctypes
import itertools
import os
import sys
import time as _time
import types
import weakref

import numpy as np
import fmpy.fmi2 as fmi2  # by module: its ctypes types cannot be pickled by value with the runner
from fmpy import extract, read_model_description

from .fmus import ROBOT_FMU

STATUS = ["OK", "Warning", "Discard", "Error", "Fatal", "Pending"]
MAX_LOG = 20  # FMU messages kept per case (the last ones)
LONG_STEP = 1.0  # s: the communication step of a case that records nothing (see above)


class CaseError(Exception):
    """An FMU call of a case failed; the message says which and what the FMU logged."""


def _stat(name: str, x: np.ndarray) -> float:
    if x.size == 0:
        return float("nan")
    if name == "max":
        return float(x.max())
    if name == "min":
        return float(x.min())
    if name == "mean":
        return float(x.mean())
    if name == "rms":
        return float(np.sqrt(np.mean(x * x)))
    if name == "max_abs":
        return float(np.abs(x).max())
    if name.startswith("q"):
        body, absolute = (name[1:-4], True) if name.endswith("_abs") else (name[1:], False)
        try:
            q = float(body)
        except ValueError:
            q = -1.0
        if 0.0 <= q <= 100.0:
            return float(np.percentile(np.abs(x) if absolute else x, q))
    raise ValueError(f"unknown statistic '{name}' (max, min, mean, rms, max_abs, qNN, qNN_abs)")


def reduce_trace(time: np.ndarray, rec: np.ndarray, names: list[str], case: dict) -> dict:
    """What a case asked for from its recorded signals: statistics per window, a trace."""
    out = {}
    stats = list(case.get("stats", []))
    if stats:
        stop = float(time[-1]) if len(time) else 0.0
        windows = case.get("windows") or {"all": [0.0, stop + 1.0]}
        out["stats"] = {}
        for label, (t0, t1) in windows.items():
            sel = (time >= t0) & (time < t1)
            out["stats"][label] = {n: {s: _stat(s, rec[sel, i]) for s in stats} for i, n in enumerate(names)}
    every = int(case.get("trace", 0 if stats else 1))
    if every > 0:
        out["trace"] = {"time": time[::every].copy(), **{n: rec[::every, i].copy() for i, n in enumerate(names)}}
    return out


def _log_hub():
    """The process's one FMU logger and the Runners it serves, kept in sys.modules.

    fmpy's logger proxy (which formats the FMU's printf-style messages) keeps ONE logger per
    process, the last one registered, and calls it for every FMU that logs through the proxy,
    fmpy's own default callbacks included. A logger per Runner would leave the proxy calling a
    freed callback once its Runner is gone (a segmentation fault in the next FMU that logs), so
    there is one logger for the process, never freed, which hands each message to the Runner
    whose instance sent it and prints the others as fmpy does. Created where it is first used
    (this module travels to Dask workers by value, and neither a ctypes callback nor a weak
    dictionary can be pickled)."""
    name = "_leachate_studies_logger"
    hub = sys.modules.get(name)
    if hub is None:
        fresh = types.ModuleType(name)
        fresh.runners = weakref.WeakValueDictionary()
        fresh.count = itertools.count()

        def dispatch(env, instance, status, category, message):
            runner = fresh.runners.get(instance.decode("utf-8", "replace") if instance else "")
            if runner is not None:
                runner._logger(status, category, message)
            else:
                fmi2.printLogMessage(env, instance, status, category, message)

        fresh.logger = fmi2.fmi2CallbackLoggerTYPE(dispatch)
        hub = sys.modules.setdefault(name, fresh)
    return hub


def set_values(fmu, variables: dict, values: dict):
    """Sets `values` (name → value) on an fmpy FMI 2.0 instance (FMU2Slave or FMU2Model) by the
    type each variable has in `variables` (name → fmpy ScalarVariable)."""
    for name, value in values.items():
        if name not in variables:
            raise CaseError(f"the FMU has no variable '{name}'")
        v = variables[name]
        if v.type == "Real":
            fmu.setReal([v.valueReference], [float(value)])
        elif v.type == "Integer":
            fmu.setInteger([v.valueReference], [int(value)])
        elif v.type == "Boolean":
            fmu.setBoolean([v.valueReference], [bool(value)])
        else:
            fmu.setString([v.valueReference], [str(value)])


class Runner:
    """One extracted FMU and one instance, reset and re-initialised for every case.

    ``unzipdir`` reuses an FMU already extracted there (what a Dask worker does with its
    cached copy); otherwise ``fmu_path`` is extracted to a temporary folder.
    """

    def __init__(self, fmu_path=ROBOT_FMU, name="study", unzipdir=None):
        self.path = str(fmu_path) if unzipdir is None else os.path.join(unzipdir, "modelDescription.xml")
        self.md = read_model_description(self.path)
        self.unzipdir = unzipdir or extract(str(fmu_path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        hub = _log_hub()
        self.name = f"{name}-{os.getpid()}-{next(hub.count)}"  # unique: the logger finds the Runner by it
        hub.runners[self.name] = self
        self.log: list[str] = []
        self._grid = (0, 0.0, [])
        self._instantiate()

    # -- instance life cycle -------------------------------------------------------------

    def _logger(self, status, category, message):
        text = message.decode("utf-8", "replace") if message else ""
        cat = category.decode("utf-8", "replace") if category else ""
        self.log.append(f"[{STATUS[status] if 0 <= status < len(STATUS) else status}] {cat}: {text}")
        del self.log[:-MAX_LOG]

    def _instantiate(self):
        from fmpy import calloc, free
        cb = fmi2.fmi2CallbackFunctions()
        cb.logger = _log_hub().logger
        cb.allocateMemory = fmi2.fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2.fmi2CallbackFreeMemoryTYPE(free)
        try:  # fmpy's C proxy formats the FMU's printf-style messages before they reach Python
            from fmpy.logging import addLoggerProxy
            addLoggerProxy(ctypes.byref(cb))
        except Exception:  # pragma: no cover - the proxy ships with fmpy's binary wheels
            pass
        self._callbacks = cb  # kept alive as long as the instance
        self.fmu = fmi2.FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=self.name)
        self.fmu.instantiate(callbacks=cb)
        dll = self.fmu.dll
        # Raw entry points for the stepping loop: fmpy's wrappers cost a few µs a call, which
        # is as much as the robot's own step; ctypes values built once cost least.
        self._do_step = dll.fmi2DoStep
        self._do_step.restype = ctypes.c_int
        self._get_real = dll.fmi2GetReal
        self._get_real.restype = ctypes.c_int
        self._component = ctypes.c_void_p(self.fmu.component)
        self.fresh = True

    def renew(self):
        """A fresh instance (after a failed case: whatever state the old one was left in)."""
        try:
            self.fmu.freeInstance()
        except Exception:
            pass
        self._instantiate()

    def close(self):
        self.fmu.freeInstance()

    # -- variables -----------------------------------------------------------------------

    def vr(self, name):
        try:
            return self.vars[name].valueReference
        except KeyError:
            raise CaseError(f"the FMU has no variable '{name}'") from None

    def set(self, values: dict):
        set_values(self.fmu, self.vars, values)

    def get(self, names):
        return self.fmu.getReal([self.vr(n) for n in names])

    def start(self, params: dict, stop: float):
        if not self.fresh:
            self.fmu.reset()
        self.fresh = False
        self.log.clear()
        self.set(params)
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    # -- one case ------------------------------------------------------------------------

    def _times(self, n: int, h: float):
        if self._grid[:2] != (n, h):
            self._grid = (n, h, [ctypes.c_double(k * h) for k in range(n)])
        return self._grid[2]

    def _failed(self, what: str, status: int) -> CaseError:
        log = "; ".join(self.log) or "nothing logged"
        return CaseError(f"{what} returned fmi2{STATUS[status] if 0 <= status < len(STATUS) else status} "
                         f"(FMU log: {log})")

    def _sample_period(self, case: dict) -> float:
        """The FMU's error sample period for this case (0 when it has none): long steps keep
        the 10 ms maximum only when the FMU samples at least that often."""
        v = self.vars.get("tcp_error.sample_period")
        if v is None:
            return 0.0
        return float(case.get("params", {}).get("tcp_error.sample_period", v.start))

    def run(self, case: dict) -> dict:
        """Runs one case; raises CaseError (or fmpy's exception) when an FMU call fails."""
        stop = float(case.get("stop", 40.0))
        record = list(case.get("record", []))
        long = "step" not in case and not record and 0.0 < self._sample_period(case) <= 0.01 + 1e-12
        h = LONG_STEP if long else float(case.get("step", 0.01))
        if not (h > 0.0 and stop > 0.0 and np.isfinite(stop / h)):
            raise CaseError(f"stop {stop} s and step {h} s must be positive")
        events = sorted(case.get("events", []), key=lambda e: e[0])
        t0 = _time.perf_counter()
        self.start(case.get("params", {}), stop)
        if long:
            steps = self._run_long(events, stop)
            return self._result(case, record, None, steps, 0.0, t0)
        n = int(round(stop / h))
        times = self._times(n, h)
        hc = ctypes.c_double(h)
        one = ctypes.c_int(1)
        comp = self._component
        step = self._do_step
        # the steps before which each event's inputs are set: those at or after its time
        at = [(int(np.ceil(t / h - 1e-9)), values) for t, values in events]
        rec = None
        if record:
            m = len(record)
            vrs = (ctypes.c_uint * m)(*[self.vr(r) for r in record])
            buf = (ctypes.c_double * m)()
            view = np.ctypeslib.as_array(buf)
            rec = np.empty((n + 1, m))
            get, mc = self._get_real, ctypes.c_size_t(m)
            s = get(comp, vrs, mc, buf)
            if s > 1:
                raise self._failed("fmi2GetReal", s)
            rec[0] = view
        k, e = 0, 0
        while k < n:
            while e < len(at) and at[e][0] <= k:
                self.set(at[e][1])
                e += 1
            end = at[e][0] if e < len(at) else n
            end = min(end, n)
            # two copies of the loop, so that the common case (nothing recorded) tests nothing
            # but the step's status: this loop is most of a study's Python time
            if rec is None:
                for j in range(k, end):
                    s = step(comp, times[j], hc, one)
                    if s > 1:
                        raise self._failed(f"fmi2DoStep at t = {j * h:g} s", s)
            else:
                for j in range(k, end):
                    s = step(comp, times[j], hc, one)
                    if s > 1:
                        raise self._failed(f"fmi2DoStep at t = {j * h:g} s", s)
                    s = get(comp, vrs, mc, buf)
                    if s > 1:
                        raise self._failed(f"fmi2GetReal at t = {(j + 1) * h:g} s", s)
                    rec[j + 1] = view
            k = end  # > k: the events at k are set
        return self._result(case, record, rec, n, h, t0)

    def _run_long(self, events, stop):
        """Steps of at most LONG_STEP, cut at the event times (each event's inputs set before
        the step that starts at its time)."""
        cuts = sorted({0.0, stop, *(float(t) for t, _ in events if 0.0 < t < stop)})
        comp, step, one = self._component, self._do_step, ctypes.c_int(1)
        e, taken = 0, 0
        for a, b in zip(cuts[:-1], cuts[1:]):
            while e < len(events) and events[e][0] <= a + 1e-9:
                self.set(events[e][1])
                e += 1
            n = max(1, int(np.ceil((b - a) / LONG_STEP - 1e-9)))
            h = (b - a) / n
            for j in range(n):
                t = a + j * h
                s = step(comp, ctypes.c_double(t), ctypes.c_double(h), one)
                if s > 1:
                    raise self._failed(f"fmi2DoStep at t = {t:g} s (step {h:g} s)", s)
                taken += 1
        return taken

    def _result(self, case, record, rec, n, h, t0):
        """The case's result after n communication steps (of h, when recorded)."""
        emax = np.array(self.get(["tcp_error_max.x", "tcp_error_max.y", "tcp_error_max.z"])) * 1e3 \
            if "tcp_error_max.x" in self.vars else np.full(3, np.nan)
        out = {"id": case.get("id", ""), "status": "ok", "max_mm": emax.tolist(), "comm_steps": n}
        if "solver.total_steps" in self.vars:
            out["solver_steps"] = int(self.fmu.getInteger([self.vr("solver.total_steps")])[0])
        if record:
            out.update(reduce_trace(np.arange(n + 1) * h, rec, record, case))
        out["wall_s"] = _time.perf_counter() - t0
        return out

    def run_safe(self, case: dict) -> dict:
        """``run``, with a failure recorded in the result instead of raised."""
        t0 = _time.perf_counter()
        try:
            return self.run(case)
        except Exception as exc:  # one bad case must not stop a study
            message = str(exc)
            if not isinstance(exc, CaseError) and self.log:
                message += f" (FMU log: {'; '.join(self.log)})"
            self.renew()
            return {"id": case.get("id", ""), "status": "error", "error": f"{type(exc).__name__}: {message}",
                    "max_mm": None, "wall_s": _time.perf_counter() - t0}
