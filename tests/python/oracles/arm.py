"""The arm of LeachateRobot as a Pinocchio model, built from the FMU's own parameters and the
frames, masses and joint laws of models/leachate-robot/README.md ("Equations of the arm, the
joints and the command"): Pinocchio's kinematics, Jacobians, gravity and articulated-body
algorithm share no code with the model's."""
import math

import numpy as np
import pinocchio as pin

# (FMU name, body, rod length or 0 for a point mass), from the README's list of masses
MASSES = [
    ("link2", 2, "L2"),
    ("J3_actuator", 2, None),
    ("link3", 3, "L3"),
    ("J4_actuator", 3, None),
    ("J5_motor", 4, None),
    ("drill", 5, None),
]
ROD = {"L2": 1.50, "L3": 1.65}  # the rods keep the default lengths (README)


def _ry(a):
    return pin.utils.rotate("y", a)


def build(me):
    """Pinocchio model and data of the arm the FMU instance `me` (oracles.me.RobotME) holds."""
    r = {n: me.real(f"robot.{n}") for n in ("a1", "h1", "L2", "L3", "L5", "gravity")}
    m = pin.Model()
    eye = np.eye(3)
    joints = []
    # J1 about world z; J2, J3 about −y of the parent body's frame; J4 about x; J5 about y
    specs = [
        (pin.SE3(eye, np.zeros(3)), pin.JointModelRZ()),
        (pin.SE3(eye, np.array([r["a1"], 0.0, r["h1"]])),
         pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0]))),
        (pin.SE3(_ry(math.pi), np.array([r["L2"], 0.0, 0.0])),
         pin.JointModelRevoluteUnaligned(np.array([0.0, -1.0, 0.0]))),
        (pin.SE3(eye, np.array([r["L3"], 0.0, 0.0])), pin.JointModelRX()),
        (pin.SE3(eye, np.zeros(3)), pin.JointModelRY()),
    ]
    parent = 0
    for i, (placement, model) in enumerate(specs):
        parent = m.addJoint(parent, model, placement, f"J{i + 1}")
        joints.append(parent)
    for name, body, rod in MASSES:
        mass = me.real(f"robot.mass.{name}")
        x = me.real(f"robot.mass_position.{name}")
        length = ROD[rod] if rod else 0.0
        inertia = np.diag([0.0, 1.0, 1.0]) * mass * length**2 / 12.0
        m.appendBodyToJoint(joints[body - 1], pin.Inertia(mass, np.array([x, 0.0, 0.0]), inertia),
                            pin.SE3.Identity())
    m.armature = np.array([me.real(f"joint[{i}].armature") for i in range(1, 6)])
    m.gravity.linear = np.array([0.0, 0.0, -r["gravity"]])
    tcp = m.addFrame(pin.Frame("tcp", joints[4], pin.SE3(eye, np.array([r["L5"], 0.0, 0.0])),
                               pin.FrameType.OP_FRAME))
    return m, m.createData(), tcp


def tcp_and_jacobian(m, d, tcp, q):
    """TCP position and its linear Jacobian (world-aligned)."""
    pin.forwardKinematics(m, d, q)
    pin.updateFramePlacements(m, d)
    jac = pin.computeFrameJacobian(m, d, q, tcp, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    return d.oMf[tcp].translation.copy(), jac[:3, :]


def end_stop(q, qd, lo, hi, k_s, alpha):
    """The Hunt–Crossley end stop of the README: torque on the joint and its loss."""
    if q > hi:
        pen, s = q - hi, 1.0
    elif q < lo:
        pen, s = lo - q, -1.0
    else:
        return 0.0, 0.0
    rate = s * qd
    force = max(0.0, k_s * pen * (1.0 + alpha * rate))
    loss = k_s * alpha * pen * rate * rate if force > 0 else -k_s * pen * rate
    return -s * force, loss
