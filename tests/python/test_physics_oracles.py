"""The FMU's physics against implementations that share none of its code, through Model
Exchange (set a state, read the derivatives):

- the actuators, servos, joint springs and their power books against oracles/hydraulics.py,
  written from the documentation alone, at random states in both presets, near the relief
  valves' setting, the make-up valves' cavitation floor, the backlash flanks and with the
  supply failed;
- the arm's kinematics, Jacobian, gravity and joint accelerations against Pinocchio's
  (oracles/arm.py), with end stops engaged and tool forces applied."""
import math

import numpy as np
import pinocchio as pin
import pytest
from fmpy import extract

from conftest import fmu_path
from oracles import arm, hydraulics as hy
from oracles.me import RobotME

N_STATES = 200


@pytest.fixture(scope="module")
def unzipped():
    return extract(fmu_path("LeachateRobot"))


def robot(robot_fmu, unzipped, preset, **start):
    values = {"preset": preset, "trajectory": 0, "compensation": 0, "hydraulics": True}
    # joint dampers (0 by default) so that the damper terms are judged too
    values.update({f"joint[{i}].damping": 300.0 * i for i in range(1, 6)})
    values.update(start)
    return RobotME(robot_fmu, values, unzipdir=unzipped)


def log_uniform(rng, lo, hi):
    return math.copysign(math.exp(rng.uniform(math.log(lo), math.log(hi))), rng.uniform(-1, 1))


def random_block(rng, j: hy.Joint, q, kind):
    """x_v, p_A, p_B, ω, θ, z of one joint: generic, or at one of the limits."""
    a = j.a
    p_t, p_r = a["p_tank"], a["p_relief"]
    x = rng.uniform(-1.0, 1.0) if rng.uniform() < 0.8 else rng.uniform(-0.03, 0.03)
    p_a, p_b = rng.uniform(0.2e6, 22e6), rng.uniform(0.2e6, 22e6)
    if kind == "relief":  # the load pressure about the relief setting, either way
        p_l = math.copysign(p_r + rng.uniform(-2 * hy.DELTA, 3e5), rng.uniform(-1, 1))
        p_b = rng.uniform(0.2e6, 1e6)
        p_a = p_b + p_l
        if p_a < 0:
            p_a, p_b = p_b, p_b - p_l
    elif kind == "cavitation":  # a chamber at the make-up valve's floor
        low = p_t - rng.uniform(-hy.DELTA, a["dp_makeup"] + 2 * hy.DELTA)
        if rng.uniform() < 0.5:
            p_a = low
        else:
            p_b = low
    omega = log_uniform(rng, 1e-7, 0.5)
    # the spring: loads of a few kN·m, or inside / at the flanks of the play
    if j.lash > 0 and rng.uniform() < 0.5:
        delta = rng.uniform(-0.8, 0.8) * j.lash
    else:
        delta = rng.uniform(-4000, 4000) / j.k
    ki_z = rng.uniform(-1.3, 1.3)
    return [x, p_a, p_b, omega, q + delta, ki_z]


def servo_gain_ki(j: hy.Joint, p_init):
    s, a = j.s, j.a
    p_d = s["design_supply"] if s["design_supply"] > 0 else p_init
    w_max = a["Q_N"] * math.sqrt(max(p_d - a["p_tank"], 1.0) / a["dp_N"]) / (a["N"] * a["D_m"])
    kp = s["K_v"] / w_max
    return kp / s["T_i"] if s["T_i"] > 0 else 0.0


