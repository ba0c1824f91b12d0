//! FMI glue for models written in plain Rust: FMI 2.0 and FMI 3.0, Co-Simulation and Model
//! Exchange, from one model and one binary.
//!
//! A model implements [`FmuModel`]: a variable table ([`VariableTable`]), start values
//! ([`FmuModel::new`]), initialisation and a step, and optionally its continuous-time form
//! (states, derivatives, event indicators: [`FmuModel::MODEL_EXCHANGE`]). This crate supplies
//! the rest, in layers:
//!
//! * [`lifecycle`], [`ops`], [`logging`]: the states and masks every instance shares, the
//!   core's operations with each standard's names and allowed-state table ([`ops::fmi2`],
//!   [`ops::fmi3`]), the log categories;
//! * [`instance`]: the version-neutral core: life cycle checks, argument checks, logging,
//!   time keeping, rollback of failed steps, Model Exchange's evaluation on demand,
//!   directional derivatives, snapshots (one file per concern);
//! * [`error`]: the glue's error type, [`error::GlueError`]: why a call was refused or
//!   failed, as data; the instance turns it into its status and a message that names the
//!   function as its standard does;
//! * [`fmi3`]: FMI 3.0's front end: its `modelDescription.xml`, instantiation, arrays and
//!   the step driver of early return and intermediate update ([`fmi3::Step3`]);
//! * [`describe`]: `modelDescription.xml` and the GUID (the SHA-256 of its XML bytes), from
//!   the one table;
//! * [`state`]: FMU state snapshots and their versioned, SHA-256-checked serialisation;
//!   every restored state is validated like a set before it replaces anything;
//! * [`ffi`]: the C ABIs of both standards, exported with [`export_fmu!`] from a `cdylib`;
//!   the only place with `unsafe` (every block with its `// SAFETY:`), with `catch_unwind` at
//!   every entry point.
//!
//! A complete model, exercised through the same safe instance API the C ABI wraps
//! (see `docs/exporting.md` for the cdylib and packaging steps):
//!
//! ```
//! use fmu_src::{DefaultExperiment, FmuModel, Instance, Log, ModelError, ModelInfo, Status, StepEnd, TableCache, Variable, VariableTable};
//! use serde::{Deserialize, Serialize};
//!
//! #[derive(Debug, Clone, Serialize, Deserialize)]
//! pub struct Tank { pub area: f64, pub inflow: f64, pub level: f64 }
//!
//! static INFO: ModelInfo = ModelInfo {
//!     model_name: "Tank", model_identifier: "Tank", description: "A tank filling up",
//!     author: "you", version: "1.0", license: "MIT",
//!     default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 10.0, tolerance: None, step_size: 0.1 }),
//!     log_categories: &[],
//! };
//!
//! impl FmuModel for Tank {
//!     fn info() -> &'static ModelInfo { &INFO }
//!     fn build_table() -> VariableTable<Self> {
//!         type V = Variable<Tank>;
//!         VariableTable::new(vec![
//!             V::real(1, "area", |m| m.area).set_real(|m, x| m.area = x).fixed().unit("m2").min(1e-6),
//!             V::real(2, "inflow", |m| m.inflow).set_real(|m, x| m.inflow = x).input().units("m3/s", "L/min"),
//!             V::real(3, "level", |m| m.level).output().units("m", "mm"),
//!         ]).expect("a consistent table")
//!     }
//!     fn table_cache() -> &'static TableCache<Self> { static C: TableCache<Tank> = TableCache::new(); &C }
//!     fn new() -> Self { Tank { area: 2.0, inflow: 0.001, level: 0.0 } }
//!     fn initialize(&mut self, _t0: f64, _log: &mut Log) -> Result<(), ModelError> { Ok(()) }
//!     fn do_step(&mut self, _t: f64, h: f64, _log: &mut Log) -> Result<StepEnd, ModelError> {
//!         self.level += self.inflow / self.area * h;
//!         Ok(StepEnd::Continue)
//!     }
//! }
//!
//! let md = fmu_src::describe::describe::<Tank>().unwrap();          // what the packager writes
//! assert!(md.to_xml().unwrap().contains(r#"name="level""#));
//! let mut i = Instance::<Tank>::new("tank", &md.guid, true, None, false, Box::new(|_, _, _| {})).unwrap();
//! assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
//! assert_eq!(i.enter_initialization_mode(), Status::Ok);
//! assert_eq!(i.exit_initialization_mode(), Status::Ok);
//! for k in 0..100 {
//!     assert_eq!(i.do_step(k as f64 * 0.1, 0.1), Status::Ok);
//! }
//! let mut level = [0.0];
//! assert_eq!(i.get_real(&[3], &mut level), Status::Ok);
//! assert!((level[0] - 0.005).abs() < 1e-12);
//! assert_eq!(i.set_real(&[1], &[3.0]), Status::Error);                // fixed after initialisation
//! ```
#![deny(unsafe_op_in_unsafe_fn)]
// `unsafe` lives in `ffi` only (the C ABI); everything else is safe Rust
#![deny(unsafe_code)]
// the derive's expansions name `::fmu_src`, which this crate's own tests and docs use too
extern crate self as fmu_src;

pub mod describe;
pub mod error;
#[allow(unsafe_code)]
pub mod ffi;
pub mod finite;
pub mod fmi3;
pub mod instance;
pub mod lifecycle;
pub mod logging;
pub mod markdown;
pub mod model;
pub mod ops;
pub mod params;
pub mod state;
pub mod variables;

pub use finite::{first_non_finite, first_non_finite_skipping};
/// `#[derive(Parameters)]` (from `fmu-params`) and, under the same name, the trait that gives
/// a derived block its FMU variables ([`params::BlockVariables`]).
pub use fmu_derive::Parameters;
pub use instance::{Instance, MAX_NAME_BYTES, MAX_STRING_BYTES};
pub use lifecycle::FmiState;
pub use markdown::markdown_html;
pub use model::{
    DefaultExperiment, EarlyStep, EventUpdate, FmuModel, Log, ModelError, ModelInfo,
    ReferenceExperiment, Status, StepEnd,
};
pub use model_description;
pub use params::{element_name, Block, BlockVariables as Parameters, Field, Role};
pub use variables::{Access, BaseType, Deps, TableCache, TableHandle, Variable, VariableTable};
