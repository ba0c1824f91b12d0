//! Error-controlled Rosenbrock-W integration of y' = f(t, y), y ∈ ℝᴺ, for stiff systems.
//!
//! The integrator owns the method, the step-size control and its carried-over state;
//! the [`Problem`] owns everything about the system: the right-hand side, an
//! approximation A of ∂f/∂y and the factorisation of W = I − hγA (so a problem can
//! exploit its own structure, as the robot's block factorisation does).
//!
//! * Methods: [`tableau::ROS34PW2`] (order 3(2), L-stable W-method, the default) and
//!   [`tableau::ROS2`] (order 2(1)). The equations and coefficients are documented in
//!   [`tableau`].
//! * Error per step: `err = sqrt(mean_i((y₁ − ŷ₁)_i / (atol_i + rtol·max(|y_i|, |y₁_i|)))²)`,
//!   a step is accepted when err ≤ 1 (Hairer & Wanner, *Solving ODEs I*, §II.4).
//! * Step proposal: `h_new = h·clamp(0.9·err^(−1/(p̂+1)), 0.2, 5)` with p̂ the embedded
//!   order, rounded down to the grid 2^(k/4) ([`quantize`]); no growth right after a
//!   rejection. Growth below 20 % is not taken, so the factorisation of W is reused over
//!   long stretches and host jitter in t and h does not change the step sequence.
//! * The steps of one [`Integrator::advance`] divide the interval evenly, so the end
//!   point is hit exactly and the step stays the same from one interval to the next.
//! * The proposed step carries over between calls; [`Integrator::restart`] forgets it
//!   (call it at a discontinuity: the next call starts with a step estimated from the
//!   derivatives, Hairer & Wanner §II.4) and asks for a fresh Jacobian.
//! * The Jacobian is refreshed at a restart, after a rejected step taken with an older
//!   one, and when it is older than [`Settings::jacobian_max_age`] of simulated time or
//!   [`Settings::jacobian_max_steps`] accepted steps.
use nalgebra::SVector;
use serde::{Deserialize, Serialize};
use std::fmt;

pub mod tableau;
use tableau::{Transformed, ROS2, ROS34PW2};

pub type Vector<const N: usize> = SVector<f64, N>;

/// What the integrator needs from a system.
pub trait Problem<const N: usize> {
    /// f(t, y). An `Err` stops the integration (a failure no smaller step can mend).
    fn rhs(&mut self, t: f64, y: &Vector<N>) -> Result<Vector<N>, String>;

    /// The first stage of a step of size `h` from (t, y): f(t, y) and h·A_t, where A_t
    /// is the time column of the method's matrix (an approximation of ∂f/∂t; any value
    /// fixed over the step keeps the order of a W-method, zero included).
    fn first_stage(
        &mut self,
        t: f64,
        _h: f64,
        y: &Vector<N>,
    ) -> Result<(Vector<N>, Vector<N>), String> {
        Ok((self.rhs(t, y)?, Vector::zeros()))
    }

    /// Makes W = I − h_gamma·A ready for [`Problem::solve`]. With `refresh`, A is
    /// re-evaluated at (t, y); otherwise the last A is kept and W refactorised only if
    /// `h_gamma` changed. Returns whether a factorisation was computed.
    fn prepare(
        &mut self,
        t: f64,
        y: &Vector<N>,
        h_gamma: f64,
        refresh: bool,
    ) -> Result<bool, String>;

    /// Solves W·x = b with the prepared factorisation.
    fn solve(&self, b: &Vector<N>) -> Vector<N>;

    /// The largest step the problem allows with its current Jacobian (consulted after
    /// [`Problem::prepare`]): a problem whose linearisation is unstable limits the step
    /// so the growing mode is resolved instead of damped by the method's L-stability,
    /// which no error estimate would notice. Default: no limit.
    fn step_limit(&self) -> f64 {
        f64::INFINITY
    }

