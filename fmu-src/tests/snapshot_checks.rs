//! The glue's checks of restored states and of sets, through the safe instance API the C
//! ABI wraps: each forged field of a snapshot is refused with its message and leaves the
//! instance as it was; a set the model's consistency check refuses changes nothing.
use fmu_src::state::Snapshot;
use fmu_src::{
    describe, DefaultExperiment, FmiState, FmuModel, Instance, Log, ModelError, ModelInfo, Status,
    StepEnd, TableCache, Variable, VariableTable, MAX_NAME_BYTES, MAX_STRING_BYTES,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
struct Tank {
    area: f64,
    limit: f64,
    inflow: f64,
    level: f64,
    label: String,
    /// Internal: seconds simulated, must agree with the instance's clock.
    clock: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Tank",
    model_identifier: "Tank",
    description: "a tank",
    author: "tests",
    version: "1",
    license: "MIT",
    default_experiment: Some(DefaultExperiment {
        start_time: 0.0,
        stop_time: 10.0,
        tolerance: None,
        step_size: 0.1,
    }),
    log_categories: &[],
};

const AREA: u32 = 1;
const LIMIT: u32 = 2;
const INFLOW: u32 = 3;
const LEVEL: u32 = 4;
const LABEL: u32 = 5;

impl FmuModel for Tank {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        type V = Variable<Tank>;
        VariableTable::new(vec![
            V::real(AREA, "area", |m| m.area)
                .set_real(|m, x| m.area = x)
                .tunable()
                .range(1e-6, 100.0),
            V::real(LIMIT, "limit", |m| m.limit)
                .set_real(|m, x| m.limit = x)
                .tunable()
                .min(0.0),
            V::real(INFLOW, "inflow", |m| m.inflow)
                .set_real(|m, x| m.inflow = x)
                .input(),
            V::real(LEVEL, "level", |m| m.level).output(),
            V::string(LABEL, "label", |m| m.label.clone())
                .set_string(|m, s| m.label = s)
                .fixed(),
        ])
        .expect("table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Tank> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Tank {
            area: 2.0,
            limit: 5.0,
            inflow: 0.5,
            level: 0.0,
            label: "tank".into(),
            clock: 0.0,
        }
    }
    fn initialize(&mut self, t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        self.clock = t0;
        self.parameters_changed(&mut Log::default())
    }
    fn do_step(&mut self, _t: f64, h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        self.level += self.inflow / self.area * h;
        self.clock += h;
        Ok(StepEnd::Continue)
    }
    /// A cross-parameter rule the ranges cannot say: the area must stay below the limit.
    fn parameters_changed(&mut self, _log: &mut Log) -> Result<(), ModelError> {
        if self.area > self.limit {
            return Err(ModelError::Invalid(format!(
                "area {} exceeds limit {}",
                self.area, self.limit
            )));
        }
        Ok(())
    }
    fn check_restored(&self, time: Option<f64>) -> Result<(), ModelError> {
        if let Some(t) = time {
            if (self.clock - t).abs() > 1e-9 {
                return Err(ModelError::Invalid(format!(
                    "model clock {} differs from {t}",
                    self.clock
                )));
            }
            self.clone().parameters_changed(&mut Log::default())?;
        }
        Ok(())
    }
}

fn instance() -> Instance<Tank> {
    let md = describe::describe::<Tank>().expect("description");
    let mut i = Instance::<Tank>::new(
        "tank",
        &md.guid,
        true,
        Some("file:///res".into()),
        false,
        Box::new(|_, _, _| {}),
    )
    .expect("instance");
    assert_eq!(i.name(), "tank");
    assert_eq!(i.resource_location(), Some("file:///res"));
    assert_eq!(i.guid(), md.guid);
    assert_eq!(i.setup_experiment(None, 0.25, Some(10.0)), Status::Ok);
    assert_eq!(i.time(), 0.25);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.time(), 0.0);
    assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 0.1, 0.1), Status::Ok);
    }
    assert!((i.time() - 1.0).abs() < 1e-15, "{}", i.time());
    i
}

fn reals(i: &mut Instance<Tank>) -> Vec<u64> {
    let mut v = [0.0; 4];
    assert_eq!(
        i.get_real(&[AREA, LIMIT, INFLOW, LEVEL], &mut v),
        Status::Ok
    );
    v.iter().map(|x| x.to_bits()).collect()
}

type Forge = fn(&mut Snapshot<Tank>);

