"""libcosim (through libcosimpy, which bundles libcosim and the FMI Library) runs the paper
scenario and agrees with the C master compiled against the FMI 2.0 headers to 1e-9 (the last bits of the
communication points differ between hosts; see test_hosts.py)."""
import subprocess

import numpy as np
from fmpy import extract, read_model_description

from conftest import fmu_path
from test_hosts import OUTPUTS, c_master


def test_libcosim_runs_the_paper_scenario_like_the_c_master(tmp_path):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    path = fmu_path("LeachateRobot")
    md = read_model_description(path)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ex = CosimExecution.from_step_size(step_size=int(1e7))  # 0.01 s in ns
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=path, instance_name="robot"))
    obs = CosimObserver.create_time_series()
    ex.add_observer(observer=obs)
    for name in OUTPUTS:
        obs.start_time_series(slave_index=idx, value_reference=vr[name], variable_type=CosimVariableType.REAL)
    assert ex.simulate_until(target_time=int(40e9))

    out = subprocess.run([str(c_master(tmp_path)), extract(path), "LeachateRobot", md.guid, "run", "40", "0.01",
                          ",".join(str(vr[n]) for n in OUTPUTS)], capture_output=True, text=True, check=True)
    c = np.array([[float(x) for x in line.split(",")] for line in out.stdout.splitlines()])
    for i, name in enumerate(OUTPUTS):
        times, steps, values = obs.time_series_real_samples(slave_index=idx, value_reference=vr[name],
                                                            from_step=0, sample_count=4001)
        assert len(values) >= 4000
        k = np.asarray(steps)
        ref = c[k, i + 1]
        scale = np.maximum(1.0, np.abs(ref))
        assert np.max(np.abs(np.asarray(values) - ref) / scale) <= 1e-9, name
