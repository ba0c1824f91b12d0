"""A small reusable layer over fmpy for the LeachateRobot FMU: run one scenario with a
set of parameters, get the TCP error along the line, summarise it as Table 6 rows.

Copy this pattern for your own study: `run_case(start_values)` is a pure function of
its parameters (seeded studies stay reproducible), so it can run in a Dask worker.
"""
from __future__ import annotations

import pathlib
from dataclasses import dataclass, field

import numpy as np
from fmpy import read_model_description, simulate_fmu

ROOT = pathlib.Path(__file__).resolve().parents[1]
ROBOT_FMU = ROOT / "target" / "fmu" / "LeachateRobot.fmu"
CLOG_FMU = ROOT / "target" / "fmu" / "ClogContact.fmu"
LINE_START_X = 2.656  # B, m

ERROR_OUTPUTS = ["tcp_error.x", "tcp_error.y", "tcp_error.z", "tcp_ref.x"]


@dataclass
class CaseResult:
    label: str
    params: dict
    time: np.ndarray
    distance_mm: np.ndarray
    error_mm: np.ndarray  # shape (n, 3)
    extra: dict = field(default_factory=dict)

    @property
    def max_abs_mm(self) -> np.ndarray:
        return np.abs(self.error_mm).max(axis=0)


def run_case(start_values: dict, label: str = "", stop_time: float = 40.0,
             output_interval: float = 0.01, extra_outputs=(), fmu: pathlib.Path = ROBOT_FMU,
             input=None) -> CaseResult:
    """Simulates the paper scenario (or any other set-up) and returns the error curve."""
    outputs = ERROR_OUTPUTS + [o for o in extra_outputs if o not in ERROR_OUTPUTS]
    r = simulate_fmu(str(fmu), start_values=start_values, stop_time=stop_time,
                     output_interval=output_interval, output=outputs, input=input)
    err = np.column_stack([r["tcp_error.x"], r["tcp_error.y"], r["tcp_error.z"]]) * 1e3
    extra = {o: np.asarray(r[o]) for o in extra_outputs}
    return CaseResult(label or str(start_values), dict(start_values), np.asarray(r["time"]),
                      (np.asarray(r["tcp_ref.x"]) - LINE_START_X) * 1e3, err, extra)


def reduction(unc: np.ndarray, comp: np.ndarray) -> np.ndarray:
    """η = (e_unc − e_comp)/e_unc per axis, in %."""
    return 100.0 * (unc - comp) / unc


def interface_names(fmu: pathlib.Path = ROBOT_FMU) -> list[str]:
    return [v.name for v in read_model_description(str(fmu)).modelVariables]
