//! The exporter's own validators shown to reject: variable tables that
//! [`VariableTable::new`] must refuse, and tables it accepts but [`describe::describe`]
//! must refuse (unknown units, ranges that exclude the start value, illegal
//! combinations, dependencies on nothing), each with the message a model author sees.
use crate::test_model;
use fmu_src::model_description::{Initial, Variability};
use fmu_src::{
    describe, FmuModel, Log, ModelError, ModelInfo, StepEnd, TableCache, Variable, VariableTable,
};
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Probe {
    a: f64,
    b: f64,
    y: f64,
    n: i32,
    s: String,
}

type V = Variable<Probe>;

fn a() -> V {
    V::real(1, "a", |m| m.a).set_real(|m, x| m.a = x).tunable()
}
fn b() -> V {
    V::real(2, "b", |m| m.b).set_real(|m, x| m.b = x).input()
}
fn y() -> V {
    V::real(3, "y", |m| m.y).output()
}

/// (case, the table, expected message fragment of describe())
fn describe_cases() -> Vec<(&'static str, Vec<V>, &'static str)> {
    let mut no_unit_display = a();
    no_unit_display.display_unit = Some("mm");
    let mut continuous_integer = V::integer(4, "n", |m| m.n).output();
    continuous_integer.variability = Variability::Continuous;
    let mut continuous_string = V::string(5, "s", |m| m.s.clone()).output();
    continuous_string.variability = Variability::Continuous;
    vec![
        (
            "unknown unit",
            vec![a().unit("furlong"), b(), y()],
            "'a': 'furlong' is not a unit: unknown unit symbol 'furlong' (nor one of the model's own, FmuModel::units)",
        ),
        (
            "unknown display unit",
            vec![a().units("m", "furlong"), b(), y()],
            "'a': display unit 'furlong' of 'm': 'furlong' is not a unit: unknown unit symbol 'furlong'; valid are 'mm', 'um', or any unit of dimension m",
        ),
        (
            "a unit expression that does not read",
            vec![a().unit("W/m2/K"), b(), y()],
            "'a': 'W/m2/K' is not a unit (at '/K'): a second '/': put the denominator in parentheses (J/(kg.K))",
        ),
        (
            "a display unit of another dimension",
            vec![a().units("W/(m2.K)", "kW/K"), b(), y()],
            "'a': display unit 'kW/K' of 'W/(m2.K)': its dimension is kg.m2.s-3.K-1, not kg.s-3.K-1; valid are any unit of dimension kg.s-3.K-1",
        ),
        (
            "every unit error at once",
            vec![a().unit("N m"), b().units("s", "kg"), y().unit("kg/hr")],
            "3 unit errors:\n  \
             'a': 'N m' is not a unit (at ' m'): a space: a product is written with '.' (N.m), a quotient with '/' (nor one of the model's own, FmuModel::units)\n  \
             'b': display unit 'kg' of 's': its dimension is kg, not s; valid are 'ms', or any unit of dimension s\n  \
             'y': 'kg/hr' is not a unit (at 'hr'): unknown unit symbol 'hr' (nor one of the model's own, FmuModel::units)",
        ),
        (
            "display unit without unit",
            vec![no_unit_display, b(), y()],
            "'a': a display unit needs a unit",
        ),
        (
            "one quantity, two units",
            vec![
                a().unit("m").quantity("Length"),
                b().unit("s").quantity("Length"),
                y(),
            ],
            "quantity 'Length' is used with units",
        ),
        (
            "start outside [min, max]",
            vec![a().range(0.0, 1.0), b(), y()],
            "variable 'a': start 5 outside [min, max]",
        ),
        (
            "min above max",
            vec![a().range(10.0, 1.0), b(), y()],
            "variable 'a': min 10 > max 1",
        ),
        (
            "illegal initial",
            vec![a().initial(Initial::Calculated), b(), y()],
            "variable 'a': initial=calculated is illegal for parameter/tunable",
        ),
        (
            "continuous Integer",
            vec![a(), b(), y(), continuous_integer],
            "variable 'n': an Integer cannot be continuous",
        ),
        (
            "continuous String",
            vec![a(), b(), y(), continuous_string],
            "variable 's': a Boolean or String cannot be continuous",
        ),
        (
            "unstructured name",
            vec![a(), b(), V::real(3, "2y", |m| m.y).output()],
            "variable '2y': not a structured name",
        ),
        (
            "dependency on nothing",
            vec![a(), b(), y().feedthrough(&[99])],
            "99",
        ),
        (
            "dependency on an output",
            vec![a(), b(), y().feedthrough(&[3])],
            "'y'",
        ),
    ]
}

/// (case, the table, expected message fragment of VariableTable::new)
fn table_cases() -> Vec<(&'static str, Vec<V>, &'static str)> {
    vec![
        (
            "duplicate value reference",
            vec![a(), V::real(1, "c", |m| m.b).output()],
            "value reference 1 is used by 'a' and 'c'",
        ),
        (
            "duplicate name",
            vec![a(), V::real(7, "a", |m| m.b).output()],
            "variable name 'a' is used twice",
        ),
        (
            "parameter without setter",
            vec![V::real(1, "a", |m| m.a).tunable()],
            "'a': a parameter must have a setter",
        ),
        (
            "input without setter",
            vec![V::real(2, "b", |m| m.b).input()],
            "'b': an input must have a setter",
        ),
        (
            "output with setter",
            vec![V::real(3, "y", |m| m.y).set_real(|m, x| m.y = x).output()],
            "'y': an output must not have a setter",
        ),
    ]
}

/// Which table `Probe::build_table` returns: an index into [`describe_cases`], or VALID.
static CASE: AtomicUsize = AtomicUsize::new(VALID);
const VALID: usize = usize::MAX;
static SERIAL: Mutex<()> = Mutex::new(());

static INFO: ModelInfo = test_model::info("Probe", "validator probe");

impl FmuModel for Probe {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        let k = CASE.load(Ordering::SeqCst);
        let vars = if k == VALID {
            vec![a().range(0.0, 10.0).unit("m"), b(), y().feedthrough(&[2])]
        } else {
            describe_cases().swap_remove(k).1
        };
        VariableTable::new(vars).expect("the table itself is consistent")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Probe> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Probe {
            a: 5.0,
            b: 0.0,
            y: 0.0,
            n: 0,
            s: String::new(),
        }
    }
    fn initialize(&mut self, _t: f64, _log: &mut Log) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        Ok(StepEnd::Continue)
    }
}

#[test]
fn every_broken_table_is_refused_by_the_table_with_its_message() {
    for (case, vars, expected) in table_cases() {
        match VariableTable::new(vars) {
            Ok(_) => panic!("{case}: accepted"),
            Err(e) => assert!(e.contains(expected), "{case}: '{e}' lacks '{expected}'"),
        }
    }
}

#[test]
fn every_broken_description_is_refused_by_describe_with_its_message() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let n = describe_cases().len();
    for k in 0..n {
        CASE.store(k, Ordering::SeqCst);
        let (case, _, expected) = describe_cases().swap_remove(k);
        match describe::describe::<Probe>() {
            Ok(_) => panic!("{case}: accepted"),
            Err(e) => assert!(e.contains(expected), "{case}: '{e}' lacks '{expected}'"),
        }
    }
}

#[test]
fn the_unbroken_probe_is_accepted() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    CASE.store(VALID, Ordering::SeqCst);
    let md = describe::describe::<Probe>().expect("the valid probe");
    assert_eq!(md.model_variables.variables.len(), 3);
}
