//! One FMU instance: the version-neutral core around a model. FMI 2.0 and FMI 3.0,
//! Co-Simulation and Model Exchange, share it; each standard has its table of allowed states.
//!
//! Everything here is safe Rust; [`crate::ffi`] turns C pointers into the slices and
//! strings these methods take. Every method checks that it is allowed in the current
//! state, validates its arguments completely before changing anything (a refused call
//! loses nothing), and reports through the instance's logger.
use crate::describe::guid_with;
use crate::error::{Func, GlueError};
use crate::model::{EarlyStep, EventUpdate, FmuModel, Log, ModelError, Status, StepEnd};
use crate::state::{self, Snapshot};
use crate::variables::{Access, BaseType, Deps, TableHandle, Variable, VariableTable};
use model_description::{Causality, Variability};

/// The life-cycle states of an instance, as bits so that a function's allowed set is a
/// mask: Co-Simulation's (FMI 2.0 §4.2.4) and Model Exchange's (§3.2.3). The names are
/// FMI 2.0's; FMI 3.0's states map onto the same set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[repr(u16)]
pub enum FmiState {
    Instantiated = 1,
    InitializationMode = 2,
    StepComplete = 4,
    StepInProgress = 8,
    StepFailed = 16,
    StepCanceled = 32,
    Terminated = 64,
    Error = 128,
    Fatal = 256,
    EventMode = 512,
    ContinuousTimeMode = 1024,
}

/// Which standard's C API an instance serves: the core is the same, the names in its
/// messages and the table of allowed states are the standard's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

/// Which interface an instance was instantiated for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Interface {
    CoSimulation,
    ModelExchange,
}

impl Interface {
    pub fn name(self) -> &'static str {
        match self {
            Interface::CoSimulation => "Co-Simulation",
            Interface::ModelExchange => "Model Exchange",
        }
    }
}

pub mod mask {
    use super::FmiState as S;
    pub const NONE: u16 = 0;
    pub const ANY: u16 = 0x7ff;
    pub const NOT_FATAL: u16 = ANY & !(S::Fatal as u16);
    pub const INSTANTIATED: u16 = S::Instantiated as u16;
    pub const INIT: u16 = S::InitializationMode as u16;
    pub const STEP_COMPLETE: u16 = S::StepComplete as u16;
    pub const STEP_IN_PROGRESS: u16 = S::StepInProgress as u16;
    pub const AFTER_STEP: u16 = S::StepComplete as u16
        | S::StepFailed as u16
        | S::StepCanceled as u16
        | S::Terminated as u16
        | S::Error as u16;
    pub const GET: u16 = INIT | AFTER_STEP;
    pub const SET: u16 = INSTANTIATED | INIT | STEP_COMPLETE;
    pub const STATE: u16 = INSTANTIATED | GET;
    pub const TERMINATE: u16 =
        S::StepComplete as u16 | S::StepFailed as u16 | S::StepCanceled as u16 | S::Error as u16;
    pub const STATUS: u16 = S::StepComplete as u16
        | S::StepInProgress as u16
        | S::StepFailed as u16
        | S::Terminated as u16;
    pub const OUTPUT_DERIVATIVES: u16 = AFTER_STEP;
    // Model Exchange
    pub const EVENT: u16 = S::EventMode as u16;
    pub const CONTINUOUS: u16 = S::ContinuousTimeMode as u16;
    pub const EVENT_OR_CONTINUOUS: u16 = EVENT | CONTINUOUS;
    pub const ME_AFTER_INIT: u16 = EVENT | CONTINUOUS | S::Terminated as u16 | S::Error as u16;
    pub const ME_GET: u16 = INIT | ME_AFTER_INIT;
    pub const ME_SET_REAL: u16 = INSTANTIATED | INIT | EVENT | CONTINUOUS;
    pub const ME_SET: u16 = INSTANTIATED | INIT | EVENT;
    pub const ME_STATE: u16 = INSTANTIATED | ME_GET;
    pub const ME_TERMINATE: u16 = EVENT | CONTINUOUS | S::Error as u16;
    pub const ME_NOMINALS: u16 = INSTANTIATED | ME_AFTER_INIT;
}

/// The FMI 2.0 functions the state machine restricts, and the one table of the states
/// each is allowed in, per interface (FMI 2.0 §4.2.4 for Co-Simulation, §3.2.3 for Model
/// Exchange; 0: not a function of that interface): the glue's checks
/// (`Instance::allowed`) and the C ABI read it from here.
macro_rules! fmi2_functions {
    ($($variant:ident $name:literal $cs:ident $me:ident,)*) => {
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Fmi2Fn {
            $($variant,)*
        }

        impl Fmi2Fn {
            /// Every restricted function, in the table's order.
            pub const ALL: &'static [Fmi2Fn] = &[$(Fmi2Fn::$variant,)*];

            /// Its C name.
            pub const fn name(self) -> &'static str {
                match self {
                    $(Fmi2Fn::$variant => $name,)*
                }
            }

            /// The function of C name `name`.
            pub fn by_name(name: &str) -> Option<Fmi2Fn> {
                match name {
                    $($name => Some(Fmi2Fn::$variant),)*
                    _ => None,
                }
            }

            /// The Co-Simulation states it is allowed in, as a mask of [`FmiState`] bits.
            pub const fn states(self) -> u16 {
                self.states_in(Interface::CoSimulation)
            }

            /// The states of `interface` it is allowed in (0: not one of its functions).
            pub const fn states_in(self, interface: Interface) -> u16 {
                match (self, interface) {
                    $((Fmi2Fn::$variant, Interface::CoSimulation) => mask::$cs,)*
                    $((Fmi2Fn::$variant, Interface::ModelExchange) => mask::$me,)*
                }
            }
        }
    };
}

fmi2_functions! {
    SetDebugLogging "fmi2SetDebugLogging" NOT_FATAL NOT_FATAL,
    SetupExperiment "fmi2SetupExperiment" INSTANTIATED INSTANTIATED,
    EnterInitializationMode "fmi2EnterInitializationMode" INSTANTIATED INSTANTIATED,
    ExitInitializationMode "fmi2ExitInitializationMode" INIT INIT,
    Terminate "fmi2Terminate" TERMINATE ME_TERMINATE,
    Reset "fmi2Reset" NOT_FATAL NOT_FATAL,
    GetReal "fmi2GetReal" GET ME_GET,
    GetInteger "fmi2GetInteger" GET ME_GET,
    GetBoolean "fmi2GetBoolean" GET ME_GET,
    GetString "fmi2GetString" GET ME_GET,
    SetReal "fmi2SetReal" SET ME_SET_REAL,
    SetInteger "fmi2SetInteger" SET ME_SET,
    SetBoolean "fmi2SetBoolean" SET ME_SET,
    SetString "fmi2SetString" SET ME_SET,
    GetFmuState "fmi2GetFMUstate" STATE ME_STATE,
    SetFmuState "fmi2SetFMUstate" STATE ME_STATE,
    FreeFmuState "fmi2FreeFMUstate" STATE ME_STATE,
    SerializedFmuStateSize "fmi2SerializedFMUstateSize" STATE ME_STATE,
    SerializeFmuState "fmi2SerializeFMUstate" STATE ME_STATE,
    DeSerializeFmuState "fmi2DeSerializeFMUstate" STATE ME_STATE,
    GetDirectionalDerivative "fmi2GetDirectionalDerivative" GET ME_GET,
    SetRealInputDerivatives "fmi2SetRealInputDerivatives" SET NONE,
    GetRealOutputDerivatives "fmi2GetRealOutputDerivatives" OUTPUT_DERIVATIVES NONE,
    DoStep "fmi2DoStep" STEP_COMPLETE NONE,
    CancelStep "fmi2CancelStep" STEP_IN_PROGRESS NONE,
    GetStatus "fmi2GetStatus" STATUS NONE,
    GetRealStatus "fmi2GetRealStatus" STATUS NONE,
    GetIntegerStatus "fmi2GetIntegerStatus" STATUS NONE,
    GetBooleanStatus "fmi2GetBooleanStatus" STATUS NONE,
    GetStringStatus "fmi2GetStringStatus" STATUS NONE,
    EnterEventMode "fmi2EnterEventMode" NONE EVENT_OR_CONTINUOUS,
    NewDiscreteStates "fmi2NewDiscreteStates" NONE EVENT,
    EnterContinuousTimeMode "fmi2EnterContinuousTimeMode" NONE EVENT,
    CompletedIntegratorStep "fmi2CompletedIntegratorStep" NONE CONTINUOUS,
    SetTime "fmi2SetTime" NONE EVENT_OR_CONTINUOUS,
    SetContinuousStates "fmi2SetContinuousStates" NONE CONTINUOUS,
    GetEventIndicators "fmi2GetEventIndicators" NONE ME_GET,
    GetContinuousStates "fmi2GetContinuousStates" NONE ME_GET,
    GetDerivatives "fmi2GetDerivatives" NONE ME_AFTER_INIT,
    GetNominalsOfContinuousStates "fmi2GetNominalsOfContinuousStates" NONE ME_NOMINALS,
}

