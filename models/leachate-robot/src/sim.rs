//! The native simulator: the plant, its state and the error-controlled stepping used by
//! doStep. Also usable without FMI (benchmarks, reference solutions, examples).
//!
//! Inside a communication step the inputs are held; the plant is integrated by the
//! `integrator` crate (ROS34PW2 by default) with the analytic Jacobian of
//! [`Plant::jacobian`] factorised by [`Factored`]. The step size carries over from one
//! doStep to the next. Inputs set between steps are steps in time: a change too small to
//! matter before the next internal step is taken there; otherwise the integration starts
//! again at the communication point from the current state and ends its steps at the
//! next point, with the step size, the Jacobian and its eigen-analysis carried over unless
//! the change is large (`Simulator::input_change`). A parameter change restarts fully
//! (fresh Jacobian, step estimated anew).
use crate::config::{Config, TrajectoryMode};
use crate::plant::{
    regularised, Command, InputRates, Inputs, Jmat, Modes, Outputs, Plant, Stored, EN, Y,
};
use crate::solver::Factored;
use integrator::{Failure, Integrator, Method, Problem, Settings, Stats};
use manipulator::kinematics::inverse;
use manipulator::{Vec3, Vec5};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

mod changes;
pub mod eigen;
mod events;
mod restore;
use events::merged;
mod linearisation;
mod sampling;

use changes::Change;
pub use changes::{ABSORB, CARRY_OVER};
pub use linearisation::{
    unstable_step_limit, Anchor, WholeAnalyses, ANALYSIS_EVERY, ANALYSIS_PIECES,
    MAX_ANALYSIS_PIECES, UNSTABLE_RATE,
};
use linearisation::{LuCache, StoredCache};
pub use sampling::Ahead;
use sampling::Sampler;
pub use sampling::MAX_ERROR_SAMPLES;

pub const NY: usize = crate::plant::NY;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulator {
    /// Immutable while stepping; shared by clones (FMU state snapshots, rollback copies).
    pub plant: Arc<Plant>,
    /// Tolerances, method and limits of the integrator.
    pub settings: Settings<NY>,
    pub y: Y,
    /// The motors' friction modes (a discrete state: each changes at a located zero of its
    /// switching function, [`Plant::switching`]). With the interpolation on, the modes the
    /// next internal step starts with: a change located inside the step already taken past
    /// the current time (`ahead`) is in force from its end.
    #[serde(default = "regularised")]
    pub modes: Modes,
    /// Friction mode changes since the start (located events).
    #[serde(default)]
    pub mode_changes: u64,
    /// Desired configuration for external trajectories (last valid one).
    pub held: Vec5,
    /// Whether the last external target was valid.
    pub target_valid: bool,
    /// The command at `time`. Inside an integration step already taken it is the
    /// reported one ([`Plant::reported_command`]: no rate); start an integration from
    /// `plant.command` instead.
    pub cmd: Command,
    pub out: Outputs,
    pub time: f64,
    /// Running max |tcp − tcp_ref| per axis since the start (m).
    pub max_error: Vec3,
    /// Accepted and rejected integration steps since the start.
    pub steps: u64,
    pub rejected: u64,
    /// What the last doStep's integration did.
    pub last: Stats,
    /// Joints whose load pressure is at the supply limit (warned once per episode).
    pub at_supply_limit: [bool; 5],
    /// End stops touched since the start (bit 2j: joint j's lower stop, 2j + 1 its upper),
    /// and those already warned of (each once per run).
    pub stops_hit: u16,
    pub stops_warned: u16,
    /// Energy stored at the start (J), the work input steps did on the joint springs (a
    /// stiffness change with temperature; a jump of the ideal actuators' command), and the
    /// stiffnesses the stored energy was last evaluated with.
    pub stored0: f64,
    pub input_work: f64,
    pub k_used: Vec5,
    /// The step-size control's carried state.
    pub integrator: Integrator,
    /// What the last step was taken with (a change is a discontinuity: restart).
    pub last_inputs: Option<(Inputs, Vec5)>,
    /// The last step interpolated its inputs.
    #[serde(default)]
    pub ramped: bool,
    /// The host drives the step in pieces that end at the internal steps (FMI 3.0
    /// intermediate update): a changed input's integration then runs its own step, as
    /// the piece asks, rather than ending at the communication point.
    #[serde(default)]
    pub pieces: bool,
    /// Input changes at communication points that restarted the integration fully
    /// (the others carried the step size and the Jacobian over; see
    /// `Simulator::input_change`).
    #[serde(default)]
    pub full_restarts: u64,
    /// Input changes taken at the next internal step (`Simulator::input_change`).
    #[serde(default)]
    pub absorbed: u64,
    /// Where the Jacobian in use was evaluated (rebuilt from here after a restore).
    pub anchor: Option<Anchor>,
    /// Internal steps may run past communication points (see [`Config::interpolate`]).
    pub interpolate: bool,
    /// The last internal step, when it ends after the current time.
    pub ahead: Option<Ahead>,
    /// Period of the error samples inside doSteps (s; 0: none), from
    /// [`Config::error_sample_period`].
    pub sample_period: f64,
    #[serde(skip)]
    lu: LuCache,
    #[serde(skip)]
    stored_cache: StoredCache,
    /// Eigen-analyses made at once by this instance (a diagnostic, not state).
    #[serde(skip)]
    pub whole_analyses: WholeAnalyses,
}

/// Internal steps one doStep may take before it is discarded (≈ 2 s of compute): a
/// doStep never runs unbounded, whatever step size a host sends.
pub const MAX_STEPS: u64 = 100_000;

pub use crate::config::{MAX_TOLERANCE, MIN_TOLERANCE};

