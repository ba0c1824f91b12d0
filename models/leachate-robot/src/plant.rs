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
use hydraulics::valve::{ramp, ramp_inverse};
use hydraulics::{Actuator, ActuatorInput, ActuatorState, Friction, Servo, ServoState};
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

mod modes;
pub use modes::{next_count, regularised, Modes, REGULARISED, SWITCHES};

/// Offset of joint j's actuator states.
pub const fn act(j: usize) -> usize {
    10 + BLOCK * j
}

/// The energy integrals after the joint blocks (J since the start): what the sources put in
/// and what every loss took out, integrated with the states. Nothing depends on them.
pub mod energy {
    pub const N: usize = 11;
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
    /// Dry friction: the motors' Coulomb, Stribeck and seal friction and the joints'
    /// bearing friction.
    pub const FRICTION: usize = 10;
    /// The loss integrals.
    pub const LOSSES: [usize; 9] = [
        THROTTLING,
        LEAKAGE,
        RELIEF,
        MAKEUP,
        REDUCER,
        MOTOR_VISCOUS,
        JOINT_DAMPING,
        END_STOPS,
        FRICTION,
    ];
}

/// Energy stored in a state (J).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Stored {
    /// ½q̇ᵀM(q)q̇ of the arm plus the motors' J_m·(N·ω)²/2.
    pub kinetic: f64,
    /// Gravity, Σ m·g0·z.
    pub potential: f64,
    /// The joint springs (½K(θ − q)², or k·∫dz with backlash) and the end stops.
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

/// What one joint spring does: torque on the link, its partials, loss and energy.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Spring {
    /// Torque of the reducer output on the link (N·m).
    pub torque: f64,
    /// ∂torque/∂δ (δ = θ − q) and ∂torque/∂(θ̇ − q̇).
    pub d_delta: f64,
    pub d_slip: f64,
    /// Power dissipated by the damper (W, never negative).
    pub loss: f64,
    /// Elastic energy (J).
    pub energy: f64,
}

/// The joint spring k with damper d behind a reducer of backlash `lash` (the whole play),
/// at deflection δ = θ − q and slip rate θ̇ − q̇:
///
/// ```text
/// τ = k·dz(δ) + d·dz'(δ)·(θ̇ − q̇),   dz(δ) = sgn(δ)·ramp(|δ| − lash/2 + ε/2)
/// ```
/// with the C¹ ramp of width ε = lash/4 centred on each flank (0 for |δ| < lash/2 − ε/2,
/// rounded over ε, |δ| − lash/2 beyond): inside the play the flanks do not touch and nothing
/// is transmitted; in contact the mesh is the joint's spring and damper, shifted by half the
/// play, so the lost motion between reversals is `lash`. Its energy k·∫dz and its loss d·dz'·(θ̇ − q̇)² ≥ 0 balance
/// the power τ·(θ̇ − q̇) exactly. Without backlash it is the linear spring-damper.
pub fn spring(k: f64, d: f64, lash: f64, delta: f64, slip: f64) -> Spring {
    if lash <= 0.0 {
        return Spring {
            torque: k * delta + d * slip,
            d_delta: k,
            d_slip: d,
            loss: d * slip * slip,
            energy: 0.5 * k * delta * delta,
        };
    }
    let eps = 0.25 * lash;
    // the rounding is centred on the flank, so that in contact the lost motion is the play
    let r = ramp(delta.abs() - 0.5 * lash + 0.5 * eps, eps);
    let sg = delta.signum();
    Spring {
        torque: k * sg * r.value + d * r.slope * slip,
        d_delta: k * r.slope + d * slip * r.curvature * sg,
        d_slip: d * r.slope,
        loss: d * r.slope * slip * slip,
        energy: k * r.integral,
    }
}