/// The C name in `standard` of the function FMI 2.0 calls `c_name` (other names as they
/// are).
pub fn name_in(c_name: &'static str, standard: Standard) -> &'static str {
    match (standard, Fmi2Fn::by_name(c_name)) {
        (Standard::Fmi3, Some(f)) => Func::from(f).name(standard),
        _ => c_name,
    }
}

/// Where log lines go: the host's logger behind the FFI, or a closure in tests.
pub type LogSink = Box<dyn FnMut(Status, &str, &str)>;

/// The standard FMI 2.0 log categories, plus `logCalls` for a trace of every call.
pub const STANDARD_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Events and informational messages"),
    ("logStatusWarning", "Calls that returned fmi2Warning"),
    ("logStatusDiscard", "Calls that returned fmi2Discard"),
    ("logStatusError", "Calls that returned fmi2Error"),
    ("logStatusFatal", "Calls that returned fmi2Fatal"),
    ("logStatusPending", "Calls that returned fmi2Pending"),
    ("logCalls", "Every FMI call with its arguments"),
    ("logAll", "All of the above"),
];

/// Relative part of the communication-point tolerance (times the step size).
const STEP_TOL: f64 = 1e-6;

/// The longest String value a host can set (bytes of UTF-8); longer ones are refused,
/// so a host cannot make an instance hold unbounded memory through a parameter.
pub const MAX_STRING_BYTES: usize = 64 * 1024;
/// The longest instance name accepted by fmi2Instantiate (bytes).
pub const MAX_NAME_BYTES: usize = 4096;
/// The longest resource location accepted by fmi2Instantiate (bytes).
pub const MAX_RESOURCE_LOCATION_BYTES: usize = 64 * 1024;

/// All log categories of model `M`: the standard ones and the model's own.
pub fn categories<M: FmuModel>() -> Vec<(&'static str, &'static str)> {
    let mut c: Vec<_> = STANDARD_CATEGORIES.to_vec();
    c.extend_from_slice(M::info().log_categories);
    c
}

pub struct Instance<M: FmuModel> {
    pub(crate) name: String,
    pub(crate) resource_location: Option<String>,
    sink: LogSink,
    pub(crate) logging_on: bool,
    enabled: Vec<bool>,
    category_names: Vec<&'static str>,
    pub(crate) state: FmiState,
    pub(crate) model: M,
    pub(crate) clock: Clock,
    /// Set inputs/parameters not yet taken into account during initialisation.
    pub(crate) init_dirty: bool,
    pub(crate) terminate_requested: bool,
    /// Scratch for GetString (pointers stay valid until the next GetString).
    pub(crate) string_buffer: Vec<std::ffi::CString>,
    /// This build's GUID and the snapshot tag derived from it (computed once).
    pub(crate) guid: String,
    pub(crate) tag: [u8; 16],
    pub(crate) table: TableHandle<M>,
    /// FMI 2.0 or FMI 3.0, fixed at instantiation.
    pub(crate) standard: Standard,
    /// FMI 3.0: the arrays and scalars the host addresses (computed once).
    pub(crate) layout: Option<std::sync::Arc<crate::fmi3::Layout>>,
    /// Co-Simulation or Model Exchange, fixed at instantiation.
    pub(crate) interface: Interface,
    /// FMI 3.0 Co-Simulation: the host handles events (`eventModeUsed`), so initialisation
    /// ends in Event Mode and fmi3EnterStepMode leads to Step Mode.
    event_mode_used: bool,
    /// Model Exchange: time, states or inputs changed since the model last evaluated.
    pub(crate) me_dirty: bool,
    /// FMI 3.0 Co-Simulation: the host allows early return (`earlyReturnAllowed`).
    pub(crate) early_return_allowed: bool,
    /// FMI 3.0 Co-Simulation: the host's intermediate-update callback, if it gave one and
    /// the model provides intermediate updates.
    pub(crate) intermediate_hook: Option<crate::ffi::fmi3::IntermediateHook>,
    /// The variables the host registered for Intermediate Update Mode
    /// (`requiredIntermediateVariables`), each an intermediate variable of the table.
    pub(crate) intermediate_vrs: Vec<u32>,
    /// In Intermediate Update Mode: (`intermediateVariableGetAllowed`,
    /// `intermediateVariableSetRequested`) of the callback in progress.
    pub(crate) intermediate_access: (bool, bool),
}

/// Simulation time: start + accumulated steps, summed with Kahan compensation so a long
/// run of 0.01 s steps does not drift.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Clock {
    pub start: f64,
    pub stop: Option<f64>,
    pub time: f64,
    pub compensation: f64,
}

impl Clock {
    fn new() -> Self {
        Clock {
            start: 0.0,
            stop: None,
            time: 0.0,
            compensation: 0.0,
        }
    }
    fn advance(&mut self, h: f64) {
        let y = h - self.compensation;
        let t = self.time + y;
        self.compensation = (t - self.time) - y;
        self.time = t;
    }
    pub(crate) fn tolerance(&self, h: f64) -> f64 {
        STEP_TOL * h.abs() + 8.0 * f64::EPSILON * self.time.abs().max(1.0)
    }
}

/// The outcome of a call: its status (messages already logged).
pub type Res = Status;

impl<M: FmuModel> Instance<M> {
    /// Checks the instantiation arguments and builds the instance; `Err` carries the
    /// message for the host's logger.
    pub fn new(
        name: &str,
        guid_given: &str,
        is_cosimulation: bool,
        resource_location: Option<String>,
        logging_on: bool,
        sink: LogSink,
    ) -> Result<Self, String> {
        if name.is_empty() {
            return Err("fmi2Instantiate: instanceName is empty".into());
        }
        if name.len() > MAX_NAME_BYTES {
            return Err(format!(
                "fmi2Instantiate: instanceName of {} bytes is longer than the {MAX_NAME_BYTES} bytes accepted",
                name.len()
            ));
        }
        if let Some(r) = &resource_location {
            if r.len() > MAX_RESOURCE_LOCATION_BYTES {
                return Err(format!(
                    "fmi2Instantiate: fmuResourceLocation of {} bytes is longer than the {MAX_RESOURCE_LOCATION_BYTES} bytes accepted",
                    r.len()
                ));
            }
        }
        if !is_cosimulation && !M::MODEL_EXCHANGE {
            return Err(format!(
                "fmi2Instantiate: {} supports Co-Simulation only (fmuType = fmi2CoSimulation)",
                M::info().model_identifier
            ));
        }
        let interface = if is_cosimulation {
            Interface::CoSimulation
        } else {
            Interface::ModelExchange
        };
        let table = TableHandle::acquire(M::table_cache(), M::build_table);
        let expected = guid_with::<M>(&table);
        if guid_given != expected {
            return Err(format!(
                "fmi2Instantiate: GUID {guid_given} does not match this binary's {expected}; the modelDescription.xml is from another build"
            ));
        }
        let cats = categories::<M>();
        Ok(Instance {
            name: name.to_string(),
            resource_location,
            sink,
            logging_on,
            // Everything but the call trace, which a host asks for by name (or with logAll).
            enabled: cats
                .iter()
                .map(|c| c.0 != "logCalls" && c.0 != "logAll")
                .collect(),
            category_names: cats.iter().map(|c| c.0).collect(),
            state: FmiState::Instantiated,
            model: M::new(),
            clock: Clock::new(),
            init_dirty: true,
            terminate_requested: false,
            string_buffer: Vec::new(),
            tag: state::tag_of(&expected),
            guid: expected,
            table,
            standard: Standard::Fmi2,
            layout: None,
            interface,
            event_mode_used: false,
            me_dirty: true,
            early_return_allowed: false,
            intermediate_hook: None,
            intermediate_vrs: Vec::new(),
            intermediate_access: (false, false),
        })
    }

    /// An FMI 3.0 instance: `token` must be this build's instantiation token (the
    /// SHA-256 of its FMI 3.0 description); `event_mode_used`: a Co-Simulation host that
    /// handles events (initialisation ends in Event Mode). `Err` carries the message for
    /// the host.
    pub fn new3(
        name: &str,
        token: &str,
        interface: Interface,
        event_mode_used: bool,
        resource_location: Option<String>,
        logging_on: bool,
        sink: LogSink,
    ) -> Result<Self, String> {
        let table = TableHandle::acquire(M::table_cache(), M::build_table);
        let expected = crate::fmi3::token_with::<M>(&table);
        let guid2 = guid_with::<M>(&table);
        let func = match interface {
            Interface::CoSimulation => "fmi3InstantiateCoSimulation",
            Interface::ModelExchange => "fmi3InstantiateModelExchange",
        };
        if interface == Interface::ModelExchange && !M::MODEL_EXCHANGE {
            return Err(format!(
                "{func}: {} supports Co-Simulation only",
                M::info().model_identifier
            ));
        }
        if token != expected {
            return Err(format!(
                "{func}: instantiationToken {token} does not match this binary's {expected}; the modelDescription.xml is from another build"
            ));
        }
        let mut i = Self::new(
            name,
            &guid2,
            interface == Interface::CoSimulation,
            resource_location,
            logging_on,
            sink,
        )
        .map_err(|m| m.replace("fmi2Instantiate", func))?;
        i.standard = Standard::Fmi3;
        i.event_mode_used = event_mode_used && interface == Interface::CoSimulation;
        i.tag = state::tag_of(&expected);
        i.guid = expected;
        i.layout = Some(std::sync::Arc::new(crate::fmi3::layout(&i.table)));
        Ok(i)
    }

