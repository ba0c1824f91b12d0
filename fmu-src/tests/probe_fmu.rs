//! The glue through its C ABI, as a host sees it: `examples/probe_fmu.rs` is the `Probe`
//! model built as a cdylib from the glue as it is (cargo builds examples before it runs
//! tests). These tests package it as an FMU, run the whole `fmu-check` battery on it, and
//! check each behaviour of the glue the battery cannot know about: ranges, causality and
//! variability rules, validate-then-commit, logging categories, discarded and terminated
//! steps, derivatives, strings, states. They are what `make mutants` runs on `fmu-src`.
use crate::probe;

use fmu_check::host::{Api, Inst, DISCARD, ERROR, OK};
use fmu_src::FmuModel;
use probe::*;
use std::io::Write;
use std::path::PathBuf;

/// The example cdylib next to this test binary (target/<profile>/examples).
fn library() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile = exe.parent().unwrap().parent().unwrap();
    let lib = profile.join("examples").join("libprobe_fmu.so");
    assert!(
        lib.exists(),
        "{} is not built: run `cargo test -p fmu-src`, which builds the examples first",
        lib.display()
    );
    lib
}

/// Probe.fmu in a temporary directory: the description from `describe`, the binary.
fn package() -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("Probe.fmu");
    let md = fmu_src::describe::describe::<Probe>().expect("the Probe description");
    let xml = md.to_xml().expect("XML");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
    // stored, not deflated: the debug build of the compressor is slow
    let o =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    z.start_file("modelDescription.xml", o).unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    z.start_file("binaries/linux64/Probe.so", o).unwrap();
    z.write_all(&std::fs::read(library()).unwrap()).unwrap();
    z.finish().unwrap();
    (dir, path)
}

/// The library loaded as a host loads it, with the GUID of the description.
struct Fixture {
    api: Api,
    guid: String,
}

fn fixture() -> Fixture {
    let guid = fmu_src::describe::describe::<Probe>().unwrap().guid;
    Fixture {
        api: Api::load(&library()),
        guid,
    }
}

impl Fixture {
    fn inst(&self, logging: bool) -> Inst<'_> {
        Inst::new(&self.api, "probe", &self.guid, "file:///nowhere", logging)
            .unwrap_or_else(|m| panic!("{m:?}"))
    }
    /// An instance initialised at t = 0 with a stop time of `stop`.
    fn running(&self, stop: f64) -> Inst<'_> {
        let i = self.inst(false);
        i.init(0.0, Some(stop));
        i
    }
}

fn last(i: &Inst) -> String {
    i.log.messages.last()
}

#[test]
fn fmu_check_finds_no_deviation() {
    let (_dir, path) = package();
    let o = fmu_check::check::Options {
        sequences: 300,
        seed: 7,
        steps: 10,
        // this project's contract: a refusal changes nothing
        strict: true,
        ..Default::default()
    };
    let r = fmu_check::check::check(&path, &o);
    assert_eq!(r.problems(), 0, "{}", r.text());
    let names: Vec<&str> = r.findings.iter().map(|f| f.check.as_str()).collect();
    for want in [
        "life-cycle",
        "wrong GUID refused",
        "state save and restore",
        "state serialisation",
        "random call sequences",
    ] {
        assert!(names.contains(&want), "{want} did not run: {names:?}");
    }
}

#[test]
fn values_start_as_declared_and_the_description_says_what_the_table_says() {
    let md = fmu_src::describe::describe::<Probe>().unwrap();
    let start = |n: &str| md.variable(n).unwrap().1.start_text();
    assert_eq!(start("gain").as_deref(), Some("2"));
    assert_eq!(start("volume").as_deref(), Some("0.5"));
    assert_eq!(start("label").as_deref(), Some("probe"));
    let f = fixture();
    let i = f.running(2.0);
    assert_eq!(
        i.get_reals(&[GAIN, VOLUME, U, LEVEL, Y]).1,
        [2.0, 0.5, 0.25, 0.0, 0.5]
    );
    assert_eq!(i.get_integer(MODE), (OK, 0));
    assert_eq!(i.get_integer(STEPS), (OK, 0));
    assert_eq!(i.get_boolean(ENABLED), (OK, 1));
    assert_eq!(i.get_boolean(OVER), (OK, 0));
    assert_eq!(i.get_string(LABEL), (OK, Some("probe".into())));
}