/// The deflection at which [`spring`] carries `tau` at rest: τ/k past the play, the ramp
/// inverted where it rounds. A torque that is zero but for round-off (below 10⁻⁹ of k·lash)
/// leaves the joint in the middle of its play: any other torque needs a flank.
pub fn deflection_for(k: f64, lash: f64, tau: f64) -> f64 {
    let y = tau / k;
    if lash <= 0.0 {
        return y;
    }
    if y.abs() < 1e-9 * lash {
        return 0.0;
    }
    let eps = 0.25 * lash;
    y.signum() * (0.5 * lash - 0.5 * eps + ramp_inverse(y.abs(), eps))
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
    /// Wave variable arriving at the tool's transmission-line (TLM) port from the line's
    /// other end: the port pushes back along −X with F = c + Z_c·v_tcp.x, computed at every
    /// internal step (0 with tlm.Zc = 0: no port)
    #[fmu(vr = 240, name = "tlm.c", input, unit = "N", min = -1e6, max = 1e6)]
    pub port_c: f64,
    /// Characteristic impedance Z_c of the TLM port's line (0: no port)
    #[fmu(vr = 241, name = "tlm.Zc", input, unit = "N.s/m", min = 0.0, max = 1e8)]
    pub port_zc: f64,
    /// The tool velocity along X the compensator's feed-forward of the port force uses
    /// (m/s): the one at the start of the communication step (Model Exchange: 0).
    #[fmu(skip)]
    #[serde(default)]
    pub port_v: f64,
}

impl Inputs {
    /// Equal to `other` but for the TLM wave and the feed-forward velocity (`tlm.c`,
    /// `port_v`): what changes at every communication point of a TLM coupling.
    pub fn same_but_wave(&self, other: &Inputs) -> bool {
        Inputs {
            port_c: other.port_c,
            port_v: other.port_v,
            ..*self
        } == *other
    }

    /// The TLM port is connected.
    pub fn port_on(&self) -> bool {
        self.port_c != 0.0 || self.port_zc != 0.0
    }

    /// The port's compression force c + Z_c·v for a tool velocity v along X (N); it acts
    /// on the tool along −X.
    pub fn port_force(&self, v: f64) -> f64 {
        self.port_c + self.port_zc * v
    }

    /// The tool force on an arm at rest: F_tool and the port's c.
    pub fn rest_force(&self) -> Vec3 {
        let mut f = self.force;
        f.x -= self.port_c;
        f
    }

    /// The tool force the compensator feeds forward: F_tool and, with the port connected,
    /// its force at the velocity held for the step.
    pub fn command_force(&self) -> Vec3 {
        let mut f = self.force;
        if self.port_on() {
            f.x -= self.port_force(self.port_v);
        }
        f
    }
}

/// First time derivatives of the inputs that interpolate over a communication step
/// (fmi2SetRealInputDerivatives): u(t) = u(t₀) + u̇·(t − t₀).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct InputRates {
    /// d F_tool/dt (N/s).
    pub force: Vec3,
    /// d p_supply/dt (Pa/s).
    pub p_supply: f64,
}

impl InputRates {
    pub fn is_zero(&self) -> bool {
        *self == InputRates::default()
    }

    /// The inputs `inp`, given at `t0`, at time `t`.
    pub fn at(&self, inp: &Inputs, t0: f64, t: f64) -> Inputs {
        if self.is_zero() {
            return *inp;
        }
        let dt = t - t0;
        let mut u = *inp;
        u.force += self.force * dt;
        u.p_supply += self.p_supply * dt;
        u
    }
}

/// ∂v_tcp.x/∂q̇: the X row of the TCP Jacobian (m/rad), also the joint torques of a unit
/// force along X at the tool.
pub fn x_row(kin: &Kinematics) -> Vec5 {
    tool_force_torque(kin, &Vec3::new(1.0, 0.0, 0.0))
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
    /// The supply pressure at initialisation (Pa): what the servo gains are designed for
    /// when `design_supply` is 0.
    pub tuned_supply: f64,
    /// The joints' bearing friction: Coulomb and breakaway levels (N·m on the link); its
    /// Stribeck and regularisation (`omega_stick`) velocities are the joint's actuator's.
    pub bearing: [(f64, f64); 5],
    /// The reducers' backlash (rad, the whole play).
    pub lash: Vec5,
    /// The backlash the compensator believes in (rad): `comp.lash[i]` where set, else
    /// `comp.lash_scale` × the true play.
    pub lash_belief: Vec5,
}

/// The torque over which the backlash compensation turns from one flank to the other (N·m).
pub const LASH_TORQUE: f64 = 20.0;

