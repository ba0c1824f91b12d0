//! LeachateRobot as an [`FmuModel`]: parameters, inputs and outputs in one table.
use crate::config::Config;
use crate::plant::{Inputs, Outputs};
use crate::sim::Simulator;
use fmu_src::{
    Block, DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, Parameters,
    ReferenceExperiment, StepEnd, TableCache, Variable, VariableTable,
};
use manipulator::kinematics::inverse;
use manipulator::{Vec3, Vec5};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LeachateRobot {
    pub config: Config,
    pub inputs: Inputs,
    pub sim: Option<Simulator>,
    /// The tolerance the host gave fmi2SetupExperiment (if it defined one).
    pub experiment_tolerance: Option<f64>,
    /// The state derivative at the current state: evaluated in Model Exchange, at the end
    /// of each doStep in Co-Simulation; derived data, rebuilt after a restore.
    #[serde(skip)]
    pub derivative: Option<crate::plant::Y>,
    /// The TLM port's wave variable over the last doStep, c + 2·Z_c·Δx/h (Δx/h: the tool's
    /// mean velocity along X); `None` before the first step and in Model Exchange, where
    /// the wave is Z_c·v at the current state.
    #[serde(default)]
    pub port_wave: Option<f64>,
    /// First derivatives of the interpolated inputs (fmi2SetRealInputDerivatives): they hold
    /// until set again.
    #[serde(default)]
    pub rates: crate::plant::InputRates,
    /// The host asked where the next internal step ends (FMI 3.0 intermediate update): it
    /// steps in pieces ([`Simulator::pieces`]).
    #[serde(skip)]
    pub pieces: std::cell::Cell<bool>,
}

/// The value references of the variables this file declares (the parameters and inputs
/// declared on their structs carry theirs as `VR_…` constants of those structs): the one
/// place each number is written. A vector or joint family takes consecutive references from
/// its constant (the joint families from constant + 1, for joint 1).
pub mod vr {
    /// `robot.mass.<element>` and `robot.mass_position.<element>`, per mass element.
    pub const MASS: u32 = 40;
    pub const MASS_POSITION: u32 = 50;
    pub const TCP: u32 = 300;
    pub const TCP_REF: u32 = 303;
    pub const TCP_ERROR: u32 = 306;
    pub const TCP_ERROR_MAX: u32 = 309;
    pub const TCP_VELOCITY: u32 = 312;
    pub const TLM_F: u32 = 316;
    pub const TLM_WAVE: u32 = 317;
    pub const Q: u32 = 320;
    pub const THETA: u32 = 330;
    pub const DEFLECTION: u32 = 340;
    pub const TAU_GRAVITY: u32 = 350;
    pub const COMP_ANGLE: u32 = 360;
    pub const SPOOL: u32 = 370;
    pub const P_LOAD: u32 = 380;
    pub const Q_SUPPLY: u32 = 390;
    pub const COMMAND_VALID: u32 = 391;
    pub const Q_RETURN: u32 = 392;
    pub const THETA_CMD: u32 = 400;
    /// `friction_mode[j]` (431–435), `encoder_count[j]` (481–485), `bearing_mode[j]`
    /// (511–515) and the event indicators `event.Jj.friction` (491–495), `event.Jj.encoder`
    /// (496–500) and `event.Jj.bearing` (501–505), scalars (FMI 3.0 lists each as an
    /// `<EventIndicator>`).
    pub const FRICTION_MODE: u32 = 430;
    pub const ENCODER_COUNT: u32 = 480;
    pub const EVENT_INDICATORS: u32 = 490;
    pub const BEARING_MODE: u32 = 510;
    pub const THETA_D: u32 = 410;
    pub const SOLVER_STEPS: u32 = 420;
    pub const SOLVER_REJECTED: u32 = 421;
    pub const SOLVER_MIN_STEP: u32 = 422;
    pub const SOLVER_STEP_SIZE: u32 = 423;
    pub const SOLVER_TOTAL_STEPS: u32 = 424;
    pub const P_A: u32 = 440;
    pub const P_B: u32 = 450;
    pub const ENERGY_SUPPLIED: u32 = 460;
    pub const ENERGY_EXTERNAL: u32 = 461;
    pub const ENERGY_INPUT_STEPS: u32 = 462;
    pub const ENERGY_THROTTLING: u32 = 463;
    pub const ENERGY_LEAKAGE: u32 = 464;
    pub const ENERGY_RELIEF: u32 = 465;
    pub const ENERGY_MAKEUP: u32 = 466;
    pub const ENERGY_REDUCER_FRICTION: u32 = 467;
    pub const ENERGY_MOTOR_VISCOUS: u32 = 468;
    pub const ENERGY_JOINT_DAMPING: u32 = 469;
    pub const ENERGY_END_STOPS: u32 = 470;
    pub const ENERGY_KINETIC: u32 = 471;
    pub const ENERGY_POTENTIAL: u32 = 472;
    pub const ENERGY_ELASTIC: u32 = 473;
    pub const ENERGY_OIL: u32 = 474;
    pub const ENERGY_BALANCE: u32 = 475;
    pub const ENERGY_FRICTION: u32 = 476;
    /// The continuous states `x.…` of Model Exchange, in state-vector order, and their
    /// derivatives.
    pub const STATES: u32 = 3000;
    pub const DERIVATIVES: u32 = 3100;
}

