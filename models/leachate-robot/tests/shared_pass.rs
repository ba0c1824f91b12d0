//! The command and the reference TCP made with one shared forward pass of θ_d equal
//! those made with separate passes (the compensator's on its belief, the reference on
//! the plant), whether the belief has the plant's geometry or not.
use fmu_src::FmuModel;
use leachate_robot::{LeachateRobot, Simulator};
use manipulator::compensator::{compensation_angles, Compensation};
use manipulator::kinematics::forward;
use manipulator::Vec3;

#[test]
fn one_forward_pass_serves_the_compensator_and_the_reference() {
    for length_scale in [1.0, 1.07] {
        for comp in 0..4 {
            let mut m = LeachateRobot::new();
            m.config.compensation = comp;
            m.config.comp_length_scale = length_scale;
            m.config.comp_mass_scale = 1.2;
            m.inputs.force = Vec3::new(-150.0, 20.0, 40.0);
            let sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
            let p = &sim.plant;
            for t in [0.0, 3.3, 17.25, 39.9] {
                let (c, tcp_ref) = p.reported_command(t, &sim.held, &m.inputs).unwrap();
                assert_eq!(c.theta_d, p.desired(t, &sim.held).unwrap());
                assert_eq!(tcp_ref, forward(&p.model, &c.theta_d).tcp);
                // the command's rate (which reuses the pass too) is the set-point's time
                // derivative: central differences of the reported command
                let full = p.command(t, &sim.held, &m.inputs).unwrap();
                assert_eq!((full.theta_d, full.comp), (c.theta_d, c.comp));
                if t > 0.0 {
                    let dt = 1e-4;
                    let at = |t: f64| {
                        p.reported_command(t, &sim.held, &m.inputs)
                            .unwrap()
                            .0
                            .theta_cmd
                    };
                    let fd = (at(t + dt) - at(t - dt)) / (2.0 * dt);
                    let err = (fd - full.omega_cmd).abs().max();
                    // (the compensation's own rate is a forward difference: 1e-4 relative)
                    let scale = full.omega_cmd.abs().max();
                    assert!(err < 1e-4 * scale + 1e-10, "{err:e} of {scale:e} at {t}");
                }
                let comp_alone =
                    compensation_angles(p.compensation, &p.belief, &c.theta_d, &m.inputs.force);
                assert_eq!(
                    c.comp, comp_alone,
                    "comp {comp}, length scale {length_scale}"
                );
                if p.compensation != Compensation::Off {
                    assert!(c.comp.norm() > 1e-5, "the compensator did something");
                }
                assert_eq!(c.theta_cmd, c.theta_d + c.comp + p.offsets);
            }
        }
    }
}
