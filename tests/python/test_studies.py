"""Each study at small size on a real 2-worker Dask LocalCluster (loopback), checked for
physical sense (Table 7 runs on a hand-started cluster in test_cluster.py)."""
import numpy as np
import pytest

from leachate_studies import calibration, clog_coupling, error_budget, montecarlo, run_cases, table8


@pytest.fixture(scope="module")
def cluster():
    from dask.distributed import LocalCluster
    c = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None, host="127.0.0.1")
    yield c.scheduler_address
    c.close()


def test_montecarlo_is_reproducible_from_its_seed(cluster):
    cases = montecarlo.cases(n=6, seed=7, spread=0.1)
    again = montecarlo.cases(n=6, seed=7, spread=0.1)
    assert cases == again
    a = run_cases(cases, scheduler=cluster, progress=False)
    b = run_cases(cases, scheduler=cluster, progress=False)
    assert [r["max_mm"] for r in a] == [r["max_mm"] for r in b]
    assert all(max(r["max_mm"]) > 0 for r in a)


def test_tool_force_feedforward_beats_full_compensation_under_the_200N_step(cluster):
    cases = [c for c in table8.cases(stop=20.0) if c["id"].startswith("B step/ideal")]
    res = run_cases(cases, scheduler=cluster, progress=False)
    settled = {r["id"]: table8.summarise(r)[2] for r in res}
    comp2, comp3 = settled["B step/ideal/2"], settled["B step/ideal/3"]
    assert comp2[0] > 0.3 and comp2[2] > 0.3, comp2  # 200 N pushes the tool back by ~0.5 mm
    assert comp3.max() < 0.01 * comp2.max(), (comp2, comp3)


def _clog_law():
    """The clog's force law, written here from its documented equations, with the start
    values read from the ClogContact FMU's modelDescription.xml (x_clog as the study sets it)."""
    from fmpy import read_model_description
    from leachate_studies import CLOG_FMU
    md = read_model_description(str(CLOG_FMU))
    p = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type == "Real"}
    p.update(clog_coupling.PARAMETERS["clog"])

    def intact(x, v):
        d = x - p["x_clog"]
        return np.where(d > 0, np.maximum(0.0, p["stiffness"] * d + p["damping"] * v), 0.0)

    def sliding(x, v):
        d = x - p["x_clog"]
        inside = (d > 0) & (d < p["length"])
        return np.where(inside, p["friction_force"] * np.tanh(v / p["friction_velocity"]), 0.0)
    return p, intact, sliding


