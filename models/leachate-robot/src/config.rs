//! Every parameter of the LeachateRobot: robot, joint damping, actuators, servos,
//! trajectory, compensator belief, solver. Defaults reproduce the paper's run with the
//! reference robot (`docs/paper.md`).
use hydraulics::{defaults, ActuatorParams, ServoParams};
use manipulator::compensator::BELIEF_SCALE_RANGE;
use manipulator::trajectory::PaperLine;
use manipulator::Robot;
use serde::{Deserialize, Serialize};

/// Where the command comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TrajectoryMode {
    /// `q_target[i]` inputs (rad).
    JointTargets = 0,
    /// `tcp_target.*` inputs (m), inverse kinematics inside.
    TcpTarget = 1,
    /// The paper's line B → C.
    PaperLine = 2,
}

impl TrajectoryMode {
    pub fn from_code(c: i32) -> Option<Self> {
        match c {
            0 => Some(Self::JointTargets),
            1 => Some(Self::TcpTarget),
            2 => Some(Self::PaperLine),
            _ => None,
        }
    }
}

/// The admissible supply pressure (Pa): the `p_supply` input's declared range, and
/// what a restored state's tuned supply is checked against.
pub const SUPPLY_RANGE: (f64, f64) = (0.0, 1e8);
/// The largest teach-in offset a restored state may hold (rad): a plausibility bound
/// only. The teach-in corrects residual TCP errors of millimetres (milliradians), but with
/// the compensator's belief scales at the ends of their ranges it absorbs compensation
/// errors of the order of a radian; half a turn is beyond anything it can produce.
pub const MAX_TEACH_IN_OFFSET: f64 = std::f64::consts::PI;

/// The relative tolerance when neither `solver.tolerance` nor the host sets one (also
/// the DefaultExperiment's tolerance).
pub const DEFAULT_TOLERANCE: f64 = 1e-6;
/// Default absolute tolerances (see [`Config::atol_angle`]).
pub const DEFAULT_ATOL_ANGLE: f64 = 1e-9;
pub const DEFAULT_ATOL_RATE: f64 = 1e-7;
pub const DEFAULT_ATOL_PRESSURE: f64 = 10.0;
pub const DEFAULT_ATOL_SPOOL: f64 = 1e-7;
/// The energy integrals' absolute tolerance is rtol × this (1e-5 J at the default 1e-6): it
/// follows the host's tolerance, so a loose run is not held back by its books.
pub const DEFAULT_ENERGY_SCALE: f64 = 10.0;

/// The smallest relative tolerance accepted (about 4500 ulps of 1).
pub const MIN_TOLERANCE: f64 = 1e-12;

/// The largest relative tolerance accepted (also the top of `solver.tolerance`'s range).
pub const MAX_TOLERANCE: f64 = 0.1;

