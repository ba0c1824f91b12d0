"""doStep at 1 kHz (issue 36): the 40 s paper line (hydraulics on, compensation 2) through
fmpy's FMU2Slave at 1 ms communication steps, 40 000 doSteps, each timed; with p_supply
held, and moved every step by a seeded ±2 kPa. Prints the distribution (median, p99,
p99.9, worst) and the worst doSteps with their times, which repeat from run to run where
they are the model's work (a Jacobian, an eigen-analysis) and not the machine's."""
import random
import statistics
import time

from leachate_studies import Runner

H, STOP = 1e-3, 40.0
PARAMS = {"hydraulics": True, "compensation": 2}


def run(r, moving):
    n = int(round(STOP / H))
    g = random.Random(7)
    vr = r.vr("p_supply")
    r.start(PARAMS, STOP)
    dt = [0.0] * n
    clock = time.perf_counter
    for k in range(n):
        if moving:
            r.fmu.setReal([vr], [21e6 + g.uniform(-2e3, 2e3)])
        t0 = clock()
        r.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
        dt[k] = clock() - t0
    return dt


def main():
    r = Runner(name="khz")
    for moving in (False, True):
        runs = [run(r, moving) for _ in range(3)]
        dt = runs[-1]
        s = sorted(dt)
        n = len(s)
        worst = sorted(range(n), key=lambda k: dt[k], reverse=True)[:8]
        # a doStep is deterministically slow when it is slow in every run
        det = max(min(x[k] for x in runs) for k in range(n))
        what = "p_supply moving ±2 kPa" if moving else "p_supply held"
        print(f"{what}: median {statistics.median(s) * 1e6:.1f} µs, p99 {s[int(0.99 * n)] * 1e6:.1f} µs, "
              f"p99.9 {s[int(0.999 * n)] * 1e6:.1f} µs, worst {s[-1] * 1e6:.0f} µs; "
              f"deterministic worst (slowest of the per-step minima over 3 runs) {det * 1e6:.0f} µs")
        print("  worst doSteps (t s: µs): " + ", ".join(f"{k * H:.3f}: {dt[k] * 1e6:.0f}" for k in sorted(worst)))
    r.close()


if __name__ == "__main__":
    main()
