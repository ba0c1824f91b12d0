//! LeachateRobot against the mechanics crate's statics, against a converged reference,
//! and the paper's ±0.1 mm claim with hydraulic actuators.
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};
use manipulator::compensator::compensation_angles;
use manipulator::kinematics::forward;
use manipulator::statics::compliant_equilibrium;
use manipulator::{Vec3, Vec5};

fn run(m: &LeachateRobot, comm: f64, until: f64, every: f64) -> Vec<(f64, Vec3, Vec5)> {
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let n = (until / comm).round() as usize;
    let stride = (every / comm).round() as usize;
    let mut out = vec![(0.0, sim.out.tcp - sim.out.tcp_ref, sim.cmd.theta_d)];
    for k in 0..n {
        sim.step(k as f64 * comm, comm, &m.inputs).unwrap();
        if (k + 1) % stride == 0 {
            out.push((sim.time, sim.out.tcp - sim.out.tcp_ref, sim.cmd.theta_d));
        }
    }
    out
}

#[test]
fn ideal_actuators_agree_with_the_static_model_within_a_micrometre() {
    for comp in [0, 1, 2] {
        let mut m = LeachateRobot::new();
        m.config.hydraulics = false;
        m.config.compensation = comp;
        let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
        let (model, belief) = (&sim.plant.model, &sim.plant.belief);
        let k = model.robot.stiffness_nominal();
        let mut worst: f64 = 0.0;
        let (mut dyn_max, mut st_max) = (Vec3::zeros(), Vec3::zeros());
        for (_, e, theta_d) in run(&m, 0.01, 40.0, 0.1) {
            let theta = theta_d
                + compensation_angles(sim.plant.compensation, belief, &theta_d, &Vec3::zeros());
            let q = compliant_equilibrium(model, &theta, &Vec3::zeros(), &k).unwrap();
            let e_static = forward(model, &q).tcp - forward(model, &theta_d).tcp;
            worst = worst.max((e - e_static).amax());
            dyn_max = dyn_max.zip_map(&e, |a, b| a.max(b.abs()));
            st_max = st_max.zip_map(&e_static, |a, b| a.max(b.abs()));
        }
        assert!(
            worst < 1e-6,
            "comp {comp}: dynamic vs static {:.3} µm",
            worst * 1e6
        );
        // hence the Table 6 maxima are the static ones
        assert!(
            (dyn_max - st_max).amax() < 1e-6,
            "comp {comp}: {dyn_max} vs {st_max}"
        );
    }
}

#[test]
fn hydraulic_arm_with_full_compensation_holds_a_tenth_of_a_millimetre() {
    let m = LeachateRobot::new();
    assert!(m.config.hydraulics && m.config.compensation == 2);
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    for k in 0..4000 {
        sim.step(k as f64 * 0.01, 0.01, &m.inputs).unwrap();
    }
    let e = sim.max_error;
    assert!(e.amax() <= 1e-4, "max |e| = {:?} mm", e * 1e3);
    // and without compensation the arm sags as the statics say
    let mut off = LeachateRobot::new();
    off.config.compensation = 0;
    let mut sim = Simulator::new(&off.config, &off.inputs, 0.0).unwrap();
    for k in 0..4000 {
        sim.step(k as f64 * 0.01, 0.01, &off.inputs).unwrap();
    }
    assert!(
        (sim.max_error.z * 1e3 - 1.641).abs() < 0.02,
        "{}",
        sim.max_error.z * 1e3
    );
}

#[test]
fn unreachable_tcp_target_holds_the_last_valid_command() {
    let mut m = LeachateRobot::new();
    m.config.trajectory = 1;
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    sim.step(0.0, 0.01, &m.inputs).unwrap();
    let held = sim.held;
    let mut far = m.inputs;
    far.tcp_target = Vec3::new(9.0, 0.0, 0.0);
    let w = sim.update_target(&far).expect("a warning");
    assert!(w.contains("unreachable") && w.contains("holding"), "{w}");
    assert!(!sim.target_valid);
    sim.step(0.01, 0.01, &far).unwrap();
    assert_eq!(sim.held, held);
    assert!(sim.out.tcp.iter().all(|v| v.is_finite()));
    // the warning is given once, not every step
    assert!(sim.update_target(&far).is_none());
}
