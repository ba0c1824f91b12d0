"""In-situ identification (the paper's future work): the joint stiffnesses, and the reducers'
backlash where the plan can see it, found from noisy TCP measurements taken through the FMU
only, then given to the compensator.

The *truth* is an FMU instance whose joints differ from the nominal robot
(``--truth-stiffness-scale``, ``--truth-lash``, ``--preset``): the arm being commissioned. It is
driven as on the real arm: for each pose of the plan it is commanded there (``trajectory = 0``,
``compensation = 0``) and loaded with known tool forces one after another, and after each rest
of ``SETTLE_S`` its TCP is read as a laser tracker would (the mean over the last ``AVERAGE_S``,
plus Gaussian noise of ``--noise`` metres per coordinate, seeded by ``--seed``). With
``--approach both`` (the default with the realistic preset) every reading is taken twice, once
after approaching the pose from below and once from above, so that backlash and friction show
with both signs instead of biasing the estimate one way.

The *twin* is the same FMU with the nominal robot's kinematics and masses and a hypothesis of
the joint stiffnesses (and backlash): its static equilibrium at each pose and load, which the
FMU computes at initialisation, is the prediction of each reading. The estimator is
Gauss–Newton on the stiffness scales (and the backlash of J1–J4 with ``--lash``) with
finite-difference sensitivities through the twin, every twin run a case of ``run_cases`` (Dask,
like the other studies); its covariance σ̂²(JᵀJ)⁻¹ with σ̂ from the residuals gives 99 %
intervals (Student t).

The plan is chosen for identifiability before any measurement: ``--candidates`` poses drawn
inside the joint ranges (seeded by ``--plan-seed``), each with no load and ±``--load`` (300 N) along each world axis, and
``--poses`` of them taken greedily to maximise the determinant of the Fisher information
JᵀJ/σ² at the nominal robot (D-optimal). The study prints the plan's condition number and
predicted standard deviations, and those of the same number of poses taken at random.

Finally the paper line (``trajectory = 2``, compensation 2) is run on the truth with the
compensator given the nominal belief, the identified one and the truth.

Writes ``identification.json`` (estimates, 99 % intervals, the plan, the noise, the lines'
max |e|), ``identification.png`` and the truth's and the lines' case results (JSON lines).
"""
from __future__ import annotations

import argparse
import json
import pathlib
import time

import numpy as np

from .common import common_args

LOAD_N = 300.0  # N: the known tool loads by default (a force gauge or hanging weights)


def loads(f: float) -> list[tuple]:
    """No load, then ±f along each world axis (N)."""
    return [(0.0, 0.0, 0.0), (f, 0.0, 0.0), (-f, 0.0, 0.0), (0.0, f, 0.0), (0.0, -f, 0.0), (0.0, 0.0, f),
            (0.0, 0.0, -f)]


LOADS = loads(LOAD_N)
SETTLE_S = 20.0  # s at rest before a reading: the hydraulic arm comes within 0.7 µm of its statics (8 s leave 32 µm)
AVERAGE_S = 0.5  # s over which the tracker averages a reading
APPROACH_RAD = np.radians(0.2)  # the offset every joint approaches a pose from (beyond the 0.05° backlash)
APPROACH_S = 0.5  # s spent at the approach offset before moving to the pose
POSE_RANGE = 0.6  # poses are drawn in the middle 60 % of each joint's range
NOMINAL_NAMES = [f"joint[{i}].stiffness" for i in range(1, 6)]
LASH_JOINTS = [0, 1, 2, 3]  # reducers with play (J5 is a direct drive)
H_SCALE = 1e-4  # finite-difference step of a stiffness scale
H_LASH = 1e-3  # mrad, of a backlash (the estimator's unit of backlash: mrad, so that both kinds of
# parameter are of order 1 and the Fisher information's condition number means something)
STEP = 0.01
SCALE_RANGE = (0.1, 10.0)  # the stiffness scales searched
# the realistic preset's backlash (models/leachate-robot/src/config.rs, presets::JOINT_LASH):
# 0.05° for the worm gears of J1-J4, none for J5's direct drive
PRESET_LASH = np.array([np.radians(0.05)] * 4 + [0.0])
# and its joints' breakaway torques (presets::JOINT_FRICTION × JOINT_BREAKAWAY_RATIO), N·m
PRESET_BREAKAWAY = np.array([50.0, 10.0, 5.0, 2.0, 1.0]) * 1.5
# a reading is used for the backlash only where every joint with play is loaded onto a flank
# by LASH_MARGIN × its breakaway torque (or not at all: the two sides then average to its
# centre); between, friction holds the joint on whichever flank the approach left it
LASH_MARGIN = 3.0
EXPLAINED = 2.0  # σ̂ up to this many times the observations' noise: the twin explains the readings


