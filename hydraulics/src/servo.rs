//! Joint position servo on the motor-side angle (link-referred).
//!
//! ```text
//! e  = θ_cmd − θ_meas                    (θ_meas: encoder, quantised to `encoder_resolution`)
//! u  = kp·e + ki·z + kff·ω_cmd + kd·(ω_cmd − ω) + u_db,    ż = e (conditional integration)
//! kp = K_v/ω_max, ki = kp/T_i, kff = feedforward/ω_max,  ω_max = Q_N·sqrt((p_s−p_t)/Δp_N)/(N·D_m)
//! deadband compensation (optional): u = sgn(u₀)(|u₀|(1 − db) + db), the exact inverse of
//! the valve's deadband, so the spool sees u₀ (continuous through zero)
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

/// The servo's output and its slopes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoOutput {
    pub u: f64,
    pub dz: f64,
    pub du_dtheta: f64,
    pub du_domega: f64,
    pub du_dz: f64,
    pub integrating: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ServoState {
    /// ∫e dt (rad·s).
    pub integral: f64,
}

/// A servo bound to its actuator's nominal flow gain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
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
        let c = self.command_with_slope(z, theta_cmd, omega_cmd, act);
        (c.u, c.dz)
    }

    /// The command with what an implicit integrator needs: ∂u/∂θ, ∂u/∂ω, ∂u/∂z and
    /// whether the integrator runs.
    pub fn command_with_slope(
        &self,
        z: &ServoState,
        theta_cmd: f64,
        omega_cmd: f64,
        act: &ActuatorState,
    ) -> ServoOutput {
        let e = theta_cmd - self.measure(act.theta);
        let raw = self.ki * z.integral;
        let integral = raw.clamp(-1.0, 1.0);
        let u0 = self.kp * e + integral + self.kff * omega_cmd + self.kd * (omega_cmd - act.omega);
        // exact inverse of the valve's deadband: deadband(u) = u0 for every u0
        let db = self.deadband;
        let u = if u0 > 0.0 {
            u0 * (1.0 - db) + db
        } else if u0 < 0.0 {
            u0 * (1.0 - db) - db
        } else {
            0.0
        };
        let slope = 1.0 - db;
        let saturated = (u >= 1.0 && e > 0.0) || (u <= -1.0 && e < 0.0);
        let at_clamp = (raw >= 1.0 && e > 0.0) || (raw <= -1.0 && e < 0.0);
        let integrating = !(self.ki == 0.0 || saturated || at_clamp);
        let s = if u.abs() >= 1.0 { 0.0 } else { slope };
        ServoOutput {
            u: u.clamp(-1.0, 1.0),
            dz: if integrating { e } else { 0.0 },
            du_dtheta: -self.kp * s,
            du_domega: -self.kd * s,
            du_dz: if raw.abs() < 1.0 { self.ki * s } else { 0.0 },
            integrating,
        }
    }

    /// Inverts the deadband compensation: the raw command u0 whose output is `u`.
    fn raw_for(&self, u: f64) -> f64 {
        crate::valve::deadband(u, self.deadband)
    }

    /// The integrator value that makes the servo output `u` at zero error and speed
    /// (the steady state holding a load).
    pub fn integral_for(&self, u: f64) -> f64 {
        if self.ki == 0.0 {
            0.0
        } else {
            self.raw_for(u) / self.ki
        }
    }

    /// The steady error a servo without integrator needs to output `u`.
    pub fn droop_for(&self, u: f64) -> f64 {
        if self.ki != 0.0 || self.kp == 0.0 {
            0.0
        } else {
            self.raw_for(u) / self.kp
        }
    }
}
