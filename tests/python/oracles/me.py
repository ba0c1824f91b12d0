"""LeachateRobot as a Model Exchange FMU in fmpy: set a state, read the derivatives.

Only the FMI 2.0 calls a Model Exchange host makes; nothing of the model is imported (the
setter is the studies' host-side one)."""
import ctypes

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Model
from leachate_studies.runner import set_values


def _ptr(a):
    return a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))


class RobotME:
    """One instance in continuous-time mode after initialisation with `start` (name → value)."""

    def __init__(self, fmu: str, start: dict, unzipdir=None):
        self.md = read_model_description(fmu)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.var = {v.name: v for v in self.md.modelVariables}
        self.n = self.md.numberOfContinuousStates
        self.states = [d.variable.derivative.name for d in self.md.derivatives]
        self.fmu = FMU2Model(guid=self.md.guid, unzipDirectory=unzipdir or extract(fmu),
                             modelIdentifier=self.md.modelExchange.modelIdentifier,
                             instanceName="oracle")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.set(start)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        while self.fmu.newDiscreteStates()[0]:
            pass
        self.fmu.enterContinuousTimeMode()

    def set(self, values: dict):
        set_values(self.fmu, self.var, values)

    def real(self, name: str) -> float:
        return self.fmu.getReal([self.vr[name]])[0]

    def integer(self, name: str) -> int:
        return self.fmu.getInteger([self.vr[name]])[0]

    def boolean(self, name: str) -> bool:
        return bool(self.fmu.getBoolean([self.vr[name]])[0])

    def state(self) -> np.ndarray:
        x = np.zeros(self.n)
        self.fmu.getContinuousStates(_ptr(x), self.n)
        return x

    def derivatives(self, x: np.ndarray, t: float = 0.5) -> np.ndarray:
        """The FMU's ẋ at time t and state x (the inputs as last set)."""
        self.fmu.setTime(t)
        x = np.ascontiguousarray(x, dtype=float)
        self.fmu.setContinuousStates(_ptr(x), self.n)
        dx = np.zeros(self.n)
        self.fmu.getDerivatives(_ptr(dx), self.n)
        return dx

    def adopt(self, x: np.ndarray, t: float = 0.5) -> np.ndarray:
        """Sets the state x at time t and lets the FMU update its discrete state at an event
        (a mode the state contradicts changes); returns the state after it."""
        self.fmu.setTime(t)
        x = np.ascontiguousarray(x, dtype=float)
        self.fmu.setContinuousStates(_ptr(x), self.n)
        self.fmu.enterEventMode()
        while self.fmu.newDiscreteStates()[0]:
            pass
        self.fmu.enterContinuousTimeMode()
        return self.state()

    def index(self, state_name: str) -> int:
        return self.states.index(state_name)

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()