def _targets(q) -> dict:
    return {f"q_target[{i + 1}]": float(q[i]) for i in range(5)}


def _force(f) -> dict:
    return {"F_tool.x": float(f[0]), "F_tool.y": float(f[1]), "F_tool.z": float(f[2])}


class Spec:
    """The nominal robot as the FMU declares it, and the estimated parameters."""

    def __init__(self, fmu, lash: bool, load: float = LOAD_N):
        from fmpy import read_model_description
        md = read_model_description(str(fmu))
        start = {v.name: v.start for v in md.modelVariables}
        self.k_nominal = np.array([float(start[n]) for n in NOMINAL_NAMES])
        self.ranges = np.array([[float(start[f"joint[{i}].min"]), float(start[f"joint[{i}].max"])]
                                for i in range(1, 6)])
        self.lash = lash
        self.loads = loads(load)
        self.names = [f"stiffness_scale[{i}]" for i in range(1, 6)] + \
            ([f"lash[{j + 1}] (mrad)" for j in LASH_JOINTS] if lash else [])
        self.steps = np.array([H_SCALE] * 5 + ([H_LASH] * len(LASH_JOINTS) if lash else []))
        self.nominal = np.array([1.0] * 5 + ([0.0] * len(LASH_JOINTS) if lash else []))

    def bounds(self):
        """The search range: stiffness scales in SCALE_RANGE (the study's choice, ten times
        either way), the backlash in [0, 100] mrad (what the FMU accepts)."""
        lo = np.array([SCALE_RANGE[0]] * 5 + [0.0] * (len(self.nominal) - 5))
        hi = np.array([SCALE_RANGE[1]] * 5 + [100.0] * (len(self.nominal) - 5))
        return lo, hi

    def project(self, theta):
        """Hypotheses inside the search range."""
        lo, hi = self.bounds()
        return np.clip(theta, lo, hi)

    def robot(self, theta) -> dict:
        """The FMU's parameters of a robot with these stiffness scales (and backlash)."""
        p = {n: float(k * s) for n, k, s in zip(NOMINAL_NAMES, self.k_nominal, theta[:5])}
        lash = np.zeros(5)
        if self.lash:
            lash[LASH_JOINTS] = np.clip(1e-3 * np.asarray(theta[5:]), 0.0, 0.1)
        p.update({f"joint[{i + 1}].lash": float(lash[i]) for i in range(5)})
        return p

    def draw_poses(self, n: int, seed: int) -> np.ndarray:
        lo, hi = self.ranges[:, 0], self.ranges[:, 1]
        mid, half = 0.5 * (lo + hi), 0.5 * POSE_RANGE * (hi - lo)
        return mid + half * np.random.default_rng(seed).uniform(-1.0, 1.0, (n, 5))


# -- the twin: static equilibria of a hypothesis --------------------------------------------

def twin_cases(spec: Spec, thetas, poses, tag: str) -> list[dict]:
    """One case per hypothesis × pose × load: the FMU initialises at the static equilibrium
    (the paper preset: no friction), and one doStep reads it."""
    cases = []
    for h, theta in enumerate(thetas):
        robot = spec.robot(theta)
        for p, q in enumerate(poses):
            for ell, f in enumerate(spec.loads):
                cases.append({"id": f"{tag}/{h}/{p}/{ell}", "stop": STEP, "step": STEP, "trace": 1,
                              "record": ["tcp.x", "tcp.y", "tcp.z", *(f"deflection[{i}]" for i in range(1, 6))],
                              "params": {"trajectory": 0, "compensation": 0, "preset": 0, "hydraulics": False,
                                         **robot, **_targets(q), **_force(f)}})
    return cases


