"""The robot beside a plant model exported by another tool (issue 36): LeachateRobot
(paper line, hydraulics on, compensation 2) coupled to a PythonFMU power unit
(examples/power_unit/PowerUnit.py: pump, accumulator line, relief valve) by a
Gauss–Seidel loop through fmpy at 0.01 s steps, 40 s — the power unit's p_supply into the
robot, the robot's Q_supply back. Prints the median wall time of 5 runs, the robot's share
(its setReal, doStep and getReal calls), the robot alone making the same calls with the
supply held, the range of the supply and the robot's internal steps."""
import pathlib
import statistics
import subprocess
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

from leachate_studies import Runner

ROOT = pathlib.Path(__file__).resolve().parent.parent
SRC = ROOT / "examples" / "power_unit" / "PowerUnit.py"
OUT = ROOT / "target" / "power-unit"
PU = OUT / "PowerUnit.fmu"
H, STOP = 0.01, 40.0
PARAMS = {"hydraulics": True, "compensation": 2}


def power_unit():
    if not PU.exists() or PU.stat().st_mtime < SRC.stat().st_mtime:
        OUT.mkdir(parents=True, exist_ok=True)
        exe = pathlib.Path(sys.executable).parent / "pythonfmu"
        subprocess.run([str(exe), "build", "-f", str(SRC), "-d", str(OUT)], check=True,
                       capture_output=True)
    md = read_model_description(str(PU))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(str(PU)),
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="pu")
    fmu.instantiate()
    return fmu, {v.name: v.valueReference for v in md.modelVariables}


def main():
    # an optional argument: another build of LeachateRobot.fmu (to compare releases)
    r = Runner(sys.argv[1], name="robot") if len(sys.argv) > 1 else Runner(name="robot")
    pu, pv = power_unit()
    steps_vr, q_vr, p_vr = r.vr("solver.total_steps"), r.vr("Q_supply"), r.vr("p_supply")
    n = int(round(STOP / H))
    alone, coupled, share = [], [], []
    lo, hi = float("inf"), 0.0
    for _ in range(5):
        # interleaved: the robot alone, making the same calls with the supply held
        r.start(PARAMS, STOP)
        t0 = time.perf_counter()
        for k in range(n):
            r.fmu.setReal([p_vr], [21e6])
            r.fmu.doStep(currentCommunicationPoint=k * H, communicationStepSize=H)
            r.fmu.getReal([q_vr])
        alone.append(time.perf_counter() - t0)
        held_steps = r.fmu.getInteger([steps_vr])[0]
        # and coupled
        r.start(PARAMS, STOP)
        pu.reset()
        pu.setupExperiment(startTime=0.0, stopTime=STOP)
        pu.enterInitializationMode()
        pu.exitInitializationMode()
        in_robot = 0.0
        t0 = time.perf_counter()
        q = 0.0
        for k in range(n):
            t = k * H
            pu.setReal([pv["Q_load"]], [q])
            pu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            p = pu.getReal([pv["p_supply"]])[0]
            lo, hi = min(lo, p), max(hi, p)
            t1 = time.perf_counter()
            r.fmu.setReal([p_vr], [p])
            r.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=H)
            q = r.fmu.getReal([q_vr])[0]
            in_robot += time.perf_counter() - t1
        coupled.append(time.perf_counter() - t0)
        share.append(in_robot)
    steps = r.fmu.getInteger([steps_vr])[0]
    a, c, s = statistics.median(alone), statistics.median(coupled), statistics.median(share)
    print(f"robot alone (the same calls, supply held at 21 MPa): median {a:.3f} s of 5, {held_steps} internal steps")
    print(f"robot + PythonFMU power unit, Gauss–Seidel through fmpy: median {c:.3f} s of 5, "
          f"of it in the robot's calls {s:.3f} s (×{s / a:.1f} the robot alone), "
          f"{steps} internal steps; p_supply {lo:.1f}…{hi:.1f} Pa")
    pu.terminate()
    pu.freeInstance()
    r.close()


if __name__ == "__main__":
    main()
