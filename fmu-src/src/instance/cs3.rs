//! FMI 3.0 Co-Simulation's part of an instance: event mode, early return and the host's
//! intermediate-update callback (which `fmi3::step` drives).
use std::rc::Rc;

/// What an intermediate update tells the host (fmi3IntermediateUpdateCallback's arguments;
/// `intermediateVariableGetAllowed` and `intermediateStepFinished` are always true here).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntermediateCall {
    /// `intermediateUpdateTime` (s).
    pub time: f64,
    /// `intermediateVariableSetRequested`: the host may set the inputs it registered.
    pub may_set_inputs: bool,
    /// `canReturnEarly`.
    pub may_return_early: bool,
}

/// The host's intermediate-update callback: it answers (`earlyReturnRequested`,
/// `earlyReturnTime`). Shared, so the driver calls it with no borrow of the instance alive.
pub type IntermediateUpdate = Rc<dyn Fn(IntermediateCall) -> (bool, f64)>;

/// FMI 3.0 Co-Simulation's part of an instance, fixed at instantiation except the access
/// of the intermediate update in progress.
pub struct Cs3 {
    /// The host handles events (`eventModeUsed`): initialisation ends in Event Mode and
    /// fmi3EnterStepMode leads to Step Mode.
    pub(crate) event_mode_used: bool,
    /// The host allows early return (`earlyReturnAllowed`).
    pub(crate) early_return_allowed: bool,
    /// The host's intermediate-update callback, if it gave one and the model provides
    /// intermediate updates.
    pub(crate) hook: Option<IntermediateUpdate>,
    /// The variables the host registered for Intermediate Update Mode
    /// (`requiredIntermediateVariables`), each an intermediate variable of the table.
    pub(crate) intermediate_vrs: Vec<u32>,
    /// In Intermediate Update Mode: (`intermediateVariableGetAllowed`,
    /// `intermediateVariableSetRequested`) of the callback in progress.
    pub(crate) intermediate_access: (bool, bool),
}

impl Cs3 {
    pub(crate) fn new(event_mode_used: bool) -> Cs3 {
        Cs3 {
            event_mode_used,
            early_return_allowed: false,
            hook: None,
            intermediate_vrs: Vec::new(),
            intermediate_access: (false, false),
        }
    }
}
