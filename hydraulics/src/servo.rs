//! Joint position servo on the motor-side angle (link-referred).
//!
//! ```text
//! e  = θ_cmd − θ_meas                    (θ_meas: encoder, quantised to `encoder_resolution`)
//! u  = kp·e + ki·z + kff·ω_cmd + kd·(ω_cmd − ω) + u_db,    ż = e (conditional integration)
//! kp = K_v/ω_max, ki = kp/T_i, kff = feedforward/ω_max,  ω_max = Q_N·sqrt((p_s−p_t)/Δp_N)/(N·D_m)
//! u_db = db·tanh(u₀/ε)                     (deadband compensation, optional)
//! ```
//! K_v is the velocity gain of the loop (1/s): the proportional-only loop of the
//! reference robot loses stability above ≈ 10 s⁻¹ (link mode near 13–17 Hz), and its
//! steady state droops by the valve opening the leakage needs (plus the deadband).
//! The integrator removes both; it stops integrating while the valve is saturated in
//! the direction of the error (anti-windup) and its contribution is clamped to ±1.
use crate::actuator::{Actuator, ActuatorState};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ServoParams {
    /// Loop velocity gain K_v (1/s).
    pub velocity_gain: f64,
    /// Integral time T_i (s); 0 = proportional only.
    pub integral_time: f64,
    /// Velocity feedforward as a fraction of the nominal flow gain (1 = nominal).
    pub feedforward: f64,
    /// Motor-velocity damping, as a fraction of kp per (rad/s) × 1 s.
    pub velocity_damping: f64,
    /// Compensate the valve deadband in the command.
    pub deadband_compensation: bool,
    /// Encoder step (rad, link-referred); 0 = ideal.
    pub encoder_resolution: f64,
}

impl Default for ServoParams {
    fn default() -> Self {
        ServoParams {
            velocity_gain: 8.0,
            integral_time: 0.25,
            feedforward: 1.0,
            velocity_damping: 0.0,
            deadband_compensation: true,
            encoder_resolution: 0.0,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ServoState {
    /// ∫e dt (rad·s).
    pub integral: f64,
}

/// A servo bound to its actuator's nominal flow gain.
#[derive(Debug, Clone, PartialEq)]
pub struct Servo {
    pub params: ServoParams,
    pub kp: f64,
    pub ki: f64,
    pub kff: f64,
    pub kd: f64,
    deadband: f64,
}

impl Servo {
    /// Gains for `actuator` at supply pressure `p_supply`.
    pub fn new(params: ServoParams, actuator: &Actuator, p_supply: f64) -> Servo {
        let a = &actuator.params;
        let dp = (p_supply - a.tank_pressure).max(1.0);
        let w_max = a.rated_flow * (dp / a.rated_pressure_drop).sqrt() / (a.ratio * a.displacement);
        let kp = params.velocity_gain / w_max;
        let ki = if params.integral_time > 0.0 {
            kp / params.integral_time
        } else {
            0.0
        };
        Servo {
            kp,
            ki,
            kff: params.feedforward / w_max,
            kd: params.velocity_damping * kp,
            deadband: if params.deadband_compensation {
                a.deadband
            } else {
                0.0
            },
            params,
        }
    }

    /// What the encoder reports for a true motor-side angle.
    pub fn measure(&self, theta: f64) -> f64 {
        let r = self.params.encoder_resolution;
        if r > 0.0 {
            (theta / r).round() * r
        } else {
            theta
        }
    }

    /// Valve command and the integrator's derivative.
    pub fn command(
        &self,
        z: &ServoState,
        theta_cmd: f64,
        omega_cmd: f64,
        act: &ActuatorState,
    ) -> (f64, f64) {
        let e = theta_cmd - self.measure(act.theta);
        let integral = (self.ki * z.integral).clamp(-1.0, 1.0);
        let u0 = self.kp * e + integral + self.kff * omega_cmd + self.kd * (omega_cmd - act.omega);
        let u = u0 + self.deadband * (u0 / 2e-3).tanh();
        let saturated = (u >= 1.0 && e > 0.0) || (u <= -1.0 && e < 0.0);
        let at_clamp =
            (self.ki * z.integral >= 1.0 && e > 0.0) || (self.ki * z.integral <= -1.0 && e < 0.0);
        let dz = if self.ki == 0.0 || saturated || at_clamp {
            0.0
        } else {
            e
        };
        (u.clamp(-1.0, 1.0), dz)
    }
}
