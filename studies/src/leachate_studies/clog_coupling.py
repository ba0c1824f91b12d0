"""System-level coupling: LeachateRobot pushes its drill into a ClogContact along the
paper line; a co-simulation master exchanges robot tcp.x / tcp_velocity.x → clog
x_tip / v_tip and clog F_contact.x → robot F_tool.x every 0.01 s. The clog breaks
through at 200 N — Scenario B arising from a contact instead of a scripted force.

Also writes the same system as an SSP (<out>/robot_clog.ssp: SystemStructure.ssd
plus both FMUs) and, with --ssp, runs it with fmpy's SSP simulator for comparison.
"""
import argparse
import pathlib
import zipfile

import numpy as np

from .fmus import CLOG_FMU, OUT, ROBOT_FMU
from .runner import Runner


# The one statement of the coupled set-up: the master loop and the SSD's parameter bindings
# are made from these (fmpy's SSP run reads the bindings back from the archive).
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
SOURCES = {"robot": ("LeachateRobot.fmu", ROBOT_FMU), "clog": ("ClogContact.fmu", CLOG_FMU)}


def coupled_run(robot_params=None, clog_params=None, stop=40.0, h=0.01):
    robot = Runner(ROBOT_FMU, "robot")
    clog = Runner(CLOG_FMU, "clog")
    robot.start({**PARAMETERS["robot"], **(robot_params or {})}, stop)
    clog.start({**PARAMETERS["clog"], **(clog_params or {})}, stop)
    vr_r = [robot.vr(n) for n in ("tcp.x", "tcp_velocity.x", "tcp_error.x", "tcp_error.z")]
    vr_c = [clog.vr(n) for n in ("F_contact.x",)]
    x_tip, v_tip, f_tool = clog.vr("x_tip"), clog.vr("v_tip"), robot.vr("F_tool.x")
    b_broken = clog.vr("broken")
    n = int(round(stop / h))
    rows = np.zeros((n + 1, 6))
    x, v, ex, ez = robot.fmu.getReal(vr_r)
    force = 0.0
    rows[0] = [0.0, x, v, force, ex, ez]
    broke_at = None
    for k in range(n):
        t = k * h
        clog.fmu.setReal([x_tip, v_tip], [x, v])
        clog.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        force = clog.fmu.getReal(vr_c)[0]
        if broke_at is None and clog.fmu.getBoolean([b_broken])[0]:
            broke_at = t + h
        robot.fmu.setReal([f_tool], [force])
        robot.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        x, v, ex, ez = robot.fmu.getReal(vr_r)
        rows[k + 1] = [t + h, x, v, force, ex, ez]
    peak = float(clog.fmu.getReal([clog.vr("peak_force")])[0])
    for r in (robot, clog):
        r.fmu.terminate()
        r.fmu.freeInstance()
    return rows, peak, broke_at


def _component(name: str) -> str:
    """One SSD Component: connectors from CONNECTIONS and PARAMETERS, inline parameter bindings."""
    kind_of = {}
    for a, ca, b, cb in CONNECTIONS:
        if a == name:
            kind_of[ca] = "output"
        if b == name:
            kind_of[cb] = "input"
    connectors = [f'<ssd:Connector name="{c}" kind="{k}"><ssc:Real/></ssd:Connector>' for c, k in kind_of.items()]
    params = []
    for p, v in PARAMETERS[name].items():
        t = "Integer" if isinstance(v, int) else "Real"
        connectors.append(f'<ssd:Connector name="{p}" kind="parameter"><ssc:{t}/></ssd:Connector>')
        params.append(f'<ssv:Parameter name="{p}"><ssv:{t} value="{v}"/></ssv:Parameter>')
    return f"""      <ssd:Component name="{name}" source="resources/{SOURCES[name][0]}" type="application/x-fmu-sharedlibrary">
        <ssd:Connectors>{''.join(connectors)}</ssd:Connectors>
        <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues>
          <ssv:ParameterSet version="1.0" name="{name}"><ssv:Parameters>{''.join(params)}</ssv:Parameters></ssv:ParameterSet>
        </ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
      </ssd:Component>
"""


def write_ssp(path: pathlib.Path, stop=40.0):
    """The robot + clog system as an SSP 1.0 archive."""
    connections = "".join(
        f'      <ssd:Connection startElement="{a}" startConnector="{ca}" endElement="{b}" endConnector="{cb}"/>\n'
        for a, ca, b, cb in CONNECTIONS)
    ssd = f"""<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="RobotClog">
  <ssd:System name="RobotClog">
    <ssd:Elements>
{''.join(_component(n) for n in SOURCES)}    </ssd:Elements>
    <ssd:Connections>
{connections}    </ssd:Connections>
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
    not a second copy of PARAMETERS); names are prefixed with their component."""

    def __init__(self, ssp):
        from fmpy.ssp.ssd import read_ssd
        self.parameters = []
        for c in read_ssd(str(ssp)).system.elements:
            for binding in c.parameterBindings:
                for values in binding.parameterValues:
                    for p in values.parameters:
                        p.name = f"{c.name}.{p.name}"
                        self.parameters.append(p)


