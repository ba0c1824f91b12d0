//! # ClogContact
//!
//! A clog of leachate sludge in a grid aperture, as the drill tip meets it along X.
//!
//! With tip position `x` (m) and velocity `v` (m/s), the clog face at `x_c` and
//! penetration `δ = x − x_c`:
//!
//! * intact clog, `δ > 0`: the force on the tool is `F = −max(0, k·δ + d·v)` (N);
//!   it pushes back only (no adhesion);
//! * when `|F|` reaches the breakthrough force `F_b` (200 N by default) at the end of a
//!   step, the clog breaks; from then on the drill slides through with a friction
//!   `F = −F_s·tanh(v / v_s)` while `0 < δ < L` (clog length), and `F = 0` beyond.
//!
//! The force is a direct function of the inputs (direct feedthrough), so a host that
//! sets the inputs and reads `F_contact.x` gets the force for those inputs at once;
//! the breakthrough latch changes only in `doStep`.
//!
//! The crate in three parts: [`physics`] (the contact law, its latch and the TLM port),
//! [`variables`] (the FMU variable table) and the FMU adapter (`fmu.rs`: the model's
//! information and its [`fmu_src::FmuModel`] implementation).
#![forbid(unsafe_code)]

mod fmu;
pub mod physics;
pub mod variables;

pub use fmu::REFERENCE_SPEED;
pub use physics::ClogContact;
pub use variables::{VR_C, VR_V, VR_X};

#[cfg(test)]
mod tests;