#[test]
fn steps_integrate_and_feedthrough_is_immediate() {
    let f = fixture();
    let i = f.running(2.0);
    for k in 0..10 {
        assert_eq!(i.step(k as f64 * 0.1, 0.1), OK, "{}", last(&i));
    }
    // level = u/volume · t = 0.25/0.5 · 1.0
    assert!((i.get_real(LEVEL) - 0.5).abs() < 1e-12);
    assert_eq!(i.get_integer(STEPS), (OK, 10));
    assert_eq!(i.set_real(U, 1.5), OK);
    assert_eq!(i.get_real(Y), 3.0, "y = gain·u without a step");
    assert_eq!(i.set_real(GAIN, 4.0), OK, "gain is tunable");
    assert_eq!(i.get_real(Y), 6.0);
    for k in 10..12 {
        assert_eq!(i.step(k as f64 * 0.1, 0.1), OK);
    }
    assert!((i.get_real(LEVEL) - 1.1).abs() < 1e-12);
    assert_eq!(i.get_boolean(OVER), (OK, 1));
    assert_eq!(i.set_boolean(ENABLED, false), OK);
    assert_eq!(i.step(1.2, 0.1), OK);
    assert!(
        (i.get_real(LEVEL) - 1.1).abs() < 1e-12,
        "disabled: no inflow"
    );
    let (st, t) = i.last_successful_time();
    assert_eq!(st, OK);
    assert!((t - 1.3).abs() < 1e-12, "last successful time {t}");
}

#[test]
fn sets_outside_the_rules_are_refused_with_a_message_and_change_nothing() {
    let f = fixture();
    let i = f.running(2.0);
    let before = i.get_reals(&[GAIN, VOLUME, U]).1;
    type Call<'a> = Box<dyn Fn() -> i32 + 'a>;
    let cases: [(&str, Call, &str); 9] = [
        (
            "gain above max",
            Box::new(|| i.set_real(GAIN, 10.5)),
            "'gain' = 10.5 is outside",
        ),
        (
            "gain below min",
            Box::new(|| i.set_real(GAIN, -0.1)),
            "'gain' = -0.1 is outside",
        ),
        (
            "NaN input",
            Box::new(|| i.set_real(U, f64::NAN)),
            "'u' = NaN is not finite",
        ),
        (
            "infinite input",
            Box::new(|| i.set_real(U, f64::INFINITY)),
            "is not finite",
        ),
        (
            "input above max",
            Box::new(|| i.set_real(U, 100.5)),
            "'u' = 100.5 is outside",
        ),
        (
            "fixed after init",
            Box::new(|| i.set_real(VOLUME, 1.0)),
            "'volume' is a fixed parameter",
        ),
        (
            "an output",
            Box::new(|| i.set_real(LEVEL, 1.0)),
            "'level' is an output and cannot be set",
        ),
        (
            "fixed integer after init",
            Box::new(|| i.set_integer(MODE, 1)),
            "'mode' is a fixed parameter",
        ),
        (
            "a Real as Integer",
            Box::new(|| i.set_integer(GAIN, 1)),
            "gain",
        ),
    ];
    for (what, call, msg) in &cases {
        assert_eq!(call(), ERROR, "{what}");
        assert!(
            last(&i).contains(msg),
            "{what}: '{}' lacks '{msg}'",
            last(&i)
        );
        assert_eq!(
            i.get_reals(&[GAIN, VOLUME, U]).1,
            before,
            "{what} changed a value"
        );
    }
    // one bad pair refuses the whole call: the good pair before it is not written
    let vrs = [GAIN, U];
    let vals = [3.0, f64::NAN];
    // SAFETY: arrays of length 2.
    let s = unsafe { (f.api.set_real)(i.c, vrs.as_ptr(), 2, vals.as_ptr()) };
    assert_eq!(s, ERROR);
    assert_eq!(i.get_real(GAIN), 2.0, "the valid first pair was written");
    assert_eq!(i.set_string(LABEL, "late"), ERROR);
    assert_eq!(i.get_string(LABEL).1.as_deref(), Some("probe"));
    assert_eq!(i.set_integer(MODE + 100, 1), ERROR);
    assert!(last(&i).contains("107"), "{}", last(&i));
    assert_eq!(i.step(0.0, 0.1), OK, "the instance steps on: {}", last(&i));
}

#[test]
fn parameters_set_before_initialisation_take_effect() {
    let f = fixture();
    let i = f.inst(false);
    assert_eq!(i.set_real(VOLUME, 0.25), OK);
    assert_eq!(i.set_integer(MODE, 1), OK);
    assert_eq!(i.set_string(LABEL, "renamed"), OK);
    assert_eq!(i.set_integer(MODE, 6), ERROR, "mode above its max");
    assert_eq!(i.set_real(VOLUME, 1e-4), ERROR, "volume below its min");
    i.init(0.0, None);
    assert_eq!(i.get_integer(MODE), (OK, 1));
    assert_eq!(i.get_string(LABEL).1.as_deref(), Some("renamed"));
    assert_eq!(i.step(0.0, 1.0), OK);
    assert!(
        (i.get_real(LEVEL) - 1.0).abs() < 1e-12,
        "u/volume·h = 0.25/0.25"
    );
}