#[test]
fn every_forged_field_is_refused_with_its_message_and_changes_nothing() {
    let cases: &[(&str, Forge, &str)] = &[
        ("tag", |s| s.tag[0] ^= 1, "another model"),
        (
            "in progress",
            |s| s.state = FmiState::StepInProgress,
            "never has",
        ),
        ("fatal", |s| s.state = FmiState::Fatal, "never has"),
        (
            "instantiated, initialised",
            |s| {
                s.state = FmiState::Instantiated;
                s.init_dirty = false;
            },
            "marked initialised",
        ),
        (
            "stepping, uninitialised",
            |s| s.init_dirty = true,
            "marked uninitialised",
        ),
        (
            "termination",
            |s| s.terminate_requested = true,
            "requested termination",
        ),
        (
            "start NaN",
            |s| s.clock.start = f64::NAN,
            "start time NaN is not finite",
        ),
        (
            "stop before start",
            |s| s.clock.stop = Some(-1.0),
            "stop time -1 is before",
        ),
        (
            "time before start",
            |s| {
                s.clock.time = -1.0;
            },
            "is before start time",
        ),
        (
            "time after stop",
            |s| {
                s.clock.time = 11.0;
            },
            "is after stop time",
        ),
        (
            "compensation",
            |s| s.clock.compensation = 1e-3,
            "summation compensation",
        ),
        (
            "time before initialisation",
            |s| {
                s.state = FmiState::Instantiated;
                s.init_dirty = true;
            },
            "before initialisation",
        ),
        (
            "parameter range",
            |s| s.model.area = -1.0,
            "'area' = -1 is outside",
        ),
        (
            "input NaN",
            |s| s.model.inflow = f64::NAN,
            "'inflow' = NaN is not finite",
        ),
        (
            "output infinite",
            |s| s.model.level = f64::INFINITY,
            "'level' = inf is not finite",
        ),
        (
            "long string",
            |s| s.model.label = "x".repeat(MAX_STRING_BYTES + 1),
            "longer than the 65536 bytes",
        ),
        (
            "model clock",
            |s| s.model.clock = 7.0,
            "model clock 7 differs",
        ),
        (
            "consistency",
            |s| s.model.area = 6.0,
            "area 6 exceeds limit 5",
        ),
    ];
    let mut i = instance();
    let good = i.snapshot();
    assert_eq!(i.check_snapshot(&good), Ok(()), "the unforged snapshot");
    for (case, forge, expected) in cases {
        let mut s = good.clone();
        forge(&mut s);
        let before = reals(&mut i);
        match i.restore(&s) {
            Ok(()) => panic!("{case}: accepted"),
            Err(m) => assert!(m.contains(expected), "{case}: '{m}' lacks '{expected}'"),
        }
        assert_eq!(reals(&mut i), before, "{case}: the instance changed");
        assert_eq!(i.state(), FmiState::StepComplete, "{case}");
        assert_eq!(i.do_step(1.0, 0.1), Status::Ok, "{case}: not usable");
        i.restore(&good).expect("back to the good state");
    }
}

#[test]
fn a_set_the_model_refuses_changes_nothing() {
    let mut i = instance();
    let before = reals(&mut i);
    // in range for the table, refused by parameters_changed (area above the limit)
    assert_eq!(i.set_real(&[AREA, LIMIT], &[6.0, 10.0]), Status::Ok);
    assert_eq!(i.set_real(&[LIMIT], &[5.0]), Status::Error);
    let mut v = [0.0];
    assert_eq!(i.get_real(&[LIMIT], &mut v), Status::Ok);
    assert_eq!(v[0], 10.0, "the refused limit was written");
    // a refused call with two values: neither is written
    assert_eq!(i.set_real(&[AREA, LIMIT], &[7.0, 1.0]), Status::Error);
    assert_eq!(i.get_real(&[AREA], &mut v), Status::Ok);
    assert_eq!(v[0], 6.0);
    assert_ne!(reals(&mut i), before);
}

#[test]
fn strings_and_names_are_bounded() {
    let md = describe::describe::<Tank>().unwrap();
    let long = "n".repeat(MAX_NAME_BYTES + 1);
    let e = Instance::<Tank>::new(&long, &md.guid, true, None, false, Box::new(|_, _, _| {}))
        .err()
        .expect("refused");
    assert!(e.contains("longer than the 4096 bytes"), "{e}");
    let with_location = |len: usize| {
        Instance::<Tank>::new(
            "t",
            &md.guid,
            true,
            Some("r".repeat(len)),
            false,
            Box::new(|_, _, _| {}),
        )
        .map(|_| ())
    };
    assert!(with_location(64 * 1024).is_ok());
    let e = with_location(64 * 1024 + 1).unwrap_err();
    assert!(e.contains("fmuResourceLocation of 65537 bytes"), "{e}");
    let mut i =
        Instance::<Tank>::new("t", &md.guid, true, None, false, Box::new(|_, _, _| {})).unwrap();
    let big = "x".repeat(MAX_STRING_BYTES + 1);
    assert_eq!(i.set_string(&[LABEL], &[big.as_str()]), Status::Error);
    let fits = "x".repeat(MAX_STRING_BYTES);
    assert_eq!(i.set_string(&[LABEL], &[fits.as_str()]), Status::Ok);
}

#[test]
fn a_last_step_that_passes_the_stop_time_within_tolerance_leaves_a_valid_state() {
    let md = describe::describe::<Tank>().unwrap();
    let mut i =
        Instance::<Tank>::new("t", &md.guid, true, None, false, Box::new(|_, _, _| {})).unwrap();
    assert_eq!(i.setup_experiment(None, 0.0, Some(1.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    // one step a little longer than the whole run: accepted by fmi2DoStep's tolerance
    assert_eq!(i.do_step(0.0, 1.0 + 1.0000005e-6), Status::Ok);
    let s = i.snapshot();
    assert_eq!(i.check_snapshot(&s), Ok(()));
}