class Twin:
    def __init__(self, spec: Spec, a, client):
        self.spec, self.a, self.client = spec, a, client
        self.runs, self.wall = 0, 0.0

    def predict(self, thetas, poses) -> np.ndarray:
        """TCP (m) of each hypothesis at each pose and load: (hypotheses, poses, loads, 3)."""
        from .cluster import run_cases
        thetas = np.atleast_2d(thetas)
        cases = twin_cases(self.spec, thetas, poses, "twin")
        t0 = time.perf_counter()
        res = run_cases(cases, workers=self.a.workers, scheduler=self.a.scheduler, progress=False,
                        fmu=self.a.fmu, client=self.client, batch_size=200)
        self.wall += time.perf_counter() - t0
        self.runs += len(cases)
        bad = [r for r in res if r["status"] != "ok"]
        if bad:
            raise RuntimeError(f"{len(bad)} twin case(s) failed, the first: {bad[0]['id']}: {bad[0]['error']}")
        y = np.array([[r["trace"][c][0] for c in ("tcp.x", "tcp.y", "tcp.z")] for r in res])
        shape = (len(thetas), len(poses), len(self.spec.loads))
        deflection = np.array([[r["trace"][f"deflection[{i}]"][0] for i in range(1, 6)] for r in res]).reshape(*shape, 5)
        # the joints' torques where the hypothesis has no backlash (θ − q = τ/k)
        self.last_torque = deflection * (self.spec.k_nominal * thetas[:, :5])[:, None, None, :]
        return y.reshape(*shape, 3)

    def jacobians(self, thetas, poses):
        """Predictions at each hypothesis and their forward-difference sensitivities:
        (hypotheses, poses·loads·3) and (hypotheses, poses·loads·3, parameters)."""
        thetas = np.atleast_2d(thetas)
        p = thetas.shape[1]
        _, hi = self.spec.bounds()
        # forward differences, backward at the upper end of the range (where the FMU's
        # parameter would be clipped and the column lost)
        steps = np.where(thetas + self.spec.steps > hi, -1.0, 1.0) * self.spec.steps
        every = []
        for t, h in zip(thetas, steps):
            every.append(t)
            every += [t + h[k] * np.eye(p)[k] for k in range(p)]
        y = self.predict(np.array(every), poses).reshape(len(thetas), p + 1, -1)
        jac = (y[:, 1:, :] - y[:, :1, :]) / steps[:, :, None]
        return y[:, 0, :], np.transpose(jac, (0, 2, 1))


# -- the truth: the arm being commissioned ------------------------------------------------

def truth_case(spec: Spec, truth: dict, pose, index: int, both: bool, preset: int) -> dict:
    """One pose of the plan on the truth: the loads one after another, each read after a rest
    (from below and, with ``both``, from above)."""
    sides = [("below", -1.0), ("above", 1.0)] if both else [("below", -1.0)]
    events, windows, t = [], {}, 0.0
    for ell, f in enumerate(spec.loads):
        for name, sign in sides:
            events.append((round(t, 6), {**_force(f), **_targets(pose + sign * APPROACH_RAD)}))
            events.append((round(t + APPROACH_S, 6), _targets(pose)))
            t += APPROACH_S + SETTLE_S
            windows[f"{ell}/{name}"] = [round(t - AVERAGE_S, 6), round(t, 6)]
    return {"id": f"truth/{index}", "stop": round(t + STEP, 6), "step": STEP, "events": events, "windows": windows,
            "stats": ["mean"], "record": ["tcp.x", "tcp.y", "tcp.z"], "trace": 0,
            "params": {"trajectory": 0, "compensation": 0, "preset": preset, "hydraulics": True, **truth,
                       **_targets(pose - APPROACH_RAD)}}


def measure(spec: Spec, truth: dict, poses, both: bool, preset: int, a, client, results: pathlib.Path):
    """The noise-free readings of the truth, (poses, loads, sides, 3) in m, and the cost."""
    from .cluster import describe_run, run_cases
    cases = [truth_case(spec, truth, q, i, both, preset) for i, q in enumerate(poses)]
    res = run_cases(cases, workers=a.workers, scheduler=a.scheduler, progress=not a.no_progress, fmu=a.fmu,
                    client=client, results=results, batch_size=1)
    bad = [r for r in res if r["status"] != "ok"]
    if bad:
        raise RuntimeError(f"truth case {bad[0]['id']} failed: {bad[0]['error']}")
    sides = ["below", "above"] if both else ["below"]
    y = np.array([[[[r["stats"][f"{ell}/{s}"][c]["mean"] for c in ("tcp.x", "tcp.y", "tcp.z")] for s in sides]
                   for ell in range(len(spec.loads))] for r in res])
    return y, describe_run(res), res


# -- the plan -------------------------------------------------------------------------------

