"""Compute time of the 40 s paper run (hydraulics on, full compensator) through fmpy's
FMU2Slave at 0.01 s steps: doStep only, and doStep + getReal of three outputs per step.
Median of 7 runs each; also what fmpy itself costs: 4000 getReal calls, and 4000 doStep calls of
ClogContact, whose step is a few arithmetic operations (fmpy's floor per doStep)."""
import statistics
import time

from leachate_studies import CLOG_FMU, Runner  # noqa: E402

r = Runner()
vrs = [r.vr(n) for n in ("tcp_error.x", "tcp_error.y", "tcp_error.z")]


def run(runner, params, read):
    """4000 doSteps of 0.01 s (and three getReal after each if `read`), 7 times."""
    times = []
    for _ in range(7):
        runner.start(params, 40.0)
        t0 = time.perf_counter()
        for k in range(4000):
            runner.fmu.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
            if read:
                runner.fmu.getReal(vrs)
        times.append(time.perf_counter() - t0)
    return statistics.median(times), min(times), max(times)


for read in (False, True):
    med, lo, hi = run(r, {"hydraulics": True, "compensation": 2}, read)
    what = "doStep + getReal(3)" if read else "doStep only"
    print(f"fmpy FMU2Slave, 4000 × {what}: median {med * 1e3:.1f} ms of 7 (min {lo * 1e3:.1f}, "
          f"max {hi * 1e3:.1f}) → real-time factor {40.0 / med:.0f}")
t0 = time.perf_counter()
for _ in range(4000):
    r.fmu.getReal(vrs)
print(f"fmpy's own cost of 4000 getReal calls: {(time.perf_counter() - t0) * 1e3:.1f} ms")
med, _, _ = run(Runner(CLOG_FMU, "clog"), {}, False)
print(f"fmpy's floor: 4000 doStep of ClogContact (a trivial step), median {med * 1e3:.1f} ms of 7")
