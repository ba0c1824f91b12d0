"""System-level coupling: LeachateRobot pushes its drill into a ClogContact along the
paper line, stepped by a co-simulation master; the clog breaks through at 200 N (Scenario B
arising from a contact instead of a scripted force).

Two coupling styles (``COUPLINGS``):

* ``plain``: robot tcp.x / tcp_velocity.x → clog x_tip / v_tip and clog F_contact.x → robot
  F_tool.x, held over each communication step. The stiff contact sees the force a step late.
* ``tlm``: a transmission line between the robot's tool port and the clog (docs/coupling.md).
  Robot tlm.wave → clog tlm.c, clog tlm.wave → robot tlm.c, clog tlm.Zc → robot tlm.Zc. The
  robot computes its port force c + Z_c·v inside every internal step; the clog integrates its
  end of the line exactly and breaks at the instant the force reaches 200 N. A delay of one
  communication step is the line's transit time, so a Jacobi master with zero-order hold
  couples them stably.

Masters: the project's own loops here (``gauss-seidel``: the clog steps first and the robot
gets its output of the same step; ``jacobi``: both step on the outputs of the last step), and
the SSP hosts: fmpy's SSP simulator and libcosim, both Jacobi, reading the archives this
module writes (``robot_clog.ssp``, ``robot_clog_tlm.ssp``: SystemStructure.ssd with its
parameter bindings, and both FMUs). Through the FMI 3.0 FMUs, ``fmi3-events`` (TLM, the clog
returns early at its breakthrough) and ``fmi3-intermediate`` (plain, coupled at the robot's
internal steps through its intermediate updates): see :mod:`leachate_studies.fmi3_master`.

Every run is judged against the monolithic reference (robot and clog integrated as one system
by RK4, ``models/clog-contact/tests/reference/robot_clog_monolithic.json``): peak contact
force, breakthrough time, contact losses while the clog is intact, and the energy balance at
the port over the contact episode (the robot's work on its tool against the clog's work).
"""
import argparse
import json
import pathlib
import time as _time
import zipfile

import numpy as np

from .fmus import CLOG_FMU, OUT, ROBOT_FMU, ROOT
from .runner import Runner

REFERENCE = ROOT / "models" / "clog-contact" / "tests" / "reference" / "robot_clog_monolithic.json"

# The TLM line's impedance (N·s/m): docs/coupling.md says how it was chosen.
IMPEDANCE = 1.0e4

# The one statement of each coupled set-up: the master loops and the SSDs' parameter
# bindings are made from these (fmpy's SSP run reads the bindings back from the archive).
PARAMETERS = {
    "robot": {"compensation": 3},  # full compensation + tool-force feed-forward of the contact force
    "clog": {"x_clog": 2.70},      # clog face 44 mm past B: reached at about 9 s
}
# (start component, start connector, end component, end connector)
CONNECTIONS = [
    ("robot", "tcp.x", "clog", "x_tip"),
    ("robot", "tcp_velocity.x", "clog", "v_tip"),
    ("clog", "F_contact.x", "robot", "F_tool.x"),
]
TLM_CONNECTIONS = [
    ("robot", "tlm.wave", "clog", "tlm.c"),
    ("clog", "tlm.wave", "robot", "tlm.c"),
    ("clog", "tlm.Zc", "robot", "tlm.Zc"),
]
# what the SSP hosts record besides the connections: the figures the runs are judged by
RECORDED = {"robot": ["energy.external"], "clog": ["F_contact.x", "peak_force", "breakthrough_time", "work"]}
SOURCES = {"robot": ("LeachateRobot.fmu", ROBOT_FMU), "clog": ("ClogContact.fmu", CLOG_FMU)}


def initial_tip(robot_params=None) -> float:
    """The robot's tcp.x after initialisation with the study's parameters (m): where the TLM
    line starts (the clog's x_tip start value; it reads x_tip at initialisation only)."""
    r = Runner(ROBOT_FMU, "robot")
    r.start({**PARAMETERS["robot"], **(robot_params or {})}, 1.0)
    x = float(r.fmu.getReal([r.vr("tcp.x")])[0])
    r.fmu.terminate()
    r.fmu.freeInstance()
    return x