/// The largest internal step when `solver.max_step` is 0, unless the doStep is longer (s).
/// Outputs at communication points inside a step are its cubic Hermite interpolant; over the
/// steps of tens of seconds the error control allows an arm at rest (its motors stuck), the
/// interpolant's end slopes put 1.2 mm/s of velocity at the tool that is not there (the
/// supply failure of `test_hydraulic_limits.py`); steps of 1 s keep it at the state's own
/// 1.4 µm/s. A doStep longer than this reads no point inside its steps: its steps may be as
/// long as it is.
pub const DEFAULT_MAX_STEP: f64 = 1.0;

/// Simulated time after which the integration Jacobian is re-evaluated (s).
pub const JACOBIAN_REFRESH: f64 = 1.0;

/// Accepted steps after which the integration Jacobian is re-evaluated. Without it, steps
/// that end at every communication point (an input moving at each) saw no rejection for a
/// whole second through the start of the paper line and shrank to 0.77 ms under a stale
/// Jacobian; with it they stay at the 10 ms communication step (moving_inputs example).
pub const JACOBIAN_REFRESH_STEPS: u64 = 20;

/// A step size below this (s) is reported as a collapse warning.
pub const STEP_WARNING: f64 = 1e-7;

/// The energy books (J); see [`Simulator::energy`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energy {
    /// The integrals, indexed by [`crate::plant::energy`].
    pub integrals: [f64; crate::plant::energy::N],
    pub stored: Stored,
    pub input_work: f64,
    pub balance: f64,
}

/// Why a step was not taken.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The request cannot be served (nothing changed).
    TooLong(String),
    /// The error could not be controlled (the caller rolls back; the host may retry
    /// with a smaller communication step).
    Discard(String),
    /// The integration failed (the caller rolls back).
    Failed(String),
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::TooLong(m) | StepError::Discard(m) | StepError::Failed(m) => f.write_str(m),
        }
    }
}

/// The relative tolerance in force: the parameter, else the host's, else the default.
pub fn relative_tolerance(config: &Config, experiment: Option<f64>) -> f64 {
    if config.tolerance > 0.0 {
        config.tolerance
    } else {
        experiment.unwrap_or(crate::config::DEFAULT_TOLERANCE)
    }
}

/// The integrator settings of a configuration (errors name the parameter).
pub fn settings_of(config: &Config, experiment: Option<f64>) -> Result<Settings<NY>, String> {
    let rtol = relative_tolerance(config, experiment);
    if !(rtol.is_finite() && (MIN_TOLERANCE..=MAX_TOLERANCE).contains(&rtol)) {
        return Err(format!(
            "the relative tolerance {rtol:e} (solver.tolerance or the host's) must be in [{MIN_TOLERANCE:e}, {MAX_TOLERANCE}]: \
             below it double precision cannot deliver what is asked"
        ));
    }
    for (name, v) in [
        ("solver.atol_angle", config.atol_angle),
        ("solver.atol_rate", config.atol_rate),
        ("solver.atol_pressure", config.atol_pressure),
        ("solver.atol_spool", config.atol_spool),
        ("solver.energy_scale", config.energy_scale),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("{name} = {v} must be positive and finite"));
        }
    }
    if !(config.max_step.is_finite() && config.max_step >= 0.0) {
        return Err(format!(
            "solver.max_step = {} must be ≥ 0 (0: no limit)",
            config.max_step
        ));
    }
    let method = match config.method {
        0 => Method::Ros34pw2,
        1 => Method::Ros2,
        m => return Err(format!("solver.method = {m} (0 ROS34PW2, 1 ROS2)")),
    };
    let mut atol = Y::zeros();
    for i in 0..5 {
        atol[i] = config.atol_angle;
        atol[5 + i] = config.atol_rate;
        let o = crate::plant::act(i);
        use crate::plant::slot;
        atol[o + slot::SPOOL] = config.atol_spool;
        atol[o + slot::P_A] = config.atol_pressure;
        atol[o + slot::P_B] = config.atol_pressure;
        atol[o + slot::OMEGA] = config.atol_rate;
        atol[o + slot::THETA] = config.atol_angle;
        atol[o + slot::INTEGRAL] = config.atol_angle;
    }
    for e in 0..crate::plant::energy::N {
        atol[crate::plant::EN + e] = rtol * config.energy_scale;
    }
    let mut s = Settings::new(rtol, atol);
    s.method = method;
    s.max_step = if config.max_step > 0.0 {
        config.max_step
    } else {
        f64::INFINITY
    };
    s.jacobian_max_age = JACOBIAN_REFRESH;
    s.jacobian_max_steps = JACOBIAN_REFRESH_STEPS;
    s.max_steps = MAX_STEPS;
    s.validate()?;
    Ok(s)
}

/// The plant seen by the integrator over one communication step (inputs held).
struct Stepper<'a> {
    plant: &'a Plant,
    inp: &'a Inputs,
    /// The inputs' derivatives, from `inp` at `t0`.
    rates: crate::plant::InputRates,
    t0: f64,
    held: &'a Vec5,
    k: Vec5,
    /// Commands by time (a handful per step: the stage times and the step ends).
    cmds: [(u64, Command); 8],
    next: usize,
    anchor: &'a mut Option<Anchor>,
    lu: &'a mut LuCache,
    /// This doStep's error samples inside the steps taken.
    sampler: Option<Sampler>,
    /// End stops touched at the ends of the steps taken (bits as [`Simulator::stops_hit`]).
    stops: u16,
    /// Eigen-analyses made at once in this doStep.
    analysed: u32,
    /// The friction modes of this integration (changed between calls at its events).
    modes: Modes,
    /// Mode changes made by this integration.
    changes: u64,
}

