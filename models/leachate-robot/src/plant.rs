//! The coupled plant and its controller, as one ODE system y' = f(t, y).
//!
//! ```text
//! M(q)q̈ + C(q,q̇)q̇ + g(q) = τ_s + τ_stop(q, q̇) + Jᵀ(q)F,   τ_s = K(T)(θ − q) + D(θ̇ − q̇)
//! τ_stop: the end stops beyond the joint ranges (`manipulator::robot::Joint::end_stop`)
//! hydraulics on:  per joint, actuator states (x_v, p_A, p_B, ω, θ) driven by τ_load = τ_s_j,
//!                 servo integrator z_j, valve command from the PI servo on θ_j
//! hydraulics off: θ = θ_cmd(t), θ̇ = θ̇_cmd(t)   (ideal actuators, the paper's assumption)
//! θ_cmd = θ_d + K̂⁻¹τ̂(θ_d) [+ K̂⁻¹Jᵀ F] + teach-in offsets
//! ```
//! State layout (50): q (0–4), q̇ (5–9), per joint j: x_v, p_A, p_B, ω, θ, z at 10 + 6j, then
//! the energy integrals at 40–49 ([`energy`]).
use crate::config::{Config, TrajectoryMode};
use hydraulics::{Actuator, ActuatorInput, ActuatorState, Servo, ServoState};
use manipulator::compensator::{
    compensation_angles, compensation_angles_from, needs_forward_pass, Compensation,
    CompensatorBelief,
};
use manipulator::dynamics::{
    gravity_from, mass_matrix_from, mass_matrix_with, potential_energy_from, rnea_with,
    tool_force_torque, BodyFrames,
};
use manipulator::kinematics::{forward, inverse, inverse_rate, same_geometry, Kinematics};
use manipulator::robot::StopForce;
use manipulator::statics::compliant_equilibrium;
use manipulator::trajectory::{pose_a, PaperLine};
use manipulator::{Model, Vec3, Vec5};
use serde::{Deserialize, Serialize};

/// States of one joint's block: the actuator's and the servo integrator.
pub const BLOCK: usize = hydraulics::actuator::NS + 1;
/// Offset of the energy integrals (see [`energy`]).
pub const EN: usize = 10 + 5 * BLOCK;
pub const NY: usize = EN + energy::N;
pub type Y = nalgebra::SVector<f64, NY>;
pub type Jmat = nalgebra::SMatrix<f64, NY, NY>;

/// Offset of joint j's actuator states.
pub const fn act(j: usize) -> usize {
    10 + BLOCK * j
}

/// The energy integrals after the joint blocks (J since the start): what the sources put in
/// and what every loss took out, integrated with the states. Nothing depends on them.
pub mod energy {
    pub const N: usize = 10;
    /// Hydraulic supply p_s·Q_s − p_t·Q_r (hydraulics on) or the ideal actuators' drive
    /// τ_s·θ̇_cmd (off).
    pub const SUPPLIED: usize = 0;
    /// Work of the tool force on the arm, F·v_tcp.
    pub const EXTERNAL: usize = 1;
    pub const THROTTLING: usize = 2;
    pub const LEAKAGE: usize = 3;
    pub const RELIEF: usize = 4;
    pub const MAKEUP: usize = 5;
    /// The reducers' mesh friction.
    pub const REDUCER: usize = 6;
    pub const MOTOR_VISCOUS: usize = 7;
    /// The joint dampers D·(θ̇ − q̇)².
    pub const JOINT_DAMPING: usize = 8;
    pub const END_STOPS: usize = 9;
    /// The loss integrals.
    pub const LOSSES: [usize; 8] = [
        THROTTLING,
        LEAKAGE,
        RELIEF,
        MAKEUP,
        REDUCER,
        MOTOR_VISCOUS,
        JOINT_DAMPING,
        END_STOPS,
    ];
}

/// Energy stored in a state (J).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Stored {
    /// ½q̇ᵀM(q)q̇ of the arm plus the motors' J_m·(N·ω)²/2.
    pub kinetic: f64,
    /// Gravity, Σ m·g0·z.
    pub potential: f64,
    /// The joint springs ½K(θ − q)² and the end stops.
    pub elastic: f64,
    /// The oil's compression energy.
    pub oil: f64,
}

