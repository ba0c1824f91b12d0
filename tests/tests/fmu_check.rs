//! fmu-check on the two shipped FMUs: every check passes, including the oracle-checked
//! random sequences.
use fmu_check::check::{check, Options};
use integration_tests::fmu_path;

fn clean(id: &str) {
    let o = Options {
        sequences: 500,
        ..Options::default()
    };
    let r = check(&fmu_path(id), &o);
    assert_eq!(r.deviations(), 0, "{}", r.text());
    // every check ran, the state ones included (both FMUs declare them)
    for name in [
        "description rules",
        "life-cycle",
        "wrong GUID refused",
        "bad arguments",
        "reset and rerun",
        "state save and restore",
        "state serialisation",
        "two interleaved instances",
        "one instance per thread",
        "random call sequences",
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
