//! # hydraulics
//!
//! Valve-controlled hydraulic rotary actuators, one per joint of the arm, in the style
//! of Hopsan components: each component is a parameter struct, a state struct, and
//! equations with their units (`README.md` beside this crate lists them all).
//!
//! Per joint: servo valve (first-order spool with deadband and saturation) → critical-
//! centre (or underlapped) 4-way valve of four signed lands → two chamber pressures with oil
//! compressibility, cross-port leakage, cross-port relief and make-up check valves →
//! hydraulic motor (Coulomb, Stribeck and seal friction) → reducer (ratio N, four-quadrant
//! mesh friction of efficiency η) → the compliant joint of the arm. The oil's viscosity
//! and bulk modulus follow its temperature ([`oil`]). A position servo closes the loop on the motor-side angle (the encoder sits
//! before the compliant joint, so it never sees the deflection).
//!
//! States are link-referred on the motor side: θ = θ_m/N (rad) and ω = θ̇ (rad/s), so the
//! arm's joint spring couples as τ_spring = K(θ − q) + D(θ̇ − q̇).
#![forbid(unsafe_code)]

pub mod actuator;
pub mod defaults;
pub mod oil;
pub mod rig;
pub mod servo;
pub mod valve;

pub use actuator::{
    Actuator, ActuatorInput, ActuatorParams, ActuatorState, Derivative, Flows, Friction, Jacobian,
    ParamError, Power,
};
pub use servo::{Servo, ServoOutput, ServoParams, ServoState};
pub use valve::{deadband, orifice_flow, regularized_sqrt};
