//! # manipulator
//!
//! The mechanics of the hydraulically driven 5-DOF leachate-grid cleaning robot
//! (the reference robot of `docs/paper.md`), in SI units, with no FMI types.
//!
//! Model / Data style: a [`Robot`] is the parameter set (serde, validated); a [`Model`]
//! is a robot compiled for computation (bodies lumped) and is never mutated by an
//! algorithm; each algorithm is a free function taking `&Model` and returning a plain
//! value ([`Kinematics`], [`Vec5`], [`Mat5`]).
//!
//! * [`kinematics`]: forward kinematics of every joint frame, the TCP and the drill
//!   direction; the geometric Jacobian; inverse kinematics with the drill along +X.
//! * [`dynamics`]: potential energy, generalised gravity (`∂V/∂q`), RNEA, the mass
//!   matrix, `Jᵀ·F` for a force at the tool.
//! * [`statics`]: the compliant equilibrium `K(θ − q) = g(q) − Jᵀ(q)F`.
//! * [`compensator`]: `θ_cmd = θ_d + K̂⁻¹·τ̂(θ_d)`: the paper's lumped J2+J3 model, the
//!   full model, full + tool force; the compensator's belief is a scaled robot.
//! * [`trajectory`]: the paper's line B → C with smooth ramps and the Scenario A ripple.
//! * [`paper`]: the static Table 6 and the Fig 11 torque map.
//!
//! Joint convention: θ1 yaw about +Z; θ2 elevation of link 2; θ3 interior elbow angle
//! (180° = straight), forearm elevation φ3 = θ2 + θ3 − π; θ4 roll about the forearm;
//! θ5 wrist bend. Tool frame `R = Rz(θ1)·Ry(−φ3)·Rx(θ4)·Ry(θ5)`, drill = `R·e_x`.
#![forbid(unsafe_code)]
// Joint-indexed loops over several parallel arrays read clearer with an index.
#![allow(clippy::needless_range_loop)]

pub mod compensator;
pub mod dynamics;
pub mod kinematics;
pub mod paper;
pub mod robot;
pub mod statics;
pub mod trajectory;

pub use compensator::{compensation_angles, Compensation, CompensatorBelief};
pub use dynamics::{generalized_gravity, mass_matrix, potential_energy, rnea, tool_force_torque};
pub use kinematics::{forward, inverse, jacobian_tcp, IkError, Kinematics};
pub use robot::{Body, Joint, MassElement, Model, Robot, RobotError};
pub use statics::{compliant_equilibrium, StaticsError};

/// A joint-space vector (rad, N·m, …).
pub type Vec5 = nalgebra::SVector<f64, 5>;
/// A joint-space matrix (mass matrix, Jacobians' products).
pub type Mat5 = nalgebra::SMatrix<f64, 5, 5>;
pub type Vec3 = nalgebra::Vector3<f64>;
pub type Mat3 = nalgebra::Matrix3<f64>;
/// Geometric Jacobian of a point: linear rows 0–2, angular rows 3–5.
pub type Jac = nalgebra::SMatrix<f64, 6, 5>;

/// The next number in [0, 1) of a seeded linear congruential sequence (Knuth's MMIX
/// constants): the reproducible pseudo-random states and inputs of the tests here and in
/// the crates that build on this one.
pub fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

/// Seeded random configurations inside the joint ranges (clipped to ±`limit` rad),
/// for the tests that check one algorithm against another.
#[cfg(test)]
pub(crate) fn random_configs(m: &robot::Model, n: usize, seed: u64, limit: f64) -> Vec<Vec5> {
    let mut state = seed;
    let mut rnd = || lcg(&mut state);
    (0..n)
        .map(|_| {
            Vec5::from_fn(|i, _| {
                let j = &m.robot.joints[i];
                let (lo, hi) = (j.min.max(-limit), j.max.min(limit));
                lo + rnd() * (hi - lo)
            })
        })
        .collect()
}

/// Standard gravity (m/s²), acting along −Z.
pub const G0: f64 = 9.81;

#[cfg(test)]
mod tests {
    use super::lcg;

    /// The sequence is uniform on [0, 1): 20 000 draws fill ten bins evenly and have the
    /// mean and variance of U(0, 1); a seed gives the same sequence again.
    #[test]
    fn lcg_draws_uniformly_and_reproducibly() {
        let mut s = 7u64;
        let x: Vec<f64> = (0..20_000).map(|_| lcg(&mut s)).collect();
        assert!(x.iter().all(|v| (0.0..1.0).contains(v)));
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64;
        assert!((mean - 0.5).abs() < 0.01, "{mean}");
        assert!((var - 1.0 / 12.0).abs() < 0.003, "{var}");
        let mut bins = [0usize; 10];
        x.iter().for_each(|v| bins[(v * 10.0) as usize] += 1);
        assert!(bins.iter().all(|&b| (1800..2200).contains(&b)), "{bins:?}");
        let mut again = 7u64;
        assert_eq!(lcg(&mut again), x[0]);
    }
}