/// State-only terms of the arm dynamics at one y.
#[derive(Debug, Clone)]
pub struct ArmTerms {
    pub q: Vec5,
    pub qd: Vec5,
    /// The mass matrix M(q).
    pub mm: manipulator::Mat5,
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
    /// The plant of configuration `c` (its effect parameters resolved by its preset, the
    /// actuators at its oil temperature) for the supply `p_supply` at initialisation.
    pub fn new(c: &Config, p_supply: f64) -> Result<Plant, String> {
        let c = &c.resolved()?;
        let model = Model::new(c.robot.clone()).map_err(|e| e.to_string())?;
        let t_oil = c.oil_temperature;
        if !(t_oil.is_finite() && (253.15..=373.15).contains(&t_oil)) {
            return Err(format!(
                "oil_temperature = {t_oil} K: the oil laws hold from 253.15 K (−20 °C) to 373.15 K (100 °C)"
            ));
        }
        let mut actuators = Vec::with_capacity(5);
        for (j, a) in c.actuators.iter().enumerate() {
            actuators.push(
                Actuator::new(hydraulics::oil::at(a, t_oil))
                    .map_err(|e| format!("actuator J{}: {e}", j + 1))?,
            );
        }
        for j in 0..5 {
            let (fc, fs, lash) = (c.joint_friction[j], c.joint_stiction[j], c.joint_lash[j]);
            let n = j + 1;
            if !(fc.is_finite() && fc >= 0.0 && fs.is_finite() && fs >= fc) {
                return Err(format!(
                    "joint[{n}].friction = {fc}, joint[{n}].stiction = {fs}: need 0 ≤ friction ≤ stiction"
                ));
            }
            if !(lash.is_finite() && (0.0..=0.1).contains(&lash)) {
                return Err(format!("joint[{n}].lash = {lash} rad: must be in [0, 0.1]"));
            }
            c.servos[j]
                .validate(c.actuators[j].tank_pressure)
                .map_err(|e| format!("servo[{n}].{e}"))?;
        }
        let actuators: [Actuator; 5] = actuators.try_into().expect("five actuators");
        let servos =
            std::array::from_fn(|j| Servo::new(c.servos[j].clone(), &actuators[j], p_supply));
        let (belief, lash_belief) = crate::belief::of(c)?;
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
            bearing: std::array::from_fn(|j| (c.joint_friction[j], c.joint_stiction[j])),
            lash: Vec5::from_column_slice(&c.joint_lash),
            lash_belief,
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

    pub(crate) fn set_point(&self, theta_d: &Vec5, force: &Vec3) -> (Vec5, Vec5) {
        let comp = self.with_lash(compensation_angles(
            self.compensation,
            &self.belief,
            theta_d,
            force,
        ));
        (comp, theta_d + comp + self.offsets)
    }

    /// The compensation angles K̂⁻¹τ̂ with the backlash the compensator believes in
    /// (`comp.lash_scale` × `joint[i].lash`): half the play in the direction of each joint's
    /// compensated torque, `b̂/2·tanh(τ̂/τ₀)` with τ₀ = [`LASH_TORQUE`]. A joint whose torque is
    /// below τ₀ (J1, which carries no gravity) has no flank to lean on and gets nothing.
    fn with_lash(&self, comp: Vec5) -> Vec5 {
        if self.lash_belief == Vec5::zeros() {
            return comp;
        }
        Vec5::from_fn(|j, _| {
            let tau = comp[j] * self.belief.stiffness[j];
            comp[j] + 0.5 * self.lash_belief[j] * libm::tanh(tau / LASH_TORQUE)
        })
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
            &inp.command_force(),
        );
        let comp = self.with_lash(comp);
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
            let (comp_ahead, _) =
                self.set_point(&(c.theta_d + theta_d_rate * EPS), &inp.command_force());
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
        let mut jtf = tool_force_torque(&kin, &inp.force);
        if inp.port_on() {
            // the TLM port: its force from this state's tool velocity
            let a = x_row(&kin);
            jtf -= a * inp.port_force(a.dot(&qd));
        }
        ArmTerms {
            q,
            qd,
            mm,
            chol: mm.cholesky(),
            load: jtf - bias,
            jtf,
        }
    }