/// Every parameter, with its FMU variable declared on the field (`#[derive(Parameters)]`:
/// the doc comment is the description, the value references absolute); the robot, the line,
/// the actuators and the servos declare theirs where they are defined.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, fmu_src::Parameters)]
pub struct Config {
    /// Gravity compensator: 0 off, 1 paper (J2+J3, lumped model), 2 full (all joints), 3 full + tool-force feedforward
    #[fmu(vr = 1, tunable, min = 0, max = 3)]
    pub compensation: i32,
    /// Hydraulic actuators; false: the motor side follows the command exactly (the paper's ideal actuators)
    #[fmu(vr = 2)]
    pub hydraulics: bool,
    /// Command source: 0 external joint targets q_target, 1 external TCP target tcp_target, 2 the paper's line B→C
    #[fmu(vr = 3, min = 0, max = 2)]
    pub trajectory: i32,
    /// Teach-in calibration at pose A (2756, 150, 389) mm before the run
    #[fmu(vr = 4)]
    pub calibration: bool,
    /// Compensator's belief of the joint stiffnesses relative to the truth
    #[fmu(vr = 5, name = "comp.stiffness_scale", tunable, min = BELIEF_SCALE_RANGE.0, max = BELIEF_SCALE_RANGE.1)]
    pub comp_stiffness_scale: f64,
    /// Compensator's belief of the masses relative to the truth
    #[fmu(vr = 6, name = "comp.mass_scale", tunable, min = BELIEF_SCALE_RANGE.0, max = BELIEF_SCALE_RANGE.1)]
    pub comp_mass_scale: f64,
    /// Compensator's belief of the lengths (lever arms) relative to the truth
    #[fmu(vr = 7, name = "comp.length_scale", tunable, min = BELIEF_SCALE_RANGE.0, max = BELIEF_SCALE_RANGE.1)]
    pub comp_length_scale: f64,
    /// Compensator's belief of the reducers' backlash relative to the truth (0: it ignores the backlash, as the paper's does; 1: it adds half the play in the direction of each joint's gravity torque)
    #[fmu(vr = 60, name = "comp.lash_scale", tunable, min = 0.0, max = 2.0)]
    pub comp_lash_scale: f64,
    /// Compensator's belief of the joint's stiffness at 20 °C, in place of the truth's × comp.stiffness_scale (0: that product); what an identification of the real arm gives it
    #[fmu(
        vr = 1190,
        stride = 100,
        name = "comp.stiffness[{}]",
        unit = "N.m/rad",
        tunable,
        min = 0.0
    )]
    pub comp_stiffness: [f64; 5],
    /// Compensator's belief of the play of the joint's reducer, in place of comp.lash_scale × the truth's (negative: that product)
    #[fmu(
        vr = 1191,
        stride = 100,
        name = "comp.lash[{}]",
        unit = "rad",
        display = "deg",
        tunable,
        min = -1.0,
        max = 0.1
    )]
    pub comp_lash: [f64; 5],
    #[fmu(group, vr = 0, prefix = "traj.")]
    pub line: PaperLine,
    /// Values of the effect parameters left negative: 0 paper (no motor or joint friction beyond the reducers' efficiency, no backlash, no underlap, ideal encoder, exact deadband belief), 1 realistic (every effect at its documented value)
    #[fmu(vr = 38, min = 0, max = 1)]
    pub preset: i32,
    /// Oil temperature, held by the power unit's cooler: sets the viscosity (leakage, motor viscous friction) and the bulk modulus from their values at 40 °C
    #[fmu(vr = 39, unit = "K", display = "degC", min = 253.15, max = 373.15)]
    pub oil_temperature: f64,
    /// TCP error the teach-in at A leaves (0: perfect calibration)
    // the calibration puts the loaded TCP at A + residual instead of A (the paper's
    // ±0.02/0.05/0.10 mm study)
    #[fmu(vr = 22, name = "calibration.residual.{xyz}", unit = "m", display = "mm", min = -0.01, max = 0.01)]
    pub calibration_residual: [f64; 3],
    /// Largest internal step of the integrator; 0 = 1 s or the communication step if longer (outputs inside a step are its cubic interpolant, which over longer steps at rest strays from the state; the error control decides below it)
    #[fmu(
        vr = 19,
        name = "solver.max_step",
        tunable,
        unit = "s",
        display = "ms",
        min = 0.0,
        max = 1.0
    )]
    pub max_step: f64,
    /// Relative tolerance of the integrator (1e-12 at the least); 0 = the host's fmi2SetupExperiment tolerance, or the DefaultExperiment's 1e-6 when the host defines none
    // (DEFAULT_TOLERANCE)
    #[fmu(vr = 25, name = "solver.tolerance", tunable, min = 0.0, max = MAX_TOLERANCE)]
    pub tolerance: f64,
    /// Absolute tolerance of the link and motor angles (and of the servo integrators, in rad·s)
    #[fmu(
        vr = 26,
        name = "solver.atol_angle",
        tunable,
        unit = "rad",
        min = 1e-15,
        max = 1.0
    )]
    pub atol_angle: f64,
    /// Absolute tolerance of the link and motor angular rates
    #[fmu(
        vr = 27,
        name = "solver.atol_rate",
        tunable,
        unit = "rad/s",
        min = 1e-15,
        max = 1.0
    )]
    pub atol_rate: f64,
    /// Absolute tolerance of the load pressures
    #[fmu(
        vr = 28,
        name = "solver.atol_pressure",
        tunable,
        unit = "Pa",
        display = "MPa",
        min = 1e-6,
        max = 1e6
    )]
    pub atol_pressure: f64,
    /// Absolute tolerance of the spool positions (fraction of full opening)
    #[fmu(vr = 29, name = "solver.atol_spool", tunable, min = 1e-15, max = 1.0)]
    pub atol_spool: f64,
    /// Energy below which the energy integrals (the `energy.*` outputs) are error-controlled in absolute terms: their absolute tolerance is the relative tolerance times this
    #[fmu(
        vr = 37,
        name = "solver.energy_scale",
        tunable,
        unit = "J",
        min = 1e-6,
        max = 1e9
    )]
    pub energy_scale: f64,
    /// Let internal steps run past communication points while the inputs stay the same and interpolate the values there (cubic Hermite); false: every doStep ends an internal step
    #[fmu(vr = 36, name = "solver.interpolate", tunable)]
    pub interpolate: bool,
    /// Integration method: 0 ROS34PW2 (L-stable Rosenbrock-W, order 3 with embedded order 2), 1 ROS2 (order 2 with embedded order 1)
    #[fmu(vr = 35, name = "solver.method", tunable, min = 0, max = 1)]
    pub method: i32,
    /// tcp_error_max also takes |tcp_error| at the instants k·sample_period inside every doStep, from the integrator's dense output, so that it does not depend on the host's communication step; 0 = at communication points only
    #[fmu(
        vr = 425,
        name = "tcp_error.sample_period",
        unit = "s",
        display = "ms",
        min = 0.0,
        max = 1.0
    )]
    pub error_sample_period: f64,
    #[fmu(group, vr = 0, prefix = "")]
    pub robot: Robot,
    /// Joint damping on θ̇ − q̇
    #[fmu(
        vr = 1101,
        stride = 100,
        name = "joint[{}].damping",
        unit = "N.m.s/rad",
        min = 0.0
    )]
    pub joint_damping: [f64; 5],
    /// Coulomb friction of the joint's bearings and seals on the link (0: none; negative: the value of `preset`)
    #[fmu(
        vr = 1107,
        stride = 100,
        name = "joint[{}].friction",
        unit = "N.m",
        min = -1.0
    )]
    pub joint_friction: [f64; 5],
    /// Breakaway friction of the joint's bearings and seals, at least its Coulomb friction (negative: the value of `preset`)
    #[fmu(
        vr = 1108,
        stride = 100,
        name = "joint[{}].stiction",
        unit = "N.m",
        min = -1.0
    )]
    pub joint_stiction: [f64; 5],
    /// Backlash of the joint's reducer, the whole play between its flanks (0: none; negative: the value of `preset`)
    #[fmu(
        vr = 1109,
        stride = 100,
        name = "joint[{}].lash",
        unit = "rad",
        display = "deg",
        min = -1.0,
        max = 0.1
    )]
    pub joint_lash: [f64; 5],
    #[fmu(group, vr = 1110, stride = 100, prefix = "actuator[{}].")]
    pub actuators: [ActuatorParams; 5],
    #[fmu(group, vr = 1130, stride = 100, prefix = "servo[{}].")]
    pub servos: [ServoParams; 5],
}