impl Stored {
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential + self.elastic + self.oil
    }
}

/// Offsets inside a joint's block.
pub mod slot {
    pub const SPOOL: usize = 0;
    pub const P_A: usize = 1;
    pub const P_B: usize = 2;
    pub const OMEGA: usize = 3;
    pub const THETA: usize = 4;
    pub const INTEGRAL: usize = 5;
}

/// Inputs held over a communication step (SI: N, Pa, K, rad, m), each an FMU input
/// declared on its field.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, fmu_src::Parameters)]
pub struct Inputs {
    /// Force on the tool (world frame)
    #[fmu(vr = 200, name = "F_tool.{xyz}", input, unit = "N", min = -1e5, max = 1e5)]
    pub force: Vec3,
    /// Joint target for trajectory = 0
    #[fmu(
        vr = 210,
        name = "q_target[{}]",
        len = 5,
        input,
        unit = "rad",
        display = "deg"
    )]
    pub q_target: Vec5,
    /// TCP target for trajectory = 1 (drill along +X)
    #[fmu(vr = 220, name = "tcp_target.{xyz}", input, unit = "m", display = "mm")]
    pub tcp_target: Vec3,
    /// Supply pressure of the power unit
    #[fmu(vr = 230, input, unit = "Pa", display = "MPa", min = crate::config::SUPPLY_RANGE.0, max = crate::config::SUPPLY_RANGE.1)]
    pub p_supply: f64,
    /// Structure temperature (joint stiffness drift)
    #[fmu(
        vr = 231,
        input,
        unit = "K",
        display = "degC",
        min = 200.0,
        max = 400.0
    )]
    pub temperature: f64,
}

/// The controller's command at one time.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Command {
    /// Desired link angles (rad).
    pub theta_d: Vec5,
    /// Compensation angles (rad).
    pub comp: Vec5,
    /// Motor-side set-point θ_d + comp + offsets (rad).
    pub theta_cmd: Vec5,
    /// Its rate (rad/s); zero in a command for reporting only
    /// ([`Plant::reported_command`]), which no integration starts from.
    pub omega_cmd: Vec5,
}

/// The plant compiled from a [`Config`]: immutable while stepping.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub model: Model,
    pub actuators: [Actuator; 5],
    pub servos: [Servo; 5],
    pub belief: CompensatorBelief,
    pub damping: Vec5,
    pub hydraulics: bool,
    pub compensation: Compensation,
    pub mode: TrajectoryMode,
    pub line: PaperLine,
    /// Teach-in offsets (rad), zero without calibration.
    pub offsets: Vec5,
    /// The supply pressure the servo gains were computed for (Pa).
    pub tuned_supply: f64,
}

/// State-only terms of the arm dynamics at one y.
#[derive(Debug, Clone)]
pub struct ArmTerms {
    pub q: Vec5,
    pub qd: Vec5,
    pub chol: Option<nalgebra::Cholesky<f64, nalgebra::Const<5>>>,
    /// Jᵀ·F − (C q̇ + g) (N·m).
    pub load: Vec5,
    /// Jᵀ·F (N·m).
    pub jtf: Vec5,
}

/// Everything an output needs, computed from a state.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    pub tcp: Vec3,
    /// TCP velocity J(q)·q̇ (m/s).
    pub tcp_velocity: Vec3,
    pub tcp_ref: Vec3,
    pub q: Vec5,
    pub theta: Vec5,
    pub tau_gravity: Vec5,
    pub spool: Vec5,
    pub p_load: Vec5,
    pub p_a: Vec5,
    pub p_b: Vec5,
    /// Oil drawn from the supply (m³/s, negative when pushed back into it).
    pub q_supply: f64,
    /// Oil returned to the tank (m³/s, negative when the make-up valves draw from it).
    pub q_return: f64,
}

impl Outputs {
    /// All zeros (before initialisation).
    pub const ZERO: Outputs = Outputs {
        tcp: Vec3::new(0.0, 0.0, 0.0),
        tcp_velocity: Vec3::new(0.0, 0.0, 0.0),
        tcp_ref: Vec3::new(0.0, 0.0, 0.0),
        q: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        theta: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        tau_gravity: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        spool: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        p_load: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        p_a: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        p_b: Vec5::new(0.0, 0.0, 0.0, 0.0, 0.0),
        q_supply: 0.0,
        q_return: 0.0,
    };
}