    /// Told of every accepted step, from (t0, y0) to (t1, y1), before the next is tried
    /// (for dense output: a problem samples what it needs inside the step). An `Err`
    /// stops the integration like one from [`Problem::rhs`]. Default: nothing.
    fn accepted(
        &mut self,
        _t0: f64,
        _y0: &Vector<N>,
        _t1: f64,
        _y1: &Vector<N>,
    ) -> Result<(), String> {
        Ok(())
    }

    /// A state event inside a step that passed the error test, from (t0, y0) to (t1, y1):
    /// the first instant in (t0, t1] at which the problem's mode must change, and the state
    /// there (from the problem's dense output, e.g. [`hermite`] located by
    /// [`first_crossing`]). The integrator then ends the step there, reports it to
    /// [`Problem::accepted`] as the step taken, and returns ([`Stats::event`]) so the caller
    /// can change the mode before it goes on. Default: none.
    fn event(
        &mut self,
        _t0: f64,
        _y0: &Vector<N>,
        _t1: f64,
        _y1: &Vector<N>,
    ) -> Result<Option<(f64, Vector<N>)>, String> {
        Ok(None)
    }
}

/// The cubic Hermite interpolant of a step from (t0, y0, f0) to (t1, y1, f1) at t, clamped to
/// the step: third order, like the default method, from the values and derivatives at the
/// step's ends.
pub fn hermite<const N: usize>(
    (t0, y0, f0): (f64, &Vector<N>, &Vector<N>),
    (t1, y1, f1): (f64, &Vector<N>, &Vector<N>),
    t: f64,
) -> Vector<N> {
    if t >= t1 {
        return *y1;
    }
    let h = t1 - t0;
    let s = ((t - t0) / h).clamp(0.0, 1.0);
    let (s2, s3) = (s * s, s * s * s);
    y0 * (2.0 * s3 - 3.0 * s2 + 1.0)
        + f0 * (h * (s3 - 2.0 * s2 + s))
        + y1 * (3.0 * s2 - 2.0 * s3)
        + f1 * (h * (s3 - s2))
}

/// The first zero of a switching function over a step, located: `g` is positive while a
/// mode holds, `g(t0) = g0 > 0` and `g(t1) = g1 ≤ 0`. Returns an instant t_e in (t0, t1] with
/// g(t_e) ≤ 0 and no more than `tol` after the last instant found with g > 0, by the Illinois
/// variant of regula falsi (superlinear, and never slower than bisection by much: a side
/// kept twice has its value halved; Dahlquist & Björck, *Numerical Methods*, §6.2.3). A
/// function that is not finite somewhere counts as crossed there.
pub fn first_crossing(
    mut g: impl FnMut(f64) -> f64,
    (t0, g0): (f64, f64),
    (t1, g1): (f64, f64),
    tol: f64,
) -> f64 {
    let (mut a, mut ga, mut b, mut gb) = (t0, g0, t1, g1);
    let mut side = 0i8;
    for _ in 0..200 {
        if b - a <= tol {
            break;
        }
        let secant = b - gb * (b - a) / (gb - ga);
        // stay strictly inside, by at least a tenth of the tolerance
        let m = if secant.is_finite() {
            secant.clamp(a + 0.1 * tol, b - 0.1 * tol)
        } else {
            0.5 * (a + b)
        };
        let gm = g(m);
        if gm > 0.0 {
            (a, ga) = (m, gm);
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        } else {
            (b, gb) = (m, if gm.is_nan() { -ga } else { gm });
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        }
    }
    b
}

/// The methods on offer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    Ros34pw2,
    Ros2,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Ros34pw2 => ROS34PW2.name,
            Method::Ros2 => ROS2.name,
        }
    }
    pub fn order(self) -> u32 {
        match self {
            Method::Ros34pw2 => ROS34PW2.order,
            Method::Ros2 => ROS2.order,
        }
    }
}

