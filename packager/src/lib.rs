//! The repository's FMUs: the registry `make fmu` packages (the generic packaging is
//! `fmu-package`, re-exported here).
#![forbid(unsafe_code)]

pub use fmu_package::*;

/// Every FMU the project ships.
pub fn entries() -> Vec<Entry> {
    vec![
        entry::<leachate_robot::LeachateRobot>(),
        entry::<clog_contact::ClogContact>(),
    ]
}

/// Test fixtures, packaged into `target/fmu-test`, never shipped.
pub fn test_entries() -> Vec<Entry> {
    vec![entry::<GlueProbe::GlueProbe>()]
}
