"""What the studies share: command-line options, CSV output, the paper's curves."""
from __future__ import annotations

import pathlib
from dataclasses import dataclass

import numpy as np

from .fmus import OUT, ROBOT_FMU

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


def simulate_curve(start_values: dict, label: str = "", stop_time: float = 40.0, fmu=ROBOT_FMU) -> Curve:
    """The paper scenario through fmpy's simulate_fmu (the reference host), as a Curve."""
    from fmpy import simulate_fmu
    r = simulate_fmu(str(fmu), start_values=start_values, stop_time=stop_time, output_interval=0.01,
                     output=["tcp_error.x", "tcp_error.y", "tcp_error.z", "tcp_ref.x"])
    err = np.column_stack([r["tcp_error.x"], r["tcp_error.y"], r["tcp_error.z"]]) * 1e3
    return Curve(label or str(start_values), (np.asarray(r["tcp_ref.x"]) - LINE_START_X) * 1e3, err)


def reduction(unc: np.ndarray, comp: np.ndarray) -> np.ndarray:
    """η = (e_unc − e_comp)/e_unc per axis, in %."""
    return 100.0 * (unc - comp) / unc


def write_csv(path: pathlib.Path, header: list[str], rows: list[list]):
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join(f"{x:.6g}" if isinstance(x, float) else str(x) for x in r) + "\n")


def common_args(parser):
    parser.add_argument("--workers", type=int, default=2,
                        help="LocalCluster worker processes (default 2; 0: run in this process)")
    parser.add_argument("--scheduler", default=None,
                        help="an existing Dask scheduler: tcp://host:8786 or a scheduler file")
    parser.add_argument("--fmu", default=str(ROBOT_FMU), help=f"the robot FMU (default {ROBOT_FMU})")
    parser.add_argument("--batch", type=int, default=None, help="cases per Dask task (default: about 4 tasks a worker, at most 25 cases)")
    parser.add_argument("--step", type=float, default=None,
                        help="communication step of every case that names none (s; default: 0.01 s for cases that "
                             "record signals, steps of up to 1 s for those that need only the FMU's running maximum)")
    parser.add_argument("--resume", action="store_true",
                        help="keep the cases already in the results file and compute only the missing ones")
    parser.add_argument("--no-progress", action="store_true")
    parser.add_argument("--out", default=str(OUT), help=f"output folder (default {OUT})")
    return parser


def run_study(name: str, cases: list[dict], a) -> list[dict]:
    """run_cases with a study's command-line options; results in <out>/<name>.jsonl."""
    from .cluster import describe_run, run_cases
    if a.step is not None:
        cases = [c if "step" in c else {**c, "step": a.step} for c in cases]
    res = run_cases(cases, workers=a.workers, scheduler=a.scheduler, progress=not a.no_progress, fmu=a.fmu,
                    results=pathlib.Path(a.out) / f"{name}.jsonl", resume=a.resume, batch_size=a.batch)
    global FAILED
    print(f"{name}: {describe_run(res)}")
    for r in res:
        if r["status"] != "ok":
            print(f"  case {r['id']} failed: {r['error']}")
    FAILED += res.stats["failed"]
    return res


FAILED = 0  # failed cases of the studies run in this process (leachate-studies exits 1 if any)
