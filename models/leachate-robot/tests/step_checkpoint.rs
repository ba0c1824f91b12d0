//! The model's step checkpoint keeps only the simulator, which is right only if a step
//! changes nothing else: checked over a run with input steps (force, supply, target)
//! and warnings, and a step undone from the checkpoint continues exactly like a copy.
use fmu_src::{FmuModel, Log};
use leachate_robot::LeachateRobot;

fn started() -> LeachateRobot {
    let mut m = LeachateRobot::new();
    m.initialize(0.0, &mut Log::default()).unwrap();
    m
}

#[test]
fn a_step_changes_the_simulator_only() {
    let mut m = started();
    let mut log = Log::default();
    for k in 0..600 {
        let t = k as f64 * 0.01;
        if k == 100 {
            m.inputs.force[0] = -200.0;
        }
        if k == 300 {
            m.inputs.p_supply = 2e6; // the supply-limit warnings fire
        }
        let before = m.clone();
        m.do_step(t, 0.01, &mut log).unwrap();
        assert_eq!(m.config, before.config, "t = {t}");
        assert_eq!(m.inputs, before.inputs, "t = {t}");
        assert_eq!(m.experiment_tolerance, before.experiment_tolerance);
        assert_ne!(
            m.sim.as_ref().unwrap().time,
            before.sim.as_ref().unwrap().time
        );
    }
    assert!(
        log.records.iter().any(|r| r.2.contains("supply")),
        "{:?}",
        log.records
    );
}

#[test]
fn an_undone_step_continues_exactly_like_a_copy_that_never_took_it() {
    let mut m = started();
    let mut log = Log::default();
    for k in 0..50 {
        m.do_step(k as f64 * 0.01, 0.01, &mut log).unwrap();
    }
    let twin = m.clone();
    let cp = m.step_checkpoint();
    m.inputs.force[0] = -150.0; // the host's set, then a step that will be undone
    m.do_step(0.5, 0.01, &mut log).unwrap();
    m.undo_step(cp);
    m.inputs.force[0] = 0.0;
    assert_eq!(m, twin);
    let mut twin = twin;
    for k in 50..80 {
        m.do_step(k as f64 * 0.01, 0.01, &mut log).unwrap();
        twin.do_step(k as f64 * 0.01, 0.01, &mut log).unwrap();
    }
    let (a, b) = (m.sim.unwrap(), twin.sim.unwrap());
    assert_eq!(a.y.as_slice(), b.y.as_slice());
    assert_eq!(a.out, b.out);
}
