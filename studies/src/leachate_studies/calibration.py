"""Calibration residuals and temperature: a teach-in at A that leaves ±0.02/0.05/0.10 mm
(in Z) with the paper and full compensators, and a structure temperature of 0…60 °C
(joint stiffness drift, unknown to the compensator). Writes calibration_temperature.csv,
calibration_temperature.png and the per-case results calibration.jsonl.
"""
import argparse
import pathlib

from .common import common_args, run_study, write_csv


def cases(hydraulics=False):
    out = []
    for comp in (1, 2):
        for r in (-0.10, -0.05, -0.02, 0.0, 0.02, 0.05, 0.10):
            out.append({"id": f"calibration/{comp}/{r}", "params": {
                "hydraulics": hydraulics, "compensation": comp, "calibration": True,
                "calibration.residual.z": r * 1e-3}})
        for t_c in (0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0):
            out.append({"id": f"temperature/{comp}/{t_c}", "params": {
                "hydraulics": hydraulics, "compensation": comp, "temperature": 273.15 + t_c}})
    return out


def main(argv=None):
    p = common_args(argparse.ArgumentParser(prog="leachate-studies calibration", description=__doc__))
    p.add_argument("--hydraulics", action="store_true")
    a = p.parse_args(argv)
    cs = cases(a.hydraulics)
    res = run_study("calibration", cs, a)
    rows = []
    for r in res:
        if r["status"] == "ok":
            kind, comp, level = r["id"].split("/")
            rows.append([kind, int(comp), float(level), *r["max_mm"]])
    out = pathlib.Path(a.out)
    write_csv(out / "calibration_temperature.csv",
              ["study", "compensation", "level", "max_e_x_mm", "max_e_y_mm", "max_e_z_mm"], rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for comp, style in ((1, "o-"), (2, "s--")):
        cal = [(r[2], r[5]) for r in rows if r[0] == "calibration" and r[1] == comp]
        tmp = [(r[2], r[5]) for r in rows if r[0] == "temperature" and r[1] == comp]
        if cal:
            axes[0].plot(*zip(*cal), style, label=f"compensation {comp}")
        if tmp:
            axes[1].plot(*zip(*tmp), style, label=f"compensation {comp}")
    axes[0].set_xlabel("teach-in residual at A, Z [mm]")
    axes[1].set_xlabel("structure temperature [°C]")
    for ax in axes:
        ax.set_ylabel("max |e_z| along B→C [mm]")
        ax.grid(True, alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out / "calibration_temperature.png", dpi=100)
    plt.close(fig)
    print(f"calibration residual (mm, Z) and temperature (°C): {len(cs)} cases")
    print(f"{'study':<12} {'comp':>4} {'level':>7} {'X mm':>8} {'Y mm':>8} {'Z mm':>8}")
    for r in rows:
        print(f"{r[0]:<12} {r[1]:>4} {r[2]:>7} {r[3]:8.4f} {r[4]:8.4f} {r[5]:8.4f}")
    return rows