#[test]
fn a_discarded_step_keeps_the_state_and_the_time() {
    let f = fixture();
    let i = f.inst(false);
    assert_eq!(i.set_integer(MODE, 1), OK);
    i.init(0.0, Some(2.0));
    assert_eq!(i.step(0.0, 0.1), OK);
    let level = i.get_real(LEVEL);
    assert_eq!(i.set_real(U, DISCARD_ABOVE + 1.0), OK);
    assert_eq!(i.step(0.1, 0.1), DISCARD);
    assert!(last(&i).contains("is above 50"), "{}", last(&i));
    assert_eq!(i.get_real(LEVEL), level);
    assert_eq!(i.get_integer(STEPS), (OK, 1));
    let (st, t) = i.last_successful_time();
    assert_eq!(st, OK);
    assert!((t - 0.1).abs() < 1e-15, "{t}");
    assert_eq!(
        i.terminated(),
        (OK, 0),
        "a discarded step does not ask to terminate"
    );
    assert_eq!(i.step(0.1, 0.1), ERROR, "no step after a discard");
    assert_eq!(i.terminate(), OK);
}

#[test]
fn a_model_that_ends_the_run_says_so_through_the_terminated_status() {
    let f = fixture();
    let i = f.inst(false);
    assert_eq!(i.set_integer(MODE, 2), OK);
    i.init(0.0, Some(5.0));
    let mut k = 0;
    let status = loop {
        let s = i.step(k as f64 * 0.25, 0.25);
        k += 1;
        if s != OK || k > 10 {
            break s;
        }
    };
    assert_eq!(status, DISCARD);
    assert_eq!(k, 4, "ends at t = {TERMINATE_AFTER}");
    assert!(
        last(&i).contains("ended the simulation: done after 1 s"),
        "{}",
        last(&i)
    );
    assert_eq!(i.terminated(), (OK, 1));
    let (st, t) = i.last_successful_time();
    assert_eq!(st, OK);
    assert!((t - 1.0).abs() < 1e-15, "the last step completed: {t}");
    assert_eq!(i.get_integer(STEPS), (OK, 4));
}

#[test]
fn steps_that_miss_the_clock_or_the_stop_time_are_refused() {
    let f = fixture();
    let i = f.running(1.0);
    assert_eq!(i.step(0.05, 0.1), ERROR, "current point off the FMU's time");
    assert!(
        last(&i).contains("does not match the FMU's time 0"),
        "{}",
        last(&i)
    );
    assert_eq!(i.step(0.0, 1.5), ERROR, "past the stop time");
    assert!(last(&i).contains("passes the stop time 1"), "{}", last(&i));
    assert_eq!(i.step(0.0, 0.0), ERROR, "a zero step");
    assert_eq!(i.step(0.0, 1.0), OK, "exactly to the stop time");
    assert_eq!(i.get_integer(STEPS), (OK, 1));
}

#[test]
fn debug_logging_follows_its_categories() {
    let f = fixture();
    let i = f.inst(true);
    i.init(0.0, None);
    assert_eq!(i.step(0.0, 0.5), OK);
    assert!(
        i.log.messages.contains("t = 0.5: level"),
        "logging on, all categories"
    );
    assert_eq!(i.set_debug_logging(false, &[]), OK);
    i.log.messages.clear();
    assert_eq!(i.step(0.5, 0.5), OK);
    assert!(
        i.log.messages.all().is_empty(),
        "{:?}",
        i.log.messages.all()
    );
    assert_eq!(i.set_debug_logging(true, &["logProbe"]), OK);
    assert_eq!(i.step(1.0, 0.5), OK);
    let lines = i.log.messages.all();
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert_eq!((lines[0].1, lines[0].2.as_str()), (OK, "logProbe"));
    assert!(lines[0].3.contains("t = 1.5"));
    i.log.messages.clear();
    assert_eq!(i.set_debug_logging(true, &["logCalls"]), OK);
    assert_eq!(i.step(1.5, 0.5), OK);
    assert!(i
        .log
        .messages
        .contains("fmi2DoStep(currentCommunicationPoint = 1.5"));
    assert_eq!(i.set_debug_logging(true, &["logNoSuch"]), ERROR);
    // (with logCalls on, the call's own trace line comes last)
    let refusal = i.log.messages.all().into_iter().rev().nth(1).unwrap();
    assert_eq!((refusal.1, refusal.2.as_str()), (ERROR, "logStatusError"));
    assert!(
        refusal.3.contains("unknown log category 'logNoSuch'"),
        "{}",
        refusal.3
    );
    assert!(
        refusal.3.contains("logProbe"),
        "lists the valid ones: {}",
        refusal.3
    );
    assert!(last(&i).contains("fmi2SetDebugLogging"), "{}", last(&i));
    // errors reach the host with logging off
    let j = f.inst(false);
    j.init(0.0, None);
    assert_eq!(j.set_real(U, f64::NAN), ERROR);
    let e = j.log.messages.all();
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!((e[0].1, e[0].2.as_str()), (ERROR, "logStatusError"));
    assert_eq!(e[0].0, "probe", "the instance name");
}

