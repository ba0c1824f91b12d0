//! fmu-src's tests in one binary (each file of this folder is a module of it): one link
//! instead of one per file, which is most of what a change to the glue costs to test (and
//! what makes `make mutants` on fmu-src affordable).
#[path = "derive.rs"]
mod derive;
#[path = "fmi3_rules.rs"]
mod fmi3_rules;
#[path = "me_attributes.rs"]
mod me_attributes;
#[path = "model_exchange.rs"]
mod model_exchange;
#[path = "own_units.rs"]
mod own_units;
#[path = "packaging_checks.rs"]
mod packaging_checks;
#[path = "probe_description.rs"]
mod probe_description;
#[path = "probe_fmu.rs"]
mod probe_fmu;
#[path = "probe_snapshots.rs"]
mod probe_snapshots;
#[path = "reference_results.rs"]
mod reference_results;
#[path = "room.rs"]
mod room;
#[path = "snapshot_checks.rs"]
mod snapshot_checks;
#[path = "state_table.rs"]
mod state_table;
#[path = "table_reject.rs"]
mod table_reject;
