//! `fmu_package::reference_results`, the run the packager records inside an FMU (FMI-LS-REF) and
//! as the FMI cross-check's files: the probe's tank level and feed-through output against the
//! recurrence its step is (explicit Euler of level' = u/volume, y = gain·u), recorded in fmpy's
//! order; and the clean errors for experiments that cannot be recorded.
use crate::probe;
use crate::test_model;

use fmu_package::reference_results;
use fmu_src::describe::describe;
use fmu_src::{
    FmuModel, Log, ModelError, ModelInfo, ReferenceExperiment, StepEnd, TableCache, Variable,
    VariableTable,
};
use probe::{Probe, REFERENCE_U0, REFERENCE_U_RATE};
use serde::{Deserialize, Serialize};

fn rows(csv: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut lines = csv.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn the_probe_reference_is_the_recurrence_of_its_step_in_fmpys_order() {
    let md = describe::<Probe>().unwrap();
    let r = reference_results::<Probe>(&md)
        .unwrap()
        .expect("the probe has one");
    let (header, out) = rows(&r.ref_csv);
    assert_eq!(header, ["\"time\"", "\"level\"", "\"y\""]);
    let (in_header, inp) = rows(r.in_csv.as_deref().unwrap());
    assert_eq!(in_header, ["\"time\"", "\"u\""]);
    // 0 s to 2 s in 0.1 s steps: 21 rows each
    assert_eq!((out.len(), inp.len()), (21, 21));
    let m = Probe::new();
    let (mut level, h) = (m.level, 0.1);
    for k in 0..=20 {
        let t = k as f64 * h;
        assert!((out[k][0] - t).abs() < 1e-12 && (inp[k][0] - t).abs() < 1e-12);
        let u = REFERENCE_U0 + REFERENCE_U_RATE * t;
        assert_eq!(inp[k][1], u);
        // y is read after the step into t, before u(t) is set: it carries u of the step before
        let u_before = if k == 0 { u } else { inp[k - 1][1] };
        assert_eq!(out[k][2], m.gain * u_before, "y at t = {t}");
        assert!(
            (out[k][1] - level).abs() <= 1e-12 * level.abs().max(1.0),
            "level at t = {t}"
        );
        level += u / m.volume * h;
    }
    for line in ["StartTime,0", "StopTime,2", "StepSize,0.1", "RelTol,0.0001"] {
        assert!(r.ref_opt.lines().any(|l| l == line), "{}", r.ref_opt);
    }
    assert!(r
        .manifest
        .contains("fmi-ls:fmi-ls-name=\"org.fmi-standard.fmi-ls-ref\""));
    assert!(r
        .manifest
        .contains("source=\"Probe_ref.csv\" role=\"result\""));
    assert!(r.manifest.contains("source=\"Probe_in.csv\""));
}

/// A counter whose reference experiment is chosen by `SPEC` (see `spec`; 5 also fails its
/// fourth step).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Counter<const SPEC: u8> {
    n: f64,
    k: f64,
}

static INFO: ModelInfo = test_model::info("Counter", "counts steps");

fn spec(which: u8) -> Option<ReferenceExperiment> {
    const ELEVEN: [&str; 11] = ["n"; 11];
    match which {
        0 => None,
        1 => Some(ReferenceExperiment::outputs(&ELEVEN)),
        2 => Some(ReferenceExperiment::outputs(&["k"])),
        3 => Some(ReferenceExperiment::outputs(&["nothing"])),
        4 => Some(ReferenceExperiment {
            outputs: &["n"],
            inputs: &["k"],
            input_values: |_| vec![1.0, 2.0],
        }),
        _ => Some(ReferenceExperiment::outputs(&["n"])),
    }
}

impl<const SPEC: u8> FmuModel for Counter<SPEC> {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        VariableTable::new(vec![
            Variable::<Self>::real(1, "n", |m| m.n).output(),
            Variable::<Self>::real(2, "k", |m| m.k)
                .set_real(|m, x| m.k = x)
                .input(),
        ])
        .expect("table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        test_model::leaked_cache()
    }
    fn new() -> Self {
        Counter { n: 0.0, k: 1.0 }
    }
    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        if SPEC == 5 && self.n >= 3.0 {
            return Err(ModelError::Failed("the counter is full".into()));
        }
        self.n += self.k;
        Ok(StepEnd::Continue)
    }
    fn reference_experiment() -> Option<ReferenceExperiment> {
        spec(SPEC)
    }
}

fn error<M: FmuModel>() -> String {
    reference_results::<M>(&describe::<M>().unwrap()).unwrap_err()
}

#[test]
fn experiments_that_cannot_be_recorded_are_packaging_errors() {
    let md = describe::<Counter<0>>().unwrap();
    assert_eq!(reference_results::<Counter<0>>(&md).unwrap(), None);
    let e = error::<Counter<1>>();
    assert!(e.contains("records 1 to 10 outputs, not 11"), "{e}");
    let e = error::<Counter<2>>();
    assert!(e.contains("'k' is not a Real output"), "{e}");
    let e = error::<Counter<3>>();
    assert!(e.contains("'nothing' does not exist"), "{e}");
    let e = error::<Counter<4>>();
    assert!(
        e.contains("input_values gives 2 values for 1 inputs"),
        "{e}"
    );
    let e = error::<Counter<5>>();
    assert!(
        e.contains("failed at the step from t = 0.3") && e.contains("the counter is full"),
        "{e}"
    );
}

#[test]
fn a_counter_without_inputs_has_no_input_file() {
    // the outputs-only form (the robot's): the start values of the inputs hold
    let r = reference_results::<Counter<6>>(&describe::<Counter<6>>().unwrap())
        .unwrap()
        .unwrap();
    assert!(r.in_csv.is_none() && !r.manifest.contains("_in.csv"));
    let (_, out) = rows(&r.ref_csv);
    let n: Vec<f64> = out.iter().map(|r| r[1]).collect();
    assert_eq!(n, (0..=10).map(|k| k as f64).collect::<Vec<_>>());
}