    /// The standard this instance serves.
    pub fn standard(&self) -> Standard {
        self.standard
    }

    /// The `providesDirectionalDerivative` flag of this instance's interface: the model's
    /// partials in Co-Simulation; in Model Exchange also its state Jacobian, completed by
    /// differences of the model ([`Instance::directional_derivative`]).
    pub fn provides_directional_derivative(&self) -> bool {
        match self.interface {
            Interface::CoSimulation => M::PROVIDES_DIRECTIONAL_DERIVATIVE,
            Interface::ModelExchange => {
                M::PROVIDES_DIRECTIONAL_DERIVATIVE || M::PROVIDES_STATE_JACOBIAN
            }
        }
    }

    /// The interface this instance was instantiated for.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    /// The resource location the host passed (a file URI), if any.
    pub fn resource_location(&self) -> Option<&str> {
        self.resource_location.as_deref()
    }
    pub fn state(&self) -> FmiState {
        self.state
    }
    pub fn model(&self) -> &M {
        &self.model
    }
    pub fn time(&self) -> f64 {
        self.clock.time
    }

    /// A log for one model call, knowing which debug categories are on.
    fn new_log(&self) -> Log {
        let mut log = Log::default();
        if self.logging_on {
            log.enabled = self
                .category_names
                .iter()
                .zip(&self.enabled)
                .filter(|(_, on)| **on)
                .map(|(c, _)| *c)
                .collect();
        }
        log
    }

    fn category_on(&self, cat: &str) -> bool {
        let all = self
            .category_names
            .iter()
            .position(|c| *c == "logAll")
            .map(|i| self.enabled[i])
            .unwrap_or(false);
        all || self
            .category_names
            .iter()
            .position(|c| *c == cat)
            .map(|i| self.enabled[i])
            .unwrap_or(false)
    }

    /// Logs `msg`. Warnings and worse always reach the host; the rest only with
    /// debug logging on and the category enabled.
    pub fn log(&mut self, status: Status, category: &str, msg: &str) {
        if status >= Status::Warning && status != Status::Pending
            || (self.logging_on && self.category_on(category))
        {
            (self.sink)(status, category, msg);
        }
    }