impl Stepper<'_> {
    /// The inputs at time t: held, or interpolated from their derivatives.
    fn inputs_at(&self, t: f64) -> Inputs {
        self.rates.at(self.inp, self.t0, t)
    }

    fn command(&mut self, t: f64) -> Result<Command, String> {
        let key = t.to_bits();
        if let Some((_, c)) = self.cmds.iter().find(|(k, _)| *k == key) {
            return Ok(*c);
        }
        let c = self.plant.command(t, self.held, &self.inputs_at(t))?;
        self.cmds[self.next] = (key, c);
        self.next = (self.next + 1) % self.cmds.len();
        Ok(c)
    }
}

impl Problem<NY> for Stepper<'_> {
    fn rhs(&mut self, t: f64, y: &Y) -> Result<Y, String> {
        let c = self.command(t)?;
        Ok(self
            .plant
            .rhs(y, &c, &self.inputs_at(t), &self.k, &self.modes))
    }

    /// f(t, y) and h·A_t = f(t + h, y) − f(t, y) with y held: the command's motion over
    /// the step. The arm terms (FK, M, RNEA, Cholesky) depend on y only and are formed
    /// once for both; no division by h, so slivers need no special case.
    fn first_stage(&mut self, t: f64, h: f64, y: &Y) -> Result<(Y, Y), String> {
        let c0 = self.command(t)?;
        let c1 = self.command(t + h)?;
        if !self.rates.is_zero() {
            // interpolated inputs: the tool force moves the arm terms too
            let (u0, u1) = (self.inputs_at(t), self.inputs_at(t + h));
            let f0 = self.plant.rhs(y, &c0, &u0, &self.k, &self.modes);
            let f1 = self.plant.rhs(y, &c1, &u1, &self.k, &self.modes);
            return Ok((f0, f1 - f0));
        }
        let arm = self.plant.arm_terms(y, self.inp);
        let f0 = self
            .plant
            .rhs_with(&arm, y, &c0, self.inp, &self.k, &self.modes);
        let f1 = self
            .plant
            .rhs_with(&arm, y, &c1, self.inp, &self.k, &self.modes);
        Ok((f0, f1 - f0))
    }

    fn prepare(&mut self, t: f64, y: &Y, hg: f64, refresh: bool) -> Result<bool, String> {
        self.linearise(t, y, refresh)?;
        if let Some((h, _)) = &self.lu.lu {
            // Tolerances, not bit equality: hosts send 0.00999999999999979 for 0.01 and
            // drift in the last bits of t; reusing the factorisation for an hγ within
            // 1e-9 of its own is exact for a W-method (it is W for a slightly scaled A),
            // and keeps the work (and the bits) the same whichever host steps the FMU.
            if (h - hg).abs() <= 1e-9 * hg {
                return Ok(false);
            }
        }
        let jac = self.lu.jac.as_ref().expect("set above");
        let f = Factored::new(jac, hg).ok_or("the integration matrix is singular")?;
        self.lu.lu = Some((hg, Arc::new(f)));
        Ok(true)
    }

    fn step_limit(&self) -> f64 {
        // the anchor's: the last eigen-analysis, part of the state
        self.anchor
            .as_ref()
            .and_then(|a| a.step_limit)
            .unwrap_or(f64::INFINITY)
    }

    fn solve(&self, b: &Y) -> Y {
        match &self.lu.lu {
            Some((_, f)) => f.solve(b),
            None => Y::repeat(f64::NAN),
        }
    }

    /// The first zero of a mode's switching function inside the step ([`Stepper::locate`]).
    fn event(&mut self, t0: f64, y0: &Y, t1: f64, y1: &Y) -> Result<Option<(f64, Y)>, String> {
        self.locate(t0, y0, t1, y1)
    }

    fn accepted(&mut self, t0: f64, y0: &Y, t1: f64, y1: &Y) -> Result<(), String> {
        self.stops |= stops_touched(self.plant, y1);
        self.advance_analysis(ANALYSIS_PIECES);
        let Some(mut s) = self.sampler else {
            return Ok(());
        };
        let (plant, held) = (self.plant, self.held);
        s.sample(plant, held, (t0, y0), (t1, y1), || {
            Ok((self.rhs(t0, y0)?, self.rhs(t1, y1)?))
        })?;
        self.sampler = Some(s);
        Ok(())
    }
}

impl Simulator {
    /// Builds the plant, calibrates if asked, and starts in static equilibrium at the
    /// command of `start_time`, with the default tolerance unless `config` sets one.
    pub fn new(config: &Config, inputs: &Inputs, start_time: f64) -> Result<Simulator, String> {
        Self::with_experiment(config, inputs, start_time, None)
    }

