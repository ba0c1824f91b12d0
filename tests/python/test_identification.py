"""In-situ identification (leachate-studies identify) through the real FMU on a 2-worker Dask
LocalCluster: the issue's acceptance, the intervals' coverage against the estimates' own
scatter, the twin's sensitivities against the FMU's deflections, the truth's long dynamic
settle against the twin's statics."""
import json

import numpy as np
import pytest

from leachate_studies import identification as ident
from leachate_studies.fmus import ROBOT_FMU

TRUTH = np.array([1.15, 0.85, 1.10, 0.90, 1.05])


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    """The study as its command runs it: 20 noise seeds, the paper preset, 10 µm noise."""
    out = tmp_path_factory.mktemp("identify")
    a = ident.parser().parse_args(["--truth-stiffness-scale", ",".join(map(str, TRUTH)), "--noise", "10e-6",
                                   "--seeds", "20", "--workers", "2", "--no-progress", "--out", str(out)])
    result = ident.run(a)
    return result, out


def test_every_estimate_is_within_5_percent_and_inside_its_interval(paper):
    r, out = paper
    est = np.array(r["stiffness_scale"])
    ci = np.array(r["stiffness_scale_ci99"])
    assert np.all(np.abs(est / TRUTH - 1.0) < 0.05), est
    assert np.all((ci[:, 0] <= TRUTH) & (TRUTH <= ci[:, 1])), (ci, TRUTH)
    every = np.array(r["estimates"])[:, :5]
    assert np.all(np.abs(every / TRUTH - 1.0) < 0.05), every
    # the file is strict JSON (no NaN or infinity) with the fields the issue names
    def refuse(word):
        raise ValueError(f"{word} in identification.json")
    on_disk = json.loads((out / "identification.json").read_text(), parse_constant=refuse)
    for key in ("stiffness_scale", "stiffness_scale_ci99", "line_max_e_identified_mm", "line_max_e_truth_mm",
                "line_max_e_nominal_mm", "plan", "noise_m"):
        assert key in on_disk, key
    assert not any(r["at_bound"]), r["at_bound"]
    assert (out / "identification.png").stat().st_size > 10_000


def test_the_identified_belief_compensates_as_well_as_the_truth(paper):
    r, _ = paper
    ident_mm, truth_mm, nominal_mm = (r["line_max_e_identified_mm"], r["line_max_e_truth_mm"],
                                      r["line_max_e_nominal_mm"])
    # (the issue asks 0.02 mm; the estimates are good to well under 1 %, and so is the line)
    assert abs(ident_mm - truth_mm) < 0.002, (ident_mm, truth_mm)
    # the beliefs reach the compensator: the nominal one, 15 % off at J1..J5, is visibly worse
    assert nominal_mm > truth_mm + 0.05, (nominal_mm, truth_mm)


def test_the_intervals_cover_at_their_rate_and_match_the_scatter_of_the_estimates(paper):
    r, _ = paper
    assert r["coverage"] >= 0.9, r["coverage"]
    every = np.array(r["estimates"])[:, :5]
    # the interval's half-width / t is the predicted σ of an estimate: the 20 seeds' spread agrees
    from scipy.stats import t
    dof = 3 * r["observations"] - len(r["parameters"])
    predicted = np.mean(np.array(r["ci99_half_width"])[:, :5], axis=0) / t.ppf(0.995, dof)
    spread = every.std(axis=0, ddof=1)
    assert np.all((0.5 * predicted < spread) & (spread < 2.0 * predicted)), (spread, predicted)
    # σ̂ from the residuals is the tracker's noise: the twin explains the readings
    assert np.all(np.abs(np.array(r["sigma_hat_m"]) / 10e-6 - 1.0) < 0.25), r["sigma_hat_m"]
    assert r["explained"] and all(r["converged"])


def test_the_truths_long_settle_reaches_the_twins_statics_and_the_plan_beats_random_poses(paper):
    r, _ = paper
    # every reading after a 20 s rest, hydraulic servos and all, within 1 µm of the static
    # equilibrium the FMU computes at initialisation (the noise is 10 µm)
    assert r["twin_vs_truth_max_m"] < 1e-6, r["twin_vs_truth_max_m"]
    plan = r["plan"]
    assert plan["chosen"]["log_det"] > plan["random"]["log_det"], plan
    assert len(plan["poses_rad"]) == 8 and r["readings"] == 8 * len(ident.LOADS)
    assert r["observations"] == r["readings"], "the paper preset's plan uses every reading"


