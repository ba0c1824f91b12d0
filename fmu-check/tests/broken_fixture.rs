//! fmu-check against a hand-written C FMU (tests/fixture/broken.c) that follows the
//! standard except for one deliberate bug at a time: with no bug every check passes,
//! and each bug is caught by the check that guards against it.
use fmu_check::check::{check, Options};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Compiles the fixture `c` and packs it with the description `xml` as the FMU `id` in `dir`,
/// its binary in the platform folder `platform`.
fn build_fmu(dir: &Path, c: &str, xml: &str, id: &str, platform: &str) -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixture");
    let so = dir.join(format!("{id}.so"));
    let status = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-Wall", "-o"])
        .arg(&so)
        .arg(here.join(c))
        .arg("-lm")
        .status()
        .expect("run cc");
    assert!(status.success(), "compiling {c} failed");
    let fmu = dir.join(format!("{id}.fmu"));
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", opts).unwrap();
    z.write_all(xml.as_bytes()).unwrap();
    z.start_file(format!("binaries/{platform}/{id}.so"), opts)
        .unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    z.finish().unwrap();
    fmu
}

fn fixture_xml(name: &str) -> String {
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixture");
    std::fs::read_to_string(here.join(name)).unwrap()
}

/// The FMI 2.0 fixture with its own description.
fn build(dir: &Path) -> PathBuf {
    build_fmu(
        dir,
        "broken.c",
        &fixture_xml("modelDescription.xml"),
        "Broken",
        "linux64",
    )
}

/// Options that run the sequences in child processes of the fmu-check binary, as the
/// command line does (an FMU that crashes takes a child down, not the test).
fn isolated(sequences: u64) -> Options {
    Options {
        sequences,
        isolate: Some(PathBuf::from(env!("CARGO_BIN_EXE_fmu-check"))),
        ..Options::default()
    }
}

/// The findings that did not pass, as "check: class: detail" lines (and every finding
/// names the clauses of the standard it holds the FMU to).
fn problems(r: &fmu_check::check::Report) -> Vec<String> {
    for f in &r.findings {
        assert!(!f.clause.is_empty(), "'{}' cites no clause", f.check);
    }
    r.findings
        .iter()
        .filter(|f| !f.passed)
        .map(|f| format!("{}: {:?}: {}", f.check, f.class, f.detail))
        .collect()
}

#[test]
fn every_deliberate_bug_is_caught_and_the_correct_fmu_passes() {
    let env = env();
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let o = Options {
        sequences: 300,
        ..Options::default()
    };
    use fmu_check::check::Class::{Deviation, Robustness};
    // the bug, the check that catches it, and its class: a rule broken for correct use is
    // a deviation; a bad answer to wrong use (which the standard leaves open) is robustness
    let cases: &[(&str, &str, fmu_check::check::Class)] = &[
        ("", "", Deviation),
        ("guid", "wrong GUID refused", Deviation),
        ("sequence", "illegal call sequence", Robustness),
        ("negative-step", "bad arguments", Robustness),
        ("state", "state save and restore", Deviation),
        ("reset", "reset and rerun", Deviation),
        ("global", "two interleaved instances", Deviation),
        ("terminate", "random call sequences", Robustness),
        ("nan-input", "non-finite inputs", Robustness),
        ("dirty-refusal", "non-finite inputs", Robustness),
        ("free-state", "state save and restore", Deviation),
        ("loud", "debug logging off", Robustness),
        ("null-state-ok", "random call sequences", Robustness),
    ];
    for (bug, caught_by, class) in cases {
        plant(&env, "BROKEN_BUG", bug);
        let r = check(&fmu, &o);
        let failed: Vec<&str> = r
            .findings
            .iter()
            .filter(|f| !f.passed)
            .map(|f| f.check.as_str())
            .collect();
        if bug.is_empty() {
            assert!(failed.is_empty(), "the correct fixture fails: {}", r.text());
        } else {
            assert!(
                failed.contains(caught_by),
                "bug '{bug}' not caught by '{caught_by}':\n{}",
                r.text()
            );
            let got = r
                .findings
                .iter()
                .find(|f| f.check == *caught_by)
                .unwrap()
                .class;
            assert_eq!(got, *class, "bug '{bug}' classed as {got:?}:\n{}", r.text());
            // the finding names the FMU's fault, never an assertion of the checker's own
            let detail = &r
                .findings
                .iter()
                .find(|f| f.check == *caught_by)
                .unwrap()
                .detail;
            assert!(!detail.contains("assertion"), "bug '{bug}': {detail}");
            if *bug == "free-state" {
                assert!(
                    detail
                        .contains("fmi2FreeFMUstate left the FMUstate pointer set: FMI 2.0 §2.1.8"),
                    "{detail}"
                );
            }
        }
        let json: serde_json::Value = serde_json::from_str(&r.json()).unwrap();
        let counted = json["deviations"].as_u64().unwrap() + json["robustness"].as_u64().unwrap();
        assert_eq!(counted as usize, failed.len());
    }
    // Not a bug: an instance that keeps its error state after a refusal, as FMI 2.0 lets
    // it. The standard's reading passes it whole; this project's contract (--strict: a
    // refusal changes nothing) catches it, as robustness.
    plant(&env, "BROKEN_BUG", "error-state");
    let r = check(&fmu, &o);
    assert_eq!(r.problems(), 0, "{}", r.text());
    let strict = check(
        &fmu,
        &Options {
            strict: true,
            ..o.clone()
        },
    );
    let bad = strict
        .findings
        .iter()
        .find(|f| f.check == "bad arguments")
        .unwrap();
    assert_eq!(bad.class, Robustness, "{}", strict.text());
    assert_eq!(strict.deviations(), 0, "{}", strict.text());
}