    /// [`Simulator::new`] with the host's experiment tolerance (if it defined one).
    pub fn with_experiment(
        config: &Config,
        inputs: &Inputs,
        start_time: f64,
        experiment_tolerance: Option<f64>,
    ) -> Result<Simulator, String> {
        let settings = settings_of(config, experiment_tolerance)?;
        let period = config.error_sample_period;
        if !(period.is_finite() && (0.0..=1.0).contains(&period)) {
            return Err(format!(
                "tcp_error.sample_period = {period} s must be in [0, 1] (0: at communication points only)"
            ));
        }
        for (j, a) in config.actuators.iter().enumerate() {
            if config.hydraulics && inputs.p_supply <= a.tank_pressure {
                return Err(format!(
                    "p_supply = {} Pa must exceed the tank pressure {} Pa of actuator J{}",
                    inputs.p_supply,
                    a.tank_pressure,
                    j + 1
                ));
            }
        }
        let mut plant = Plant::new(config, inputs.p_supply)?;
        if plant.mode == TrajectoryMode::PaperLine {
            plant.check_line()?;
        }
        if config.calibration {
            plant.offsets = plant.teach_in(inputs, &Vec3::from(config.calibration_residual))?;
        }
        let (held, target_valid) = initial_target(&plant, inputs)?;
        let cmd = plant.command(start_time, &held, inputs)?;
        let y = plant.equilibrium(&cmd, inputs)?;
        let out = plant.outputs(&y, &cmd, inputs);
        let k_used = plant.stiffness(inputs.temperature);
        let stored0 = plant.stored(&y, &cmd, &k_used).total();
        let mut modes = plant.modes_at(&y, &cmd, &k_used, inputs);
        modes.sampled_at = plant.samples_before(start_time);
        let mut s = Simulator {
            plant: Arc::new(plant),
            settings,
            y,
            modes,
            mode_changes: 0,
            held,
            target_valid,
            cmd,
            out,
            time: start_time,
            max_error: Vec3::zeros(),
            steps: 0,
            rejected: 0,
            last: Stats::default(),
            at_supply_limit: [false; 5],
            stops_hit: 0,
            stops_warned: 0,
            stored0,
            input_work: 0.0,
            k_used,
            integrator: Integrator::new(),
            last_inputs: None,
            ramped: false,
            full_restarts: 0,
            absorbed: 0,
            pieces: false,
            anchor: None,
            interpolate: config.interpolate,
            ahead: None,
            sample_period: config.error_sample_period,
            lu: LuCache::default(),
            stored_cache: StoredCache::default(),
            whole_analyses: WholeAnalyses::default(),
        };
        s.track_error();
        s.prime(inputs);
        Ok(s)
    }

    fn track_error(&mut self) {
        let e = self.out.tcp - self.out.tcp_ref;
        for i in 0..3 {
            self.max_error[i] = self.max_error[i].max(e[i].abs());
        }
    }

    /// Replaces the plant (after a tunable parameter changed): cached work derived from
    /// the old one is dropped and the integration restarts.
    pub fn set_plant(&mut self, plant: Plant) {
        // the modes stay: what they track (dry friction, encoders) is fixed, not tunable
        self.plant = Arc::new(plant);
        self.stored_cache = StoredCache::default();
        self.restart();
    }

    /// Replaces the integrator settings (tolerances, method, step limit).
    pub fn set_settings(&mut self, settings: Settings<NY>) {
        if settings != self.settings {
            self.settings = settings;
            self.restart();
        }
    }

    /// Switches interpolation past communication points on or off.
    pub fn set_interpolate(&mut self, on: bool) {
        if on != self.interpolate {
            self.interpolate = on;
            self.restart();
        }
    }

    /// Forgets the step size, the Jacobian and any step past the current time (a
    /// discontinuity); the integration goes on from the current state.
    pub fn restart(&mut self) {
        self.ahead = None;
        self.integrator.restart();
        self.anchor = None;
        self.lu = LuCache::default();
        self.last_inputs = None;
    }

    /// The energy books at the current time: the integrals, what is stored, and the
    /// balance sources − losses − (stored − stored at the start), which the integration's
    /// accuracy alone keeps from 0.
    pub fn energy(&self) -> Energy {
        let stored = self.stored_now();
        Energy {
            integrals: std::array::from_fn(|i| self.energy_integral(i)),
            stored,
            input_work: self.input_work,
            balance: self.balance_with(&stored),
        }
    }

    /// One energy integral ([`crate::plant::energy`]) now (J): a state, nothing computed.
    pub fn energy_integral(&self, i: usize) -> f64 {
        self.y[EN + i]
    }

    /// The energy stored now (J): one forward pass and mass matrix.
    pub fn stored_now(&self) -> Stored {
        let key = (self.y, self.cmd.theta_cmd, self.k_used);
        if let Some((y, theta, k, stored)) = self.stored_cache.0.get() {
            if (y, theta, k) == key {
                return stored;
            }
        }
        let stored = self.plant.stored(&self.y, &self.cmd, &self.k_used);
        self.stored_cache.0.set(Some((key.0, key.1, key.2, stored)));
        stored
    }

    /// The books' balance with the stored energy `stored` of the current state.
    pub fn balance_with(&self, stored: &Stored) -> f64 {
        use crate::plant::energy as e;
        let losses: f64 = e::LOSSES.iter().map(|&i| self.energy_integral(i)).sum();
        self.energy_integral(e::SUPPLIED) + self.energy_integral(e::EXTERNAL) + self.input_work
            - losses
            - (stored.total() - self.stored0)
    }

    /// End stops touched for the first time since the last call: one message each, once
    /// per run.
    pub fn stop_warnings(&mut self) -> Vec<String> {
        self.stops_hit |= stops_touched(&self.plant, &self.y);
        let new = self.stops_hit & !self.stops_warned;
        self.stops_warned |= new;
        let r = &self.plant.model.robot;
        (0..10)
            .filter(|b| new & (1 << b) != 0)
            .map(|b| {
                let (j, upper) = (b / 2, b % 2 == 1);
                let jt = &r.joints[j];
                format!(
                    "J{} reached its {} end stop by t = {} s (q{} = {:.2}°, range {:.1}°…{:.1}°): the arm rests on it",
                    j + 1,
                    if upper { "upper" } else { "lower" },
                    self.time,
                    j + 1,
                    self.y[j].to_degrees(),
                    jt.min.to_degrees(),
                    jt.max.to_degrees()
                )
            })
            .collect()
    }

