//! The life cycle every instance shares, whatever its standard: the states (as bits, so a
//! function's allowed set is a mask), the standard and interface an instance serves, the
//! masks the standards' tables are written in, and the clock of simulated time. A leaf:
//! it imports nothing of the crate.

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

/// Relative part of the communication-point tolerance (times the step size).
const STEP_TOL: f64 = 1e-6;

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
    pub(crate) fn new() -> Self {
        Clock {
            start: 0.0,
            stop: None,
            time: 0.0,
            compensation: 0.0,
        }
    }
    pub(crate) fn advance(&mut self, h: f64) {
        let y = h - self.compensation;
        let t = self.time + y;
        self.compensation = (t - self.time) - y;
        self.time = t;
    }
    pub(crate) fn tolerance(&self, h: f64) -> f64 {
        STEP_TOL * h.abs() + 8.0 * f64::EPSILON * self.time.abs().max(1.0)
    }
}