fn no_step_limit() -> u64 {
    u64::MAX
}

/// Accuracy and limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settings<const N: usize> {
    pub method: Method,
    pub rtol: f64,
    pub atol: Vector<N>,
    /// Largest step (s); `f64::INFINITY` for none.
    pub max_step: f64,
    /// Simulated time after which the Jacobian is re-evaluated.
    pub jacobian_max_age: f64,
    /// Accepted steps after which the Jacobian is re-evaluated (a W-method keeps its
    /// order with an old one, but its error grows with the Jacobian's, and without a
    /// rejection to refresh it the steps shrink instead).
    #[serde(default = "no_step_limit")]
    pub jacobian_max_steps: u64,
    /// Steps (accepted + rejected) one [`Integrator::advance`] may take.
    pub max_steps: u64,
}

impl<const N: usize> Settings<N> {
    pub fn new(rtol: f64, atol: Vector<N>) -> Self {
        Settings {
            method: Method::Ros34pw2,
            rtol,
            atol,
            max_step: f64::INFINITY,
            jacobian_max_age: f64::INFINITY,
            jacobian_max_steps: u64::MAX,
            max_steps: 1_000_000,
        }
    }

    /// Checks the settings; the message names the value at fault.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.rtol.is_finite() && self.rtol > 0.0 && self.rtol < 1.0) {
            return Err(format!(
                "relative tolerance {} must be in (0, 1)",
                self.rtol
            ));
        }
        if let Some(i) = self.atol.iter().position(|a| !(a.is_finite() && *a > 0.0)) {
            return Err(format!(
                "absolute tolerance of state {i} = {} must be positive and finite",
                self.atol[i]
            ));
        }
        if self.max_step.is_nan() || self.max_step <= 0.0 {
            return Err(format!("largest step {} must be positive", self.max_step));
        }
        if self.jacobian_max_age.is_nan() || self.jacobian_max_age <= 0.0 {
            return Err(format!(
                "Jacobian age limit {} must be positive",
                self.jacobian_max_age
            ));
        }
        Ok(())
    }
}

/// What one [`Integrator::advance`] did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    /// Smallest and largest accepted step (s); 0 when none was taken.
    pub h_min: f64,
    pub h_max: f64,
    pub rhs_evaluations: u64,
    pub jacobians: u64,
    pub factorizations: u64,
    /// Whether the call started from an estimated step (a restart).
    pub restarted: bool,
    /// Where the call stopped at a state event ([`Problem::event`]) short of its end.
    #[serde(default)]
    pub event: Option<f64>,
}

impl Default for Stats {
    fn default() -> Self {
        Stats {
            accepted: 0,
            rejected: 0,
            h_min: 0.0,
            h_max: 0.0,
            rhs_evaluations: 0,
            jacobians: 0,
            factorizations: 0,
            restarted: false,
            event: None,
        }
    }
}

impl Stats {
    fn record_accept(&mut self, h: f64) {
        self.h_min = if self.accepted == 0 {
            h
        } else {
            self.h_min.min(h)
        };
        self.h_max = self.h_max.max(h);
        self.accepted += 1;
    }
}

/// Why an integration stopped before the end point (the state is left at `t`).
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// The right-hand side or the factorisation failed.
    Problem { t: f64, message: String },
    /// The error could not be brought below the tolerance with a representable step.
    StepCollapse { t: f64, h: f64, err: f64 },
    /// [`Settings::max_steps`] were spent before the end point.
    TooManySteps { t: f64, steps: u64 },
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Problem { t, message } => write!(f, "at t = {t} s: {message}"),
            Failure::StepCollapse { t, h, err } => write!(
                f,
                "at t = {t} s the step size collapsed to {h:e} s with the error still {err:.3e} times the tolerance"
            ),
            Failure::TooManySteps { t, steps } => write!(
                f,
                "{steps} steps were not enough to reach the end of the interval (stopped at t = {t} s)"
            ),
        }
    }
}

