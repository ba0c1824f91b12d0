//! The periodic eigen-analysis of the step limit runs in pieces over the steps after its
//! Jacobian (`sim::linearisation::ANALYSIS_PIECES`): its limit is the one the whole analysis
//! gives, and a state saved in the middle of it and restored (its caches lost) continues
//! bit for bit like the run that was not interrupted.
use leachate_robot::sim::unstable_step_limit;
use leachate_robot::Simulator;

fn restored(sim: &Simulator) -> Simulator {
    let bytes = postcard::to_allocvec(sim).expect("serialise");
    postcard::from_bytes(&bytes).expect("deserialise")
}

#[test]
fn a_pieced_analysis_gives_the_whole_ones_limit_and_survives_a_restore() {
    // the K_v limit-cycle scenario (J3's loop unstable, so the limit is finite)
    let sc = leachate_robot::scenarios::all()
        .into_iter()
        .find(|s| s.name == "kv50_j3")
        .expect("the scenario");
    let m = sc.model().expect("its start values");
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("initialisation");
    let (mut pending_seen, mut finished_checked, mut restores, mut finite) = (0, 0, 0, 0);
    let mut t = 0.0;
    while t < 10.0 && (finished_checked < 2 || restores < 2) {
        let before = sim.anchor;
        if before.is_some_and(|a| a.pending.is_some_and(|p| p >= 40)) {
            pending_seen += 1;
            if restores < 3 {
                // save here, restore into a simulator with empty caches, and run both on
                let mut other = restored(&sim);
                let mut a = sim.clone();
                // until well after the analysis in progress has ended (in the run that was
                // not interrupted, at a step its pieces decide)
                let mut after = None;
                for k in 0..5000 {
                    let tk = t + k as f64 * 0.001;
                    a.step(tk, 0.001, &m.inputs).expect("step");
                    other.step(tk, 0.001, &m.inputs).expect("step");
                    assert_eq!(a.y.as_slice(), other.y.as_slice(), "t = {tk}");
                    assert_eq!(a.anchor, other.anchor, "t = {tk}");
                    if after.is_none() && a.anchor.is_some_and(|x| x.pending.is_none()) {
                        after = Some(k);
                    }
                    if after.is_some_and(|j| k > j + 20) {
                        break;
                    }
                }
                assert!(after.is_some(), "the analysis never ended");
                restores += 1;
            }
        }
        sim.step(t, 0.001, &m.inputs).expect("step");
        t += 0.001;
        // an analysis that ended in this step: its limit against the whole analysis of the
        // same Jacobian (the anchor's, rebuilt from it)
        if let (Some(b), Some(a)) = (before, sim.anchor) {
            if b.pending.is_some() && a.pending.is_none() && a.y == b.y {
                let k = sim.plant.stiffness(a.inputs.temperature);
                let jac = sim.plant.jacobian(&a.y, &a.cmd, &a.inputs, &k, &a.modes);
                let whole = unstable_step_limit(&jac);
                assert_eq!(a.step_limit, whole.is_finite().then_some(whole), "t = {t}");
                finished_checked += 1;
                finite += usize::from(whole.is_finite());
            }
        }
    }
    assert!(
        pending_seen > 0 && restores >= 2,
        "{pending_seen} steps with an analysis in progress"
    );
    assert!(
        finished_checked >= 2,
        "{finished_checked} analyses ended and checked"
    );
    assert!(finite >= 1, "no analysis found the unstable loop");
    eprintln!("{pending_seen} steps with an analysis in progress, {finished_checked} analyses ended ({finite} with a limit), {restores} restores, t = {t:.3} s");
}

#[test]
fn the_first_analysis_is_made_at_initialisation_and_kept_by_the_first_step() {
    let m = leachate_robot::scenarios::all()
        .into_iter()
        .find(|s| s.name == "kv50_j3")
        .expect("the scenario")
        .model()
        .expect("its start values");
    let mut sim = Simulator::new(&m.config, &m.inputs, 0.0).expect("initialisation");
    let a0 = sim.anchor.expect("primed at initialisation");
    let k = sim.plant.stiffness(m.inputs.temperature);
    let whole = unstable_step_limit(
        &sim.plant
            .jacobian(&a0.y, &a0.cmd, &a0.inputs, &k, &a0.modes),
    );
    assert_eq!((a0.y, a0.since_analysis), (sim.y, 0));
    assert_eq!(a0.step_limit, whole.is_finite().then_some(whole));
    assert_eq!(sim.whole_analyses.0, 1);
    // the first doStep with the inputs unchanged keeps it: no analysis of its own (a second
    // would give the same limit; only its cost would show)
    sim.step(0.0, 0.001, &m.inputs).expect("step");
    assert_eq!(sim.whole_analyses.0, 1, "{:?}", sim.anchor);
    assert_eq!(sim.anchor.expect("an anchor").step_limit, a0.step_limit);
    // changed inputs are a restart: an analysis of its own
    let mut other = Simulator::new(&m.config, &m.inputs, 0.0).expect("initialisation");
    let mut inp = m.inputs;
    inp.p_supply *= 0.9;
    other.step(0.0, 0.001, &inp).expect("step");
    assert_eq!(other.whole_analyses.0, 2);
}