@pytest.mark.parametrize("preset", [0, 1])
def test_the_actuators_follow_their_documented_equations(robot_fmu, unzipped, preset):
    rng = np.random.default_rng(20261225 + preset)
    # the realistic case with cold oil and a warm structure: the viscosity, bulk-modulus and
    # stiffness laws are judged too
    start = {"oil_temperature": 283.15, "temperature": 318.15} if preset else {}
    # a Coulomb friction set by hand, whose breakaway the preset derives (1.5 times), in
    # both presets: the paper preset's motor J2 and joint J3 get dry friction this way
    start.update({"actuator[2].tau_coulomb": 0.8, "joint[3].friction": 7.0})
    me = robot(robot_fmu, unzipped, preset, **start)
    joints = hy.read_joints(me, preset)
    p_init = me.real("p_supply")
    lo = np.array([me.real(f"joint[{i}].min") for i in range(1, 6)])
    hi = np.array([me.real(f"joint[{i}].max") for i in range(1, 6)])
    base = me.state()
    idx = {name: me.index(name) for name in me.states}
    worst = {}
    seen = dict.fromkeys(("relief", "makeup", "integrating", "integrator held", "saturated",
                          "linear", "play", "flank", "motor friction", "reverse flow",
                          "stuck"), 0)
    kinds = ["generic", "relief", "cavitation", "failed supply"]
    for n in range(N_STATES):
        kind = kinds[n % len(kinds)]
        p_s = 0.0 if kind == "failed supply" else rng.uniform(15e6, 23e6)
        x = base.copy()
        q = rng.uniform(lo, hi)
        qd = rng.uniform(-0.3, 0.3, 5)
        blocks = []
        target = np.zeros(5)
        for i in range(5):
            x[idx[f"x.q[{i + 1}]"]] = q[i]
            x[idx[f"x.qd[{i + 1}]"]] = qd[i]
            b = random_block(rng, joints[i], q[i], kind)
            ki = servo_gain_ki(joints[i], p_init)
            b[5] = b[5] / ki if ki > 0 else 0.0
            blocks.append(b)
            # servo errors from encoder counts to saturation
            # (inside the joint range: a target outside it is held back, README)
            target[i] = np.clip(b[4] + log_uniform(rng, 1e-6, 0.3), lo[i], hi[i])
            for name, v in zip(("spool", "p_A", "p_B", "omega", "theta", "servo_integral"), b):
                x[idx[f"x.{name}[{i + 1}]"]] = v
        at_rest = n % 5 == 4
        if at_rest:  # motors at rest: Karnopp's rule sticks some, breaks others loose
            for i in range(5):
                x[idx[f"x.omega[{i + 1}]"]] = 0.0
                blocks[i][3] = 0.0
                if n % 10 == 9:  # chambers near holding the spring: most motors stick
                    j, b = joints[i], blocks[i]
                    tau, _ = hy.spring(j, b[4] - q[i], -qd[i])
                    b[1] = b[2] + tau / (j.a["N"] * j.a["D_m"]) + rng.normal(0.0, 2e5)
                    x[idx[f"x.p_A[{i + 1}]"]] = b[1]
        me.set({"p_supply": p_s, **{f"q_target[{i + 1}]": target[i] for i in range(5)}})
        # the discrete state follows the state set at an event: the friction modes and the
        # encoder counts; nothing continuous changes (no motor is stopping)
        assert np.array_equal(me.adopt(x), x)
        dx = me.derivatives(x)
        books = dict.fromkeys(("supplied", "throttling", "leakage", "relief", "makeup",
                               "reducer_friction", "motor_viscous", "friction",
                               "joint_damping"), 0.0)
        for i, (j, b) in enumerate(zip(joints, blocks)):
            xv, p_a, p_b, omega, theta, z = b
            assert me.real(f"theta_cmd[{i + 1}]") == pytest.approx(target[i], abs=1e-15)
            tau, damping = hy.spring(j, theta - q[i], omega - qd[i])
            mode = me.integer(f"friction_mode[{i + 1}]")
            dry = j.a["tau_stiction"] > 0 or j.a["seal_friction"] > 0
            want_mode = hy.karnopp(j.a, p_a, p_b, omega, tau) if dry else hy.REGULARISED
            assert mode == want_mode, (kind, i + 1, mode, want_mode)
            seen["stuck"] += mode == hy.STUCK
            r = j.s["encoder_resolution"]
            if r > 0:
                assert me.integer(f"encoder_count[{i + 1}]") * r == pytest.approx(
                    hy.servo_reading(j, theta), abs=1e-15)
            u, dz = hy.servo(j, theta, omega, z, target[i], 0.0, p_init)
            (dxv, dpa, dpb, domega), w = hy.actuator(j.a, xv, p_a, p_b, omega, u, p_s, tau, mode)
            a = j.a
            c = 2 * a["beta"] / a["V_t"]
            scales = {"spool": 1 / a["tau_v"], "p_A": c * a["Q_N"], "p_B": c * a["Q_N"],
                      "omega": a["D_m"] * a["p_relief"] / (a["J_m"] * a["N"])}
            for name, want in zip(("spool", "p_A", "p_B", "omega"), (dxv, dpa, dpb, domega)):
                got = dx[idx[f"x.{name}[{i + 1}]"]]
                err = abs(got - want) / scales[name]
                worst[name] = max(worst.get(name, 0.0), err)
                assert err <= 1e-9, (kind, i + 1, name, got, want, b)
            assert dx[idx[f"x.theta[{i + 1}]"]] == (0.0 if mode == hy.STUCK else omega)
            assert dx[idx[f"x.servo_integral[{i + 1}]"]] == pytest.approx(dz, abs=1e-15), (kind, i + 1)
            # the documented books balance with the documented stored energies
            losses = sum(w[k] for k in ("throttling", "leakage", "relief", "makeup",
                                        "reducer_friction", "motor_viscous", "friction"))
            stored = w["to_load"] + w["oil_rate"] + w["kinetic_rate"]
            assert w["supplied"] == pytest.approx(losses + stored, rel=1e-9, abs=1e-6)
            for k in books:
                books[k] += w.get(k, 0.0)
            # what the states exercised
            seen["relief"] += w["relief"] > 0
            seen["makeup"] += w["makeup"] > 0
            seen["integrating"] += dz != 0
            seen["integrator held"] += dz == 0 and servo_gain_ki(j, p_init) > 0
            seen["saturated"] += abs(u) >= 1
            seen["linear"] += abs(u) < 0.9
            seen["play"] += j.lash > 0 and tau == damping == 0
            seen["flank"] += j.lash > 0 and 0 < abs(tau) < j.k * j.lash / 8
            seen["motor friction"] += w["friction"] > 0
            seen["reverse flow"] += w["supplied"] < 0
            books["joint_damping"] += damping
            bearing = me.integer(f"bearing_mode[{i + 1}]")
            assert bearing == (hy.REGULARISED if j.stiction == j.friction == 0 else
                               hy.FORWARD if qd[i] > 0 else hy.BACKWARD), (i + 1, bearing)
            books["friction"] += hy.bearing_friction(bearing, qd[i], j.friction, j.stiction,
                                                     a["omega_stribeck"], a["omega_stick"]) * qd[i]
        for k, want in books.items():
            got = dx[idx[f"x.energy.{k}"]]
            worst[k] = max(worst.get(k, 0.0), abs(got - want) / (abs(want) + 1.0))
            assert got == pytest.approx(want, rel=1e-9, abs=1e-6), (kind, k, got, want)
    me.close()
    print(f"preset {preset}: worst relative deviation", {k: f"{v:.1e}" for k, v in worst.items()})
    print(f"preset {preset}: joint states exercising", seen)
    wanted = ["relief", "makeup", "integrating", "integrator held", "saturated", "linear",
              "reverse flow"]
    if preset == 1:
        wanted += ["play", "flank", "motor friction", "stuck"]
    assert all(seen[k] >= 5 for k in wanted), seen


