"""What the realistic preset costs against the paper preset: the 40 s paper run (hydraulics on,
full compensator) through fmpy's FMU2Slave at 0.01 s steps (the default experiment's), reading
one output per step. Median of RUNS (default 5) per variant, all in one run of this script, with
the integrator's step count; a variant with ideal encoders shows what the encoder's staircase
costs. `python examples/speed_realistic.py` (after `make fmu`)."""
import os
import statistics
import time

from leachate_studies import Runner

RUNS = int(os.environ.get("RUNS", "5"))
r = Runner()
ideal_encoders = {f"servo[{j}].encoder_resolution": 0.0 for j in range(1, 6)}
variants = [
    ("paper preset", {"preset": 0}),
    ("realistic preset", {"preset": 1}),
    ("realistic, ideal encoders", {"preset": 1, **ideal_encoders}),
]
vr = r.vr("tcp_error.x")
medians = {}
for name, params in variants:
    times, steps = [], None
    for _ in range(RUNS):
        r.start({"hydraulics": True, "compensation": 2, **params}, 40.0)
        t0 = time.perf_counter()
        for k in range(4000):
            r.fmu.doStep(currentCommunicationPoint=k * 0.01, communicationStepSize=0.01)
            r.fmu.getReal([vr])
        times.append(time.perf_counter() - t0)
        steps = r.fmu.getInteger([r.vr("solver.total_steps")])[0]
    medians[name] = statistics.median(times)
    print(f"{name:28s} median {medians[name]:8.3f} s of {RUNS} (min {min(times):.3f}, max "
          f"{max(times):.3f}), {steps} integration steps, "
          f"× {medians[name] / medians['paper preset']:.1f} the paper preset")