    /// Joints that have just reached the supply limit (|p_L| ≥ 95 % of p_s − p_t): the
    /// actuator can no longer hold its load and the arm sags; reported once until the
    /// pressure recovers.
    pub fn supply_warnings(&mut self, inp: &Inputs) -> Vec<String> {
        let mut out = vec![];
        if !self.plant.hydraulics {
            return out;
        }
        for j in 0..5 {
            let a = &self.plant.actuators[j].params;
            // an episode starts at 95 % of the available pressure and ends below 85 %:
            // a load pressure hovering at the limit is reported once, not at every step
            let span = inp.p_supply - a.tank_pressure;
            let p = self.out.p_load[j].abs();
            let now = if self.at_supply_limit[j] {
                p >= 0.85 * span
            } else {
                p >= 0.95 * span
            };
            if now && !self.at_supply_limit[j] {
                out.push(if span <= 0.0 {
                    format!(
                        "J{}: the supply ({:.2} MPa) is no higher than the tank ({:.2} MPa): the actuator cannot hold its load",
                        j + 1,
                        inp.p_supply / 1e6,
                        a.tank_pressure / 1e6
                    )
                } else {
                    format!(
                        "J{}: load pressure {:.2} MPa is at the limit of the supply ({:.2} MPa): the actuator cannot hold its load",
                        j + 1,
                        self.out.p_load[j] / 1e6,
                        inp.p_supply / 1e6
                    )
                });
            }
            self.at_supply_limit[j] = now;
        }
        out
    }

    /// Model Exchange: brings the command and the outputs to time `t` with the current
    /// state and `inp`, and returns the state derivative there. Inputs that changed since
    /// the last evaluation are a step of the inputs: what it does to the springs' energy
    /// (a stiffness change with temperature; a jump of the ideal actuators' command) is
    /// booked as input work, as in Co-Simulation.
    pub fn me_evaluate(&mut self, t: f64, inp: &Inputs) -> Result<Y, String> {
        let p = self.plant.clone();
        let k_new = p.stiffness(inp.temperature);
        // an external target follows the inputs continuously (the last valid one is held
        // while they ask for an unreachable one): no discrete state changes between events
        let target = match target_of(&p, inp) {
            Some(Ok(q)) => q,
            _ => self.held,
        };
        let cmd = p.command(t, &target, inp)?;
        if let Some((before, held)) = self.last_inputs {
            if before != *inp || held != target {
                let old = p.command(t, &held, &before)?;
                self.input_work +=
                    p.elastic(&self.y, &cmd, &k_new) - p.elastic(&self.y, &old, &self.k_used);
            }
        }
        self.k_used = k_new;
        self.last_inputs = Some((*inp, target));
        self.ahead = None;
        self.cmd = cmd;
        self.time = t;
        self.out = p.outputs(&self.y, &cmd, inp);
        Ok(p.rhs(&self.y, &cmd, inp, &k_new, &self.modes))
    }

    /// The state derivative at the current state, command and inputs (the command of a
    /// communication point inside an integration step is the reported one, without the
    /// set-point's rate).
    pub fn derivative_now(&self, inp: &Inputs) -> Y {
        self.plant
            .rhs(&self.y, &self.cmd, inp, &self.k_used, &self.modes)
    }

    /// Model Exchange: ∂ẏ/∂y at the last [`Simulator::me_evaluate`]. The analytic
    /// Jacobian of [`Plant::jacobian`] is exact for the kinematic rows and the actuators;
    /// the rows it approximates (the arm's accelerations, whose gravity and Coriolis terms
    /// it leaves out) and the energy books' rows (which the integrator does not need) are
    /// taken by central differences over the states they depend on.
    pub fn me_jacobian(&self, inp: &Inputs) -> Jmat {
        let p = &self.plant;
        let mut jm = p.jacobian(&self.y, &self.cmd, inp, &self.k_used, &self.modes);
        let nominal = nominals();
        for c in 0..EN {
            let h = 1e-7 * self.y[c].abs().max(nominal[c]);
            let (mut up, mut down) = (self.y, self.y);
            up[c] += h;
            down[c] -= h;
            let fu = p.rhs(&up, &self.cmd, inp, &self.k_used, &self.modes);
            let fd = p.rhs(&down, &self.cmd, inp, &self.k_used, &self.modes);
            for r in (5..10).chain(EN..NY) {
                jm[(r, c)] = (fu[r] - fd[r]) / (2.0 * h);
            }
        }
        jm
    }

    /// Model Exchange: the host accepted a step ending at the evaluated time. The running
    /// maximum of the TCP error, the end stops and the supply limit are tracked here (at
    /// the host's steps, as Co-Simulation tracks them at its own), and an external target
    /// is taken up.
    pub fn me_completed_step(&mut self, inp: &Inputs) -> Vec<String> {
        self.track_error();
        let mut w = self.supply_warnings(inp);
        w.extend(self.stop_warnings());
        w.extend(self.update_target(inp));
        w
    }

    /// Model Exchange: the next time event after `t`, at which the host restarts its
    /// integrator: where the paper line's profile changes piece (start, end of the first ramp,
    /// start of the last, end; none for external targets), or a digital servo samples.
    pub fn next_time_event(&self, t: f64) -> Option<f64> {
        let sample = self.plant.next_sample(&self.modes).map(|(ts, _)| ts.max(t));
        let line = self.next_line_event(t);
        match (sample, line) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }

    /// The next piece of the paper line's profile after `t` ([`Simulator::next_time_event`]).
    fn next_line_event(&self, t: f64) -> Option<f64> {
        if self.plant.mode != TrajectoryMode::PaperLine {
            return None;
        }
        let l = &self.plant.line;
        let r = l.ramp.max(0.0);
        let eps = 1e-12 * t.abs().max(1.0);
        [0.0, r, l.duration - r, l.duration]
            .into_iter()
            .filter(|&e| e > t + eps)
            .reduce(f64::min)
    }

