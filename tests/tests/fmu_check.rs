//! fmu-check on the two shipped FMUs, FMI 2.0 (Co-Simulation and Model Exchange) and
//! FMI 3.0: every check passes, including the oracle-checked random sequences.
use fmu_check::check::{check, Options};
use integration_tests::fmu_path;

fn clean(id: &str) {
    let o = Options {
        sequences: 500,
        // this project's contract: a refusal changes nothing
        strict: true,
        ..Options::default()
    };
    let r = check(&fmu_path(id), &o);
    assert_eq!(r.problems(), 0, "{}", r.text());
    // every check ran, the state ones included (both FMUs declare them)
    for name in [
        "description rules",
        "life-cycle",
        "debug logging off",
        "wrong GUID refused",
        "bad arguments",
        "reset and rerun",
        "state save and restore",
        "state serialisation",
        "two interleaved instances",
        "one instance per thread",
        "random call sequences",
        "Model Exchange random call sequences",
    ] {
        assert!(
            r.findings.iter().any(|f| f.check == name),
            "{id}: '{name}' did not run:\n{}",
            r.text()
        );
    }
}

#[test]
fn fmu_check_finds_nothing_wrong_with_leachate_robot() {
    clean("LeachateRobot");
}

#[test]
fn fmu_check_finds_nothing_wrong_with_clog_contact() {
    clean("ClogContact");
}

/// The FMI 3.0 battery on the FMI 3.0 twin of `id`: every check ran and passed.
fn clean3(id: &str) {
    let o = Options {
        sequences: 300,
        // this project's contract: a refusal changes nothing
        strict: true,
        ..Options::default()
    };
    let path = integration_tests::root().join(format!("target/fmu/fmi3/{id}.fmu"));
    assert!(fmu_check::child::is_fmi3(&path));
    assert!(!fmu_check::child::is_fmi3(&fmu_path(id)));
    let r = check(&path, &o);
    assert_eq!(r.problems(), 0, "{}", r.text());
    for name in [
        "FMI 3.0 description",
        "FMI 3.0 wrong token refused",
        "FMI 3.0 run Co-Simulation",
        "FMI 3.0 run Co-Simulation with event mode",
        "FMI 3.0 run Model Exchange",
        "FMI 3.0 debug logging off, Co-Simulation",
        "FMI 3.0 debug logging off, Model Exchange",
        "FMI 3.0 random call sequences",
    ] {
        assert!(
            r.findings.iter().any(|f| f.check == name),
            "{id}: '{name}' did not run:\n{}",
            r.text()
        );
    }
}

#[test]
fn fmu_check_finds_nothing_wrong_with_the_fmi3_fmus() {
    clean3("LeachateRobot");
    clean3("ClogContact");
}
