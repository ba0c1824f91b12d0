"""Inputs that move at every communication point (issue 36): a seeded random walk on
`p_supply` (within ±1 MPa of 21 MPa), on `F_tool` (all three axes, within ±200 N) or on
`temperature` (within ±5 K), held over each step (zero-order hold). The FMU carries its
step size and Jacobian over such changes instead of restarting, and takes a change too
small to matter before its next internal step there; the TCP of the default run must stay
within 1.5 µm of a tight run (tolerance 1e-10, every step ending at a communication point,
so every change taken where it is made) of the same FMU with the same inputs, at
communication steps of 1 ms, 10 ms and 100 ms, through fmpy."""
import random

import numpy as np
import pytest
from leachate_studies import Runner

DURATION = 2.0  # s of the paper line: its start, the ramp and the servo's hardest work
TCP = ["tcp.x", "tcp.y", "tcp.z"]


def walk(name, h, seed=11):
    """Input values before each step of size h: a random walk whose increments scale
    with sqrt(h) (the same signal at every communication step), reflected at its range."""
    g = random.Random(seed)
    base, span, step = {
        "p_supply": (21e6, 1e6, 60e3),
        "F_tool": (0.0, 200.0, 15.0),
        "temperature": (293.15, 5.0, 0.3),
    }[name]
    n = int(round(DURATION / h))
    axes = 3 if name == "F_tool" else 1
    x = np.zeros(axes)
    out = []
    for _ in range(n):
        x += np.array([g.uniform(-1, 1) for _ in range(axes)]) * step * (h / 0.01) ** 0.5
        x = np.where(x > span, 2 * span - x, x)
        x = np.where(x < -span, -2 * span - x, x)
        out.append(base + x)
    return out


def run(r, name, h, values, tight):
    params = {"hydraulics": True, "compensation": 2}
    if tight:
        # every input at its communication point: steps end there (none runs past one,
        # so no change is taken at the next internal step)
        params["solver.tolerance"] = 1e-10
        params["solver.interpolate"] = False
    r.start(params, DURATION)
    vrs = [r.vr(f"F_tool.{a}") for a in "xyz"] if name == "F_tool" else [r.vr(name)]
    tcp = []
    steps = r.vr("solver.total_steps")
    for k, v in enumerate(values):
        r.fmu.setReal(vrs, list(v))
        r.fmu.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        tcp.append(r.get(TCP))
    return np.array(tcp), r.fmu.getInteger([steps])[0]


@pytest.fixture(scope="module")
def runner():
    r = Runner(name="moving")
    yield r
    r.close()


@pytest.mark.parametrize("h", [1e-3, 1e-2, 1e-1])
@pytest.mark.parametrize("name", ["p_supply", "F_tool", "temperature"])
def test_a_moving_input_is_integrated_as_accurately_as_a_tight_run(runner, name, h):
    values = walk(name, h)
    got, steps = run(runner, name, h, values, tight=False)
    ref, tight_steps = run(runner, name, h, values, tight=True)
    dev = np.abs(got - ref).max()
    assert dev <= 1.5e-6, f"{name} at {h} s: {dev * 1e6:.3f} µm ({steps} steps, tight {tight_steps})"
    # and no more than the default tolerance's own accuracy on this path (at most 0.21 µm
    # measured, at 1 ms on p_supply): taking changes 1000 times the tolerance at the next
    # internal step gives 1.0–1.4 µm (tried)
    assert dev <= 0.5e-6, f"{name} at {h} s: {dev * 1e6:.3f} µm"
    # the inputs did move the arm (a flat comparison would prove nothing)
    held, _ = run(runner, name, h, [values[0]] * len(values), tight=False)
    assert np.abs(held - got).max() > 10 * dev, f"{name}: the inputs did not move the TCP"
