//! # fmu-check
//!
//! A dynamic conformance checker for FMI 2.0 FMUs (Co-Simulation, and Model Exchange
//! where they have it) and FMI 3.0 FMUs (Co-Simulation with and without event mode, Model
//! Exchange). Static validators
//! (fmpy validate, the FMI Compliance Checker) read the description; this one runs the
//! binary the way hosts do and the way careless hosts do:
//!
//! * [`host`]: a raw C-ABI host (libloading, a C logger that formats like fmpy);
//! * [`oracle`]: a reference model of the FMI 2.0 CS life-cycle that predicts the status
//!   of every call from the standard's table of allowed calls and the argument class;
//! * [`fuzz`]: seeded random call sequences checked against the oracle, shrunk to a
//!   minimal reproducer when they fail;
//! * [`fuzz_me`]: the same for Model Exchange, against a reference model of the ME life
//!   cycle ([`oracle::allowed_me`]);
//! * [`host3`], [`fuzz3`]: an FMI 3.0 host and random FMI 3.0 sequences against FMI 3.0's
//!   table of allowed calls ([`oracle::allowed3`]); [`check3`] the FMI 3.0 battery;
//! * [`schema`]: where the FMI 2.0 schema allows each element of a description, written from
//!   the standard (the description rules' own types ignore elements they do not know);
//! * [`check`]: the whole battery (description rules, life-cycle, wrong GUID, bad
//!   arguments, state save/restore and serialisation round trips, reset and rerun, two
//!   interleaved instances, one instance per thread, the fuzzer); [`child`] runs the
//!   sequences in a child process;
//! * [`report`]: the findings and the report, as text and JSON. Each finding has a
//!   [`report::Class`]: a deviation (a rule broken for correct
//!   use), a robustness finding (a bad answer to wrong use, which the standard leaves
//!   open), or not checked. By default the reference lets an instance enter its error state
//!   after a refusal, as the standard does; `Options::strict` (`--strict`) holds it to this
//!   project's contract that a refusal changes nothing and that a valid call succeeds or
//!   is refused with a reason ([`oracle::unexplained_refusal`]).
//!
//! `cargo run --release -p fmu-check -- some.fmu [--sequences N] [--json report.json]`
#![allow(clippy::missing_safety_doc, clippy::not_unsafe_ptr_arg_deref)]

pub mod check;
pub mod check3;
pub mod child;
pub mod cli;
pub mod fuzz;
pub mod fuzz3;
pub mod fuzz_me;
pub mod host;
pub mod host3;
pub mod oracle;
pub mod report;
pub mod schema;
