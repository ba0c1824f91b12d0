//! The start is a true equilibrium: every state derivative vanishes at t = 0.
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};

#[test]
fn initial_state_is_stationary() {
    for hydraulics in [false, true] {
        for comp in 0..4 {
            let mut m = LeachateRobot::new();
            m.config.hydraulics = hydraulics;
            m.config.compensation = comp;
            let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
            let k = sim.plant.stiffness(m.inputs.temperature);
            let d = sim.plant.rhs(&sim.y, &sim.cmd, &m.inputs, &k);
            for (i, v) in d.iter().enumerate() {
                let scale = if (10..35).contains(&i) && (i - 10) % 5 == 1 {
                    1e-3
                } else {
                    1e-6
                };
                assert!(
                    v.abs() < scale,
                    "hydraulics {hydraulics} comp {comp}: d/dt y[{i}] = {v:e}"
                );
            }
        }
    }
}