impl Plant {
    pub fn new(c: &Config, p_supply: f64) -> Result<Plant, String> {
        let model = Model::new(c.robot.clone()).map_err(|e| e.to_string())?;
        let mut actuators = Vec::with_capacity(5);
        for (j, a) in c.actuators.iter().enumerate() {
            actuators
                .push(Actuator::new(a.clone()).map_err(|e| format!("actuator J{}: {e}", j + 1))?);
        }
        let actuators: [Actuator; 5] = actuators.try_into().expect("five actuators");
        let servos =
            std::array::from_fn(|j| Servo::new(c.servos[j].clone(), &actuators[j], p_supply));
        let belief = CompensatorBelief::new(
            &c.robot,
            c.comp_stiffness_scale,
            c.comp_mass_scale,
            c.comp_length_scale,
        )
        .map_err(|e| e.to_string())?;
        let compensation = Compensation::from_code(c.compensation)
            .ok_or_else(|| format!("compensation = {} (0…3)", c.compensation))?;
        let mode = TrajectoryMode::from_code(c.trajectory)
            .ok_or_else(|| format!("trajectory = {} (0…2)", c.trajectory))?;
        for (i, d) in c.joint_damping.iter().enumerate() {
            if !(d.is_finite() && *d >= 0.0) {
                return Err(format!("joint_damping[{}] = {d} must be ≥ 0", i + 1));
            }
        }
        Ok(Plant {
            model,
            actuators,
            servos,
            belief,
            damping: Vec5::from_column_slice(&c.joint_damping),
            hydraulics: c.hydraulics,
            compensation,
            mode,
            line: c.line.clone(),
            offsets: Vec5::zeros(),
            tuned_supply: p_supply,
        })
    }

    pub fn stiffness(&self, temperature: f64) -> Vec5 {
        self.model.robot.stiffness(temperature)
    }

    /// Desired link angles on the built-in line at time t (rad).
    fn line_target(&self, t: f64) -> Result<Vec5, String> {
        let mut q = inverse(&self.model, &self.line.position(t)).map_err(|e| e.to_string())?;
        let j = self.line.ripple_joint.clamp(1, 5) - 1;
        q[j] += self.line.ripple_angle(t);
        Ok(q)
    }

    /// The desired link angles θ_d at time t: on the line, or the held external target.
    pub fn desired(&self, t: f64, held: &Vec5) -> Result<Vec5, String> {
        match self.mode {
            TrajectoryMode::PaperLine => self.line_target(t),
            _ => Ok(*held),
        }
    }

    /// |tcp − tcp_ref| per axis in the state `y` at time t (what `tcp_error_max` tracks).
    pub fn tcp_error(&self, t: f64, y: &Y, held: &Vec5) -> Result<Vec3, String> {
        let q = Vec5::from_fn(|i, _| y[i]);
        let tcp = forward(&self.model, &q).tcp;
        let tcp_ref = forward(&self.model, &self.desired(t, held)?).tcp;
        Ok((tcp - tcp_ref).abs())
    }

    fn set_point(&self, theta_d: &Vec5, force: &Vec3) -> (Vec5, Vec5) {
        let comp = compensation_angles(self.compensation, &self.belief, theta_d, force);
        (comp, theta_d + comp + self.offsets)
    }

    /// The command at time t without its rate ([`Plant::command`] adds it), and the reference
    /// TCP forward(θ_d): what outputs report at a communication point inside an integration
    /// step already taken (the next step starts from that step's end, never from here). It
    /// skips the IK rate and the compensation's directional derivative, half of the command's
    /// cost, and one forward pass serves the compensator and the reference when it makes one.
    pub fn reported_command(
        &self,
        t: f64,
        held: &Vec5,
        inp: &Inputs,
    ) -> Result<(Command, Vec3), String> {
        let (c, kin) = self.reported_parts(t, held, inp)?;
        let tcp_ref = kin.map_or_else(|| forward(&self.model, &c.theta_d).tcp, |k| k.tcp);
        Ok((c, tcp_ref))
    }