/// The strict oracle (this project's contract, `--strict`): a valid call succeeds or the FMU
/// says why it refuses it, and a set the standard rules out is refused. Two fixtures whose
/// random sequences the standard's reading passes break it: one that, with logging off,
/// refuses valid steps with fmi2Error and says nothing; one that takes its output y after
/// initialisation (which the battery's own "outputs set" check also catches, in both modes).
#[test]
fn the_strict_oracle_holds_valid_calls_to_success() {
    let env = env();
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let o = Options {
        sequences: 300,
        ..Options::default()
    };
    let sequences = |r: &fmu_check::check::Report| {
        r.findings
            .iter()
            .find(|f| f.check == "random call sequences")
            .unwrap()
            .clone()
    };
    for (bug, said) in [
        ("silent-refusal", "where the reference holds the call valid"),
        ("takes-output", "returned fmi2OK"),
    ] {
        plant(&env, "BROKEN_BUG", bug);
        let lenient = check(&fmu, &o);
        let seq = sequences(&lenient);
        assert!(
            seq.passed,
            "'{bug}', the standard's reading: {}",
            seq.detail
        );
        if bug == "silent-refusal" {
            assert_eq!(lenient.problems(), 0, "{}", lenient.text());
        }
        let strict = check(
            &fmu,
            &Options {
                strict: true,
                ..o.clone()
            },
        );
        let f = sequences(&strict);
        assert!(
            !f.passed,
            "'{bug}' passes the strict oracle:\n{}",
            strict.text()
        );
        assert!(f.detail.contains(said), "'{bug}': {}", f.detail);
        assert_eq!(f.class, fmu_check::check::Class::Robustness, "{}", f.detail);
    }
}

/// Readings of FMI 2.0.4 that a checker must accept (each once a false finding of this one,
/// on the Reference FMUs): the run ended by the FMU (Stair), status getters that answer
/// fmi2Discard, an output that is its input (Feedthrough, NaN included), only the
/// description's log categories, silence with logging off. Each passes clean, in both modes.
#[test]
fn legal_readings_of_fmi2_pass_clean() {
    let dir = tempfile::tempdir().unwrap();
    let plain = fixture_xml("modelDescription.xml");
    let feedthrough = plain.replace(r#"dependencies="""#, r#"dependencies="1""#);
    let categories = plain.replace(
        "  <DefaultExperiment",
        "  <LogCategories>\n    <Category name=\"logEvents\"/>\n    <Category name=\"logStatusError\"/>\n  </LogCategories>\n  <DefaultExperiment",
    );
    assert_ne!(feedthrough, plain);
    assert_ne!(categories, plain);
    let cases = [
        ("ends", &plain),
        ("discard-status", &plain),
        ("feedthrough", &feedthrough),
        ("own-categories", &categories),
        ("quiet", &plain),
    ];
    for (reading, xml) in cases {
        let fmu = build_fmu(dir.path(), "broken.c", xml, "Broken", "linux64");
        let env = env();
        plant(&env, "BROKEN_BUG", reading);
        for strict in [false, true] {
            let r = check(
                &fmu,
                &Options {
                    strict,
                    ..isolated(300)
                },
            );
            assert!(
                problems(&r).is_empty(),
                "'{reading}' (strict {strict}) is legal, yet:\n{}",
                r.text()
            );
        }
    }
}

/// One test at a time changes the fixture's environment variables.
static ENV: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Takes ENV for the rest of the caller's scope.
fn env() -> std::sync::MutexGuard<'static, ()> {
    ENV.lock().unwrap_or_else(|e| e.into_inner())
}

/// Sets an environment variable the fixtures read when they are instantiated (BROKEN_BUG,
/// BROKEN3: the bug they plant) or the checker reads before it starts a child, in this
/// process and the children it starts. `_held` is ENV's guard.
fn plant(_held: &std::sync::MutexGuard<'static, ()>, var: &str, value: &str) {
    // SAFETY: every test of this binary that reads or writes the environment holds ENV
    // (`_held`), so no other thread touches it meanwhile.
    unsafe { std::env::set_var(var, value) };
}

