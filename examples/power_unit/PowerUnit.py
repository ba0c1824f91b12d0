"""A hydraulic power unit for the coupled benchmark, exported by another tool (PythonFMU):
a fixed-displacement pump charging an accumulator line, whose pressure a relief valve
holds near its cracking pressure. The line's pressure p_supply is the output; the flow
Q_load the robot draws from it is the input.

    C · dp/dt = Q_pump − Q_load − K_r · (p − p_crack)

with C the line's hydraulic capacitance (accumulator gas + oil). Linear in p with Q_load
held over a step, so each doStep is solved exactly (no step-size limit from the 1 ms time
constant C/K_r)."""
import math

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class PowerUnit(Fmi2Slave):
    author = "leachate-robot-fmu"
    description = "Pump, accumulator line and relief valve: p_supply out, Q_load in"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.Q_pump = 5e-4  # m³/s (30 L/min)
        self.p_crack = 20.99e6  # Pa
        self.K_r = 5e-8  # m³/(s·Pa): the full pump flow 10 kPa above cracking
        self.C = 3.5e-11  # m³/Pa: 1 L of gas at 21 MPa (κ = 1.4) and 2 L of oil
        self.Q_load = 0.0
        self.p_supply = self.p_crack + self.Q_pump / self.K_r
        for name in ("Q_pump", "p_crack", "K_r", "C"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.tunable))
        self.register_variable(Real("Q_load", causality=Fmi2Causality.input))
        self.register_variable(Real("p_supply", causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        p_eq = self.p_crack + (self.Q_pump - self.Q_load) / self.K_r
        self.p_supply = p_eq + (self.p_supply - p_eq) * math.exp(-self.K_r * step_size / self.C)
        return True
