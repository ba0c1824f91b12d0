"""The valve-controlled actuators, their servos and the joint springs of LeachateRobot,
written from hydraulics/README.md and models/leachate-robot/README.md ("Presets",
"Equations of the arm, the joints and the command") without reading the model's code.

Every value comes from the FMU's own parameters (read through getReal after
initialisation); an effect parameter left negative takes its preset's value from the
README's preset table. All SI; angles link-referred."""
import math
from dataclasses import dataclass

DELTA = 1e4  # the root regularisation δ, also the relief and make-up ramps' width (Pa)
T40 = 313.15


def ramp(x: float, eps: float) -> float:
    if x <= 0.0:
        return 0.0
    if x < eps:
        return x * x / (2.0 * eps)
    return x - eps / 2.0


def ramp_slope(x: float, eps: float) -> float:
    if x <= 0.0:
        return 0.0
    return x / eps if x < eps else 1.0


def rsqrt(dp: float, d: float) -> float:
    return dp / (dp * dp + d * d) ** 0.25


def sgn(x: float) -> float:
    return float(x > 0) - float(x < 0)


def clamp(x, lo, hi):
    return min(max(x, lo), hi)


def deadband(u: float, db: float) -> float:
    u = clamp(u, -1.0, 1.0)
    return sgn(u) * max(abs(u) - db, 0.0) / (1.0 - db)


def nu(t: float) -> float:
    """Kinematic viscosity (mm²/s): Walther through (40 °C, 46) and (100 °C, 6.8)."""
    w = lambda v: math.log10(math.log10(v + 0.7))  # noqa: E731
    b = (w(46.0) - w(6.8)) / (math.log10(T40 + 60.0) - math.log10(T40))
    a = w(46.0) + b * math.log10(T40)
    return 10.0 ** (10.0 ** (a - b * math.log10(t))) - 0.7


# the README's preset table, realistic column (an effect left negative takes it)
REALISTIC = {
    "tau_coulomb": lambda a: a["D_m"] * 0.2e6,
    "tau_stiction": lambda a: a["D_m"] * 0.3e6,
    "seal_friction": lambda a: 0.01,
    "underlap": lambda a: 0.01,
}
JOINT_FRICTION = [50.0, 10.0, 5.0, 2.0, 1.0]
JOINT_LASH = [math.radians(0.05)] * 4 + [0.0]


@dataclass
class Joint:
    """One joint's actuator, servo and spring parameters."""

    a: dict  # actuator[i].* at the oil temperature
    s: dict  # servo[i].*
    k: float  # joint stiffness at the structure temperature
    d: float
    lash: float
    friction: float
    stiction: float


def read_joints(me, preset: int) -> list:
    """The five joints' parameters as the FMU reports them, the preset applied."""
    t_oil = me.real("oil_temperature")
    t = me.real("temperature")
    c_t = me.real("robot.stiffness_temp_coeff")
    out = []
    for i in range(1, 6):
        a = {n: me.real(f"actuator[{i}].{n}") for n in (
            "tau_v", "deadband", "Q_N", "dp_N", "p_tank", "V_t", "beta", "C_tm", "D_m", "J_m",
            "b_m", "N", "eta", "p_relief", "dp_relief", "dp_makeup", "omega_s", "tau_coulomb",
            "tau_stiction", "omega_stribeck", "omega_stick", "seal_friction", "underlap")}
        # a breakaway left to the preset follows a Coulomb friction set by hand, at the
        # preset's ratio 1.5 (the README's preset table)
        if a["tau_stiction"] < 0 and a["tau_coulomb"] >= 0:
            a["tau_stiction"] = 1.5 * a["tau_coulomb"]
        for name, value in REALISTIC.items():
            if a[name] < 0:
                a[name] = value(a) if preset == 1 else 0.0
        if t_oil != T40:
            mu = nu(t_oil) / 46.0 * (1.0 - 6.5e-4 * (t_oil - T40))
            a["C_tm"] /= mu
            a["b_m"] *= mu
            a["beta"] *= math.exp(-0.005 * (t_oil - T40))
        s = {n: me.real(f"servo[{i}].{n}") for n in (
            "K_v", "T_i", "feedforward", "velocity_damping", "encoder_resolution",
            "deadband_belief", "design_supply")}
        s["deadband_compensation"] = me.boolean(f"servo[{i}].deadband_compensation")
        if s["encoder_resolution"] < 0:
            s["encoder_resolution"] = 2 * math.pi / 2**16 if preset == 1 else 0.0
        if s["deadband_belief"] < 0:
            s["deadband_belief"] = 0.8 if preset == 1 else 1.0
        friction = me.real(f"joint[{i}].friction")
        stiction = me.real(f"joint[{i}].stiction")
        lash = me.real(f"joint[{i}].lash")
        if stiction < 0 and friction >= 0:
            stiction = 1.5 * friction
        if friction < 0:
            friction = JOINT_FRICTION[i - 1] if preset == 1 else 0.0
        if stiction < 0:
            stiction = 1.5 * friction if preset == 1 else 0.0
        if lash < 0:
            lash = JOINT_LASH[i - 1] if preset == 1 else 0.0
        k = me.real(f"joint[{i}].stiffness") * (1.0 + c_t * (t - 293.15))
        out.append(Joint(a, s, k, me.real(f"joint[{i}].damping"), lash, friction, stiction))
    return out


