"""Table 7: the compensator's model errors, one at a time — stiffness, mass, geometry at
±5, ±10, ±20 % (18 cases + nominal) — with ideal actuators and with hydraulics.
Writes sensitivity.csv (category, level, actuators, max |e| x/y/z mm), sensitivity.png and
the per-case results table7.jsonl.
"""
import argparse
import pathlib

from .common import common_args, run_study, write_csv

CATEGORIES = {"stiffness": "comp.stiffness_scale", "mass": "comp.mass_scale", "geometry": "comp.length_scale"}
LEVELS = [-20, -10, -5, 5, 10, 20]


def cases(actuators=("ideal", "hydraulic"), compensation=2):
    out = []
    for act in actuators:
        base = {"hydraulics": act == "hydraulic", "compensation": compensation}
        out.append({"id": f"nominal/0/{act}", "params": dict(base)})
        for cat, par in CATEGORIES.items():
            for lvl in LEVELS:
                out.append({"id": f"{cat}/{lvl}/{act}", "params": {**base, par: 1.0 + lvl / 100.0}})
    return out


def main(argv=None):
    p = common_args(argparse.ArgumentParser(prog="leachate-studies table7", description=__doc__))
    p.add_argument("--actuators", default="ideal,hydraulic")
    p.add_argument("--compensation", type=int, default=2)
    a = p.parse_args(argv)
    cs = cases(tuple(a.actuators.split(",")), a.compensation)
    res = run_study("table7", cs, a)
    rows = []
    for r in res:
        if r["status"] == "ok":
            cat, lvl, act = r["id"].split("/")
            rows.append([cat, int(lvl), act, *r["max_mm"]])
    out = pathlib.Path(a.out)
    write_csv(out / "sensitivity.csv", ["category", "level_percent", "actuators", "max_e_x_mm", "max_e_y_mm", "max_e_z_mm"], rows)
    print(f"{'category':<10} {'level %':>7} {'actuators':<10} {'X mm':>8} {'Y mm':>8} {'Z mm':>8}")
    for r in rows:
        print(f"{r[0]:<10} {r[1]:>7} {r[2]:<10} {r[3]:8.4f} {r[4]:8.4f} {r[5]:8.4f}")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for i, cat in enumerate(CATEGORIES):
        for act, style in (("ideal", "o--"), ("hydraulic", "s-")):
            pts = sorted([(r[1], r[5]) for r in rows if (r[0] == cat or r[0] == "nominal") and r[2] == act])
            if pts:
                axes[i].plot([x for x, _ in pts], [y for _, y in pts], style, label=f"{act}, Z")
        axes[i].set_title(f"compensator {cat} error")
        axes[i].set_xlabel("model error [%]")
        axes[i].grid(True, alpha=0.3)
    axes[0].set_ylabel("max |e_z| [mm]")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(out / "sensitivity.png", dpi=100)
    plt.close(fig)
    print(f"wrote {out / 'sensitivity.csv'} and sensitivity.png")
    return rows, res.stats["wall_s"]
