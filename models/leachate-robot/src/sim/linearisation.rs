//! The linearisation the integrator steps with: the anchor of the Jacobian, its cached
//! factorisation, the eigen-analysis of unstable servo modes (at once, or in pieces over the
//! steps), the first of them primed at initialisation, and the stored-energy cache.
use super::eigen::Eigen;
use super::{Simulator, Stepper};
use crate::plant::{regularised, Command, InputRates, Inputs, Jmat, Modes, Stored, EN, Y};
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
    /// The friction modes the Jacobian was evaluated in.
    #[serde(default = "regularised")]
    pub modes: Modes,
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

/// How many eigen-analyses an instance made at once (the costly kind, on the first
/// Jacobian after a full restart or at initialisation): a diagnostic for tests and
/// benchmarks, not state (not serialised, ignored by equality).
#[derive(Debug, Clone, Copy, Default)]
pub struct WholeAnalyses(pub u64);

impl PartialEq for WholeAnalyses {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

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

impl Stepper<'_> {
    /// The anchor and its Jacobian at (t, y) when asked for or missing, with the
    /// eigen-analysis it is due: at once for the first after a full restart, in pieces for a
    /// periodic one (a pending analysis of the anchor it replaces is finished first).
    pub(super) fn linearise(&mut self, t: f64, y: &Y, refresh: bool) -> Result<(), String> {
        let mut analyse = false;
        if refresh || self.anchor.is_none() {
            self.finish_analysis();
            // the last analysis carries over while it is recent: across the state's motion
            // and the input changes small enough to carry the step over (a larger one
            // restarts fully and drops the anchor); when it is due, the new anchor's own
            // begins, and the last limit holds until it ends
            let (step_limit, since_analysis, pending) = match self.anchor.as_ref() {
                None => {
                    analyse = true;
                    (None, 0, None)
                }
                Some(a) if a.since_analysis + 1 < ANALYSIS_EVERY => {
                    (a.step_limit, a.since_analysis + 1, None)
                }
                Some(a) => (a.step_limit, 0, Some(0)),
            };
            *self.anchor = Some(Anchor {
                y: *y,
                cmd: self.command(t)?,
                inputs: *self.inp,
                modes: self.modes,
                step_limit,
                since_analysis,
                pending,
            });
            self.lu.jac = None;
        }
        if self.lu.jac.is_none() {
            // deterministic: from the anchor alone, so a restored state continues
            // bit-identically
            let a = self.anchor.as_mut().expect("anchor set above");
            let k = self.plant.stiffness(a.inputs.temperature);
            let jac = self.plant.jacobian(&a.y, &a.cmd, &a.inputs, &k, &a.modes);
            if let Some(i) = jac.iter().position(|x| !x.is_finite()) {
                // no anchor without its analysis: the next attempt starts afresh
                *self.anchor = None;
                return Err(format!(
                    "the Jacobian is not finite at t = {t} s (entry ({}, {}) = {}): the state is far outside the physical range",
                    i % jac.nrows(),
                    i / jac.nrows(),
                    jac[i]
                ));
            }
            if analyse {
                let limit = unstable_step_limit(&jac);
                a.step_limit = limit.is_finite().then_some(limit);
                self.analysed += 1;
            }
            self.lu.jac = Some(Arc::new(jac));
            self.lu.lu = None;
            // a pending analysis is (re)built from this Jacobian when it is next advanced
            self.lu.analysis = None;
        }
        Ok(())
    }

    /// The anchor's analysis in progress, rebuilt where the cache lost it (a restored
    /// state): from the anchor's Jacobian, done again as far as it had got.
    pub(super) fn analysis_in_progress(&mut self) {
        let Some(a) = self.anchor.as_ref() else {
            return;
        };
        let Some(done) = a.pending else {
            return;
        };
        if self.lu.analysis.is_some() {
            return;
        }
        let jac = match &self.lu.jac {
            Some(j) => j.clone(),
            None => {
                let k = self.plant.stiffness(a.inputs.temperature);
                Arc::new(self.plant.jacobian(&a.y, &a.cmd, &a.inputs, &k, &a.modes))
            }
        };
        let mut e = Analysis::of(&jac);
        e.advance(done);
        self.lu.analysis = Some(Arc::new(e));
    }

    /// Advances the anchor's analysis in progress by `pieces`; at its end, its limit.
    pub(super) fn advance_analysis(&mut self, pieces: u32) {
        self.analysis_in_progress();
        let Some(a) = self.anchor.as_mut() else {
            return;
        };
        let (Some(done), Some(e)) = (a.pending, self.lu.analysis.as_mut()) else {
            return;
        };
        let e = Arc::make_mut(e);
        let before = e.pieces();
        let finished = e.advance(pieces);
        if finished {
            let limit = e.limit();
            a.step_limit = limit.is_finite().then_some(limit);
            a.pending = None;
            self.lu.analysis = None;
        } else {
            a.pending = Some(done + (e.pieces() - before));
        }
    }

    /// The anchor's analysis in progress, to its end (before the anchor is replaced).
    pub(super) fn finish_analysis(&mut self) {
        if self.anchor.as_ref().is_some_and(|a| a.pending.is_some()) {
            self.advance_analysis(u32::MAX);
        }
    }
}

impl Simulator {
    /// The first anchor, its Jacobian and eigen-analysis at the start, made at
    /// initialisation rather than in the first doStep (the analysis is the costliest piece
    /// of work a step can meet). The first doStep keeps them while the state and the inputs
    /// are still those of the start. A start where the Jacobian cannot be made leaves no
    /// anchor: the first doStep meets the failure and reports it.
    pub(super) fn prime(&mut self, inputs: &Inputs) {
        let plant = self.plant.clone();
        let mut stepper = Stepper {
            plant: &plant,
            inp: inputs,
            rates: InputRates::default(),
            t0: self.time,
            held: &self.held,
            k: plant.stiffness(inputs.temperature),
            cmds: [(u64::MAX, Command::default()); 8],
            next: 0,
            anchor: &mut self.anchor,
            lu: &mut self.lu,
            sampler: None,
            stops: 0,
            analysed: 0,
            modes: self.modes,
            changes: 0,
        };
        let (t, y) = (self.time, self.y);
        let primed = stepper.linearise(t, &y, true);
        self.whole_analyses.0 += u64::from(stepper.analysed);
        if primed.is_err() {
            self.anchor = None;
            self.lu = LuCache::default();
        }
    }

    /// Whether the anchor is exactly the one a full restart at (t, inputs) would make first:
    /// made at this state with these inputs and this command, with its own analysis.
    pub(super) fn anchor_is_fresh_at(&self, t: f64, inp: &Inputs) -> bool {
        self.anchor.as_ref().is_some_and(|a| {
            a.y == self.y
                && a.inputs == *inp
                && a.modes == self.modes
                && a.since_analysis == 0
                && a.pending.is_none()
                && self.lu.jac.is_some()
                && self
                    .plant
                    .command(t, &self.held, inp)
                    .is_ok_and(|c| c == a.cmd)
        })
    }
}
