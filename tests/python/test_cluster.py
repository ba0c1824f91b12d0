"""The studies on a Dask cluster started by hand, as on a real cluster: a `dask scheduler` and
two `dask worker` processes in a Python environment of their own that has fmpy and dask (the
versions requirements.txt pins) and nothing of this repository: no study package, no
PYTHONPATH, run from a folder outside the checkout with their own temporary folder, so the
code and the FMU can reach them only through the study's tasks."""
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from leachate_studies import montecarlo, run_cases, table7
from leachate_studies.cluster import FmuPackage
from leachate_studies.fmus import ROOT, ROBOT_FMU

PY = sys.executable
STUDIES = os.path.join(os.path.dirname(PY), "leachate-studies")
WORKER_PACKAGES = ("fmpy", "numpy", "dask", "distributed", "cloudpickle")


def worker_python(tmp):
    """A fresh virtual environment outside the checkout with only what a worker needs."""
    pins = {}
    for line in (ROOT / "requirements.txt").read_text().splitlines():
        name, _, version = line.partition("==")
        if name.strip().lower() in WORKER_PACKAGES:
            pins[name.strip().lower()] = f"{name.strip()}=={version.strip()}"
    assert set(pins) == set(WORKER_PACKAGES), pins
    venv = tmp / "worker-venv"
    base = getattr(sys, "_base_executable", PY)  # the same interpreter version as this process
    subprocess.run([base, "-m", "venv", str(venv)], check=True, cwd=tmp)
    py = venv / "bin" / "python"
    subprocess.run([str(py), "-m", "pip", "install", "-q", "--disable-pip-version-check", *pins.values()],
                   check=True, cwd=tmp, timeout=600)
    return str(py)


def bare_env(tmp):
    env = {k: v for k, v in os.environ.items() if not k.startswith(("PYTHON", "DASK_", "VIRTUAL_ENV"))}
    env["TMPDIR"] = str(tmp / "worker-tmp")
    env["OPENBLAS_NUM_THREADS"] = "1"
    (tmp / "worker-tmp").mkdir(exist_ok=True)
    return env


