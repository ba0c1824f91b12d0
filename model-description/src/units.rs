//! Units: the unit grammar and catalogue of the `fmu-units` crate, re-exported (a variable
//! names its unit by a string such as `"N.m"` or `"J/(kg.K)"`; [`resolve`] takes it from the
//! catalogue, with its display units, or reads it with the grammar, so a unit can never reach
//! the XML without its definition).
pub use fmu_units::*;
