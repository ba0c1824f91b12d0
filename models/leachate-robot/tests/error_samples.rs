//! `tcp_error_max` does not depend on the host's communication step: between
//! communication points it samples |tcp − tcp_ref| every `tcp_error.sample_period`
//! from the integrator's dense output. Checked against the stored RK4 references
//! (independent integrator, |tcp_error| every 10 ms), whose maximum it must reproduce
//! at every communication step, up to one long doStep over the whole run.
use leachate_robot::scenarios::{self, Reference};
use leachate_robot::sim::StepError;
use leachate_robot::Simulator;

fn reference_max(name: &str) -> [f64; 3] {
    let r = Reference::read(name).unwrap();
    let mut m = [0.0f64; 3];
    for row in &r.rows {
        for i in 0..3 {
            m[i] = m[i].max(row[i].abs());
        }
    }
    m
}

#[test]
fn the_running_maximum_matches_the_reference_at_any_communication_step() {
    // the limit cycles (kv50_j3, kv30_j1) are left out: their phase drifts by a few µm over 20 s
    // between any two integrators, which this maximum would inherit
    for (name, comms) in [
        ("paper_line", &[0.01, 0.1, 1.0, 40.0][..]),
        ("force_step", &[0.01, 0.1, 1.0, 2.0][..]),
        ("supply_drop", &[0.1, 2.0][..]),
        ("temperature_step", &[0.1, 2.0][..]),
    ] {
        let sc = scenarios::by_name(name).unwrap();
        let r = reference_max(name);
        for &comm in comms {
            let sim = sc.simulate(comm, |_| {}, |_, _| {}).unwrap();
            for (i, (got, want)) in sim.max_error.iter().zip(r).enumerate() {
                assert!(
                    (got - want).abs() < 0.5e-6,
                    "{name} at {comm} s: axis {i}: {:.4} µm against the reference's {:.4} µm",
                    got * 1e6,
                    want * 1e6
                );
            }
        }
    }
}

#[test]
fn without_samples_long_steps_miss_the_transient_and_short_ones_are_unchanged() {
    let sc = scenarios::by_name("force_step").unwrap();
    let r = reference_max("force_step");
    // at communication points only, 1 s steps miss the 200 N step's overshoot
    let coarse = sc
        .simulate(1.0, |m| m.config.error_sample_period = 0.0, |_, _| {})
        .unwrap();
    assert!(
        r[0] - coarse.max_error[0] > 500e-6,
        "{} vs {} µm",
        coarse.max_error[0] * 1e6,
        r[0] * 1e6
    );
    // at 10 ms steps the sample instants are the communication points, which the margin
    // leaves to the communication-point tracking: with or without samples the result is the
    // same to the bit
    let with = sc.simulate(0.01, |_| {}, |_, _| {}).unwrap();
    let without = sc
        .simulate(0.01, |m| m.config.error_sample_period = 0.0, |_, _| {})
        .unwrap();
    assert_eq!(with.max_error, without.max_error);
    assert_eq!(with.y, without.y);
}

#[test]
fn a_step_with_too_many_samples_is_refused_and_changes_nothing() {
    let sc = scenarios::by_name("paper_line").unwrap();
    let m = sc.model().unwrap();
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).unwrap();
    let before = sim.clone();
    let h = 2.0 * leachate_robot::sim::MAX_ERROR_SAMPLES * m.config.error_sample_period;
    match sim.step(0.0, h, &m.inputs) {
        Err(StepError::TooLong(msg)) => assert!(msg.contains("sample_period"), "{msg}"),
        r => panic!("{r:?}"),
    }
    assert_eq!(sim, before);
    // a period outside [0, 1] s is refused when the simulator is built
    let mut c = m.config.clone();
    c.error_sample_period = -0.01;
    assert!(Simulator::new(&c, &m.inputs, 0.0)
        .unwrap_err()
        .contains("sample_period"));
}
