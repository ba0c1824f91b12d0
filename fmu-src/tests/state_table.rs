//! The glue's one table of allowed states per FMI 2.0 function (`Fmi2Fn::states`) against
//! the conformance oracle's, which fmu-check wrote from the standard sharing no code with the
//! glue: the same answer for every function in every state a synchronous FMU can be in.
use fmu_check::oracle::{allowed, Func, Ls};
use fmu_src::instance::{Fmi2Fn, FmiState};

fn oracle_row(f: Fmi2Fn) -> Func {
    use Fmi2Fn::*;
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
    for &f in Fmi2Fn::ALL {
        assert!(
            f.name().starts_with("fmi2") && names.insert(f.name()),
            "{f:?}"
        );
        for (glue, oracle) in states {
            assert_eq!(
                f.states() & glue as u16 != 0,
                allowed(oracle_row(f), oracle),
                "{} in {glue:?}",
                f.name()
            );
        }
    }
    assert_eq!(names.len(), 30);
}