    /// The C name, in this instance's standard, of the function the FMI 2.0 front end
    /// calls `c_name` (the FMI 3.0 front end reuses FMI 2.0's entry points for the calls
    /// the standards share).
    pub fn name_of(&self, c_name: &'static str) -> &'static str {
        name_in(c_name, self.standard)
    }

    /// Logs `e` in this instance's standard's names and returns its status.
    pub fn report(&mut self, e: GlueError) -> Res {
        let st = e.status();
        let msg = e.message(self.standard);
        self.log(st, st.category(), &msg);
        st
    }

    /// Logs an error and returns its status.
    pub fn fail(&mut self, status: Status, msg: &str) -> Res {
        self.log(status, status.category(), msg);
        status
    }

    /// Records a call in the `logCalls` trace: `what` is its name (C names already
    /// in the instance's standard, from the front end).
    pub fn trace(&mut self, what: impl FnOnce() -> String) {
        if self.logging_on && self.category_on("logCalls") {
            let m = what();
            (self.sink)(Status::Ok, "logCalls", &m);
        }
    }

    /// Records a call of the core operation `func` with `args` in the `logCalls` trace,
    /// named as the instance's standard names it.
    fn trace_call(&mut self, func: Fmi2Fn, args: impl FnOnce() -> String) {
        let name = Func::from(func).name(self.standard);
        self.trace(|| format!("{name}({})", args()));
    }

    /// `Err(status)` when `func` is not allowed now ([`Fmi2Fn::states_in`]; an FMI 3.0
    /// instance checks FMI 3.0's table for the FMI 3.0 function that reaches it).
    pub fn allowed(&mut self, func: Fmi2Fn) -> Result<(), Res> {
        let states = match (self.standard, crate::fmi3::Fmi3Fn::of(func)) {
            (Standard::Fmi3, Some(f3)) => f3.states_in(self.interface),
            (Standard::Fmi3, None) => 0,
            (Standard::Fmi2, _) => func.states_in(self.interface),
        };
        self.allowed_in(func.into(), states)
    }

    /// `Err(status)` when the FMI 3.0 function `func` is not allowed now (FMI 3.0's table,
    /// [`crate::fmi3::Fmi3Fn::states_in`]).
    pub fn allowed3(&mut self, func: crate::fmi3::Fmi3Fn) -> Result<(), Res> {
        let states = func.states_in(self.interface);
        self.allowed_in(func.into(), states)
    }

    fn allowed_in(&mut self, func: Func, states: u16) -> Result<(), Res> {
        if self.state as u16 & states != 0 {
            Ok(())
        } else if states == 0 {
            Err(self.report(GlueError::NotInInterface {
                func,
                interface: self.interface,
            }))
        } else {
            Err(self.report(GlueError::IllegalCall {
                func,
                state: self.state,
            }))
        }
    }

    fn flush(&mut self, log: Log) {
        for (st, cat, msg) in log.records {
            self.log(st, cat, &msg);
        }
    }

    /// Maps a model error to its status and the state change FMI prescribes: a refused
    /// request changes nothing, a failure during a step enters the error state (the
    /// step itself is rolled back by the caller), a discarded step enters StepFailed.
    fn model_failed(&mut self, func: Fmi2Fn, e: &ModelError, during_step: bool) -> Res {
        let cs = self.interface == Interface::CoSimulation;
        match e {
            ModelError::Fatal(_) => self.state = FmiState::Fatal,
            // Model Exchange has no failed-step state: a discarded event iteration or
            // completed step changes nothing (the caller has put the model back)
            // FMI 2.0 Co-Simulation: a discarded step is StepFailed; FMI 3.0: the FMU is
            // "in the same state as before the call" (Step Mode), the step rolled back
            ModelError::Discard(_) if during_step && cs && self.standard == Standard::Fmi2 => {
                self.state = FmiState::StepFailed
            }
            ModelError::Failed(_) if during_step => self.state = FmiState::Error,
            _ => {}
        }
        self.report(GlueError::model(func, e.clone()))
    }

    pub fn set_debug_logging(&mut self, on: bool, cats: &[&str]) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::SetDebugLogging) {
            return s;
        }
        let mut idx = Vec::with_capacity(cats.len());
        for c in cats {
            match self.category_names.iter().position(|n| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let valid = self.category_names.join(", ");
                    return self.report(GlueError::invalid(
                        Fmi2Fn::SetDebugLogging,
                        format!("unknown log category '{c}'; valid: {valid}"),
                    ));
                }
            }
        }
        if cats.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            self.logging_on = on;
        } else {
            for i in idx {
                self.enabled[i] = on;
            }
            self.logging_on = self.enabled.iter().any(|&e| e);
        }
        Status::Ok
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::SetupExperiment) {
            return s;
        }
        if !start.is_finite() {
            return self.report(GlueError::invalid(
                Fmi2Fn::SetupExperiment,
                format!("startTime {start} is not finite"),
            ));
        }
        if let Some(t) = stop {
            if t.is_nan() || t < start {
                return self.report(GlueError::invalid(
                    Fmi2Fn::SetupExperiment,
                    format!("stopTime {t} is before startTime {start}"),
                ));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.report(GlueError::invalid(
                    Fmi2Fn::SetupExperiment,
                    format!("tolerance {tol} must be positive"),
                ));
            }
        }
        self.clock = Clock {
            start,
            stop,
            time: start,
            compensation: 0.0,
        };
        self.model.setup_experiment(tolerance, start, stop);
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::EnterInitializationMode) {
            return s;
        }
        self.state = FmiState::InitializationMode;
        self.init_dirty = true;
        Status::Ok
    }

    fn ensure_initialized(&mut self, func: Fmi2Fn) -> Result<(), Res> {
        if self.state == FmiState::InitializationMode && self.init_dirty {
            let mut log = self.new_log();
            let r = self.model.initialize(self.clock.start, &mut log);
            self.flush(log);
            if let Err(e) = r {
                return Err(self.model_failed(func, &e, false));
            }
            self.init_dirty = false;
            self.me_dirty = true;
        }
        Ok(())
    }

    /// Model Exchange: initialises if needed, then lets the model evaluate at the current
    /// time, states and inputs if any of them changed. A failed evaluation is the error
    /// state (the host may restore a state, reset or free the instance).
    fn me_fresh(&mut self, func: Fmi2Fn) -> Result<(), Res> {
        self.ensure_initialized(func)?;
        if self.interface == Interface::ModelExchange
            && self.me_dirty
            && self.state != FmiState::Instantiated
        {
            let mut log = self.new_log();
            let r = self.model.evaluate(self.clock.time, &mut log);
            self.flush(log);
            if let Err(e) = r {
                if e.status() == Status::Fatal {
                    self.state = FmiState::Fatal;
                } else if self.state != FmiState::InitializationMode {
                    self.state = FmiState::Error;
                }
                return Err(self.report(GlueError::model(func, e)));
            }
            self.me_dirty = false;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::ExitInitializationMode) {
            return s;
        }
        if let Err(s) = self.me_fresh(Fmi2Fn::ExitInitializationMode) {
            return s;
        }
        if let Some(bad) = first_non_finite_output(&self.table, &self.model) {
            return self.report(GlueError::invalid(Fmi2Fn::ExitInitializationMode, bad));
        }
        self.state = match self.interface {
            Interface::CoSimulation if self.event_mode_used => FmiState::EventMode,
            Interface::CoSimulation => FmiState::StepComplete,
            Interface::ModelExchange => FmiState::EventMode,
        };
        Status::Ok
    }

    pub fn terminate(&mut self) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::Terminate) {
            return s;
        }
        self.state = FmiState::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::Reset) {
            return s;
        }
        self.model = M::new();
        self.clock = Clock::new();
        self.state = FmiState::Instantiated;
        self.init_dirty = true;
        self.terminate_requested = false;
        self.string_buffer.clear();
        self.me_dirty = true;
        Status::Ok
    }

    /// Reads `vrs` of type `ty` with `read`, after the state check and lazy initialisation.
    fn get_with<T>(
        &mut self,
        func: Fmi2Fn,
        ty: BaseType,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&Access<M>, &M) -> T,
    ) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        let table = self.table.shared();
        let mut vars = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match lookup(&table, func, vr, ty) {
                Ok(v) => {
                    if let Err(m) = self.intermediate_ok(v, false) {
                        return self.report(GlueError::invalid(func, m));
                    }
                    vars.push(v)
                }
                Err(e) => return self.report(e),
            }
        }
        // the references are checked before anything is initialised or evaluated
        if let Err(s) = self.me_fresh(func) {
            return s;
        }
        for (o, v) in out.iter_mut().zip(vars) {
            *o = read(&v.access, &self.model);
        }
        Status::Ok
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Res {
        self.get_with(Fmi2Fn::GetReal, BaseType::Real, vrs, out, |a, m| match a {
            Access::Real(g, _) => g(m),
            _ => f64::NAN,
        })
    }
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Res {
        self.get_with(
            Fmi2Fn::GetInteger,
            BaseType::Integer,
            vrs,
            out,
            |a, m| match a {
                Access::Integer(g, _) => g(m),
                _ => 0,
            },
        )
    }
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Res {
        self.get_with(
            Fmi2Fn::GetBoolean,
            BaseType::Boolean,
            vrs,
            out,
            |a, m| match a {
                Access::Boolean(g, _) => g(m),
                _ => false,
            },
        )
    }
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [String]) -> Res {
        self.get_with(
            Fmi2Fn::GetString,
            BaseType::String,
            vrs,
            out,
            |a, m| match a {
                Access::String(g, _) => g(m),
                _ => String::new(),
            },
        )
    }

    /// In Intermediate Update Mode, whether the host may read (`set` false) or set `v`: one
    /// of the variables it registered, and the callback allows the access. Always in any other
    /// state.
    fn intermediate_ok(&self, v: &Variable<M>, set: bool) -> Result<(), String> {
        if self.state != FmiState::StepInProgress {
            return Ok(());
        }
        let (get_allowed, set_requested) = self.intermediate_access;
        if !self.intermediate_vrs.contains(&v.vr) {
            return Err(format!(
                "'{}' is not one of the requiredIntermediateVariables given at instantiation, so it cannot be {} in Intermediate Update Mode",
                v.name,
                if set { "set" } else { "read" }
            ));
        }
        if set && v.causality != Causality::Input {
            return Err(format!(
                "'{}' is {}: only inputs are set in Intermediate Update Mode",
                v.name,
                article(v.causality.as_str())
            ));
        }
        match (set, get_allowed, set_requested) {
            (false, false, _) => Err(format!(
                "this intermediate update has intermediateVariableGetAllowed = false: '{}' cannot be read",
                v.name
            )),
            (true, _, false) => Err(format!(
                "this intermediate update has intermediateVariableSetRequested = false: '{}' cannot be set",
                v.name
            )),
            _ => Ok(()),
        }
    }

    /// Whether `v` may be set in the current state; `Err` carries the reason.
    fn settable(&self, v: &Variable<M>) -> Result<(), String> {
        self.intermediate_ok(v, true)?;
        match v.causality {
            Causality::Input
                if self.state == FmiState::ContinuousTimeMode
                    && v.variability != Variability::Continuous =>
            {
                return Err(format!(
                    "'{}' is a discrete input: in Model Exchange it can change in event mode only",
                    v.name
                ))
            }
            Causality::Input => return Ok(()),
            Causality::Parameter => {}
            c => {
                return Err(format!(
                    "'{}' is {} and cannot be set",
                    v.name,
                    article(c.as_str())
                ))
            }
        }
        match (self.state, v.variability) {
            (FmiState::Instantiated | FmiState::InitializationMode, _) => Ok(()),
            (FmiState::StepComplete | FmiState::EventMode, Variability::Tunable) => Ok(()),
            (FmiState::StepComplete | FmiState::EventMode, Variability::Fixed) => Err(format!(
                "'{}' is a fixed parameter and cannot change after initialization",
                v.name
            )),
            (FmiState::ContinuousTimeMode, _) => Err(format!(
                "'{}' is a parameter: in Model Exchange it can change in event mode only",
                v.name
            )),
            _ => Err(format!(
                "'{}' cannot be set in state {:?}",
                v.name, self.state
            )),
        }
    }

    /// Validates every pair first, then applies them: a refused call changes nothing.
    /// A parameter changed after initialisation is written on a copy of the model, whose
    /// own consistency check ([`FmuModel::parameters_changed`]) must accept it before the
    /// copy replaces the instance's model.
    fn set_with<T: Copy>(
        &mut self,
        func: Fmi2Fn,
        ty: BaseType,
        vrs: &[u32],
        values: &[T],
        check: impl Fn(&Variable<M>, T) -> Result<(), String>,
        write: impl Fn(&Access<M>, &mut M, T),
    ) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        let table = self.table.shared();
        let mut vars = Vec::with_capacity(vrs.len());
        for (&vr, &val) in vrs.iter().zip(values) {
            let v = match lookup(&table, func, vr, ty) {
                Ok(v) => v,
                Err(e) => return self.report(e),
            };
            if let Err(m) = self.settable(v).and_then(|_| check(v, val)) {
                return self.report(GlueError::invalid(func, m));
            }
            vars.push(v);
        }
        let parameters = vars.iter().any(|v| v.causality == Causality::Parameter);
        self.me_dirty = true;
        match self.state {
            FmiState::StepComplete | FmiState::EventMode if parameters => {
                let mut copy = self.model.clone();
                for (v, &val) in vars.iter().zip(values) {
                    write(&v.access, &mut copy, val);
                }
                let mut log = self.new_log();
                let r = copy.parameters_changed(&mut log);
                self.flush(log);
                if let Err(e) = r {
                    let st = e.status();
                    if st == Status::Fatal {
                        self.state = FmiState::Fatal;
                    }
                    let what = if st == Status::Fatal {
                        "the instance cannot go on"
                    } else {
                        "the call is refused and nothing changed"
                    };
                    let name = Func::from(func).name(self.standard);
                    return self.fail(st, &format!("{name}: {e}; {what}"));
                }
                self.model = copy;
            }
            state => {
                for (v, &val) in vars.iter().zip(values) {
                    write(&v.access, &mut self.model, val);
                }
                if matches!(state, FmiState::InitializationMode | FmiState::Instantiated) {
                    self.init_dirty = true;
                }
            }
        }
        Status::Ok
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Res {
        self.set_with(
            Fmi2Fn::SetReal,
            BaseType::Real,
            vrs,
            values,
            check_real,
            |a, m, x| {
                if let Access::Real(_, Some(s)) = a {
                    s(m, x)
                }
            },
        )
    }
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Res {
        self.set_with(
            Fmi2Fn::SetInteger,
            BaseType::Integer,
            vrs,
            values,
            check_integer,
            |a, m, x| {
                if let Access::Integer(_, Some(s)) = a {
                    s(m, x)
                }
            },
        )
    }
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Res {
        self.set_with(
            Fmi2Fn::SetBoolean,
            BaseType::Boolean,
            vrs,
            values,
            |_, _| Ok(()),
            |a, m, x| {
                if let Access::Boolean(_, Some(s)) = a {
                    s(m, x)
                }
            },
        )
    }
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Res {
        self.set_with(
            Fmi2Fn::SetString,
            BaseType::String,
            vrs,
            values,
            |v, x| check_string(v, x),
            |a, m, x| {
                if let Access::String(_, Some(s)) = a {
                    s(m, x.to_string())
                }
            },
        )
    }

    pub fn do_step(&mut self, current: f64, h: f64) -> Res {
        if let Err(s) = self.check_step(current, h) {
            return s;
        }
        self.advance(h, false).0
    }

    /// The checks of a doStep before anything moves: the state, a positive finite step
    /// from the FMU's own time, not past the stop time, no event waiting for Event Mode.
    pub(crate) fn check_step(&mut self, current: f64, h: f64) -> Result<(), Res> {
        self.trace_call(Fmi2Fn::DoStep, || {
            format!("currentCommunicationPoint = {current}, communicationStepSize = {h}")
        });
        self.allowed(Fmi2Fn::DoStep)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(self.report(GlueError::invalid(
                Fmi2Fn::DoStep,
                format!("communicationStepSize {h} must be positive and finite"),
            )));
        }
        let t = self.clock.time;
        let tol = self.clock.tolerance(h);
        if !current.is_finite() || (current - t).abs() > tol {
            return Err(self.report(GlueError::invalid(
                Fmi2Fn::DoStep,
                format!("currentCommunicationPoint {current} does not match the FMU's time {t}"),
            )));
        }
        if let Some(stop) = self.clock.stop {
            if t + h > stop + tol {
                return Err(self.report(GlueError::invalid(
                    Fmi2Fn::DoStep,
                    format!("a step of {h} s from {t} s passes the stop time {stop} s"),
                )));
            }
        }
        if self.model.event_pending() {
            return Err(self.report(GlueError::invalid(
                Fmi2Fn::DoStep,
                format!(
                    "the last step returned early at {t} s with eventHandlingNeeded: call fmi3EnterEventMode and fmi3UpdateDiscreteStates before the next step"
                ),
            )));
        }
        Ok(())
    }

    /// The step's end within the clock's tolerance of `t_end` (a sub-step ending there is the
    /// last one).
    pub(crate) fn reached(&self, t_end: f64, h: f64) -> bool {
        self.clock.time >= t_end - self.clock.tolerance(h)
    }

    /// Advances the model by `h` from the current time (after [`Instance::check_step`]);
    /// `early`: the FMI 3.0 host allows early return, so the model may stop at an event
    /// inside the step (the time it stopped at comes back). A failed step leaves model and
    /// clock as they were.
    pub(crate) fn advance(&mut self, h: f64, early: bool) -> (Res, Option<f64>) {
        let t = self.clock.time;
        let tol = self.clock.tolerance(h);
        let before = self.model.step_checkpoint();
        let mut log = self.new_log();
        let r = if early {
            self.model
                .do_step_early(t, h, self.event_mode_used, &mut log)
                .and_then(|e| match e.stopped_at {
                    Some(s) if !(s.is_finite() && s >= t && s <= t + h + tol) => {
                        Err(ModelError::Failed(format!(
                            "the model stopped its step at {s} s, outside [{t}, {}] s",
                            t + h
                        )))
                    }
                    _ => Ok(e),
                })
        } else {
            self.model.do_step(t, h, &mut log).map(|end| EarlyStep {
                end,
                stopped_at: None,
            })
        };
        self.flush(log);
        let r = r.and_then(
            |end| match first_non_finite_output(&self.table, &self.model) {
                Some(bad) => Err(ModelError::Failed(format!(
                    "the step produced {bad}; the state before the step is kept"
                ))),
                None => Ok(end),
            },
        );
        match r {
            Ok(EarlyStep { end, stopped_at }) => {
                match stopped_at {
                    // an event within round-off of the step's end: the step's end, the event kept
                    Some(s) if s >= t + h - tol => self.clock.advance(h),
                    Some(s) => {
                        self.clock.time = s;
                        self.clock.compensation = 0.0;
                        let name = Func::from(Fmi2Fn::DoStep).name(self.standard);
                        self.trace(|| format!("{name}: returns early at {s} s (an event)"));
                    }
                    None => self.clock.advance(h),
                }
                if let StepEnd::Terminate(why) = end {
                    self.terminate_requested = true;
                    let why = format!("the model ended the simulation: {why}");
                    let s = match self.standard {
                        // FMI 2.0: fmi2Discard, and fmi2Terminated answers true
                        Standard::Fmi2 => {
                            self.state = FmiState::StepFailed;
                            self.report(GlueError::Ended {
                                func: Fmi2Fn::DoStep.into(),
                                why,
                            })
                        }
                        // FMI 3.0: fmi3OK with terminateSimulation, still in Step Mode
                        // until the importer calls fmi3Terminate (a discard would leave
                        // the outputs undefined)
                        Standard::Fmi3 => {
                            let name = Func::from(Fmi2Fn::DoStep).name(self.standard);
                            self.log(Status::Ok, "logEvents", &format!("{name}: {why}"));
                            Status::Ok
                        }
                    };
                    return (s, stopped_at);
                }
                (Status::Ok, stopped_at)
            }
            Err(e) => {
                self.model.undo_step(before);
                (self.model_failed(Fmi2Fn::DoStep, &e, true), None)
            }
        }
    }

    /// What an early return requested after an intermediate update needs to go back: the
    /// model and the clock as they were.
    pub(crate) fn sub_checkpoint(&self) -> (Box<dyn std::any::Any>, Clock) {
        (self.model.step_checkpoint(), self.clock)
    }

    /// Puts back what [`Instance::sub_checkpoint`] kept. `keep_inputs`: the registered
    /// intermediate inputs keep the values the host set last (FMI 3.0: "the values set last
    /// remain"), the rest of the model goes back.
    pub(crate) fn sub_restore(
        &mut self,
        (m, c): (Box<dyn std::any::Any>, Clock),
        keep_inputs: bool,
    ) {
        let table = self.table.shared();
        let inputs: Vec<(&Variable<M>, f64)> = if keep_inputs {
            self.intermediate_vrs
                .iter()
                .filter_map(|vr| table.get(*vr))
                .filter(|v| v.causality == Causality::Input)
                .filter_map(|v| match &v.access {
                    Access::Real(g, Some(_)) => Some((v, g(&self.model))),
                    _ => None,
                })
                .collect()
        } else {
            Vec::new()
        };
        self.model.undo_step(m);
        self.clock = c;
        for (v, x) in inputs {
            if let Access::Real(_, Some(set)) = &v.access {
                set(&mut self.model, x);
            }
        }
    }

    /// Ends a step early exactly at `at` (FMI 3.0: the time the host asked for, reached by
    /// the pieces within round-off).
    pub(crate) fn land_at(&mut self, at: f64) {
        self.clock.time = at;
        self.clock.compensation = 0.0;
    }

    /// Ends a whole step as one step of `h` from `start` would (the pieces' sum, within
    /// round-off of it, replaced by the compensated sum).
    pub(crate) fn land_step(&mut self, start: Clock, h: f64) {
        self.clock = start;
        self.clock.advance(h);
    }

    /// The clock, for a step's start ([`Instance::land_step`]).
    pub(crate) fn clock(&self) -> Clock {
        self.clock
    }

    /// The host handles events in Event Mode (FMI 3.0 Co-Simulation `eventModeUsed`).
    pub(crate) fn event_mode_used(&self) -> bool {
        self.event_mode_used
    }

    /// Whether the host asked for early return and the model can stop at events.
    pub(crate) fn returns_early(&self) -> bool {
        self.early_return_allowed && M::RETURNS_EARLY_AT_EVENTS
    }

    /// fmi2SetRealInputDerivatives: first derivatives of Real inputs, every element checked
    /// (an input, order 1, finite, accepted by the model) before any is taken.
    pub fn set_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Res {
        const F: Fmi2Fn = Fmi2Fn::SetRealInputDerivatives;
        self.trace_call(F, || {
            format!("vr = {vrs:?}, order = {orders:?}, value = {values:?}")
        });
        if !M::INTERPOLATES_INPUTS {
            return self.unsupported(
                F,
                "canInterpolateInputs=\"false\": inputs are held constant over a step",
            );
        }
        if let Err(s) = self.allowed(F) {
            return s;
        }
        let table = self.table.shared();
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let v = match lookup(&table, F, vr, BaseType::Real) {
                Ok(v) => v,
                Err(e) => return self.report(e),
            };
            let why = if v.causality != Causality::Input {
                Some(format!("'{}' is not an input", v.name))
            } else if order != 1 {
                Some(format!(
                    "order {order} for '{}': this FMU interpolates inputs linearly (order 1 only)",
                    v.name
                ))
            } else if !value.is_finite() {
                Some(format!("the derivative of '{}' is {value}", v.name))
            } else {
                self.model
                    .input_derivative_refused(vr, value)
                    .map(|w| format!("'{}': {w}", v.name))
            };
            if let Some(why) = why {
                return self.report(GlueError::invalid(F, why));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.model.set_input_derivative(vr, value);
        }
        Status::Ok
    }

    /// fmi2GetRealOutputDerivatives: first derivatives of Real outputs at the current
    /// communication point, from the model.
    pub fn output_derivatives(&mut self, vrs: &[u32], orders: &[i32], out: &mut [f64]) -> Res {
        const F: Fmi2Fn = Fmi2Fn::GetRealOutputDerivatives;
        self.trace_call(F, || format!("vr = {vrs:?}, order = {orders:?}"));
        if M::MAX_OUTPUT_DERIVATIVE_ORDER == 0 {
            return self.unsupported(F, "maxOutputDerivativeOrder=\"0\"");
        }
        if let Err(s) = self.allowed(F) {
            return s;
        }
        let table = self.table.shared();
        for (i, (&vr, &order)) in vrs.iter().zip(orders).enumerate() {
            let v = match lookup(&table, F, vr, BaseType::Real) {
                Ok(v) => v,
                Err(e) => return self.report(e),
            };
            if let Err(m) = self.intermediate_ok(v, false) {
                return self.report(GlueError::invalid(F, m));
            }
            let r = if v.causality != Causality::Output {
                Err(format!("'{}' is not an output", v.name))
            } else if order < 1 || order as u32 > M::MAX_OUTPUT_DERIVATIVE_ORDER {
                Err(format!(
                    "order {order} for '{}': maxOutputDerivativeOrder is {}",
                    v.name,
                    M::MAX_OUTPUT_DERIVATIVE_ORDER
                ))
            } else {
                self.model
                    .output_derivative(vr)
                    .map_err(|w| format!("'{}': {w}", v.name))
                    .and_then(|x| {
                        if x.is_finite() {
                            Ok(x)
                        } else {
                            Err(format!("the derivative of '{}' is {x}", v.name))
                        }
                    })
            };
            match r {
                Ok(x) => out[i] = x,
                Err(why) => return self.report(GlueError::invalid(F, why)),
            }
        }
        Status::Ok
    }

    /// fmi2GetDirectionalDerivative: dv_unknown = (∂unknowns/∂knowns)·dv_known at the
    /// current state, over the declared dependencies (other pairs are structural zeros).
    /// Co-Simulation: outputs by the inputs and parameters they feed through, from the
    /// model's partials ([`FmuModel::directional_derivative`]). Model Exchange: state
    /// derivatives by states from [`FmuModel::state_jacobian`], outputs by inputs from the
    /// model's partials where it has them, and every other pair (outputs by states,
    /// derivatives by inputs) by central differences of the model itself, evaluated on a
    /// copy so that the instance is untouched.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv_known: &[f64],
        out: &mut [f64],
    ) -> Res {
        const F: Fmi2Fn = Fmi2Fn::GetDirectionalDerivative;
        if let Err(s) = self.allowed(Fmi2Fn::GetDirectionalDerivative) {
            return s;
        }
        if let Err(s) = self.me_fresh(F) {
            return s;
        }
        if let Some(bad) = dv_known.iter().find(|x| !x.is_finite()) {
            return self.report(GlueError::invalid(
                F,
                format!("seed value {bad} is not finite"),
            ));
        }
        let me = self.interface == Interface::ModelExchange;
        let table = self.table.shared();
        let n = table.state_count();
        // knowns: inputs and parameters (None), and in Model Exchange the states (Some)
        let mut known_state = Vec::with_capacity(knowns.len());
        for &k in knowns {
            match lookup(&table, F, k, BaseType::Real) {
                Err(e) => return self.report(e),
                Ok(_) if me && table.state_index(k).is_some() => {
                    known_state.push(table.state_index(k))
                }
                Ok(v) if !matches!(v.causality, Causality::Input | Causality::Parameter) => {
                    let what = if me {
                        "an input, parameter or continuous state"
                    } else {
                        "an input or parameter"
                    };
                    return self.report(GlueError::invalid(
                        F,
                        format!("known '{}' is not {what}", v.name),
                    ));
                }
                Ok(_) => known_state.push(None),
            }
        }
        // unknowns: outputs (None), and in Model Exchange the state derivatives (Some)
        let mut unknown_vars = Vec::with_capacity(unknowns.len());
        let mut unknown_der = Vec::with_capacity(unknowns.len());
        for &u in unknowns {
            let v = match lookup(&table, F, u, BaseType::Real) {
                Err(e) => return self.report(e),
                Ok(v) => v,
            };
            let der = if me { table.derivative_index(u) } else { None };
            if der.is_none() && v.causality != Causality::Output {
                let what = if me {
                    "an output or state derivative"
                } else {
                    "an output"
                };
                return self.report(GlueError::invalid(
                    F,
                    format!("unknown '{}' is not {what}", v.name),
                ));
            }
            unknown_vars.push(v);
            unknown_der.push(der);
        }
        let wants_jacobian = me
            && known_state.iter().any(Option::is_some)
            && unknown_der.iter().any(Option::is_some);
        let jacobian = if wants_jacobian && M::PROVIDES_STATE_JACOBIAN {
            match self.model.state_jacobian() {
                Some(j) if j.len() == n * n => Some(j),
                _ => {
                    return self.report(GlueError::invalid(
                        F,
                        "the model's ∂der(x)/∂x is not available",
                    ))
                }
            }
        } else {
            None
        };
        // central-difference columns, one per known, made when first needed
        let mut columns: Vec<Option<Vec<f64>>> = vec![None; knowns.len()];
        let mut result = vec![0.0; unknowns.len()];
        for (ui, v) in unknown_vars.iter().enumerate() {
            for (ki, &k) in knowns.iter().enumerate() {
                let dk = dv_known[ki];
                let declared = match (&v.output_deps, &v.state_deps, unknown_der[ui]) {
                    // a derivative: its Model Exchange dependencies (none declared: all)
                    (_, None, Some(_)) => true,
                    (_, Some(Deps::All), _) => true,
                    (_, Some(Deps::Only(d)), Some(_)) => d.contains(&k),
                    // an output: what it feeds through, and in Model Exchange its states
                    (Deps::All, _, None) => me,
                    (Deps::Only(a), extra, None) => {
                        a.contains(&k)
                            || (me
                                && match extra {
                                    Some(Deps::Only(b)) => b.contains(&k),
                                    Some(Deps::All) => true,
                                    None => n > 0,
                                })
                    }
                };
                if !declared {
                    continue; // structural zero
                }
                let analytic = match (unknown_der[ui], known_state[ki], &jacobian) {
                    (Some(i), Some(j), Some(jac)) => Some(jac[i * n + j]),
                    (None, None, _) => self.model.directional_derivative(unknowns[ui], k),
                    _ => None,
                };
                let d = match analytic {
                    Some(d) => d,
                    None if me => {
                        if columns[ki].is_none() {
                            match self.difference_column(
                                known_state[ki],
                                k,
                                &unknown_vars,
                                &unknown_der,
                            ) {
                                Ok(c) => columns[ki] = Some(c),
                                Err(e) => {
                                    return self.report(GlueError::invalid(
                                        F,
                                        format!("∂/∂(vr {k}) by differences: {e}"),
                                    ))
                                }
                            }
                        }
                        columns[ki].as_ref().map_or(0.0, |c| c[ui])
                    }
                    None => {
                        return self.report(GlueError::invalid(
                            F,
                            format!("∂{}/∂(vr {k}) is not available", v.name),
                        ));
                    }
                };
                result[ui] += d * dk;
            }
        }
        out.copy_from_slice(&result);
        Status::Ok
    }

    /// Model Exchange: ∂unknowns/∂known by central differences of the model, each side
    /// evaluated on a copy at the instance's time (the instance itself is not touched).
    fn difference_column(
        &self,
        state: Option<usize>,
        known: u32,
        unknowns: &[&Variable<M>],
        der: &[Option<usize>],
    ) -> Result<Vec<f64>, String> {
        let n = self.table.state_count();
        let table = self.table.shared();
        let (x0, scale) = match state {
            Some(j) => {
                let mut x = vec![0.0; n];
                self.model.continuous_states(&mut x);
                let mut nom = vec![1.0; n];
                self.model.nominals_of_continuous_states(&mut nom);
                (x[j], nom[j])
            }
            None => match table.get(known).map(|v| &v.access) {
                Some(Access::Real(g, Some(_))) => (g(&self.model), 1.0),
                _ => return Err("the known cannot be set".into()),
            },
        };
        let h = 1e-6 * x0.abs().max(scale);
        let side = |delta: f64| -> Result<Vec<f64>, String> {
            let mut m = self.model.clone();
            match state {
                Some(j) => {
                    let mut x = vec![0.0; n];
                    m.continuous_states(&mut x);
                    x[j] += delta;
                    m.set_continuous_states(&x);
                }
                None => {
                    if let Some(Access::Real(_, Some(set))) = table.get(known).map(|v| &v.access) {
                        set(&mut m, x0 + delta);
                    }
                }
            }
            m.evaluate(self.clock.time, &mut Log::default())
                .map_err(|e| e.to_string())?;
            let mut dx = vec![0.0; n];
            m.derivatives(&mut dx);
            Ok(unknowns
                .iter()
                .zip(der)
                .map(|(v, d)| match (d, &v.access) {
                    (Some(i), _) => dx[*i],
                    (None, Access::Real(g, _)) => g(&m),
                    _ => f64::NAN,
                })
                .collect())
        };
        let (up, down) = (side(h)?, side(-h)?);
        let col: Vec<f64> = up
            .iter()
            .zip(&down)
            .map(|(a, b)| (a - b) / (2.0 * h))
            .collect();
        match col.iter().position(|c| !c.is_finite()) {
            Some(i) => Err(format!("'{}' is not finite nearby", unknowns[i].name)),
            None => Ok(col),
        }
    }

    /// The number of continuous states (Model Exchange).
    pub fn state_count(&self) -> usize {
        self.table.state_count()
    }

    /// Checks that an array call of Model Exchange passes exactly `expected` elements.
    fn me_count(&mut self, func: Fmi2Fn, what: &str, n: usize, expected: usize) -> Result<(), Res> {
        if n == expected {
            Ok(())
        } else {
            Err(self.report(GlueError::invalid(
                func,
                format!("{n} {what} given, the model has {expected}"),
            )))
        }
    }

    pub fn enter_event_mode(&mut self) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::EnterEventMode) {
            return s;
        }
        if self.interface == Interface::CoSimulation && !self.event_mode_used {
            return self.report(GlueError::invalid(
                Fmi2Fn::EnterEventMode,
                "the importer instantiated this FMU with eventModeUsed = false",
            ));
        }
        self.state = FmiState::EventMode;
        Status::Ok
    }

    /// fmi3EnterStepMode (FMI 3.0 Co-Simulation with event mode): from Event Mode into
    /// Step Mode (the table allows it in Event Mode only, which an instance without event
    /// mode never reaches).
    pub fn enter_step_mode(&mut self) -> Res {
        if let Err(s) = self.allowed3(crate::fmi3::Fmi3Fn::EnterStepMode) {
            return s;
        }
        self.state = FmiState::StepComplete;
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Res {
        if let Err(s) = self.allowed(Fmi2Fn::EnterContinuousTimeMode) {
            return s;
        }
        self.state = FmiState::ContinuousTimeMode;
        Status::Ok
    }

    /// fmi2NewDiscreteStates: one event iteration at the current time.
    pub fn new_discrete_states(&mut self) -> Result<EventUpdate, Res> {
        const F: Fmi2Fn = Fmi2Fn::NewDiscreteStates;
        self.allowed(Fmi2Fn::NewDiscreteStates)?;
        self.me_fresh(F)?;
        let before = self.model.step_checkpoint();
        let mut log = self.new_log();
        let r = self.model.event_update(self.clock.time, &mut log);
        self.flush(log);
        match r {
            Ok(mut u) => {
                self.me_dirty = true;
                if let Some(t) = u.next_event_time {
                    if !(t.is_finite() && t > self.clock.time) {
                        u.next_event_time = None;
                    }
                }
                Ok(u)
            }
            Err(e) => {
                self.model.undo_step(before);
                Err(self.model_failed(F, &e, true))
            }
        }
    }

    /// fmi2CompletedIntegratorStep: `(enterEventMode, terminateSimulation)`.
    pub fn completed_integrator_step(&mut self) -> Result<(bool, bool), Res> {
        const F: Fmi2Fn = Fmi2Fn::CompletedIntegratorStep;
        self.allowed(Fmi2Fn::CompletedIntegratorStep)?;
        self.me_fresh(F)?;
        let before = self.model.step_checkpoint();
        let mut log = self.new_log();
        let r = self
            .model
            .completed_integrator_step(self.clock.time, &mut log);
        self.flush(log);
        match r {
            Ok(StepEnd::Continue) => Ok((false, false)),
            Ok(StepEnd::Terminate(why)) => {
                let name = Func::from(F).name(self.standard);
                self.log(
                    Status::Ok,
                    "logEvents",
                    &format!("{name}: the model ended the simulation: {why}"),
                );
                Ok((false, true))
            }
            Err(e) => {
                self.model.undo_step(before);
                Err(self.model_failed(F, &e, true))
            }
        }
    }

    /// fmi2SetTime: any finite time from the start time on (an integrator may go back
    /// inside a step it rejects).
    pub fn set_time(&mut self, t: f64) -> Res {
        self.trace_call(Fmi2Fn::SetTime, || format!("time = {t}"));
        if let Err(s) = self.allowed(Fmi2Fn::SetTime) {
            return s;
        }
        if !(t.is_finite() && t >= self.clock.start) {
            return self.report(GlueError::invalid(
                Fmi2Fn::SetTime,
                format!(
                    "time {t} is not a finite time from the start time {} on",
                    self.clock.start
                ),
            ));
        }
        if t != self.clock.time {
            self.clock.time = t;
            self.clock.compensation = 0.0;
            self.me_dirty = true;
            self.model.set_time(t);
        }
        Status::Ok
    }

    /// fmi2SetContinuousStates: all of them, each finite, or nothing changes.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Res {
        const F: Fmi2Fn = Fmi2Fn::SetContinuousStates;
        if let Err(s) = self.allowed(Fmi2Fn::SetContinuousStates) {
            return s;
        }
        if let Err(s) = self.me_count(F, "states", x.len(), self.table.state_count()) {
            return s;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = self.table.states().nth(i).map(|(s, _)| s.name.clone());
            return self.report(GlueError::invalid(
                F,
                format!(
                    "state {i} ('{}') = {} is not finite; nothing changed",
                    name.unwrap_or_default(),
                    x[i]
                ),
            ));
        }
        self.model.set_continuous_states(x);
        self.me_dirty = true;
        Status::Ok
    }

    /// Runs `read` on the model after evaluating, for the Model Exchange getters.
    fn me_read(
        &mut self,
        func: Fmi2Fn,
        what: &str,
        out: &mut [f64],
        expected: usize,
        read: impl FnOnce(&M, &mut [f64]),
    ) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        if let Err(s) = self.me_count(func, what, out.len(), expected) {
            return s;
        }
        if expected == 0 {
            return Status::Ok;
        }
        if let Err(s) = self.me_fresh(func) {
            return s;
        }
        read(&self.model, out);
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            if self.state != FmiState::InitializationMode {
                self.state = FmiState::Error;
            }
            return self.report(GlueError::invalid(
                func,
                format!("{what} {i} = {} is not finite", out[i]),
            ));
        }
        Status::Ok
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Res {
        let n = self.table.state_count();
        self.me_read(Fmi2Fn::GetDerivatives, "derivatives", dx, n, |m, o| {
            m.derivatives(o)
        })
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Res {
        self.me_read(
            Fmi2Fn::GetEventIndicators,
            "event indicators",
            z,
            M::EVENT_INDICATORS,
            |m, o| m.event_indicators(o),
        )
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Res {
        let n = self.table.state_count();
        self.me_read(Fmi2Fn::GetContinuousStates, "states", x, n, |m, o| {
            m.continuous_states(o)
        })
    }

    /// The nominals need no evaluation (they are fixed): FMI 2.0 allows them before
    /// initialisation too, FMI 3.0 from Initialization Mode on (each standard's table).
    pub fn get_nominals(&mut self, x: &mut [f64]) -> Res {
        const F: Fmi2Fn = Fmi2Fn::GetNominalsOfContinuousStates;
        if let Err(s) = self.allowed(Fmi2Fn::GetNominalsOfContinuousStates) {
            return s;
        }
        if let Err(s) = self.me_count(F, "nominals", x.len(), self.table.state_count()) {
            return s;
        }
        self.model.nominals_of_continuous_states(x);
        if let Some(i) = x.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            return self.report(GlueError::invalid(
                F,
                format!("nominal {i} = {} is not positive and finite", x[i]),
            ));
        }
        Status::Ok
    }

    pub fn cancel_step(&mut self) -> Res {
        // Steps are synchronous: there is never one to cancel.
        match self.allowed(Fmi2Fn::CancelStep) {
            Err(s) => s,
            Ok(()) => Status::Ok,
        }
    }

    /// fmi2LastSuccessfulTime (kind 2) is the only Real status.
    pub fn get_real_status(&mut self, kind: i32) -> Result<f64, Res> {
        self.allowed(Fmi2Fn::GetRealStatus)?;
        if kind == 2 {
            // a failed step leaves the time where it was: the time is the last success
            Ok(self.clock.time)
        } else {
            Err(self.report(GlueError::NoStatus {
                func: Fmi2Fn::GetRealStatus.into(),
                why: format!("status kind {kind} has no Real value (only fmi2LastSuccessfulTime)"),
            }))
        }
    }
    /// fmi2Terminated (kind 3) is the only Boolean status.
    pub fn get_boolean_status(&mut self, kind: i32) -> Result<bool, Res> {
        self.allowed(Fmi2Fn::GetBooleanStatus)?;
        if kind == 3 {
            Ok(self.terminate_requested)
        } else {
            Err(self.report(GlueError::NoStatus {
                func: Fmi2Fn::GetBooleanStatus.into(),
                why: format!("status kind {kind} has no Boolean value (only fmi2Terminated)"),
            }))
        }
    }
    pub fn get_status_unsupported(&mut self, func: Fmi2Fn, kind: i32) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        self.report(GlueError::NoStatus {
            func: func.into(),
            why: format!(
                "status kind {kind} is not available: this FMU never runs a step asynchronously"
            ),
        })
    }

    /// Answers a function this FMU does not provide, after the state check.
    pub fn unsupported(&mut self, func: Fmi2Fn, why: &str) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        self.report(GlueError::Unsupported {
            func: func.into(),
            why: why.to_string(),
        })
    }

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            tag: self.tag,
            model: self.model.clone(),
            clock: self.clock,
            state: self.state,
            init_dirty: self.init_dirty,
            terminate_requested: self.terminate_requested,
        }
    }

    pub fn guid(&self) -> &str {
        &self.guid
    }

    pub fn tag(&self) -> [u8; 16] {
        self.tag
    }

    /// Checks a snapshot as untrusted input, before it replaces anything: its life-cycle
    /// state and clock agree with each other, every variable holds a value a set would
    /// accept (inputs and parameters: type, range, finiteness; every Real finite once
    /// initialised; Strings within [`MAX_STRING_BYTES`]), and the model's own check passes
    /// ([`FmuModel::check_restored`]; by default [`FmuModel::parameters_changed`] on a
    /// copy once initialised). `Err` says which value failed.
    pub fn check_snapshot(&self, s: &Snapshot<M>) -> Result<(), String> {
        if s.tag != self.tag {
            return Err("the state belongs to another model or interface version".into());
        }
        let initialised = match s.state {
            FmiState::Instantiated if !s.init_dirty => {
                return Err(
                    "life-cycle state Instantiated with the model marked initialised".into(),
                )
            }
            FmiState::Instantiated => false,
            // restored in initialisation mode, the model is initialised again from its
            // (checked) parameters and inputs before anything is read: what it computed
            // there (possibly non-finite, which fmi2ExitInitializationMode refuses) is
            // not trusted
            FmiState::InitializationMode => false,
            FmiState::StepComplete | FmiState::StepFailed
                if self.interface == Interface::ModelExchange =>
            {
                return Err(format!(
                    "life-cycle state {:?} is Co-Simulation's; this instance is Model Exchange",
                    s.state
                ))
            }
            FmiState::ContinuousTimeMode if self.interface == Interface::CoSimulation => {
                return Err(format!(
                    "life-cycle state {:?} is Model Exchange's; this instance is Co-Simulation",
                    s.state
                ))
            }
            FmiState::EventMode
                if self.interface == Interface::CoSimulation && !self.event_mode_used =>
            {
                return Err(format!(
                    "life-cycle state {:?} is Model Exchange's; this instance is Co-Simulation",
                    s.state
                ))
            }
            FmiState::StepComplete
            | FmiState::StepFailed
            | FmiState::EventMode
            | FmiState::ContinuousTimeMode
            | FmiState::Terminated
            | FmiState::Error => {
                if s.init_dirty {
                    return Err(format!(
                        "life-cycle state {:?} with the model marked uninitialised",
                        s.state
                    ));
                }
                true
            }
            other => {
                return Err(format!(
                    "life-cycle state {other:?}, which a saved state of this FMU never has"
                ))
            }
        };
        let cs = self.interface == Interface::CoSimulation;
        // FMI 2.0 ends a run in StepFailed (fmi2Discard); FMI 3.0 stays in Step Mode
        // with terminateSimulation; both may have terminated since
        let ends = s.state == FmiState::StepFailed
            || (s.state == FmiState::Terminated && cs)
            || (s.state == FmiState::StepComplete && cs && self.standard == Standard::Fmi3);
        if s.terminate_requested && !ends {
            return Err(format!(
                "a requested termination in life-cycle state {:?}",
                s.state
            ));
        }
        check_clock(&s.clock, s.state, self.interface)?;
        // an event a step stopped at waits for Event Mode: only an instance with Event Mode
        // can go on from it (another could neither step nor enter Event Mode)
        if s.model.event_pending() && !(cs && self.event_mode_used) {
            return Err(
                "the state holds an event waiting for Event Mode, and this instance was instantiated without eventModeUsed"
                    .into(),
            );
        }
        let table = self.table.shared();
        for v in table.iter() {
            check_restored_value(v, &s.model, initialised)?;
        }
        let time = initialised.then_some(s.clock.time);
        s.model
            .check_restored(time)
            .map_err(|e| format!("the model refuses it: {e}"))
    }

    /// Replaces the instance's state by `s` after [`Instance::check_snapshot`]; a refused
    /// snapshot leaves the instance as it was.
    pub fn restore(&mut self, s: &Snapshot<M>) -> Result<(), String> {
        self.check_snapshot(s)?;
        self.model = s.model.clone();
        self.clock = s.clock;
        self.state = s.state;
        self.init_dirty = s.init_dirty || s.state == FmiState::InitializationMode;
        self.terminate_requested = s.terminate_requested;
        self.me_dirty = true;
        Ok(())
    }

    /// Marks the instance unusable after a panic escaped the model.
    pub fn poison(&mut self, func: &str, what: &str) {
        self.state = FmiState::Fatal;
        let msg = format!("{func}: internal error (panic: {what}); the instance can only be freed");
        self.log(Status::Fatal, "logStatusFatal", &msg);
    }
}

