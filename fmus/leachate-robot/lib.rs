//! The LeachateRobot FMU: the FMI 2.0 C API over [`leachate_robot::LeachateRobot`].
#![allow(non_snake_case)]
fmu_src::export_fmu!(leachate_robot::LeachateRobot);