impl std::error::Error for Failure {}

const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 5.0;
/// Growth smaller than this is not taken (keeps W's factorisation).
const GROWTH_DEADBAND: f64 = 1.2;

/// Where [`Integrator::advance_past`] stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Past<const N: usize> {
    /// End of the last step (≥ the requested time).
    pub t_end: f64,
    /// Start of the last step: time and value.
    pub last_start: (f64, Vector<N>),
    pub stats: Stats,
}

/// The carried-over state of the step-size control.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
pub struct Integrator {
    /// The step the controller proposes for the next step; `None` = estimate it.
    pub h_next: Option<f64>,
    /// Time at which the Jacobian in use was evaluated; `None` = refresh it.
    pub jacobian_time: Option<f64>,
    /// Steps accepted with the Jacobian in use.
    #[serde(default)]
    pub jacobian_steps: u64,
}

impl Integrator {
    pub fn new() -> Self {
        Self::default()
    }

    /// Forgets the step size and the Jacobian: the next step starts afresh.
    pub fn restart(&mut self) {
        self.h_next = None;
        self.jacobian_time = None;
        self.jacobian_steps = 0;
    }

    /// Advances `y` from `t0` to exactly `t1` (t1 > t0) with error control.
    pub fn advance<const N: usize, P: Problem<N>>(
        &mut self,
        p: &mut P,
        s: &Settings<N>,
        t0: f64,
        t1: f64,
        y: &mut Vector<N>,
    ) -> Result<Stats, (Failure, Stats)> {
        let mut last = (t0, *y);
        self.dispatch(p, s, t0, t1, y, false, &mut last)
            .map(|(_, st)| st)
    }

    /// Advances `y` from `t0` past `t_min` in steps of the controller's own size (none
    /// shortened to hit `t_min`): the last step ends at or after `t_min`. Returns the
    /// end time, the start (time and value) of the last step, and the statistics; a
    /// caller interpolates inside the last step for the values at `t_min`.
    pub fn advance_past<const N: usize, P: Problem<N>>(
        &mut self,
        p: &mut P,
        s: &Settings<N>,
        t0: f64,
        t_min: f64,
        y: &mut Vector<N>,
    ) -> Result<Past<N>, (Failure, Stats)> {
        let mut last = (t0, *y);
        let (t, st) = self.dispatch(p, s, t0, t_min, y, true, &mut last)?;
        Ok(Past {
            t_end: t,
            last_start: last,
            stats: st,
        })
    }

    /// The method's tableau, then [`Integrator::advance_with`].
    #[allow(clippy::too_many_arguments)]
    fn dispatch<const N: usize, P: Problem<N>>(
        &mut self,
        p: &mut P,
        s: &Settings<N>,
        t0: f64,
        t1: f64,
        y: &mut Vector<N>,
        past: bool,
        last: &mut (f64, Vector<N>),
    ) -> Result<(f64, Stats), (Failure, Stats)> {
        // the transformed coefficients are computed once per process, not per call
        static T34: std::sync::OnceLock<Transformed<4>> = std::sync::OnceLock::new();
        static T2: std::sync::OnceLock<Transformed<2>> = std::sync::OnceLock::new();
        match s.method {
            Method::Ros34pw2 => {
                let tab = T34.get_or_init(|| ROS34PW2.transformed());
                self.advance_with(tab, p, s, t0, t1, y, past, last)
            }
            Method::Ros2 => {
                let tab = T2.get_or_init(|| ROS2.transformed());
                self.advance_with(tab, p, s, t0, t1, y, past, last)
            }
        }
    }

