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
    let cases: &[(&str, &str)] = &[
        ("", ""),
        ("guid", "wrong GUID refused"),
        ("sequence", "illegal call sequence"),
        ("negative-step", "bad arguments"),
        ("state", "state save and restore"),
        ("reset", "reset and rerun"),
        ("global", "two interleaved instances"),
        ("terminate", "random call sequences"),
        ("nan-input", "non-finite inputs"),
        ("dirty-refusal", "non-finite inputs"),
    ];
    for (bug, caught_by) in cases {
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
        }
        let json: serde_json::Value = serde_json::from_str(&r.json()).unwrap();
        assert_eq!(json["deviations"], failed.len());
    }
}