#[test]
fn directional_derivatives_follow_the_declared_dependencies() {
    let f = fixture();
    let i = f.running(2.0);
    let call = |unknowns: &[u32], knowns: &[u32], seed: &[f64]| {
        i.directional_derivative(unknowns, knowns, seed)
    };
    // y = gain·u depends directly on u only (a parameter is no known of a step)
    assert_eq!(call(&[Y, LEVEL], &[U], &[1.0]), (OK, vec![2.0, 0.0]));
    assert_eq!(call(&[Y], &[U], &[3.0]), (OK, vec![6.0]));
    assert_eq!(
        call(&[LEVEL], &[U], &[1.0]),
        (OK, vec![0.0]),
        "no direct dependency"
    );
    assert_eq!(call(&[Y], &[U], &[f64::NAN]).0, ERROR);
    assert_eq!(
        call(&[U], &[GAIN], &[1.0]).0,
        ERROR,
        "an input is no unknown"
    );
    assert_eq!(
        call(&[Y], &[LEVEL], &[1.0]).0,
        ERROR,
        "an output is no known"
    );
    assert!(
        last(&i).contains("known 'level' is not an input or parameter"),
        "{}",
        last(&i)
    );
}

#[test]
fn a_restored_state_continues_exactly_and_a_reset_starts_over() {
    let f = fixture();
    let i = f.running(10.0);
    for k in 0..5 {
        assert_eq!(i.step(k as f64 * 0.1, 0.1), OK);
    }
    let s = i.get_state();
    let at_save = i.get_reals(&[LEVEL, U]).1;
    assert_eq!(i.set_real(U, 7.0), OK);
    for k in 5..9 {
        assert_eq!(i.step(k as f64 * 0.1, 0.1), OK);
    }
    assert_eq!(i.set_state(s), OK);
    assert_eq!(i.get_reals(&[LEVEL, U]).1, at_save);
    assert_eq!(i.get_integer(STEPS), (OK, 5));
    assert_eq!(
        i.step(0.5, 0.1),
        OK,
        "the clock is restored too: {}",
        last(&i)
    );
    let blob = i.serialize(s);
    i.free_state(s);
    let j = f.running(10.0);
    let (st, s2) = j.deserialize(&blob);
    assert_eq!(st, OK, "{}", last(&j));
    assert_eq!(j.set_state(s2), OK);
    assert_eq!(j.get_reals(&[LEVEL, U]).1, at_save);
    j.free_state(s2);
    let mut bad = blob.clone();
    let n = bad.len();
    bad[n / 2] ^= 1;
    assert_eq!(j.deserialize(&bad).0, ERROR);
    assert_eq!(j.deserialize(&blob[..n - 1]).0, ERROR, "a truncated blob");
    assert_eq!(j.reset(), OK);
    assert_eq!(
        j.step(0.0, 0.1),
        ERROR,
        "after a reset the instance is uninitialised"
    );
    j.init(0.0, None);
    assert_eq!(j.get_reals(&[LEVEL, U]).1, [0.0, 0.25]);
    assert_eq!(j.get_integer(STEPS), (OK, 0));
}

#[test]
fn instantiation_refuses_with_a_reason() {
    let f = fixture();
    let refused = |name: &str, guid: &str| match Inst::new(&f.api, name, guid, "", false) {
        Ok(_) => panic!("{name}/{guid} instantiated"),
        Err(m) => m.last().map(|l| l.3.clone()).unwrap_or_default(),
    };
    assert!(refused("x", "{not-the-guid}").contains("does not match this binary's"));
    assert!(refused("", &f.guid).contains("instanceName is NULL or empty"));
    let long = "n".repeat(fmu_src::MAX_NAME_BYTES + 1);
    assert!(refused(&long, &f.guid).contains("longer than the 4096 bytes"));
    let res = |len: usize| Inst::new(&f.api, "r", &f.guid, &"r".repeat(len), false).map(|_| ());
    assert!(res(4000).is_ok(), "a long resource location");
    let too_long = res(64 * 1024 + 1).unwrap_err();
    assert!(
        too_long[0]
            .3
            .contains("fmuResourceLocation is longer than the 65536 bytes"),
        "{too_long:?}"
    );
    assert_eq!(Probe::info().model_identifier, "Probe");
}

