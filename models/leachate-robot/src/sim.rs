//! The native simulator: the plant, its state and the stepping used by doStep. Also
//! usable without FMI (benchmarks, reference solutions, examples).
use crate::config::{Config, TrajectoryMode};
use crate::plant::{Command, Inputs, Outputs, Plant, Y};
use crate::solver::{ros2_step, Factored};
use manipulator::kinematics::inverse;
use manipulator::{Vec3, Vec5};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Simulator {
    /// Immutable while stepping; shared by clones (FMU state snapshots, rollback copies).
    pub plant: Arc<Plant>,
    pub max_step: f64,
    pub y: Y,
    /// Desired configuration for external trajectories (last valid one).
    pub held: Vec5,
    /// Whether the last external target was valid.
    pub target_valid: bool,
    pub cmd: Command,
    pub out: Outputs,
    pub time: f64,
    /// Running max |tcp − tcp_ref| per axis since the start (m).
    pub max_error: Vec3,
    /// Sub-steps taken since the start.
    pub substeps: u64,
    /// Joints whose load pressure is at the supply limit (warned once per episode).
    pub at_supply_limit: [bool; 5],
    /// Where the current Jacobian was taken.
    pub anchor: Option<Anchor>,
    #[serde(skip)]
    lu: LuCache,
    /// What `cmd` was computed for (a cache key; recomputing gives the same bits).
    #[serde(skip)]
    cmd_key: Option<CommandKey>,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct CommandKey {
    t: f64,
    inputs: Inputs,
    held: Vec5,
}

/// Internal steps one doStep may take before it is refused (≈ seconds of compute):
/// a doStep never runs unbounded, whatever step size a host sends.
pub const MAX_SUBSTEPS: f64 = 1e6;

/// Why a step was not taken.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The request cannot be served (nothing changed).
    TooLong(String),
    /// The integration failed (the caller rolls back).
    Failed(String),
}

impl std::fmt::Display for StepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepError::TooLong(m) | StepError::Failed(m) => f.write_str(m),
        }
    }
}

/// Simulated time after which the integration Jacobian is re-evaluated (s).
pub const JACOBIAN_REFRESH: f64 = 0.05;

/// The point where the frozen Jacobian was evaluated, and the sub-step it was factorised for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Anchor {
    pub y: Y,
    pub cmd: Command,
    pub inputs: Inputs,
    pub hs: f64,
    pub since: f64,
}

/// The factorisation, shared between clones (a cache: not part of the serialised state,
/// rebuilt from the anchor when missing).
#[derive(Clone, Default)]
struct LuCache(Option<Arc<Factored>>);

impl std::fmt::Debug for LuCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "LuCache(factorised)"
        } else {
            "LuCache(empty)"
        })
    }
}