def parameters(coupling: str, master: str = "jacobi", robot_params=None) -> dict:
    """Each component's parameters for a coupling style; `master` sets the clog's round_trip
    (2 Jacobi, 1 Gauss-Seidel), by which it corrects the line's compliance; `robot_params`
    (overrides) move the line's start with the tool."""
    if coupling == "plain":
        return {k: dict(v) for k, v in PARAMETERS.items()}
    if coupling == "tlm":
        return {"robot": dict(PARAMETERS["robot"]),
                "clog": {**PARAMETERS["clog"], "impedance": IMPEDANCE,
                         "round_trip": 1 if master == "gauss-seidel" else 2,
                         "x_tip": initial_tip(robot_params)}}
    raise ValueError(f"unknown coupling '{coupling}' (plain, tlm)")


def connections(coupling: str):
    return CONNECTIONS if coupling == "plain" else TLM_CONNECTIONS


def reference() -> dict:
    """The monolithic run's key figures."""
    return json.loads(REFERENCE.read_text())


def line_energy(waves_in_flight, impedance, h):
    """The energy in a TLM line at the communication points (J): each wave sent at the last
    point and not yet taken up by the other end carries h·w²/(4·Z_c) (a wave w = F + Z_c·v
    carries the power w²/(4·Z_c))."""
    return sum(h * np.asarray(w) ** 2 for w in waves_in_flight) / (4.0 * impedance)


def judge(t, force, w_robot, w_clog, peak, breakthrough, h, e_line=0.0) -> dict:
    """The acceptance figures of one coupled run from its communication-point series: time,
    the clog's F_contact.x, the robot's work on the tool against it (−energy.external), the
    clog's work and the energy in the line between them (TLM), and the clog's final peak_force
    and breakthrough_time. The port's energy drift is what the coupling made or lost:
    robot's work − clog's work − the change of the line's energy, over the contact episode."""
    ref = reference()
    t, force = np.asarray(t), np.asarray(force)
    on = np.abs(force) > 0
    broke = breakthrough > 0
    intact = t < breakthrough if broke else np.ones_like(t, dtype=bool)
    losses = int(np.sum(on[:-1] & ~on[1:] & intact[1:]))
    first = int(np.argmax(on)) if on.any() else None
    out = {"peak_N": float(peak), "peak_error_pct": 100.0 * (peak - ref["peak_force"]) / ref["peak_force"],
           "breakthrough_s": float(breakthrough) if broke else None,
           "breakthrough_error_steps": (breakthrough - ref["breakthrough_time"]) / h if broke else None,
           "touch_s": float(t[first]) if first is not None else None, "contact_losses": losses}
    if first is not None and broke:
        # the contact episode: from the last point before the first touch to the last point
        # before the breakthrough
        i0, i1 = max(first - 1, 0), int(np.searchsorted(t, breakthrough)) - 1
        w_r, w_c = np.asarray(w_robot), np.asarray(w_clog)
        e = np.broadcast_to(np.asarray(e_line, dtype=float), w_c.shape)
        done = w_c[i1] - w_c[i0]
        out["work_on_clog_J"] = float(done)
        out["line_energy_J"] = float(e[i1])
        out["energy_drift_pct"] = float(100.0 * ((w_r[i1] - w_r[i0]) - done - (e[i1] - e[i0])) / done)
    return out


def passes(r: dict, h: float) -> bool:
    """The issue's acceptance for one run: peak within 2 %, breakthrough within one
    communication step, at most one contact loss per episode, port energy drift below 1 %."""
    return (abs(r["peak_error_pct"]) <= 2.0 and r["breakthrough_error_steps"] is not None
            and abs(r["breakthrough_error_steps"]) <= 1.0 and r["contact_losses"] <= 1
            and abs(r.get("energy_drift_pct", np.inf)) < 1.0)


