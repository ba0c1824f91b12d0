//! The `Probe` test model as a real FMU binary: `cargo test -p fmu-src` builds this
//! cdylib from the glue as it is, and `tests/probe_fmu.rs` packages and checks it.
#![allow(non_snake_case)]
#[path = "../tests/common/probe.rs"]
mod probe;

fmu_src::export_fmu!(probe::Probe);