/// An instance in `mode`, initialised, one good step done, then u set above the limit.
fn about_to_fail(f: &Fixture, mode: i32) -> Inst<'_> {
    let i = f.inst(false);
    assert_eq!(i.set_integer(MODE, mode), OK);
    i.init(0.0, Some(2.0));
    assert_eq!(i.step(0.0, 0.1), OK);
    assert_eq!(i.set_real(U, DISCARD_ABOVE + 1.0), OK);
    i
}

#[test]
fn a_failed_step_is_rolled_back_and_leaves_the_error_state() {
    let f = fixture();
    let i = about_to_fail(&f, 3);
    let level = i.get_real(LEVEL);
    assert_eq!(i.step(0.1, 0.1), ERROR);
    assert!(
        last(&i).contains("fmi2DoStep: |u| = 51 is above 50"),
        "{}",
        last(&i)
    );
    assert_eq!(
        i.get_real(LEVEL),
        level,
        "the step's partial update is rolled back"
    );
    assert_eq!(i.get_integer(STEPS), (OK, 1));
    assert_eq!(i.step(0.1, 0.1), ERROR, "no step in the error state");
    assert!(
        last(&i).contains("not allowed in state Error"),
        "{}",
        last(&i)
    );
    assert_eq!(
        i.get_reals(&[LEVEL]).0,
        OK,
        "values can be read in the error state"
    );
    let s = i.get_state();
    i.free_state(s);
    assert_eq!(i.terminate(), OK, "the error state can be terminated");
    assert_eq!(i.reset(), OK, "the terminated instance can be reset");
    i.init(0.0, None);
    assert_eq!(
        i.get_integer(MODE),
        (OK, 0),
        "a reset restores the start values"
    );
    assert_eq!(i.step(0.0, 0.1), OK);
}

#[test]
fn a_fatal_step_and_a_panic_leave_only_free_instance() {
    let f = fixture();
    for (mode, says) in [(4, "fmi2DoStep: |u| = 51 is above 50"), (5, "panic")] {
        let i = about_to_fail(&f, mode);
        assert_eq!(i.step(0.1, 0.1), fmu_check::host::FATAL, "mode {mode}");
        let fatal = i.log.messages.all();
        let line = fatal.last().unwrap();
        assert_eq!(
            (line.1, line.2.as_str()),
            (fmu_check::host::FATAL, "logStatusFatal")
        );
        assert!(line.3.contains(says), "mode {mode}: {}", line.3);
        if mode == 5 {
            assert!(line.3.contains("the probe panics"), "{}", line.3);
        }
        assert_ne!(i.step(0.1, 0.1), OK);
        assert_ne!(i.get_reals(&[LEVEL]).0, OK);
        assert_ne!(i.reset(), OK, "mode {mode}: no reset after fmi2Fatal");
        assert_ne!(i.set_debug_logging(true, &[]), OK);
    }
}

#[test]
fn a_warning_reaches_the_host_once_with_logging_off() {
    let f = fixture();
    let i = f.running(10.0);
    for k in 0..30 {
        assert_eq!(i.step(k as f64 * 0.1, 0.1), OK);
    }
    let warnings: Vec<_> = i
        .log
        .messages
        .all()
        .into_iter()
        .filter(|l| l.1 == fmu_check::host::WARNING)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(warnings[0].2, "logStatusWarning");
    assert!(warnings[0].3.contains("is above 1 m"), "{}", warnings[0].3);
}

#[test]
fn the_models_own_rule_refuses_a_set_and_an_initialisation_and_changes_nothing() {
    let f = fixture();
    let i = f.inst(false);
    assert_eq!(i.set_real(VOLUME, 0.1), OK);
    i.init(0.0, None);
    assert_eq!(i.set_real(GAIN, 2.5), ERROR, "2.5 > 20·0.1");
    assert!(
        last(&i).contains("gain 2.5 is above 20·volume = 2"),
        "{}",
        last(&i)
    );
    assert!(last(&i).contains("nothing changed"), "{}", last(&i));
    assert_eq!(i.get_real(GAIN), 2.0);
    assert_eq!(i.set_real(GAIN, 1.0), OK);
    assert_eq!(i.get_real(GAIN), 1.0);
    // refused at initialisation: the instance stays in initialisation mode, fixable
    let j = f.inst(false);
    assert_eq!(j.set_real(VOLUME, 0.05), OK);
    assert_eq!(j.setup(0.0, None), OK);
    assert_eq!(j.enter_init(), OK);
    assert_eq!(j.exit_init(), ERROR);
    assert!(
        last(&j).contains("gain 2 is above 20·volume = 1"),
        "{}",
        last(&j)
    );
    assert_eq!(j.set_real(VOLUME, 0.5), OK);
    assert_eq!(j.exit_init(), OK, "{}", last(&j));
    assert_eq!(j.step(0.0, 0.1), OK);
}