def test_the_arm_agrees_with_pinocchio(robot_fmu, unzipped):
    rng = np.random.default_rng(5)
    me = robot(robot_fmu, unzipped, 1)  # realistic: bearing friction and backlash in play
    joints = hy.read_joints(me, 1)
    model, data, tcp = arm.build(me)
    lo = np.array([me.real(f"joint[{i}].min") for i in range(1, 6)])
    hi = np.array([me.real(f"joint[{i}].max") for i in range(1, 6)])
    stops = [(me.real(f"joint[{i}].stop_stiffness"), me.real(f"joint[{i}].stop_damping"))
             for i in range(1, 6)]
    base = me.state()
    idx = {name: me.index(name) for name in me.states}
    worst = dict.fromkeys(("tcp", "tcp_velocity", "gravity", "qdd", "external"), 0.0)
    for n in range(N_STATES):
        force = rng.uniform(-2000, 2000, 3) if n % 2 else np.zeros(3)
        me.set({f"F_tool.{c}": force[k] for k, c in enumerate("xyz")})
        # a quarter of the states with some joints beyond their end stops
        q = rng.uniform(lo, hi)
        if n % 4 == 3:
            for i in rng.choice(5, 2, replace=False):
                q[i] = (hi[i] if rng.uniform() < 0.5 else lo[i]) + rng.uniform(-0.02, 0.02)
        qd = rng.uniform(-0.5, 0.5, 5)
        x = base.copy()
        theta = q + rng.uniform(-3000, 3000, 5) / np.array([j.k for j in joints])
        omega = qd + rng.uniform(-0.01, 0.01, 5)
        for i in range(5):
            x[idx[f"x.q[{i + 1}]"]], x[idx[f"x.qd[{i + 1}]"]] = q[i], qd[i]
            x[idx[f"x.theta[{i + 1}]"]], x[idx[f"x.omega[{i + 1}]"]] = theta[i], omega[i]
        # the bearings' modes follow the state at an event: each slides the way it turns
        assert np.array_equal(me.adopt(x), x)
        dx = me.derivatives(x)
        p, jac = arm.tcp_and_jacobian(model, data, tcp, q)
        got_tcp = np.array([me.real(f"tcp.{c}") for c in "xyz"])
        got_v = np.array([me.real(f"tcp_velocity.{c}") for c in "xyz"])
        worst["tcp"] = max(worst["tcp"], np.abs(got_tcp - p).max())
        worst["tcp_velocity"] = max(worst["tcp_velocity"], np.abs(got_v - jac @ qd).max())
        assert np.allclose(got_tcp, p, rtol=0, atol=1e-12), (q, got_tcp, p)
        assert np.allclose(got_v, jac @ qd, rtol=0, atol=1e-12)
        g = pin.computeGeneralizedGravity(model, data, q)
        got_g = np.array([me.real(f"tau_gravity[{i}]") for i in range(1, 6)])
        worst["gravity"] = max(worst["gravity"], np.abs(got_g - g).max() / np.abs(g).max())
        assert np.allclose(got_g, g, rtol=1e-10, atol=1e-9), (got_g, g)
        tau = jac.T @ force
        stop_loss = 0.0
        for i, j in enumerate(joints):
            tau[i] += hy.spring(j, theta[i] - q[i], omega[i] - qd[i])[0]
            torque, loss = arm.end_stop(q[i], qd[i], lo[i], hi[i], *stops[i])
            mode = me.integer(f"bearing_mode[{i + 1}]")
            want = hy.REGULARISED if j.stiction == j.friction == 0 else (
                hy.FORWARD if qd[i] > 0 else hy.BACKWARD)
            assert mode == want, (i + 1, mode, want)
            tau[i] += torque - hy.bearing_friction(mode, qd[i], j.friction, j.stiction,
                                                   j.a["omega_stribeck"], j.a["omega_stick"])
            stop_loss += loss
        qdd = pin.aba(model, data, q, qd, tau)
        got = np.array([dx[idx[f"x.qd[{i + 1}]"]] for i in range(5)])
        scale = np.abs(qdd).max() + 1.0
        worst["qdd"] = max(worst["qdd"], np.abs(got - qdd).max() / scale)
        assert np.abs(got - qdd).max() <= 1e-9 * scale, (n, got, qdd)
        assert dx[idx["x.energy.external"]] == pytest.approx(force @ (jac @ qd), rel=1e-9, abs=1e-9)
        assert dx[idx["x.energy.end_stops"]] == pytest.approx(stop_loss, rel=1e-9, abs=1e-9)
        worst["external"] = max(worst["external"],
                                abs(dx[idx["x.energy.external"]] - force @ (jac @ qd)))
    me.close()
    print("arm vs Pinocchio, worst:", {k: f"{v:.1e}" for k, v in worst.items()})