/// The value of an effect parameter that asks for the preset's value (any negative value
/// does).
pub const PRESET: f64 = -1.0;

/// The presets of [`Config::preset`].
pub mod presets {
    use std::f64::consts::PI;
    pub const PAPER: i32 = 0;
    pub const REALISTIC: i32 = 1;
    /// Realistic joint bearing and seal friction (N·m on the link): J1's slewing ring with
    /// its seal, the pins of J2 and J3 under the arm's weight, the light wrist joints.
    pub const JOINT_FRICTION: [f64; 5] = [50.0, 10.0, 5.0, 2.0, 1.0];
    /// Breakaway over Coulomb friction of the joints.
    pub const JOINT_BREAKAWAY_RATIO: f64 = 1.5;
    /// Realistic reducer backlash (rad): 0.05° (3 arcmin) for the worm gears of J1–J4, none
    /// for J5's direct-drive motor.
    pub const JOINT_LASH: [f64; 5] = [
        0.05 * PI / 180.0,
        0.05 * PI / 180.0,
        0.05 * PI / 180.0,
        0.05 * PI / 180.0,
        0.0,
    ];
    /// Realistic encoder: 2¹⁶ counts per joint revolution (a 16-bit absolute encoder).
    pub const ENCODER_RESOLUTION: f64 = 2.0 * PI / 65536.0;
    /// Realistic deadband belief: the compensation uses the data sheet's band, the valve's
    /// true band is 25 % wider (the servo believes 0.8 of it).
    pub const DEADBAND_BELIEF: f64 = 0.8;
}

