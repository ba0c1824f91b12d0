"""Monte Carlo of the compensator's model error: stiffness, mass and geometry scale
factors drawn together (normal or uniform, seeded), → distribution of max |e| per axis
and the probability of exceeding the 0.5 mm requirement.
Writes montecarlo.csv (one row per sample, with its seed and index), montecarlo.png and the
per-case results montecarlo.jsonl.
"""
import argparse
import pathlib

import numpy as np

from .common import common_args, run_study, write_csv

REQUIREMENT_MM = 0.5


def samples(n, seed, spread, distribution):
    rng = np.random.default_rng(seed)
    if distribution == "normal":
        f = 1.0 + spread * rng.standard_normal((n, 3))
    else:
        f = 1.0 + spread * rng.uniform(-1.0, 1.0, (n, 3))
    return np.clip(f, 0.1, 10.0)


def cases(n=200, seed=1, spread=0.10, distribution="normal", hydraulics=False, compensation=2):
    f = samples(n, seed, spread, distribution)
    return [{"id": f"mc{i}", "seed": seed, "sample": i,
             "params": {"hydraulics": hydraulics, "compensation": compensation,
                        "comp.stiffness_scale": float(s), "comp.mass_scale": float(m),
                        "comp.length_scale": float(g)}}
            for i, (s, m, g) in enumerate(f)]


def main(argv=None):
    p = common_args(argparse.ArgumentParser(prog="leachate-studies montecarlo", description=__doc__))
    p.add_argument("--samples", type=int, default=1000)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--spread", type=float, default=0.10, help="σ (normal) or half-width (uniform), relative")
    p.add_argument("--distribution", choices=["normal", "uniform"], default="normal")
    p.add_argument("--hydraulics", action="store_true")
    a = p.parse_args(argv)
    cs = cases(a.samples, a.seed, a.spread, a.distribution, a.hydraulics)
    res = run_study("montecarlo", cs, a)
    ok = [(c, r) for c, r in zip(cs, res) if r["status"] == "ok"]
    e = np.array([r["max_mm"] for _, r in ok]).reshape(-1, 3)
    rows = [[c["id"], c["seed"], c["sample"], c["params"]["comp.stiffness_scale"], c["params"]["comp.mass_scale"],
             c["params"]["comp.length_scale"], *r["max_mm"]] for c, r in ok]
    out = pathlib.Path(a.out)
    write_csv(out / "montecarlo.csv", ["id", "seed", "sample", "stiffness_scale", "mass_scale", "length_scale",
                                       "max_e_x_mm", "max_e_y_mm", "max_e_z_mm"], rows)
    worst = e.max(axis=1) if len(e) else np.zeros(0)
    p_exceed = float((worst > REQUIREMENT_MM).mean()) if len(e) else float("nan")
    print(f"Monte Carlo: {len(cs)} samples ({a.distribution}, spread {a.spread}, seed {a.seed}, "
          f"{'hydraulic' if a.hydraulics else 'ideal'} actuators), {len(ok)} ran")
    for i, ax in enumerate("XYZ"):
        if len(e):
            print(f"  max |e_{ax}|: median {np.median(e[:, i]):.4f} mm, 95 % {np.percentile(e[:, i], 95):.4f} mm, "
                  f"max {e[:, i].max():.4f} mm")
    print(f"  P(max |e| > {REQUIREMENT_MM} mm) = {p_exceed:.4f}"
          + (f"  (of the {len(ok)} samples that ran: {len(cs) - len(ok)} FAILED and are not counted)"
             if len(ok) < len(cs) else ""))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, name in enumerate("xyz"):
        ax.hist(e[:, i], bins=40, alpha=0.6, label=f"max |e_{name}|")
    ax.axvline(REQUIREMENT_MM, color="k", ls="--", label="requirement 0.5 mm")
    ax.set_xlabel("max |e| along B→C [mm]")
    ax.set_ylabel("samples")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "montecarlo.png", dpi=100)
    plt.close(fig)
    print(f"wrote {out / 'montecarlo.csv'} and montecarlo.png")
    return e, p_exceed, res.stats["wall_s"]