    /// With `past`, steps are not shortened to end at t1 and the integration stops at
    /// the first step end at or after t1 (`last_start` receives that step's start).
    #[allow(clippy::too_many_arguments)]
    fn advance_with<const N: usize, const S: usize, P: Problem<N>>(
        &mut self,
        tab: &Transformed<S>,
        p: &mut P,
        s: &Settings<N>,
        t0: f64,
        t1: f64,
        y: &mut Vector<N>,
        past: bool,
        last_start: &mut (f64, Vector<N>),
    ) -> Result<(f64, Stats), (Failure, Stats)> {
        let mut st = Stats::default();
        let mut t = t0;
        let span = t1 - t0;
        // a step shorter than this cannot move t (relative resolution of t and span)
        let h_floor = 16.0 * f64::EPSILON * t0.abs().max(t1.abs()).max(span);
        let mut h = match self.h_next {
            Some(h) => h,
            None => {
                st.restarted = true;
                initial_step(p, s, tab.embedded_order, t0, span, y, &mut st)
                    .map_err(|m| (Failure::Problem { t, message: m }, st))?
            }
        };
        h = h.min(s.max_step);
        let mut refresh = false;
        let mut just_rejected = false;
        let mut last_failed_err = f64::INFINITY;
        while t < t1 {
            let remaining = t1 - t;
            // even division of what remains; the 1e-9 absorbs host jitter in t and h
            let n = (remaining / h * (1.0 - 1e-9)).ceil().max(1.0);
            let last = n <= 1.0 && !past;
            let hs = if past {
                h
            } else if last {
                remaining
            } else {
                remaining / n
            };
            if cannot_move_t(hs, h_floor) {
                return Err((
                    Failure::StepCollapse {
                        t,
                        h: hs,
                        err: last_failed_err,
                    },
                    st,
                ));
            }
            if st.accepted + st.rejected >= s.max_steps {
                return Err((
                    Failure::TooManySteps {
                        t,
                        steps: st.accepted + st.rejected,
                    },
                    st,
                ));
            }
            let stale = match self.jacobian_time {
                None => true,
                Some(tj) => {
                    t - tj > s.jacobian_max_age || self.jacobian_steps >= s.jacobian_max_steps
                }
            };
            let fresh = refresh || stale;
            let factored = p
                .prepare(t, y, hs * tab.gamma, fresh)
                .map_err(|m| (Failure::Problem { t, message: m }, st))?;
            if fresh {
                self.jacobian_time = Some(t);
                self.jacobian_steps = 0;
                st.jacobians += 1;
            }
            if factored {
                st.factorizations += 1;
            }
            refresh = false;
            let limit = p.step_limit();
            if exceeds_limit(hs, limit) {
                // the fresh Jacobian asks for shorter steps: retake this one shorter
                h = quantize(limit).min(limit);
                continue;
            }
            let (y1, err) = attempt(tab, p, s, t, hs, y, &mut st)
                .map_err(|m| (Failure::Problem { t, message: m }, st))?;
            if err <= 1.0 {
                let mut t_new = if last { t1 } else { t + hs };
                let mut y1 = y1;
                let event = p
                    .event(t, y, t_new, &y1)
                    .map_err(|m| (Failure::Problem { t, message: m }, st))?;
                if let Some((te, ye)) = event {
                    (t_new, y1) = (te, ye);
                }
                p.accepted(t, y, t_new, &y1)
                    .map_err(|m| (Failure::Problem { t, message: m }, st))?;
                *last_start = (t, *y);
                *y = y1;
                t = t_new;
                self.jacobian_steps += 1;
                st.record_accept(hs);
                let fac = growth_factor(err, tab.embedded_order, just_rejected);
                let proposal = quantize(hs * fac);
                // Inside an interval, growth below 20 % is not taken (the even division
                // then repeats the same step and W's factorisation is reused). The last
                // step of an interval may have been shortened to hit t1: its proposal
                // is taken as it is.
                // When the clipped step's error is too small to say anything (growth at
                // its limit), the carried step is kept: slivers do not reset it.
                h = if last {
                    if fac >= FAC_MAX {
                        h.max(proposal)
                    } else {
                        proposal
                    }
                } else {
                    inside_interval(h, hs, proposal)
                };
                h = h.min(s.max_step).min(p.step_limit());
                just_rejected = false;
                if event.is_some() {
                    st.event = Some(t);
                    break;
                }
            } else {
                st.rejected += 1;
                last_failed_err = err;
                h = quantize(hs * shrink_factor(err, tab.embedded_order));
                // a stale Jacobian may be the reason: take a fresh one for the retry
                if self.jacobian_time != Some(t) {
                    refresh = true;
                }
                just_rejected = true;
            }
        }
        self.h_next = Some(h);
        Ok((t, st))
    }
}

