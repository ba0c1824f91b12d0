"""The paper's scenario through fmpy: the drill pushed 200 mm along +X from
B (2656, 150, 389) mm to C (2856, 150, 389) mm in 40 s, output every 0.01 s.

Prints Table 6 (max |e| per axis and reduction η) for compensation off / paper / full,
with ideal actuators (the paper's assumption) and with hydraulic actuators, then writes
the Fig 13 plot (e_x, e_y, e_z along the line) to target/demo/fig13_errors.png.
"""
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from leachate_studies import reduction, simulate_curve  # noqa: E402
from leachate_studies.fmus import ROOT  # noqa: E402

OUT = ROOT / "target" / "demo"
COMPS = [(0, "off"), (1, "paper (J2+J3)"), (2, "full (all joints)")]
PAPER = {"unc": (0.598, None, 1.557), "comp_max": 0.0803, "eta": (97.49, 92.91, 94.84)}


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    results = {}
    t0 = time.perf_counter()
    for hyd in (False, True):
        for code, name in COMPS:
            label = f"{'hydraulic' if hyd else 'ideal'} actuators, compensation {name}"
            results[(hyd, code)] = simulate_curve({"hydraulics": hyd, "compensation": code}, label)
    wall = time.perf_counter() - t0

    print("Table 6 — max |e| along B→C [mm] and reduction η [%] (LeachateRobot.fmu through fmpy)")
    print(f"{'actuators':<10} {'compensation':<18} {'X':>8} {'Y':>8} {'Z':>8}   {'η_X':>7} {'η_Y':>7} {'η_Z':>7}")
    for hyd in (False, True):
        unc = results[(hyd, 0)].max_abs_mm
        for code, name in COMPS:
            e = results[(hyd, code)].max_abs_mm
            eta = reduction(unc, e) if code else np.zeros(3)
            print(f"{'hydraulic' if hyd else 'ideal':<10} {name:<18} {e[0]:8.4f} {e[1]:8.4f} {e[2]:8.4f}   "
                  f"{eta[0]:7.2f} {eta[1]:7.2f} {eta[2]:7.2f}")
    print(f"(6 runs of 40 s simulated in {wall:.2f} s wall)")
    print()
    unc = results[(False, 0)].max_abs_mm
    paper = results[(False, 1)].max_abs_mm
    full_h = results[(True, 2)].max_abs_mm
    eta = reduction(unc, paper)
    dev = lambda got, want: 100.0 * (got - want) / want  # noqa: E731
    print("Against the paper (idealised Adams model, ideal actuators):")
    print(f"  uncompensated X {unc[0]:.3f} mm vs ≈{PAPER['unc'][0]} ({dev(unc[0], PAPER['unc'][0]):+.1f} %), "
          f"Z {unc[2]:.3f} mm vs {PAPER['unc'][2]} ({dev(unc[2], PAPER['unc'][2]):+.1f} %)")
    print(f"  paper compensator max {paper.max():.4f} mm vs {PAPER['comp_max']} "
          f"({dev(paper.max(), PAPER['comp_max']):+.1f} %): the residual the J4/J5 compliance leaves")
    print(f"  η_Z {eta[2]:.2f} % vs {PAPER['eta'][2]} %;  η_X {eta[0]:.2f} % vs {PAPER['eta'][0]} % "
          f"(here X is fully removed by J2+J3)")
    print(f"  Y: {unc[1]:.3f} mm uncompensated; the paper's Y above 0.5 mm cannot come from J2/J3 sag at a")
    print("  150 mm lateral offset, and its −0.96 mm Z at B needs a 62 % rise of the sag over 200 mm where")
    print("  gravity gives ≈ 20 % (docs/paper.md): those figures are not reproduced.")
    verdict = "holds" if (full_h <= 0.1).all() else "does NOT hold"
    print(f"With hydraulic actuators (valve lag, deadband, oil compressibility, leakage) the full compensator "
          f"gives max |e| = {full_h[0]:.4f} / {full_h[1]:.4f} / {full_h[2]:.4f} mm: the ±0.1 mm claim {verdict}.")

    fig, axes = plt.subplots(3, 1, figsize=(10, 10), sharex=True)
    for (hyd, code), r in results.items():
        style = "-" if hyd else "--"
        for ax in range(3):
            axes[ax].plot(r.distance_mm, r.error_mm[:, ax], style, label=r.label)
    for ax, name in enumerate("xyz"):
        axes[ax].set_ylabel(f"e_{name} [mm]")
        axes[ax].grid(True, alpha=0.3)
    axes[2].set_xlabel("distance from B along the line [mm]")
    axes[0].legend(fontsize=7, loc="best")
    fig.suptitle("TCP error along B→C (Fig 13), LeachateRobot.fmu via fmpy")
    fig.tight_layout()
    png = OUT / "fig13_errors.png"
    fig.savefig(png, dpi=110)
    print(f"\nwrote {png}")


if __name__ == "__main__":
    main()