impl Config {
    /// The configuration with every effect parameter left negative replaced by the value of
    /// `preset` (paper or realistic); everything else as it is. A breakaway friction left to
    /// the preset while its Coulomb friction is set by hand follows it at the preset's ratio
    /// (1.5), so a Coulomb friction of 0 switches that dry friction off.
    pub fn resolved(&self) -> Result<Config, String> {
        let realistic = match self.preset {
            presets::PAPER => false,
            presets::REALISTIC => true,
            p => return Err(format!("preset = {p} (0 paper, 1 realistic)")),
        };
        let pick = |v: f64, paper: f64, real: f64| {
            if v < 0.0 {
                if realistic {
                    real
                } else {
                    paper
                }
            } else {
                v
            }
        };
        // a breakaway left to the preset follows a Coulomb level set by hand, at the preset's
        // ratio (so a Coulomb friction of 0 switches that dry friction off)
        let dry = |fc: f64, fs: f64, real_fc: f64, ratio: f64| {
            let coulomb = pick(fc, 0.0, real_fc);
            let breakaway = if fs < 0.0 && fc >= 0.0 {
                fc * ratio
            } else {
                pick(fs, 0.0, real_fc * ratio)
            };
            (coulomb, breakaway)
        };
        let mut c = self.clone();
        for j in 0..5 {
            let real = defaults::realistic(j + 1);
            let a = &mut c.actuators[j];
            (a.coulomb_torque, a.stiction_torque) = dry(
                a.coulomb_torque,
                a.stiction_torque,
                real.coulomb_torque,
                real.stiction_torque / real.coulomb_torque,
            );
            a.seal_friction = pick(a.seal_friction, 0.0, real.seal_friction);
            a.underlap = pick(a.underlap, 0.0, real.underlap);
            let s = &mut c.servos[j];
            s.encoder_resolution = pick(s.encoder_resolution, 0.0, presets::ENCODER_RESOLUTION);
            s.deadband_belief = pick(s.deadband_belief, 1.0, presets::DEADBAND_BELIEF);
            (c.joint_friction[j], c.joint_stiction[j]) = dry(
                c.joint_friction[j],
                c.joint_stiction[j],
                presets::JOINT_FRICTION[j],
                presets::JOINT_BREAKAWAY_RATIO,
            );
            c.joint_lash[j] = pick(c.joint_lash[j], 0.0, presets::JOINT_LASH[j]);
        }
        Ok(c)
    }
}

/// Default of [`Config::error_sample_period`]: the paper's 100 Hz (s).
pub const DEFAULT_ERROR_SAMPLE_PERIOD: f64 = 0.01;

impl Default for Config {
    fn default() -> Self {
        Config {
            robot: Robot::reference(),
            // 2.5 % (J1), 5.2 %, 3.6 %, 5.1 %, 5.9 % (J5) of the critical damping of each
            // joint's spring with its link inertia at A (test below)
            joint_damping: [1000.0, 2000.0, 700.0, 30.0, 15.0],
            joint_friction: [PRESET; 5],
            joint_stiction: [PRESET; 5],
            joint_lash: [PRESET; 5],
            actuators: std::array::from_fn(|j| ActuatorParams {
                coulomb_torque: PRESET,
                stiction_torque: PRESET,
                seal_friction: PRESET,
                underlap: PRESET,
                ..defaults::joint(j + 1)
            }),
            servos: std::array::from_fn(|_| ServoParams {
                encoder_resolution: PRESET,
                deadband_belief: PRESET,
                ..ServoParams::default()
            }),
            preset: 0,
            oil_temperature: hydraulics::oil::REFERENCE_TEMPERATURE,
            line: PaperLine::default(),
            compensation: 2,
            hydraulics: true,
            trajectory: 2,
            calibration: false,
            comp_stiffness_scale: 1.0,
            comp_mass_scale: 1.0,
            comp_length_scale: 1.0,
            comp_lash_scale: 0.0,
            comp_stiffness: [0.0; 5],
            comp_lash: [-1.0; 5],
            max_step: 0.0,
            tolerance: 0.0,
            atol_angle: DEFAULT_ATOL_ANGLE,
            atol_rate: DEFAULT_ATOL_RATE,
            atol_pressure: DEFAULT_ATOL_PRESSURE,
            atol_spool: DEFAULT_ATOL_SPOOL,
            energy_scale: DEFAULT_ENERGY_SCALE,
            method: 0,
            interpolate: true,
            calibration_residual: [0.0; 3],
            error_sample_period: DEFAULT_ERROR_SAMPLE_PERIOD,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Config;

    #[test]
    fn joint_damping_is_a_few_percent_of_critical_at_pose_a() {
        let c = Config::default();
        let m = manipulator::Model::new(c.robot.clone()).unwrap();
        let q = manipulator::inverse(&m, &manipulator::trajectory::pose_a()).unwrap();
        let mass = manipulator::mass_matrix(&m, &q);
        let k = m.robot.stiffness_nominal();
        let zeta: Vec<f64> = (0..5)
            .map(|i| c.joint_damping[i] / (2.0 * (k[i] * mass[(i, i)]).sqrt()))
            .collect();
        let stated = [0.025, 0.052, 0.036, 0.051, 0.059];
        for (z, s) in zeta.iter().zip(stated) {
            assert!(
                (z - s).abs() < 0.001,
                "damping ratios {zeta:?}, the comment says {stated:?}"
            );
        }
    }
}