def test_the_twins_sensitivities_are_the_fmus_deflections_along_its_kinematics():
    """∂tcp/∂s_i = ∂tcp/∂q_i · δ_i / s_i for springs δ_i = τ_i/(s_i k_i): the finite-difference
    sensitivity of a stiffness scale, against the FMU's own deflection output and the TCP's
    derivative by a joint target (two other sets of runs)."""
    from leachate_studies.runner import Runner
    spec = ident.Spec(ROBOT_FMU, lash=False)

    class A:
        workers, scheduler, fmu = 0, None, str(ROBOT_FMU)
    twin = ident.Twin(spec, A(), None)
    pose = spec.draw_poses(1, 3)
    theta = np.array([1.1, 0.9, 1.2, 0.8, 1.0])
    _, jac = twin.jacobians(theta, pose)
    jac = jac[0].reshape(len(ident.LOADS), 3, 5)
    runner = Runner(ROBOT_FMU)
    base = ident.twin_cases(spec, [theta], pose, "x")
    checked = 0
    for ell, case in enumerate(base):
        case["record"] = case["record"] + [f"deflection[{i}]" for i in range(1, 6)]
        tr = runner.run(case)["trace"]
        tcp = np.array([tr[c][0] for c in ("tcp.x", "tcp.y", "tcp.z")])
        delta = np.array([tr[f"deflection[{i}]"][0] for i in range(1, 6)])
        for i in range(5):
            if abs(delta[i]) < 1e-6:  # a joint this load leaves unloaded: nothing to compare
                continue
            h = 1e-6
            moved = dict(case, record=["tcp.x", "tcp.y", "tcp.z"])
            moved["params"] = dict(case["params"])
            moved["params"][f"q_target[{i + 1}]"] += h
            tm = runner.run(moved)["trace"]
            dq = (np.array([tm[c][0] for c in ("tcp.x", "tcp.y", "tcp.z")]) - tcp) / h
            want = dq * delta[i] / theta[i]
            got = jac[ell, :, i]
            assert np.linalg.norm(got - want) < 0.03 * np.linalg.norm(want) + 2e-8, (ell, i, got, want)
            checked += 1
    runner.close()
    assert checked >= 20, checked


def test_bad_options_are_refused_with_a_message_before_any_work(tmp_path, capsys):
    for argv, words in [(["--truth-stiffness-scale", "1,2"], "5 positive numbers"),
                        (["--truth-stiffness-scale", "1,1,1,-1,1"], "5 positive numbers"),
                        (["--truth-lash", "0,0,0,0,0.5"], "--truth-lash"),
                        (["--noise", "0"], "--noise"),
                        (["--truth-lash", "0,0,0,0,1e-3"], "J5 is a direct drive"),
                        (["--truth-lash", "a,b"], "comma-separated numbers"),
                        (["--truth-stiffness-scale", "20,1,1,1,1"], "must be in"),
                        (["--seeds", "0"], "--seeds must be at least 1"),
                        (["--poses", "0"], "--poses must be at least 1"),
                        (["--poses", "9", "--candidates", "8"], "cannot exceed"),
                        (["--resume"], "do not apply")]:
        a = ident.parser().parse_args(argv + ["--workers", "0", "--out", str(tmp_path)])
        with pytest.raises(SystemExit, match=words.replace("-", r"\-")):
            ident.run(a)


def test_with_the_realistic_preset_both_sided_readings_find_the_stiffnesses_and_the_backlash(tmp_path):
    """The realistic arm (friction, backlash, encoders, the servo's effects): what the README
    says the plan copes with. The twin knows the backlash only as parameters to estimate."""
    a = ident.parser().parse_args(["--preset", "realistic", "--workers", "2", "--no-progress", "--out", str(tmp_path)])
    r = ident.run(a)
    assert r["approach"] == "both" and len(r["parameters"]) == 9
    est, truth = np.array(r["estimates"][0]), np.array(r["truth"])
    # (the intervals are printed but not relied on: the twin leaves friction and the servo's
    # effects out, so the residuals are not noise and σ²(JᵀJ)⁻¹ promises nothing; the study
    # warns, below)
    # J4 is the weak one (its wrist torques are small); the others within 5 %, the backlash too
    strong = [0, 1, 2, 4, 5, 6, 7]
    assert np.all(np.abs(est[strong] / truth[strong] - 1.0) < 0.05), est
    # readings where friction can hold a joint on either flank are left out by the plan
    usable = np.array(r["plan"]["usable"])
    assert 0 < usable.sum() < usable.size
    # the identified belief (stiffness and play) compensates as the truth does, and far
    # better than the nominal belief, which knows no play
    assert abs(r["line_max_e_identified_mm"] - r["line_max_e_truth_mm"]) < 0.02, r
    assert r["line_max_e_nominal_mm"] > r["line_max_e_truth_mm"] + 0.5, r
    # what the twin leaves out (friction, encoders, the servo) shows in σ̂, and the study says so
    assert not r["explained"] and all(r["converged"])


def test_the_studys_preset_constants_are_the_models():
    """The study sets the realistic truth's backlash itself and drops readings by the joints'
    breakaway torques: both copied from the model's presets (config.rs), read here from it."""
    import math
    import re
    from conftest import ROOT
    text = (ROOT / "models" / "leachate-robot" / "src" / "config.rs").read_text()

    def const(name):
        body = re.search(rf"pub const {name}: [^=]+= (.*?);", text, re.S).group(1)
        return eval(body.replace("[", "(").replace("]", ")"), {"PI": math.pi})

    np.testing.assert_allclose(ident.PRESET_LASH, const("JOINT_LASH"), rtol=1e-15)
    np.testing.assert_allclose(ident.PRESET_BREAKAWAY,
                               np.array(const("JOINT_FRICTION")) * const("JOINT_BREAKAWAY_RATIO"), rtol=1e-15)
