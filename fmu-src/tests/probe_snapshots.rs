//! Forged snapshots of the `Probe` through the safe instance API: the checks of restored
//! values (settable ones as a set checks them, the others for finiteness once
//! initialised), the clock's tolerances at their edges, the model's default check
//! (`parameters_changed` on a copy), and the tag that ties a snapshot to its model.
use crate::probe;

use fmu_src::state::{tag_of, Snapshot};
use fmu_src::{describe, FmiState, Instance, Status};
use probe::*;
use sha2::{Digest, Sha256};

fn fresh() -> Instance<Probe> {
    let md = describe::describe::<Probe>().unwrap();
    Instance::<Probe>::new("p", &md.guid, true, None, false, Box::new(|_, _, _| {})).unwrap()
}

fn running() -> Instance<Probe> {
    let mut i = fresh();
    assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    i
}

type Forge = fn(&mut Snapshot<Probe>);

fn verdict(i: &Instance<Probe>, f: Forge) -> Result<(), String> {
    let mut s = i.snapshot();
    f(&mut s);
    i.check_snapshot(&s)
}

#[test]
fn restored_values_are_checked_as_a_set_would_check_them() {
    let i = running();
    let refused: &[(&str, Forge, &str)] = &[
        (
            "parameter above max",
            |s| s.model.gain = 10.5,
            "'gain' = 10.5 is outside",
        ),
        (
            "input NaN",
            |s| s.model.u = f64::NAN,
            "'u' = NaN is not finite",
        ),
        (
            "integer above max",
            |s| s.model.mode = 6,
            "'mode' = 6 is outside",
        ),
        (
            "output NaN",
            |s| s.model.level = -1.0,
            "'depth' = NaN is not finite",
        ),
        (
            "the model's rule",
            |s| {
                s.model.gain = 9.0;
                s.model.volume = 0.4;
            },
            "gain 9 is above 20·volume = 8",
        ),
        ("another model", |s| s.tag[3] ^= 0x10, "another model"),
    ];
    for (what, f, msg) in refused {
        let e = verdict(&i, *f).expect_err(what);
        assert!(e.contains(msg), "{what}: {e}");
    }
    // limits themselves are fine
    assert_eq!(verdict(&i, |s| s.model.gain = 10.0), Ok(()));
    assert_eq!(verdict(&i, |s| s.model.mode = 5), Ok(()));
    // before initialisation the outputs are recomputed by initialise: not checked
    let j = fresh();
    assert_eq!(verdict(&j, |s| s.model.level = -1.0), Ok(()));
    let e = verdict(&j, |s| s.model.gain = -1.0).unwrap_err();
    assert!(e.contains("'gain' = -1 is outside"), "{e}");
}

#[test]
fn the_clock_is_checked_at_the_edges_of_its_tolerances() {
    let i = running();
    let ok: &[(&str, Forge)] = &[
        ("a stop time equal to the start", |s| {
            s.clock.start = 1.0;
            s.clock.stop = Some(1.0);
            s.clock.time = 1.0;
            s.clock.compensation = 0.0;
        }),
        ("past the stop by 1e-6 of the run", |s| {
            s.clock.start = 5.0;
            s.clock.stop = Some(10.0);
            s.clock.time = 10.0 + 0.5e-6 * 5.0;
        }),
        ("past the stop by rounding at 1 s", |s| {
            s.clock.start = 1.0;
            s.clock.stop = Some(1.0);
            s.clock.time = 1.0 + 4.0 * f64::EPSILON;
            s.clock.compensation = 0.0;
        }),
        ("past the stop by rounding at 1000 s", |s| {
            s.clock.start = 1000.0;
            s.clock.stop = Some(1000.0);
            s.clock.time = 1000.0 + 4.0 * f64::EPSILON * 1000.0;
            s.clock.compensation = 0.0;
        }),
        ("a compensation at its bound", |s| {
            s.clock.time = 1.0;
            s.clock.compensation = 4.0 * f64::EPSILON;
        }),
        ("a compensation within rounding at 1000 s", |s| {
            s.clock.start = 0.0;
            s.clock.stop = None;
            s.clock.time = 1000.0;
            s.clock.compensation = 2.0 * f64::EPSILON * 1000.0;
        }),
    ];
    for (what, f) in ok {
        // the model's own rule does not look at the clock: only the clock is judged
        assert_eq!(verdict(&i, *f), Ok(()), "{what}");
    }
    let refused: &[(&str, Forge, &str)] = &[
        (
            "past the stop by more than 1e-6 of the run",
            |s| {
                s.clock.start = 5.0;
                s.clock.stop = Some(10.0);
                s.clock.time = 10.0 + 8e-6;
            },
            "is after stop time",
        ),
        (
            "a compensation above rounding",
            |s| {
                s.clock.time = 1.0;
                s.clock.compensation = 8.0 * f64::EPSILON;
            },
            "not a rounding error",
        ),
    ];
    for (what, f, msg) in refused {
        let e = verdict(&i, *f).expect_err(what);
        assert!(e.contains(msg), "{what}: {e}");
    }
    // before initialisation no time may have passed
    let j = fresh();
    let e = verdict(&j, |s| s.clock.time = 0.5).unwrap_err();
    assert!(e.contains("differs from start time"), "{e}");
    let e = verdict(&j, |s| s.clock.compensation = 1e-17).unwrap_err();
    assert!(e.contains("differs from start time"), "{e}");
    assert_eq!(j.state(), FmiState::Instantiated);
}

#[test]
fn the_tag_is_the_head_of_the_guids_sha256() {
    let i = fresh();
    let want: [u8; 16] = Sha256::digest(i.guid().as_bytes())[..16]
        .try_into()
        .unwrap();
    assert_eq!(i.tag(), want);
    assert_eq!(tag_of(i.guid()), want);
    assert_ne!(tag_of("{another}"), want);
}