    /// The reported command, with the plant's forward pass of θ_d if it was made (for
    /// the compensator, when the belief has the plant's geometry).
    fn reported_parts(
        &self,
        t: f64,
        held: &Vec5,
        inp: &Inputs,
    ) -> Result<(Command, Option<Kinematics>), String> {
        let theta_d = self.desired(t, held)?;
        let kin = (needs_forward_pass(self.compensation)
            && same_geometry(&self.model, &self.belief.model))
        .then(|| forward(&self.model, &theta_d));
        let comp = compensation_angles_from(
            self.compensation,
            &self.belief,
            &theta_d,
            kin.as_ref(),
            &inp.force,
        );
        let theta_cmd = theta_d + comp + self.offsets;
        Ok((
            Command {
                theta_d,
                comp,
                theta_cmd,
                omega_cmd: Vec5::zeros(),
            },
            kin,
        ))
    }

    /// The command at time t. `held` is the desired configuration for external
    /// trajectories (decided at the start of the communication step).
    pub fn command(&self, t: f64, held: &Vec5, inp: &Inputs) -> Result<Command, String> {
        let (mut c, kin) = self.reported_parts(t, held, inp)?;
        if self.mode == TrajectoryMode::PaperLine {
            // rate: the IK rate of the line velocity (drill direction held), the ripple's
            // rate, and the compensation's directional derivative (held targets: zero)
            let j = self.line.ripple_joint.clamp(1, 5) - 1;
            let kin = kin.unwrap_or_else(|| forward(&self.model, &c.theta_d));
            let mut theta_d_rate = inverse_rate(&kin, &self.line.velocity(t))
                .ok_or_else(|| format!("the line passes a singular configuration at t = {t} s"))?;
            theta_d_rate[j] += self.line.ripple_rate(t);
            const EPS: f64 = 1e-3;
            let (comp_ahead, _) = self.set_point(&(c.theta_d + theta_d_rate * EPS), &inp.force);
            c.omega_cmd = theta_d_rate + (comp_ahead - c.comp) / EPS;
        }
        Ok(c)
    }

    fn motor_side(&self, y: &Y, cmd: &Command) -> (Vec5, Vec5) {
        if self.hydraulics {
            (
                Vec5::from_fn(|j, _| y[act(j) + slot::THETA]),
                Vec5::from_fn(|j, _| y[act(j) + slot::OMEGA]),
            )
        } else {
            (cmd.theta_cmd, cmd.omega_cmd)
        }
    }

    pub fn actuator_state(y: &Y, j: usize) -> ActuatorState {
        let o = act(j);
        ActuatorState {
            spool: y[o + slot::SPOOL],
            p_a: y[o + slot::P_A],
            p_b: y[o + slot::P_B],
            omega: y[o + slot::OMEGA],
            theta: y[o + slot::THETA],
        }
    }

    /// The arm's state-only terms: what the right-hand side needs from q and q̇ whatever
    /// the command (one pass of FK, mass matrix, RNEA and Cholesky).
    pub fn arm_terms(&self, y: &Y, inp: &Inputs) -> ArmTerms {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let kin = forward(&self.model, &q);
        let frames = BodyFrames::new(&self.model, &kin);
        let mm = mass_matrix_with(&self.model, &kin, &frames);
        let bias = rnea_with(&self.model, &kin, &frames, &qd, &Vec5::zeros(), true);
        let jtf = tool_force_torque(&kin, &inp.force);
        ArmTerms {
            q,
            qd,
            chol: mm.cholesky(),
            load: jtf - bias,
            jtf,
        }
    }

    /// What each joint's end stops do at (q, q̇): torque, partials, loss and stored energy
    /// (all zero inside the joint ranges).
    pub fn stops(&self, q: &Vec5, qd: &Vec5) -> [StopForce; 5] {
        std::array::from_fn(|j| self.model.robot.joints[j].end_stop(q[j], qd[j]))
    }

    /// The right-hand side.
    pub fn rhs(&self, y: &Y, cmd: &Command, inp: &Inputs, k_spring: &Vec5) -> Y {
        self.rhs_with(&self.arm_terms(y, inp), y, cmd, inp, k_spring)
    }