def ssp_runs(ssp, stop):
    """Runs the SSP in the hosts here that read SSP: fmpy's SSP simulator and libcosim."""
    from fmpy.ssp.simulation import simulate_ssp
    bound = _BoundParameters(ssp)
    r = simulate_ssp(str(ssp), stop_time=stop, step_size=0.01, parameter_set=bound)
    f = r["clog.F_contact.x"]
    print(f"SSP through fmpy (Jacobi, 0.01 s): peak contact force at communication points {-np.min(f):.1f} N")
    out = {"fmpy_peak": float(-np.min(f)), "fmpy_parameters": {p.name: p.value for p in bound.parameters},
           "fmpy_force": np.asarray(f), "fmpy_time": np.asarray(r["time"]), "fmpy_x": np.asarray(r["robot.tcp.x"])}
    try:
        from libcosimpy.CosimEnums import CosimVariableType
        from libcosimpy.CosimExecution import CosimExecution
        from libcosimpy.CosimObserver import CosimObserver
    except ImportError:
        print("libcosimpy is not installed: SSP through libcosim skipped")
        return out
    ex = CosimExecution.from_ssp_file(ssp_path=str(ssp), step_size=int(1e7))
    clog = ex.slave_index_from_instance_name("clog")
    obs = CosimObserver.create_time_series()
    ex.add_observer(observer=obs)
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=clog)}
    obs.start_time_series(slave_index=clog, value_reference=vr["peak_force"], variable_type=CosimVariableType.REAL)
    ex.simulate_until(target_time=int(stop * 1e9))
    _, steps, peak = obs.time_series_real_samples(slave_index=clog, value_reference=vr["peak_force"],
                                                  from_step=0, sample_count=int(stop / 0.01) + 1)
    k = int(np.argmax(np.asarray(peak) >= 200.0)) if max(peak) >= 200.0 else None
    print(f"SSP through libcosim (its parameter bindings, Jacobi, 0.01 s): peak contact force {max(peak):.1f} N"
          + (f", breakthrough at t = {steps[k] * 0.01:.2f} s" if k is not None else ", no breakthrough"))
    out["libcosim_peak"] = float(max(peak))
    return out


def main(argv=None):
    p = argparse.ArgumentParser(prog="leachate-studies clog", description=__doc__)
    p.add_argument("--stop", type=float, default=40.0)
    p.add_argument("--ssp", action="store_true", help="also run the SSP with fmpy")
    p.add_argument("--out", default=str(OUT))
    a = p.parse_args(argv)
    out = pathlib.Path(a.out)
    rows, peak, broke_at = coupled_run(stop=a.stop)
    i_peak = int(np.argmin(rows[:, 3]))
    print(f"coupled robot + clog: breakthrough at t = {broke_at} s, peak contact force {peak:.1f} N "
          f"(limit 200 N); max |e_x| {np.abs(rows[:, 4]).max() * 1e3:.3f} mm, max |e_z| {np.abs(rows[:, 5]).max() * 1e3:.3f} mm")
    print(f"  at the peak (t = {rows[i_peak, 0]:.2f} s): tcp.x {rows[i_peak, 1]:.5f} m, force {rows[i_peak, 3]:.1f} N")
    out.mkdir(parents=True, exist_ok=True)
    np.savetxt(out / "clog_coupling.csv", rows, delimiter=",",
               header="time_s,tcp_x_m,tcp_velocity_x_m_s,F_contact_x_N,tcp_error_x_m,tcp_error_z_m", comments="")
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax[0].plot(rows[:, 0], rows[:, 3])
    ax[0].set_ylabel("F_contact.x [N]")
    ax[1].plot(rows[:, 0], rows[:, 4] * 1e3, label="e_x")
    ax[1].plot(rows[:, 0], rows[:, 5] * 1e3, label="e_z")
    ax[1].set_ylabel("tcp_error [mm]")
    ax[1].set_xlabel("time [s]")
    ax[1].legend()
    for x in ax:
        x.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "clog_coupling.png", dpi=100)
    plt.close(fig)
    ssp = write_ssp(out / "robot_clog.ssp", a.stop)
    print(f"wrote {out / 'clog_coupling.csv'}, clog_coupling.png and {ssp}")
    if a.ssp:
        ssp_runs(ssp, a.stop)
    return rows, peak, broke_at

