//! The rules where FMI 3.0 Co-Simulation differs from FMI 2.0, in the core, on the
//! `Probe`: a model ending the run is fmi3OK with terminateSimulation in Step Mode (FMI 2.0:
//! fmi2Discard, then fmi2Terminated), and that state can be saved and restored; a discarded
//! step leaves the FMU "in the same state as before the call", Step Mode, and the next step
//! goes on (FMI 2.0: StepFailed, no further step).
use crate::probe;

use fmu_src::lifecycle::Interface;
use fmu_src::{describe, FmiState, Instance, Status};
use probe::*;

fn fmi3() -> Instance<Probe> {
    let xml = fmu_src::fmi3::describe3::<Probe>().unwrap();
    let token = xml
        .split("instantiationToken=\"")
        .nth(1)
        .and_then(|t| t.split('"').next())
        .unwrap()
        .to_string();
    let sink = Box::new(|_, _: &str, _: &str| {});
    Instance::<Probe>::new3(
        "p",
        &token,
        Interface::CoSimulation,
        false,
        None,
        false,
        sink,
    )
    .unwrap()
}

fn fmi2() -> Instance<Probe> {
    let md = describe::describe::<Probe>().unwrap();
    Instance::<Probe>::new("p", &md.guid, true, None, false, Box::new(|_, _, _| {})).unwrap()
}

fn started(mut i: Instance<Probe>, mode: i32) -> Instance<Probe> {
    assert_eq!(i.set_integer(&[MODE], &[mode]), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    i
}

/// Steps of 0.25 s until the model ends the run (mode 2: at 1 s); the last status.
fn run_to_the_end(i: &mut Instance<Probe>) -> Status {
    for k in 0..4 {
        let s = i.do_step(k as f64 * 0.25, 0.25);
        if k < 3 {
            assert_eq!(s, Status::Ok);
        } else {
            return s;
        }
    }
    unreachable!()
}

#[test]
fn a_run_the_model_ends_is_ok_in_fmi3_and_its_state_restores() {
    let mut i = started(fmi3(), 2);
    assert_eq!(run_to_the_end(&mut i), Status::Ok);
    assert_eq!(i.state(), FmiState::StepComplete, "still in Step Mode");
    assert!((i.time() - 1.0).abs() < 1e-12);
    let s = i.snapshot();
    i.restore(&s).expect("a state saved after the end restores");
    assert_eq!(i.terminate(), Status::Ok);

    let mut j = started(fmi2(), 2);
    assert_eq!(run_to_the_end(&mut j), Status::Discard);
    assert_eq!(j.state(), FmiState::StepFailed);
    assert_eq!(j.get_boolean_status(3), Ok(true), "fmi2Terminated");
    let s = j.snapshot();
    j.restore(&s).expect("and in FMI 2.0");
}

#[test]
fn a_discarded_step_stays_in_step_mode_in_fmi3() {
    let mut i = started(fmi3(), 1);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    let t = i.time();
    assert_eq!(i.set_real(&[U], &[2.0 * DISCARD_ABOVE]), Status::Ok);
    assert_eq!(i.do_step(t, 0.1), Status::Discard);
    assert_eq!(i.state(), FmiState::StepComplete);
    assert_eq!(i.time(), t, "the step is rolled back");
    assert_eq!(i.set_real(&[U], &[0.0]), Status::Ok);
    assert_eq!(
        i.do_step(t, 0.1),
        Status::Ok,
        "the computation may continue"
    );

    let mut j = started(fmi2(), 1);
    assert_eq!(j.set_real(&[U], &[2.0 * DISCARD_ABOVE]), Status::Ok);
    assert_eq!(j.do_step(0.0, 0.1), Status::Discard);
    assert_eq!(j.state(), FmiState::StepFailed);
    assert_eq!(
        j.do_step(0.0, 0.1),
        Status::Error,
        "FMI 2.0: no step after a discard"
    );
}
