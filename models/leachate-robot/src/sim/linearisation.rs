//! The linearisation the integrator steps with: the anchor of the Jacobian, its cached
//! factorisation, the eigen-analysis of unstable servo modes, and the stored-energy cache.
use crate::plant::{Command, Inputs, Jmat, Stored, EN, Y};
use crate::solver::Factored;
use manipulator::Vec5;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The point where the Jacobian was evaluated, and the step limit of the last
/// eigen-analysis (part of the state, so a restored run takes the same steps).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Anchor {
    pub y: Y,
    pub cmd: Command,
    pub inputs: Inputs,
    /// The step limit unstable eigenvalues set (s); `None`: no unstable mode.
    pub step_limit: Option<f64>,
    /// Jacobians evaluated since the eigen-analysis (0: this anchor's own).
    pub since_analysis: u32,
}

/// The eigen-analysis of the Jacobian (a 40×40 Schur decomposition, about ten times
/// the cost of the Jacobian and its factorisation together) runs on the first Jacobian
/// after a full restart (a parameter change, an input change too large to carry the step
/// over) and on every `ANALYSIS_EVERY`-th after it; in between, the last step limit
/// holds. A servo loop that turns unstable as the arm's configuration, its pressures and
/// small input changes move it is found within that many Jacobians; until then the error
/// control alone limits the step.
pub const ANALYSIS_EVERY: u32 = 8;

/// The Jacobian and its factorisation, shared between clones (a cache: not part of the
/// serialised state, rebuilt from the anchor when missing).
#[derive(Clone, Default)]
pub(super) struct LuCache {
    pub(super) jac: Option<Arc<Jmat>>,
    pub(super) lu: Option<(f64, Arc<Factored>)>,
}

/// Growth rates below this (1/s) are not treated as unstable (integrators and slow
/// drifts have eigenvalues at or near zero).
pub const UNSTABLE_RATE: f64 = 0.05;

/// QR iterations the eigenvalue computation may take (about 30 per eigenvalue of
/// the 35-state Jacobian).
pub const SCHUR_ITERATIONS: usize = 1000;

/// The step limit for a Jacobian: 0.5/|λ| for its fastest eigenvalue λ with
/// Re λ > [`UNSTABLE_RATE`] (an unstable servo loop), none if the linearisation is
/// stable. Resolving the growing mode keeps the L-stable method from damping it.
///
/// The eigenvalues come from a Schur decomposition capped at [`SCHUR_ITERATIONS`]: a
/// Jacobian the QR iteration cannot reduce (nalgebra's uncapped one would loop for
/// ever) gives no limit, and the step stays under error control alone.
pub fn unstable_step_limit(jac: &Jmat) -> f64 {
    // the dynamics only: the energy integrals' rows and columns are zero
    let dynamic = jac.fixed_view::<EN, EN>(0, 0).into_owned();
    let Some(schur) = nalgebra::Schur::try_new(dynamic, f64::EPSILON, SCHUR_ITERATIONS) else {
        return f64::INFINITY;
    };
    let ev = schur.complex_eigenvalues();
    ev.iter()
        .filter(|l| l.re > UNSTABLE_RATE && l.norm().is_finite())
        .map(|l| 0.5 / l.norm())
        .fold(f64::INFINITY, f64::min)
}

impl std::fmt::Debug for LuCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "LuCache(jacobian: {}, factorised: {})",
            self.jac.is_some(),
            self.lu.is_some()
        )
    }
}

impl PartialEq for LuCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// The stored energy of the last state it was asked for, keyed by everything
/// [`Plant::stored`] reads from the simulator (the state, the motor-side command, the
/// stiffnesses), so that the energy outputs read at one communication point make one forward
/// pass and mass matrix, not four. A cache: not part of the serialised state or of equality;
/// emptied when the plant is replaced.
#[derive(Clone, Default)]
pub(super) struct StoredCache(pub(super) std::cell::Cell<Option<(Y, Vec5, Vec5, Stored)>>);

impl std::fmt::Debug for StoredCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "StoredCache(filled: {})", self.0.get().is_some())
    }
}

impl PartialEq for StoredCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}