/// The largest step of the grid 2^(k/4) not above `h`: step proposals move in ratios
/// of 2^(1/4) ≈ 1.19, so the last bits of a host's time or step size (0.01 sent as
/// 0.00999999999999979) do not change the step sequence, and W's factorisation is
/// reused while the proposal stays in one cell.
pub fn quantize(h: f64) -> f64 {
    if !(h.is_finite() && h > 0.0) {
        return h;
    }
    let k = (4.0 * libm::log2(h) + 1e-9).floor();
    libm::exp2(k / 4.0)
}

/// Weighted RMS norm with the error scale of `y0` and `y1`.
fn error_norm<const N: usize>(
    s: &Settings<N>,
    e: &Vector<N>,
    y0: &Vector<N>,
    y1: &Vector<N>,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let sc = s.atol[i] + s.rtol * y0[i].abs().max(y1[i].abs());
        let r = e[i] / sc;
        sum += r * r;
    }
    let v = (sum / N as f64).sqrt();
    if v.is_nan() {
        f64::INFINITY
    } else {
        v
    }
}

/// One step of size h from (t, y): the new value and its error norm (∞ if a stage
/// was not finite).
#[allow(clippy::needless_range_loop)]
fn attempt<const N: usize, const S: usize, P: Problem<N>>(
    tab: &Transformed<S>,
    p: &mut P,
    s: &Settings<N>,
    t: f64,
    h: f64,
    y: &Vector<N>,
    st: &mut Stats,
) -> Result<(Vector<N>, f64), String> {
    let hg = h * tab.gamma;
    let mut u = [Vector::<N>::zeros(); S];
    let (f1, hft) = p.first_stage(t, h, y)?;
    st.rhs_evaluations += 1;
    for i in 0..S {
        let mut rhs = if i == 0 {
            f1
        } else {
            let mut yi = *y;
            for j in 0..i {
                if tab.a[i][j] != 0.0 {
                    yi += u[j] * tab.a[i][j];
                }
            }
            if !yi.iter().all(|v| v.is_finite()) {
                return Ok((*y, f64::INFINITY));
            }
            st.rhs_evaluations += 1;
            p.rhs(t + tab.alpha_sum[i] * h, &yi)?
        };
        for j in 0..i {
            rhs += u[j] * (tab.c[i][j] / h);
        }
        add_time_column(&mut rhs, &hft, tab.gamma_sum[i]);
        u[i] = p.solve(&rhs) * hg;
    }
    let mut y1 = *y;
    for j in 0..S {
        y1 += u[j] * tab.m[j];
    }
    let e = embedded_error(&u, &tab.e);
    if !y1.iter().all(|v| v.is_finite()) {
        return Ok((*y, f64::INFINITY));
    }
    Ok((y1, error_norm(s, &e, y, &y1)))
}

/// A stage's time-column term h·A_t·γ_i. Any fixed A_t keeps a W-method's order (zero
/// included); on the tests' problems its whole effect on ROS34PW2's solution is below
/// rounding.
fn add_time_column<const N: usize>(rhs: &mut Vector<N>, hft: &Vector<N>, gamma_sum: f64) {
    *rhs += hft * gamma_sum;
}

