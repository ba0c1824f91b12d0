//! fmu-check against a hand-written C FMU (tests/fixture/broken.c) that follows the
//! standard except for one deliberate bug at a time: with no bug every check passes,
//! and each bug is caught by the check that guards against it.
use fmu_check::check::{check, Options};
use std::io::Write;
use std::path::{Path, PathBuf};

/// Compiles the fixture and packs it as an FMU in `dir`.
fn build(dir: &Path) -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixture");
    let so = dir.join("Broken.so");
    let status = std::process::Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-Wall", "-o"])
        .arg(&so)
        .arg(here.join("broken.c"))
        .arg("-lm")
        .status()
        .expect("run cc");
    assert!(status.success(), "compiling broken.c failed");
    let fmu = dir.join("Broken.fmu");
    let mut z = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    z.start_file("modelDescription.xml", opts).unwrap();
    z.write_all(&std::fs::read(here.join("modelDescription.xml")).unwrap())
        .unwrap();
    z.start_file("binaries/linux64/Broken.so", opts).unwrap();
    z.write_all(&std::fs::read(&so).unwrap()).unwrap();
    z.finish().unwrap();
    fmu
}

#[test]
fn every_deliberate_bug_is_caught_and_the_correct_fmu_passes() {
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
    ];
    for (bug, caught_by, class) in cases {
        // SAFETY: this test is the only one in its binary; no other thread reads the
        // environment while it is changed (the fixture reads it in fmi2Instantiate).
        unsafe { std::env::set_var("BROKEN_BUG", bug) };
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
    // SAFETY: as above.
    unsafe { std::env::set_var("BROKEN_BUG", "error-state") };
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
