//! `fmu_package::check_initialisation`, which the packager runs before it writes an FMU:
//! a value declared `exact` that initialisation changes, or a model that does not
//! initialise from its own start values, is a packaging error naming the variable.
use crate::probe;
use crate::test_model;

use fmu_package::check_initialisation;
use fmu_src::describe::describe;
use fmu_src::model_description::Initial;
use fmu_src::{FmuModel, Log, ModelError, ModelInfo, StepEnd, TableCache, Variable, VariableTable};
use serde::{Deserialize, Serialize};

/// A heater whose initialisation computes its pressure output; `exact` says which
/// declaration it carries, `fail` makes initialisation fail.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Heater<const EXACT: bool, const FAIL: bool> {
    p: f64,
}

static INFO: ModelInfo = test_model::info("Heater", "a heater");

impl<const EXACT: bool, const FAIL: bool> FmuModel for Heater<EXACT, FAIL> {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        let p = Variable::<Self>::real(1, "p", |m| m.p).output();
        let p = if EXACT { p.initial(Initial::Exact) } else { p };
        VariableTable::new(vec![p]).expect("table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        test_model::leaked_cache()
    }
    fn new() -> Self {
        Heater { p: 1e5 }
    }
    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        if FAIL {
            return Err(ModelError::Invalid("no heat source".into()));
        }
        self.p = 3e5;
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        Ok(StepEnd::Continue)
    }
}

/// What the packager runs: the description, then the initialisation check.
fn checked<M: FmuModel>() -> Result<(), String> {
    check_initialisation::<M>(&describe::<M>()?)
}

#[test]
fn an_exact_output_that_initialisation_changes_is_refused() {
    let e = checked::<Heater<true, false>>().unwrap_err();
    assert!(
        e.contains("Heater: 'p' is declared initial=\"exact\" with start 100000, but initialisation makes it 300000"),
        "{e}"
    );
    // declared calculated (the default for an output), the same model is fine
    assert_eq!(checked::<Heater<false, false>>(), Ok(()));
}

#[test]
fn a_model_that_does_not_initialise_from_its_start_values_is_refused() {
    let e = checked::<Heater<false, true>>().unwrap_err();
    assert!(
        e.contains("Heater does not initialise from its own start values"),
        "{e}"
    );
    assert!(e.contains("no heat source"), "{e}");
}

#[test]
fn the_probe_keeps_every_exact_value_through_initialisation() {
    assert_eq!(checked::<probe::Probe>(), Ok(()));
}
