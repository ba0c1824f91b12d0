//! FMI 3.0's functions, its one table of the states each is allowed in, the core operation
//! each reaches, and its names for the core's states.
use super::Op;
use crate::lifecycle::{FmiState, Interface};

/// One cell is wider than the standard's lists on purpose: the counts
/// (fmi3GetNumberOfContinuousStates, fmi3GetNumberOfEventIndicators; Model Exchange only)
/// are listed for Instantiated and Event Mode, but fmi-rs's Model Exchange loop asks for
/// them in Continuous-Time Mode, so they are answered in every state but Fatal.
///
/// The FMI 3.0 functions whose allowed states the glue checks, and FMI 3.0's one table of
/// those states per interface (the "Allowed Function Calls" of each state in FMI 3.0 §2.3,
/// §3.2 and §4.2, for an FMU without clocks or configuration mode). An instance in the
/// core's Error state allows what Terminated allows (FMI 3.0: a call returning fmi3Error
/// leads to Terminated). The FMI 3.0 front end checks against this table, through
/// [`Fmi3Fn::of`] for the calls it hands to the core; fmu-check's FMI 3.0 sequences check it
/// against a table written separately from the standard's text.
macro_rules! fmi3_functions {
    ($($variant:ident $name:literal $cs:ident $me:ident,)*) => {
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub enum Fmi3Fn {
            $($variant,)*
        }

        impl Fmi3Fn {
            pub const ALL: &'static [Fmi3Fn] = &[$(Fmi3Fn::$variant,)*];

            pub const fn name(self) -> &'static str {
                match self {
                    $(Fmi3Fn::$variant => $name,)*
                }
            }

            /// The states of `interface` it is allowed in (0: not one of its functions).
            pub const fn states_in(self, interface: Interface) -> u16 {
                match (self, interface) {
                    $((Fmi3Fn::$variant, Interface::CoSimulation) => m3::$cs,)*
                    $((Fmi3Fn::$variant, Interface::ModelExchange) => m3::$me,)*
                }
            }
        }
    };
}

/// FMI 3.0's masks over the core's states (StepComplete is Step Mode, StepFailed the state
/// after a discarded step).
mod m3 {
    pub use crate::lifecycle::mask::*;
    use crate::lifecycle::FmiState as S;
    pub const TERMINATED: u16 = S::Terminated as u16;
    pub const ERROR: u16 = S::Error as u16;
    pub const STEP_FAILED: u16 = S::StepFailed as u16;
    pub const CS_GET: u16 = INIT | EVENT | STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR;
    pub const ME_GET3: u16 = INIT | EVENT | CONTINUOUS | TERMINATED | ERROR;
    /// fmi3Get{VariableType} in Instantiated too: the start values or those set (FMI 3.0).
    pub const CS_GET_VALUES: u16 = INSTANTIATED | CS_GET;
    /// fmi3GetFloat64 and fmi3SetFloat64 in Intermediate Update Mode too (StepInProgress),
    /// for the intermediate variables the host registered (checked per variable).
    pub const CS_GET_FLOAT: u16 = CS_GET_VALUES | STEP_IN_PROGRESS;
    pub const CS_SET_FLOAT: u16 = CS_SET | STEP_IN_PROGRESS;
    /// fmi3Reset: not from inside a step's intermediate update.
    pub const NOT_FATAL_NOT_INTERMEDIATE: u16 = NOT_FATAL & !STEP_IN_PROGRESS;
    pub const ME_GET_VALUES: u16 = INSTANTIATED | ME_GET3;
    pub const CS_SET: u16 = INSTANTIATED | INIT | EVENT | STEP_COMPLETE;
    pub const ME_SET_FLOAT: u16 = INSTANTIATED | INIT | EVENT | CONTINUOUS;
    pub const ME_SET_OTHER: u16 = INSTANTIATED | INIT | EVENT;
    /// The super state Initialized; not after an error (FMI 3.0: an error is Terminated).
    pub const CS_TERMINATE: u16 = EVENT | STEP_COMPLETE | STEP_FAILED;
    pub const ME_TERMINATE3: u16 = EVENT | CONTINUOUS;
    pub const CS_STATE: u16 = INSTANTIATED | CS_GET;
    pub const ME_STATE3: u16 = INSTANTIATED | ME_GET3;
    /// Step Mode and Intermediate Update Mode (the registered outputs only).
    pub const CS_OUTPUT_DERIVATIVES: u16 =
        STEP_COMPLETE | STEP_FAILED | TERMINATED | ERROR | STEP_IN_PROGRESS;
    pub const ME_DERIVATIVES: u16 = INIT | EVENT | CONTINUOUS | TERMINATED | ERROR;
    pub const CONFIGURATION_CS: u16 = INSTANTIATED | STEP_COMPLETE;
    pub const CONFIGURATION_ME: u16 = INSTANTIATED | EVENT;
}

