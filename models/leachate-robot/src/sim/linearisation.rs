//! The linearisation the integrator steps with: the anchor of the Jacobian, its cached
//! factorisation, the eigen-analysis of unstable servo modes, and the stored-energy cache.
use super::eigen::Eigen;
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
    /// A periodic analysis of this anchor's Jacobian in progress: the pieces of it done
    /// ([`ANALYSIS_PIECES`] at each accepted step); `step_limit` is the last one's until it
    /// ends. Part of the state, so that a restored run finishes it at the same step.
    pub pending: Option<u32>,
}

/// Pieces of a periodic eigen-analysis done at each accepted step (a piece is one column of
/// the Hessenberg reduction or one QR sweep, 1–6 µs on the robot's Jacobian; an analysis is
/// 111–126 of them, `eigen_cost` example). A first analysis, after a full restart, is done at
/// once: its limit is needed by the first step.
pub const ANALYSIS_PIECES: u32 = 8;

/// Pieces an analysis may claim to have done (a restored state is checked against it).
pub const MAX_ANALYSIS_PIECES: u32 = 100_000;

/// The eigen-analysis of the Jacobian (the eigenvalues of its 40×40 dynamic block, a few
/// times the cost of the Jacobian and its factorisation together) runs on the first Jacobian
/// after a full restart (a parameter change, an input change too large to carry the step
/// over), at once, and on every `ANALYSIS_EVERY`-th after it, in pieces over the steps that
/// follow ([`ANALYSIS_PIECES`]); in between, the last step limit holds. A servo loop that turns unstable as the arm's configuration, its pressures and
/// small input changes move it is found within that many Jacobians; until then the error
/// control alone limits the step.
pub const ANALYSIS_EVERY: u32 = 8;

/// The Jacobian and its factorisation, shared between clones (a cache: not part of the
/// serialised state, rebuilt from the anchor when missing).
#[derive(Clone, Default)]
pub(super) struct LuCache {
    pub(super) jac: Option<Arc<Jmat>>,
    pub(super) lu: Option<(f64, Arc<Factored>)>,
    /// The periodic analysis of the anchor's Jacobian in progress (its progress is the
    /// anchor's `pending`; rebuilt from the Jacobian when missing).
    pub(super) analysis: Option<Arc<Analysis>>,
}

/// Growth rates below this (1/s) are not treated as unstable (integrators and slow
/// drifts have eigenvalues at or near zero).
pub const UNSTABLE_RATE: f64 = 0.05;

/// The step limit for a Jacobian: 0.5/|λ| for its fastest eigenvalue λ with
/// Re λ > [`UNSTABLE_RATE`] (an unstable servo loop), none if the linearisation is
/// stable. Resolving the growing mode keeps the L-stable method from damping it.
///
/// The eigenvalues come from the Hessenberg QR iteration of [`super::eigen`] (eigenvalues
/// only: 87–104 µs on the robot's 40×40 dynamic block against 195–224 µs for nalgebra's Schur
/// decomposition, `eigen_cost` example); a Jacobian whose iteration does not converge within
/// [`super::eigen::MAX_SWEEPS`] sweeps an eigenvalue gives no limit, and the step stays under
/// error control alone.
pub fn unstable_step_limit(jac: &Jmat) -> f64 {
    let mut e = Analysis::of(jac);
    e.finish();
    e.limit()
}

/// An eigen-analysis of a Jacobian's dynamic block (the energy integrals' rows and columns
/// are zero), done at once or in pieces.
#[derive(Debug, Clone)]
pub(super) struct Analysis(Eigen<EN>);

impl Analysis {
    pub(super) fn of(jac: &Jmat) -> Self {
        Analysis(Eigen::new(|i, j| jac[(i, j)]))
    }

    pub(super) fn finish(&mut self) {
        self.0.finish()
    }

    /// At most `pieces` pieces of work (about 1–5 µs each); whether it has finished.
    pub(super) fn advance(&mut self, pieces: u32) -> bool {
        self.0.advance(pieces)
    }

    pub(super) fn pieces(&self) -> u32 {
        self.0.pieces
    }

    /// The step limit once finished (infinite: no unstable mode, or no convergence).
    pub(super) fn limit(&self) -> f64 {
        let Some(ev) = self.0.eigenvalues() else {
            return f64::INFINITY;
        };
        ev.filter(|&(re, im)| re > UNSTABLE_RATE && re.hypot(im).is_finite())
            .map(|(re, im)| 0.5 / re.hypot(im))
            .fold(f64::INFINITY, f64::min)
    }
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