/// What fmi2SetReal accepts for `v`: finite and inside the declared [min, max].
fn check_real<M>(v: &Variable<M>, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("'{}' = {x} is not finite", v.name));
    }
    if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
        return Err(format!(
            "'{}' = {x} is outside [{}, {}]",
            v.name,
            v.min.unwrap_or(f64::NEG_INFINITY),
            v.max.unwrap_or(f64::INFINITY)
        ));
    }
    Ok(())
}

/// What fmi2SetInteger accepts for `v`: inside the declared [min, max].
fn check_integer<M>(v: &Variable<M>, x: i32) -> Result<(), String> {
    let xf = x as f64;
    if v.min.is_some_and(|lo| xf < lo) || v.max.is_some_and(|hi| xf > hi) {
        return Err(format!(
            "'{}' = {x} is outside [{}, {}]",
            v.name,
            v.min.unwrap_or(i32::MIN as f64),
            v.max.unwrap_or(i32::MAX as f64)
        ));
    }
    Ok(())
}

/// What fmi2SetString accepts for `v`: at most [`MAX_STRING_BYTES`].
fn check_string<M>(v: &Variable<M>, x: &str) -> Result<(), String> {
    if x.len() > MAX_STRING_BYTES {
        return Err(format!(
            "'{}': a String of {} bytes is longer than the {MAX_STRING_BYTES} bytes accepted",
            v.name,
            x.len()
        ));
    }
    Ok(())
}

