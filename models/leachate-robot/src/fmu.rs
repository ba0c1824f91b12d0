//! LeachateRobot as an [`FmuModel`]: parameters, inputs and outputs in one table.
use crate::config::Config;
use crate::plant::{Inputs, Outputs};
use crate::sim::Simulator;
use fmu_src::{
    DefaultExperiment, FmuModel, Log, ModelError, ModelInfo, ReferenceExperiment, StepEnd,
    TableCache, Variable, VariableTable,
};
use manipulator::compensator::BELIEF_SCALE_RANGE;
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
        if let Some(sim) = &mut self.sim {
            let offsets = sim.plant.offsets;
            let mut plant = crate::plant::Plant::new(&self.config, self.inputs.p_supply)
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
    }
}

type V = Variable<LeachateRobot>;

/// The TypeDefinitions quantity of an output unit.
fn quantity_of(unit: &str) -> &'static str {
    match unit {
        "rad" => "Angle",
        "N.m" => "Torque",
        "Pa" => "Pressure",
        _ => "Fraction",
    }
}
type Vec3Of = fn(&LeachateRobot) -> Vec3;
type Vec5Of = fn(&LeachateRobot) -> Vec5;

const XYZ: [&str; 3] = ["x", "y", "z"];

fn table() -> VariableTable<LeachateRobot> {
    let mut v: Vec<V> = vec![
        V::integer(1, "compensation", |m| m.config.compensation)
            .set_integer(|m, x| m.config.compensation = x)
            .tunable()
            .range(0.0, 3.0)
            .describe("Gravity compensator: 0 off, 1 paper (J2+J3, lumped model), 2 full (all joints), 3 full + tool-force feedforward"),
        V::boolean(2, "hydraulics", |m| m.config.hydraulics)
            .set_boolean(|m, x| m.config.hydraulics = x)
            .fixed()
            .describe("Hydraulic actuators; false: the motor side follows the command exactly (the paper's ideal actuators)"),
        V::integer(3, "trajectory", |m| m.config.trajectory)
            .set_integer(|m, x| m.config.trajectory = x)
            .fixed()
            .range(0.0, 2.0)
            .describe("Command source: 0 external joint targets q_target, 1 external TCP target tcp_target, 2 the paper's line B→C"),
        V::boolean(4, "calibration", |m| m.config.calibration)
            .set_boolean(|m, x| m.config.calibration = x)
            .fixed()
            .describe("Teach-in calibration at pose A (2756, 150, 389) mm before the run"),
        V::real(5, "comp.stiffness_scale", |m| m.config.comp_stiffness_scale)
            .set_real(|m, x| m.config.comp_stiffness_scale = x)
            .tunable()
            .range(BELIEF_SCALE_RANGE.0, BELIEF_SCALE_RANGE.1)
            .describe("Compensator's belief of the joint stiffnesses relative to the truth"),
        V::real(6, "comp.mass_scale", |m| m.config.comp_mass_scale)
            .set_real(|m, x| m.config.comp_mass_scale = x)
            .tunable()
            .range(BELIEF_SCALE_RANGE.0, BELIEF_SCALE_RANGE.1)
            .describe("Compensator's belief of the masses relative to the truth"),
        V::real(7, "comp.length_scale", |m| m.config.comp_length_scale)
            .set_real(|m, x| m.config.comp_length_scale = x)
            .tunable()
            .range(BELIEF_SCALE_RANGE.0, BELIEF_SCALE_RANGE.1)
            .describe("Compensator's belief of the lengths (lever arms) relative to the truth"),
        V::real(8, "traj.ripple_amplitude", |m| m.config.line.ripple_amplitude)
            .set_real(|m, x| m.config.line.ripple_amplitude = x)
            .tunable()
            .units("rad/s", "deg/s")
            .range(0.0, 1.0)
            .describe("Scenario A: velocity ripple amplitude A added to the ripple joint, ω + A·sin(2πft)"),
        V::real(9, "traj.ripple_frequency", |m| m.config.line.ripple_frequency)
            .set_real(|m, x| m.config.line.ripple_frequency = x)
            .tunable()
            .unit("Hz")
            .range(0.0, 100.0)
            .describe("Scenario A: ripple frequency f"),
        V::integer(10, "traj.ripple_joint", |m| m.config.line.ripple_joint as i32)
            .set_integer(|m, x| m.config.line.ripple_joint = x as usize)
            .fixed()
            .range(1.0, 5.0)
            .describe("The joint that carries the ripple"),
        V::real(11, "traj.ramp_time", |m| m.config.line.ramp)
            .set_real(|m, x| m.config.line.ramp = x)
            .fixed()
            .unit("s")
            .range(0.0, 20.0)
            .describe("Raised-cosine velocity ramp at each end of the line (the line still takes traj.duration)"),
        V::real(12, "traj.duration", |m| m.config.line.duration)
            .set_real(|m, x| m.config.line.duration = x)
            .fixed()
            .unit("s")
            .min(0.1)
            .describe("Time to travel B→C"),
        V::real(19, "solver.max_step", |m| m.config.max_step)
            .set_real(|m, x| m.config.max_step = x)
            .tunable()
            .units("s", "ms")
            .range(0.0, 1.0)
            .describe("Largest internal step of the integrator; 0 = no limit (the error control alone decides)"),
        V::real(25, "solver.tolerance", |m| m.config.tolerance)
            .set_real(|m, x| m.config.tolerance = x)
            .tunable()
            .range(0.0, crate::sim::MAX_TOLERANCE)
            .describe("Relative tolerance of the integrator (1e-12 at the least); 0 = the host's fmi2SetupExperiment tolerance, or the DefaultExperiment's 1e-6 when the host defines none"),
        V::boolean(36, "solver.interpolate", |m| m.config.interpolate)
            .set_boolean(|m, x| m.config.interpolate = x)
            .tunable()
            .describe("Let internal steps run past communication points while the inputs stay the same and interpolate the values there (cubic Hermite); false: every doStep ends an internal step"),
        V::integer(35, "solver.method", |m| m.config.method)
            .set_integer(|m, x| m.config.method = x)
            .tunable()
            .range(0.0, 1.0)
            .describe("Integration method: 0 ROS34PW2 (L-stable Rosenbrock-W, order 3 with embedded order 2), 1 ROS2 (order 2 with embedded order 1)"),
        V::real(425, "tcp_error.sample_period", |m| m.config.error_sample_period)
            .set_real(|m, x| m.config.error_sample_period = x)
            .fixed()
            .units("s", "ms")
            .range(0.0, 1.0)
            .describe("tcp_error_max also takes |tcp_error| at the instants k·sample_period inside every doStep, from the integrator's dense output, so that it does not depend on the host's communication step; 0 = at communication points only"),
        V::real(20, "robot.gravity", |m| m.config.robot.gravity)
            .set_real(|m, x| m.config.robot.gravity = x)
            .fixed()
            .unit("m/s2")
            .range(0.0, 30.0)
            .describe("Gravitational acceleration along −Z"),
        V::real(21, "robot.stiffness_temp_coeff", |m| m.config.robot.stiffness_temp_coeff)
            .set_real(|m, x| m.config.robot.stiffness_temp_coeff = x)
            .fixed()
            .unit("1/K")
            .range(-0.01, 0.01)
            .describe("Relative joint-stiffness change per kelvin from 20 °C"),
        V::real(30, "robot.a1", |m| m.config.robot.a1)
            .set_real(|m, x| m.config.robot.a1 = x)
            .fixed()
            .units("m", "mm")
            .describe("J2 axis forward of the J1 axis"),
        V::real(31, "robot.h1", |m| m.config.robot.h1)
            .set_real(|m, x| m.config.robot.h1 = x)
            .fixed()
            .units("m", "mm")
            .describe("J2 axis above the J1 foot"),
        V::real(32, "robot.L2", |m| m.config.robot.l2)
            .set_real(|m, x| m.config.robot.l2 = x)
            .fixed()
            .units("m", "mm")
            .min(1e-3)
            .describe("Link 2, J2 → J3"),
        V::real(33, "robot.L3", |m| m.config.robot.l3)
            .set_real(|m, x| m.config.robot.l3 = x)
            .fixed()
            .units("m", "mm")
            .min(1e-3)
            .describe("Link 3, J3 → wrist centre"),
        V::real(34, "robot.L5", |m| m.config.robot.l5)
            .set_real(|m, x| m.config.robot.l5 = x)
            .fixed()
            .units("m", "mm")
            .min(1e-3)
            .describe("Wrist centre → TCP along the drill"),
    ];
    // absolute tolerances per state group, right after solver.tolerance
    type Get = fn(&LeachateRobot) -> f64;
    type Set = fn(&mut LeachateRobot, f64);
    /// (value reference, group, get, set, unit, display unit, max, description)
    type Atol = (
        u32,
        &'static str,
        Get,
        Set,
        &'static str,
        Option<&'static str>,
        f64,
        &'static str,
    );
    let atol: [Atol; 4] = [
        (26, "angle", |m| m.config.atol_angle, |m, x| m.config.atol_angle = x, "rad", None, 1.0,
         "Absolute tolerance of the link and motor angles (and of the servo integrators, in rad·s)"),
        (27, "rate", |m| m.config.atol_rate, |m, x| m.config.atol_rate = x, "rad/s", None, 1.0,
         "Absolute tolerance of the link and motor angular rates"),
        (28, "pressure", |m| m.config.atol_pressure, |m, x| m.config.atol_pressure = x, "Pa", Some("MPa"), 1e6,
         "Absolute tolerance of the load pressures"),
        (29, "spool", |m| m.config.atol_spool, |m, x| m.config.atol_spool = x, "", None, 1.0,
         "Absolute tolerance of the spool positions (fraction of full opening)"),
    ];
    let at = v
        .iter()
        .position(|x| x.name == "solver.tolerance")
        .expect("solver.tolerance")
        + 1;
    let atol_vars: Vec<V> = atol
        .into_iter()
        .map(|(vr, group, get, set, unit, display, max, desc)| {
            let min = if unit == "Pa" { 1e-6 } else { 1e-15 };
            let var = V::real(vr, &format!("solver.atol_{group}"), get)
                .set_real(set)
                .tunable()
                .range(min, max)
                .describe(desc);
            match (unit, display) {
                ("", _) => var,
                (u, Some(d)) => var.units(u, d),
                (u, None) => var.unit(u),
            }
        })
        .collect();
    v.splice(at..at, atol_vars);
    for (k, xyz) in XYZ.iter().enumerate() {
        v.push(
            V::real(
                22 + k as u32,
                &format!("calibration.residual.{xyz}"),
                move |m| m.config.calibration_residual[k],
            )
            .set_real(move |m, x| m.config.calibration_residual[k] = x)
            .fixed()
            .units("m", "mm")
            .range(-0.01, 0.01)
            .describe("TCP error the teach-in at A leaves (0: perfect calibration)"),
        );
        v.push(
            V::real(13 + k as u32, &format!("traj.start.{xyz}"), move |m| {
                m.config.line.start[k]
            })
            .set_real(move |m, x| m.config.line.start[k] = x)
            .fixed()
            .units("m", "mm")
            .describe("Start B of the line"),
        );
        v.push(
            V::real(16 + k as u32, &format!("traj.end.{xyz}"), move |m| {
                m.config.line.end[k]
            })
            .set_real(move |m, x| m.config.line.end[k] = x)
            .fixed()
            .units("m", "mm")
            .describe("End C of the line"),
        );
    }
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
            V::real(40 + e as u32, &format!("robot.mass.{name}"), move |m| {
                m.config.robot.masses.get(e).map_or(0.0, |x| x.mass)
            })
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
                50 + e as u32,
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
    for i in 0..5 {
        let j = i + 1;
        let base = 1000 + 100 * j as u32;
        let jn = |s: &str| format!("joint[{j}].{s}");
        v.push(
            V::real(base, &jn("stiffness"), move |m| {
                m.config.robot.joints[i].stiffness
            })
            .set_real(move |m, x| m.config.robot.joints[i].stiffness = x)
            .fixed()
            .units("N.m/rad", "N.m/deg")
            .min(1.0)
            .describe("Torsional stiffness at 20 °C"),
        );
        v.push(
            V::real(base + 1, &jn("damping"), move |m| m.config.joint_damping[i])
                .set_real(move |m, x| m.config.joint_damping[i] = x)
                .fixed()
                .unit("N.m.s/rad")
                .min(0.0)
                .describe("Joint damping on θ̇ − q̇"),
        );
        v.push(
            V::real(base + 2, &jn("min"), move |m| m.config.robot.joints[i].min)
                .set_real(move |m, x| m.config.robot.joints[i].min = x)
                .fixed()
                .units("rad", "deg")
                .describe("Lower joint limit"),
        );
        v.push(
            V::real(base + 3, &jn("max"), move |m| m.config.robot.joints[i].max)
                .set_real(move |m, x| m.config.robot.joints[i].max = x)
                .fixed()
                .units("rad", "deg")
                .describe("Upper joint limit"),
        );
        macro_rules! act {
            ($off:expr, $name:literal, $field:ident, $unit:expr, $disp:expr, $min:expr, $desc:literal) => {{
                let mut var = V::real(base + $off, &format!("actuator[{j}].{}", $name), move |m| {
                    m.config.actuators[i].$field
                })
                .set_real(move |m, x| m.config.actuators[i].$field = x)
                .fixed()
                .min($min)
                .describe($desc);
                if let Some(u) = $unit {
                    var = var.unit(u);
                }
                if let Some(d) = $disp {
                    var.display_unit = Some(d);
                }
                v.push(var);
            }};
        }
        act!(
            10,
            "tau_v",
            spool_time_constant,
            Some("s"),
            Some("ms"),
            1e-6,
            "Spool time constant"
        );
        act!(
            11,
            "deadband",
            deadband,
            Some("1"),
            Some("%"),
            0.0,
            "Valve deadband, half width as a fraction of full command"
        );
        act!(
            12,
            "Q_N",
            rated_flow,
            Some("m3/s"),
            Some("L/min"),
            1e-9,
            "Rated valve flow at the rated pressure drop"
        );
        act!(
            13,
            "dp_N",
            rated_pressure_drop,
            Some("Pa"),
            Some("MPa"),
            1.0,
            "Rated valve pressure drop"
        );
        act!(
            14,
            "V_t",
            volume,
            Some("m3"),
            Some("L"),
            1e-9,
            "Trapped oil volume"
        );
        act!(
            15,
            "beta",
            bulk_modulus,
            Some("Pa"),
            Some("MPa"),
            1.0,
            "Oil bulk modulus"
        );
        act!(
            16,
            "C_tm",
            leakage,
            Some("m3/(s.Pa)"),
            None::<&'static str>,
            0.0,
            "Motor leakage coefficient"
        );
        act!(
            17,
            "D_m",
            displacement,
            Some("m3/rad"),
            Some("cm3/rev"),
            1e-12,
            "Motor displacement"
        );
        act!(
            18,
            "J_m",
            motor_inertia,
            Some("kg.m2"),
            None::<&'static str>,
            1e-9,
            "Motor inertia"
        );
        act!(
            19,
            "b_m",
            motor_viscous,
            Some("N.m.s/rad"),
            None::<&'static str>,
            0.0,
            "Motor viscous friction"
        );
        act!(
            20,
            "N",
            ratio,
            None::<&'static str>,
            None::<&'static str>,
            1e-3,
            "Reducer ratio"
        );
        act!(
            21,
            "eta",
            efficiency,
            Some("1"),
            Some("%"),
            1e-3,
            "Reducer efficiency"
        );
        act!(
            22,
            "p_tank",
            tank_pressure,
            Some("Pa"),
            Some("MPa"),
            0.0,
            "Tank pressure"
        );
        v.push(
            V::real(base + 30, &format!("servo[{j}].K_v"), move |m| {
                m.config.servos[i].velocity_gain
            })
            .set_real(move |m, x| m.config.servos[i].velocity_gain = x)
            .tunable()
            .unit("1/s")
            .range(0.0, 1000.0)
            .describe("Position-loop velocity gain"),
        );
        v.push(
            V::real(base + 31, &format!("servo[{j}].T_i"), move |m| {
                m.config.servos[i].integral_time
            })
            .set_real(move |m, x| m.config.servos[i].integral_time = x)
            .tunable()
            .unit("s")
            .min(0.0)
            .describe("Integral time (0: proportional only)"),
        );
        v.push(
            V::real(base + 32, &format!("servo[{j}].feedforward"), move |m| {
                m.config.servos[i].feedforward
            })
            .set_real(move |m, x| m.config.servos[i].feedforward = x)
            .tunable()
            .unit("1")
            .range(0.0, 10.0)
            .describe("Velocity feed-forward relative to the nominal flow gain"),
        );
        v.push(
            V::real(
                base + 33,
                &format!("servo[{j}].velocity_damping"),
                move |m| m.config.servos[i].velocity_damping,
            )
            .set_real(move |m, x| m.config.servos[i].velocity_damping = x)
            .tunable()
            .unit("s")
            .range(0.0, 100.0)
            .describe("Motor-velocity damping gain relative to the proportional gain"),
        );
        v.push(
            V::boolean(
                base + 34,
                &format!("servo[{j}].deadband_compensation"),
                move |m| m.config.servos[i].deadband_compensation,
            )
            .set_boolean(move |m, x| m.config.servos[i].deadband_compensation = x)
            .tunable()
            .describe("Add the valve deadband to the command: the exact inverse of the valve deadband, signed by the raw command"),
        );
        v.push(
            V::real(
                base + 35,
                &format!("servo[{j}].encoder_resolution"),
                move |m| m.config.servos[i].encoder_resolution,
            )
            .set_real(move |m, x| m.config.servos[i].encoder_resolution = x)
            .fixed()
            .units("rad", "deg")
            .range(0.0, 0.01)
            .describe("Encoder step, link-referred (0: ideal)"),
        );
    }
    // inputs
    for (k, xyz) in XYZ.iter().enumerate() {
        v.push(
            V::real(200 + k as u32, &format!("F_tool.{xyz}"), move |m| {
                m.inputs.force[k]
            })
            .set_real(move |m, x| m.inputs.force[k] = x)
            .input()
            .unit("N")
            .range(-1e5, 1e5)
            .describe("Force on the tool (world frame)"),
        );
        v.push(
            V::real(220 + k as u32, &format!("tcp_target.{xyz}"), move |m| {
                m.inputs.tcp_target[k]
            })
            .set_real(move |m, x| m.inputs.tcp_target[k] = x)
            .input()
            .units("m", "mm")
            .describe("TCP target for trajectory = 1 (drill along +X)"),
        );
    }
    for i in 0..5 {
        v.push(
            V::real(210 + i as u32, &format!("q_target[{}]", i + 1), move |m| {
                m.inputs.q_target[i]
            })
            .set_real(move |m, x| m.inputs.q_target[i] = x)
            .input()
            .units("rad", "deg")
            .describe("Joint target for trajectory = 0"),
        );
    }
    v.push(
        V::real(230, "p_supply", |m| m.inputs.p_supply)
            .set_real(|m, x| m.inputs.p_supply = x)
            .input()
            .units("Pa", "MPa")
            .range(crate::config::SUPPLY_RANGE.0, crate::config::SUPPLY_RANGE.1)
            .describe("Supply pressure of the power unit"),
    );
    v.push(
        V::real(231, "temperature", |m| m.inputs.temperature)
            .set_real(|m, x| m.inputs.temperature = x)
            .input()
            .units("K", "degC")
            .range(200.0, 400.0)
            .describe("Structure temperature (joint stiffness drift)"),
    );
    // outputs
    let outs: [(&str, u32, Vec3Of, &str); 4] = [
        ("tcp", 300, |m| m.out().tcp, "Actual TCP position"),
        (
            "tcp_ref",
            303,
            |m| m.out().tcp_ref,
            "TCP of an ideal rigid robot at the desired joint angles",
        ),
        (
            "tcp_error",
            306,
            |m| m.out().tcp - m.out().tcp_ref,
            "tcp − tcp_ref",
        ),
        (
            "tcp_error_max",
            309,
            |m| m.max_error(),
            "Running maximum of |tcp_error| per axis since the start: at the communication points and at the instants k·tcp_error.sample_period between them",
        ),
    ];
    for (k, xyz) in XYZ.iter().enumerate() {
        v.push(
            V::real(312 + k as u32, &format!("tcp_velocity.{xyz}"), move |m| {
                m.out().tcp_velocity[k]
            })
            .output()
            .units("m/s", "mm/s")
            .describe("TCP velocity J(q)·q̇"),
        );
    }
    for (name, base, f, desc) in outs {
        for (k, xyz) in XYZ.iter().enumerate() {
            v.push(
                V::real(base + k as u32, &format!("{name}.{xyz}"), move |m| f(m)[k])
                    .output()
                    .units("m", "mm")
                    .quantity("Length")
                    .describe(desc),
            );
        }
    }
    let per_joint: [(&str, u32, Vec5Of, &str, &str, &str); 9] = [
        ("q", 320, |m| m.out().q, "rad", "deg", "Link angle"),
        (
            "theta",
            330,
            |m| m.out().theta,
            "rad",
            "deg",
            "Motor-side angle, link-referred",
        ),
        (
            "deflection",
            340,
            |m| m.out().theta - m.out().q,
            "rad",
            "deg",
            "Joint deflection θ − q",
        ),
        (
            "tau_gravity",
            350,
            |m| m.out().tau_gravity,
            "N.m",
            "kN.m",
            "Gravity torque g(q) at the joint",
        ),
        (
            "comp_angle",
            360,
            |m| m.cmd_comp(),
            "rad",
            "deg",
            "Compensation angle added to the command",
        ),
        (
            "spool",
            370,
            |m| m.out().spool,
            "1",
            "%",
            "Valve spool position (0 with ideal actuators)",
        ),
        (
            "p_load",
            380,
            |m| m.out().p_load,
            "Pa",
            "MPa",
            "Load pressure (0 with ideal actuators)",
        ),
        (
            "theta_cmd",
            400,
            |m| m.cmd_theta(),
            "rad",
            "deg",
            "Motor-side set-point",
        ),
        (
            "theta_d",
            410,
            |m| m.sim.as_ref().map(|s| s.cmd.theta_d).unwrap_or_default(),
            "rad",
            "deg",
            "Desired link angle",
        ),
    ];
    for (name, base, f, unit, disp, desc) in per_joint {
        for i in 0..5 {
            v.push(
                V::real(
                    base + i as u32 + 1,
                    &format!("{name}[{}]", i + 1),
                    move |m| f(m)[i],
                )
                .output()
                .units(unit, disp)
                .quantity(quantity_of(unit))
                .describe(desc),
            );
        }
    }
    v.push(
        V::real(390, "Q_supply", |m| m.out().q_supply)
            .output()
            .units("m3/s", "L/min")
            .describe("Flow drawn from the supply"),
    );
    let last = |m: &LeachateRobot| m.sim.as_ref().map(|s| s.last).unwrap_or_default();
    v.push(
        V::integer(420, "solver.steps", move |m| {
            last(m).accepted.min(i32::MAX as u64) as i32
        })
        .output()
        .describe("Integration steps accepted in the last doStep"),
    );
    v.push(
        V::integer(421, "solver.rejected", move |m| {
            last(m).rejected.min(i32::MAX as u64) as i32
        })
        .output()
        .describe("Integration steps rejected by the error control in the last doStep"),
    );
    v.push(
        V::real(422, "solver.min_step", move |m| last(m).h_min)
            .output()
            .units("s", "ms")
            .describe("Smallest accepted integration step in the last doStep (0 before the first)"),
    );
    v.push(
        V::real(423, "solver.step_size", |m| {
            m.sim.as_ref().and_then(|s| s.integrator.h_next).unwrap_or(0.0)
        })
        .output()
        .units("s", "ms")
        .describe("The step the error control proposes next (carried into the next doStep; 0 = estimated anew)"),
    );
    v.push(
        V::integer(424, "solver.total_steps", |m| {
            m.sim
                .as_ref()
                .map_or(0, |s| s.steps.min(i32::MAX as u64) as i32)
        })
        .output()
        .describe("Integration steps accepted since the start"),
    );
    v.push(
        V::boolean(391, "command_valid", |m| {
            m.sim.as_ref().is_none_or(|s| s.target_valid)
        })
        .output()
        .describe(
            "False while an external target is unreachable and the last valid command is held",
        ),
    );
    VariableTable::new(v).expect("LeachateRobot variable table")
}