class BareCluster:
    def __init__(self, tmp):
        self.tmp = tmp
        self.python = worker_python(tmp)
        self.env = bare_env(tmp)
        self.scheduler_file = str(tmp / "scheduler.json")
        self.procs = {}
        self.logs = {}
        self._start("scheduler", ["-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                                  "--no-dashboard", "--scheduler-file", self.scheduler_file])
        deadline = time.time() + 60
        while not os.path.exists(self.scheduler_file) and time.time() < deadline:
            time.sleep(0.1)
        for name in ("w1", "w2"):
            self._start(name, ["-m", "distributed.cli.dask_worker", "--scheduler-file", self.scheduler_file,
                               "--nworkers", "1", "--nthreads", "1", "--no-dashboard", "--name", name,
                               "--local-directory", str(tmp / name)])
        from dask.distributed import Client
        with Client(scheduler_file=self.scheduler_file, timeout=60) as c:
            c.wait_for_workers(2, timeout=120)

    def _start(self, name, args):
        self.logs[name] = open(self.tmp / f"{name}.log", "w")
        self.procs[name] = subprocess.Popen([self.python, *args], cwd=self.tmp, env=self.env, stdout=self.logs[name],
                                            stderr=subprocess.STDOUT, start_new_session=True)

    def worker_pid(self, name):
        from dask.distributed import Client
        with Client(scheduler_file=self.scheduler_file, timeout=60) as c:
            addr = next(a for a, w in c.scheduler_info(n_workers=-1)["workers"].items() if w.get("name") == name)
            return c.run(os.getpid, workers=[addr])[addr]

    def kill(self, name):
        os.killpg(self.procs[name].pid, signal.SIGKILL)
        self.procs[name].wait(timeout=30)

    def close(self):
        for p in self.procs.values():
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
                p.wait(timeout=30)
        for f in self.logs.values():
            f.close()


@pytest.fixture(scope="module")
def bare(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("bare-cluster")
    assert not str(tmp).startswith(str(ROOT))
    c = BareCluster(tmp)
    yield c
    c.close()


def studies_cli(args, cwd, **kw):
    return subprocess.run([STUDIES, *args, "--no-progress"], cwd=cwd, capture_output=True, text=True,
                          timeout=600, **kw)


def test_the_workers_cannot_import_the_study_code(bare):
    probe = "import fmpy, dask, distributed, numpy\ntry:\n import leachate_studies\nexcept ImportError:\n print('bare')"
    out = subprocess.run([bare.python, "-c", probe], cwd=bare.tmp, env=bare.env, capture_output=True, text=True)
    assert out.stdout.strip() == "bare", out.stderr
    assert "PYTHONPATH" not in bare.env and not bare.python.startswith(str(ROOT))


def test_table7_grid_on_bare_workers(bare):
    out = studies_cli(["table7", "--scheduler", bare.scheduler_file, "--actuators", "ideal",
                       "--out", str(bare.tmp / "t7")], cwd=bare.tmp)
    assert out.returncode == 0, out.stdout + out.stderr
    lines = (bare.tmp / "t7" / "sensitivity.csv").read_text().splitlines()[1:]
    assert len(lines) == 19
    z = {(c, int(lvl)): float(e) for c, lvl, _, _, _, e in (ln.split(",") for ln in lines)}
    assert z[("nominal", 0)] < 0.001
    for cat in ("stiffness", "mass", "geometry"):
        for sign in (-1, 1):
            a, b, c = (z[(cat, sign * lvl)] for lvl in (5, 10, 20))
            assert z[("nominal", 0)] < a < b < c, (cat, sign, a, b, c)
    # ±10 % stiffness: the paper's 0.16–0.17 mm in Z
    assert 0.14 < z[("stiffness", 10)] < 0.2 and 0.14 < z[("stiffness", -10)] < 0.2
    # the FMU reached the workers as bytes, unpacked under their own temporary folder
    key = FmuPackage(ROBOT_FMU).key
    assert (bare.tmp / "worker-tmp" / "leachate-studies" / key / "modelDescription.xml").exists()
    records = [json.loads(ln) for ln in (bare.tmp / "t7" / "table7.jsonl").read_text().splitlines()]
    assert sorted(r["id"] for r in records) == sorted(c["id"] for c in table7.cases(("ideal",)))
    assert all(r["fmu"] == key and r["status"] == "ok" for r in records)


def test_a_failing_case_is_recorded_and_the_study_goes_on(bare, tmp_path):
    good = montecarlo.cases(n=3, seed=5)
    bad = [
        {"id": "out-of-range", "params": {"comp.stiffness_scale": -1.0}},
        {"id": "nan-supply", "params": {"hydraulics": True}, "stop": 2.0,
         "events": [(1.0, {"p_supply": float("nan")})]},
        {"id": "typo", "params": {"comp.stifness_scale": 1.0}},
    ]
    cases = [good[0], bad[0], good[1], bad[1], bad[2], good[2]]
    res = run_cases(cases, scheduler=bare.scheduler_file, progress=False, results=tmp_path / "r.jsonl",
                    batch_size=len(cases))  # one batch: the good cases after a failure still run
    status = {r["id"]: r["status"] for r in res}
    assert status == {"mc0": "ok", "mc1": "ok", "mc2": "ok", "out-of-range": "error", "nan-supply": "error",
                      "typo": "error"}
    err = {r["id"]: r["error"] for r in res if r["status"] == "error"}
    # the FMU's own explanation is in the record
    assert "comp.stiffness_scale" in err["out-of-range"] and "-1" in err["out-of-range"], err
    assert "fmi2SetReal" in err["nan-supply"] and "'p_supply' = NaN is not finite" in err["nan-supply"], err
    assert "comp.stifness_scale" in err["typo"], err
    # the good cases are what they are alone, in this process
    alone = run_cases(good, workers=0, progress=False)
    assert [r["max_mm"] for r in res if r["status"] == "ok"] == [r["max_mm"] for r in alone]
    stored = [json.loads(ln) for ln in (tmp_path / "r.jsonl").read_text().splitlines()]
    assert {r["id"]: r["status"] for r in stored} == status
    assert res.stats["failed"] == 3


def test_resume_computes_only_the_missing_cases(bare, tmp_path):
    cases = montecarlo.cases(n=30, seed=11)
    path = tmp_path / "mc.jsonl"
    first = run_cases(cases, scheduler=bare.scheduler_file, progress=False, results=path, batch_size=4)
    assert first.stats["computed"] == 30 and first.stats["failed"] == 0
    # a study stopped after 12 results, in the middle of writing the 13th
    lines = path.read_text().splitlines(keepends=True)
    path.write_text("".join(lines[:12]) + lines[12][:40])
    again = run_cases(cases, scheduler=bare.scheduler_file, progress=False, results=path, resume=True)
    assert (again.stats["resumed"], again.stats["computed"]) == (12, 18)
    assert [r["max_mm"] for r in again] == [r["max_mm"] for r in first]
    stored = [json.loads(ln) for ln in path.read_text().splitlines()]
    assert sorted(r["id"] for r in stored) == sorted(c["id"] for c in cases)
    # nothing left to do: nothing computed
    done = run_cases(cases, scheduler=bare.scheduler_file, progress=False, results=path, resume=True)
    assert done.stats["computed"] == 0 and [r["max_mm"] for r in done] == [r["max_mm"] for r in first]
    # another study's file is refused, not mixed in
    with pytest.raises(ValueError, match="other settings"):
        run_cases(montecarlo.cases(n=30, seed=12), scheduler=bare.scheduler_file, progress=False,
                  results=path, resume=True)
    # and so is one written with another FMU
    other = tmp_path / "other.jsonl"
    other.write_text(path.read_text().replace(first[0]["fmu"], "another-fmu"))
    with pytest.raises(ValueError, match="another FMU"):
        run_cases(cases, workers=0, progress=False, results=other, resume=True)
    # cases lost with a whole batch (a worker gone for good) are run again by a resume
    lines = path.read_text().splitlines()
    lost = json.loads(lines[3])
    lost.update(status="error", max_mm=None, batch_failed=True, error="the batch failed: KilledWorker")
    lines[3] = json.dumps(lost)
    path.write_text("\n".join(lines) + "\n")
    again = run_cases(cases, workers=0, progress=False, results=path, resume=True)
    assert (again.stats["resumed"], again.stats["computed"]) == (29, 1)
    assert [r["max_mm"] for r in again] == [r["max_mm"] for r in first]
    # without --resume the old file is kept aside, not emptied
    run_cases(cases[:2], workers=0, progress=False, results=path)
    assert len(path.read_text().splitlines()) == 2
    assert len((tmp_path / "mc.jsonl.previous").read_text().splitlines()) == 30


def test_a_worker_with_two_threads_gives_each_its_own_instance():
    """Two threads of one worker run two batches at once: each needs its own FMU instance (one
    instance shared by both would interleave their FMI calls)."""
    from dask.distributed import LocalCluster
    cases = montecarlo.cases(n=12, seed=21)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=True, dashboard_address=None,
                      host="127.0.0.1") as c:
        res = run_cases(cases, scheduler=c.scheduler_address, progress=False, batch_size=2)
    alone = run_cases(cases, workers=0, progress=False)
    assert res.stats["workers"] == 2 and res.stats["failed"] == 0
    assert [r["max_mm"] for r in res] == [r["max_mm"] for r in alone]


def test_threads_of_one_worker_read_model_descriptions_one_at_a_time():
    """Threads of one worker that build runners at once must not read model descriptions at
    once: fmpy's reader builds an lxml XMLSchema, which is not thread-safe (in CI two threads
    failed with "Document is not valid XML Schema", and lxml kept failing for the rest of the
    process). Runs in a fresh process, as a worker would; the reader is wrapped to widen the
    window and to count how many threads are inside it."""
    code = r"""
import sys, threading, time
import leachate_studies.runner as runner
from leachate_studies.cluster import FmuPackage, run_batch
inside, most, guard = [0], [0], threading.Lock()
real = runner.read_model_description
def counting(*args, **kw):
    with guard:
        inside[0] += 1
        most[0] = max(most[0], inside[0])
    try:
        time.sleep(0.05)
        return real(*args, **kw)
    finally:
        with guard:
            inside[0] -= 1
runner.read_model_description = counting
pkg = FmuPackage(sys.argv[1])
gate = threading.Barrier(3)
errors = []
def build():
    gate.wait()
    try:
        run_batch(pkg.key, pkg.data, "race", [])
    except Exception as e:
        errors.append(repr(e))
threads = [threading.Thread(target=build) for _ in range(3)]
for t in threads: t.start()
for t in threads: t.join()
print(most[0], len(errors), errors[:1])
"""
    out = subprocess.run([sys.executable, "-c", code, str(ROBOT_FMU)], capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    most, errors = out.stdout.split()[:2]
    assert (most, errors) == ("1", "0"), out.stdout


def test_montecarlo_survives_a_lost_worker(bare):
    out = bare.tmp / "mc"
    results = out / "montecarlo.jsonl"
    victim = bare.worker_pid("w1")
    # 0.01 s steps (about 12 ms a case rather than 4): the study lasts long enough to lose a
    # worker in the middle of a batch
    study = subprocess.Popen([STUDIES, "montecarlo", "--samples", "100", "--seed", "3", "--batch", "4", "--step", "0.01",
                              "--scheduler", bare.scheduler_file, "--out", str(out), "--no-progress"],
                             cwd=bare.tmp, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    deadline = time.time() + 300
    n = 0
    while time.time() < deadline and study.poll() is None:
        lines = results.read_text().splitlines() if results.exists() else []
        n = len(lines)
        # kill once both have delivered (the victim among them), well before the end
        if n >= 16 and any(f":{victim}\"" in ln for ln in lines[:-1]):
            break
        time.sleep(0.01)
    assert study.poll() is None, "the study ended before a worker could be lost"
    killed_at = time.time()
    bare.kill("w1")  # busy all along: it dies in the middle of a batch
    log, _ = study.communicate(timeout=600)
    assert study.returncode == 0, log
    records = [json.loads(ln) for ln in results.read_text().splitlines()]
    assert n < 100 and len(records) == 100 and len({r["id"] for r in records}) == 100, (n, log)
    assert all(r["status"] == "ok" for r in records), log
    workers = {r["worker"].split(":")[1] for r in records}
    assert str(victim) in workers and len(workers) == 2, workers  # both worked; w2 finished
    # the scheduler's own log: batches were on the victim when it died (released by its clean-up),
    # and all 100 results are there, so they were run again
    from dask.distributed import Client

    def interrupted(dask_scheduler, since):
        return [(str(t.key), t.finish, t.stimulus_id) for t in dask_scheduler.transition_log
                if t.timestamp >= since and t.start == "processing" and t.finish not in ("memory", "erred")]

    with Client(scheduler_file=bare.scheduler_file, timeout=60) as c:
        lost = c.run_on_scheduler(interrupted, since=killed_at)
    # (batch tasks are operator.call's: keys "call-…"; released by the dead worker's clean-up)
    batches = [k for k, _, why in lost if k.startswith("call-") and "worker" in why]
    assert batches, lost
    # the same samples on a LocalCluster: the same numbers
    ref = run_cases([{**c, "step": 0.01} for c in montecarlo.cases(n=100, seed=3)], workers=2, progress=False)
    by_id = {r["id"]: r["max_mm"] for r in records}
    assert [by_id[r["id"]] for r in ref] == [r["max_mm"] for r in ref]
    assert np.isfinite(np.array([r["max_mm"] for r in ref])).all()