/// The continuous states: name, unit and display unit, in state-vector order.
pub fn state_names() -> Vec<(String, Option<&'static str>, Option<&'static str>)> {
    use crate::plant::{act, energy as e, slot, EN, NY};
    let mut v = vec![(String::new(), None, None); NY];
    for j in 0..5 {
        let n = j + 1;
        v[j] = (format!("x.q[{n}]"), Some("rad"), Some("deg"));
        v[5 + j] = (format!("x.qd[{n}]"), Some("rad/s"), Some("deg/s"));
        let o = act(j);
        v[o + slot::SPOOL] = (format!("x.spool[{n}]"), Some("1"), Some("%"));
        v[o + slot::P_A] = (format!("x.p_A[{n}]"), Some("Pa"), Some("MPa"));
        v[o + slot::P_B] = (format!("x.p_B[{n}]"), Some("Pa"), Some("MPa"));
        v[o + slot::OMEGA] = (format!("x.omega[{n}]"), Some("rad/s"), Some("deg/s"));
        v[o + slot::THETA] = (format!("x.theta[{n}]"), Some("rad"), Some("deg"));
        v[o + slot::INTEGRAL] = (format!("x.servo_integral[{n}]"), None, None);
    }
    let books = [
        (e::SUPPLIED, "supplied"),
        (e::EXTERNAL, "external"),
        (e::THROTTLING, "throttling"),
        (e::LEAKAGE, "leakage"),
        (e::RELIEF, "relief"),
        (e::MAKEUP, "makeup"),
        (e::REDUCER, "reducer_friction"),
        (e::MOTOR_VISCOUS, "motor_viscous"),
        (e::JOINT_DAMPING, "joint_damping"),
        (e::END_STOPS, "end_stops"),
        (e::FRICTION, "friction"),
    ];
    for (i, name) in books {
        v[EN + i] = (format!("x.energy.{name}"), Some("J"), Some("kJ"));
    }
    v
}

/// The inputs' value references (every one a known of Model Exchange), from their
/// declarations on [`Inputs`].
fn input_vrs() -> Vec<u32> {
    Inputs::variables(&Block::new("", 0, |m: &Inputs| m, |m: &mut Inputs| m))
        .iter()
        .filter(|v| v.causality == fmu_src::model_description::Causality::Input)
        .map(|v| v.vr)
        .collect()
}

/// Which states and inputs derivative `i` depends on (ModelStructure/Derivatives): a
/// joint's actuator block on itself, its joint's angle and rate and the inputs (the
/// command, the supply); the arm's rates on the arm, every motor angle and rate and the
/// inputs; the energy books on every other state and the inputs. The Jacobian test
/// checks that nothing outside this structure is ever non-zero.
pub fn derivative_dependencies(i: usize) -> Vec<u32> {
    use crate::plant::{act, slot, BLOCK, EN};
    let x = |k: usize| vr::STATES + k as u32;
    let mut d: Vec<u32> = if i < 5 {
        vec![x(5 + i)]
    } else if i < 10 {
        let mut d: Vec<u32> = (0..10).map(x).collect();
        for j in 0..5 {
            d.push(x(act(j) + slot::THETA));
            d.push(x(act(j) + slot::OMEGA));
        }
        d
    } else if i < EN {
        let j = (i - 10) / BLOCK;
        let mut d: Vec<u32> = (act(j)..act(j) + BLOCK).map(x).collect();
        d.push(x(j));
        d.push(x(5 + j));
        d
    } else {
        (0..EN).map(x).collect()
    };
    if i >= 5 {
        d.extend(input_vrs());
    }
    d
}

static INFO: ModelInfo = ModelInfo {
    model_name: "LeachateRobot",
    model_identifier: "LeachateRobot",
    description: "Hydraulically driven, compliant 5-DOF leachate-grid cleaning robot with feedforward gravity compensation (controller + plant)",
    author: "leachate-robot project",
    version: "0.1.0",
    license: "MIT OR Apache-2.0",
    default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 40.0, tolerance: Some(crate::config::DEFAULT_TOLERANCE), step_size: 0.01 }),
    log_categories: &[
        ("logController", "Controller events: targets out of reach, holds, calibration"),
        ("logSolver", "Integrator statistics of every doStep: steps, rejections, step sizes, Jacobians, factorisations"),
    ],
};

impl LeachateRobot {
    /// Component `i` of the state derivative: the cached one, or computed now (the first
    /// read after a restored state in Co-Simulation).
    fn derivative_at(&self, i: usize) -> f64 {
        match (&self.derivative, &self.sim) {
            (Some(d), _) => d[i],
            (None, Some(s)) => s.derivative_now(&self.inputs)[i],
            (None, None) => 0.0,
        }
    }
    /// The TLM port's outgoing wave ([`LeachateRobot::port_wave`]); before the first step
    /// (and in Model Exchange) that of an unloaded line, Z_c·v: no feedthrough from c, so a
    /// master meets no algebraic loop at initialisation.
    fn port_wave(&self) -> f64 {
        self.port_wave
            .unwrap_or_else(|| self.inputs.port_zc * self.out().tcp_velocity.x)
    }
    fn out(&self) -> &Outputs {
        static NONE: Outputs = Outputs::ZERO;
        self.sim.as_ref().map_or(&NONE, |s| &s.out)
    }
    fn cmd_comp(&self) -> Vec5 {
        self.sim.as_ref().map(|s| s.cmd.comp).unwrap_or_default()
    }
    fn cmd_theta(&self) -> Vec5 {
        self.sim
            .as_ref()
            .map(|s| s.cmd.theta_cmd)
            .unwrap_or_default()
    }
    fn max_error(&self) -> Vec3 {
        self.sim.as_ref().map(|s| s.max_error).unwrap_or_default()
    }
    fn rebuild(&mut self) -> Result<(), ModelError> {
        self.derivative = None;
        if let Some(sim) = &mut self.sim {
            let offsets = sim.plant.offsets;
            // the supply at initialisation, which gains with design_supply = 0 are tuned to
            let mut plant = crate::plant::Plant::new(&self.config, sim.plant.tuned_supply)
                .map_err(ModelError::Invalid)?;
            plant.offsets = offsets;
            let settings = crate::sim::settings_of(&self.config, self.experiment_tolerance)
                .map_err(ModelError::Invalid)?;
            sim.set_plant(plant);
            sim.set_settings(settings);
            sim.set_interpolate(self.config.interpolate);
        }
        Ok(())
    }
}

