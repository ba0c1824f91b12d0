//! The FMI 3.0 FMUs (`target/fmu/fmi3/`, the same binaries through the FMI 3.0 front end)
//! through fmi-rs: its FMI 3.0 model-description validation, its import (FMU3Builder) in
//! Co-Simulation and Model Exchange, array variables read and written whole.
use fmi_rs::fmi3::builder::FMU3Builder;
use fmi_rs::fmi3::types::fmi3Status;
use fmi_rs::model_description::fmi3::ModelDescription;
use integration_tests::root;
use std::path::PathBuf;

fn fmu3(id: &str) -> PathBuf {
    let p = root().join("target/fmu/fmi3").join(format!("{id}.fmu"));
    assert!(p.exists(), "{} is missing: run `make fmu`", p.display());
    p
}

#[test]
fn fmi_rs_validates_both_fmi3_descriptions() {
    for id in &integration_tests::shipped() {
        let b = FMU3Builder::new(&fmu3(id)).expect("fmi-rs opens the FMI 3.0 FMU");
        let xml = b.unzipdir.path().join("modelDescription.xml");
        let md = ModelDescription::from_path(&xml).expect("fmi-rs reads it");
        let problems: Vec<String> = md.validate().into_iter().map(|p| p.message).collect();
        assert!(problems.is_empty(), "{id}: {problems:?}");
        assert!(
            md.modelExchange.is_some() && md.coSimulation.is_some(),
            "{id}"
        );
    }
}

