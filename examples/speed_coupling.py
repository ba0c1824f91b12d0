"""What the TLM port costs: the robot + clog run to 10 s under the project's Jacobi loop, plain
and TLM coupling, at 10 ms and 1 ms; the median wall time of five runs each and the ratio.

    .venv/bin/python examples/speed_coupling.py
"""
import json
import statistics

from leachate_studies.clog_coupling import coupled_run


def main(repeats=5):
    wall = {}
    for h in (0.01, 0.001):
        for coupling in ("plain", "tlm"):
            runs = [coupled_run(stop=10.0, h=h, coupling=coupling, master="jacobi", series=True)[0]["wall_s"]
                    for _ in range(repeats)]
            wall[f"{coupling}@{h}"] = statistics.median(runs)
    for h in (0.01, 0.001):
        p, t = wall[f"plain@{h}"], wall[f"tlm@{h}"]
        print(f"h = {h} s: plain {p:.3f} s, TLM {t:.3f} s (median of {repeats}): TLM/plain {t / p:.2f}")
    print(json.dumps(wall))
    return wall


if __name__ == "__main__":
    main()
