//! What a model implements to become an FMU, and the errors it reports.
//!
//! The model owns physics only: it never sees the FMI state machine, pointers or the
//! host's logger. Its whole state is the value of the type (`Clone` + serde), which is
//! what FMU state save/restore and serialisation store.
use crate::variables::{Access, TableCache, TableHandle, VariableTable};
use serde::{de::DeserializeOwned, Serialize};
use std::fmt;

/// FMI status codes, in order of severity.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(i32)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
    Pending = 5,
}

impl Status {
    /// The status a C status code stands for (an unknown code is Fatal).
    pub fn from_c(s: i32) -> Status {
        match s {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            5 => Status::Pending,
            _ => Status::Fatal,
        }
    }

    /// The standard log category a message of this status belongs to.
    pub fn category(self) -> &'static str {
        match self {
            Status::Ok | Status::Pending => "logEvents",
            Status::Warning => "logStatusWarning",
            Status::Discard => "logStatusDiscard",
            Status::Error => "logStatusError",
            Status::Fatal => "logStatusFatal",
        }
    }
}

/// Fixed facts about a model that go into its description.
#[derive(Debug, Clone)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// Also the name of the shared library inside the FMU.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub license: &'static str,
    pub default_experiment: Option<DefaultExperiment>,
    /// Log categories beyond the standard ones, (name, description).
    pub log_categories: &'static [(&'static str, &'static str)],
}

#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub tolerance: Option<f64>,
    pub step_size: f64,
}

/// A model failure; carries the data that explains it.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A value that must be finite was not.
    NonFinite { name: String, value: f64 },
    /// A value outside its admissible range.
    OutOfRange {
        name: String,
        value: f64,
        min: f64,
        max: f64,
    },
    /// The step cannot be taken as asked; the host may retry smaller or stop.
    Discard(String),
    /// The request is wrong (a bad input or parameter); the call had no effect and the
    /// instance keeps its state, so the host can correct the value and call again.
    Invalid(String),
    /// The model failed while computing; the step is rolled back and the instance is in
    /// the FMI error state (fmi2SetFMUstate, fmi2Reset or fmi2FreeInstance go on).
    Failed(String),
    /// The model cannot continue.
    Fatal(String),
}

