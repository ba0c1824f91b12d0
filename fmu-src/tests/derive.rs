//! `#[derive(Parameters)]` as docs/exporting.md shows it (the Tank), through the instance API
//! the C ABI wraps: the description it writes, the checks a set goes through, arrays, groups
//! and the `usize` conversion.
use fmu_src::{
    Block, DefaultExperiment, FmuModel, Instance, Log, ModelError, ModelInfo, Parameters, StepEnd,
    TableCache, Variable, VariableTable,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize, Parameters)]
pub struct Tank {
    /// Cross-section
    #[fmu(vr = 1, unit = "m2", min = 1e-6)]
    pub area: f64,
    /// Inflow
    #[fmu(vr = 2, input, unit = "m3/s", display = "L/min")]
    pub inflow: f64,
    /// Level
    #[fmu(vr = 3, output, unit = "m", display = "mm")]
    pub level: f64,
    #[fmu(group, vr = 100, stride = 10, prefix = "valve[{}].")]
    pub valves: [Valve; 2],
    /// Outlet selector
    #[fmu(vr = 5, tunable, min = 1, max = 2)]
    pub outlet: usize,
    /// Gauge positions
    #[fmu(vr = 6, name = "gauge.{xyz}", unit = "m")]
    pub gauge: [f64; 3],
    /// Operator's note
    #[fmu(vr = 9)]
    pub note: String,
    /// Alarm levels (named by default alarm[1], alarm[2])
    #[fmu(vr = 12, unit = "m")]
    pub alarm: [f64; 2],
    #[fmu(skip)]
    pub steps: u64,
}

#[derive(Debug, Clone, Serialize, Deserialize, Parameters)]
pub struct Valve {
    /// Opening
    #[fmu(vr = 0, tunable, min = 0.0, max = 1.0)]
    pub opening: f64,
    /// Stuck
    #[fmu(vr = 1)]
    pub stuck: bool,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Tank",
    model_identifier: "Tank",
    description: "A tank filling up",
    author: "you",
    version: "1.0",
    license: "MIT",
    default_experiment: Some(DefaultExperiment {
        start_time: 0.0,
        stop_time: 10.0,
        tolerance: None,
        step_size: 0.1,
    }),
    log_categories: &[],
};

impl FmuModel for Tank {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        let mut v = Tank::variables(&Block::new("", 0, |m| m, |m| m));
        v.push(
            Variable::real(4, "volume", |m: &Tank| m.area * m.level)
                .output()
                .unit("m3")
                .describe("Stored volume"),
        );
        VariableTable::new(v).expect("a consistent table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Tank> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Tank {
            area: 2.0,
            inflow: 0.001,
            level: 0.0,
            valves: [
                Valve {
                    opening: 0.5,
                    stuck: false,
                },
                Valve {
                    opening: 1.0,
                    stuck: true,
                },
            ],
            outlet: 1,
            gauge: [0.1, 0.2, 0.3],
            note: "none".into(),
            alarm: [0.8, 0.9],
            steps: 0,
        }
    }
    fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
        self.level += self.inflow / self.area * h;
        self.steps += 1;
        Ok(StepEnd::Continue)
    }
}

#[test]
fn the_derived_table_is_what_the_attributes_say() {
    let md = fmu_src::describe::describe::<Tank>().unwrap();
    let xml = md.to_xml().unwrap();
    let names: Vec<(u32, &str)> = md
        .model_variables
        .variables
        .iter()
        .map(|v| (v.value_reference, v.name.as_str()))
        .collect();
    assert_eq!(
        names,
        [
            (1, "area"),
            (2, "inflow"),
            (3, "level"),
            (100, "valve[1].opening"),
            (101, "valve[1].stuck"),
            (110, "valve[2].opening"),
            (111, "valve[2].stuck"),
            (5, "outlet"),
            (6, "gauge.x"),
            (7, "gauge.y"),
            (8, "gauge.z"),
            (9, "note"),
            (12, "alarm[1]"),
            (13, "alarm[2]"),
            (4, "volume"),
        ]
    );
    for needle in [
        r#"name="area" valueReference="1" description="Cross-section" causality="parameter" variability="fixed""#,
        r#"name="inflow" valueReference="2" description="Inflow" causality="input""#,
        r#"name="level" valueReference="3" description="Level" causality="output""#,
        r#"<Real unit="m3/s" displayUnit="L/min""#,
        r#"name="valve[2].opening" valueReference="110" description="Opening" causality="parameter" variability="tunable""#,
        r#"<Real min="0" max="1" start="1"/>"#,
        r#"name="outlet" valueReference="5" description="Outlet selector" causality="parameter" variability="tunable""#,
        r#"<Integer min="1" max="2" start="1"/>"#,
        r#"<String start="none"/>"#,
        r#"name="gauge.z" valueReference="8""#,
    ] {
        assert!(xml.contains(needle), "{needle} not in\n{xml}");
    }
}

#[test]
fn derived_variables_are_set_and_checked_like_any_other() {
    let md = fmu_src::describe::describe::<Tank>().unwrap();
    let mut i =
        Instance::<Tank>::new("tank", &md.guid, true, None, false, Box::new(|_, _, _| {})).unwrap();
    assert_eq!(i.set_real(&[110, 7], &[0.25, 0.9]), fmu_src::Status::Ok);
    assert_eq!(i.set_integer(&[5], &[2]), fmu_src::Status::Ok);
    assert_eq!(i.set_integer(&[5], &[3]), fmu_src::Status::Error); // above max
    assert_eq!(i.set_integer(&[5], &[-1]), fmu_src::Status::Error); // never reaches the usize
    assert_eq!(i.set_boolean(&[101], &[true]), fmu_src::Status::Ok);
    assert_eq!(i.set_string(&[9], &["checked"]), fmu_src::Status::Ok);
    assert_eq!(i.set_real(&[3], &[1.0]), fmu_src::Status::Error); // an output
    assert_eq!(i.setup_experiment(None, 0.0, None), fmu_src::Status::Ok);
    assert_eq!(i.enter_initialization_mode(), fmu_src::Status::Ok);
    assert_eq!(i.exit_initialization_mode(), fmu_src::Status::Ok);
    for k in 0..10 {
        assert_eq!(i.do_step(k as f64 * 0.1, 0.1), fmu_src::Status::Ok);
    }
    let mut x = [0.0; 4];
    assert_eq!(i.get_real(&[110, 7, 3, 4], &mut x), fmu_src::Status::Ok);
    assert_eq!(&x[..2], &[0.25, 0.9]);
    assert!(
        (x[2] - 0.0005).abs() < 1e-15 && (x[3] - 0.001).abs() < 1e-15,
        "{x:?}"
    );
    let mut n = [0];
    assert_eq!(i.get_integer(&[5], &mut n), fmu_src::Status::Ok);
    assert_eq!(n, [2]);
    let mut b = [false];
    assert_eq!(i.get_boolean(&[101], &mut b), fmu_src::Status::Ok);
    assert_eq!(b, [true]);
    // tunable after initialisation, fixed not
    assert_eq!(i.set_real(&[100], &[0.75]), fmu_src::Status::Ok);
    assert_eq!(i.set_real(&[1], &[3.0]), fmu_src::Status::Error);
}