#[test]
fn states_are_bounded_in_size_and_refused_by_their_first_fault() {
    let f = fixture();
    let i = f.running(10.0);
    let s = i.get_state();
    let blob = i.serialize(s);
    i.free_state(s);
    let refusal = |b: &[u8]| {
        i.log.messages.clear();
        let (st, _) = i.deserialize(b);
        assert_eq!(st, ERROR);
        last(&i)
    };
    let huge = vec![0u8; fmu_src::state::MAX_STATE_BYTES + 1];
    assert!(
        refusal(&huge).contains("larger than the 16777216 bytes"),
        "{}",
        last(&i)
    );
    let big = vec![0u8; fmu_src::state::MAX_STATE_BYTES];
    assert!(refusal(&big).contains("bad magic"), "{}", last(&i));
    let mut v = blob.clone();
    v[8] ^= 1;
    assert!(refusal(&v).contains("state format version"), "{}", last(&i));
    let mut g = blob.clone();
    g[14] ^= 1;
    assert!(
        refusal(&g).contains("another model or interface version"),
        "{}",
        last(&i)
    );
    assert!(refusal(&blob[..20]).contains("truncated"), "{}", last(&i));
    let mut tail = blob.clone();
    tail.push(0);
    assert!(
        refusal(&tail).contains("has 1 trailing bytes"),
        "{}",
        last(&i)
    );
    let mut sum = blob.clone();
    let n = sum.len();
    sum[n - 1] ^= 1;
    assert!(
        refusal(&sum).contains("SHA-256 checksum mismatch"),
        "{}",
        last(&i)
    );
    assert!(refusal(&[]).contains("NULL or empty"), "{}", last(&i));
    let (st, s) = i.deserialize(&blob);
    assert_eq!(st, OK, "the unmodified blob: {}", last(&i));
    i.free_state(s);
}

#[test]
fn the_clock_sums_steps_without_drift() {
    let f = fixture();
    let i = f.running(2000.0);
    let mut t = 0.0;
    for _ in 0..100_000 {
        assert_eq!(i.step(t, 0.01), OK);
        t += 0.01; // the host's plain sum drifts; the FMU accepts it within tolerance
    }
    assert_eq!(
        i.last_successful_time(),
        (OK, 1000.0),
        "compensated: exactly 1000"
    );
    assert!((t - 1000.0).abs() > 1e-10, "the plain sum drifted ({t})");
}

#[test]
fn the_step_tolerance_scales_with_the_step_and_with_the_time() {
    let f = fixture();
    // at t = 0 with a tiny step the rounding allowance (8 ε) dominates
    let i = f.running(10.0);
    assert_eq!(i.step(1e-15, 1e-12), OK, "{}", last(&i));
    assert_eq!(i.step(1e-9, 1e-12), ERROR, "off by far more than the step");
    // the documented bound itself is inside: |current − time| ≤ 1e-6·h + 8 ε·max(|t|, 1)
    let edge = f.running(10.0);
    let bound = 1e-6 * 0.1 + 8.0 * f64::EPSILON * 1.0;
    assert_eq!(edge.step(bound, 0.1), OK, "{}", last(&edge));
    // at t = 0 with a 0.1 s step: 1e-6 of the step
    let j = f.running(10.0);
    assert_eq!(j.step(5e-8, 0.1), OK, "{}", last(&j));
    assert_eq!(j.step(0.1 + 2e-7, 0.1), ERROR);
    // at t = 1000 the rounding allowance grows with the time: 8 ε · 1000 ≈ 1.8e-12
    let k = f.inst(false);
    assert_eq!(k.setup(1000.0, None), OK);
    assert_eq!(k.enter_init(), OK);
    assert_eq!(k.exit_init(), OK);
    assert_eq!(k.step(1000.0 + 1e-12, 1e-9), OK, "{}", last(&k));
    assert_eq!(k.step(1000.0 + 1e-9 + 1e-11, 1e-9), ERROR);
}