/// The embedded method's error estimate Σ e_j·u_j (its sign is immaterial: only its norm is
/// used).
fn embedded_error<const N: usize, const S: usize>(u: &[Vector<N>; S], e: &[f64; S]) -> Vector<N> {
    let mut err = Vector::<N>::zeros();
    for j in 0..S {
        err += u[j] * e[j];
    }
    err
}

/// Whether a step `hs` is longer than the problem's step limit (beyond rounding).
fn exceeds_limit(hs: f64, limit: f64) -> bool {
    hs > limit * (1.0 + 1e-9)
}

/// The factor on an accepted step of error `err` (in units of the tolerance) for the next:
/// the elementary controller 0.9·err^(−1/(q+1)) of an embedded method of order q, at least
/// 0.2, at most 5 — or 1 right after a rejection, so a step that just failed does not grow.
fn growth_factor(err: f64, embedded_order: u32, just_rejected: bool) -> f64 {
    let fac = SAFETY * libm::pow(err.max(1e-10), -1.0 / (embedded_order as f64 + 1.0));
    fac.clamp(FAC_MIN, if just_rejected { 1.0 } else { FAC_MAX })
}

/// The factor on a rejected step of error `err` for its retry: the same controller, at
/// least 0.2 and at most 0.9 (a retry is always shorter); 0.25 when the error is not finite.
fn shrink_factor(err: f64, embedded_order: u32) -> f64 {
    if err.is_finite() {
        (SAFETY * libm::pow(err, -1.0 / (embedded_order as f64 + 1.0))).clamp(FAC_MIN, 0.9)
    } else {
        0.25
    }
}

/// The next step inside an interval after an accepted step `hs` whose controller proposes
/// `proposal`, the carried step being `h`: a shorter proposal is taken, a longer one only if
/// it grows by at least 20 % (below that the even division repeats the same step and W's
/// factorisation is reused).
fn inside_interval(h: f64, hs: f64, proposal: f64) -> f64 {
    if proposal < hs || proposal >= GROWTH_DEADBAND * hs {
        proposal
    } else {
        h
    }
}

/// Whether a step `h` is too short to move t, below `floor` (a step exactly at the floor
/// still moves it; which side the boundary falls on is not observable).
fn cannot_move_t(h: f64, floor: f64) -> bool {
    h < floor
}

/// Starting step (Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4): from the sizes of
/// y, f and an estimate of f's rate of change, the step whose local error would be
/// about 1 % of the tolerance, at most 100 times the first guess and at most the span.
fn initial_step<const N: usize, P: Problem<N>>(
    p: &mut P,
    s: &Settings<N>,
    order: u32,
    t: f64,
    span: f64,
    y: &Vector<N>,
    st: &mut Stats,
) -> Result<f64, String> {
    let sc = Vector::<N>::from_fn(|i, _| s.atol[i] + s.rtol * y[i].abs());
    let norm = |v: &Vector<N>| (v.component_div(&sc).norm_squared() / N as f64).sqrt();
    let f0 = p.rhs(t, y)?;
    st.rhs_evaluations += 1;
    let (d0, d1) = (norm(y), norm(&f0));
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(span)
    .min(s.max_step);
    let y1 = y + f0 * h0;
    let f1 = p.rhs(t + h0, &y1)?;
    st.rhs_evaluations += 1;
    let d2 = norm(&(f1 - f0)) / h0;
    let dm = d1.max(d2);
    let h1 = if !dm.is_finite() {
        h0 * 1e-3
    } else if dm <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        libm::pow(0.01 / dm, 1.0 / (order as f64 + 1.0))
    };
    Ok((100.0 * h0).min(h1).min(span).min(s.max_step).max(1e-12))
}

