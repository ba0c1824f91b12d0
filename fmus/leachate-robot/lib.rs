//! The LeachateRobot FMU: the FMI 2.0 C API over [`leachate_robot::LeachateRobot`].
#![allow(non_snake_case)]
pub use leachate_robot::LeachateRobot;
fmu_src::export_fmu!(LeachateRobot);