def coupled_run(robot_params=None, clog_params=None, stop=40.0, h=0.01, coupling="plain",
                master="gauss-seidel", series=False):
    """The robot and the clog under the project's own master. Returns (rows, peak, broke_at)
    with rows of (t, tcp.x, tcp_velocity.x, F_contact.x, tcp_error.x, tcp_error.z), or with
    `series` the judged figures and the series behind them."""
    p = parameters(coupling, master, robot_params)
    robot = Runner(ROBOT_FMU, "robot")
    clog = Runner(CLOG_FMU, "clog")
    robot.start({**p["robot"], **(robot_params or {})}, stop)
    clog.start({**p["clog"], **(clog_params or {})}, stop)
    vr_r = [robot.vr(n) for n in ("tcp.x", "tcp_velocity.x", "tcp_error.x", "tcp_error.z", "energy.external")]
    vr_c = [clog.vr(n) for n in ("F_contact.x", "work")]
    links = [(robot.vr(a) if sa == "robot" else clog.vr(a), clog.vr(b) if sb == "clog" else robot.vr(b), sa, sb)
             for sa, a, sb, b in connections(coupling)]
    b_broken = clog.vr("broken")
    n = int(round(stop / h))
    rows = np.zeros((n + 1, 10))
    waves = [robot.vr("tlm.wave"), clog.vr("tlm.wave")]
    x, v, ex, ez, ext = robot.fmu.getReal(vr_r)
    force, work = clog.fmu.getReal(vr_c)
    rows[0] = [0.0, x, v, force, ex, ez, -ext, work, robot.fmu.getReal(waves[:1])[0], clog.fmu.getReal(waves[1:])[0]]
    broke_at = None
    fmus = {"robot": robot.fmu, "clog": clog.fmu}

    def exchange(*into):
        # every value read before any is set: a Jacobi exchange sees no output of this one
        values = [(sb, dst, fmus[sa].getReal([src])[0]) for src, dst, sa, sb in links if sb in into]
        for sb, dst, value in values:
            fmus[sb].setReal([dst], [value])

    t0 = _time.perf_counter()
    for k in range(n):
        t = k * h
        if master == "gauss-seidel":
            exchange("clog")
            clog.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            exchange("robot")
            robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        elif master == "jacobi":
            exchange("clog", "robot")
            clog.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        else:
            raise ValueError(f"unknown master '{master}' (gauss-seidel, jacobi)")
        if broke_at is None and clog.fmu.getBoolean([b_broken])[0]:
            broke_at = t + h
        x, v, ex, ez, ext = robot.fmu.getReal(vr_r)
        force, work = clog.fmu.getReal(vr_c)
        rows[k + 1] = [t + h, x, v, force, ex, ez, -ext, work, robot.fmu.getReal(waves[:1])[0],
                       clog.fmu.getReal(waves[1:])[0]]
    wall = _time.perf_counter() - t0
    peak, bt = (float(y) for y in clog.fmu.getReal([clog.vr("peak_force"), clog.vr("breakthrough_time")]))
    for r in (robot, clog):
        r.fmu.terminate()
        r.fmu.freeInstance()
    if not series:
        return rows[:, :6], peak, broke_at
    e = 0.0
    if coupling == "tlm":
        # in flight at a point: the robot's wave, and under Jacobi the clog's too (under
        # Gauss-Seidel the robot took the clog's up in the step that sent it)
        flying = [rows[:, 8]] if master == "gauss-seidel" else [rows[:, 8], rows[:, 9]]
        e = line_energy(flying, p["clog"]["impedance"], h)
    out = judge(rows[:, 0], rows[:, 3], rows[:, 6], rows[:, 7], peak, bt, h, e)
    out["wall_s"] = wall
    return out, rows


def _component(name: str, coupling: str) -> str:
    """One SSD Component: connectors from the connections, the recorded outputs and the
    parameters, with inline parameter bindings."""
    kind_of = {}
    for a, ca, b, cb in connections(coupling):
        if a == name:
            kind_of[ca] = "output"
        if b == name:
            kind_of[cb] = "input"
    for c in RECORDED[name]:
        kind_of.setdefault(c, "output")
    connectors = [f'<ssd:Connector name="{c}" kind="{k}"><ssc:Real/></ssd:Connector>' for c, k in kind_of.items()]
    params = []
    for p, v in parameters(coupling)[name].items():
        t = "Integer" if isinstance(v, int) else "Real"
        if p not in kind_of:
            # x_tip is an input: bound, not connected, with the TLM port (the line's start)
            kind = "input" if p == "x_tip" else "parameter"
            connectors.append(f'<ssd:Connector name="{p}" kind="{kind}"><ssc:{t}/></ssd:Connector>')
        params.append(f'<ssv:Parameter name="{p}"><ssv:{t} value="{v!r}"/></ssv:Parameter>')
    return f"""      <ssd:Component name="{name}" source="resources/{SOURCES[name][0]}" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>{''.join(connectors)}</ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="{name}"><ssv:Parameters>{''.join(params)}</ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
"""


