"""Error budget: the paper line's max |e| X/Y/Z (hydraulic actuators) for compensation 0–3,
with the paper preset (no effect), each effect of the realistic preset switched on alone, and
all of them together (the realistic preset), and the realistic preset with the compensator
told the backlash (``comp.lash_scale = 1``). Writes error_budget.csv, error_budget.png (a bar
chart per axis) and error_budget.jsonl.

An effect is a set of FMU parameters (EFFECTS). A case sets ``preset = 1`` and gives every
parameter of the effects it leaves off its paper value, so an effect parameter left at its
start value (negative: "the preset's value") takes the realistic value. The effects cover
every effect parameter: with all of them off a case is the paper preset, with all on the
realistic one (the tests check both).
"""
import argparse
import pathlib

from .common import common_args, run_study, write_csv

JOINTS = range(1, 6)


def _each(fmt: str, names: list[str], paper: float) -> dict:
    return {fmt.format(i=i, n=n): paper for i in JOINTS for n in names}


# effect → {parameter: its paper value}
EFFECTS = {
    "motor friction": _each("actuator[{i}].{n}", ["tau_coulomb", "tau_stiction", "seal_friction"], 0.0),
    "joint friction": _each("joint[{i}].{n}", ["friction", "stiction"], 0.0),
    "backlash": _each("joint[{i}].{n}", ["lash"], 0.0),
    "underlap": _each("actuator[{i}].{n}", ["underlap"], 0.0),
    "encoder": _each("servo[{i}].{n}", ["encoder_resolution"], 0.0),
    "deadband belief": _each("servo[{i}].{n}", ["deadband_belief"], 1.0),
}
ROWS = ["paper", *EFFECTS, "realistic", "realistic, lash-compensated"]
COMPENSATIONS = (0, 1, 2, 3)


def params_for(row: str, compensation: int) -> dict:
    """The start values of one row of the budget: ``paper``, an effect's name, or ``realistic``."""
    p = {"hydraulics": True, "compensation": compensation, "preset": 1}
    if row == "realistic":
        return p
    if row == "realistic, lash-compensated":
        return {**p, "comp.lash_scale": 1.0}
    for name, pars in EFFECTS.items():
        if name != row:
            p.update(pars)
    return p


def cases(rows=ROWS, compensations=COMPENSATIONS, stop=40.0):
    return [{"id": f"{row}/{c}", "params": params_for(row, c), "stop": stop}
            for row in rows for c in compensations]


def main(argv=None):
    p = common_args(argparse.ArgumentParser(prog="leachate-studies error-budget", description=__doc__))
    a = p.parse_args(argv)
    res = run_study("error_budget", cases(), a)
    table = {}
    for r in res:
        if r["status"] == "ok":
            row, comp = r["id"].split("/")
            table[(row, int(comp))] = r["max_mm"]
    rows = [[row, c, *table[(row, c)]] for row in ROWS for c in COMPENSATIONS if (row, c) in table]
    out = pathlib.Path(a.out)
    write_csv(out / "error_budget.csv", ["effect", "compensation", "max_e_x_mm", "max_e_y_mm", "max_e_z_mm"], rows)
    print("max |e| X / Y / Z (mm) on the paper line, hydraulic actuators")
    print(f"{'effect':<28}" + "".join(f"{'compensation ' + str(c):>24}" for c in COMPENSATIONS))
    for row in ROWS:
        cells = [table.get((row, c)) for c in COMPENSATIONS]
        print(f"{row:<28}" + "".join(f"{'%.3f / %.3f / %.3f' % tuple(v):>24}" if v else f"{'failed':>24}"
                                     for v in cells))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    fig, axes = plt.subplots(3, 1, figsize=(12, 9), sharex=True)
    width = 0.8 / len(COMPENSATIONS)
    x = np.arange(len(ROWS))
    for k, axis in enumerate("XYZ"):
        ax = axes[k]
        for i, c in enumerate(COMPENSATIONS):
            v = [table.get((row, c), [np.nan] * 3)[k] for row in ROWS]
            ax.bar(x + (i - 1.5) * width, v, width, label=f"compensation {c}")
        ax.set_yscale("log")
        ax.set_ylabel(f"max |e_{axis.lower()}| [mm]")
        ax.grid(True, axis="y", alpha=0.3)
    axes[0].legend(fontsize=8, ncol=4)
    axes[0].set_title("Error budget: the paper line with each effect alone and all together")
    axes[-1].set_xticks(x)
    axes[-1].set_xticklabels([r.replace(", ", ",\n") for r in ROWS], rotation=20)
    fig.tight_layout()
    fig.savefig(out / "error_budget.png", dpi=100)
    plt.close(fig)
    print(f"wrote {out / 'error_budget.csv'} and error_budget.png")
    return rows