    /// The right-hand side from precomputed arm terms of the same `y`.
    pub fn rhs_with(
        &self,
        arm: &ArmTerms,
        y: &Y,
        cmd: &Command,
        inp: &Inputs,
        k_spring: &Vec5,
    ) -> Y {
        let (q, qd) = (arm.q, arm.qd);
        let (theta, omega) = self.motor_side(y, cmd);
        let tau_s = (theta - q).component_mul(k_spring) + (omega - qd).component_mul(&self.damping);
        let stops = self.stops(&q, &qd);
        let rhs = tau_s + arm.load + Vec5::from_fn(|j, _| stops[j].torque);
        let qdd = arm
            .chol
            .as_ref()
            .map(|c| c.solve(&rhs))
            .unwrap_or_else(|| Vec5::repeat(f64::NAN));
        let mut dy = Y::zeros();
        for i in 0..5 {
            dy[i] = qd[i];
            dy[5 + i] = qdd[i];
            let slip = omega[i] - qd[i];
            dy[EN + energy::JOINT_DAMPING] += self.damping[i] * slip * slip;
            dy[EN + energy::END_STOPS] += stops[i].loss;
        }
        dy[EN + energy::EXTERNAL] = arm.jtf.dot(&qd);
        if !self.hydraulics {
            dy[EN + energy::SUPPLIED] = tau_s.dot(&omega);
        }
        if self.hydraulics {
            for j in 0..5 {
                let s = Self::actuator_state(y, j);
                let z = ServoState {
                    integral: y[act(j) + slot::INTEGRAL],
                };
                let (u, dz) = self.servos[j].command(&z, cmd.theta_cmd[j], cmd.omega_cmd[j], &s);
                let (d, w) = self.actuators[j].derivative_and_power(
                    &s,
                    &ActuatorInput {
                        command: u,
                        p_supply: inp.p_supply,
                        tau_load: tau_s[j],
                    },
                );
                let o = act(j);
                dy.fixed_rows_mut::<{ hydraulics::actuator::NS }>(o)
                    .copy_from_slice(&d);
                dy[o + slot::INTEGRAL] = dz;
                let e = &mut dy.fixed_rows_mut::<{ energy::N }>(EN);
                e[energy::SUPPLIED] += w.supply;
                e[energy::THROTTLING] += w.throttling;
                e[energy::LEAKAGE] += w.leakage;
                e[energy::RELIEF] += w.relief;
                e[energy::MAKEUP] += w.makeup;
                e[energy::REDUCER] += w.mesh_friction;
                e[energy::MOTOR_VISCOUS] += w.viscous;
            }
        }
        dy
    }