    /// The five joint springs between the motor side (θ, ω) and the link (q, q̇).
    pub fn springs(
        &self,
        q: &Vec5,
        qd: &Vec5,
        theta: &Vec5,
        omega: &Vec5,
        k: &Vec5,
    ) -> [Spring; 5] {
        std::array::from_fn(|j| {
            spring(
                k[j],
                self.damping[j],
                self.lash[j],
                theta[j] - q[j],
                omega[j] - qd[j],
            )
        })
    }

    /// What each joint's end stops do at (q, q̇): torque, partials, loss and stored energy
    /// (all zero inside the joint ranges).
    pub fn stops(&self, q: &Vec5, qd: &Vec5) -> [StopForce; 5] {
        std::array::from_fn(|j| self.model.robot.joints[j].end_stop(q[j], qd[j]))
    }

    /// The right-hand side.
    pub fn rhs(&self, y: &Y, cmd: &Command, inp: &Inputs, k_spring: &Vec5, modes: &Modes) -> Y {
        self.rhs_with(&self.arm_terms(y, inp), y, cmd, inp, k_spring, modes)
    }

    /// The right-hand side from precomputed arm terms of the same `y`.
    pub fn rhs_with(
        &self,
        arm: &ArmTerms,
        y: &Y,
        cmd: &Command,
        inp: &Inputs,
        k_spring: &Vec5,
        modes: &Modes,
    ) -> Y {
        let (q, qd) = (arm.q, arm.qd);
        let (theta, omega) = self.motor_side(y, cmd);
        let springs = self.springs(&q, &qd, &theta, &omega, k_spring);
        let tau_s = Vec5::from_fn(|j, _| springs[j].torque);
        let stops = self.stops(&q, &qd);
        let bearing: [(f64, f64); 5] = std::array::from_fn(|j| self.bearing_in(j, qd[j], modes));
        let rhs = tau_s + arm.load + Vec5::from_fn(|j, _| stops[j].torque - bearing[j].0);
        let qdd = self.link_accelerations(arm, &rhs, modes).0;
        let mut dy = Y::zeros();
        for i in 0..5 {
            dy[i] = qd[i];
            dy[5 + i] = qdd[i];
            dy[EN + energy::JOINT_DAMPING] += springs[i].loss;
            dy[EN + energy::END_STOPS] += stops[i].loss;
            dy[EN + energy::FRICTION] += bearing[i].0 * qd[i];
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
                let (u, dz) = if modes.tracked && self.sampled(j) {
                    // the digital servo's command, held since its last sample
                    (modes.held[j], 0.0)
                } else {
                    let reading = self.reading(j, s.theta, modes);
                    self.servos[j].command_read(&z, cmd.theta_cmd[j], cmd.omega_cmd[j], &s, reading)
                };
                let (d, w) = self.actuators[j].derivative_and_power(
                    &s,
                    &ActuatorInput {
                        command: u,
                        p_supply: inp.p_supply,
                        tau_load: tau_s[j],
                        friction: self.friction_of(j, modes),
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
                e[energy::FRICTION] += w.friction;
            }
        }
        dy
    }

    /// An approximate Jacobian ∂f/∂y: the springs, dampers, inertia and every actuator
    /// term; gravity's and Coriolis' state dependence are left out (small next to K,
    /// and the W-method integrator keeps order 2 with any approximation).
    pub fn jacobian(
        &self,
        y: &Y,
        cmd: &Command,
        inp: &Inputs,
        k_spring: &Vec5,
        modes: &Modes,
    ) -> Jmat {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let (theta, omega) = self.motor_side(y, cmd);
        let kin = forward(&self.model, &q);
        let mm = mass_matrix_from(&self.model, &kin);
        let minv = self
            .held_mass_inverse(&mm, modes)
            .unwrap_or_else(manipulator::Mat5::zeros);
        let mut jm = Jmat::zeros();
        let stops = self.stops(&q, &qd);
        let springs = self.springs(&q, &qd, &theta, &omega, k_spring);
        let d_bearing: [f64; 5] = std::array::from_fn(|j| self.bearing_in(j, qd[j], modes).1);
        for i in 0..5 {
            jm[(i, 5 + i)] = 1.0;
            for j in 0..5 {
                jm[(5 + i, j)] = minv[(i, j)] * (stops[j].d_q - springs[j].d_delta);
                jm[(5 + i, 5 + j)] =
                    minv[(i, j)] * (stops[j].d_qd - springs[j].d_slip - d_bearing[j]);
            }
        }
        if inp.port_on() {
            // the TLM port's damping: ∂(−a·(c + Z_c·a·q̇))/∂q̇ = −Z_c·a·aᵀ
            let a = x_row(&kin);
            let d = minv * (a * a.transpose()) * inp.port_zc;
            for i in 0..5 {
                for j in 0..5 {
                    jm[(5 + i, 5 + j)] -= d[(i, j)];
                }
            }
        }
        if !self.hydraulics {
            return jm;
        }
        for j in 0..5 {
            let o = act(j);
            let (th, om, zi) = (o + slot::THETA, o + slot::OMEGA, o + slot::INTEGRAL);
            let (kd, dd) = (springs[j].d_delta, springs[j].d_slip);
            for i in 0..5 {
                jm[(5 + i, th)] = minv[(i, j)] * kd;
                jm[(5 + i, om)] = minv[(i, j)] * dd;
            }
            let s = Self::actuator_state(y, j);
            let z = ServoState { integral: y[zi] };
            let reading = self.reading(j, s.theta, modes);
            let sv = self.servos[j].command_read_with_slope(
                &z,
                cmd.theta_cmd[j],
                cmd.omega_cmd[j],
                &s,
                reading,
            );
            let (_, aj) = self.actuators[j].derivative_and_jacobian(
                &s,
                &ActuatorInput {
                    command: sv.u,
                    p_supply: inp.p_supply,
                    tau_load: springs[j].torque,
                    friction: self.friction_of(j, modes),
                },
            );
            for r in 0..hydraulics::actuator::NS {
                for c in 0..hydraulics::actuator::NS {
                    jm[(o + r, o + c)] = aj.d_state[r][c];
                }
                let dt = aj.d_tau_load[r];
                jm[(o + r, th)] += dt * kd;
                jm[(o + r, om)] += dt * dd;
                jm[(o + r, j)] -= dt * kd;
                jm[(o + r, 5 + j)] -= dt * dd;
            }
            // the valve row: ∂ẋ_v/∂(θ, ω, z) through the servo law, its deadband
            // compensation and the valve's own deadband (slope 1 at zero command when
            // they match: the loop of an unloaded joint such as J1 stays in A)
            if modes.tracked && self.sampled(j) {
                // a held command: no slope in the states, the integral moves at the samples
                continue;
            }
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

    /// The energy in the joint springs ([`spring`]) and the end stops (J): the part of
    /// [`Plant::stored`] an input step can change, without its mass matrix and forward pass.
    pub fn elastic(&self, y: &Y, cmd: &Command, k_spring: &Vec5) -> f64 {
        let q = Vec5::from_fn(|i, _| y[i]);
        let qd = Vec5::from_fn(|i, _| y[5 + i]);
        let (theta, omega) = self.motor_side(y, cmd);
        let springs: f64 = self
            .springs(&q, &qd, &theta, &omega, k_spring)
            .iter()
            .map(|s| s.energy)
            .sum();
        springs + self.stops(&q, &qd).iter().map(|f| f.energy).sum::<f64>()
    }

    /// Static equilibrium at the command `cmd`: link at rest on its springs, actuators
    /// holding the spring torques with the valve open just enough for the leakage, servo
    /// integrators at the values that hold that opening with zero error.
    pub fn equilibrium(&self, cmd: &Command, inp: &Inputs) -> Result<Y, String> {
        const ITERATIONS: usize = 8;
        let k = self.stiffness(inp.temperature);
        let mut theta = cmd.theta_cmd;
        // the backlash the springs take up beyond K⁻¹τ (zero without backlash)
        let mut shift = Vec5::zeros();
        let mut y = Y::zeros();
        for _ in 0..ITERATIONS {
            let q = compliant_equilibrium(&self.model, &(theta - shift), &inp.rest_force(), &k)
                .map_err(|e| e.to_string())?;
            let tau = (theta - shift - q).component_mul(&k);
            let new_shift =
                Vec5::from_fn(|j, _| deflection_for(k[j], self.lash[j], tau[j]) - tau[j] / k[j]);
            for i in 0..5 {
                y[i] = q[i];
                y[5 + i] = 0.0;
            }
            if !self.hydraulics {
                if (new_shift - shift).amax() < 1e-15 {
                    return Ok(y);
                }
                shift = new_shift;
                continue;
            }
            let mut next = theta;
            for j in 0..5 {
                let a = &self.actuators[j];
                let p_l = a.holding_pressure(tau[j]);
                if p_l.abs() >= inp.p_supply - a.params.tank_pressure {
                    return Err(format!(
                        "J{} needs {:.2} MPa to hold {:.0} N·m, more than the supply {:.2} MPa minus tank can give",
                        j + 1,
                        p_l / 1e6,
                        tau[j],
                        inp.p_supply / 1e6
                    ));
                }
                let chambers = ActuatorState::with_load(p_l, inp.p_supply, a.params.tank_pressure);
                // the opening whose load flow feeds the leakage (the load flow rises with
                // the opening; an underlap makes it non-linear about the null)
                let leak = a.params.leakage * p_l;
                let flow = |x: f64| {
                    a.load_flow(
                        &ActuatorState {
                            spool: x,
                            ..chambers
                        },
                        inp.p_supply,
                    )
                };
                let (mut lo, mut hi) = (-1.0, 1.0);
                let x = if leak == 0.0 {
                    0.0
                } else {
                    for _ in 0..80 {
                        let mid = 0.5 * (lo + hi);
                        if flow(mid) < leak {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    0.5 * (lo + hi)
                };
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
            if (next - theta).amax() < 1e-15 && (new_shift - shift).amax() < 1e-15 {
                return Ok(y);
            }
            theta = next;
            shift = new_shift;
        }
        Err(format!(
            "the start equilibrium did not settle in {ITERATIONS} iterations (servo droop or backlash)"
        ))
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
        let g = gravity_from(&self.model, &kin);
        let needed = taught + Vec5::from_fn(|j, _| deflection_for(k[j], self.lash[j], g[j]));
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
                        friction: Friction::Regularised,
                    },
                );
                o.q_supply += f.supply;
                o.q_return += f.tank;
            }
        }
        o
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_backlash_spring_carries_nothing_in_its_play_and_inverts_exactly() {
        let (k, d, lash) = (2e6, 2000.0, 0.05f64.to_radians());
        // inside the play: nothing transmitted, nothing stored, nothing lost
        let s = spring(k, d, lash, 0.3 * lash, 0.2);
        assert_eq!((s.torque, s.energy, s.loss), (0.0, 0.0, 0.0));
        // far in contact: the linear spring shifted by half the play and the rounding
        let delta = 0.01;
        let s = spring(k, d, lash, delta, 0.0);
        assert!((s.torque - k * (delta - 0.5 * lash)).abs() < 1e-6);
        // in the play up to its rounding, nothing
        assert_eq!(spring(k, d, lash, 0.37 * lash, 1.0).torque, 0.0);
        assert!(spring(k, d, lash, 0.4 * lash, 0.0).torque > 0.0);
        // odd, continuous, its energy the integral of its torque
        for i in -300..=300 {
            let delta = 1e-6 * i as f64;
            let a = spring(k, d, lash, delta, 0.0);
            let b = spring(k, d, lash, -delta, 0.0);
            assert_eq!(a.torque, -b.torque);
            let h = 1e-9;
            let de = (spring(k, d, lash, delta + h, 0.0).energy
                - spring(k, d, lash, delta - h, 0.0).energy)
                / (2.0 * h);
            assert!(
                (de - a.torque).abs() <= 1e-5 * a.torque.abs().max(1.0),
                "δ {delta}"
            );
        }
        // deflection_for inverts it at rest, in the rounding and beyond, either sign
        assert_eq!(
            deflection_for(k, lash, 1e-12),
            0.0,
            "round-off stays in the middle"
        );
        for tau in [-4000.0, -20.0, -0.5, 0.0, 1e-3, 3.0, 150.0, 5000.0] {
            let delta = deflection_for(k, lash, tau);
            let back = spring(k, d, lash, delta, 0.0).torque;
            assert!(
                (back - tau).abs() <= 1e-9 * tau.abs().max(1.0),
                "{tau}: {back}"
            );
        }
        // no backlash: the linear spring-damper
        let s = spring(k, d, 0.0, 1e-3, 0.1);
        assert_eq!(s.torque, k * 1e-3 + d * 0.1);
        assert_eq!(deflection_for(k, 0.0, 4000.0), 4000.0 / k);
    }

    #[test]
    fn servo_gains_follow_their_design_supply_not_the_initial_one() {
        let c = Config::default();
        let at = |c: &Config, p: f64| Plant::new(c, p).unwrap().servos;
        assert_eq!(
            at(&c, 14e6),
            at(&c, 21e6),
            "fixed gains: the initial supply changes nothing"
        );
        let mut retune = c.clone();
        for s in &mut retune.servos {
            s.design_supply = 0.0;
        }
        // design_supply = 0: tuned to the supply at initialisation, kp ∝ 1/sqrt(p_s − p_t)
        let (lo, hi) = (at(&retune, 14e6), at(&retune, 21e6));
        let gains = |s: &[Servo; 5]| s.iter().map(|s| (s.kp, s.ki, s.kff)).collect::<Vec<_>>();
        assert_eq!(gains(&hi), gains(&at(&c, 21e6)));
        let want = f64::sqrt((21e6 - 0.3e6) / (14e6 - 0.3e6));
        assert!((lo[1].kp / hi[1].kp - want).abs() < 1e-12);
    }

    #[test]
    fn the_preset_and_the_oil_temperature_reach_the_plant() {
        let mut c = Config::default();
        let paper = Plant::new(&c, 21e6).unwrap();
        assert_eq!(paper.lash, Vec5::zeros());
        assert_eq!(paper.actuators[1].params.coulomb_torque, 0.0);
        assert_eq!(paper.servos[0].params.encoder_resolution, 0.0);
        c.preset = 1;
        let real = Plant::new(&c, 21e6).unwrap();
        assert_eq!(real.lash[1], crate::config::presets::JOINT_LASH[1]);
        assert_eq!(real.lash[4], 0.0, "J5 is a direct drive");
        let want = hydraulics::defaults::realistic(2).coulomb_torque;
        assert_eq!(real.actuators[1].params.coulomb_torque, want);
        assert_eq!(real.bearing[0].0, crate::config::presets::JOINT_FRICTION[0]);
        // a value set by hand wins over the preset, and 0 switches an effect off
        c.joint_lash[1] = 0.0;
        c.actuators[2].coulomb_torque = 0.25;
        let mixed = Plant::new(&c, 21e6).unwrap();
        assert_eq!(mixed.lash[1], 0.0);
        assert_eq!(mixed.actuators[2].params.coulomb_torque, 0.25);
        assert!((mixed.actuators[2].params.stiction_torque - 0.375).abs() < 1e-12);
        c.joint_friction[0] = 0.0;
        let off = Plant::new(&c, 21e6).unwrap();
        assert_eq!(
            off.bearing[0],
            (0.0, 0.0),
            "a Coulomb friction of 0 switches it off"
        );
        c.joint_friction[0] = -1.0;
        c.servos[1].design_supply = 0.2e6;
        assert!(Plant::new(&c, 21e6).unwrap_err().contains("design_supply"));
        c.servos[1].design_supply = 21e6;
        c.preset = 2;
        assert!(Plant::new(&c, 21e6).unwrap_err().contains("preset = 2"));
        // cold oil: less leakage, more viscous friction, stiffer
        let mut cold = Config {
            oil_temperature: 273.15,
            ..Config::default()
        };
        let p = Plant::new(&cold, 21e6).unwrap();
        let a = &p.actuators[1].params;
        let b = &paper.actuators[1].params;
        assert!(a.leakage < b.leakage && a.motor_viscous > b.motor_viscous);
        assert!(a.bulk_modulus > b.bulk_modulus);
        cold.oil_temperature = 500.0;
        assert!(Plant::new(&cold, 21e6)
            .unwrap_err()
            .contains("oil_temperature"));
    }
}
