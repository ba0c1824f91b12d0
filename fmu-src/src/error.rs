//! The glue's error type: why a call was refused or failed, as data, before it becomes a
//! status and a log line. The core builds these; [`crate::instance::Instance::report`]
//! turns one into its status and its message, naming the function as the instance's
//! standard does (fmi2DoStep or fmi3DoStep, "state StepComplete" or "Step Mode").
use crate::lifecycle::{FmiState, Interface, Standard};
use crate::model::{ModelError, Status};
use crate::ops::fmi3::{state_name, Fmi3Fn};
use crate::ops::Op;

/// The function a refusal is about: one of the core's operations (named per standard), or
/// a function only FMI 3.0 has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    Core(Op),
    Fmi3(Fmi3Fn),
}

impl Func {
    /// Its C name in `standard`.
    pub fn name(self, standard: Standard) -> &'static str {
        match (self, standard) {
            (Func::Core(f), Standard::Fmi2) => f.fmi2_name(),
            (Func::Core(f), Standard::Fmi3) => match Fmi3Fn::of(f) {
                Some(f3) => f3.name(),
                // no FMI 3.0 instance reaches the FMI 2.0-only functions
                None => {
                    debug_assert!(false, "{} has no FMI 3.0 counterpart", f.fmi2_name());
                    f.fmi2_name()
                }
            },
            (Func::Fmi3(f), _) => f.name(),
        }
    }
}

impl From<Op> for Func {
    fn from(f: Op) -> Func {
        Func::Core(f)
    }
}

impl From<Fmi3Fn> for Func {
    fn from(f: Fmi3Fn) -> Func {
        Func::Fmi3(f)
    }
}

/// Why the glue refused or failed a call. A refusal (illegal call, other interface,
/// invalid argument, unsupported, no status) changes nothing, except where the caller
/// documents otherwise (a step whose result is not finite is rolled back into the error
/// state); `Model` carries the model's own status and the caller applies the state change
/// FMI prescribes for it; `Ended` is a step that completed and ended the run.
#[derive(Debug, Clone, PartialEq)]
pub enum GlueError {
    /// The function is not allowed in the instance's current state.
    IllegalCall { func: Func, state: FmiState },
    /// The function belongs to the other interface.
    NotInInterface { func: Func, interface: Interface },
    /// An argument the standard or the description rules out (a NULL pointer, a count
    /// that does not match, NaN, a time that does not fit, an unknown reference, a value
    /// out of range or of a variable that cannot be set now).
    Invalid { func: Func, why: String },
    /// The model refused the request or failed; its status is the model's.
    Model { func: Func, error: ModelError },
    /// The function exists, but this FMU does not provide it.
    Unsupported { func: Func, why: String },
    /// A status query this FMU has no value for (fmi2Discard).
    NoStatus { func: Func, why: String },
    /// The model ended the simulation in a step (FMI 2.0: fmi2Discard, then fmi2Terminated
    /// answers true; FMI 3.0 reports it as terminateSimulation instead).
    Ended { func: Func, why: String },
}

impl GlueError {
    pub fn invalid(func: impl Into<Func>, why: impl Into<String>) -> GlueError {
        GlueError::Invalid {
            func: func.into(),
            why: why.into(),
        }
    }

    pub fn model(func: impl Into<Func>, error: ModelError) -> GlueError {
        GlueError::Model {
            func: func.into(),
            error,
        }
    }

    /// The status the call returns.
    pub fn status(&self) -> Status {
        match self {
            GlueError::Model { error, .. } => error.status(),
            GlueError::NoStatus { .. } | GlueError::Ended { .. } => Status::Discard,
            _ => Status::Error,
        }
    }

    /// The message logged, in `standard`'s names.
    pub fn message(&self, standard: Standard) -> String {
        match self {
            GlueError::IllegalCall { func, state } => {
                let name = func.name(standard);
                match standard {
                    Standard::Fmi2 => {
                        format!("{name}: Illegal call sequence (not allowed in state {state:?}).")
                    }
                    Standard::Fmi3 => format!(
                        "{name}: Illegal call sequence (not allowed in {}).",
                        state_name(*state)
                    ),
                }
            }
            GlueError::NotInInterface { func, interface } => {
                let name = func.name(standard);
                let i = interface.name();
                match standard {
                    Standard::Fmi2 => format!(
                        "{name}: not a function of {i}, which this instance was instantiated for"
                    ),
                    Standard::Fmi3 => format!(
                        "{name}: not supported in {i}, which this instance was instantiated for"
                    ),
                }
            }
            GlueError::Invalid { func, why }
            | GlueError::NoStatus { func, why }
            | GlueError::Ended { func, why } => {
                format!("{}: {why}", func.name(standard))
            }
            GlueError::Model { func, error } => format!("{}: {error}", func.name(standard)),
            GlueError::Unsupported { func, why } => {
                format!("{} is not supported: {why}", func.name(standard))
            }
        }
    }
}

/// The C name in `standard` of the function FMI 2.0 calls `c_name` (other names as they
/// are).
pub fn name_in(c_name: &'static str, standard: Standard) -> &'static str {
    match (standard, Op::by_fmi2_name(c_name)) {
        (Standard::Fmi3, Some(f)) => Func::from(f).name(standard),
        _ => c_name,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_function_as_the_standard_does() {
        let e = GlueError::IllegalCall {
            func: Op::DoStep.into(),
            state: FmiState::EventMode,
        };
        assert_eq!(e.status(), Status::Error);
        assert_eq!(
            e.message(Standard::Fmi2),
            "fmi2DoStep: Illegal call sequence (not allowed in state EventMode)."
        );
        assert_eq!(
            e.message(Standard::Fmi3),
            "fmi3DoStep: Illegal call sequence (not allowed in Event Mode)."
        );
        let e = GlueError::invalid(Op::GetReal, "unknown value reference 7");
        assert_eq!(
            e.message(Standard::Fmi3),
            "fmi3GetFloat64: unknown value reference 7"
        );
        let e = GlueError::model(Op::DoStep, ModelError::Discard("too far".into()));
        assert_eq!(e.status(), Status::Discard);
        let e = GlueError::NoStatus {
            func: Op::GetRealStatus.into(),
            why: "no value".into(),
        };
        assert_eq!(e.status(), Status::Discard);
    }
}