def write_ssp(path: pathlib.Path, stop=40.0, coupling="plain"):
    """The robot + clog system as an SSP 1.0 archive, in one coupling style."""
    links = "".join(
        f'      <ssd:Connection startElement="{a}" startConnector="{ca}" endElement="{b}" endConnector="{cb}"/>\n'
        for a, ca, b, cb in connections(coupling))
    name = "RobotClog" if coupling == "plain" else "RobotClogTLM"
    ssd = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{name}">
  <ssd:System name="{name}">
    <ssd:Elements>
{''.join(_component(n, coupling) for n in SOURCES)}    </ssd:Elements>
    <ssd:Connections>
{links}    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="{stop}"/>
</ssd:SystemStructureDescription>
"""
    path.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", ssd)
        for archive_name, fmu in SOURCES.values():
            z.write(fmu, f"resources/{archive_name}")
    return path


class _BoundParameters:
    """fmpy's SSP reader parses each component's ParameterBindings, but its simulator does
    not apply them: it takes one parameter set argument. This is that argument, made from
    the bindings read back out of the SSP archive (so what fmpy runs is what the SSD says,
    not a second copy of the parameters); names are prefixed with their component."""

    def __init__(self, ssp):
        from fmpy.ssp.ssd import read_ssd
        self.parameters = []
        for c in read_ssd(str(ssp)).system.elements:
            for binding in c.parameterBindings:
                for values in binding.parameterValues:
                    for p in values.parameters:
                        p.name = f"{c.name}.{p.name}"
                        self.parameters.append(p)


def fmpy_ssp_run(ssp, stop, h=0.01):
    """The SSP in fmpy's SSP simulator (Jacobi), judged. fmpy records each row at the start
    time of the step it ends, so the rows are shifted by one step here."""
    from fmpy.ssp.simulation import simulate_ssp
    bound = _BoundParameters(ssp)
    t0 = _time.perf_counter()
    r = simulate_ssp(str(ssp), stop_time=stop, step_size=h, parameter_set=bound)
    wall = _time.perf_counter() - t0
    t = np.asarray(r["time"]) + h
    names = r.dtype.names
    e = 0.0
    if "robot.tlm.wave" in names:
        e = line_energy([r["robot.tlm.wave"], r["clog.tlm.wave"]], float(r["clog.tlm.Zc"][-1]), h)
    out = judge(t, r["clog.F_contact.x"], -np.asarray(r["robot.energy.external"]), r["clog.work"],
                float(r["clog.peak_force"][-1]), float(r["clog.breakthrough_time"][-1]), h, e)
    out["wall_s"] = wall
    out["parameters"] = {p.name: p.value for p in bound.parameters}
    return out, r


def libcosim_run(ssp, stop, h=0.01):
    """The SSP in libcosim (its own parameter bindings, Jacobi), judged; None without
    libcosimpy."""
    try:
        from libcosimpy.CosimEnums import CosimVariableType
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimObserver import CosimObserver
    except ImportError:
        return None
    ns = int(round(h * 1e9))
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=ns)
    obs = CosimObserver.create_time_series()
    ex.add_observer(observer=obs)
    n = int(round(stop / h))
    wanted = {(c, name) for c, names in RECORDED.items() for name in names}
    tlm = "tlm.wave" in zipfile.ZipFile(ssp).read("SystemStructure.ssd").decode()
    if tlm:
        wanted |= {("robot", "tlm.wave"), ("clog", "tlm.wave"), ("clog", "tlm.Zc")}
    index = {}
    for c, name in wanted:
        s = ex.slave_index_from_instance_name(c)
        vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=s)}[name]
        index[(c, name)] = (s, vr)
        obs.start_time_series(slave_index=s, value_reference=vr, variable_type=CosimVariableType.REAL)
    t0 = _time.perf_counter()
    ex.simulate_until(target_time=n * ns)
    wall = _time.perf_counter() - t0
    series = {}
    for key, (s, vr) in index.items():
        times, _, values = obs.time_series_real_samples(slave_index=s, value_reference=vr, from_step=0,
                                                        sample_count=n + 1)
        series[key] = (np.asarray(times), np.asarray(values))
    times = series[("clog", "F_contact.x")][0]
    t = times * 1e-9

    def at(key):
        s, v = series[key]
        assert np.array_equal(s, times), key
        return v
    e = 0.0
    if tlm:
        e = line_energy([at(("robot", "tlm.wave")), at(("clog", "tlm.wave"))], float(at(("clog", "tlm.Zc"))[-1]), h)
    out = judge(t, at(("clog", "F_contact.x")), -at(("robot", "energy.external")), at(("clog", "work")),
                float(at(("clog", "peak_force"))[-1]), float(at(("clog", "breakthrough_time"))[-1]), h, e)
    out["wall_s"] = wall
    return out


def ssp_runs(ssp, stop, h=0.01):
    """Runs the SSP in the hosts here that read SSP: fmpy's SSP simulator and libcosim."""
    fm, r = fmpy_ssp_run(ssp, stop, h)
    f = np.asarray(r["clog.F_contact.x"])
    print(f"SSP through fmpy (Jacobi, {h} s): peak contact force {fm['peak_N']:.1f} N, breakthrough at "
          f"{fm['breakthrough_s']} s")
    out = {"fmpy": fm, "fmpy_peak": float(-np.min(f)), "fmpy_parameters": fm["parameters"],
           "fmpy_force": f, "fmpy_time": np.asarray(r["time"]), "fmpy_x": np.asarray(r["robot.tcp.x"] if "robot.tcp.x" in r.dtype.names else [])}
    lc = libcosim_run(ssp, stop, h)
    if lc is None:
        print("libcosimpy is not installed: SSP through libcosim skipped")
        return out
    print(f"SSP through libcosim (its parameter bindings, Jacobi, {h} s): peak contact force {lc['peak_N']:.1f} N, "
          f"breakthrough at {lc['breakthrough_s']} s")
    out["libcosim"] = lc
    out["libcosim_peak"] = lc["peak_N"]
    return out


