//! `Probe`: a small model that uses every part of the glue — all four variable types,
//! every causality the glue offers, fixed and tunable parameters, ranges, a feed-through
//! output with a directional derivative, a log category, a warning, a cross-parameter
//! rule, and steps that are discarded, fail, fail fatally, panic or end the run. Built as a real FMU by `examples/probe_fmu.rs` and checked
//! through the C ABI by `tests/probe_fmu.rs`.
use fmu_src::model_description::Initial;
use fmu_src::{
    DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, StepEnd, TableCache, Variable,
    VariableTable,
};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Probe {
    pub gain: f64,
    pub volume: f64,
    pub u: f64,
    pub level: f64,
    pub steps: i32,
    pub mode: i32,
    pub enabled: bool,
    pub label: String,
    pub warned: bool,
    pub t_oil: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Probe",
    model_identifier: "Probe",
    description: "a test model that exercises the whole glue",
    author: "fmu-src tests",
    version: "1.0",
    license: "MIT",
    default_experiment: Some(DefaultExperiment {
        start_time: 0.0,
        stop_time: 2.0,
        tolerance: None,
        step_size: 0.1,
    }),
    log_categories: &[("logProbe", "one line per step")],
};

/// The inflow of the reference experiment: u(t) = REFERENCE_U0 + REFERENCE_U_RATE·t.
pub const REFERENCE_U0: f64 = 0.5;
pub const REFERENCE_U_RATE: f64 = 0.25;

pub const GAIN: u32 = 1;
pub const VOLUME: u32 = 2;
pub const U: u32 = 3;
pub const LEVEL: u32 = 4;
pub const Y: u32 = 5;
pub const STEPS: u32 = 6;
pub const MODE: u32 = 7;
pub const ENABLED: u32 = 8;
pub const OVER: u32 = 9;
pub const LABEL: u32 = 10;
pub const RATE: u32 = 11;
pub const VERSION: u32 = 12;
pub const T_OIL: u32 = 13;
pub const DEPTH: u32 = 14;
/// Level above which `over` is true (m).
pub const OVER_LEVEL: f64 = 1.0;
/// `gain` may be at most this times `volume` (1/m³).
pub const MAX_GAIN_PER_VOLUME: f64 = 20.0;
/// A step with |u| above this is discarded (mode 1), fails (3), fails fatally (4) or
/// panics (5); the level is updated before, so a failed step must be rolled back.
pub const DISCARD_ABOVE: f64 = 50.0;
/// In mode 2, the model asks to terminate once this much time has passed (s).
pub const TERMINATE_AFTER: f64 = 1.0;