impl FmuModel for LeachateRobot {
    fn info() -> &'static ModelInfo {
        &INFO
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
        self.sim = Some(sim);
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
        let inputs = self.inputs;
        let Some(sim) = self.sim.as_mut() else {
            return Err(ModelError::Fatal("doStep before initialisation".into()));
        };
        if self.config.hydraulics {
            let tank = self
                .config
                .actuators
                .iter()
                .map(|a| a.tank_pressure)
                .fold(0.0, f64::max);
            if inputs.p_supply <= tank {
                return Err(ModelError::Invalid(format!(
                    "p_supply = {} Pa must exceed the tank pressure {tank} Pa",
                    inputs.p_supply
                )));
            }
        }
        if let Some(w) = sim.update_target(&inputs) {
            log.warn(w);
        }
        let r = sim.step(t, h, &inputs);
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
        Ok(StepEnd::Continue)
    }

    /// A step changes the simulator only (the parameters' copy holds the robot's mass
    /// list and names on the heap): that is all a failed step needs put back.
    fn step_checkpoint(&self) -> Box<dyn std::any::Any> {
        Box::new(self.sim.clone())
    }

    fn undo_step(&mut self, checkpoint: Box<dyn std::any::Any>) {
        let sim = checkpoint
            .downcast::<Option<Simulator>>()
            .expect("the checkpoint of step_checkpoint");
        self.sim = *sim;
    }

    /// Every computed Real of the table is read from these fields (or is a difference of two of
    /// them); `tests/finite_outputs.rs` poisons each and checks the promise against the walk,
    /// and counts the table's computed Reals so that a new output cannot be forgotten here.
    fn computed_reals_finite(&self) -> Option<bool> {
        let s = self.sim.as_ref()?;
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
                && o.q_supply.is_finite()
                && fin(s.max_error.as_slice())
                && fin(s.cmd.comp.as_slice())
                && fin(s.cmd.theta_cmd.as_slice())
                && fin(s.cmd.theta_d.as_slice())
                && s.last.h_min.is_finite()
                && s.integrator.h_next.is_none_or(f64::is_finite),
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
        include_str!("../README.md")
            .replace('<', "&lt;")
            .replace('>', "&gt;")
            .replace('\n', "<br>\n")
    }
}