    /// Takes the external target from the inputs if it is valid; otherwise keeps the
    /// last valid one and returns the reason as a warning.
    pub fn update_target(&mut self, inp: &Inputs) -> Option<String> {
        let r = target_of(&self.plant, inp);
        match r {
            None => None,
            Some(Ok(q)) => {
                self.held = q;
                self.target_valid = true;
                None
            }
            Some(Err(e)) => {
                let was = self.target_valid;
                self.target_valid = false;
                was.then(|| format!("{e}; holding the last valid command"))
            }
        }
    }

    /// The end of the internal step that the next call of [`Simulator::step`] from `t` would
    /// take first, no later than `t_end`: the step already taken past `t` (`ahead`), or the
    /// integrator's next step size; `t_end` when neither is known (after a restart).
    pub fn next_internal_point(&self, t: f64, t_end: f64) -> f64 {
        let end = match (&self.ahead, self.interpolate, self.integrator.h_next) {
            (Some(a), true, _) if a.t1 > t => a.t1,
            (_, _, Some(h)) => t + h,
            _ => t_end,
        };
        end.min(t_end)
    }

    /// Advances from `t` to exactly `t + h` with the inputs `inp` held.
    pub fn step(&mut self, t: f64, h: f64, inp: &Inputs) -> Result<(), StepError> {
        self.step_interpolated(t, h, inp, &InputRates::default())
    }

