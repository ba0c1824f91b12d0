"""Table 8: disturbances. Scenario A: a 1 °/s velocity ripple at 2 Hz on J2. Scenario B:
200 N along −X on the tool, as a step at t = 10 s (held) and as a 0.5 s pulse; each with
compensation 2 (full) and 3 (full + tool-force feed-forward), ideal and hydraulic
actuators. The maxima per time window are computed where the cases run; the traces come
back at 0.05 s for the plot. Writes disturbances.csv, disturbances.png and table8.jsonl;
with ``--preset realistic`` (every effect of the realistic preset on) the same as
disturbances_realistic.* and table8_realistic.jsonl.
"""
import argparse
import math
import pathlib

import numpy as np

from .common import common_args, run_study, write_csv

RIPPLE = math.radians(1.0)  # 1 °/s
SIGNALS = ["tcp_error.x", "tcp_error.y", "tcp_error.z"]


def windows(stop):
    end = stop - 2.0  # leave out the stop ramp
    return {"before": [2.0, 10.0], "after": [10.0, end], "settled": [15.0, end]}


PRESETS = {"paper": 0, "realistic": 1}


def cases(stop=40.0, trace=5, preset="paper"):
    out = []
    for hyd in (False, True):
        for comp in (2, 3):
            base = {"hydraulics": hyd, "compensation": comp, "preset": PRESETS[preset]}
            tag = f"{'hydraulic' if hyd else 'ideal'}/{comp}"
            common = {"stop": stop, "record": SIGNALS, "windows": windows(stop), "stats": ["max_abs"],
                      "trace": trace}
            out.append({"id": f"baseline/{tag}", "params": base, **common})
            out.append({"id": f"A ripple/{tag}", "params": {**base, "traj.ripple_amplitude": RIPPLE,
                                                            "traj.ripple_frequency": 2.0}, **common})
            out.append({"id": f"B step/{tag}", "params": base, **common,
                        "events": [(10.0, {"F_tool.x": -200.0})]})
            out.append({"id": f"B pulse/{tag}", "params": base, **common,
                        "events": [(10.0, {"F_tool.x": -200.0}), (10.5, {"F_tool.x": 0.0})]})
    return out


def summarise(res):
    """max |e| per axis (mm) before the disturbance (2–10 s), after it and once settled."""
    return tuple(np.array([res["stats"][w][s]["max_abs"] for s in SIGNALS]) * 1e3
                 for w in ("before", "after", "settled"))


def main(argv=None):
    p = common_args(argparse.ArgumentParser(prog="leachate-studies table8", description=__doc__))
    p.add_argument("--preset", choices=sorted(PRESETS), default="paper",
                   help="the FMU's preset: paper (default) or realistic (friction, backlash, underlap, encoder, "
                        "deadband belief)")
    a = p.parse_args(argv)
    cs = cases(preset=a.preset)
    suffix = "" if a.preset == "paper" else f"_{a.preset}"
    res = run_study(f"table8{suffix}", cs, a)
    rows = []
    print(f"{'scenario':<10} {'actuators':<10} {'comp':>4}   max|e| 2–10 s (x y z) mm     max|e| 10–38 s (x y z) mm    15–38 s")
    for r in res:
        if r["status"] != "ok":
            continue
        scen, act, comp = r["id"].split("/")
        b, af, st = summarise(r)
        rows.append([scen, act, int(comp), *b, *af, *st])
        print(f"{scen:<10} {act:<10} {comp:>4}   {b[0]:.4f} {b[1]:.4f} {b[2]:.4f}      {af[0]:.4f} {af[1]:.4f} {af[2]:.4f}"
              f"      {st[0]:.4f} {st[1]:.4f} {st[2]:.4f}")
    out = pathlib.Path(a.out)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for r in res:
        scen, act, comp = r["id"].split("/")
        if scen == "baseline" or r["status"] != "ok":
            continue
        ax = axes[0 if act == "ideal" else 1][0 if comp == "2" else 1]
        tr = r["trace"]
        ax.plot(tr["time"], tr["tcp_error.x"] * 1e3, label=f"{scen} e_x")
        ax.plot(tr["time"], tr["tcp_error.z"] * 1e3, "--", label=f"{scen} e_z")
        ax.set_title(f"{act} actuators, compensation {comp}")
        ax.grid(True, alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("time [s]")
    for ax in axes[:, 0]:
        ax.set_ylabel("tcp_error [mm]")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / f"disturbances{suffix}.png", dpi=100)
    plt.close(fig)
    write_csv(out / f"disturbances{suffix}.csv",
              ["scenario", "actuators", "compensation", "before_x_mm", "before_y_mm", "before_z_mm",
               "after_x_mm", "after_y_mm", "after_z_mm", "settled_x_mm", "settled_y_mm", "settled_z_mm"], rows)
    return rows