impl ModelError {
    /// The FMI status this error is reported with.
    pub fn status(&self) -> Status {
        match self {
            ModelError::Discard(_) => Status::Discard,
            ModelError::Fatal(_) => Status::Fatal,
            _ => Status::Error,
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::NonFinite { name, value } => write!(f, "{name} = {value} is not finite"),
            ModelError::OutOfRange {
                name,
                value,
                min,
                max,
            } => {
                write!(f, "{name} = {value} is outside [{min}, {max}]")
            }
            ModelError::Discard(m)
            | ModelError::Invalid(m)
            | ModelError::Failed(m)
            | ModelError::Fatal(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for ModelError {}

/// Messages a model call wants logged; the glue forwards them to the host.
#[derive(Debug, Default)]
pub struct Log {
    pub records: Vec<(Status, &'static str, String)>,
    /// The debug categories the host has switched on (filled by the glue).
    pub enabled: Vec<&'static str>,
}

impl Log {
    /// Whether an informational message in `category` would reach the host, so a model
    /// can skip formatting messages nobody reads.
    pub fn wants(&self, category: &str) -> bool {
        self.enabled
            .iter()
            .any(|c| *c == category || *c == "logAll")
    }
    /// An informational message in `category` (shown when the host enables it).
    pub fn info(&mut self, category: &'static str, msg: impl Into<String>) {
        self.records.push((Status::Ok, category, msg.into()));
    }
    /// A warning (always shown).
    pub fn warn(&mut self, msg: impl Into<String>) {
        self.records
            .push((Status::Warning, "logStatusWarning", msg.into()));
    }
}

/// How a step ended when it did not fail.
#[derive(Debug, Clone, PartialEq)]
pub enum StepEnd {
    Continue,
    /// The model has reached its end (reported as Discard + fmi2Terminated = true).
    Terminate(String),
}

/// How an FMI 3.0 Co-Simulation step that may return early ended (see
/// [`FmuModel::do_step_early`]).
#[derive(Debug, Clone, PartialEq)]
pub struct EarlyStep {
    pub end: StepEnd,
    /// The time the step stopped at, before `t + h`, because of an event there; `None`: the
    /// step reached `t + h`.
    pub stopped_at: Option<f64>,
}

/// What one event iteration (fmi2NewDiscreteStates) of a Model Exchange instance found.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EventUpdate {
    /// Another iteration is needed before the discrete states are consistent.
    pub new_discrete_states_needed: bool,
    /// The model has reached its end.
    pub terminate_simulation: bool,
    /// The continuous states jumped (the host re-reads them and restarts its integrator).
    pub values_of_continuous_states_changed: bool,
    pub nominals_of_continuous_states_changed: bool,
    /// The next time event (a change of the model's equations at a known instant).
    pub next_event_time: Option<f64>,
}

/// A model that the glue can export as FMI 2.0 and FMI 3.0 Co-Simulation FMUs, and also as Model
/// Exchange when it provides its continuous-time form (see [`FmuModel::MODEL_EXCHANGE`]).
pub trait FmuModel: Clone + Send + Serialize + DeserializeOwned + 'static {
    fn info() -> &'static ModelInfo;

    /// Builds the variable table (called when the first instance needs it).
    fn build_table() -> VariableTable<Self>;

    /// Where the live instances share the table (a `static` of the model's).
    fn table_cache() -> &'static TableCache<Self>;

    /// A fresh instance holding the start values.
    fn new() -> Self;

    /// Computes everything that follows from parameters and inputs at `start_time`
    /// (called in initialisation mode before a value is read, and on exit).
    fn initialize(&mut self, start_time: f64, log: &mut Log) -> Result<(), ModelError>;

    /// Advances the model from `t` to exactly `t + h`.
    fn do_step(&mut self, t: f64, h: f64, log: &mut Log) -> Result<StepEnd, ModelError>;

    /// The experiment the host announced with fmi2SetupExperiment: its tolerance
    /// (`None` when `toleranceDefined` is false), start and stop time. Called after the
    /// glue has checked the values; a model with error control uses the tolerance.
    fn setup_experiment(&mut self, _tolerance: Option<f64>, _start: f64, _stop: Option<f64>) {}

    /// Called after a tunable parameter changed between steps, on a copy of the model: an
    /// `Err` refuses the set and the instance keeps its model as it was. The default
    /// [`FmuModel::check_restored`] also runs it on a copy of a restored state.
    fn parameters_changed(&mut self, _log: &mut Log) -> Result<(), ModelError> {
        Ok(())
    }

    /// Checks a model restored from an FMU state (fmi2SetFMUstate, and fmi2DeSerializeFMUstate,
    /// whose bytes anyone can forge) before it replaces the instance's model. The glue has
    /// already checked every variable as a set would; this checks what the table does not
    /// show: internal states finite, derived data (gains, caches) consistent with the
    /// parameters, the model's own clock agreeing with `time` (the instance's time once
    /// initialised, `None` before). The default runs [`FmuModel::parameters_changed`] on a
    /// copy once initialised; a model that overrides this makes its own consistency check.
    fn check_restored(&self, time: Option<f64>) -> Result<(), ModelError> {
        if time.is_some() {
            self.clone().parameters_changed(&mut Log::default())?;
        }
        Ok(())
    }

    /// What the glue keeps before each step so that a failed step leaves the model as
    /// it was ([`FmuModel::undo_step`] gets it back). By default, a clone of the whole
    /// model. A model whose clone is costly (heap data in its parameters) and whose
    /// `do_step` changes only part of it can keep just that part; it then overrides both
    /// methods together.
    fn step_checkpoint(&self) -> Box<dyn std::any::Any> {
        Box::new(self.clone())
    }

    /// Puts back what [`FmuModel::step_checkpoint`] kept, after a failed step. A
    /// checkpoint of another type (one method overridden without the other) panics, which
    /// the glue reports as fmi2Fatal rather than stepping on from a half-failed step.
    fn undo_step(&mut self, checkpoint: Box<dyn std::any::Any>) {
        let before = checkpoint
            .downcast::<Self>()
            .expect("step_checkpoint and undo_step must be overridden together");
        *self = *before;
    }

    /// The model's own units, for names that are no unit expression (`furlong`; crate
    /// `fmu-units` reads expressions such as `J/(kg.K)` without this): name, SI base-unit
    /// exponents with factor and offset, display units. A name the catalogue also has is
    /// taken from here. A variable naming a unit that is neither an own unit, in the
    /// catalogue, nor an expression the grammar reads is a packaging error.
    fn units() -> &'static [model_description::units::UnitDef] {
        &[]
    }

    /// Whether [`FmuModel::directional_derivative`] is implemented (the
    /// `providesDirectionalDerivative` flag follows it).
    const PROVIDES_DIRECTIONAL_DERIVATIVE: bool = false;

    /// ∂unknown/∂known at the current state, for an output `unknown` and an input or
    /// parameter `known` that it depends on directly (its `feedthrough` list). Pairs
    /// outside that list are structural zeros and never asked for.
    fn directional_derivative(&self, _unknown: u32, _known: u32) -> Option<f64> {
        None
    }

    /// FMI 3.0 Co-Simulation: [`FmuModel::do_step_early`] may stop a step at an event inside
    /// it (`mightReturnEarlyFromDoStep`).
    const RETURNS_EARLY_AT_EVENTS: bool = false;

    /// Advances from `t` towards `t + h` and may stop before `t + h` at an event, with the
    /// model consistent at the time it stopped at. Called instead of [`FmuModel::do_step`]
    /// when the FMI 3.0 host allows early return. `event_mode`: the host handles events in
    /// Event Mode, so the model stops *before* the event's discrete change (the left limit:
    /// [`FmuModel::event_pending`] is then true) and makes it in [`FmuModel::event_update`];
    /// otherwise it makes the change itself and stops just after it. The default never stops
    /// early.
    fn do_step_early(
        &mut self,
        t: f64,
        h: f64,
        _event_mode: bool,
        log: &mut Log,
    ) -> Result<EarlyStep, ModelError> {
        self.do_step(t, h, log).map(|end| EarlyStep {
            end,
            stopped_at: None,
        })
    }

    /// An event found by [`FmuModel::do_step_early`] waits for [`FmuModel::event_update`]
    /// (the glue refuses another step until the host has handled it in Event Mode).
    fn event_pending(&self) -> bool {
        false
    }

    /// FMI 3.0 Co-Simulation: the model calls the host back at its internal steps inside a
    /// communication step (`providesIntermediateUpdate`, `canReturnEarlyAfterIntermediateUpdate`):
    /// the glue advances it from one [`FmuModel::next_intermediate_point`] to the next, and
    /// between them the host may read and set the [`FmuModel::is_intermediate`] variables and
    /// ask the step to end early.
    const PROVIDES_INTERMEDIATE_UPDATE: bool = false;

    /// The end of the model's next internal step from `t`, in `(t, t_end]` (the glue clamps
    /// it there): where the host is called back. The default, `t_end`, never stops inside.
    fn next_intermediate_point(&self, _t: f64, t_end: f64) -> f64 {
        t_end
    }

    /// Whether the host may read (an output) or set (an input) variable `v` in Intermediate
    /// Update Mode (`intermediateUpdate="true"`). By default, with
    /// [`FmuModel::PROVIDES_INTERMEDIATE_UPDATE`], every continuous Real input and output.
    fn is_intermediate(v: &crate::Variable<Self>) -> bool {
        use model_description::{Causality, Variability};
        Self::PROVIDES_INTERMEDIATE_UPDATE
            && v.base_type() == crate::variables::BaseType::Real
            && v.variability == Variability::Continuous
            && matches!(v.causality, Causality::Input | Causality::Output)
    }

    /// Co-Simulation: the model interpolates Real inputs over a step from their first time
    /// derivatives, u(t) = u(t_c) + u̇·(t − t_c) (`canInterpolateInputs`; the glue then
    /// answers fmi2SetRealInputDerivatives of order 1).
    const INTERPOLATES_INPUTS: bool = false;

    /// Why the first derivative `value` of input `vr` cannot be taken (`None`: it can). The
    /// glue asks for every element of a call before it sets any, so a refusal changes nothing.
    fn input_derivative_refused(&self, _vr: u32, _value: f64) -> Option<String> {
        Some("this model holds its inputs over a step".into())
    }

    /// Takes the first derivative of input `vr` for the steps to come (checked by
    /// [`FmuModel::input_derivative_refused`] first).
    fn set_input_derivative(&mut self, _vr: u32, _value: f64) {}

    /// Co-Simulation: the highest order [`FmuModel::output_derivative`] answers
    /// (`maxOutputDerivativeOrder`; 0: none).
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 0;

    /// The first time derivative of Real output `vr` at the current communication point, or
    /// why this output has none.
    fn output_derivative(&self, _vr: u32) -> Result<f64, String> {
        Err("this model computes no output derivatives".into())
    }

    /// A cheaper equivalent of the check the glue makes after initialisation and after every
    /// step, that each Real output, local and calculated parameter is finite (it calls every
    /// getter). `Some(true)` promises they all are, and the glue skips its walk; `Some(false)`
    /// or `None` (the default) makes the glue look at each one and name the first that is not.
    /// Only for models whose outputs are read from a few fields: a promise that misses one
    /// lets a NaN reach the host, so test it against the walk (LeachateRobot does).
    fn computed_reals_finite(&self) -> Option<bool> {
        None
    }

    /// Whether the model has a continuous-time form for Model Exchange: its table
    /// declares the continuous states and their derivatives ([`Variable::derivative_of`],
    /// in state-vector order; none is fine for a model of events only) and it implements
    /// the methods below. The same binary then serves Co-Simulation (the model's own
    /// integrator, [`FmuModel::do_step`]) and Model Exchange (the host's).
    ///
    /// [`Variable::derivative_of`]: crate::Variable::derivative_of
    const MODEL_EXCHANGE: bool = false;

    /// The number of event indicators (state events: a sign change of one makes the
    /// host locate the instant and enter event mode there).
    const EVENT_INDICATORS: usize = 0;

    /// The value references of the event indicators, as variables of the table (FMI 3.0
    /// lists them as `<EventIndicator>`s of the ModelStructure): [`FmuModel::EVENT_INDICATORS`]
    /// of them, in the order of [`FmuModel::event_indicators`].
    fn event_indicator_vrs() -> &'static [u32] {
        &[]
    }

    /// Whether [`FmuModel::state_jacobian`] is implemented (Model Exchange's
    /// `providesDirectionalDerivative` follows it).
    const PROVIDES_STATE_JACOBIAN: bool = false;

    /// The continuous states, in the order of the table's derivatives. By default read
    /// through the table (each state's getter): a model declared with `#[fmu(state)]` and
    /// `#[fmu(derivative_of = …)]` needs none of these four methods.
    fn continuous_states(&self, x: &mut [f64]) {
        let table = TableHandle::acquire(Self::table_cache(), Self::build_table);
        for ((s, _), x) in table.states().zip(x) {
            if let Access::Real(get, _) = &s.access {
                *x = get(self);
            }
        }
    }

    /// The host set a new time (fmi2SetTime): a model that keeps its own clock follows
    /// it here, so that an FMU state saved before the next evaluation is consistent.
    fn set_time(&mut self, _t: f64) {}

    /// Replaces the continuous states (the glue has checked that they are finite). By
    /// default through the table: each state's setter.
    fn set_continuous_states(&mut self, x: &[f64]) {
        let table = TableHandle::acquire(Self::table_cache(), Self::build_table);
        for ((s, _), x) in table.states().zip(x) {
            if let Access::Real(_, Some(set)) = &s.access {
                set(self, *x);
            }
        }
    }

    /// Nominal magnitudes of the states, for the host's error control: by default each
    /// state's `nominal` in the table, else 1.
    fn nominals_of_continuous_states(&self, x: &mut [f64]) {
        let table = TableHandle::acquire(Self::table_cache(), Self::build_table);
        x.fill(1.0);
        for ((s, _), x) in table.states().zip(x) {
            *x = s.nominal.unwrap_or(1.0);
        }
    }

    /// Brings outputs, derivatives and event indicators up to date at time `t` with the
    /// current states, inputs and parameters. The glue calls it before the first value
    /// is read after any of them changed; an `Err` puts the instance in the error state.
    fn evaluate(&mut self, _t: f64, _log: &mut Log) -> Result<(), ModelError> {
        Err(ModelError::Fatal(
            "this model has no continuous-time form".into(),
        ))
    }

    /// The state derivatives at the last [`FmuModel::evaluate`]; by default read through
    /// the table (each derivative's getter).
    fn derivatives(&self, dx: &mut [f64]) {
        let table = TableHandle::acquire(Self::table_cache(), Self::build_table);
        for ((_, d), dx) in table.states().zip(dx) {
            if let Access::Real(get, _) = &d.access {
                *dx = get(self);
            }
        }
    }

    /// The event indicators at the last [`FmuModel::evaluate`].
    fn event_indicators(&self, _z: &mut [f64]) {}

    /// ∂der(x)/∂x at the last [`FmuModel::evaluate`], row-major (row i: derivative i).
    fn state_jacobian(&self) -> Option<Vec<f64>> {
        None
    }

    /// The host accepted an integration step ending at `t` (evaluated there): running
    /// maxima, warnings, held values. `StepEnd::Terminate` asks the host to stop.
    fn completed_integrator_step(
        &mut self,
        _t: f64,
        _log: &mut Log,
    ) -> Result<StepEnd, ModelError> {
        Ok(StepEnd::Continue)
    }

    /// One event iteration at time `t` (evaluated there): update the discrete states,
    /// say whether the continuous ones jumped and when the next time event is.
    fn event_update(&mut self, _t: f64, _log: &mut Log) -> Result<EventUpdate, ModelError> {
        Ok(EventUpdate::default())
    }

    /// Extra HTML for `documentation/index.html` (equations, usage).
    fn documentation() -> String {
        String::new()
    }

    /// The experiment whose results the packager records inside the FMU
    /// (`extra/org.fmi-standard.fmi-ls-ref/`, FMI-LS-REF) and as the FMI cross-check's
    /// `_ref.csv`: the default experiment from the start values, with these outputs recorded
    /// at every communication point and these inputs set before each step. None: no
    /// reference results.
    fn reference_experiment() -> Option<ReferenceExperiment> {
        None
    }
}

/// See [`FmuModel::reference_experiment`].
#[derive(Debug, Clone, Copy)]
pub struct ReferenceExperiment {
    /// Real outputs to record, 1 to 10 of them, by name.
    pub outputs: &'static [&'static str],
    /// Real inputs set at every communication point, by name (none: the start values hold).
    pub inputs: &'static [&'static str],
    /// The values of `inputs` at time t (communication points only; hosts replaying the
    /// `_in.csv` interpolate linearly between them).
    pub input_values: fn(f64) -> Vec<f64>,
}

impl ReferenceExperiment {
    /// Outputs only: the start values of the inputs hold.
    pub const fn outputs(outputs: &'static [&'static str]) -> Self {
        fn none(_: f64) -> Vec<f64> {
            Vec::new()
        }
        ReferenceExperiment {
            outputs,
            inputs: &[],
            input_values: none,
        }
    }
}