    /// Advances from `t` to exactly `t + h` with the inputs `inp` (their values at `t`)
    /// interpolated by their first derivatives `rates` (fmi2SetRealInputDerivatives).
    pub fn step_interpolated(
        &mut self,
        t: f64,
        h: f64,
        inp: &Inputs,
        rates: &InputRates,
    ) -> Result<(), StepError> {
        let rates = *rates;
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::TooLong(format!(
                "a step of {h} s cannot be taken"
            )));
        }
        if self.sample_period > 0.0 && h / self.sample_period > MAX_ERROR_SAMPLES {
            return Err(StepError::TooLong(format!(
                "a doStep of {h} s would take {:.3e} error samples at tcp_error.sample_period = {} s (at most {MAX_ERROR_SAMPLES:e}): take shorter communication steps or a longer sample period",
                h / self.sample_period,
                self.sample_period
            )));
        }
        // a step with interpolated inputs neither continues one nor is continued: the step
        // already taken past its end (`ahead`) ran on other inputs
        let continuing =
            self.last_inputs == Some((*inp, self.held)) && rates.is_zero() && !self.ramped;
        // only the TLM wave (and the velocity its feed-forward uses) changed: a new wave at
        // every communication point is the port's normal working, not a discontinuity worth
        // a fresh step estimate and Jacobian (a W-method keeps its order with the old one)
        let wave_only = !continuing
            && rates.is_zero()
            && !self.ramped
            && self
                .last_inputs
                .is_some_and(|(before, held)| held == self.held && before.same_but_wave(inp));
        let ramped = self.ramped || !rates.is_zero();
        self.ramped = !rates.is_zero();
        // the command at t under the new inputs, when the restart had to make it
        let mut restart_cmd = None;
        // steps may run past the next communication point (as while the inputs stay)
        let mut past = continuing;
        let change = if continuing || wave_only {
            None
        } else {
            Some(self.input_change(t, inp, ramped))
        };
        // taken at the next internal step: the step already taken stands
        let absorbed = matches!(change, Some(Change::Absorb));
        if absorbed {
            self.absorbed += 1;
            past = true;
        }
        if !continuing && !absorbed {
            // inputs set between steps are steps in time: the integration restarts from the
            // current state (the step taken past the last point ran on the old inputs), with
            // the step size and the Jacobian carried over a small change
            match change {
                Some(Change::Carry { cmd, past: p }) => {
                    restart_cmd = cmd;
                    past = p;
                }
                Some(Change::Restart(cmd)) => {
                    restart_cmd = cmd;
                    self.integrator.restart();
                    // the anchor initialisation made, still at this state and these inputs,
                    // is what the restart would make: kept (with its Jacobian and analysis)
                    if !self.anchor_is_fresh_at(t, inp) {
                        self.anchor = None;
                        self.lu = LuCache::default();
                    }
                    self.full_restarts += 1;
                }
                _ => {}
            }
            self.ahead = None;
            // what the step did to the springs' energy is work of the input (the state is
            // continuous; the stiffness, and without hydraulics the motor side, may jump)
            let k_new = self.plant.stiffness(inp.temperature);
            let p = &self.plant;
            // with hydraulics the motor side is a state: only the stiffness can jump, and an
            // input step that leaves it (any but the temperature's) does no work
            if !p.hydraulics || k_new != self.k_used {
                let before = p.elastic(&self.y, &self.cmd, &self.k_used);
                let after = if p.hydraulics {
                    p.elastic(&self.y, &self.cmd, &k_new)
                } else {
                    let cmd = match restart_cmd {
                        Some(c) => c,
                        None => p.command(t, &self.held, inp).map_err(StepError::Failed)?,
                    };
                    restart_cmd = Some(cmd);
                    p.elastic(&self.y, &cmd, &k_new)
                };
                self.input_work += after - before;
                self.k_used = k_new;
            }
        }
        let t1 = t + h;
        let plant = self.plant.clone();
        // the inputs at the step's end (interpolated, or as held): the outputs'
        let end_inputs = rates.at(inp, t, t1);
        let inp_end = &end_inputs;
        let mut sampler = Sampler::new(self.sample_period, t, t1);
        if let (Some(s), Some(a), true) = (&mut sampler, &self.ahead, self.interpolate) {
            // the part of the doStep inside the step already taken
            s.sample(&plant, &self.held, (a.t0, &a.y0), (a.t1, &a.y1), || {
                Ok((a.f0, a.f1))
            })
            .map_err(StepError::Failed)?;
        }
        if self.interpolate {
            if let Some(a) = &self.ahead {
                if t1 <= a.t1 {
                    // inside the step already taken
                    let y = a.at(t1);
                    // for the outputs only: the next step starts from the end of the
                    // one taken (`ahead`), or after a restart from a fresh command
                    let (cmd, tcp_ref) = plant
                        .reported_command(t1, &self.held, inp_end)
                        .map_err(StepError::Failed)?;
                    // an absorbed change is judged against the inputs the step ran with
                    if !absorbed {
                        self.last_inputs = Some((*inp, self.held));
                    }
                    let sampled = sampler.map(|s| s.max);
                    return self.finish(
                        y,
                        cmd,
                        (Some(tcp_ref), sampled),
                        t1,
                        Stats::default(),
                        inp_end,
                    );
                }
            }
        }
        let mut cmds = [(u64::MAX, Command::default()); 8];
        // from the end of the step already taken, or from the current state
        let (t_start, mut y) = match (&self.ahead, self.interpolate) {
            (Some(a), true) => {
                // its end's command, unless an absorbed change moved the force the
                // compensator feeds forward (the next step runs with the inputs now)
                let same = self
                    .last_inputs
                    .is_some_and(|(b, _)| b.command_force() == inp.command_force());
                if same {
                    cmds[0] = (a.t1.to_bits(), a.cmd1);
                }
                (a.t1, a.next.map_or(a.y1, |(_, y)| y))
            }
            _ => {
                // the previous step ended with the command at this time (the host's t
                // may differ from it in the last bits): reuse it. It is a full command:
                // reported ones are made only inside `ahead`, which this branch follows
                // only after a restart, and a restart ends `continuing`
                if continuing && (self.time - t).abs() <= 1e-12 * t.abs().max(1.0) {
                    cmds[0] = (t.to_bits(), self.cmd);
                } else if let Some(c) = restart_cmd {
                    cmds[0] = (t.to_bits(), c);
                }
                (t, self.y)
            }
        };
        let k = plant.stiffness(inp.temperature);
        let capped;
        let settings = if self.settings.max_step.is_infinite() {
            capped = Settings {
                max_step: DEFAULT_MAX_STEP.max(h),
                ..self.settings.clone()
            };
            &capped
        } else {
            &self.settings
        };
        let mut stepper = Stepper {
            plant: &plant,
            inp,
            rates,
            t0: t,
            held: &self.held,
            k,
            cmds,
            next: 1,
            anchor: &mut self.anchor,
            lu: &mut self.lu,
            sampler,
            stops: 0,
            analysed: 0,
            // from the end of the step already taken: its modes there
            modes: match (&self.ahead, self.interpolate) {
                (Some(a), true) => a.next.map_or(self.modes, |(m, _)| m),
                _ => self.modes,
            },
            changes: 0,
        };
        let fail = |s: &mut Self, f: Failure, st: Stats| {
            s.last = st;
            match f {
                Failure::Problem { .. } => StepError::Failed(f.to_string()),
                Failure::StepCollapse { .. } | Failure::TooManySteps { .. } => {
                    StepError::Discard(format!(
                    "the integration error could not be controlled: {f} (relative tolerance {:e})",
                    s.settings.rtol
                ))
                }
            }
        };
        // an input that changed at this point by more than it can absorb will likely change
        // at the next one too: end the steps there (a step past it would be thrown away,
        // and the next would start from an interpolated state)
        if self.interpolate && (past || self.pieces) {
            // through the events before t1; one at or after it ends the step taken past it
            let mut from = t_start;
            let mut total = Stats::default();
            let (t_end, (t_last, y_last), stats) = loop {
                let r = self
                    .integrator
                    .advance_past(&mut stepper, settings, from, t1, &mut y);
                let (t_end, last, st) = match r {
                    Ok(v) => (v.t_end, v.last_start, v.stats),
                    Err((f, st)) => return Err(fail(self, f, merged(total, st))),
                };
                total = merged(total, st);
                match st.event {
                    Some(te) if te < t1 => {
                        if stepper
                            .switch_modes(te, &mut y)
                            .map_err(StepError::Failed)?
                        {
                            self.integrator.jacobian_time = None;
                        }
                        if total.accepted + total.rejected >= self.settings.max_steps {
                            return Err(fail(
                                self,
                                Failure::TooManySteps {
                                    t: te,
                                    steps: total.accepted + total.rejected,
                                },
                                total,
                            ));
                        }
                        from = te;
                    }
                    _ => break (t_end, last, total),
                }
            };
            let event_past = stats.event.is_some_and(|te| te >= t1);
            let (y_now, (cmd, tcp_ref), ahead) = if t_end > t1 {
                let f0 = stepper.rhs(t_last, &y_last).map_err(StepError::Failed)?;
                let f1 = stepper.rhs(t_end, &y).map_err(StepError::Failed)?;
                // the next step starts from the step's end in the new modes (and the state
                // they set); until it does, the points inside the step are the old ones'
                let mut next = None;
                if event_past {
                    let (before, mut y_next) = (stepper.modes, y);
                    if stepper
                        .switch_modes(t_end, &mut y_next)
                        .map_err(StepError::Failed)?
                    {
                        self.integrator.jacobian_time = None;
                    }
                    next = Some((stepper.modes, y_next));
                    stepper.modes = before;
                }
                let a = Ahead {
                    t0: t_last,
                    y0: y_last,
                    f0,
                    t1: t_end,
                    y1: y,
                    f1,
                    cmd1: stepper.command(t_end).map_err(StepError::Failed)?,
                    next,
                };
                // t1 lies inside the step just taken: the next step starts from its end
                // (`ahead`), so the outputs need only the reported command
                let reported = plant
                    .reported_command(t1, &self.held, inp_end)
                    .map_err(StepError::Failed)?;
                (a.at(t1), (reported.0, Some(reported.1)), Some(a))
            } else {
                if event_past
                    && stepper
                        .switch_modes(t1, &mut y)
                        .map_err(StepError::Failed)?
                {
                    self.integrator.jacobian_time = None;
                }
                let cmd = stepper.command(t1).map_err(StepError::Failed)?;
                (y, (cmd, None), None)
            };
            self.mode_changes += stepper.changes;
            self.modes = stepper.modes;
            let sampled = stepper.sampler.map(|s| s.max);
            self.stops_hit |= stepper.stops;
            self.whole_analyses.0 += u64::from(stepper.analysed);
            self.ahead = ahead;
            self.last_inputs = Some((*inp, self.held));
            return self.finish(y_now, cmd, (tcp_ref, sampled), t1, stats, inp_end);
        }
        let mut from = t_start;
        let mut stats = Stats::default();
        loop {
            let r = self
                .integrator
                .advance(&mut stepper, settings, from, t1, &mut y);
            let st = match r {
                Ok(st) => st,
                Err((f, st)) => return Err(fail(self, f, merged(stats, st))),
            };
            stats = merged(stats, st);
            let Some(te) = st.event else { break };
            if stepper
                .switch_modes(te, &mut y)
                .map_err(StepError::Failed)?
            {
                self.integrator.jacobian_time = None;
            }
            if stats.accepted + stats.rejected >= self.settings.max_steps {
                let steps = stats.accepted + stats.rejected;
                return Err(fail(self, Failure::TooManySteps { t: te, steps }, stats));
            }
            if te >= t1 {
                break;
            }
            from = te;
        }
        self.mode_changes += stepper.changes;
        self.modes = stepper.modes;
        let cmd = stepper.command(t1).map_err(StepError::Failed)?;
        let sampled = stepper.sampler.map(|s| s.max);
        self.stops_hit |= stepper.stops;
        self.whole_analyses.0 += u64::from(stepper.analysed);
        self.last_inputs = Some((*inp, self.held));
        self.finish(y, cmd, (None, sampled), t1, stats, inp_end)
    }

    fn finish(
        &mut self,
        y: Y,
        cmd: Command,
        (tcp_ref, sampled): (Option<Vec3>, Option<Vec3>),
        t: f64,
        stats: Stats,
        inp: &Inputs,
    ) -> Result<(), StepError> {
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return Err(StepError::Failed(format!(
                "the integration diverged (state {i} = {})",
                y[i]
            )));
        }
        self.steps += stats.accepted;
        self.rejected += stats.rejected;
        self.last = stats;
        self.y = y;
        self.cmd = cmd;
        self.time = t;
        self.out = match tcp_ref {
            Some(r) => self
                .plant
                .outputs_with_reference(&self.y, &self.cmd, inp, r),
            None => self.plant.outputs(&self.y, &self.cmd, inp),
        };
        self.track_error();
        if let Some(m) = sampled {
            self.max_error = self.max_error.sup(&m);
        }
        Ok(())
    }
}