fmi3_functions! {
    SetDebugLogging "fmi3SetDebugLogging" NOT_FATAL NOT_FATAL,
    EnterInitializationMode "fmi3EnterInitializationMode" INSTANTIATED INSTANTIATED,
    ExitInitializationMode "fmi3ExitInitializationMode" INIT INIT,
    EnterEventMode "fmi3EnterEventMode" STEP_COMPLETE CONTINUOUS,
    Terminate "fmi3Terminate" CS_TERMINATE ME_TERMINATE3,
    Reset "fmi3Reset" NOT_FATAL_NOT_INTERMEDIATE NOT_FATAL,
    GetFloat64 "fmi3GetFloat64" CS_GET_FLOAT ME_GET_VALUES,
    GetInt32 "fmi3GetInt32" CS_GET_VALUES ME_GET_VALUES,
    GetBoolean "fmi3GetBoolean" CS_GET_VALUES ME_GET_VALUES,
    GetString "fmi3GetString" CS_GET_VALUES ME_GET_VALUES,
    GetOther "fmi3Get" CS_GET_VALUES ME_GET_VALUES,
    SetFloat64 "fmi3SetFloat64" CS_SET_FLOAT ME_SET_FLOAT,
    SetInt32 "fmi3SetInt32" CS_SET ME_SET_OTHER,
    SetBoolean "fmi3SetBoolean" CS_SET ME_SET_OTHER,
    SetString "fmi3SetString" CS_SET ME_SET_OTHER,
    SetOther "fmi3Set" CS_SET ME_SET_OTHER,
    GetClock "fmi3GetClock" NONE NONE,
    SetClock "fmi3SetClock" NONE NONE,
    GetNumberOfVariableDependencies "fmi3GetNumberOfVariableDependencies" CS_STATE ME_STATE3,
    GetVariableDependencies "fmi3GetVariableDependencies" CS_STATE ME_STATE3,
    GetFmuState "fmi3GetFMUState" CS_STATE ME_STATE3,
    SetFmuState "fmi3SetFMUState" CS_STATE ME_STATE3,
    FreeFmuState "fmi3FreeFMUState" CS_STATE ME_STATE3,
    SerializedFmuStateSize "fmi3SerializedFMUStateSize" CS_STATE ME_STATE3,
    SerializeFmuState "fmi3SerializeFMUState" CS_STATE ME_STATE3,
    DeserializeFmuState "fmi3DeserializeFMUState" CS_STATE ME_STATE3,
    GetDirectionalDerivative "fmi3GetDirectionalDerivative" CS_GET ME_GET3,
    GetAdjointDerivative "fmi3GetAdjointDerivative" CS_GET ME_GET3,
    EnterConfigurationMode "fmi3EnterConfigurationMode" CONFIGURATION_CS CONFIGURATION_ME,
    ExitConfigurationMode "fmi3ExitConfigurationMode" NONE NONE,
    IntervalsAndShifts "fmi3Get/Set Interval/Shift" NONE NONE,
    EvaluateDiscreteStates "fmi3EvaluateDiscreteStates" NONE EVENT,
    UpdateDiscreteStates "fmi3UpdateDiscreteStates" EVENT EVENT,
    EnterContinuousTimeMode "fmi3EnterContinuousTimeMode" NONE EVENT,
    CompletedIntegratorStep "fmi3CompletedIntegratorStep" NONE CONTINUOUS,
    SetTime "fmi3SetTime" NONE CONTINUOUS,
    SetContinuousStates "fmi3SetContinuousStates" NONE CONTINUOUS,
    GetContinuousStateDerivatives "fmi3GetContinuousStateDerivatives" NONE ME_DERIVATIVES,
    GetEventIndicators "fmi3GetEventIndicators" NONE ME_DERIVATIVES,
    GetContinuousStates "fmi3GetContinuousStates" NONE ME_DERIVATIVES,
    GetNominalsOfContinuousStates "fmi3GetNominalsOfContinuousStates" NONE ME_DERIVATIVES,
    GetNumberOfEventIndicators "fmi3GetNumberOfEventIndicators" NONE NOT_FATAL,
    GetNumberOfContinuousStates "fmi3GetNumberOfContinuousStates" NONE NOT_FATAL,
    EnterStepMode "fmi3EnterStepMode" EVENT NONE,
    GetOutputDerivatives "fmi3GetOutputDerivatives" CS_OUTPUT_DERIVATIVES NONE,
    DoStep "fmi3DoStep" STEP_COMPLETE NONE,
    ActivateModelPartition "fmi3ActivateModelPartition" NONE NONE,
}

