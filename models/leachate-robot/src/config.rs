//! Every parameter of the LeachateRobot: robot, joint damping, actuators, servos,
//! trajectory, compensator belief, solver. Defaults reproduce the paper's run with the
//! reference robot (`reference-robot.md` §3–4).
use hydraulics::{defaults, ActuatorParams, ServoParams};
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

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Config {
    pub robot: Robot,
    /// Joint damping D (N·m·s/rad), acting on θ̇ − q̇.
    pub joint_damping: [f64; 5],
    pub actuators: [ActuatorParams; 5],
    pub servos: [ServoParams; 5],
    pub line: PaperLine,
    /// 0 off, 1 paper (J2+J3 lumped), 2 full, 3 full + tool force.
    pub compensation: i32,
    /// Hydraulic actuators (false: the motor side follows the command exactly).
    pub hydraulics: bool,
    pub trajectory: i32,
    /// Teach-in calibration at pose A before the run.
    pub calibration: bool,
    pub comp_stiffness_scale: f64,
    pub comp_mass_scale: f64,
    pub comp_length_scale: f64,
    /// Largest internal integration step (s).
    pub max_step: f64,
    /// TCP error the teach-in leaves at pose A (m): the calibration puts the loaded TCP
    /// at A + residual instead of A (the paper's ±0.02/0.05/0.10 mm study).
    pub calibration_residual: [f64; 3],
}

impl Default for Config {
    fn default() -> Self {
        Config {
            robot: Robot::reference(),
            // ≈ 5 % of critical damping of each joint's spring with its link inertia at A
            joint_damping: [1000.0, 2000.0, 700.0, 30.0, 15.0],
            actuators: std::array::from_fn(|j| defaults::joint(j + 1)),
            servos: std::array::from_fn(|_| ServoParams::default()),
            line: PaperLine::default(),
            compensation: 2,
            hydraulics: true,
            trajectory: 2,
            calibration: false,
            comp_stiffness_scale: 1.0,
            comp_mass_scale: 1.0,
            comp_length_scale: 1.0,
            max_step: 5e-3,
            calibration_residual: [0.0; 3],
        }
    }
}