/// Nominal magnitudes of the states: 1 rad, 1 rad/s, the full spool stroke, 10 MPa,
/// 1 rad·s for the servo integrals and 1 kJ for the energy books.
pub fn nominals() -> Y {
    use crate::plant::slot;
    let mut n = Y::from_element(1.0);
    for j in 0..5 {
        let o = crate::plant::act(j);
        n[o + slot::P_A] = 1e7;
        n[o + slot::P_B] = 1e7;
    }
    for e in 0..crate::plant::energy::N {
        n[EN + e] = 1e3;
    }
    n
}

/// The end stops `y` presses on (bits as [`Simulator::stops_hit`]).
fn stops_touched(plant: &Plant, y: &Y) -> u16 {
    let mut bits = 0;
    for (j, jt) in plant.model.robot.joints.iter().enumerate() {
        if y[j] < jt.min {
            bits |= 1 << (2 * j);
        } else if y[j] > jt.max {
            bits |= 1 << (2 * j + 1);
        }
    }
    bits
}

/// For external trajectories: the desired configuration the inputs ask for, or why not.
fn target_of(plant: &Plant, inp: &Inputs) -> Option<Result<Vec5, String>> {
    match plant.mode {
        TrajectoryMode::PaperLine => None,
        TrajectoryMode::TcpTarget => {
            Some(inverse(&plant.model, &inp.tcp_target).map_err(|e| e.to_string()))
        }
        TrajectoryMode::JointTargets => {
            let r = &plant.model.robot;
            for i in 0..5 {
                let (v, j) = (inp.q_target[i], &r.joints[i]);
                if v < j.min || v > j.max {
                    return Some(Err(format!(
                        "q_target[{}] = {:.4}° is outside the joint range {:.1}°…{:.1}°",
                        i + 1,
                        v.to_degrees(),
                        j.min.to_degrees(),
                        j.max.to_degrees()
                    )));
                }
            }
            Some(Ok(inp.q_target))
        }
    }
}

fn initial_target(plant: &Plant, inp: &Inputs) -> Result<(Vec5, bool), String> {
    match target_of(plant, inp) {
        None => Ok((Vec5::zeros(), true)),
        Some(Ok(q)) => Ok((q, true)),
        Some(Err(e)) => Err(format!("the initial target is invalid: {e}")),
    }
}