/// The value of `v` in a restored model, checked as a set would check it (inputs and
/// parameters) or for finiteness (other Reals, once initialised).
fn check_restored_value<M>(v: &Variable<M>, m: &M, initialised: bool) -> Result<(), String> {
    let settable = matches!(v.causality, Causality::Input | Causality::Parameter);
    match &v.access {
        Access::Real(g, _) => {
            let x = g(m);
            if settable {
                check_real(v, x)
            } else if initialised && !x.is_finite() {
                Err(format!("'{}' = {x} is not finite", v.name))
            } else {
                Ok(())
            }
        }
        Access::Integer(g, _) if settable => check_integer(v, g(m)),
        Access::String(g, _) => check_string(v, &g(m)),
        _ => Ok(()),
    }
}

/// A restored clock: times finite and ordered, the compensation term a rounding error,
/// and no time passed before initialisation.
fn check_clock(c: &Clock, st: FmiState, interface: Interface) -> Result<(), String> {
    let bad = |what: String| Err(format!("the clock is inconsistent: {what}"));
    if !c.start.is_finite() {
        return bad(format!("start time {} is not finite", c.start));
    }
    if let Some(stop) = c.stop {
        if stop.is_nan() || stop < c.start {
            return bad(format!("stop time {stop} is before start time {}", c.start));
        }
    }
    if !(c.time.is_finite() && c.time >= c.start) {
        return bad(format!("time {} is before start time {}", c.time, c.start));
    }
    if let (Some(stop), Interface::CoSimulation) = (c.stop, interface) {
        // fmi2DoStep lets the last step pass the stop time by STEP_TOL of its size (at most
        // the whole run) plus rounding
        let slack = c.tolerance(c.time - c.start);
        if c.time > stop + slack {
            return bad(format!("time {} is after stop time {stop}", c.time));
        }
    }
    let rounding = 4.0 * f64::EPSILON * c.time.abs().max(1.0);
    if !c.compensation.is_finite() || c.compensation.abs() > rounding {
        return bad(format!(
            "summation compensation {} is not a rounding error of {}",
            c.compensation, c.time
        ));
    }
    if st == FmiState::Instantiated && (c.time != c.start || c.compensation != 0.0) {
        return bad(format!(
            "time {} differs from start time {} before initialisation",
            c.time, c.start
        ));
    }
    Ok(())
}