/// A dense problem: f and its Jacobian as closures, W factorised by LU with partial
/// pivoting. For small systems and for tests; structured systems implement [`Problem`]
/// directly.
pub struct DenseProblem<const N: usize, F, J>
where
    F: FnMut(f64, &Vector<N>) -> Vector<N>,
    J: FnMut(f64, &Vector<N>) -> nalgebra::SMatrix<f64, N, N>,
{
    pub f: F,
    pub jacobian: J,
    a: Option<nalgebra::SMatrix<f64, N, N>>,
    lu: Option<(f64, DenseLu<N>)>,
}

/// LU factors with partial pivoting of an N×N matrix (row-permuted, unit lower).
#[derive(Debug, Clone)]
pub struct DenseLu<const N: usize> {
    lu: nalgebra::SMatrix<f64, N, N>,
    perm: [usize; N],
}

impl<const N: usize> DenseLu<N> {
    /// `None` if a pivot is zero or not finite.
    pub fn new(mut m: nalgebra::SMatrix<f64, N, N>) -> Option<Self> {
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        for k in 0..N {
            let (mut best, mut piv) = (k, m[(k, k)].abs());
            for r in k + 1..N {
                if m[(r, k)].abs() > piv {
                    best = r;
                    piv = m[(r, k)].abs();
                }
            }
            if !(piv.is_finite() && piv > 0.0) {
                return None;
            }
            if best != k {
                m.swap_rows(k, best);
                perm.swap(k, best);
            }
            let d = m[(k, k)];
            for r in k + 1..N {
                let l = m[(r, k)] / d;
                m[(r, k)] = l;
                for c in k + 1..N {
                    m[(r, c)] -= l * m[(k, c)];
                }
            }
        }
        Some(DenseLu { lu: m, perm })
    }

    pub fn solve(&self, b: &Vector<N>) -> Vector<N> {
        let mut x = Vector::<N>::from_fn(|i, _| b[self.perm[i]]);
        for i in 0..N {
            for k in 0..i {
                x[i] -= self.lu[(i, k)] * x[k];
            }
        }
        for i in (0..N).rev() {
            for k in i + 1..N {
                x[i] -= self.lu[(i, k)] * x[k];
            }
            x[i] /= self.lu[(i, i)];
        }
        x
    }
}

impl<const N: usize, F, J> DenseProblem<N, F, J>
where
    F: FnMut(f64, &Vector<N>) -> Vector<N>,
    J: FnMut(f64, &Vector<N>) -> nalgebra::SMatrix<f64, N, N>,
{
    pub fn new(f: F, jacobian: J) -> Self {
        DenseProblem {
            f,
            jacobian,
            a: None,
            lu: None,
        }
    }
}

impl<const N: usize, F, J> Problem<N> for DenseProblem<N, F, J>
where
    F: FnMut(f64, &Vector<N>) -> Vector<N>,
    J: FnMut(f64, &Vector<N>) -> nalgebra::SMatrix<f64, N, N>,
{
    fn rhs(&mut self, t: f64, y: &Vector<N>) -> Result<Vector<N>, String> {
        Ok((self.f)(t, y))
    }

    fn prepare(&mut self, t: f64, y: &Vector<N>, hg: f64, refresh: bool) -> Result<bool, String> {
        if refresh || self.a.is_none() {
            self.a = Some((self.jacobian)(t, y));
            self.lu = None;
        }
        if let Some((h, _)) = &self.lu {
            if *h == hg {
                return Ok(false);
            }
        }
        let a = self.a.as_ref().expect("set above");
        let w = nalgebra::SMatrix::<f64, N, N>::identity() - a * hg;
        let lu = DenseLu::new(w).ok_or("the iteration matrix I − hγA is singular")?;
        self.lu = Some((hg, lu));
        Ok(true)
    }

    fn solve(&self, b: &Vector<N>) -> Vector<N> {
        match &self.lu {
            Some((_, lu)) => lu.solve(b),
            None => Vector::repeat(f64::NAN),
        }
    }
}

#[cfg(test)]
mod tests;