#[test]
fn long_messages_are_cut_at_a_character_boundary_and_exact_ones_are_not() {
    let f = fixture();
    let i = f.inst(false);
    let refusal = |name: &str| {
        assert_eq!(i.set_debug_logging(true, &[name]), ERROR);
        last(&i)
    };
    // a message of exactly 1000 bytes passes whole
    let base = refusal("x").len() - 1;
    let exact = refusal(&"x".repeat(1000 - base));
    assert_eq!(exact.len(), 1000);
    assert!(
        !exact.ends_with('…') && exact.ends_with("logProbe"),
        "{exact}"
    );
    // a longer one is cut to at most 1000 bytes (not inside a character) and marked
    for pad in ["é", "xé", "€"] {
        let long = refusal(&pad.repeat(600));
        assert!(long.ends_with('…'), "{long}");
        let body = long.strip_suffix('…').unwrap();
        assert!(body.len() <= 1000 && body.len() > 996, "{}", body.len());
        assert!(body.starts_with("fmi2SetDebugLogging: unknown log category"));
    }
}

#[test]
fn counts_up_to_the_plausible_limit_are_served_and_larger_ones_refused_unread() {
    let f = fixture();
    let i = f.running(2.0);
    const LIMIT: usize = 1 << 24;
    let mut out = [0.0f64; 1];
    // SAFETY: NULL arrays with a huge count: refused by the count before any is read.
    let s = unsafe { (f.api.get_real)(i.c, std::ptr::null(), LIMIT + 1, out.as_mut_ptr()) };
    assert_eq!(s, ERROR);
    assert!(
        last(&i).contains("count 16777217 is implausibly large"),
        "{}",
        last(&i)
    );
    let vrs = vec![GAIN; LIMIT];
    let mut values = vec![0.0f64; LIMIT];
    // SAFETY: both arrays hold LIMIT elements.
    let s = unsafe { (f.api.get_real)(i.c, vrs.as_ptr(), LIMIT, values.as_mut_ptr()) };
    assert_eq!(s, OK, "{}", last(&i));
    assert!(values.iter().all(|&x| x == 2.0));
}

/// Set by the parent test for the child process it runs.
const PANIC_CHILD: &str = "PROBE_PANIC_CHILD";

/// Runs `test` of this binary alone in a child process with `flag` set in its
/// environment; asserts it passed and ran to its end ("child done"); returns its stderr.
fn in_child(test: &str, flag: &str) -> String {
    // the test's name in its binary: this module's path there, crate name left off
    let test = match module_path!().split_once("::") {
        Some((_, module)) => format!("{module}::{test}"),
        None => test.to_string(),
    };
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args(["--exact", &test, "--nocapture", "--test-threads=1"])
        .env(flag, "1")
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{err}");
    assert!(err.contains("child done"), "the child ran: {err}");
    err
}

#[test]
fn a_panic_in_the_model_prints_nothing_on_the_hosts_stderr() {
    if std::env::var_os(PANIC_CHILD).is_some() {
        // the child: make the model panic once through the C ABI
        let f = fixture();
        let i = about_to_fail(&f, 5);
        assert_eq!(i.step(0.1, 0.1), fmu_check::host::FATAL);
        eprintln!("child done");
        return;
    }
    let err = in_child(
        "a_panic_in_the_model_prints_nothing_on_the_hosts_stderr",
        PANIC_CHILD,
    );
    assert!(
        !err.contains("the probe panics"),
        "the panic reached stderr: {err}"
    );
}

#[test]
fn a_failed_or_discarded_initialisation_can_be_mended_in_initialisation_mode() {
    let f = fixture();
    for (label, status) in [("fail", ERROR), ("discard", DISCARD)] {
        let i = f.inst(false);
        assert_eq!(i.set_string(LABEL, label), OK);
        assert_eq!(i.setup(0.0, None), OK);
        assert_eq!(i.enter_init(), OK);
        assert_eq!(i.exit_init(), status, "{label}");
        assert!(
            last(&i).contains(&format!("label '{label}'")),
            "{}",
            last(&i)
        );
        // still in initialisation mode: a set is allowed, a step is not
        assert_eq!(i.step(0.0, 0.1), ERROR);
        assert_eq!(i.set_string(LABEL, "mended"), OK, "{}", last(&i));
        assert_eq!(i.exit_init(), OK, "{}", last(&i));
        assert_eq!(i.step(0.0, 0.1), OK);
    }
}

#[test]
fn an_experiment_may_stop_where_it_starts_but_not_before() {
    let f = fixture();
    let i = f.inst(false);
    assert_eq!(i.setup(1.0, Some(0.5)), ERROR);
    assert!(
        last(&i).contains("stopTime 0.5 is before startTime 1"),
        "{}",
        last(&i)
    );
    assert_eq!(i.setup(1.0, Some(1.0)), OK, "{}", last(&i));
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(
        i.step(1.0, 0.1),
        ERROR,
        "no step past a stop time equal to the start"
    );
}

