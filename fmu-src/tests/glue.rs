//! fmu-src's tests in one binary (each file of this folder is a module of it): one link
//! instead of one per file, which is most of what a change to the glue costs to test (and
//! what makes `make mutants` on fmu-src affordable).
#[path = "derive.rs"]
pub mod derive;
#[path = "fmi3_rules.rs"]
pub mod fmi3_rules;
#[path = "me_attributes.rs"]
pub mod me_attributes;
#[path = "model_exchange.rs"]
pub mod model_exchange;
#[path = "own_units.rs"]
pub mod own_units;
#[path = "packaging_checks.rs"]
pub mod packaging_checks;
#[path = "common/probe.rs"]
pub mod probe;
#[path = "probe_description.rs"]
pub mod probe_description;
#[path = "probe_fmu.rs"]
pub mod probe_fmu;
#[path = "probe_snapshots.rs"]
pub mod probe_snapshots;
#[path = "reference_results.rs"]
pub mod reference_results;
#[path = "room.rs"]
pub mod room;
#[path = "snapshot_checks.rs"]
pub mod snapshot_checks;
#[path = "state_table.rs"]
pub mod state_table;
#[path = "table_reject.rs"]
pub mod table_reject;
#[path = "common/test_model.rs"]
pub mod test_model;