def dry_friction(v, fc, fs, v_st, v_d):
    """[F_c + (F_s − F_c)·exp(−(v/v_st)²)]·v/sqrt(v² + v_d²)."""
    return (fc + (fs - fc) * math.exp(-((v / v_st) ** 2))) * v / math.sqrt(v * v + v_d * v_d)


def bearing_friction(mode, v, fc, fs, v_st, v_d):
    """A joint bearing's friction torque in `mode` (bearing_mode[j]): regularised, or sliding
    with the Stribeck level against the mode's direction (a stuck bearing holds what its link
    needs, which only the whole arm's equations say)."""
    if mode == REGULARISED:
        return dry_friction(v, fc, fs, v_st, v_d)
    assert mode in (FORWARD, BACKWARD), mode
    level = fc + (fs - fc) * math.exp(-((v / v_st) ** 2))
    return level if mode == FORWARD else -level


def spring(j: Joint, delta: float, slip: float):
    """The joint spring's torque on the link and its damper's loss."""
    if j.lash <= 0.0:
        return j.k * delta + j.d * slip, j.d * slip * slip
    eps = j.lash / 4.0
    x = abs(delta) - j.lash / 2.0 + eps / 2.0
    dz, slope = sgn(delta) * ramp(x, eps), ramp_slope(x, eps)
    return j.k * dz + j.d * slope * slip, j.d * slope * slip * slip


def servo_reading(j: Joint, theta):
    """What the encoder reads: the nearest count (round half away from zero)."""
    r = j.s["encoder_resolution"]
    return r * math.copysign(math.floor(abs(theta / r) + 0.5), theta) if r > 0 else theta


def servo(j: Joint, theta, omega, z, theta_cmd, omega_cmd, p_supply_init):
    """The valve command u and ż."""
    a, s = j.a, j.s
    meas = servo_reading(j, theta)
    p_d = s["design_supply"] if s["design_supply"] > 0 else p_supply_init
    w_max = a["Q_N"] * math.sqrt(max(p_d - a["p_tank"], 1.0) / a["dp_N"]) / (a["N"] * a["D_m"])
    kp = s["K_v"] / w_max
    ki = kp / s["T_i"] if s["T_i"] > 0 else 0.0
    kff = s["feedforward"] / w_max
    kd = s["velocity_damping"] * kp
    e = theta_cmd - meas
    raw = ki * z
    u0 = kp * e + clamp(raw, -1.0, 1.0) + kff * omega_cmd + kd * (omega_cmd - omega)
    dbh = min(s["deadband_belief"] * a["deadband"], 0.5) if s["deadband_compensation"] else 0.0
    u = clamp(sgn(u0) * (abs(u0) * (1.0 - dbh) + dbh), -1.0, 1.0) if u0 != 0 else 0.0
    stop = (ki == 0.0 or (u >= 1 and e > 0) or (u <= -1 and e < 0)
            or (raw >= 1 and e > 0) or (raw <= -1 and e < 0))
    return u, 0.0 if stop else e


# the motor's dry-friction modes (hydraulics/README.md): as friction_mode[j] numbers them
REGULARISED, STUCK, FORWARD, BACKWARD = 0, 1, 2, 3


