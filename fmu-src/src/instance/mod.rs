//! One FMU instance: the version-neutral core around a model. FMI 2.0 and FMI 3.0,
//! Co-Simulation and Model Exchange, share it; each standard has its table of allowed states.
//!
//! Everything here is safe Rust; [`crate::ffi`] turns C pointers into the slices and
//! strings these methods take. Every method checks that it is allowed in the current
//! state, validates its arguments completely before changing anything (a refused call
//! loses nothing), and reports through the instance's logger.
use crate::describe::guid_with;
use crate::error::{name_in, Func, GlueError};
use crate::lifecycle::{Clock, FmiState, Interface, Standard};
use crate::logging::{categories, LogSink};
use crate::model::{EarlyStep, EventUpdate, FmuModel, Log, ModelError, Status, StepEnd};
use crate::ops::Op;
use crate::state::{self, Snapshot};
use crate::variables::{Access, BaseType, Deps, TableHandle, Variable, VariableTable};
use model_description::{Causality, Variability};

pub mod cs3;
mod derivatives;
mod model_exchange;
mod snapshot;
mod step;
mod values;

use cs3::Cs3;

use step::first_non_finite_output;

/// The longest String value a host can set (bytes of UTF-8); longer ones are refused,
/// so a host cannot make an instance hold unbounded memory through a parameter.
pub const MAX_STRING_BYTES: usize = 64 * 1024;
/// The longest instance name accepted by fmi2Instantiate (bytes).
pub const MAX_NAME_BYTES: usize = 4096;
/// The longest resource location accepted by fmi2Instantiate (bytes).
pub const MAX_RESOURCE_LOCATION_BYTES: usize = 64 * 1024;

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
    pub(crate) layout: Option<std::sync::Arc<crate::variables::arrays::Layout>>,
    /// Co-Simulation or Model Exchange, fixed at instantiation.
    pub(crate) interface: Interface,
    /// Model Exchange: time, states or inputs changed since the model last evaluated.
    pub(crate) me_dirty: bool,
    /// FMI 3.0 Co-Simulation's part: event mode, early return, intermediate update.
    pub(crate) cs3: Option<Cs3>,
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
        const FUNC: &str = "fmi2Instantiate";
        check_names(FUNC, name, resource_location.as_deref())?;
        if !is_cosimulation && !M::MODEL_EXCHANGE {
            return Err(format!(
                "{FUNC}: {} supports Co-Simulation only (fmuType = fmi2CoSimulation)",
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
                "{FUNC}: GUID {guid_given} does not match this binary's {expected}; the modelDescription.xml is from another build"
            ));
        }
        Ok(Self::build(
            (name, resource_location, logging_on, sink),
            table,
            expected,
            Standard::Fmi2,
            interface,
        ))
    }

    /// The instance, its arguments checked: (name, resource location, logging, sink) from
    /// the host, `id` the GUID or instantiation token its snapshots are tagged with.
    pub(crate) fn build(
        (name, resource_location, logging_on, sink): (&str, Option<String>, bool, LogSink),
        table: TableHandle<M>,
        id: String,
        standard: Standard,
        interface: Interface,
    ) -> Self {
        let cats = categories::<M>();
        Instance {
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
            tag: state::tag_of(&id),
            guid: id,
            table,
            standard,
            layout: None,
            interface,
            me_dirty: true,
            cs3: None,
        }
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

    /// Logs `msg`. With debug logging on and the category enabled, everything reaches the
    /// host. With it off, FMI 2.0's warnings and worse still do (FMI 2.0.4 §2.1.3: the
    /// FMU calls the logger, the host decides what to show), but FMI 3.0's errors only
    /// (FMI 3.0 §2.3.1: with loggingOn = fmi3False logMessage must not be called, except,
    /// in 3.0.2's words, for fmi3Error and fmi3Fatal).
    pub fn log(&mut self, status: Status, category: &str, msg: &str) {
        let always = match self.standard {
            Standard::Fmi3 => status == Status::Error || status == Status::Fatal,
            _ => status >= Status::Warning && status != Status::Pending,
        };
        if always || (self.logging_on && self.category_on(category)) {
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
    fn trace_call(&mut self, func: Op, args: impl FnOnce() -> String) {
        let name = Func::from(func).name(self.standard);
        self.trace(|| format!("{name}({})", args()));
    }

    /// `Err(status)` when `func` is not allowed now ([`Op::fmi2_states_in`]; an FMI 3.0
    /// instance checks FMI 3.0's table for the FMI 3.0 function that reaches it).
    pub fn allowed(&mut self, func: Op) -> Result<(), Res> {
        let states = match (self.standard, crate::ops::fmi3::Fmi3Fn::of(func)) {
            (Standard::Fmi3, Some(f3)) => f3.states_in(self.interface),
            (Standard::Fmi3, None) => 0,
            (Standard::Fmi2, _) => func.fmi2_states_in(self.interface),
        };
        self.allowed_in(func.into(), states)
    }

    /// `Err(status)` when the FMI 3.0 function `func` is not allowed now (FMI 3.0's table,
    /// [`crate::ops::fmi3::Fmi3Fn::states_in`]).
    pub fn allowed3(&mut self, func: crate::ops::fmi3::Fmi3Fn) -> Result<(), Res> {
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
    fn model_failed(&mut self, func: Op, e: &ModelError, during_step: bool) -> Res {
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
        if let Err(s) = self.allowed(Op::SetDebugLogging) {
            return s;
        }
        let mut idx = Vec::with_capacity(cats.len());
        for c in cats {
            match self.category_names.iter().position(|n| n == c) {
                Some(i) => idx.push(i),
                None => {
                    let valid = self.category_names.join(", ");
                    return self.report(GlueError::invalid(
                        Op::SetDebugLogging,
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
        if let Err(s) = self.allowed(Op::SetupExperiment) {
            return s;
        }
        if !start.is_finite() {
            return self.report(GlueError::invalid(
                Op::SetupExperiment,
                format!("startTime {start} is not finite"),
            ));
        }
        if let Some(t) = stop {
            if t.is_nan() || t < start {
                return self.report(GlueError::invalid(
                    Op::SetupExperiment,
                    format!("stopTime {t} is before startTime {start}"),
                ));
            }
        }
        if let Some(tol) = tolerance {
            if !(tol.is_finite() && tol > 0.0) {
                return self.report(GlueError::invalid(
                    Op::SetupExperiment,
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
        if let Err(s) = self.allowed(Op::EnterInitializationMode) {
            return s;
        }
        self.state = FmiState::InitializationMode;
        self.init_dirty = true;
        Status::Ok
    }

    fn ensure_initialized(&mut self, func: Op) -> Result<(), Res> {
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
    fn me_fresh(&mut self, func: Op) -> Result<(), Res> {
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
        if let Err(s) = self.allowed(Op::ExitInitializationMode) {
            return s;
        }
        if let Err(s) = self.me_fresh(Op::ExitInitializationMode) {
            return s;
        }
        if let Some(bad) = first_non_finite_output(&self.table, &self.model) {
            return self.report(GlueError::invalid(Op::ExitInitializationMode, bad));
        }
        self.state = match self.interface {
            Interface::CoSimulation if self.event_mode_used() => FmiState::EventMode,
            Interface::CoSimulation => FmiState::StepComplete,
            Interface::ModelExchange => FmiState::EventMode,
        };
        Status::Ok
    }

    pub fn terminate(&mut self) -> Res {
        if let Err(s) = self.allowed(Op::Terminate) {
            return s;
        }
        self.state = FmiState::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Res {
        if let Err(s) = self.allowed(Op::Reset) {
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

    pub fn get_status_unsupported(&mut self, func: Op, kind: i32) -> Res {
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
    pub fn unsupported(&mut self, func: Op, why: &str) -> Res {
        if let Err(s) = self.allowed(func) {
            return s;
        }
        self.report(GlueError::Unsupported {
            func: func.into(),
            why: why.to_string(),
        })
    }

    /// Marks the instance unusable after a panic escaped the model.
    pub fn poison(&mut self, func: &str, what: &str) {
        self.state = FmiState::Fatal;
        let msg = format!("{func}: internal error (panic: {what}); the instance can only be freed");
        self.log(Status::Fatal, "logStatusFatal", &msg);
    }
}

/// The instance name and resource location a host gives `func`: a name, neither longer
/// than accepted.
pub(crate) fn check_names(
    func: &str,
    name: &str,
    resource_location: Option<&str>,
) -> Result<(), String> {
    if name.is_empty() {
        return Err(format!("{func}: instanceName is empty"));
    }
    if name.len() > MAX_NAME_BYTES {
        return Err(format!(
            "{func}: instanceName of {} bytes is longer than the {MAX_NAME_BYTES} bytes accepted",
            name.len()
        ));
    }
    if let Some(r) = resource_location {
        if r.len() > MAX_RESOURCE_LOCATION_BYTES {
            return Err(format!(
                "{func}: fmuResourceLocation of {} bytes is longer than the {MAX_RESOURCE_LOCATION_BYTES} bytes accepted",
                r.len()
            ));
        }
    }
    Ok(())
}
