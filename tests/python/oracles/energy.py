"""The energy stored in a LeachateRobot state, from the documented formulas
(models/leachate-robot/README.md, hydraulics/README.md) and Pinocchio's mass matrix and
potential: nothing of the FMU's own books."""
import numpy as np
import pinocchio as pin

from . import arm
from . import hydraulics as hy


def ramp_integral(x: float, eps: float) -> float:
    if x <= 0.0:
        return 0.0
    if x < eps:
        return x**3 / (6.0 * eps)
    return x * x / 2.0 - eps * x / 2.0 + eps * eps / 6.0


class Params:
    """Name → value reads of an FMI 2.0 instance (fmpy FMU2Slave or FMU2Model)."""

    def __init__(self, fmu, vr):
        self.fmu, self.vr = fmu, vr

    def real(self, name):
        return self.fmu.getReal([self.vr[name]])[0]

    def boolean(self, name):
        return bool(self.fmu.getBoolean([self.vr[name]])[0])


class Books:
    """Stored energy of states of one instance: kinetic, potential, elastic, oil (J)."""

    def __init__(self, params, preset):
        self.joints = hy.read_joints(params, preset)
        self.model, self.data, _ = arm.build(params)
        self.limits = [(params.real(f"joint[{i}].min"), params.real(f"joint[{i}].max"),
                        params.real(f"joint[{i}].stop_stiffness")) for i in range(1, 6)]

    def stored(self, q, qd, theta, omega, p_a, p_b):
        m = pin.crba(self.model, self.data, q)
        m = np.triu(m) + np.triu(m, 1).T
        kinetic = 0.5 * qd @ m @ qd
        potential = pin.computePotentialEnergy(self.model, self.data, q)
        elastic = oil = 0.0
        for i, j in enumerate(self.joints):
            a = j.a
            kinetic += 0.5 * a["J_m"] * (a["N"] * omega[i]) ** 2
            delta = theta[i] - q[i]
            if j.lash > 0:
                eps = j.lash / 4.0
                elastic += j.k * ramp_integral(abs(delta) - j.lash / 2.0 + eps / 2.0, eps)
            else:
                elastic += 0.5 * j.k * delta * delta
            lo, hi, k_s = self.limits[i]
            pen = max(q[i] - hi, lo - q[i], 0.0)
            elastic += 0.5 * k_s * pen * pen
            oil += a["V_t"] * (p_a[i] ** 2 + p_b[i] ** 2) / (4.0 * a["beta"])
        return {"kinetic": kinetic, "potential": potential, "elastic": elastic, "oil": oil}