impl FmuModel for Probe {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn build_table() -> VariableTable<Self> {
        // a table that panics while building, as one shipped with a stale description can
        if std::env::var_os("PROBE_PANIC_TABLE").is_some() {
            panic!("the Probe table is broken on purpose");
        }
        type V = Variable<Probe>;
        VariableTable::new(vec![
            V::real(GAIN, "gain", |m| m.gain)
                .set_real(|m, x| m.gain = x)
                .tunable()
                .range(0.0, 10.0)
                .describe("output gain: y = gain·u (<1 damps & >1 amplifies)"),
            V::real(VOLUME, "volume", |m| m.volume)
                .set_real(|m, x| m.volume = x)
                .fixed()
                .unit("m3")
                .min(1e-3),
            V::real(U, "u", |m| m.u)
                .set_real(|m, x| m.u = x)
                .input()
                .unit("m3/s")
                .range(-100.0, 100.0),
            V::real(LEVEL, "level", |m| m.level)
                .output()
                .units("m", "mm")
                .quantity("Length"),
            V::real(Y, "y", |m| m.gain * m.u).output().feedthrough(&[U]),
            V::integer(STEPS, "steps", |m| m.steps).output(),
            V::integer(MODE, "mode", |m| m.mode)
                .set_integer(|m, x| m.mode = x)
                .fixed()
                .range(0.0, 5.0)
                .describe("what a step with |u| above 50 does: 0 nothing, 1 discard, 3 fail, 4 fail fatally, 5 panic; 2 ends the run at 1 s"),
            V::boolean(ENABLED, "enabled", |m| m.enabled)
                .set_boolean(|m, x| m.enabled = x)
                .input(),
            V::boolean(OVER, "over", |m| m.level > OVER_LEVEL).output(),
            V::real(RATE, "rate", |m| m.u / m.volume).local(),
            // NaN while the level is negative: a step that drains the tank below zero
            // must be refused by the glue's check of outputs
            V::real(DEPTH, "depth", |m| m.level.sqrt()).output(),
            V::real(VERSION, "version", |_| 1.0)
                .output()
                .initial(Initial::Exact),
            V::real(T_OIL, "t_oil", |m| m.t_oil)
                .set_real(|m, x| m.t_oil = x)
                .fixed()
                .units("K", "degC")
                .range(250.0, 400.0),
            V::string(LABEL, "label", |m| m.label.clone())
                .set_string(|m, s| m.label = s)
                .fixed(),
        ])
        .expect("the Probe table")
    }
    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<Probe> = TableCache::new();
        &C
    }
    fn new() -> Self {
        Probe {
            gain: 2.0,
            volume: 0.5,
            u: 0.25,
            level: 0.0,
            steps: 0,
            mode: 0,
            enabled: true,
            label: "probe".into(),
            warned: false,
            t_oil: 313.15,
        }
    }
    /// The label can make initialisation fail ("fail") or be discarded ("discard").
    fn initialize(&mut self, _t0: f64, log: &mut Log) -> Result<(), ModelError> {
        self.level = 0.0;
        self.steps = 0;
        match self.label.as_str() {
            "fail" => return Err(ModelError::Failed("label 'fail'".into())),
            "discard" => return Err(ModelError::Discard("label 'discard'".into())),
            _ => {}
        }
        self.parameters_changed(log)
    }
    /// A rule between two parameters that no range can say.
    fn parameters_changed(&mut self, log: &mut Log) -> Result<(), ModelError> {
        if self.gain > MAX_GAIN_PER_VOLUME * self.volume {
            return Err(ModelError::Invalid(format!(
                "gain {} is above {MAX_GAIN_PER_VOLUME}·volume = {}",
                self.gain,
                MAX_GAIN_PER_VOLUME * self.volume
            )));
        }
        log.info("logProbe", "parameters accepted");
        Ok(())
    }
    fn reference_experiment() -> Option<fmu_src::ReferenceExperiment> {
        Some(fmu_src::ReferenceExperiment {
            outputs: &["level", "y"],
            inputs: &["u"],
            input_values: |t| vec![REFERENCE_U0 + REFERENCE_U_RATE * t],
        })
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Log) -> Result<StepEnd, ModelError> {
        if self.enabled {
            self.level += self.u / self.volume * h;
        }
        if self.u.abs() > DISCARD_ABOVE {
            let why = format!("|u| = {} is above {DISCARD_ABOVE}", self.u.abs());
            match self.mode {
                1 => return Err(ModelError::Discard(why)),
                3 => return Err(ModelError::Failed(why)),
                4 => return Err(ModelError::Fatal(why)),
                5 => panic!("the probe panics: {why}"),
                _ => {}
            }
        }
        if self.level > OVER_LEVEL && !self.warned {
            self.warned = true;
            log.warn(format!("level {} is above {OVER_LEVEL} m", self.level));
        }
        self.steps += 1;
        if log.wants("logProbe") {
            log.info("logProbe", format!("t = {}: level {}", t + h, self.level));
        }
        if self.mode == 2 && t + h >= TERMINATE_AFTER {
            return Ok(StepEnd::Terminate(format!("done after {} s", t + h)));
        }
        Ok(StepEnd::Continue)
    }
    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = true;
    fn directional_derivative(&self, unknown: u32, known: u32) -> Option<f64> {
        match (unknown, known) {
            (Y, U) => Some(self.gain),
            _ => None,
        }
    }
}
