//! Where an instance's log lines go and the categories a host can enable: the standard
//! ones (with FMI 2.0's names, which FMI 3.0 shares) and each model's own.
use crate::model::{FmuModel, Status};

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

/// All log categories of model `M`: the standard ones and the model's own.
pub fn categories<M: FmuModel>() -> Vec<(&'static str, &'static str)> {
    let mut c: Vec<_> = STANDARD_CATEGORIES.to_vec();
    c.extend_from_slice(M::info().log_categories);
    c
}