def test_coupled_run_breaks_through_where_the_contact_law_says(tmp_path):
    rows, peak, broke_at = clog_coupling.coupled_run(stop=12.0)
    p, intact, sliding = _clog_law()
    t, x, v, force = rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3]
    h = t[1] - t[0]
    # the clog steps from the robot's outputs at row k and returns the force of row k + 1
    law = intact(x[:-1], v[:-1])
    k = int(np.argmax(law >= p["breakthrough_force"]))
    assert law[k] >= p["breakthrough_force"] > law[:k].max()
    assert broke_at == pytest.approx(t[k] + h, abs=1e-9)
    assert peak == pytest.approx(law[k], rel=1e-12)
    np.testing.assert_allclose(-force[1:k + 1], law[:k], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(-force[k + 1:], sliding(x[k:-1], v[k:-1]), rtol=1e-12, atol=1e-9)
    # contact starts when the tool reaches the face; with 1 mm to go at ~1 cm/s to 200 N,
    # the clog breaks well inside half a second of the first touch
    touch = t[int(np.argmax(x > p["x_clog"]))]
    assert 9.0 < touch < broke_at < touch + 0.5


def test_calibration_residual_and_temperature_drift_cost_what_they_should(cluster):
    cases = [c for c in calibration.cases() if c["id"].split("/")[1] == "2"
             and c["id"].split("/")[2] in ("0.0", "0.05", "-0.1", "20.0", "40.0", "60.0")]
    res = run_cases(cases, scheduler=cluster, progress=False)
    z = {c["id"]: r["max_mm"][2] for c, r in zip(cases, res)}
    # a teach-in residual r leaves |r| of Z error with the exact full compensator
    assert z["calibration/2/0.0"] < 0.001
    assert abs(z["calibration/2/0.05"] - 0.05) < 0.005
    assert abs(z["calibration/2/-0.1"] - 0.10) < 0.01
    # stiffness drift the compensator does not know about grows with the temperature offset
    assert z["temperature/2/20.0"] < 0.001 < z["temperature/2/40.0"] < z["temperature/2/60.0"]


def test_the_coupled_system_as_an_ssp_runs_in_fmpy_and_libcosim(tmp_path):
    ssp = clog_coupling.write_ssp(tmp_path / "robot_clog.ssp", stop=12.0)
    out = clog_coupling.ssp_runs(ssp, 12.0)
    # fmpy ran with the parameters bound in the archive's SSD
    bound = {k: float(v) for k, v in out["fmpy_parameters"].items()}
    assert bound == {f"{c}.{n}": float(v) for c, ps in clog_coupling.PARAMETERS.items()
                     for n, v in ps.items()}
    # before contact nothing is exchanged but zeros, so fmpy's robot moves exactly as under
    # our master (fmpy records the outputs after a step at the step's start time)
    rows, _, broke_at = clog_coupling.coupled_run(stop=12.0)
    t, x, f = out["fmpy_time"], out["fmpy_x"], out["fmpy_force"]
    before = int(np.argmax(rows[:, 3] < 0)) - 2
    np.testing.assert_array_equal(x[:before], rows[1:before + 1, 1])
    # fmpy and libcosim exchange Jacobi-style (the force arrives a step late), so the stiff
    # contact chatters and their peaks differ from our master's; both still break through:
    # the force falls to the sliding friction, within a second of the master's breakthrough
    k = int(np.argmax(-f))
    assert 150.0 < out["fmpy_peak"] < 300.0 and abs(t[k] - broke_at) < 1.0
    p, _, _ = _clog_law()
    assert np.all(np.abs(f[t > t[k] + 0.1]) <= p["friction_force"] + 1e-9)
    assert out["libcosim_peak"] >= p["breakthrough_force"]


@pytest.fixture(scope="module")
def coupled_at_10ms(tmp_path_factory):
    """Both coupling styles at 0.01 s to 10 s in fmpy's SSP simulator and libcosim (both
    Jacobi, reading the SSPs this project writes), and in the project's own masters."""
    out = tmp_path_factory.mktemp("coupling")
    runs = {}
    for coupling in ("plain", "tlm"):
        ssp = clog_coupling.write_ssp(out / f"{coupling}.ssp", stop=10.0, coupling=coupling)
        runs[("fmpy", coupling)], _ = clog_coupling.fmpy_ssp_run(ssp, 10.0, 0.01)
        runs[("libcosim", coupling)] = clog_coupling.libcosim_run(ssp, 10.0, 0.01)
        for master in ("jacobi", "gauss-seidel"):
            runs[(master, coupling)], _ = clog_coupling.coupled_run(stop=10.0, h=0.01, coupling=coupling,
                                                                    master=master, series=True)
    return runs


@pytest.mark.parametrize("host", ["fmpy", "libcosim", "jacobi", "gauss-seidel"])
def test_tlm_ports_couple_robot_and_clog_within_the_acceptance_at_10ms(coupled_at_10ms, host):
    tlm, plain = coupled_at_10ms[(host, "tlm")], coupled_at_10ms[(host, "plain")]
    assert tlm is not None and plain is not None, "libcosimpy is in requirements.txt"
    # peak within 2 % of the monolithic reference, breakthrough within one step, at most one
    # contact loss, port energy drift below 1 % of the work done on the clog
    assert clog_coupling.passes(tlm, 0.01), tlm
    # the line only takes energy: the mean waves a zero-order hold exchanges are passive
    assert 0.0 <= tlm["energy_drift_pct"] < 1.0, tlm
    # the plain force/velocity exchange, measured beside it, is worse on every count
    assert abs(plain["peak_error_pct"]) > abs(tlm["peak_error_pct"]), (plain, tlm)
    assert abs(plain["breakthrough_error_steps"]) > abs(tlm["breakthrough_error_steps"]), (plain, tlm)


def test_the_ssp_hosts_run_the_tlm_system_as_the_projects_jacobi_master_does(coupled_at_10ms):
    # fmpy's SSP simulator and libcosim read the archive's connections and parameter
    # bindings; both exchange Jacobi-style, so they run what our Jacobi loop runs (up to
    # their first step, where fmpy's connectors still hold 0 for tlm.Zc, and fmpy's clock,
    # a running sum of the step: 2e-8 s apart on the breakthrough)
    ours = coupled_at_10ms[("jacobi", "tlm")]
    for host in ("fmpy", "libcosim"):
        theirs = coupled_at_10ms[(host, "tlm")]
        assert theirs["breakthrough_s"] == pytest.approx(ours["breakthrough_s"], abs=1e-6), host
        assert theirs["peak_N"] == pytest.approx(ours["peak_N"], rel=1e-9), host
        assert theirs["energy_drift_pct"] == pytest.approx(ours["energy_drift_pct"], abs=1e-3), host


def test_statistics_computed_on_the_worker_are_those_of_the_full_trace():
    case = [c for c in table8.cases(stop=20.0) if c["id"] == "B pulse/hydraulic/3"][0]
    full = {k: v for k, v in case.items() if k not in ("stats", "windows", "trace")}
    reduced, traced = run_cases([case, {**full, "id": "full"}], workers=0, progress=False)
    t = traced["trace"]["time"]
    assert len(t) == 2001 and len(reduced["trace"]["time"]) == 401  # every 5th sample of 0.01 s
    np.testing.assert_array_equal(reduced["trace"]["tcp_error.z"], traced["trace"]["tcp_error.z"][::5])
    for label, (t0, t1) in case["windows"].items():
        sel = (t >= t0) & (t < t1)
        for s in table8.SIGNALS:
            assert reduced["stats"][label][s]["max_abs"] == np.abs(traced["trace"][s][sel]).max()
    # and the FMU's own running maximum is the maximum over every communication point
    e = np.abs(np.column_stack([traced["trace"][s] for s in table8.SIGNALS])).max(axis=0) * 1e3
    np.testing.assert_allclose(traced["max_mm"], e, rtol=1e-12)


def test_a_case_that_records_nothing_takes_long_steps_and_the_same_maximum():
    # the FMU samples |tcp_error| every 10 ms between communication points, so a few 1 s
    # steps (cut at the events, one of them off the 1 s grid) give the 10 ms run's maximum
    base = {"params": {"hydraulics": True, "compensation": 2}, "stop": 20.0,
            "events": [(10.0, {"F_tool.x": 200.0}), (12.25, {"F_tool.x": 0.0})]}
    long, short = run_cases([{**base, "id": "long"}, {**base, "id": "short", "step": 0.01}],
                            workers=0, progress=False)
    assert long["status"] == short["status"] == "ok", (long, short)
    assert long["comm_steps"] == 21 and short["comm_steps"] == 2000, (long, short)
    np.testing.assert_allclose(long["max_mm"], short["max_mm"], rtol=0, atol=1e-4)
    assert max(long["max_mm"]) > 0.3  # the 200 N step's overshoot is in it
    # a case that switches the FMU's samples off keeps 0.01 s steps (its maximum is then only
    # the communication points', which long steps would coarsen)
    unsampled = {**base, "id": "unsampled", "params": {**base["params"], "tcp_error.sample_period": 0.0}}
    (r,) = run_cases([unsampled], workers=0, progress=False)
    assert r["comm_steps"] == 2000, r


def test_the_coupled_run_converges_to_the_monolithic_reference():
    # models/clog-contact/tests/reference/robot_clog_monolithic.json: robot + clog as one
    # system (RK4, the breakthrough located to machine precision; `monolithic` example). The
    # project's Gauss-Seidel loop of the two FMUs approaches it as the step shrinks: at 2 ms
    # within 3 N and 10 µm before the break (measured 0.93 N, 3.1 µm; 0.5 ms: 0.23 N, 0.59 µm),
    # while at the 10 ms default the force is up to 10 N off and the tip 20 µm.
    import json
    from conftest import ROOT
    ref = json.loads((ROOT / "models" / "clog-contact" / "tests" / "reference" /
                      "robot_clog_monolithic.json").read_text())
    hist = np.array(ref["history"])
    before = hist[:, 0] < ref["breakthrough_time"] - 0.01
    for h, df, dx in [(0.002, 3.0, 10e-6), (0.01, 15.0, 40e-6)]:
        rows, peak, broke_at = clog_coupling.coupled_run(stop=9.6, h=h)
        f = np.interp(hist[before, 0], rows[:, 0], rows[:, 3])
        x = np.interp(hist[before, 0], rows[:, 0], rows[:, 1])
        # the clog latches at the end of its step, from the robot output of the step before
        assert abs(broke_at - ref["breakthrough_time"]) <= 2 * h, (h, broke_at)
        assert np.abs(f - hist[before, 3]).max() < df, h
        assert np.abs(x - hist[before, 1]).max() < dx, h
    # the stored reference obeys the documented contact law, written here apart from the
    # Rust models (the monolithic test checks the same in Rust): the force of every stored
    # row from its tip position and velocity, intact up to the break, sliding after it
    # (x_clog as the monolithic set-up has it: the coupling study's face)
    p, intact, sliding = _clog_law()
    assert p["x_clog"] == 2.70
    t, x, v, force = hist[:, 0], hist[:, 1], hist[:, 2], hist[:, 3]
    upto = t <= ref["breakthrough_time"]
    # (the JSON keeps x to 10 nm: k·10 nm = 2 mN)
    np.testing.assert_allclose(-force[upto], intact(x[upto], v[upto]), rtol=1e-6, atol=5e-3)
    np.testing.assert_allclose(-force[~upto], sliding(x[~upto], v[~upto]), rtol=1e-6, atol=5e-3)
    assert upto.sum() > 40 and (~upto).sum() > 10 and (force[upto] < 0).sum() > 10


def test_the_error_budget_switches_every_effect_parameter_and_its_rows_are_the_presets(robot_fmu):
    # the effect parameters are those whose start value asks for the preset (negative, as
    # their descriptions say); the budget's effects must cover each exactly once, or "paper"
    # and "realistic" are not the presets and "alone" is not alone
    from fmpy import read_model_description
    md = read_model_description(str(robot_fmu))
    preset_valued = {v.name for v in md.modelVariables
                     if v.type == "Real" and v.start is not None and float(v.start) < 0.0
                     and "the value of `preset`" in (v.description or "")}
    assert len(preset_valued) == 5 * 9, sorted(preset_valued)
    listed = [name for pars in error_budget.EFFECTS.values() for name in pars]
    assert len(listed) == len(set(listed)), "a parameter in two effects"
    assert set(listed) == preset_valued, (set(listed) ^ preset_valued)
    # "paper" through the study's parameters is the paper preset; one effect alone moves the
    # result (backlash: the tool sags by about half the play at the 2.7 m reach)
    ids = ["paper", "backlash"]
    cases = [c for c in error_budget.cases(rows=ids, compensations=(2,))]
    cases.append({"id": "preset 0", "params": {"hydraulics": True, "compensation": 2, "preset": 0}})
    # a compensator told the backlash leans J2 and J3 on their loaded flanks: X and Z recover,
    # J1's Y does not (it carries no gravity to pick a flank with)
    told = error_budget.params_for("backlash", 2)
    cases.append({"id": "backlash told", "params": {**told, "comp.lash_scale": 1.0}})
    res = {r["id"]: r["max_mm"] for r in run_cases(cases, workers=0, progress=False)}
    assert np.allclose(res["paper/2"], res["preset 0"], rtol=1e-9, atol=1e-12), res
    assert res["backlash/2"][2] > 10 * res["paper/2"][2], res
    plain, comp = np.array(res["backlash/2"]), np.array(res["backlash told"])
    assert comp[0] < 0.2 * plain[0] and comp[2] < 0.2 * plain[2], (plain, comp)
    assert comp[1] > 0.5 * plain[1], (plain, comp)


def test_an_fmu_that_logs_after_a_runner_is_gone_does_not_crash_the_process(tmp_path, robot_fmu, clog_fmu):
    """fmpy's logger proxy keeps one logger per process, the last registered: a Runner's own
    callback, freed with the Runner, made the next FMU that logged a segmentation fault (the
    clog test of test_interpolation.py after test_identification.py). In a child process, since
    that failure kills it."""
    import subprocess
    import sys
    script = tmp_path / "after_runner.py"
    script.write_text(f"""
import gc
from leachate_studies.runner import Runner
r = Runner({str(robot_fmu)!r}); r.run({{"stop": 0.02, "step": 0.01}}); r.close(); del r; gc.collect()
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
md = read_model_description({str(clog_fmu)!r})
f = FMU2Slave(guid=md.guid, unzipDirectory=extract({str(clog_fmu)!r}),
              modelIdentifier=md.coSimulation.modelIdentifier, instanceName="clog")
f.instantiate(loggingOn=True)
f.setDebugLogging(True, [])
f.setupExperiment(startTime=0.0)
f.enterInitializationMode()
f.exitInitializationMode()
try:
    f.setRealInputDerivatives([999999], [1], [1.0])
except Exception:
    print("refused, process alive")
""")
    p = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, (p.returncode, p.stderr[-2000:])
    assert "unknown value reference 999999" in p.stdout and "refused, process alive" in p.stdout, p.stdout