# the FMI 3.0 masters of leachate_studies.fmi3_master, each with the coupling it is built for
FMI3_MASTERS = {"fmi3-events": "tlm", "fmi3-intermediate": "plain"}


def table(out: pathlib.Path, steps=(0.01, 0.001), stop=10.0,
          hosts=("gauss-seidel", "jacobi", "fmpy", "libcosim", "fmi3-events", "fmi3-intermediate")):
    """Every master × coupling × step against the monolithic reference; writes
    clog_coupling_table.md and .json under `out` and returns the rows. The FMI 3.0 masters run
    their one coupling each."""
    from . import fmi3_master
    rows = []
    for h in steps:
        for coupling in ("plain", "tlm"):
            ssp = write_ssp(out / f"robot_clog{'' if coupling == 'plain' else '_tlm'}.ssp", stop, coupling)
            for host in hosts:
                if host in FMI3_MASTERS:
                    if FMI3_MASTERS[host] != coupling:
                        continue
                    run = fmi3_master.events_run if host == "fmi3-events" else fmi3_master.intermediate_run
                    r, _ = run(stop=stop, h=h)
                elif host in ("gauss-seidel", "jacobi"):
                    r, _ = coupled_run(stop=stop, h=h, coupling=coupling, master=host, series=True)
                elif host == "fmpy":
                    r, _ = fmpy_ssp_run(ssp, stop, h)
                    r.pop("parameters")
                else:
                    r = libcosim_run(ssp, stop, h)
                    if r is None:
                        continue
                r.update(master=host, coupling=coupling, step_s=h, passes=passes(r, h))
                rows.append(r)
                print(_line(r), flush=True)
    ref = reference()
    out.mkdir(parents=True, exist_ok=True)
    (out / "clog_coupling_table.json").write_text(json.dumps(rows, indent=1))
    md = [f"Monolithic reference: touch {ref['contact_time']:.6f} s, breakthrough {ref['breakthrough_time']:.6f} s, "
          f"peak {ref['peak_force']:.1f} N. TLM impedance {IMPEDANCE:g} N.s/m.", "",
          "| master | coupling | step (s) | peak (N) | peak error | breakthrough (s) | error (steps) | contact losses | work on clog (J) | port energy drift | passes | wall (s) |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['master']} | {r['coupling']} | {r['step_s']} | {r['peak_N']:.2f} | {r['peak_error_pct']:+.2f} % | "
                  f"{_f(r['breakthrough_s'], '.4f')} | {_f(r['breakthrough_error_steps'], '+.2f')} | {r['contact_losses']} | "
                  f"{_f(r.get('work_on_clog_J'), '.4f')} | {_f(r.get('energy_drift_pct'), '+.2f')} % | "
                  f"{'yes' if r['passes'] else 'no'} | {r['wall_s']:.1f} |")
    (out / "clog_coupling_table.md").write_text("\n".join(md) + "\n")
    return rows