/// Default inputs: no force, 21 MPa supply, 20 °C, targets at B.
fn default_inputs() -> Inputs {
    let model = manipulator::Model::reference();
    let b = manipulator::trajectory::PaperLine::default().start;
    Inputs {
        force: Vec3::zeros(),
        p_supply: hydraulics::defaults::SUPPLY_PRESSURE,
        temperature: 293.15,
        q_target: inverse(&model, &b).expect("B is reachable"),
        tcp_target: b,
        port_c: 0.0,
        port_zc: 0.0,
        port_v: 0.0,
    }
}

type V = Variable<LeachateRobot>;

mod modes;

/// The TypeDefinitions quantity of an output unit.
fn quantity_of(unit: &str) -> &'static str {
    match unit {
        "rad" => "Angle",
        "N.m" => "Torque",
        "Pa" => "Pressure",
        _ => "Fraction",
    }
}
/// What an output depends on in Model Exchange (its ModelStructure dependencies there).
#[derive(Clone, Copy)]
enum MeDeps {
    /// Nothing that changes in Model Exchange (the solver's statistics).
    Nothing,
    /// Time and the inputs: the command, the target and what follows from them.
    Inputs,
    /// The state alone, without the energy integrals: the arm's pose and rates, gravity,
    /// the valves and chambers, the stored energies (the coupling outputs among them, so a
    /// host sees no algebraic loop through the tool force).
    State,
    /// The state without the energy integrals, and the inputs.
    StateAndInputs,
    /// Every state and input (the energy balance).
    Everything,
    /// One energy integral's own state (index into [`crate::plant::energy`]).
    Integral(usize),
}

type Vec3Of = fn(&LeachateRobot) -> Vec3;
type Vec5Of = fn(&LeachateRobot) -> Vec5;

const XYZ: [&str; 3] = ["x", "y", "z"];

/// The range of each `F_tool` component (N), as its declaration states.
const FORCE_LIMIT: f64 = 1e5;

