"""Running a list of cases on Dask: a LocalCluster, an existing scheduler, or in-process.

What travels, so that a worker needs nothing but fmpy, numpy and distributed:

* **the code**: the batch function is pickled *by value* with cloudpickle (this package's
  modules go inside the pickle) and the tasks are built from functions every Python has
  (``cloudpickle.loads``, ``operator.call``), so neither the scheduler nor the workers import
  this package, and nothing needs ``PYTHONPATH``;
* **the FMU**: its bytes are one task result (``bytes(data)``) that each worker fetches once
  and unpacks into ``$TMPDIR/leachate-studies/<GUID>-<sha256 prefix>/`` (GUID and content hash:
  an FMU rebuilt with an unchanged description is still a different FMU), where later
  batches and other worker processes on the same machine find it. No shared filesystem.

Cases go in batches (one task each, one FMU instance per worker process reused with
``fmi2Reset``); results are written as each batch arrives, one JSON line per case with the
case itself (parameters, seed), so a study that is interrupted loses nothing it had received
and ``resume=True`` computes only the missing cases. A lost worker's batches are recomputed by
Dask; a batch that fails as a whole (not one case: those are recorded by the runner) is
recorded as failed for each of its cases, the study goes on, and a resume runs those cases
again. Without ``resume`` an existing results file is kept as ``<name>.previous``.
"""
from __future__ import annotations

import hashlib
import io
import json
import math
import operator
import os
import pathlib
import shutil
import socket
import sys
import tempfile
import threading
import time as _time
import types
import zipfile

import numpy as np

from .fmus import ROBOT_FMU
from .runner import Runner  # a global, so that it is pickled with run_batch (no import on workers)

CACHE = "leachate-studies"


# -- what runs on a worker ---------------------------------------------------------------

def _process_state():
    """Per-process store of runners, kept in sys.modules: a function unpickled by value has
    no importable module of its own whose globals would survive between tasks."""
    name = "_leachate_studies_worker"
    state = sys.modules.get(name)
    if state is None:
        fresh = types.ModuleType(name)
        fresh.runners = {}
        # fmpy validates a model description with lxml's XMLSchema, whose schema parser is not
        # thread-safe: two threads of one worker building runners at once made it fail
        # ("Document is not valid XML Schema"). Runners are built one at a time.
        fresh.build_lock = threading.Lock()
        # setdefault is atomic: two threads arriving at once share the one that got there first
        state = sys.modules.setdefault(name, fresh)
    return state


def install_fmu(key: str, data: bytes) -> pathlib.Path:
    """The FMU `data` unpacked under the temporary folder, once per machine (atomic rename)."""
    root = pathlib.Path(tempfile.gettempdir()) / CACHE
    target = root / key
    if (target / "modelDescription.xml").exists():
        return target
    if target.exists():  # a leftover (a cleaner emptied it): unpack afresh
        shutil.rmtree(target, ignore_errors=True)
    root.mkdir(parents=True, exist_ok=True)
    tmp = pathlib.Path(tempfile.mkdtemp(prefix=f".{key}-", dir=root))
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            z.extractall(tmp)
        for lib in (tmp / "binaries").rglob("*"):
            if lib.is_file():
                lib.chmod(0o755)
        try:
            os.rename(tmp, target)
        except OSError:  # another process on this machine was faster
            if not (target / "modelDescription.xml").exists():
                raise
    finally:
        if tmp.exists():
            shutil.rmtree(tmp, ignore_errors=True)
    return target


def run_batch(key: str, data: bytes, name: str, cases: list[dict]) -> list[dict]:
    """Runs `cases` in this thread's runner of FMU `key` (created on first use).

    One runner per worker *thread*: a worker with several threads runs several batches at
    once, and FMI allows one call at a time per instance. A runner made by an older version of
    this code (a long-lived worker serving a new study) is replaced."""
    state = _process_state()
    runners = state.runners
    slot = (key, threading.get_ident())
    runner = runners.get(slot)
    if runner is not None and type(runner) is not Runner:
        try:
            runner.close()
        except Exception:
            pass
        runner = None
    if runner is None:
        with state.build_lock:
            runner = Runner(unzipdir=str(install_fmu(key, data)), name=name)
        runners[slot] = runner
    who = f"{socket.gethostname()}:{os.getpid()}"
    out = []
    for case in cases:
        r = runner.run_safe(case)
        r["worker"] = who
        out.append(r)
    return out


# -- the client side ---------------------------------------------------------------------