def _f(x, spec):
    return "–" if x is None else format(x, spec)


def _line(r):
    return (f"{r['master']:>12} {r['coupling']:>5} h={r['step_s']:<6} peak {r['peak_N']:7.2f} N ({r['peak_error_pct']:+.2f} %), "
            f"breakthrough {_f(r['breakthrough_s'], '.4f')} s ({_f(r['breakthrough_error_steps'], '+.2f')} steps), "
            f"losses {r['contact_losses']}, drift {_f(r.get('energy_drift_pct'), '+.2f')} %: "
            f"{'passes' if r['passes'] else 'fails'}")


def main(argv=None):
    p = argparse.ArgumentParser(prog="leachate-studies clog", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--stop", type=float, default=40.0)
    p.add_argument("--ssp", action="store_true", help="also run the SSPs with fmpy and libcosim")
    p.add_argument("--table", action="store_true",
                   help="every master × coupling × step (0.01 s, 0.001 s) against the monolithic reference, to 10 s")
    p.add_argument("--out", default=str(OUT))
    a = p.parse_args(argv)
    out = pathlib.Path(a.out)
    rows, peak, broke_at = coupled_run(stop=a.stop)
    i_peak = int(np.argmin(rows[:, 3]))
    print(f"coupled robot + clog (plain, Gauss-Seidel, 0.01 s): breakthrough at t = {broke_at} s, peak contact force {peak:.1f} N "
          f"(limit 200 N); max |e_x| {np.abs(rows[:, 4]).max() * 1e3:.3f} mm, max |e_z| {np.abs(rows[:, 5]).max() * 1e3:.3f} mm")
    print(f"  at the peak (t = {rows[i_peak, 0]:.2f} s): tcp.x {rows[i_peak, 1]:.5f} m, force {rows[i_peak, 3]:.1f} N")
    tlm, tlm_rows = coupled_run(stop=a.stop, coupling="tlm", series=True)
    print(f"coupled through the TLM ports (Gauss-Seidel, 0.01 s): breakthrough at t = {tlm['breakthrough_s']:.4f} s, "
          f"peak contact force {tlm['peak_N']:.1f} N")
    from .fmi3_master import intermediate_run
    f3, _ = intermediate_run(stop=min(a.stop, 10.0))
    print(f"coupled through FMI 3.0 intermediate updates (plain, 0.01 s, to {min(a.stop, 10.0)} s): breakthrough at "
          f"t = {f3['breakthrough_s']:.4f} s, peak contact force {f3['peak_N']:.2f} N")
    out.mkdir(parents=True, exist_ok=True)
    np.savetxt(out / "clog_coupling.csv", rows, delimiter=",",
               header="time_s,tcp_x_m,tcp_velocity_x_m_s,F_contact_x_N,tcp_error_x_m,tcp_error_z_m", comments="")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(rows[:, 0], rows[:, 3], label="plain")
    ax[0].plot(tlm_rows[:, 0], tlm_rows[:, 3], label="TLM")
    ax[0].set_ylabel("F_contact.x [N]")
    ax[0].legend()
    ax[1].plot(rows[:, 0], rows[:, 4] * 1e3, label="e_x")
    ax[1].plot(rows[:, 0], rows[:, 5] * 1e3, label="e_z")
    ax[1].set_ylabel("tcp_error [mm] (plain)")
    ax[1].set_xlabel("time [s]")
    ax[1].legend()
    for x in ax:
        x.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "clog_coupling.png", dpi=100)
    plt.close(fig)
    ssp = write_ssp(out / "robot_clog.ssp", a.stop)
    ssp_tlm = write_ssp(out / "robot_clog_tlm.ssp", a.stop, "tlm")
    print(f"wrote {out / 'clog_coupling.csv'}, clog_coupling.png, {ssp} and {ssp_tlm}")
    if a.ssp:
        for s in (ssp, ssp_tlm):
            print(f"{s.name}:")
            ssp_runs(s, a.stop)
    if a.table:
        table(out)
        print(f"wrote {out / 'clog_coupling_table.md'}")
    return rows, peak, broke_at