fn table() -> VariableTable<LeachateRobot> {
    // parameters and inputs: declared on the structs that hold them (#[derive(Parameters)]
    // on Config, Robot, PaperLine, ActuatorParams, ServoParams, Inputs)
    let mut v: Vec<V> = Config::variables(&Block::new(
        "",
        0,
        |m: &LeachateRobot| &m.config,
        |m: &mut LeachateRobot| &mut m.config,
    ));
    // the robot's mass elements, a list addressed by element name
    let names = [
        "link2",
        "J3_actuator",
        "link3",
        "J4_actuator",
        "J5_motor",
        "drill",
    ];
    for (e, name) in names.iter().enumerate() {
        v.push(
            V::real(
                vr::MASS + e as u32,
                &format!("robot.mass.{name}"),
                move |m| m.config.robot.masses.get(e).map_or(0.0, |x| x.mass),
            )
            .set_real(move |m, x| {
                if let Some(el) = m.config.robot.masses.get_mut(e) {
                    el.mass = x
                }
            })
            .fixed()
            .unit("kg")
            .min(0.0)
            .describe("Mass of the element"),
        );
        v.push(
            V::real(
                vr::MASS_POSITION + e as u32,
                &format!("robot.mass_position.{name}"),
                move |m| m.config.robot.masses.get(e).map_or(0.0, |x| x.position[0]),
            )
            .set_real(move |m, x| {
                if let Some(el) = m.config.robot.masses.get_mut(e) {
                    el.position[0] = x
                }
            })
            .fixed()
            .units("m", "mm")
            .describe("Centre of mass along its body's x axis"),
        );
    }
    v.extend(Inputs::variables(&Block::new(
        "",
        0,
        |m: &LeachateRobot| &m.inputs,
        |m: &mut LeachateRobot| &mut m.inputs,
    )));
    // outputs, each with what it depends on in Model Exchange (beyond its Co-Simulation
    // feedthrough, none)
    let inputs = input_vrs();
    let non_energy: Vec<u32> = (0..crate::plant::EN)
        .map(|k| vr::STATES + k as u32)
        .collect();
    let me = |d: MeDeps| -> Vec<u32> {
        match d {
            MeDeps::Nothing => vec![],
            MeDeps::Inputs => inputs.clone(),
            MeDeps::State => non_energy.clone(),
            MeDeps::StateAndInputs => non_energy.iter().chain(&inputs).copied().collect(),
            MeDeps::Everything => (0..crate::plant::NY as u32)
                .map(|k| vr::STATES + k)
                .chain(inputs.iter().copied())
                .collect(),
            MeDeps::Integral(e) => vec![vr::STATES + (crate::plant::EN + e) as u32],
        }
    };
    use MeDeps::{Everything, Integral, Nothing, State, StateAndInputs};
    let outs: [(&str, u32, Vec3Of, &str, MeDeps); 4] = [
        ("tcp", vr::TCP, |m| m.out().tcp, "Actual TCP position", State),
        (
            "tcp_ref",
            vr::TCP_REF,
            |m| m.out().tcp_ref,
            "TCP of an ideal rigid robot at the desired joint angles",
            StateAndInputs,
        ),
        (
            "tcp_error",
            vr::TCP_ERROR,
            |m| m.out().tcp - m.out().tcp_ref,
            "tcp − tcp_ref",
            StateAndInputs,
        ),
        (
            "tcp_error_max",
            vr::TCP_ERROR_MAX,
            |m| m.max_error(),
            "Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them",
            StateAndInputs,
        ),
    ];
    for (k, xyz) in XYZ.iter().enumerate() {
        v.push(
            V::real(
                vr::TCP_VELOCITY + k as u32,
                &format!("tcp_velocity.{xyz}"),
                move |m| m.out().tcp_velocity[k],
            )
            .output()
            .depends_on(&me(State))
            .units("m/s", "mm/s")
            .describe("TCP velocity J(q)·q̇"),
        );
    }
    v.push(
        V::real(vr::TLM_F, "tlm.F", |m| {
            m.inputs.port_force(m.out().tcp_velocity.x)
        })
        .output()
        .depends_on(&me(StateAndInputs))
        .unit("N")
        .feedthrough(&[Inputs::VR_PORT_C, Inputs::VR_PORT_ZC])
        .describe("Force of the TLM port on the tool, c + Z_c·tcp_velocity.x, pushing along −X (at the communication point)"),
    );
    v.push(
        V::real(vr::TLM_WAVE, "tlm.wave", |m| m.port_wave())
            .output()
            .depends_on(&me(StateAndInputs))
            .unit("N")
            .feedthrough(&[Inputs::VR_PORT_ZC])
            .describe("Wave variable the TLM port sends to the line's other end (its tlm.c there): c + 2·Z_c·v with v the tool's mean velocity along X over the last step; before the first step and in Model Exchange Z_c·tcp_velocity.x, the wave of an unloaded line (couple TLM in Co-Simulation)"),
    );
    for (name, base, f, desc, deps) in outs {
        for (k, xyz) in XYZ.iter().enumerate() {
            v.push(
                V::real(base + k as u32, &format!("{name}.{xyz}"), move |m| f(m)[k])
                    .output()
                    .depends_on(&me(deps))
                    .units("m", "mm")
                    .quantity("Length")
                    .describe(desc),
            );
        }
    }
    let per_joint: [(&str, u32, Vec5Of, &str, &str, &str, MeDeps); 11] = [
        ("q", vr::Q, |m| m.out().q, "rad", "deg", "Link angle", State),
        (
            "theta",
            vr::THETA,
            |m| m.out().theta,
            "rad",
            "deg",
            "Motor-side angle, link-referred",
            StateAndInputs,
        ),
        (
            "deflection",
            vr::DEFLECTION,
            |m| m.out().theta - m.out().q,
            "rad",
            "deg",
            "Joint deflection θ − q",
            StateAndInputs,
        ),
        (
            "tau_gravity",
            vr::TAU_GRAVITY,
            |m| m.out().tau_gravity,
            "N.m",
            "kN.m",
            "Gravity torque g(q) at the joint",
            State,
        ),
        (
            "comp_angle",
            vr::COMP_ANGLE,
            |m| m.cmd_comp(),
            "rad",
            "deg",
            "Compensation angle added to the command",
            MeDeps::Inputs,
        ),
        (
            "spool",
            vr::SPOOL,
            |m| m.out().spool,
            "1",
            "%",
            "Valve spool position (0 with ideal actuators)",
            State,
        ),
        (
            "p_load",
            vr::P_LOAD,
            |m| m.out().p_load,
            "Pa",
            "MPa",
            "Load pressure p_A − p_B (0 with ideal actuators)",
            State,
        ),
        (
            "p_A",
            vr::P_A,
            |m| m.out().p_a,
            "Pa",
            "MPa",
            "Chamber A pressure, absolute (0 with ideal actuators)",
            State,
        ),
        (
            "p_B",
            vr::P_B,
            |m| m.out().p_b,
            "Pa",
            "MPa",
            "Chamber B pressure, absolute (0 with ideal actuators)",
            State,
        ),
        (
            "theta_cmd",
            vr::THETA_CMD,
            |m| m.cmd_theta(),
            "rad",
            "deg",
            "Motor-side set-point",
            MeDeps::Inputs,
        ),
        (
            "theta_d",
            vr::THETA_D,
            |m| m.sim.as_ref().map(|s| s.cmd.theta_d).unwrap_or_default(),
            "rad",
            "deg",
            "Desired link angle",
            MeDeps::Inputs,
        ),
    ];
    for (name, base, f, unit, disp, desc, deps) in per_joint {
        for i in 0..5 {
            v.push(
                V::real(
                    base + i as u32 + 1,
                    &format!("{name}[{}]", i + 1),
                    move |m| f(m)[i],
                )
                .output()
                .depends_on(&me(deps))
                .units(unit, disp)
                .quantity(quantity_of(unit))
                .describe(desc),
            );
        }
    }
    v.push(
        V::real(vr::Q_SUPPLY, "Q_supply", |m| m.out().q_supply)
            .output()
            .depends_on(&me(StateAndInputs))
            .units("m3/s", "L/min")
            .describe("Flow drawn from the supply (negative: pushed back into it)"),
    );
    v.push(
        V::real(vr::Q_RETURN, "Q_return", |m| m.out().q_return)
            .output()
            .depends_on(&me(StateAndInputs))
            .units("m3/s", "L/min")
            .describe("Flow returned to the tank (negative: drawn from it by the make-up valves)"),
    );
    // the energy books (J since the start): the integrals are states; the stored energies
    // and the balance are computed from the state when read
    type EnergyOf = fn(&Simulator) -> f64;
    use crate::plant::energy as e;
    let books: [(u32, &str, EnergyOf, &str, MeDeps); 17] = [
        (vr::ENERGY_SUPPLIED, "supplied", |s| s.energy_integral(e::SUPPLIED), "Energy drawn from the supply, p_s·Q_supply − p_t·Q_return (with ideal actuators: their drive)", Integral(e::SUPPLIED)),
        (vr::ENERGY_EXTERNAL, "external", |s| s.energy_integral(e::EXTERNAL), "Work of the tool force on the arm", Integral(e::EXTERNAL)),
        (vr::ENERGY_INPUT_STEPS, "input_steps", |s| s.input_work, "Work of input steps on the joint springs (stiffness change with temperature; jumps of the ideal actuators' command)", StateAndInputs),
        (vr::ENERGY_THROTTLING, "throttling", |s| s.energy_integral(e::THROTTLING), "Loss across the valve lands", Integral(e::THROTTLING)),
        (vr::ENERGY_LEAKAGE, "leakage", |s| s.energy_integral(e::LEAKAGE), "Loss by the motors' cross-port leakage", Integral(e::LEAKAGE)),
        (vr::ENERGY_RELIEF, "relief", |s| s.energy_integral(e::RELIEF), "Loss in the cross-port relief valves", Integral(e::RELIEF)),
        (vr::ENERGY_MAKEUP, "makeup", |s| s.energy_integral(e::MAKEUP), "Loss in the make-up check valves", Integral(e::MAKEUP)),
        (vr::ENERGY_REDUCER_FRICTION, "reducer_friction", |s| s.energy_integral(e::REDUCER), "Loss by the reducers' mesh friction", Integral(e::REDUCER)),
        (vr::ENERGY_MOTOR_VISCOUS, "motor_viscous", |s| s.energy_integral(e::MOTOR_VISCOUS), "Loss by the motors' viscous friction", Integral(e::MOTOR_VISCOUS)),
        (vr::ENERGY_JOINT_DAMPING, "joint_damping", |s| s.energy_integral(e::JOINT_DAMPING), "Loss in the joint dampers (in contact only, with backlash)", Integral(e::JOINT_DAMPING)),
        (vr::ENERGY_END_STOPS, "end_stops", |s| s.energy_integral(e::END_STOPS), "Loss in the end stops", Integral(e::END_STOPS)),
        (vr::ENERGY_FRICTION, "friction", |s| s.energy_integral(e::FRICTION), "Loss by dry friction: the motors' Coulomb, Stribeck and seal friction and the joints' bearing friction", Integral(e::FRICTION)),
        (vr::ENERGY_KINETIC, "kinetic", |s| s.stored_now().kinetic, "Kinetic energy of the arm and the motors", StateAndInputs),
        (vr::ENERGY_POTENTIAL, "potential", |s| s.stored_now().potential, "Potential energy of the arm in gravity", State),
        (vr::ENERGY_ELASTIC, "elastic", |s| s.plant.elastic(&s.y, &s.cmd, &s.k_used), "Energy in the joint springs and end stops", StateAndInputs),
        (vr::ENERGY_OIL, "oil", |s| s.stored_now().oil, "Compression energy of the oil", State),
        (vr::ENERGY_BALANCE, "balance", |s| s.balance_with(&s.stored_now()), "supplied + external + input_steps − losses − (stored − stored at the start): zero up to the integration's accuracy", Everything),
    ];
    for (vr, name, f, desc, deps) in books {
        v.push(
            V::real(vr, &format!("energy.{name}"), move |m| {
                m.sim.as_ref().map(f).unwrap_or(0.0)
            })
            .output()
            .depends_on(&me(deps))
            .units("J", "kJ")
            .quantity("Energy")
            .describe(desc),
        );
    }
    v.extend(modes::variables());
    let last = |m: &LeachateRobot| m.sim.as_ref().map(|s| s.last).unwrap_or_default();
    v.push(
        V::integer(vr::SOLVER_STEPS, "solver.steps", move |m| {
            last(m).accepted.min(i32::MAX as u64) as i32
        })
        .output()
        .depends_on(&me(Nothing))
        .describe("Integration steps accepted in the last doStep"),
    );
    v.push(
        V::integer(vr::SOLVER_REJECTED, "solver.rejected", move |m| {
            last(m).rejected.min(i32::MAX as u64) as i32
        })
        .output()
        .depends_on(&me(Nothing))
        .describe("Integration steps rejected by the error control in the last doStep"),
    );
    v.push(
        V::real(vr::SOLVER_MIN_STEP, "solver.min_step", move |m| {
            last(m).h_min
        })
        .output()
        .depends_on(&me(Nothing))
        .units("s", "ms")
        .describe("Smallest accepted integration step in the last doStep (0 before the first)"),
    );
    v.push(
        V::real(vr::SOLVER_STEP_SIZE, "solver.step_size", |m| {
            m.sim.as_ref().and_then(|s| s.integrator.h_next).unwrap_or(0.0)
        })
        .output()
        .depends_on(&me(Nothing))
        .units("s", "ms")
        .describe("The step the error control proposes next (carried into the next doStep; 0 = estimated anew)"),
    );
    v.push(
        V::integer(vr::SOLVER_TOTAL_STEPS, "solver.total_steps", |m| {
            m.sim
                .as_ref()
                .map_or(0, |s| s.steps.min(i32::MAX as u64) as i32)
        })
        .output()
        .depends_on(&me(Nothing))
        .describe("Integration steps accepted since the start"),
    );
    v.push(
        V::boolean(vr::COMMAND_VALID, "command_valid", |m| {
            m.sim.as_ref().is_none_or(|s| s.target_valid)
        })
        .output()
        .depends_on(&me(MeDeps::Inputs))
        .describe(
            "False while an external target is unreachable and the last valid command is held",
        ),
    );
    // Model Exchange: the continuous states and their derivatives
    let y_of = |m: &LeachateRobot, i: usize| m.sim.as_ref().map_or(0.0, |s| s.y[i]);
    let names = state_names();
    for (i, (name, unit, display)) in names.iter().enumerate() {
        let mut st = V::real(vr::STATES + i as u32, name, move |m| y_of(m, i))
            .state()
            .describe(
                "Continuous state of Model Exchange (the host sets it through SetContinuousStates)",
            );
        let mut der = V::real(
            vr::DERIVATIVES + i as u32,
            &format!("der({name})"),
            move |m| m.derivative_at(i),
        )
        .local()
        .derivative_of(vr::STATES + i as u32)
        .depends_on(&derivative_dependencies(i))
        .describe("Its time derivative");
        if let Some(u) = unit {
            st = match display {
                Some(d) => st.units(u, d),
                None => st.unit(u),
            };
            der = der.unit(per_second(u));
        }
        v.push(st);
        v.push(der);
    }
    VariableTable::new(v).expect("LeachateRobot variable table")
}

