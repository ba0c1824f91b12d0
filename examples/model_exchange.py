"""LeachateRobot in Model Exchange: fmpy's CVODE (BDF with its own difference Jacobian, an
integrator sharing no code with the FMU) against the FMU's own Co-Simulation (ROS34PW2 with
the analytic Jacobian), on Table 6 and on the transient scenarios, at rtol 1e-10 in both.

Prints per case: max |e| per axis from both interfaces, the largest difference between them
over every output point, the transients' difference from the stored RK4 references, the
wall times, and CVODE's own counters (steps, right-hand sides, error-test failures, Jacobians).
"""
import numpy as np

from leachate_studies.fmus import ROOT
from leachate_studies.model_exchange import TRANSIENTS, compare, run

REFERENCE = ROOT / "models" / "leachate-robot" / "tests" / "reference"


def row(label, cs, me, ref=None):
    e_cs = np.abs(cs.error).max(axis=0) * 1e3
    e_me = np.abs(me.error).max(axis=0) * 1e3
    rk4 = ""
    if ref is not None:
        n = min(len(ref), len(me.error))
        rk4 = f"{np.abs(me.error[:n] - ref[:n]).max() * 1e6:9.3f}"
    c = me.cvode
    print(f"{label:<28} {e_cs[0]:7.4f} {e_cs[1]:7.4f} {e_cs[2]:7.4f} | {e_me[0]:7.4f} {e_me[1]:7.4f} "
          f"{e_me[2]:7.4f} | {compare(cs, me) * 1e6:8.3f} {rk4:>9} | {cs.wall:5.2f} {me.wall:5.2f} | "
          f"{c['steps']:6d} {c['rhs']:6d} {c['error_test_fails']:5d} {c['jacobians']:4d}")


def main():
    print("max |e| [mm] X Y Z, Co-Simulation | Model Exchange (CVODE) | max |CS − ME| and |ME − RK4| [µm] "
          "| wall CS, ME [s] | CVODE steps, rhs, error-test fails, Jacobians")
    for hyd in (False, True):
        for comp in (0, 1, 2):
            sv = {"hydraulics": hyd, "compensation": comp}
            label = f"Table 6 {'hydraulic' if hyd else 'ideal'} comp {comp}"
            row(label, run("CoSimulation", sv), run("ModelExchange", sv))
    for name, (duration, events) in sorted(TRANSIENTS.items()):
        ref = np.loadtxt(REFERENCE / f"{name}.csv", delimiter=",", comments="#")[:, 1:] * 1e-6
        row(name, run("CoSimulation", events=events, stop=duration),
            run("ModelExchange", events=events, stop=duration), ref)
    print("(the Jacobian columns CVODE differences are right-hand sides too: "
          "about 52 per Jacobian on top of the rhs column)")


if __name__ == "__main__":
    main()
