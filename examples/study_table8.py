"""Table 8: disturbances. Scenario A: a 1 °/s velocity ripple at 2 Hz on J2. Scenario B:
200 N along −X on the tool, as a step at t = 10 s (held) and as a 0.5 s pulse; each with
compensation 2 (full) and 3 (full + tool-force feed-forward), ideal and hydraulic
actuators. Writes disturbances.csv.
"""
import argparse
import math
import pathlib
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from studies import common_args, run_cases, write_csv  # noqa: E402

RIPPLE = math.radians(1.0)  # 1 °/s


def cases(stop=40.0):
    out = []
    for hyd in (False, True):
        for comp in (2, 3):
            base = {"hydraulics": hyd, "compensation": comp}
            tag = f"{'hydraulic' if hyd else 'ideal'}/{comp}"
            rec = ["tcp_error.x", "tcp_error.y", "tcp_error.z"]
            out.append({"id": f"baseline/{tag}", "params": base, "stop": stop, "record": rec})
            out.append({"id": f"A ripple/{tag}", "params": {**base, "traj.ripple_amplitude": RIPPLE,
                                                            "traj.ripple_frequency": 2.0}, "stop": stop, "record": rec})
            out.append({"id": f"B step/{tag}", "params": base, "stop": stop, "record": rec,
                        "events": [(10.0, {"F_tool.x": -200.0})]})
            out.append({"id": f"B pulse/{tag}", "params": base, "stop": stop, "record": rec,
                        "events": [(10.0, {"F_tool.x": -200.0}), (10.5, {"F_tool.x": 0.0})]})
    return out


def summarise(case, res):
    t = res["time"]
    e = np.column_stack([res["record"][f"tcp_error.{a}"] for a in "xyz"]) * 1e3
    end = case.get("stop", 40.0) - 2.0  # leave out the stop ramp
    before = np.abs(e[(t > 2.0) & (t < 10.0)]).max(axis=0)
    after = np.abs(e[(t >= 10.0) & (t < end)]).max(axis=0)
    settled = np.abs(e[(t > 15.0) & (t < end)]).max(axis=0)
    return before, after, settled


def main(argv=None):
    p = common_args(argparse.ArgumentParser(description=__doc__))
    a = p.parse_args(argv)
    cs = cases()
    t0 = time.perf_counter()
    res = run_cases(cs, workers=a.workers, scheduler=a.scheduler, progress=not a.no_progress)
    wall = time.perf_counter() - t0
    rows = []
    print(f"Table 8: {len(cs)} cases in {wall:.2f} s wall")
    print(f"{'scenario':<10} {'actuators':<10} {'comp':>4}   max|e| 2–10 s (x y z) mm     max|e| 10–38 s (x y z) mm    15–38 s")
    for c, r in zip(cs, res):
        scen, act, comp = c["id"].split("/")
        b, af, st = summarise(c, r)
        rows.append([scen, act, int(comp), *b, *af, *st])
        print(f"{scen:<10} {act:<10} {comp:>4}   {b[0]:.4f} {b[1]:.4f} {b[2]:.4f}      {af[0]:.4f} {af[1]:.4f} {af[2]:.4f}"
              f"      {st[0]:.4f} {st[1]:.4f} {st[2]:.4f}")
    out = pathlib.Path(a.out)
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for (c, r) in zip(cs, res):
        scen, act, comp = c["id"].split("/")
        if scen == "baseline":
            continue
        ax = axes[0 if act == "ideal" else 1][0 if comp == "2" else 1]
        ax.plot(r["time"], r["record"]["tcp_error.x"] * 1e3, label=f"{scen} e_x")
        ax.plot(r["time"], r["record"]["tcp_error.z"] * 1e3, "--", label=f"{scen} e_z")
        ax.set_title(f"{act} actuators, compensation {comp}")
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    for ax in axes[:, 0]:
        ax.set_ylabel("tcp_error [mm]")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "disturbances.png", dpi=100)
    write_csv(out / "disturbances.csv",
              ["scenario", "actuators", "compensation", "before_x_mm", "before_y_mm", "before_z_mm",
               "after_x_mm", "after_y_mm", "after_z_mm", "settled_x_mm", "settled_y_mm", "settled_z_mm"], rows)
    return rows


if __name__ == "__main__":
    main()
