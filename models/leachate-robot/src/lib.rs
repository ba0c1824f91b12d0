//! # LeachateRobot
//!
//! Controller plus plant of the leachate-grid cleaning robot, as a model for the FMI
//! exporter: the compliant arm of [`manipulator`], one hydraulic actuator per joint from
//! [`hydraulics`], the gravity compensators and the paper's trajectory, integrated by an
//! L-stable Rosenbrock-W method inside each communication step.
//!
//! See `README.md` beside this crate for the equations, the interface and the measured
//! solver choice.
#![forbid(unsafe_code)]
#![allow(clippy::needless_range_loop)]

pub mod belief;
pub mod config;
pub mod fmu;
pub mod plant;
pub mod scenarios;
pub mod sim;
pub mod solver;

pub use config::{Config, TrajectoryMode};
pub use fmu::LeachateRobot;
pub use plant::{Inputs, Plant};
pub use sim::Simulator;
