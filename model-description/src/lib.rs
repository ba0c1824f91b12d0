//! FMI 2.0 `modelDescription.xml`, as Rust types.
//!
//! * [`xml`] holds the document types. [`ModelDescription::to_xml`] writes them,
//!   [`ModelDescription::from_xml`] reads them back (serde + quick-xml).
//! * [`units`] is the catalogue of SI units with their display units, so a variable
//!   names a unit by its string and the generator emits a complete `UnitDefinitions`.
//! * [`rules`] checks what validators check (names, causality/variability/initial
//!   combinations, start values, units, ModelStructure) before anything is packaged.
//!
//! Floats are written as XML Schema doubles (`INF`, `-INF`, `NaN`, shortest
//! round-trip digits: `1e-300`, never three hundred zeros).
#![forbid(unsafe_code)]

pub mod kinds;
pub mod rules;
pub mod units;
pub mod xml;

pub use kinds::{Causality, Initial, Variability};
pub use xml::*;