#[test]
fn fmi_rs_steps_the_fmi3_clog_and_reads_the_robot_arrays() {
    let b = FMU3Builder::new(&fmu3("ClogContact")).expect("open");
    let vr = |n: &str| {
        b.model_description
            .variable_by_name(n)
            .unwrap()
            .valueReference
    };
    let (x_tip, broken, peak) = (vr("x_tip"), vr("broken"), vr("peak_force"));
    let fmu = b.instantiate_cs("clog").expect("instantiate");
    assert_eq!(
        fmu.enterInitializationMode(None, 0.0, Some(1.0)),
        fmi3Status::Ok
    );
    assert_eq!(fmu.exitInitializationMode(), fmi3Status::Ok);
    // fmi-rs instantiates with eventModeUsed = true: initialisation ends in Event Mode,
    // one event iteration, then Step Mode
    let (mut a, mut bb, mut c, mut d, mut next) = (true, true, true, true, Some(-1.0));
    assert_eq!(
        fmu.updateDiscreteStates(&mut a, &mut bb, &mut c, &mut d, &mut next),
        fmi3Status::Ok
    );
    assert!(!a && !bb && !c && !d && next.is_none());
    let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
    assert_eq!(
        fmu.doStep(0.0, 0.01, true, &mut ev, &mut term, &mut early, &mut last),
        fmi3Status::Error,
        "no step in Event Mode"
    );
    assert_eq!(fmu.enterStepMode(), fmi3Status::Ok);
    // fmi-rs also allows early return: the clog returns from the step whose held tip is
    // already at 200 N at its start, with eventHandlingNeeded, and breaks in Event Mode
    let mut bo = [false];
    let mut events = Vec::new();
    let mut t = 0.0;
    for k in 0..100 {
        assert_eq!(
            fmu.setFloat64(&[x_tip], &[2.756 + 0.00002 * k as f64]),
            fmi3Status::Ok
        );
        assert_eq!(
            fmu.doStep(t, 0.01, true, &mut ev, &mut term, &mut early, &mut last),
            fmi3Status::Ok
        );
        assert!(!term);
        if ev {
            assert!(early && last == t, "the event is at the step's start");
            assert_eq!(fmu.getBoolean(&[broken], &mut bo), fmi3Status::Ok);
            assert!(
                !bo[0],
                "the outputs before Event Mode are the intact clog's"
            );
            assert_eq!(
                fmu.doStep(t, 0.01, true, &mut ev, &mut term, &mut early, &mut last),
                fmi3Status::Error,
                "no step while the event waits"
            );
            assert_eq!(fmu.enterEventMode(), fmi3Status::Ok);
            assert_eq!(
                fmu.updateDiscreteStates(&mut a, &mut bb, &mut c, &mut d, &mut next),
                fmi3Status::Ok
            );
            assert_eq!(fmu.enterStepMode(), fmi3Status::Ok);
            assert_eq!(fmu.getBoolean(&[broken], &mut bo), fmi3Status::Ok);
            assert!(bo[0], "broken after the event iteration");
            events.push((k, t));
            assert_eq!(
                fmu.doStep(t, 0.01, true, &mut ev, &mut term, &mut early, &mut last),
                fmi3Status::Ok
            );
        }
        assert!(!ev && !early);
        assert!((last - (t + 0.01)).abs() < 1e-12);
        t = last;
    }
    // 2e5 N/m · 20 µm per step: 200 N at the 50th tip position (the 51st in round-off),
    // where the clog breaks
    let first = (0..100)
        .find(|&k| 2.0e5 * ((2.756 + 0.00002 * k as f64) - 2.756) >= 200.0)
        .unwrap();
    assert_eq!(events.len(), 1, "{events:?}");
    assert_eq!(events[0].0, first, "{events:?}");
    let mut bt = [0.0];
    assert_eq!(
        fmu.getFloat64(&[vr("breakthrough_time")], &mut bt),
        fmi3Status::Ok
    );
    assert_eq!(bt[0], events[0].1);
    assert_eq!(fmu.getBoolean(&[broken], &mut bo), fmi3Status::Ok);
    assert!(bo[0], "the clog breaks at 200 N");
    let mut p = [0.0];
    assert_eq!(fmu.getFloat64(&[peak], &mut p), fmi3Status::Ok);
    assert!((200.0..205.0).contains(&p[0]), "{p:?}");
    assert_eq!(fmu.terminate(), fmi3Status::Ok);

    // the robot's link angles are one array of 5; its scalar FMI 2.0 names are elements
    let b = FMU3Builder::new(&fmu3("LeachateRobot")).expect("open");
    let q = b.model_description.variable_by_name("q").unwrap();
    let (q_vr, target) = (
        q.valueReference,
        b.model_description
            .variable_by_name("q_target")
            .unwrap()
            .valueReference,
    );
    let fmu = b.instantiate_cs("robot").expect("instantiate");
    assert_eq!(fmu.enterInitializationMode(None, 0.0, None), fmi3Status::Ok);
    assert_eq!(fmu.exitInitializationMode(), fmi3Status::Ok);
    assert_eq!(fmu.enterStepMode(), fmi3Status::Ok);
    let mut qs = [0.0; 5];
    assert_eq!(fmu.getFloat64(&[q_vr], &mut qs), fmi3Status::Ok);
    assert!(
        qs.iter().all(|x| x.is_finite()) && (qs[2] - 1.255).abs() < 0.01,
        "{qs:?}"
    );
    // a whole array input is set in one call; a wrong count is refused
    let mut t5 = [0.0; 5];
    assert_eq!(fmu.getFloat64(&[target], &mut t5), fmi3Status::Ok);
    assert_eq!(fmu.setFloat64(&[target], &t5), fmi3Status::Ok);
    assert_eq!(fmu.setFloat64(&[target], &t5[..4]), fmi3Status::Error);
    assert_eq!(
        fmu.doStep(0.0, 0.01, true, &mut ev, &mut term, &mut early, &mut last),
        fmi3Status::Ok
    );
    // and Model Exchange instantiates from the same binary
    let b = FMU3Builder::new(&fmu3("LeachateRobot")).expect("open");
    let me = b.instantiate_me("robot-me").expect("instantiate ME");
    assert_eq!(me.enterInitializationMode(None, 0.0, None), fmi3Status::Ok);
    assert_eq!(me.exitInitializationMode(), fmi3Status::Ok);
}