/// An FMU that crashes the process on a NULL the standard forbids: the checker reports it
/// with the call, as robustness, and runs every sequence asked (a new child after each
/// crash), never crashing itself; no unpacked folder is left behind.
#[test]
fn a_crashing_fmu_is_a_finding_and_every_sequence_runs() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let env = env();
    plant(&env, "BROKEN_BUG", "crash-null");
    let r = check(&fmu, &isolated(200));
    let f = r
        .findings
        .iter()
        .find(|f| f.check == "random call sequences")
        .unwrap();
    assert_eq!(f.class, fmu_check::check::Class::Robustness, "{}", r.text());
    assert!(
        f.detail.contains("crashed the process (signal 11) at")
            && f.detail
                .contains("fmi2GetFMUstate (NULL for the pointers it takes)"),
        "{}",
        f.detail
    );
    // every one of the 200 ran: the failures are counted out of 200
    assert!(
        f.detail.contains(" of 200 sequences failed"),
        "{}",
        f.detail
    );
    assert!(!f.detail.contains("asked"), "{}", f.detail);
    let leftovers: Vec<_> = std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with("fmu-check-"))
        .filter(|e| {
            // only folders of this FMU (other tests run beside this one)
            std::fs::read_to_string(e.path().join("modelDescription.xml"))
                .is_ok_and(|x| x.contains("8c4e810f") && x.contains("Broken"))
        })
        .collect();
    // (the check's own folder is removed when the check returns)
    assert!(leftovers.is_empty(), "left behind: {leftovers:?}");
}

/// An FMU that never returns from a call: the child running the sequence is stopped after
/// the limit without progress, the call is named, and the sequences after it still run.
#[test]
fn a_hanging_fmu_is_a_finding_and_the_checker_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let fmu = build(dir.path());
    let env = env();
    plant(&env, "BROKEN_BUG", "hang");
    plant(&env, "FMU_CHECK_HANG_SECONDS", "1");
    let r = check(&fmu, &isolated(6));
    plant(&env, "FMU_CHECK_HANG_SECONDS", "");
    let f = r
        .findings
        .iter()
        .find(|f| f.check == "random call sequences")
        .unwrap();
    assert_eq!(f.class, fmu_check::check::Class::Deviation, "{}", r.text());
    assert!(
        f.detail.contains("hung in (no progress for 1 s")
            && f.detail.contains("fmi2SetupExperiment")
            && f.detail.contains(" of 6 sequences failed"),
        "{}",
        f.detail
    );
}

/// The FMI 3.0 fixture: legal readings pass clean, each bug is found in its class.
#[test]
fn fmi3_fixture_legal_readings_pass_and_bugs_are_found() {
    use fmu_check::check::Class::{Deviation, NotChecked};
    let dir = tempfile::tempdir().unwrap();
    let xml = fixture_xml("modelDescription3.xml");
    let fmu = build_fmu(dir.path(), "broken3.c", &xml, "Broken3", "x86_64-linux");
    let env = env();
    for reading in ["", "late-time", "quiet", "terminate-on-error"] {
        plant(&env, "BROKEN3", reading);
        let r = check(&fmu, &isolated(300));
        assert!(
            problems(&r).is_empty(),
            "'{reading}' is legal, yet:\n{}",
            r.text()
        );
    }
    let bugs: &[(&str, &str, &str)] = &[
        (
            "update-anywhere",
            "FMI 3.0 random call sequences",
            "fmi3UpdateDiscreteStates returned fmi3OK in",
        ),
        (
            "me-in-cs",
            "FMI 3.0 random call sequences",
            "Co-Simulation: fmi3Get",
        ),
        (
            "loud",
            "FMI 3.0 debug logging off, Co-Simulation",
            "must not be called",
        ),
        (
            "set-terminated",
            "FMI 3.0 random call sequences",
            "fmi3SetFloat64",
        ),
        (
            "crash",
            "FMI 3.0 random call sequences",
            "crashed the process (signal 11) at fmi3SetTime",
        ),
    ];
    for (bug, caught_by, says) in bugs {
        plant(&env, "BROKEN3", bug);
        let r = check(&fmu, &isolated(300));
        let f = r
            .findings
            .iter()
            .find(|f| f.check == *caught_by)
            .unwrap_or_else(|| panic!("no check '{caught_by}':\n{}", r.text()));
        assert_eq!(f.class, Deviation, "bug '{bug}':\n{}", r.text());
        assert!(f.detail.contains(says), "bug '{bug}': {}", f.detail);
        if *bug != "crash" {
            assert!(
                f.detail.contains("FMI 3.0"),
                "bug '{bug}' cites no clause: {}",
                f.detail
            );
        }
    }
    // a Scheduled-Execution-only description is legal and not checked
    let se = xml
        .replace(
            r#"<ModelExchange modelIdentifier="Broken3" canGetAndSetFMUState="true"/>"#,
            "",
        )
        .replace(
            r#"<CoSimulation modelIdentifier="Broken3" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" hasEventMode="true"/>"#,
            r#"<ScheduledExecution modelIdentifier="Broken3"/>"#,
        );
    assert!(se.contains("ScheduledExecution") && !se.contains("CoSimulation"));
    let fmu = build_fmu(dir.path(), "broken3.c", &se, "Broken3", "x86_64-linux");
    let r = check(&fmu, &isolated(10));
    assert_eq!(r.deviations(), 0, "{}", r.text());
    assert!(
        r.findings.iter().any(|f| f.class == NotChecked),
        "{}",
        r.text()
    );
}
