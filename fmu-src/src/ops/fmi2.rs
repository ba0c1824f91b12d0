//! FMI 2.0's names for the core's operations and its table of the states each is allowed
//! in, per interface (FMI 2.0 §4.2.4 for Co-Simulation, §3.2.3 for Model Exchange; `NONE`:
//! not a function of that interface). The glue's checks (`Instance::allowed`) and the C ABI
//! read it from here.
use super::Op;
use crate::lifecycle::{mask, Interface};

macro_rules! fmi2_functions {
    ($($variant:ident $name:literal $cs:ident $me:ident,)*) => {
        impl Op {
            /// Its FMI 2.0 C name.
            pub const fn fmi2_name(self) -> &'static str {
                match self {
                    $(Op::$variant => $name,)*
                }
            }

            /// The operation of FMI 2.0 C name `name`.
            pub fn by_fmi2_name(name: &str) -> Option<Op> {
                match name {
                    $($name => Some(Op::$variant),)*
                    _ => None,
                }
            }

            /// The FMI 2.0 Co-Simulation states it is allowed in, as a mask of
            /// [`crate::lifecycle::FmiState`] bits.
            pub const fn fmi2_states(self) -> u16 {
                self.fmi2_states_in(Interface::CoSimulation)
            }

            /// The FMI 2.0 states of `interface` it is allowed in (0: not one of its
            /// functions).
            pub const fn fmi2_states_in(self, interface: Interface) -> u16 {
                match (self, interface) {
                    $((Op::$variant, Interface::CoSimulation) => mask::$cs,)*
                    $((Op::$variant, Interface::ModelExchange) => mask::$me,)*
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