def plan_quality(jac: np.ndarray, noise: float) -> dict:
    """Condition number of the Fisher information JᵀJ/σ² and the predicted σ of each parameter."""
    fisher = jac.T @ jac / noise**2
    w = np.linalg.eigvalsh(fisher)
    if not w[0] > 1e-12 * w[-1]:  # some parameter (combination) the plan cannot see
        return {"condition": float("inf"), "sigma": [float("inf")] * len(w), "log_det": float("-inf")}
    cov = np.linalg.inv(fisher)
    return {"condition": float(w[-1] / w[0]), "sigma": np.sqrt(np.diag(cov)).tolist(),
            "log_det": float(np.linalg.slogdet(fisher)[1])}


def choose_plan(spec: Spec, twin: Twin, n_poses: int, candidates: int, seed: int, noise: float, sides: int,
                friction: bool = True):
    """Greedy D-optimal choice of ``n_poses`` of ``candidates`` drawn poses (each with every
    load, its observation the mean of ``sides`` readings): maximise log det of the Fisher information at the nominal
    robot, one pose at a time."""
    cand = spec.draw_poses(candidates, seed)
    _, jac = twin.jacobians(spec.nominal, cand)
    torque = np.abs(twin.last_torque[0])  # at the nominal robot (the first hypothesis), no backlash
    usable = np.ones(torque.shape[:2], dtype=bool)
    if spec.lash:
        lashed = torque[:, :, LASH_JOINTS]
        # (without friction in the truth a joint with any torque lies on its flank, as in the
        # twin; "not at all": below what the FMU's backlash law itself counts as zero torque)
        margin = LASH_MARGIN * PRESET_BREAKAWAY[LASH_JOINTS] * friction
        usable = np.all((lashed >= margin) | (lashed < 1e-6), axis=2)
    rows = jac[0].reshape(candidates, len(spec.loads), 3, -1) * usable[:, :, None, None]
    rows = rows.reshape(candidates, len(spec.loads) * 3, -1)
    noise = noise / np.sqrt(sides)  # an observation is the mean of a pose's readings from each side
    p = rows.shape[2]
    chosen: list[int] = []
    fisher = 1e-12 * np.eye(p) * np.max(np.abs(rows)) ** 2
    for _ in range(n_poses):
        best, best_val = -1, -np.inf
        for i in range(candidates):
            if i in chosen:
                continue
            val = np.linalg.slogdet(fisher + rows[i].T @ rows[i])[1]
            if val > best_val:
                best, best_val = i, val
        chosen.append(best)
        fisher = fisher + rows[best].T @ rows[best]
    rand = np.random.default_rng(seed + 1).choice(candidates, n_poses, replace=False)
    return cand[chosen], usable[chosen], {
        "method": f"greedy D-optimal: {n_poses} of {candidates} poses drawn uniformly in the middle "
                  f"{POSE_RANGE:.0%} of each joint's range (plan seed {seed}), each with the {len(spec.loads)} loads",
        "poses_rad": cand[chosen].tolist(),
        "loads_N": [list(f) for f in spec.loads],
        "usable": usable[chosen].tolist(),
        "rule": (f"a reading is used when each of J{', J'.join(str(j + 1) for j in LASH_JOINTS)} is loaded by at least "
                 f"{LASH_MARGIN:g} × its breakaway torque or not at all" if spec.lash and friction
                 else "every reading is used"),
        "chosen": plan_quality(rows[chosen].reshape(-1, p), noise),
        "random": plan_quality(rows[rand].reshape(-1, p), noise),
    }


# -- the estimator ----------------------------------------------------------------------------

def t_quantile(p: float, dof: int) -> float:
    from scipy.stats import t
    return float(t.ppf(p, dof))


