//! The start is a true equilibrium: every state derivative vanishes at t = 0 (the energy
//! integrals aside: the valves feed the leakage, and that power is lost).
use fmu_src::FmuModel;
use leachate_robot::plant::{energy, slot, BLOCK, EN};
use leachate_robot::{LeachateRobot, Simulator};

#[test]
fn initial_state_is_stationary() {
    // the realistic preset too (backlash taken up by the gravity torques, underlapped valves
    // feeding the leakage and their null flow), its encoder ideal: a quantised reading of
    // the exact equilibrium leaves an error the integrator acts on
    for (hydraulics, preset) in [(false, 0), (true, 0), (false, 1), (true, 1)] {
        for comp in 0..4 {
            let mut m = LeachateRobot::new();
            m.config.hydraulics = hydraulics;
            m.config.compensation = comp;
            m.config.preset = preset;
            for s in &mut m.config.servos {
                s.encoder_resolution = 0.0;
            }
            let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
            let k = sim.plant.stiffness(m.inputs.temperature);
            let d = sim.plant.rhs(&sim.y, &sim.cmd, &m.inputs, &k, &sim.modes);
            for (i, v) in d.iter().enumerate().take(EN) {
                let pressure = i >= 10 && matches!((i - 10) % BLOCK, slot::P_A | slot::P_B);
                let scale = if pressure { 1e-3 } else { 1e-6 };
                assert!(
                    v.abs() < scale,
                    "hydraulics {hydraulics} preset {preset} comp {comp}: d/dt y[{i}] = {v:e}"
                );
            }
            // at rest the supply feeds the leakage only: every watt drawn is lost
            let losses: f64 = energy::LOSSES.iter().map(|&i| d[EN + i]).sum();
            assert!(
                (d[EN + energy::SUPPLIED] - losses).abs() < 1e-6 * losses.max(1.0),
                "hydraulics {hydraulics} comp {comp}: {} W drawn, {losses} W lost",
                d[EN + energy::SUPPLIED]
            );
            assert_eq!(hydraulics, losses > 1.0, "leakage losses {losses} W");
        }
    }
}
