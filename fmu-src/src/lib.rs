//! FMI 2.0 Co-Simulation glue for models written in plain Rust.
//!
//! A model implements [`FmuModel`]: a variable table ([`VariableTable`]), start values
//! ([`FmuModel::new`]), initialisation and a step. This crate supplies the rest:
//!
//! * [`instance`]: the FMI state machine (allowed states per function, argument checks,
//!   logging, time keeping, rollback of failed steps);
//! * [`describe`]: `modelDescription.xml`, the GUID (a hash of the description) and the
//!   HTML documentation, all from the one table;
//! * [`state`]: FMU state snapshots and their versioned, checksummed serialisation;
//! * [`ffi`]: the C ABI, exported with [`export_fmu!`] from a `cdylib`; the only place
//!   with `unsafe`, with `catch_unwind` at every entry point.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod describe;
pub mod ffi;
pub mod instance;
pub mod model;
pub mod state;
pub mod variables;

pub use instance::{FmiState, Instance};
pub use model::{DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, Status, StepEnd};
pub use model_description;
pub use variables::{Access, BaseType, Deps, TableCache, TableHandle, Variable, VariableTable};