class FmuPackage:
    """An FMU's bytes and the key its workers cache it under."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        if not self.path.exists():
            raise FileNotFoundError(f"{self.path} is missing (run `make fmu`, or pass --fmu)")
        self.data = self.path.read_bytes()
        with zipfile.ZipFile(io.BytesIO(self.data)) as z:
            xml = z.read("modelDescription.xml").decode("utf-8")
        guid = xml.split('guid="', 1)[1].split('"', 1)[0] if 'guid="' in xml else "noguid"
        self.guid = guid
        safe = "".join(ch for ch in guid if ch.isalnum() or ch == "-")
        self.key = f"{safe}-{hashlib.sha256(self.data).hexdigest()[:12]}"
        self.name = self.path.stem


def _pickled_batch_function() -> bytes:
    """run_batch pickled with this package inside (see the module's docstring)."""
    import cloudpickle
    pkg = sys.modules[__name__.rsplit(".", 1)[0]]
    cloudpickle.register_pickle_by_value(pkg)
    try:
        return cloudpickle.dumps(run_batch)
    finally:
        cloudpickle.unregister_pickle_by_value(pkg)


def _plain(x):
    """JSON-ready: arrays as lists, numpy scalars as Python numbers."""
    if isinstance(x, dict):
        return {str(k): _plain(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_plain(v) for v in x]
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, np.generic):
        return x.item()
    return x


def _decode(record: dict) -> dict:
    """A stored record as run_cases returns it (traces as arrays)."""
    if isinstance(record.get("trace"), dict):
        record["trace"] = {k: np.asarray(v, dtype=float) for k, v in record["trace"].items()}
    return record


def _same_case(a: dict, b: dict) -> bool:
    return json.dumps(_plain(a), sort_keys=True) == json.dumps(_plain(b), sort_keys=True)


class ResultStore:
    """One JSON line per case, appended (and flushed to disk) as each batch arrives."""

    def __init__(self, path):
        self.path = pathlib.Path(path)

    def clear(self):
        """Starts an empty file; a previous one with results is kept as `<name>.previous`."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        if self.path.exists() and self.path.stat().st_size > 0:
            os.replace(self.path, self.path.with_name(self.path.name + ".previous"))
        self.path.write_text("")

    def load(self, cases: list[dict], fmu_key: str) -> dict:
        """The stored records of `cases` (by id); refuses records of another study or FMU."""
        if not self.path.exists():
            return {}
        wanted = {c["id"]: c for c in cases}
        done = {}
        lines = self.path.read_text().splitlines()
        for n, line in enumerate(lines):
            try:
                rec = json.loads(line)
            except json.JSONDecodeError:
                if n == len(lines) - 1:  # a line cut short when the study was stopped
                    continue
                raise ValueError(f"{self.path}:{n + 1} is not a result line") from None
            cid = rec.get("id")
            if cid not in wanted:
                raise ValueError(f"{self.path} holds case '{cid}', which this study does not have: "
                                 "resume only the study that wrote it (or choose another --out)")
            if not _same_case(rec.get("case", {}), wanted[cid]):
                raise ValueError(f"{self.path}: case '{cid}' was run with other settings than now")
            if rec.get("fmu") != fmu_key:
                raise ValueError(f"{self.path}: case '{cid}' was run with another FMU ({rec.get('fmu')}, "
                                 f"now {fmu_key}): rerun without --resume")
            if rec.get("batch_failed"):
                continue  # lost with its batch (not a failure of the case itself): run it again
            done[cid] = _decode(rec)
        # rewrite without a cut line or retried cases, atomically
        tmp = self.path.with_name(self.path.name + ".tmp")
        tmp.write_text("".join(json.dumps(_plain(done[c["id"]])) + "\n" for c in cases if c["id"] in done))
        os.replace(tmp, self.path)
        return done

    def append(self, records: list[dict]):
        with open(self.path, "a") as f:
            for r in records:
                f.write(json.dumps(_plain(r)) + "\n")
            f.flush()
            os.fsync(f.fileno())


class Results(list):
    """run_cases' results in the order of the cases, with ``stats`` of the run:
    ``startup_s`` (starting or connecting to the cluster), ``wall_s`` (the cases, after that),
    ``computed``, ``resumed``, ``failed``, ``workers``, ``case_s`` (time inside the
    runner, summed over the computed cases) and ``overhead_s_per_case`` (what the study cost
    per computed case beyond the runner's own time, on all workers together)."""
    stats: dict


def _batches(cases, size):
    return [cases[i:i + size] for i in range(0, len(cases), size)]


def connect(workers: int = 2, scheduler: str | None = None):
    """A Dask client and the LocalCluster it runs on (None for an existing ``scheduler``):
    ``workers`` single-threaded processes on this machine, loopback only."""
    from dask.distributed import Client, LocalCluster
    if scheduler is None:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, host="127.0.0.1")
        return Client(cluster), cluster
    if os.path.exists(str(scheduler)):
        return Client(scheduler_file=str(scheduler)), None
    return Client(scheduler), None


def run_cases(cases: list[dict], workers: int = 2, scheduler: str | None = None, progress: bool = True,
              fmu=None, results=None, resume: bool = False, batch_size: int | None = None,
              client=None) -> Results:
    """Runs every case and returns the results in the order of ``cases``.

    ``scheduler=None`` starts a LocalCluster of ``workers`` single-threaded processes on this
    machine (loopback only); ``workers=0`` runs in this process; a ``tcp://host:port`` address
    (or a scheduler file's path) uses an existing cluster, whose workers need fmpy and dask
    only. ``results`` is a JSON-lines file written as batches arrive; ``resume=True`` keeps
    the cases already in it and computes the rest. ``client``: a Dask client to use (and leave
    open) instead of connecting one, for a study that runs many rounds of cases.
    """
    ids = [c["id"] for c in cases]
    if len(set(ids)) != len(ids):
        raise ValueError("case ids must be unique (results are matched to cases by id)")
    pkg = FmuPackage(fmu or ROBOT_FMU)
    store = ResultStore(results) if results is not None else None
    done = {}
    if store is not None:
        if resume:
            done = store.load(cases, pkg.key)
        else:
            store.clear()
    pending = [c for c in cases if c["id"] not in done]
    fresh: dict = {}
    bar = None
    if progress and pending:
        from tqdm import tqdm
        bar = tqdm(total=len(cases), initial=len(done), unit="case", leave=False, smoothing=0.1)

    def take(batch, records):
        recs = []
        for case, r in zip(batch, records):
            r = dict(r)
            r["case"] = case
            r["fmu"] = pkg.key
            recs.append(_decode(json.loads(json.dumps(_plain(r)))))  # exactly what a resume reads
        if store is not None:
            store.append(recs)
        for r in recs:
            fresh[r["id"]] = r
        if bar is not None:
            bar.update(len(recs))

    t0 = _time.perf_counter()
    nworkers, startup = 1, 0.0
    if pending and client is None and scheduler is None and workers == 0:
        for batch in _batches(pending, batch_size or 10):
            take(batch, run_batch(pkg.key, pkg.data, pkg.name, batch))
    elif pending:
        from dask.distributed import as_completed
        import cloudpickle
        cluster, own = None, client is None
        if own:
            client, cluster = connect(workers, scheduler)
        try:
            startup = _time.perf_counter() - t0
            t0 = _time.perf_counter()
            nworkers = max(1, sum(client.nthreads().values()))
            size = batch_size or max(1, min(25, math.ceil(len(pending) / (4 * nworkers))))
            fn = client.submit(cloudpickle.loads, _pickled_batch_function(), pure=False)
            data = client.submit(bytes, pkg.data, pure=False)
            batches = _batches(pending, size)
            futures = [client.submit(operator.call, fn, pkg.key, data, pkg.name, b, pure=False)
                       for b in batches]
            which = {f.key: b for f, b in zip(futures, batches)}
            for f in as_completed(futures):
                batch = which[f.key]
                try:
                    records = f.result()
                except Exception as exc:  # the batch as a whole failed (after Dask's retries)
                    records = [{"id": c["id"], "status": "error", "max_mm": None, "wall_s": 0.0,
                                "batch_failed": True,
                                "error": f"the batch failed: {type(exc).__name__}: {exc}"} for c in batch]
                take(batch, records)
                f.release()
        finally:
            if own:
                client.close()
            if cluster is not None:
                cluster.close()
    wall = _time.perf_counter() - t0
    if bar is not None:
        bar.close()
    out = Results(done.get(i) or fresh[i] for i in ids)
    case_s = sum(r.get("wall_s", 0.0) for r in fresh.values())
    out.stats = {"startup_s": startup, "wall_s": wall, "computed": len(fresh), "resumed": len(done),
                 "failed": sum(r.get("status") != "ok" for r in out), "workers": nworkers, "case_s": case_s,
                 "overhead_s_per_case": (wall * nworkers - case_s) / len(fresh) if fresh else 0.0}
    return out


def describe_run(res: Results) -> str:
    """One line on what the run cost: per case, the runner's time and the rest."""
    s = res.stats
    if not s["computed"]:
        return f"all {s['resumed']} cases read back from the results file"
    per = s["case_s"] / s["computed"] * 1e3
    text = (f"{s['computed']} cases in {s['wall_s']:.2f} s on {s['workers']} worker(s) (+ {s['startup_s']:.1f} s to "
            f"connect or start the cluster): {per:.1f} ms a case in the runner, "
            f"{s['overhead_s_per_case'] * 1e3:.1f} ms a case of overhead")
    if s["resumed"]:
        text += f"; {s['resumed']} read back"
    if s["failed"]:
        text += f"; {s['failed']} FAILED (see the results file)"
    return text