def estimate(spec: Spec, twin: Twin, poses, observed: np.ndarray, usable=None, evaluations: int = 30):
    """Gauss–Newton for every row of ``observed`` (seeds × poses·loads·3, m) at once, on the
    readings ``usable`` (poses × loads, default all), each step halved until it lowers the sum
    of squares and kept inside the parameters' bounds; returns the estimates, the half-widths of
    their 99 % intervals, σ̂, the twin evaluations taken and which seeds converged."""
    keep = np.repeat(np.ones((len(poses), len(spec.loads)), dtype=bool) if usable is None else usable, 3).reshape(-1)
    observed = observed[:, keep]
    n_seeds, p = len(observed), len(spec.nominal)
    theta = np.tile(spec.nominal, (n_seeds, 1)).astype(float)  # the accepted estimates
    step = np.zeros_like(theta)
    frac = np.ones(n_seeds)
    cost = np.full(n_seeds, np.inf)
    jac_at = np.zeros((n_seeds, observed.shape[1], p))
    resid = np.zeros_like(observed)
    done = np.zeros(n_seeds, dtype=bool)
    taken = 0
    for taken in range(1, evaluations + 1):
        trial = np.where(done[:, None], theta, spec.project(theta + frac[:, None] * step))
        y, jac = twin.jacobians(trial, poses)
        y, jac = y[:, keep], jac[:, keep, :]
        for s in np.flatnonzero(~done):
            r = observed[s] - y[s]
            c = float(r @ r)
            if c <= cost[s] * (1.0 + 1e-12):  # accepted: the next step from here
                theta[s], cost[s], jac_at[s], resid[s], frac[s] = trial[s], c, jac[s], r, 1.0
                step[s] = np.linalg.lstsq(jac[s], r, rcond=None)[0]
                # what of the step the range lets it take: a thousandth of the difference step
                moved = spec.project(theta[s] + step[s]) - theta[s]
                done[s] = np.max(np.abs(moved) / spec.steps) < 1e-3
            else:  # the full step overshot: half of it from the accepted estimate
                frac[s] *= 0.5
                done[s] = frac[s] < 1e-6
        if done.all():
            break
    n = observed.shape[1]
    sigma = np.sqrt(np.sum(resid**2, axis=1) / (n - p))
    tq = t_quantile(0.995, n - p)
    half = np.array([tq * sigma[s] * np.sqrt(np.diag(np.linalg.pinv(jac_at[s].T @ jac_at[s]))) for s in range(n_seeds)])
    converged = np.array([np.max(np.abs(spec.project(theta[s] + step[s]) - theta[s]) / spec.steps) < 1e-3
                          for s in range(n_seeds)])
    lo, hi = spec.bounds()
    at_bound = (theta <= lo) | (theta >= hi)
    return theta, half, sigma, taken, converged, at_bound


# -- the paper line with three beliefs --------------------------------------------------------

def line_cases(spec: Spec, truth: dict, preset: int, beliefs: dict) -> list[dict]:
    cases = []
    for name, (k, lash) in beliefs.items():
        params = {"trajectory": 2, "compensation": 2, "preset": preset, "hydraulics": True, **truth,
                  **{f"comp.stiffness[{i + 1}]": float(k[i]) for i in range(5)},
                  **{f"comp.lash[{i + 1}]": float(lash[i]) for i in range(5)}}
        cases.append({"id": f"line/{name}", "params": params, "record": ["tcp_error.x", "tcp_error.y", "tcp_error.z",
                                                                        "tcp_ref.x"], "trace": 10})
    return cases


def parse_values(text: str, what: str) -> np.ndarray:
    try:
        return np.array([float(x) for x in text.split(",")])
    except ValueError:
        raise SystemExit(f"leachate-studies identify: {what} needs comma-separated numbers, got '{text}'") from None


def parse_scales(text: str, n: int, what: str) -> np.ndarray:
    v = parse_values(text, what)
    if len(v) != n or not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise SystemExit(f"leachate-studies identify: {what} needs {n} positive numbers, got '{text}'")
    return v