impl Fmi3Fn {
    /// The FMI 3.0 function through which a host reaches the core operation `f` (the
    /// core's checks and messages name the FMI 3.0 function and use this table); `None`
    /// for FMI 2.0 functions FMI 3.0 does not have (the asynchronous status queries,
    /// fmi2CancelStep, fmi2SetRealInputDerivatives), which no FMI 3.0 instance reaches.
    pub const fn of(f: Op) -> Option<Fmi3Fn> {
        use Op as F;
        Some(match f {
            F::SetDebugLogging => Fmi3Fn::SetDebugLogging,
            F::SetupExperiment | F::EnterInitializationMode => Fmi3Fn::EnterInitializationMode,
            F::ExitInitializationMode => Fmi3Fn::ExitInitializationMode,
            F::Terminate => Fmi3Fn::Terminate,
            F::Reset => Fmi3Fn::Reset,
            F::GetReal => Fmi3Fn::GetFloat64,
            F::GetInteger => Fmi3Fn::GetInt32,
            F::GetBoolean => Fmi3Fn::GetBoolean,
            F::GetString => Fmi3Fn::GetString,
            F::SetReal => Fmi3Fn::SetFloat64,
            F::SetInteger => Fmi3Fn::SetInt32,
            F::SetBoolean => Fmi3Fn::SetBoolean,
            F::SetString => Fmi3Fn::SetString,
            F::GetFmuState => Fmi3Fn::GetFmuState,
            F::SetFmuState => Fmi3Fn::SetFmuState,
            F::FreeFmuState => Fmi3Fn::FreeFmuState,
            F::SerializedFmuStateSize => Fmi3Fn::SerializedFmuStateSize,
            F::SerializeFmuState => Fmi3Fn::SerializeFmuState,
            F::DeSerializeFmuState => Fmi3Fn::DeserializeFmuState,
            F::GetDirectionalDerivative => Fmi3Fn::GetDirectionalDerivative,
            F::SetRealInputDerivatives
            | F::CancelStep
            | F::GetStatus
            | F::GetRealStatus
            | F::GetIntegerStatus
            | F::GetBooleanStatus
            | F::GetStringStatus => return None,
            F::GetRealOutputDerivatives => Fmi3Fn::GetOutputDerivatives,
            F::DoStep => Fmi3Fn::DoStep,
            F::EnterEventMode => Fmi3Fn::EnterEventMode,
            F::NewDiscreteStates => Fmi3Fn::UpdateDiscreteStates,
            F::EnterContinuousTimeMode => Fmi3Fn::EnterContinuousTimeMode,
            F::CompletedIntegratorStep => Fmi3Fn::CompletedIntegratorStep,
            F::SetTime => Fmi3Fn::SetTime,
            F::SetContinuousStates => Fmi3Fn::SetContinuousStates,
            F::GetEventIndicators => Fmi3Fn::GetEventIndicators,
            F::GetContinuousStates => Fmi3Fn::GetContinuousStates,
            F::GetDerivatives => Fmi3Fn::GetContinuousStateDerivatives,
            F::GetNominalsOfContinuousStates => Fmi3Fn::GetNominalsOfContinuousStates,
        })
    }
}

/// The states FmiState can be in, as the FMI 3.0 state names (for messages).
pub fn state_name(s: FmiState) -> &'static str {
    match s {
        FmiState::Instantiated => "Instantiated",
        FmiState::InitializationMode => "Initialization Mode",
        FmiState::StepComplete => "Step Mode",
        FmiState::StepFailed => "Step Mode after a discarded step",
        FmiState::EventMode => "Event Mode",
        FmiState::ContinuousTimeMode => "Continuous-Time Mode",
        FmiState::Terminated => "Terminated",
        FmiState::Error => "Error",
        FmiState::Fatal => "Fatal",
        FmiState::StepInProgress => "Intermediate Update Mode",
        FmiState::StepCanceled => "Step Mode",
    }
}

// --- modelDescription.xml (FMI 3.0) -------------------------------------------------------
