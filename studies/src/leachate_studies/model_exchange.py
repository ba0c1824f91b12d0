"""LeachateRobot in Model Exchange, integrated by fmpy's CVODE (BDF, its own difference
Jacobian), against the same FMU in Co-Simulation (the FMU's own ROS34PW2): a cross-check
of the integrator that shares none of its code. Input steps are given to fmpy as input
signals with a repeated time (fmpy treats them as input events and restarts CVODE there).
"""
from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np

from .fmus import ROBOT_FMU

ERRORS = ["tcp_error.x", "tcp_error.y", "tcp_error.z"]

# (duration s, [(time s, input, value)]): the accuracy scenarios of leachate_robot::scenarios
TRANSIENTS = {
    "force_step": (20.0, [(10.0, "F_tool.x", 200.0)]),
    "force_pulse": (15.0, [(10.0, "F_tool.x", 200.0), (10.5, "F_tool.x", 0.0)]),
    "supply_drop": (15.0, [(10.0, "p_supply", 5e6)]),
    "temperature_step": (15.0, [(10.0, "temperature", 333.15)]),
}

# the inputs' start values, the levels the steps start from
INPUT_START = {"F_tool.x": 0.0, "p_supply": 21e6, "temperature": 293.15}


@dataclass
class Run:
    time: np.ndarray
    error: np.ndarray  # (n, 3) m
    wall: float
    cvode: dict  # CVODE's own counters (ME), summed over its restarts at events


def input_signals(events, stop):
    """fmpy input signals for piecewise-constant steps: a repeated time is a step."""
    if not events:
        return None
    names = sorted({e[1] for e in events})
    level = {n: INPUT_START[n] for n in names}
    rows = [(0.0, *[level[n] for n in names])]
    for t, n, x in events:
        rows.append((t, *[level[m] for m in names]))
        level[n] = x
        rows.append((t, *[level[m] for m in names]))
    rows.append((stop, *[level[m] for m in names]))
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    return np.array(rows, dtype=dtype)


_CVODE_COUNTERS = [("steps", "CVodeGetNumSteps"), ("rhs", "CVodeGetNumRhsEvals"),
                   ("error_test_fails", "CVodeGetNumErrTestFails"),
                   ("linear_setups", "CVodeGetNumLinSolvSetups"),
                   ("jacobians", "CVodeGetNumJacEvals"),
                   ("jacobian_rhs", "CVodeGetNumLinRhsEvals"),
                   ("nonlinear_fails", "CVodeGetNumNonlinSolvConvFails")]


class _StatsRecorder:
    """Wraps fmpy's CVodeSolver so that its counters are read before each restart (which
    zeroes them) and before CVODE is freed: fmpy does not report them."""

    def __init__(self):
        self.totals = {k: 0 for k, _ in _CVODE_COUNTERS}

    def __enter__(self):
        import fmpy.sundials as sundials
        from ctypes import byref, c_long, c_void_p
        from fmpy.sundials.libraries import sundials_cvode
        from ctypes import POINTER, c_int
        base = sundials.CVodeSolver
        totals = self.totals
        for _, fn in _CVODE_COUNTERS:
            f = getattr(sundials_cvode, fn)
            f.argtypes, f.restype = [c_void_p, POINTER(c_long)], c_int

        def add(mem):
            for key, fn in _CVODE_COUNTERS:
                n = c_long(0)
                if getattr(sundials_cvode, fn)(mem, byref(n)) == 0:
                    totals[key] += n.value

        class Counted(base):
            def reset(self, time):
                add(self.cvode_mem)
                super().reset(time)

            def __del__(self):
                add(self.cvode_mem)
                super().__del__()

        self._base, sundials.CVodeSolver = base, Counted
        return self

    def __exit__(self, *exc):
        import gc

        import fmpy.sundials as sundials
        gc.collect()
        sundials.CVodeSolver = self._base


def run(fmi_type: str, start_values: dict | None = None, events=(), stop: float = 40.0,
        rtol: float = 1e-10, fmu=ROBOT_FMU) -> Run:
    """One run through fmpy's simulate_fmu, outputs every 10 ms; rtol is CVODE's relative
    tolerance in ME and the FMU's (fmi2SetupExperiment) in CS."""
    from fmpy import simulate_fmu
    me = fmi_type == "ModelExchange"
    with _StatsRecorder() as stats:
        t0 = time.perf_counter()
        r = simulate_fmu(str(fmu), fmi_type=fmi_type, start_values=dict(start_values or {}),
                         stop_time=stop, output_interval=0.01, relative_tolerance=rtol,
                         input=input_signals(list(events), stop), output=ERRORS,
                         record_events=False)
        wall = time.perf_counter() - t0
    err = np.column_stack([r[n] for n in ERRORS])
    return Run(np.asarray(r["time"]), err, wall, stats.totals if me else {})


def compare(a: Run, b: Run) -> float:
    """max |a − b| over the common output points and axes (m)."""
    n = min(len(a.time), len(b.time))
    assert np.allclose(a.time[:n], b.time[:n], atol=1e-9, rtol=0), "different output grids"
    return float(np.abs(a.error[:n] - b.error[:n]).max())