def run(a) -> dict:
    """The whole study for the parsed options ``a``; returns what identification.json holds."""
    from .cluster import connect, run_cases
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    preset = {"paper": 0, "realistic": 1}[a.preset]
    truth_scale = parse_scales(a.truth_stiffness_scale, 5, "--truth-stiffness-scale")
    lo, hi = SCALE_RANGE
    if not np.all((lo <= truth_scale) & (truth_scale <= hi)):
        raise SystemExit(f"leachate-studies identify: --truth-stiffness-scale values must be in [{lo:g}, {hi:g}] "
                         f"(the range the estimator searches)")
    for name, value, least in (("--seeds", a.seeds, 1), ("--seed", a.seed, 0), ("--candidates", a.candidates, 1),
                               ("--poses", a.poses, 1)):
        if value < least:
            raise SystemExit(f"leachate-studies identify: {name} must be at least {least}, got {value}")
    if a.poses > a.candidates:
        raise SystemExit(f"leachate-studies identify: --poses ({a.poses}) cannot exceed --candidates ({a.candidates})")
    if a.resume or a.step is not None or a.batch is not None:
        raise SystemExit("leachate-studies identify: --resume, --step and --batch do not apply to this study "
                         "(its rounds of twin runs depend on each other; its rests and readings set their own steps)")
    lash = a.lash if a.lash is not None else (a.preset == "realistic" or a.truth_lash is not None)
    if a.noise <= 0 or not np.isfinite(a.noise):
        raise SystemExit("leachate-studies identify: --noise must be positive (the intervals need a noise)")
    if not (np.isfinite(a.load) and 0.0 < a.load <= 5000.0):
        raise SystemExit("leachate-studies identify: --load must be in (0, 5000] N")
    spec = Spec(a.fmu, lash, a.load)
    truth = {n: float(k * s) for n, k, s in zip(NOMINAL_NAMES, spec.k_nominal, truth_scale)}
    if a.truth_lash is not None:
        tl = parse_values(a.truth_lash, "--truth-lash")
        if len(tl) != 5 or not np.all((tl >= 0) & (tl <= 0.1)):
            raise SystemExit("leachate-studies identify: --truth-lash needs 5 values in [0, 0.1] rad")
        if tl[4] != 0.0:
            raise SystemExit("leachate-studies identify: --truth-lash: J5 is a direct drive without a reducer, "
                             "so the twin has no play there to estimate; give it 0")
        truth.update({f"joint[{i + 1}].lash": float(tl[i]) for i in range(5)})
    else:
        tl = _preset_lash(preset)
        truth.update({f"joint[{i + 1}].lash": float(tl[i]) for i in range(5)})
    both = a.approach == "both" or (a.approach == "auto" and preset == 1)
    sides = 2 if both else 1
    seeds = list(range(a.seed, a.seed + a.seeds))
    client = cluster = None
    t_start = time.perf_counter()
    if a.workers > 0 or a.scheduler:
        client, cluster = connect(a.workers, a.scheduler)
    try:
        twin = Twin(spec, a, client)
        t0 = time.perf_counter()
        poses, usable, plan = choose_plan(spec, twin, a.poses, a.candidates, a.plan_seed, a.noise, sides,
                                          friction=preset == 1)
        n_obs, p = 3 * int(usable.sum()), len(spec.nominal)
        if n_obs <= p or plan["chosen"]["condition"] > 1e12:
            raise SystemExit(f"leachate-studies identify: the plan's {n_obs} observations cannot determine the {p} "
                             f"parameters (condition {plan['chosen']['condition']:.3g}): take more --poses")
        plan_s = time.perf_counter() - t0
        t0 = time.perf_counter()
        clean, truth_run, _ = measure(spec, truth, poses, both, preset, a, client, out / "identify-truth.jsonl")
        truth_s = time.perf_counter() - t0
        # every reading with its own tracker noise; an observation is the mean of a pose and
        # load's readings from each side (from below only: the one reading)
        noisy = np.array([(clean + a.noise * np.random.default_rng(s).standard_normal(clean.shape)).mean(axis=2)
                          .reshape(-1) for s in seeds])
        runs0, twin0 = twin.runs, twin.wall
        t0 = time.perf_counter()
        theta, half, sigma, iters, converged, at_bound = estimate(spec, twin, poses, noisy, usable)
        estimate_s = time.perf_counter() - t0
        est_runs = twin.runs - runs0
        # the truth's own readings vs the twin at the truth: what the twin cannot explain
        true_theta = np.concatenate([truth_scale, 1e3 * tl[LASH_JOINTS] if lash else []])
        at_truth = twin.predict(true_theta, poses)[0]
        model_gap = np.abs(clean - at_truth[:, :, None, :]).max()
        model_gap_mean = np.abs(clean.mean(axis=2) - at_truth)[usable].max()
        lo, hi = theta - half, theta + half
        cover = (lo <= true_theta) & (true_theta <= hi)
        # the line with three beliefs (the first seed's estimate)
        k_est = spec.k_nominal * theta[0, :5]
        lash_true = tl
        lash_est = np.zeros(5)
        if lash:
            lash_est[LASH_JOINTS] = np.clip(1e-3 * theta[0, 5:], 0.0, 0.1)
        beliefs = {"nominal": (spec.k_nominal, np.zeros(5)), "identified": (k_est, lash_est),
                   "truth": (spec.k_nominal * truth_scale, lash_true)}
        t0 = time.perf_counter()
        lines = run_cases(line_cases(spec, truth, preset, beliefs), workers=a.workers, scheduler=a.scheduler,
                          progress=False, fmu=a.fmu, client=client, results=out / "identify-line.jsonl")
        line_s = time.perf_counter() - t0
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    bad = [r for r in lines if r["status"] != "ok"]
    if bad:
        raise RuntimeError(f"line case {bad[0]['id']} failed: {bad[0]['error']}")
    line_max = {r["id"].split("/")[1]: float(np.max(r["max_mm"])) for r in lines}
    result = {
        "preset": a.preset, "noise_m": a.noise, "seeds": seeds, "approach": "both" if both else "below",
        "parameters": spec.names,
        "truth": true_theta.tolist(),
        "stiffness_scale": theta[0, :5].tolist(),
        "stiffness_scale_ci99": [[float(lo[0, i]), float(hi[0, i])] for i in range(5)],
        "estimates": theta.tolist(), "ci99_half_width": half.tolist(), "sigma_hat_m": sigma.tolist(),
        "coverage": float(cover.mean()), "covered": cover.tolist(),
        "evaluations": iters, "converged": converged.tolist(),
        # an estimate on the edge of the search range: its interval is not a valid one
        "at_bound": [[spec.names[i] for i in np.flatnonzero(row)] for row in at_bound],
        # an observation's noise is the tracker's over √(readings averaged); a σ̂ far above it
        # says the twin does not explain the readings (what a commissioning engineer can see)
        "sigma_expected_m": a.noise / np.sqrt(sides),
        "explained": bool(np.all(sigma <= EXPLAINED * a.noise / np.sqrt(sides))),
        "twin_vs_truth_max_m": float(model_gap),
        "twin_vs_truth_observed_max_m": float(model_gap_mean),
        "line_max_e_nominal_mm": line_max["nominal"],
        "line_max_e_identified_mm": line_max["identified"],
        "line_max_e_truth_mm": line_max["truth"],
        "line_max_mm": {r["id"].split("/")[1]: r["max_mm"] for r in lines},
        "plan": plan,
        "readings": int(clean.size // 3), "observations": int(usable.sum()), "load_N": a.load,
        "cost": {"plan_s": plan_s, "truth_s": truth_s, "truth_run": truth_run, "estimate_s": estimate_s,
                 "estimate_twin_runs": est_runs, "line_s": line_s, "total_s": time.perf_counter() - t_start,
                 "twin_runs": twin.runs},
    }
    if lash:
        result["lash_rad"] = (1e-3 * theta[0, 5:]).tolist()
        result["lash_ci99"] = [[1e-3 * float(lo[0, 5 + i]), 1e-3 * float(hi[0, 5 + i])] for i in range(len(LASH_JOINTS))]
    (out / "identification.json").write_text(json.dumps(result, indent=1))
    _plot(out / "identification.png", result, lines)
    return result


def _preset_lash(preset: int) -> np.ndarray:
    """The truth's backlash when --truth-lash is not given: the preset's (none for paper);
    the study sets it on the truth explicitly, so it is what this says."""
    return PRESET_LASH.copy() if preset == 1 else np.zeros(5)


def _plot(path, result, lines):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(13, 4.5))
    est = np.array(result["stiffness_scale"])
    ci = np.array(result["stiffness_scale_ci99"])
    x = np.arange(1, 6)
    ax1.errorbar(x, est, yerr=[est - ci[:, 0], ci[:, 1] - est], fmt="o", capsize=5, label="identified, 99 % interval")
    ax1.plot(x, result["truth"][:5], "k_", ms=25, mew=2, label="truth")
    ax1.axhline(1.0, color="grey", ls=":", label="nominal belief")
    ax1.set_xticks(x, [f"J{i}" for i in x])
    ax1.set_ylabel("joint stiffness / nominal")
    ax1.set_title(f"identified from {result['readings']} readings, noise {result['noise_m'] * 1e6:g} µm")
    ax1.legend()
    for r in lines:
        tr = r["trace"]
        e = np.abs(np.column_stack([tr["tcp_error.x"], tr["tcp_error.y"], tr["tcp_error.z"]])).max(axis=1) * 1e3
        ax2.plot((np.asarray(tr["tcp_ref.x"]) - 2.656) * 1e3, e, label=f"belief: {r['id'].split('/')[1]}")
    ax2.set_xlabel("distance along B→C [mm]")
    ax2.set_ylabel("max over X, Y, Z of |e| [mm]")
    ax2.set_title(f"the paper line, compensation 2 ({result['preset']} preset)")
    ax2.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def parser():
    p = common_args(argparse.ArgumentParser(prog="leachate-studies identify", description=__doc__,
                                            formatter_class=argparse.RawDescriptionHelpFormatter))
    p.add_argument("--truth-stiffness-scale", default="1.15,0.85,1.10,0.90,1.05",
                   help="the arm's joint stiffnesses relative to the nominal robot, J1..J5")
    p.add_argument("--truth-lash", default=None,
                   help="the arm's backlash, J1..J5 in rad (default: the preset's, none for paper)")
    p.add_argument("--noise", type=float, default=10e-6, help="tracker noise, m per coordinate (default 10 µm)")
    p.add_argument("--seed", type=int, default=1, help="noise seed (of the first of --seeds runs)")
    p.add_argument("--seeds", type=int, default=1, help="noise realisations estimated (coverage of the intervals)")
    p.add_argument("--preset", choices=["paper", "realistic"], default="paper")
    p.add_argument("--load", type=float, default=LOAD_N, help=f"the known tool loads, N (default {LOAD_N:g})")
    p.add_argument("--poses", type=int, default=8)
    p.add_argument("--candidates", type=int, default=60)
    p.add_argument("--plan-seed", type=int, default=0)
    p.add_argument("--approach", choices=["auto", "below", "both"], default="auto",
                   help="read each pose after approaching it from below only, or from both sides "
                        "(auto: both with the realistic preset)")
    lash = p.add_mutually_exclusive_group()
    lash.add_argument("--lash", dest="lash", action="store_true", default=None,
                      help="estimate the backlash of J1-J4 too (default with the realistic preset or --truth-lash)")
    lash.add_argument("--no-lash", dest="lash", action="store_false")
    return p