/// The unit of a state's time derivative.
fn per_second(unit: &str) -> &'static str {
    match unit {
        "rad" => "rad/s",
        "rad/s" => "rad/s2",
        "Pa" => "Pa/s",
        "J" => "W",
        _ => "1/s",
    }
}

/// Units of this model beyond the catalogue: the end stops' Hunt–Crossley damping, and
/// the rate of a chamber pressure (a state derivative of Model Exchange).
static UNITS: &[fmu_src::model_description::units::UnitDef] = &[
    fmu_src::model_description::units::UnitDef {
        name: "s/rad",
        base: fmu_src::model_description::units::BaseUnit::si(0, 0, 1, 0, 0, -1),
        display: &[],
    },
    fmu_src::model_description::units::UnitDef {
        name: "Pa/s",
        base: fmu_src::model_description::units::BaseUnit::si(1, -1, -3, 0, 0, 0),
        display: &[],
    },
];

impl FmuModel for LeachateRobot {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn units() -> &'static [fmu_src::model_description::units::UnitDef] {
        UNITS
    }

    fn build_table() -> VariableTable<Self> {
        table()
    }

    fn table_cache() -> &'static TableCache<Self> {
        static C: TableCache<LeachateRobot> = TableCache::new();
        &C
    }

    fn new() -> Self {
        LeachateRobot {
            config: Config::default(),
            inputs: default_inputs(),
            sim: None,
            experiment_tolerance: None,
            derivative: None,
            port_wave: None,
            rates: Default::default(),
            pieces: Default::default(),
        }
    }

    fn initialize(&mut self, start_time: f64, log: &mut Log) -> Result<(), ModelError> {
        let sim = Simulator::with_experiment(
            &self.config,
            &self.inputs,
            start_time,
            self.experiment_tolerance,
        )
        .map_err(ModelError::Invalid)?;
        if self.config.calibration {
            let o = sim.plant.offsets;
            log.info(
                "logController",
                format!(
                    "teach-in at A: offsets [{:.5} {:.5} {:.5} {:.5} {:.5}] deg",
                    o[0].to_degrees(),
                    o[1].to_degrees(),
                    o[2].to_degrees(),
                    o[3].to_degrees(),
                    o[4].to_degrees()
                ),
            );
        }
        self.derivative = Some(sim.derivative_now(&self.inputs));
        self.sim = Some(sim);
        self.port_wave = None;
        Ok(())
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, _start: f64, _stop: Option<f64>) {
        self.experiment_tolerance = tolerance;
    }

    fn parameters_changed(&mut self, _log: &mut Log) -> Result<(), ModelError> {
        self.rebuild()
    }

    fn check_restored(&self, time: Option<f64>) -> Result<(), ModelError> {
        // the settings may hold an infinite step limit; they and the plant are compared
        // with what the parameters rebuild instead
        // before initialisation the simulator is rebuilt before it is used: not looked at
        let skip: &[&str] = if time.is_some() {
            &["sim.settings", "sim.plant"]
        } else {
            &["sim"]
        };
        if let Some((path, x)) = fmu_src::first_non_finite_skipping(self, skip) {
            return Err(ModelError::NonFinite {
                name: path,
                value: x,
            });
        }
        if let Some(tol) = self.experiment_tolerance {
            if tol <= 0.0 {
                return Err(ModelError::Invalid(format!(
                    "the experiment tolerance {tol} is not positive"
                )));
            }
        }
        match (&self.sim, time) {
            (Some(sim), Some(t)) => sim
                .check_restored(&self.config, self.experiment_tolerance, t)
                .map_err(ModelError::Invalid),
            (None, Some(_)) => Err(ModelError::Invalid(
                "an initialised state without its simulator".into(),
            )),
            // before initialisation the simulator is rebuilt before it is used
            (_, None) => Ok(()),
        }
    }

    fn do_step(&mut self, t: f64, h: f64, log: &mut Log) -> Result<StepEnd, ModelError> {
        let mut inputs = self.inputs;
        let Some(sim) = self.sim.as_mut() else {
            return Err(ModelError::Fatal("doStep before initialisation".into()));
        };
        let x0 = sim.out.tcp.x;
        let end = self.rates.at(&inputs, t, t + h);
        let (lo, hi) = crate::config::SUPPLY_RANGE;
        if !(lo..=hi).contains(&end.p_supply) {
            return Err(ModelError::Invalid(format!(
                "p_supply would reach {} Pa at the step's end (its derivative {} Pa/s from {} Pa), outside [{lo}, {hi}] Pa",
                end.p_supply, self.rates.p_supply, inputs.p_supply
            )));
        }
        if let Some(i) = (0..3).find(|&i| end.force[i].abs() > FORCE_LIMIT) {
            return Err(ModelError::Invalid(format!(
                "F_tool.{} would reach {} N at the step's end (its derivative {} N/s from {} N), outside [-{FORCE_LIMIT}, {FORCE_LIMIT}] N",
                XYZ[i], end.force[i], self.rates.force[i], inputs.force[i]
            )));
        }
        if inputs.port_on() {
            // the compensator feeds the port force at the step's start forward
            inputs.port_v = sim.out.tcp_velocity.x;
        }
        if let Some(w) = sim.update_target(&inputs) {
            log.warn(w);
        }
        sim.pieces = self.pieces.get();
        let r = sim.step_interpolated(t, h, &inputs, &self.rates);
        let st = sim.last;
        if log.wants("logSolver") {
            log.info(
                "logSolver",
                format!(
                    "t = {t} s, h = {h} s: {} steps ({} rejected{}), step {:.3e}…{:.3e} s, {} Jacobians, {} factorisations, {} right-hand sides",
                    st.accepted,
                    st.rejected,
                    if st.restarted { ", restarted" } else { "" },
                    st.h_min,
                    st.h_max,
                    st.jacobians,
                    st.factorizations,
                    st.rhs_evaluations
                ),
            );
        }
        r.map_err(|e| match e {
            crate::sim::StepError::TooLong(m) => ModelError::Invalid(m),
            crate::sim::StepError::Discard(m) => ModelError::Discard(m),
            crate::sim::StepError::Failed(m) => ModelError::Failed(m),
        })?;
        self.inputs.port_v = inputs.port_v;
        // interpolated inputs end the step at their interpolated values
        if !self.rates.is_zero() {
            inputs.force = end.force;
            inputs.p_supply = end.p_supply;
            self.inputs.force = end.force;
            self.inputs.p_supply = end.p_supply;
        }
        if st.accepted > 0 && st.h_min < crate::sim::STEP_WARNING && h > crate::sim::STEP_WARNING {
            log.warn(format!(
                "the integration step fell to {:.2e} s between t = {t} s and {} s ({} steps, {} rejected): the dynamics are very fast here",
                st.h_min,
                t + h,
                st.accepted,
                st.rejected
            ));
        }
        for w in sim.supply_warnings(&inputs) {
            log.warn(w);
        }
        for w in sim.stop_warnings() {
            log.warn(w);
        }
        self.derivative = Some(sim.derivative_now(&inputs));
        self.port_wave = inputs
            .port_on()
            .then(|| inputs.port_c + 2.0 * inputs.port_zc * (sim.out.tcp.x - x0) / h);
        Ok(StepEnd::Continue)
    }

    /// FMI 3.0: the host is called back at the end of each internal integration step, and
    /// may read the outputs there, set F_tool, p_supply or the TLM wave for the rest of the
    /// step, and ask the step to end early (at any time: the piece is integrated again to it).
    const PROVIDES_INTERMEDIATE_UPDATE: bool = true;

    fn next_intermediate_point(&self, t: f64, t_end: f64) -> f64 {
        self.pieces.set(true);
        self.sim
            .as_ref()
            .map_or(t_end, |s| s.next_internal_point(t, t_end))
    }

    const INTERPOLATES_INPUTS: bool = true;

    fn input_derivative_refused(&self, vr: u32, _value: f64) -> Option<String> {
        let force = Inputs::VR_FORCE..Inputs::VR_FORCE + 3;
        match vr {
            _ if force.contains(&vr) || vr == Inputs::VR_P_SUPPLY => None,
            _ => Some(
                "only F_tool.x/y/z and p_supply interpolate: the targets and the temperature are held over a step, and so is the TLM port (its wave is the line's delayed value by design)"
                    .into(),
            ),
        }
    }

    fn set_input_derivative(&mut self, vr: u32, value: f64) {
        let force = Inputs::VR_FORCE..Inputs::VR_FORCE + 3;
        if force.contains(&vr) {
            self.rates.force[(vr - Inputs::VR_FORCE) as usize] = value;
        } else if vr == Inputs::VR_P_SUPPLY {
            self.rates.p_supply = value;
        }
    }

    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    /// Along the model's own motion: the output at (y ± ε·ẏ, t ± ε) with the command and the
    /// inputs there, central differences (ε = 1 µs). Outputs that are running maxima, solver
    /// statistics or the TLM wave of the last step have none.
    fn output_derivative(&self, vr: u32) -> Result<f64, String> {
        let sim = self
            .sim
            .as_ref()
            .ok_or("no derivative before initialisation")?;
        let table = fmu_src::TableHandle::acquire(Self::table_cache(), Self::build_table);
        let v = table.get(vr).ok_or("unknown value reference")?;
        let without = [
            "tcp_error_max.",
            "tlm.wave",
            "solver.",
            "energy.input_steps",
        ];
        if without.iter().any(|p| v.name.starts_with(p)) {
            return Err(
                "a running maximum, a statistic or a step's value: no time derivative".into(),
            );
        }
        let fmu_src::Access::Real(get, _) = &v.access else {
            return Err("not a Real".into());
        };
        // the state derivative under the full command (the cached one may hold a reported
        // command, without the set-point's rate, which the servo rows feel)
        let cmd = sim.plant.command(sim.time, &sim.held, &self.inputs)?;
        let d = sim
            .plant
            .rhs(&sim.y, &cmd, &self.inputs, &sim.k_used, &sim.modes);
        const EPS: f64 = 1e-6;
        let at = |e: f64| -> Result<f64, String> {
            let mut m = self.clone();
            let s = m.sim.as_mut().expect("initialised");
            let t = s.time + e;
            let inp = self.rates.at(&self.inputs, s.time, t);
            s.y += d * e;
            s.cmd = s.plant.command(t, &s.held, &inp)?;
            s.out = s.plant.outputs(&s.y, &s.cmd, &inp);
            s.time = t;
            m.inputs = inp;
            Ok(get(&m))
        };
        Ok((at(EPS)? - at(-EPS)?) / (2.0 * EPS))
    }

    const MODEL_EXCHANGE: bool = true;
    const PROVIDES_STATE_JACOBIAN: bool = true;
    const EVENT_INDICATORS: usize = crate::plant::SWITCHES;

    fn event_indicator_vrs() -> &'static [u32] {
        const VRS: [u32; crate::plant::SWITCHES] = {
            let mut v = [0; crate::plant::SWITCHES];
            let mut k = 0;
            while k < v.len() {
                v[k] = vr::EVENT_INDICATORS + k as u32 + 1;
                k += 1;
            }
            v
        };
        &VRS
    }

    /// The switching functions of the friction modes and encoder counts
    /// ([`crate::plant::Plant::switching`]).
    fn event_indicators(&self, z: &mut [f64]) {
        match &self.sim {
            Some(s) => z.copy_from_slice(&s.me_indicators(&self.inputs)),
            None => z.fill(1.0),
        }
    }

    fn continuous_states(&self, x: &mut [f64]) {
        if let Some(s) = &self.sim {
            x.copy_from_slice(s.y.as_slice());
        }
    }

    fn set_time(&mut self, t: f64) {
        if let Some(s) = &mut self.sim {
            s.time = t;
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) {
        if let Some(s) = &mut self.sim {
            s.y.copy_from_slice(x);
        }
    }

    fn nominals_of_continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(crate::sim::nominals().as_slice());
    }

    fn evaluate(&mut self, t: f64, _log: &mut Log) -> Result<(), ModelError> {
        let inputs = self.inputs;
        let Some(sim) = self.sim.as_mut() else {
            return Err(ModelError::Fatal("evaluated before initialisation".into()));
        };
        let d = sim.me_evaluate(t, &inputs).map_err(ModelError::Failed)?;
        if let Some(i) = d.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::Failed(format!(
                "der({}) = {} at t = {t} s: the state the host set is outside what the model can evaluate",
                state_names()[i].0,
                d[i]
            )));
        }
        self.derivative = Some(d);
        Ok(())
    }

    fn derivatives(&self, dx: &mut [f64]) {
        if let Some(d) = &self.derivative {
            dx.copy_from_slice(d.as_slice());
        }
    }

    fn state_jacobian(&self) -> Option<Vec<f64>> {
        let j = self.sim.as_ref()?.me_jacobian(&self.inputs);
        // nalgebra is column-major: the transpose's storage is row-major
        Some(j.transpose().as_slice().to_vec())
    }

    fn completed_integrator_step(&mut self, _t: f64, log: &mut Log) -> Result<StepEnd, ModelError> {
        let inputs = self.inputs;
        if let Some(sim) = self.sim.as_mut() {
            for w in sim.me_completed_step(&inputs) {
                log.warn(w);
            }
        }
        Ok(StepEnd::Continue)
    }

    fn event_update(&mut self, t: f64, log: &mut Log) -> Result<fmu_src::EventUpdate, ModelError> {
        let inputs = self.inputs;
        let Some(sim) = self.sim.as_mut() else {
            return Ok(fmu_src::EventUpdate::default());
        };
        for w in sim.me_completed_step(&inputs) {
            log.warn(w);
        }
        let jumped = sim.me_event_update(&inputs);
        Ok(fmu_src::EventUpdate {
            next_event_time: sim.next_time_event(t),
            values_of_continuous_states_changed: jumped,
            ..Default::default()
        })
    }

    /// A step changes the simulator, the derivative cache, the interpolated inputs and the
    /// TLM wave only (the parameters' copy holds the robot's mass list and names on the
    /// heap): that is all a failed step needs put back.
    fn step_checkpoint(&self) -> Box<dyn std::any::Any> {
        Box::new((
            self.sim.clone(),
            self.derivative,
            self.inputs,
            self.port_wave,
        ))
    }

    fn undo_step(&mut self, checkpoint: Box<dyn std::any::Any>) {
        type Saved = (
            Option<Simulator>,
            Option<crate::plant::Y>,
            Inputs,
            Option<f64>,
        );
        let before = checkpoint
            .downcast::<Saved>()
            .expect("the checkpoint of step_checkpoint");
        (self.sim, self.derivative, self.inputs, self.port_wave) = *before;
    }

    /// Every computed Real of the table is read from these fields (or is a difference of two of
    /// them); `tests/finite_outputs.rs` poisons each and checks the promise against the walk,
    /// and counts the table's computed Reals so that a new output cannot be forgotten here.
    fn computed_reals_finite(&self) -> Option<bool> {
        let s = self.sim.as_ref()?;
        let d = self.derivative.as_ref()?;
        let o = &s.out;
        let fin = |v: &[f64]| v.iter().all(|x| x.is_finite());
        Some(
            fin(o.tcp.as_slice())
                && fin(o.tcp_velocity.as_slice())
                && fin(o.tcp_ref.as_slice())
                && fin((o.tcp - o.tcp_ref).as_slice())
                && fin(o.q.as_slice())
                && fin(o.theta.as_slice())
                && fin((o.theta - o.q).as_slice())
                && fin(o.tau_gravity.as_slice())
                && fin(o.spool.as_slice())
                && fin(o.p_load.as_slice())
                && fin(o.p_a.as_slice())
                && fin(o.p_b.as_slice())
                && o.q_supply.is_finite()
                && o.q_return.is_finite()
                && fin(s.max_error.as_slice())
                && fin(s.cmd.comp.as_slice())
                && fin(s.cmd.theta_cmd.as_slice())
                && fin(s.cmd.theta_d.as_slice())
                && s.last.h_min.is_finite()
                && fin(s.y.as_slice())
                && fin(d.as_slice())
                && s.stored0.is_finite()
                && s.input_work.is_finite()
                && fin(s.k_used.as_slice())
                && s.integrator.h_next.is_none_or(f64::is_finite)
                && self.inputs.port_force(o.tcp_velocity.x).is_finite()
                && self.port_wave.is_none_or(f64::is_finite),
        )
    }

    /// The paper's run (the default experiment from the start values): where the tool is,
    /// how far from where it should be, and the two joints and pressures that carry it.
    fn reference_experiment() -> Option<ReferenceExperiment> {
        Some(ReferenceExperiment::outputs(&[
            "tcp.x",
            "tcp.y",
            "tcp.z",
            "tcp_error.x",
            "tcp_error.y",
            "tcp_error.z",
            "q[2]",
            "q[3]",
            "p_load[2]",
            "p_load[3]",
        ]))
    }

    fn documentation() -> String {
        fmu_src::markdown_html(include_str!("../README.md"))
    }
}
