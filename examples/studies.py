"""Parameter studies on LeachateRobot.fmu: a runner that keeps one FMU instance per
process and re-runs it with new parameters, and a Dask driver that spreads cases over a
LocalCluster (default) or an existing scheduler (``scheduler="tcp://host:8786"``).

A case is a plain dict, so a study is a list of dicts and every result is reproducible
from its case alone::

    {"id": "stiffness+10", "params": {"comp.stiffness_scale": 1.1, "hydraulics": False},
     "events": [(10.0, {"F_tool.x": -200.0})], "record": ["tcp_error.x"], "stop": 40.0}

Copy this pattern for your own study: build the list of cases, call ``run_cases``.
"""
from __future__ import annotations

import os
import pathlib
import time as _time

from dataclasses import dataclass

import numpy as np
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave

ROOT = pathlib.Path(__file__).resolve().parents[1]
ROBOT_FMU = ROOT / "target" / "fmu" / "LeachateRobot.fmu"
CLOG_FMU = ROOT / "target" / "fmu" / "ClogContact.fmu"
OUT = ROOT / "target" / "studies"
LINE_START_X = 2.656  # B, m


@dataclass
class Curve:
    """The TCP error along the line of one simulate_fmu run (what make demo plots)."""
    label: str
    distance_mm: np.ndarray
    error_mm: np.ndarray  # (n, 3)

    @property
    def max_abs_mm(self) -> np.ndarray:
        return np.abs(self.error_mm).max(axis=0)


def simulate_curve(start_values: dict, label: str = "", stop_time: float = 40.0) -> Curve:
    """The paper scenario through fmpy's simulate_fmu (the reference host), as a Curve."""
    r = simulate_fmu(str(ROBOT_FMU), start_values=start_values, stop_time=stop_time, output_interval=0.01,
                     output=["tcp_error.x", "tcp_error.y", "tcp_error.z", "tcp_ref.x"])
    err = np.column_stack([r["tcp_error.x"], r["tcp_error.y"], r["tcp_error.z"]]) * 1e3
    return Curve(label or str(start_values), (np.asarray(r["tcp_ref.x"]) - LINE_START_X) * 1e3, err)


def reduction(unc: np.ndarray, comp: np.ndarray) -> np.ndarray:
    """η = (e_unc − e_comp)/e_unc per axis, in %."""
    return 100.0 * (unc - comp) / unc


class Runner:
    """One extracted FMU and one instance, reset and re-initialised for every case."""

    def __init__(self, fmu_path=ROBOT_FMU, name="study"):
        self.path = str(fmu_path)
        self.md = read_model_description(self.path)
        self.unzipdir = extract(self.path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=f"{name}-{os.getpid()}")
        self.fmu.instantiate()
        self.fresh = True

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, values: dict):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                self.fmu.setBoolean([v.valueReference], [bool(value)])
            else:
                self.fmu.setString([v.valueReference], [str(value)])

    def get(self, names):
        return self.fmu.getReal([self.vr(n) for n in names])

    def start(self, params: dict, stop: float):
        if not self.fresh:
            self.fmu.reset()
        self.fresh = False
        self.set(params)
        self.fmu.setupExperiment(startTime=0.0, stopTime=stop)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def run(self, case: dict) -> dict:
        stop = float(case.get("stop", 40.0))
        h = float(case.get("step", 0.01))
        events = sorted(case.get("events", []), key=lambda e: e[0])
        record = list(case.get("record", []))
        t0 = _time.perf_counter()
        self.start(case.get("params", {}), stop)
        n = int(round(stop / h))
        rec = np.empty((n + 1, len(record))) if record else None
        if record:
            rec[0] = self.get(record)
        ev = 0
        for k in range(n):
            t = k * h
            while ev < len(events) and events[ev][0] <= t + 1e-9:
                self.set(events[ev][1])
                ev += 1
            self.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            if record:
                rec[k + 1] = self.get(record)
        emax = np.array(self.get(["tcp_error_max.x", "tcp_error_max.y", "tcp_error_max.z"])) * 1e3
        out = {"id": case.get("id", ""), "max_mm": emax.tolist(), "wall_s": _time.perf_counter() - t0}
        if record:
            out["time"] = np.linspace(0.0, n * h, n + 1)
            out["record"] = {name: rec[:, i] for i, name in enumerate(record)}
        return out


_RUNNER = None


def run_case(case: dict) -> dict:
    """Runs one case in this process's Runner (what a Dask worker calls)."""
    global _RUNNER
    if _RUNNER is None:
        _RUNNER = Runner(case.get("fmu", ROBOT_FMU))
    return _RUNNER.run(case)


def run_cases(cases: list[dict], workers: int = 2, scheduler: str | None = None,
              progress: bool = True) -> list[dict]:
    """Runs every case on Dask and returns the results in the order of ``cases``.

    ``scheduler=None`` starts a LocalCluster of ``workers`` single-threaded processes on
    this machine (loopback only); a ``tcp://host:port`` address uses an existing cluster,
    whose workers must see the same FMU path.
    """
    from dask.distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, host="127.0.0.1")
        client = Client(cluster)
    else:
        client = Client(scheduler)
    try:
        futures = client.map(run_case, cases, pure=False)
        index = {f.key: i for i, f in enumerate(futures)}
        results = [None] * len(cases)
        bar = None
        if progress:
            from tqdm import tqdm
            bar = tqdm(total=len(cases), unit="run", leave=False)
        for f in as_completed(futures):
            results[index[f.key]] = f.result()
            if bar:
                bar.update(1)
        if bar:
            bar.close()
        return results
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def write_csv(path: pathlib.Path, header: list[str], rows: list[list]):
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{x:.6g}" if isinstance(x, float) else str(x) for x in r) + "\n")


def common_args(parser):
    parser.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    parser.add_argument("--scheduler", default=None, help="address of an existing Dask scheduler, e.g. tcp://10.0.0.5:8786")
    parser.add_argument("--no-progress", action="store_true")
    parser.add_argument("--out", default=str(OUT), help="output folder (default target/studies)")
    return parser
