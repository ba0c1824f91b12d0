//! The FMI 3.0 front end's safe part: how the model's table appears in FMI 3.0 (scalars,
//! and arrays for the families `name[1]…name[n]`), FMI 3.0's one table of allowed states
//! per function, and `modelDescription.xml` for FMI 3.0. The version-neutral core
//! ([`crate::instance::Instance`]) does the work; [`crate::ffi::fmi3`] is the C ABI.
//!
//! What FMI 3.0 adds and this front end answers "not supported" (with the matching flags):
//! Scheduled Execution (`fmi3InstantiateScheduledExecution` returns NULL), clocks, structural
//! parameters and configuration mode, per-element dependencies
//! (`fmi3GetVariableDependencies`), `fmi3EvaluateDiscreteStates`
//! (`providesEvaluateDiscreteStates="false"`). Types without variables here (Float32,
//! the 8/16/64-bit integers, UInt32, Binary) are refused as for any unknown reference.
//!
//! Output derivatives follow the model: `maxOutputDerivativeOrder` is
//! [`crate::FmuModel::MAX_OUTPUT_DERIVATIVE_ORDER`] and fmi3GetOutputDerivatives answers what
//! fmi2GetRealOutputDerivatives does, a value per element of an array.
//!
//! Early return and intermediate update follow the model: `mightReturnEarlyFromDoStep` with
//! [`crate::FmuModel::RETURNS_EARLY_AT_EVENTS`] (or intermediate update), `providesIntermediateUpdate`
//! and `canReturnEarlyAfterIntermediateUpdate` with [`crate::FmuModel::PROVIDES_INTERMEDIATE_UPDATE`],
//! `intermediateUpdate="true"` on the variables [`crate::FmuModel::is_intermediate`] names. In
//! Intermediate Update Mode (the core's `StepInProgress`) only fmi3GetFloat64 and
//! fmi3SetFloat64 are allowed, on the variables the host registered.

mod describe;
mod instance;
mod step;

pub use crate::instance::cs3::{Cs3, IntermediateCall, IntermediateUpdate};
pub use crate::ops::fmi3::{state_name, Fmi3Fn};
pub use crate::variables::arrays::{layout, Layout, Var3, ARRAY_VR_BASE, TIME_VR};
pub use describe::{describe3, describe3_unsigned, token_with};
pub use step::{Step3, StepOutcome};