def main(argv=None):
    a = parser().parse_args(argv)
    r = run(a)
    print(f"identification ({a.preset} preset, noise {a.noise * 1e6:g} µm, {r['readings']} readings at "
          f"{a.poses} poses, approach {r['approach']}): {r['evaluations']} Gauss-Newton evaluations, "
          f"{sum(r['converged'])} of {len(r['converged'])} converged")
    ch, rd = r["plan"]["chosen"], r["plan"]["random"]
    print(f"  plan ({r['plan']['method']}): log det of the Fisher information {ch['log_det']:.1f} (as many random "
          f"poses: {rd['log_det']:.1f}), condition {ch['condition']:.3g} ({rd['condition']:.3g}), largest predicted "
          f"σ {max(ch['sigma']):.3g} ({max(rd['sigma']):.3g}); {r['plan']['rule']}")
    for i, name in enumerate(r["parameters"]):
        est, half = r["estimates"][0][i], r["ci99_half_width"][0][i]
        lo, hi = est - half, est + half
        print(f"  {name:<20} truth {r['truth'][i]:.6g}  estimate {est:.6g}  99 % [{lo:.6g}, {hi:.6g}]")
    if len(r["seeds"]) > 1:
        print(f"  coverage of the 99 % intervals over {len(r['seeds'])} seeds: {r['coverage']:.3f}")
    if not r["explained"]:
        print(f"  WARNING: the residuals' σ̂ ({max(r['sigma_hat_m']) * 1e6:.1f} µm) is more than {EXPLAINED:g} × the "
              f"observations' noise ({r['sigma_expected_m'] * 1e6:.1f} µm): the twin does not explain the readings "
              f"(friction, backlash, loads the servos cannot hold); the estimates are biased by what it leaves out")
    if any(r["at_bound"]):
        print(f"  WARNING: estimates on the edge of the search range (their intervals mean nothing): "
              f"{sorted({n for row in r['at_bound'] for n in row})}")
    if not all(r["converged"]):
        print(f"  WARNING: {len(r['converged']) - sum(r['converged'])} estimate(s) did not converge in "
              f"{r['evaluations']} evaluations")
    print(f"  twin at the truth vs the truth's noise-free readings: {r['twin_vs_truth_max_m'] * 1e6:.3f} µm at most "
          f"({r['twin_vs_truth_observed_max_m'] * 1e6:.3f} µm in the {r['observations']} observations used)")
    print(f"  the line's max |e|: nominal belief {r['line_max_e_nominal_mm']:.4f} mm, identified "
          f"{r['line_max_e_identified_mm']:.4f} mm, truth {r['line_max_e_truth_mm']:.4f} mm")
    c = r["cost"]
    print(f"  cost: plan {c['plan_s']:.1f} s, truth {c['truth_s']:.1f} s ({c['truth_run']}), estimate "
          f"{c['estimate_s']:.1f} s ({c['estimate_twin_runs']} twin runs), line {c['line_s']:.1f} s, "
          f"total {c['total_s']:.1f} s")
    print(f"wrote {pathlib.Path(a.out) / 'identification.json'} and identification.png")
    return r
