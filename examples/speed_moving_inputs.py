"""What a moving input costs (issue 36): the 40 s paper run (hydraulics on, compensation 2)
through fmpy's FMU2Slave at 0.01 s steps, with `p_supply` never set, set every step to the
same 21 MPa, and set every step with a seeded ±2 kPa variation; and the same for `F_tool.x`
(±1 N) and `temperature` (±0.01 K). Prints the median wall time of 5 runs, its ratio to the
held run, and the internal integration steps of the run (solver.total_steps); the cases
run interleaved."""
import random
import statistics
import time

from leachate_studies import Runner  # noqa: E402

r = Runner()
steps_vr = r.vr("solver.total_steps")
PARAMS = {"hydraulics": True, "compensation": 2}


def run(name, value_of):
    """Wall time of one run of 4000 doSteps; `value_of(k, rng)`: the input before step k
    (None: not set). Also the internal steps of the run."""
    vr = r.vr(name) if name else None
    rng = random.Random(7)
    r.start(PARAMS, 40.0)
    t0 = time.perf_counter()
    for k in range(4000):
        if vr is not None:
            r.fmu.setReal([vr], [value_of(k, rng)])
        r.fmu.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
    return time.perf_counter() - t0, r.fmu.getInteger([steps_vr])[0]


cases = [
    (None, "never set", None),
    ("p_supply", "the same 21 MPa", lambda k, g: 21e6),
    ("p_supply", "21 MPa ± 2 kPa", lambda k, g: 21e6 + g.uniform(-2e3, 2e3)),
    ("F_tool.x", "0 ± 1 N", lambda k, g: g.uniform(-1.0, 1.0)),
    ("temperature", "293.15 ± 0.01 K", lambda k, g: 293.15 + g.uniform(-0.01, 0.01)),
]
# the cases interleaved, five rounds: a slow spell of the shared machine hits all alike
times = [[] for _ in cases]
steps = [0] * len(cases)
for _ in range(5):
    for i, (name, _, f) in enumerate(cases):
        t, steps[i] = run(name, f)
        times[i].append(t)
held = statistics.median(times[0])
print(f"never set: median {held:.3f} s of 5, {steps[0]} internal steps")
for i, (name, what, _) in enumerate(cases[1:], 1):
    t = statistics.median(times[i])
    print(f"{name} set every step to {what}: median {t:.3f} s of 5 (×{t / held:.1f}), "
          f"{steps[i]} internal steps")