    /// An approximate Jacobian ∂f/∂y: the springs, dampers, inertia and every actuator
    /// term; gravity's and Coriolis' state dependence are left out (small next to K,
    /// and the W-method integrator keeps order 2 with any approximation).
    pub fn jacobian(&self, y: &Y, cmd: &Command, inp: &Inputs, k_spring: &Vec5) -> Jmat {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let (theta, omega) = self.motor_side(y, cmd);
        let kin = forward(&self.model, &q);
        let mm = mass_matrix_from(&self.model, &kin);
        let minv = mm.try_inverse().unwrap_or_else(manipulator::Mat5::zeros);
        let mut jm = Jmat::zeros();
        let stops = self.stops(&q, &qd);
        for i in 0..5 {
            jm[(i, 5 + i)] = 1.0;
            for j in 0..5 {
                jm[(5 + i, j)] = minv[(i, j)] * (stops[j].d_q - k_spring[j]);
                jm[(5 + i, 5 + j)] = minv[(i, j)] * (stops[j].d_qd - self.damping[j]);
            }
        }
        if !self.hydraulics {
            return jm;
        }
        let tau_s = (theta - q).component_mul(k_spring) + (omega - qd).component_mul(&self.damping);
        for j in 0..5 {
            let o = act(j);
            let (th, om, zi) = (o + slot::THETA, o + slot::OMEGA, o + slot::INTEGRAL);
            for i in 0..5 {
                jm[(5 + i, th)] = minv[(i, j)] * k_spring[j];
                jm[(5 + i, om)] = minv[(i, j)] * self.damping[j];
            }
            let s = Self::actuator_state(y, j);
            let z = ServoState { integral: y[zi] };
            let sv = self.servos[j].command_with_slope(&z, cmd.theta_cmd[j], cmd.omega_cmd[j], &s);
            let (_, aj) = self.actuators[j].derivative_and_jacobian(
                &s,
                &ActuatorInput {
                    command: sv.u,
                    p_supply: inp.p_supply,
                    tau_load: tau_s[j],
                },
            );
            for r in 0..hydraulics::actuator::NS {
                for c in 0..hydraulics::actuator::NS {
                    jm[(o + r, o + c)] = aj.d_state[r][c];
                }
                let dt = aj.d_tau_load[r];
                jm[(o + r, th)] += dt * k_spring[j];
                jm[(o + r, om)] += dt * self.damping[j];
                jm[(o + r, j)] -= dt * k_spring[j];
                jm[(o + r, 5 + j)] -= dt * self.damping[j];
            }
            // the valve row: ∂ẋ_v/∂(θ, ω, z) through the servo law, its deadband
            // compensation and the valve's own deadband (slope 1 at zero command when
            // they match: the loop of an unloaded joint such as J1 stays in A)
            let a = &self.actuators[j].params;
            let dx = self.servos[j].spool_target_slope(&sv, a.deadband) / a.spool_time_constant;
            jm[(o, th)] += dx * sv.du0_dtheta;
            jm[(o, om)] += dx * sv.du0_domega;
            jm[(o, zi)] += dx * sv.du0_dz;
            if sv.integrating {
                jm[(zi, th)] = -1.0;
            }
        }
        jm
    }

    /// The energy stored in state `y` with the command `cmd` (the motor side of ideal
    /// actuators) and joint stiffnesses `k_spring`.
    pub fn stored(&self, y: &Y, cmd: &Command, k_spring: &Vec5) -> Stored {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let kin = forward(&self.model, &q);
        let mm = mass_matrix_from(&self.model, &kin);
        let mut s = Stored {
            kinetic: 0.5 * qd.dot(&(mm * qd)),
            potential: potential_energy_from(&self.model, &kin),
            elastic: self.elastic(y, cmd, k_spring),
            oil: 0.0,
        };
        if self.hydraulics {
            for j in 0..5 {
                let a = Self::actuator_state(y, j);
                s.kinetic += self.actuators[j].kinetic_energy(&a);
                s.oil += self.actuators[j].oil_energy(&a);
            }
        }
        s
    }

    /// The energy in the joint springs ½K(θ − q)² and the end stops (J): the part of
    /// [`Plant::stored`] an input step can change, without its mass matrix and forward pass.
    pub fn elastic(&self, y: &Y, cmd: &Command, k_spring: &Vec5) -> f64 {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let (theta, _) = self.motor_side(y, cmd);
        let springs: f64 = (0..5)
            .map(|j| 0.5 * k_spring[j] * (theta[j] - q[j]).powi(2))
            .sum();
        springs + self.stops(&q, &qd).iter().map(|f| f.energy).sum::<f64>()
    }