impl PartialEq for LuCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl Simulator {
    /// Builds the plant, calibrates if asked, and starts in static equilibrium at the
    /// command of `start_time`.
    pub fn new(config: &Config, inputs: &Inputs, start_time: f64) -> Result<Simulator, String> {
        if !(config.max_step.is_finite() && config.max_step > 0.0) {
            return Err(format!(
                "solver.max_step = {} must be positive",
                config.max_step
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
        let mut s = Simulator {
            plant: Arc::new(plant),
            max_step: config.max_step,
            y,
            held,
            target_valid,
            cmd,
            out,
            time: start_time,
            max_error: Vec3::zeros(),
            substeps: 0,
            at_supply_limit: [false; 5],
            anchor: None,
            lu: LuCache::default(),
            cmd_key: None,
        };
        s.track_error();
        Ok(s)
    }

    fn track_error(&mut self) {
        let e = self.out.tcp - self.out.tcp_ref;
        for i in 0..3 {
            self.max_error[i] = self.max_error[i].max(e[i].abs());
        }
    }

    /// Replaces the plant (after a tunable parameter changed); cached work derived from
    /// the old one is dropped.
    pub fn set_plant(&mut self, plant: Plant) {
        self.plant = Arc::new(plant);
        self.cmd_key = None;
        self.anchor = None;
        self.lu = LuCache::default();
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
            let limit = 0.95 * (inp.p_supply - a.tank_pressure);
            let now = self.out.p_load[j].abs() >= limit;
            if now && !self.at_supply_limit[j] {
                out.push(format!(
                    "J{}: load pressure {:.2} MPa is at the limit of the supply ({:.2} MPa): the actuator cannot hold its load",
                    j + 1,
                    self.out.p_load[j] / 1e6,
                    inp.p_supply / 1e6
                ));
            }
            self.at_supply_limit[j] = now;
        }
        out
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

    /// The factorised iteration matrix for sub-step `hs`: reused while the sub-step, the
    /// supply pressure and the temperature stay the same and the last Jacobian is less
    /// than [`JACOBIAN_REFRESH`] old; rebuilt deterministically from its anchor after a
    /// state restore, so a restored run continues bit-identically.
    fn factored(&mut self, t: f64, hs: f64, inp: &Inputs) -> Result<Arc<Factored>, String> {
        let fresh = match &self.anchor {
            // Tolerances, not bit equality: hosts send 0.00999999999999979 for 0.01 and
            // drift in the last bits of t; the schedule must not depend on that, or two
            // hosts stepping the same scenario would refresh at different points. Using
            // the factorisation for a sub-step within 1e-9 of its own is exact for a
            // W-method (it is W for a slightly scaled A).
            Some(a) => {
                (a.hs - hs).abs() <= 1e-9 * hs
                    && a.inputs.p_supply.to_bits() == inp.p_supply.to_bits()
                    && a.inputs.temperature.to_bits() == inp.temperature.to_bits()
                    && t - a.since < JACOBIAN_REFRESH - 0.5 * hs
            }
            None => false,
        };
        if !fresh {
            self.anchor = Some(Anchor {
                y: self.y,
                cmd: self.cmd,
                inputs: *inp,
                hs,
                since: t,
            });
            self.lu = LuCache::default();
        }
        if let Some(lu) = &self.lu.0 {
            return Ok(lu.clone());
        }
        let a = self.anchor.as_ref().expect("anchor set above");
        let k = self.plant.stiffness(a.inputs.temperature);
        let jac = self.plant.jacobian(&a.y, &a.cmd, &a.inputs, &k);
        let lu = Arc::new(Factored::new(&jac, a.hs).ok_or("the integration matrix is singular")?);
        self.lu = LuCache(Some(lu.clone()));
        Ok(lu)
    }

    /// Advances from `t` to exactly `t + h`.
    pub fn step(&mut self, t: f64, h: f64, inp: &Inputs) -> Result<(), StepError> {
        self.step_inner(t, h, inp)
    }

    fn step_inner(&mut self, t: f64, h: f64, inp: &Inputs) -> Result<(), StepError> {
        let k = self.plant.stiffness(inp.temperature);
        // 0.010000000000000002 / 0.005 must give 2 sub-steps, not 3 (host step jitter)
        let substeps = (h / self.max_step * (1.0 - 1e-9)).ceil().max(1.0);
        if substeps > MAX_SUBSTEPS {
            return Err(StepError::TooLong(format!(
                "a communication step of {h} s needs {substeps:.0} internal steps of at most {} s; \
                 at most {MAX_SUBSTEPS:.0} are taken per doStep (split the step or raise solver.max_step)",
                self.max_step
            )));
        }
        let n = substeps as usize;
        let hs = h / n as f64;
        let w = self.factored(t, hs, inp).map_err(StepError::Failed)?;
        let w = &*w;
        let mut y = self.y;
        // The previous step ended with the command at this time: reuse it when nothing it
        // depends on has changed (same time, inputs, held target; the plant is replaced
        // only through `set_plant`, which forgets the key).
        let key = CommandKey {
            t,
            inputs: *inp,
            held: self.held,
        };
        let mut cmd0 = if self.cmd_key.as_ref() == Some(&key) {
            self.cmd
        } else {
            self.plant
                .command(t, &self.held, inp)
                .map_err(StepError::Failed)?
        };
        for i in 0..n {
            let t0 = t + i as f64 * hs;
            let t1 = if i + 1 == n {
                t + h
            } else {
                t + (i + 1) as f64 * hs
            };
            let cmd1 = self
                .plant
                .command(t1, &self.held, inp)
                .map_err(StepError::Failed)?;
            let plant = &self.plant;
            let hh = t1 - t0;
            // The arm terms (FK, M, RNEA, Cholesky) depend on y only: once for both
            // evaluations at y. Their difference is h·∂f/∂t, the command's motion over the
            // sub-step with the state held — formed without dividing by h, so slivers
            // (OMSimulator's 4e-11 s, denormal steps) need no special case.
            let arm = plant.arm_terms(&y, inp);
            let f1 = plant.rhs_with(&arm, &y, &cmd0, inp, &k);
            let df_t = plant.rhs_with(&arm, &y, &cmd1, inp, &k) - f1;
            y = ros2_step(w, t0, hh, &y, &f1, &df_t, |_, yy| {
                plant.rhs(yy, &cmd1, inp, &k)
            });
            cmd0 = cmd1;
        }
        self.finish(y, cmd0, t + h, n as u64, inp)
    }

    fn finish(
        &mut self,
        y: Y,
        cmd: Command,
        t: f64,
        substeps: u64,
        inp: &Inputs,
    ) -> Result<(), StepError> {
        if let Some(i) = y.iter().position(|v| !v.is_finite()) {
            return Err(StepError::Failed(format!(
                "the integration diverged (state {i} = {})",
                y[i]
            )));
        }
        self.substeps += substeps;
        self.y = y;
        self.cmd = cmd;
        self.cmd_key = Some(CommandKey {
            t,
            inputs: *inp,
            held: self.held,
        });
        self.time = t;
        self.out = self.plant.outputs(&self.y, &self.cmd, inp);
        self.track_error();
        Ok(())
    }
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