#[test]
fn only_a_parameter_change_runs_the_models_consistency_check() {
    let f = fixture();
    let i = f.inst(false);
    i.init(0.0, None);
    assert_eq!(i.set_debug_logging(true, &["logProbe"]), OK);
    i.log.messages.clear();
    assert_eq!(i.set_real(U, 1.0), OK);
    assert!(
        !i.log.messages.contains("parameters accepted"),
        "an input set"
    );
    assert_eq!(i.set_real(GAIN, 1.0), OK);
    assert!(
        i.log.messages.contains("parameters accepted"),
        "a tunable parameter set"
    );
}

#[test]
fn log_all_switches_on_every_category_including_the_call_trace() {
    let f = fixture();
    let i = f.inst(false);
    i.init(0.0, None);
    assert_eq!(i.set_debug_logging(true, &["logAll"]), OK);
    i.log.messages.clear();
    assert_eq!(i.step(0.0, 0.1), OK);
    let cats: Vec<String> = i.log.messages.all().into_iter().map(|l| l.2).collect();
    assert!(cats.iter().any(|c| c == "logCalls"), "{cats:?}");
    assert!(cats.iter().any(|c| c == "logProbe"), "{cats:?}");
    assert_eq!(i.set_debug_logging(false, &["logAll"]), OK);
    i.log.messages.clear();
    assert_eq!(i.step(0.1, 0.1), OK);
    let cats: Vec<String> = i.log.messages.all().into_iter().map(|l| l.2).collect();
    assert!(!cats.iter().any(|c| c == "logCalls"), "{cats:?}");
}

#[test]
fn a_step_that_makes_an_output_non_finite_is_refused_and_rolled_back() {
    let f = fixture();
    let i = f.running(10.0);
    assert_eq!(i.set_real(U, -1.0), OK);
    assert_eq!(
        i.step(0.0, 0.1),
        ERROR,
        "the level would go negative: depth = NaN"
    );
    assert!(
        last(&i).contains("the step produced 'depth' = NaN; the state before the step is kept"),
        "{}",
        last(&i)
    );
    assert_eq!(i.get_real(LEVEL), 0.0);
    assert_eq!(i.get_integer(STEPS), (OK, 0));
}

#[test]
fn range_limits_themselves_are_accepted() {
    let f = fixture();
    let i = f.inst(false);
    for (vr, x) in [
        (GAIN, 0.0),
        (GAIN, 10.0),
        (U, -100.0),
        (U, 100.0),
        (T_OIL, 250.0),
    ] {
        assert_eq!(i.set_real(vr, x), OK, "{vr} = {x}: {}", last(&i));
    }
    for x in [0, 5] {
        assert_eq!(i.set_integer(MODE, x), OK, "mode = {x}");
    }
    assert_eq!(i.set_integer(MODE, -1), ERROR);
    assert_eq!(i.set_real(T_OIL, 249.999), ERROR);
}

#[test]
fn a_blob_cut_before_its_digest_or_inside_its_payload_is_named() {
    let f = fixture();
    let i = f.running(10.0);
    let s = i.get_state();
    let blob = i.serialize(s);
    i.free_state(s);
    let refusal = |b: &[u8]| {
        assert_eq!(i.deserialize(b).0, ERROR);
        last(&i)
    };
    let n = blob.len();
    let no_digest = refusal(&blob[..n - 32]);
    assert!(
        no_digest.contains("truncated (32 bytes missing)"),
        "{no_digest}"
    );
    let cut = refusal(&blob[..n - 40]);
    assert!(cut.contains("bytes announced"), "{cut}");
}

const TABLE_CHILD: &str = "PROBE_TABLE_CHILD";

#[test]
fn an_instantiate_that_panics_logs_why() {
    if std::env::var_os(TABLE_CHILD).is_some() {
        // the child: the table panics while fmi2Instantiate builds it
        let f = Fixture {
            api: Api::load(&library()),
            guid: "{any}".into(),
        };
        // SAFETY: this child runs this one test on one thread; nothing else reads the
        // environment while it is set
        unsafe { std::env::set_var("PROBE_PANIC_TABLE", "1") };
        match Inst::new(&f.api, "broken", &f.guid, "", false) {
            Ok(_) => panic!("instantiated with a panicking table"),
            Err(log) => {
                let line = log.last().expect("a log line");
                assert_eq!(
                    (line.1, line.2.as_str()),
                    (fmu_check::host::FATAL, "logStatusFatal")
                );
                assert!(
                    line.3.contains("Probe could not be instantiated"),
                    "{}",
                    line.3
                );
                assert!(
                    line.3.contains("the Probe table is broken on purpose"),
                    "{}",
                    line.3
                );
            }
        }
        eprintln!("child done");
        return;
    }
    in_child("an_instantiate_that_panics_logs_why", TABLE_CHILD);
}