    /// Static equilibrium at the command `cmd`: link at rest on its springs, actuators
    /// holding the spring torques with the valve open just enough for the leakage, servo
    /// integrators at the values that hold that opening with zero error.
    pub fn equilibrium(&self, cmd: &Command, inp: &Inputs) -> Result<Y, String> {
        let k = self.stiffness(inp.temperature);
        let mut theta = cmd.theta_cmd;
        let mut y = Y::zeros();
        for _ in 0..4 {
            let q = compliant_equilibrium(&self.model, &theta, &inp.force, &k)
                .map_err(|e| e.to_string())?;
            for i in 0..5 {
                y[i] = q[i];
                y[5 + i] = 0.0;
            }
            if !self.hydraulics {
                return Ok(y);
            }
            let mut next = theta;
            for j in 0..5 {
                let a = &self.actuators[j];
                let tau = k[j] * (theta[j] - q[j]);
                let p_l = a.holding_pressure(tau);
                if p_l.abs() >= inp.p_supply - a.params.tank_pressure {
                    return Err(format!(
                        "J{} needs {:.2} MPa to hold {:.0} N·m, more than the supply {:.2} MPa minus tank can give",
                        j + 1,
                        p_l / 1e6,
                        tau,
                        inp.p_supply / 1e6
                    ));
                }
                let open = if p_l >= 0.0 { 1.0 } else { -1.0 };
                let chambers = ActuatorState::with_load(p_l, inp.p_supply, a.params.tank_pressure);
                let full = a.load_flow(
                    &ActuatorState {
                        spool: open,
                        ..chambers
                    },
                    inp.p_supply,
                );
                let x = a.params.leakage * p_l / full.abs();
                let db = a.params.deadband;
                let u = if x == 0.0 {
                    0.0
                } else {
                    x.signum() * (x.abs() * (1.0 - db) + db)
                };
                let o = act(j);
                y[o + slot::SPOOL] = x;
                y[o + slot::P_A] = chambers.p_a;
                y[o + slot::P_B] = chambers.p_b;
                y[o + slot::OMEGA] = 0.0;
                let droop = self.servos[j].droop_for(u);
                next[j] = cmd.theta_cmd[j] - droop;
                y[o + slot::THETA] = next[j];
                y[o + slot::INTEGRAL] = self.servos[j].integral_for(u);
            }
            if (next - theta).amax() < 1e-15 {
                break;
            }
            theta = next;
        }
        Ok(y)
    }

    /// Teach-in calibration at pose A: the joint offsets that put the loaded TCP on
    /// A + `residual` (a perfect teach-in has residual 0) when the compensated command
    /// for A is sent.
    pub fn teach_in(&self, inp: &Inputs, residual: &Vec3) -> Result<Vec5, String> {
        let k = self.stiffness(inp.temperature);
        let qa = inverse(&self.model, &pose_a()).map_err(|e| e.to_string())?;
        let (_, theta_a) = self.set_point(&qa, &Vec3::zeros());
        let taught = inverse(&self.model, &(pose_a() + residual)).map_err(|e| e.to_string())?;
        let kin = forward(&self.model, &taught);
        let needed = taught + gravity_from(&self.model, &kin).component_div(&k);
        Ok(needed - (theta_a - self.offsets))
    }

    /// Checks that the built-in line stays reachable (sampled every 1 % of its length).
    pub fn check_line(&self) -> Result<(), String> {
        for i in 0..=100 {
            let t = self.line.duration * i as f64 / 100.0;
            self.line_target(t)
                .map_err(|e| format!("the paper line leaves the workspace: {e}"))?;
        }
        Ok(())
    }

    pub fn outputs(&self, y: &Y, cmd: &Command, inp: &Inputs) -> Outputs {
        self.outputs_with_reference(y, cmd, inp, forward(&self.model, &cmd.theta_d).tcp)
    }

    /// [`Plant::outputs`] with the reference TCP forward(θ_d) already computed
    /// ([`Plant::reported_command`]).
    pub fn outputs_with_reference(
        &self,
        y: &Y,
        cmd: &Command,
        inp: &Inputs,
        tcp_ref: Vec3,
    ) -> Outputs {
        let q = Vec5::from_fn(|i, _| y[i]);
        let (theta, _) = self.motor_side(y, cmd);
        let kin = forward(&self.model, &q);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let mut o = Outputs {
            tcp: kin.tcp,
            tcp_velocity: Vec3::from_fn(|r, _| {
                (0..5)
                    .map(|i| kin.axis[i].cross(&(kin.tcp - kin.pos[i]))[r] * qd[i])
                    .sum()
            }),
            tcp_ref,
            q,
            theta,
            tau_gravity: gravity_from(&self.model, &kin),
            ..Default::default()
        };
        if self.hydraulics {
            for j in 0..5 {
                let s = Self::actuator_state(y, j);
                o.spool[j] = s.spool;
                o.p_load[j] = s.p_load();
                o.p_a[j] = s.p_a;
                o.p_b[j] = s.p_b;
                let f = self.actuators[j].flows(
                    &s,
                    &ActuatorInput {
                        command: 0.0,
                        p_supply: inp.p_supply,
                        tau_load: 0.0,
                    },
                );
                o.q_supply += f.supply;
                o.q_return += f.tank;
            }
        }
        o
    }
}