def breakaway(a: dict, p_a, p_b):
    """F_s + f_s·D_m·max(p_A + p_B, 0): what a stuck motor holds (N·m at its shaft)."""
    return a["tau_stiction"] + a["seal_friction"] * a["D_m"] * max(p_a + p_b, 0.0)


def karnopp(a: dict, p_a, p_b, omega, tau):
    """The mode a motor with dry friction takes: sliding the way it turns; at rest stuck while
    |D_m·p_L − τ/N| is within breakaway, else sliding the way that drive pushes."""
    drive = a["D_m"] * (p_a - p_b) - tau / a["N"]
    if omega > 0 or (omega == 0 and drive > breakaway(a, p_a, p_b)):
        return FORWARD
    if omega < 0 or drive < -breakaway(a, p_a, p_b):
        return BACKWARD
    return STUCK


def actuator(a: dict, x, p_a, p_b, omega, u, p_s, tau, mode=REGULARISED):
    """ẋ_v, ṗ_A, ṗ_B, ω̇ and the power flows of hydraulics/README.md, the motor's dry
    friction in `mode`."""
    p_t = a["p_tank"]
    ps = max(p_s, p_t)
    k = a["Q_N"] * math.sqrt(2.0 / a["dp_N"])
    dl = DELTA / 2.0
    o1, o2 = max(x + a["underlap"], 0.0), max(a["underlap"] - x, 0.0)
    q_pa, q_bt = k * o1 * rsqrt(ps - p_a, dl), k * o1 * rsqrt(p_b - p_t, dl)
    q_pb, q_at = k * o2 * rsqrt(ps - p_b, dl), k * o2 * rsqrt(p_a - p_t, dl)
    q_a, q_b = q_pa - q_at, q_bt - q_pb
    p_l = p_a - p_b
    n, dm = a["N"], a["D_m"]
    q_r = a["Q_N"] / a["dp_relief"] * (ramp(p_l - a["p_relief"], DELTA)
                                        - ramp(-p_l - a["p_relief"], DELTA))
    q_ma = a["Q_N"] / a["dp_makeup"] * ramp(p_t - p_a, DELTA)
    q_mb = a["Q_N"] / a["dp_makeup"] * ramp(p_t - p_b, DELTA)
    c = 2.0 * a["beta"] / a["V_t"]
    motor = dm * n * omega
    leak = a["C_tm"] * p_l
    dpa = c * (q_a - motor - leak - q_r + q_ma)
    dpb = c * (-q_b + motor + leak + q_r + q_mb)
    tau_f = (1 - a["eta"]) * max(abs(dm * p_l), abs(tau / n)) * omega / math.hypot(omega, a["omega_s"])
    level = (a["tau_coulomb"] + (a["tau_stiction"] - a["tau_coulomb"])
             * math.exp(-((omega / a["omega_stribeck"]) ** 2))
             + a["seal_friction"] * dm * max(p_a + p_b, 0.0))
    sign = {REGULARISED: omega / math.hypot(omega, a["omega_stick"]), STUCK: 0.0,
            FORWARD: 1.0, BACKWARD: -1.0}[mode]
    tau_c = level * sign
    domega = (dm * p_l - tau_f - tau_c - a["b_m"] * n * omega - tau / n) / (a["J_m"] * n)
    if mode == STUCK:
        domega = 0.0
    dx = (deadband(u, a["deadband"]) - x) / a["tau_v"]
    q_supply = q_pa + q_pb
    q_return = q_at + q_bt - q_ma - q_mb
    wm = n * omega
    power = {
        "supplied": ps * q_supply - p_t * q_return,
        "throttling": q_pa * (ps - p_a) + q_bt * (p_b - p_t) + q_pb * (ps - p_b) + q_at * (p_a - p_t),
        "leakage": leak * p_l,
        "relief": q_r * p_l,
        "makeup": q_ma * (p_t - p_a) + q_mb * (p_t - p_b),
        "reducer_friction": tau_f * wm,
        "motor_viscous": a["b_m"] * wm * wm,
        "friction": tau_c * wm,
        # what the books balance: the load's power and the stored energies' rates
        "to_load": tau * omega,
        "oil_rate": a["V_t"] / (2 * a["beta"]) * (p_a * dpa + p_b * dpb),
        "kinetic_rate": a["J_m"] * wm * n * domega,
    }
    return (dx, dpa, dpb, domega), power
