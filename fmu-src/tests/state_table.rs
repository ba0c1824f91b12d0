//! The glue's one table of allowed states per FMI 2.0 function (`Op::states`) against
//! the conformance oracle's, which fmu-check wrote from the standard sharing no code with the
//! glue: the same answer for every function in every state a synchronous FMU can be in.
use fmu_check::oracle::{allowed, allowed_me, Func, Ls, MeFunc, MeLs};
use fmu_src::lifecycle::{FmiState, Interface};
use fmu_src::ops::Op;

fn oracle_row(f: Op) -> Func {
    use Op::*;
    match f {
        SetDebugLogging => Func::SetDebugLogging,
        SetupExperiment => Func::SetupExperiment,
        EnterInitializationMode => Func::EnterInit,
        ExitInitializationMode => Func::ExitInit,
        Terminate => Func::Terminate,
        Reset => Func::Reset,
        GetReal | GetInteger | GetBoolean | GetString => Func::Get,
        SetReal | SetInteger | SetBoolean | SetString => Func::Set,
        GetFmuState
        | SetFmuState
        | FreeFmuState
        | SerializedFmuStateSize
        | SerializeFmuState
        | DeSerializeFmuState => Func::State,
        GetDirectionalDerivative => Func::DirectionalDerivative,
        SetRealInputDerivatives => Func::SetInputDerivatives,
        GetRealOutputDerivatives => Func::GetOutputDerivatives,
        DoStep => Func::DoStep,
        CancelStep => Func::CancelStep,
        GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
            Func::Status
        }
        // Model Exchange's own: never in a Co-Simulation instance (the CancelStep row of a
        // synchronous FMU is the one that allows nothing)
        EnterEventMode
        | NewDiscreteStates
        | EnterContinuousTimeMode
        | CompletedIntegratorStep
        | SetTime
        | SetContinuousStates
        | GetEventIndicators
        | GetContinuousStates
        | GetDerivatives
        | GetNominalsOfContinuousStates => Func::CancelStep,
    }
}

fn oracle_me_row(f: Op) -> MeFunc {
    use Op::*;
    match f {
        SetDebugLogging => MeFunc::SetDebugLogging,
        SetupExperiment => MeFunc::SetupExperiment,
        EnterInitializationMode => MeFunc::EnterInit,
        ExitInitializationMode => MeFunc::ExitInit,
        Terminate => MeFunc::Terminate,
        Reset => MeFunc::Reset,
        GetReal | GetInteger | GetBoolean | GetString => MeFunc::Get,
        SetReal => MeFunc::SetReal,
        SetInteger | SetBoolean | SetString => MeFunc::SetOther,
        GetFmuState
        | SetFmuState
        | FreeFmuState
        | SerializedFmuStateSize
        | SerializeFmuState
        | DeSerializeFmuState => MeFunc::State,
        GetDirectionalDerivative => MeFunc::DirectionalDerivative,
        SetRealInputDerivatives
        | GetRealOutputDerivatives
        | DoStep
        | CancelStep
        | GetStatus
        | GetRealStatus
        | GetIntegerStatus
        | GetBooleanStatus
        | GetStringStatus => MeFunc::CoSimulationOnly,
        EnterEventMode => MeFunc::EnterEventMode,
        NewDiscreteStates => MeFunc::NewDiscreteStates,
        EnterContinuousTimeMode => MeFunc::EnterContinuousTimeMode,
        CompletedIntegratorStep => MeFunc::CompletedIntegratorStep,
        SetTime => MeFunc::SetTime,
        SetContinuousStates => MeFunc::SetContinuousStates,
        GetEventIndicators | GetContinuousStates => MeFunc::GetStatesOrIndicators,
        GetDerivatives => MeFunc::GetDerivatives,
        GetNominalsOfContinuousStates => MeFunc::GetNominals,
    }
}

#[test]
fn the_glue_and_the_oracle_allow_the_same_model_exchange_calls() {
    let states = [
        (FmiState::Instantiated, MeLs::Instantiated),
        (FmiState::InitializationMode, MeLs::Init),
        (FmiState::EventMode, MeLs::Event),
        (FmiState::ContinuousTimeMode, MeLs::Continuous),
        (FmiState::Terminated, MeLs::Terminated),
        (FmiState::Error, MeLs::Error),
        (FmiState::Fatal, MeLs::Fatal),
    ];
    for &f in Op::ALL {
        for (glue, oracle) in states {
            assert_eq!(
                f.fmi2_states_in(Interface::ModelExchange) & glue as u16 != 0,
                allowed_me(oracle_me_row(f), oracle),
                "{} in {glue:?}",
                f.fmi2_name()
            );
        }
    }
}

#[test]
fn the_glue_and_the_oracle_allow_the_same_calls() {
    let states = [
        (FmiState::Instantiated, Ls::Instantiated),
        (FmiState::InitializationMode, Ls::Init),
        (FmiState::StepComplete, Ls::StepComplete),
        (FmiState::StepFailed, Ls::StepFailed),
        (FmiState::Terminated, Ls::Terminated),
        (FmiState::Error, Ls::Error),
        (FmiState::Fatal, Ls::Fatal),
    ];
    let mut names = std::collections::HashSet::new();
    for &f in Op::ALL {
        assert!(
            f.fmi2_name().starts_with("fmi2") && names.insert(f.fmi2_name()),
            "{f:?}"
        );
        for (glue, oracle) in states {
            assert_eq!(
                f.fmi2_states() & glue as u16 != 0,
                allowed(oracle_row(f), oracle),
                "{} in {glue:?}",
                f.fmi2_name()
            );
        }
    }
    assert_eq!(names.len(), 40);
}