fn article(causality: &str) -> String {
    match causality.as_bytes().first() {
        Some(b'a' | b'e' | b'i' | b'o' | b'u' | b'I') => format!("an {causality}"),
        _ => format!("a {causality}"),
    }
}

/// The first Real output or local that is not finite, described. A model that vouches for
/// all of them ([`FmuModel::computed_reals_finite`]) spares the walk over every getter.
fn first_non_finite_output<M: FmuModel>(table: &VariableTable<M>, m: &M) -> Option<String> {
    if m.computed_reals_finite() == Some(true) {
        return None;
    }
    table.computed_reals().find_map(|v| match &v.access {
        Access::Real(g, _) => {
            let x = g(m);
            (!x.is_finite()).then(|| format!("'{}' = {x}", v.name))
        }
        _ => None,
    })
}

/// The variable `vr` of type `ty`, or why not.
fn lookup<M>(
    table: &VariableTable<M>,
    func: Fmi2Fn,
    vr: u32,
    ty: BaseType,
) -> Result<&Variable<M>, GlueError> {
    match table.get(vr) {
        None => Err(GlueError::invalid(
            func,
            format!("unknown value reference {vr}"),
        )),
        Some(v) if v.base_type() != ty => Err(GlueError::invalid(
            func,
            format!(
                "value reference {vr} ('{}') is {}, not {}",
                v.name,
                article(v.base_type().name()),
                article(ty.name())
            ),
        )),
        Some(v) => Ok(v),
    }
}
