//! Joint position servo on the motor-side angle (link-referred).
//!
//! ```text
//! e  = θ_cmd − θ_meas                    (θ_meas: encoder, quantised to `encoder_resolution`)
//! u  = kp·e + ki·z + kff·ω_cmd + kd·(ω_cmd − ω) + u_db,    ż = e (conditional integration)
//! kp = K_v/ω_max, ki = kp/T_i, kff = feedforward/ω_max,  ω_max = Q_N·sqrt((p_s−p_t)/Δp_N)/(N·D_m)
//! deadband compensation (optional): u = sgn(u₀)(|u₀|(1 − db̂) + db̂) with db̂ = b·db the
//! band the servo believes in (`deadband_belief` b = 1: the exact inverse of the valve's
//! deadband, so the spool sees u₀, continuous through zero; b < 1 leaves a band of
//! (1 − b)·db uncompensated, b > 1 jumps over it)
//! ```
//! The gains are designed for the supply `design_supply` (21 MPa by default), whatever
//! supply is present: a servo does not re-tune itself when the pressure sags.
//! K_v is the velocity gain of the loop (1/s): the proportional-only loop of the
//! reference robot loses stability above ≈ 10 s⁻¹ (link mode near 13–17 Hz), and its
//! steady state droops by the valve opening the leakage needs (plus the deadband).
//! The integrator removes both; it stops integrating while the valve is saturated in
//! the direction of the error (anti-windup) and its contribution is clamped to ±1.
use crate::actuator::{Actuator, ActuatorState};
use serde::{Deserialize, Serialize};

/// One joint's position servo. As an FMU parameter block (value references are offsets
/// from the block's base):
// K_v: loop velocity gain (1/s); T_i: integral time (s), 0 = proportional only;
// feedforward: fraction of the nominal flow gain (1 = nominal); velocity_damping: fraction
// of kp per (rad/s) × 1 s; encoder_resolution: rad, link-referred, 0 = ideal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, fmu_params::Parameters)]
pub struct ServoParams {
    /// Position-loop velocity gain
    #[fmu(vr = 0, name = "K_v", tunable, unit = "1/s", min = 0.0, max = 1000.0)]
    pub velocity_gain: f64,
    /// Integral time (0: proportional only)
    #[fmu(vr = 1, name = "T_i", tunable, unit = "s", min = 0.0)]
    pub integral_time: f64,
    /// Velocity feed-forward relative to the nominal flow gain
    #[fmu(vr = 2, tunable, unit = "1", min = 0.0, max = 10.0)]
    pub feedforward: f64,
    /// Motor-velocity damping gain relative to the proportional gain
    #[fmu(vr = 3, tunable, unit = "s", min = 0.0, max = 100.0)]
    pub velocity_damping: f64,
    /// Add the valve deadband to the command, signed by the raw command: the inverse of the deadband the servo believes in (deadband_belief times the valve's)
    #[fmu(vr = 4, tunable)]
    pub deadband_compensation: bool,
    /// Encoder step, link-referred (0: ideal; negative: the value of `preset`)
    #[fmu(vr = 5, unit = "rad", display = "deg", min = -1.0, max = 0.01)]
    pub encoder_resolution: f64,
    /// The valve deadband the compensation assumes, relative to the true one (1: exact; negative: the value of `preset`)
    #[fmu(vr = 6, tunable, unit = "1", min = -1.0, max = 3.0)]
    pub deadband_belief: f64,
    /// Supply pressure the gains are designed for (0: the supply at initialisation)
    #[fmu(vr = 7, unit = "Pa", display = "MPa", min = 0.0, max = 1e8)]
    pub design_supply: f64,
    /// Sample period of the digital servo: it reads the encoder and computes the valve command at the multiples of this period and holds the command between them (zero-order hold), its integrator advancing by period × error at each sample (0: a continuous servo, in either preset)
    #[fmu(vr = 8, unit = "s", display = "ms", min = 0.0, max = 0.1)]
    #[serde(default)]
    pub sample_period: f64,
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
            deadband_belief: 1.0,
            design_supply: crate::defaults::SUPPLY_PRESSURE,
            sample_period: 0.0,
        }
    }
}

impl ServoParams {
    /// The sensing and gain-design parameters (the gains' own ranges are the FMU's): an
    /// encoder step in [0, 0.01] rad, a deadband belief in [0, 3], and a design supply above
    /// `tank_pressure` (or 0: the supply at initialisation).
    pub fn validate(&self, tank_pressure: f64) -> Result<(), crate::ParamError> {
        let bad = |name: &str, value: f64, why: &'static str| {
            Err(crate::ParamError {
                name: name.into(),
                value,
                why,
            })
        };
        let r = self.encoder_resolution;
        if !(r.is_finite() && (0.0..=0.01).contains(&r)) {
            return bad("encoder_resolution", r, "must be in [0, 0.01] rad");
        }
        let ts = self.sample_period;
        if !(ts.is_finite() && (0.0..=0.1).contains(&ts)) {
            return bad("sample_period", ts, "must be in [0, 0.1] s");
        }
        let b = self.deadband_belief;
        if !(b.is_finite() && (0.0..=3.0).contains(&b)) {
            return bad("deadband_belief", b, "must be in [0, 3]");
        }
        let p = self.design_supply;
        if !(p.is_finite() && (p == 0.0 || p > tank_pressure)) {
            return bad(
                "design_supply",
                p,
                "must be above the tank pressure, or 0 for the supply at initialisation",
            );
        }
        Ok(())
    }
}

/// The servo's output and its slopes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ServoOutput {
    /// Valve command after deadband compensation and saturation.
    pub u: f64,
    /// The PI(D) law's value before compensation and saturation.
    pub u0: f64,
    pub dz: f64,
    /// ∂u0/∂θ, ∂u0/∂ω, ∂u0/∂z (the law's slopes; compose with
    /// [`Servo::spool_target_slope`] for what the valve sees).
    pub du0_dtheta: f64,
    pub du0_domega: f64,
    pub du0_dz: f64,
    pub integrating: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ServoState {
    /// ∫e dt (rad·s).
    pub integral: f64,
}

/// Anti-windup: whether integrating the error `e` would push `level` (the valve command, or
/// the integral's share of it) further past its limit ±1. At `e = 0` or `|level| = 1` exactly
/// either answer is right: ż = e is 0 there, and only the Jacobian's one-sided slope differs.
fn winds_up(level: f64, e: f64) -> bool {
    (level >= 1.0 && e > 0.0) || (level <= -1.0 && e < 0.0)
}

/// d/dz of clamp(ki·z, ±1) at `raw` = ki·z: ki inside, 0 outside (at |raw| = 1 exactly
/// either one-sided slope is right).
fn clamp_slope(raw: f64, ki: f64) -> f64 {
    if raw.abs() < 1.0 {
        ki
    } else {
        0.0
    }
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
    /// Gains for `actuator`, designed for the supply pressure `design_supply`, or for
    /// `p_supply` (the supply at initialisation) when that is 0.
    pub fn new(params: ServoParams, actuator: &Actuator, p_supply: f64) -> Servo {
        let a = &actuator.params;
        let design = if params.design_supply > 0.0 {
            params.design_supply
        } else {
            p_supply
        };
        let dp = (design - a.tank_pressure).max(1.0);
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
                (a.deadband * params.deadband_belief.max(0.0)).min(0.5)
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

    /// [`Servo::command`] with the encoder's reading given (a count the caller tracks).
    pub fn command_read(
        &self,
        z: &ServoState,
        theta_cmd: f64,
        omega_cmd: f64,
        act: &ActuatorState,
        reading: f64,
    ) -> (f64, f64) {
        let c = self.command_read_with_slope(z, theta_cmd, omega_cmd, act, reading);
        (c.u, c.dz)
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
        self.command_read_with_slope(z, theta_cmd, omega_cmd, act, self.measure(act.theta))
    }

    /// [`Servo::command_with_slope`] with the encoder's reading given. The slope ∂u0/∂θ is
    /// −kp whatever the reading: the encoder's staircase stands in for the angle it follows.
    pub fn command_read_with_slope(
        &self,
        z: &ServoState,
        theta_cmd: f64,
        omega_cmd: f64,
        act: &ActuatorState,
        reading: f64,
    ) -> ServoOutput {
        let e = theta_cmd - reading;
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
        let integrating = !(self.ki == 0.0 || winds_up(u, e) || winds_up(raw, e));
        ServoOutput {
            u: u.clamp(-1.0, 1.0),
            u0,
            dz: if integrating { e } else { 0.0 },
            du0_dtheta: -self.kp,
            du0_domega: -self.kd,
            du0_dz: clamp_slope(raw, self.ki),
            integrating,
        }
    }

    /// d(spool target)/du0: the compensation, the saturation and the valve's deadband
    /// `valve_deadband` composed, i.e. the slope of `valve::deadband(u(u0))`.
    ///
    /// With the compensation matching the valve the composition is the identity, of
    /// slope one everywhere, including u0 = 0 where u itself jumps over the band. A
    /// mismatched compensation has the slope (1 − db_servo)/(1 − db_valve) outside the
    /// band, and at u0 = 0 that one-sided value if the compensation steps over the
    /// band, zero if it stays inside. Zero beyond saturation.
    pub fn spool_target_slope(&self, out: &ServoOutput, valve_deadband: f64) -> f64 {
        if out.u.abs() >= 1.0 {
            return 0.0;
        }
        let outside = (1.0 - self.deadband) / (1.0 - valve_deadband);
        if out.u0 == 0.0 {
            if self.deadband >= valve_deadband {
                outside
            } else {
                0.0
            }
        } else if out.u.abs() <= valve_deadband {
            0.0
        } else {
            outside
        }
    }

    /// Inverts the deadband compensation: the raw command u0 whose output is `u`.
    fn raw_for(&self, u: f64) -> f64 {
        crate::valve::deadband(u, self.deadband)
    }

    /// One sample of the digital servo (`sample_period` T > 0) in state `act` with integral
    /// `z`: the valve command it holds until the next sample, from the encoder read now, and
    /// the integral after it, z + T·ż (ż the continuous law's, its anti-windup included).
    pub fn sample(
        &self,
        z: &ServoState,
        theta_cmd: f64,
        omega_cmd: f64,
        act: &ActuatorState,
    ) -> (f64, f64) {
        let (u, dz) = self.command(z, theta_cmd, omega_cmd, act);
        (u, z.integral + self.params.sample_period * dz)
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{defaults, valve};

    /// What the valve sees for a state: its deadband applied to the servo's command.
    fn spool_target(sv: &Servo, db: f64, z: f64, theta_cmd: f64, s: &ActuatorState) -> f64 {
        let (u, _) = sv.command(&ServoState { integral: z }, theta_cmd, 0.0, s);
        valve::deadband(u, db)
    }

    #[test]
    fn a_sample_holds_the_laws_command_and_steps_the_integral_by_the_period() {
        let a = Actuator::new(defaults::joint(2)).unwrap();
        let sv = Servo::new(
            ServoParams {
                sample_period: 2e-3,
                ..ServoParams::default()
            },
            &a,
            21e6,
        );
        let s = ActuatorState {
            theta: 0.1,
            omega: 0.01,
            ..Default::default()
        };
        let z = ServoState { integral: 0.003 };
        let (u, z1) = sv.sample(&z, 0.1004, 0.02, &s);
        let (u_law, dz) = sv.command(&z, 0.1004, 0.02, &s);
        assert_eq!(u, u_law);
        assert!((dz - 4e-4).abs() < 1e-15, "ż = e = {dz}");
        assert_eq!(z1, 0.003 + 2e-3 * dz);
    }

    #[test]
    fn bad_sensing_and_design_parameters_are_named() {
        let ok = ServoParams::default();
        assert_eq!(ok.validate(0.3e6), Ok(()));
        let cases = [
            (
                "encoder_resolution",
                ServoParams {
                    encoder_resolution: -1.0,
                    ..ok.clone()
                },
            ),
            (
                "deadband_belief",
                ServoParams {
                    deadband_belief: f64::NAN,
                    ..ok.clone()
                },
            ),
            (
                "design_supply",
                ServoParams {
                    design_supply: 0.2e6,
                    ..ok.clone()
                },
            ),
            (
                "sample_period",
                ServoParams {
                    sample_period: -1e-3,
                    ..ok.clone()
                },
            ),
            (
                "sample_period",
                ServoParams {
                    sample_period: 0.2,
                    ..ok.clone()
                },
            ),
        ];
        for (name, p) in cases {
            assert_eq!(p.validate(0.3e6).unwrap_err().name, name);
        }
        let retune = ServoParams {
            design_supply: 0.0,
            ..ok
        };
        assert_eq!(retune.validate(0.3e6), Ok(()));
    }

    #[test]
    fn servo_slopes_match_finite_differences_including_zero_command() {
        for comp in [true, false] {
            let a = Actuator::new(defaults::joint(1)).unwrap();
            let db = a.params.deadband;
            let sv = Servo::new(
                ServoParams {
                    deadband_compensation: comp,
                    ..ServoParams::default()
                },
                &a,
                21e6,
            );
            // θ = θ_cmd and z = 0 give exactly zero command: an unloaded joint at rest
            for (theta, z) in [
                (0.3, 0.0),
                (0.3 - 1e-4, 0.0),
                (0.3 + 2e-3, 1e-3),
                (0.29, -0.01),
            ] {
                let s = ActuatorState {
                    spool: 0.0,
                    p_a: 0.0,
                    p_b: 0.0,
                    omega: 0.0,
                    theta,
                };
                let out = sv.command_with_slope(&ServoState { integral: z }, 0.3, 0.0, &s);
                let slope = sv.spool_target_slope(&out, db);
                let h = 1e-9;
                let (mut sp, mut sm) = (s, s);
                sp.theta += h;
                sm.theta -= h;
                let fd = (spool_target(&sv, db, z, 0.3, &sp) - spool_target(&sv, db, z, 0.3, &sm))
                    / (2.0 * h);
                let an = slope * out.du0_dtheta;
                if comp || out.u0.abs() > 1e-6 {
                    assert!(
                        (fd - an).abs() <= 1e-5 * fd.abs().max(1.0),
                        "comp {comp}, θ {theta}, z {z}: FD {fd} vs {an}"
                    );
                }
                let fz = (spool_target(&sv, db, z + h, 0.3, &s)
                    - spool_target(&sv, db, z - h, 0.3, &s))
                    / (2.0 * h);
                if comp || out.u0.abs() > 1e-6 {
                    assert!(
                        (fz - slope * out.du0_dz).abs() <= 1e-5 * fz.abs().max(1.0),
                        "∂/∂z, comp {comp}, θ {theta}: FD {fz} vs {}",
                        slope * out.du0_dz
                    );
                }
            }
            // exactly zero command: with compensation the loop keeps its full slope
            let s0 = ActuatorState {
                spool: 0.0,
                p_a: 0.0,
                p_b: 0.0,
                omega: 0.0,
                theta: 0.3,
            };
            let out = sv.command_with_slope(&ServoState { integral: 0.0 }, 0.3, 0.0, &s0);
            assert_eq!(out.u0, 0.0);
            let slope = sv.spool_target_slope(&out, db);
            if comp {
                assert_eq!(slope, 1.0);
            } else {
                assert_eq!(
                    slope, 0.0,
                    "inside the uncompensated band the valve is flat"
                );
            }
        }
    }

    /// A servo with `params` on joint `j`'s default actuator, designed for 21 MPa.
    fn servo_on(j: usize, params: ServoParams) -> Servo {
        Servo::new(params, &Actuator::new(defaults::joint(j)).unwrap(), 21e6)
    }

    /// The servo with velocity damping, on J1.
    fn damped(comp: bool) -> Servo {
        servo_on(
            1,
            ServoParams {
                velocity_damping: 0.05,
                deadband_compensation: comp,
                ..ServoParams::default()
            },
        )
    }

    fn at(theta: f64, omega: f64) -> ActuatorState {
        ActuatorState {
            theta,
            omega,
            ..Default::default()
        }
    }

    /// The law as the module documents it, term by term, against the servo's value:
    /// u₀ = kp·e + clamp(ki·z, ±1) + kff·ω_cmd + kd·(ω_cmd − ω), and the compensation
    /// u = sgn(u₀)(|u₀|(1 − db̂) + db̂), 0 at u₀ = 0.
    #[test]
    fn the_law_is_the_documented_sum_and_compensation() {
        let sv = damped(true);
        let db = sv.deadband;
        assert!(sv.kd > 0.0 && sv.ki > 0.0 && db > 0.0);
        for (theta, omega, z, th_cmd, w_cmd) in [
            (0.30, 0.01, 1e-3, 0.3004, 0.02),
            (0.31, -0.02, -2e-3, 0.3095, -0.01),
            (0.0, 0.05, 0.0, 0.0, 0.0),
            (0.2, 0.0, 5.0 / sv.ki, 0.2, 0.0),
        ] {
            let out = sv.command_with_slope(
                &ServoState { integral: z },
                th_cmd,
                w_cmd,
                &at(theta, omega),
            );
            let e = th_cmd - theta;
            let u0 =
                sv.kp * e + (sv.ki * z).clamp(-1.0, 1.0) + sv.kff * w_cmd + sv.kd * (w_cmd - omega);
            assert!(
                (out.u0 - u0).abs() <= 1e-12 * u0.abs().max(1e-3),
                "{} vs {u0}",
                out.u0
            );
            let u = u0.signum() * (u0.abs() * (1.0 - db) + db);
            assert!(
                (out.u - u.clamp(-1.0, 1.0)).abs() <= 1e-12,
                "{} vs {u}",
                out.u
            );
            // the slopes in ω and z against differences of the law
            let law = |omega: f64, z: f64| {
                sv.command_with_slope(
                    &ServoState { integral: z },
                    th_cmd,
                    w_cmd,
                    &at(theta, omega),
                )
                .u0
            };
            let h = 1e-6;
            let fw = (law(omega + h, z) - law(omega - h, z)) / (2.0 * h);
            assert!(
                (fw - out.du0_domega).abs() <= 1e-8 * fw.abs(),
                "∂u0/∂ω: {fw} vs {}",
                out.du0_domega
            );
            let hz = 1e-9 / sv.ki;
            let fz = (law(omega, z + hz) - law(omega, z - hz)) / (2.0 * hz);
            assert!(
                (fz - out.du0_dz).abs() <= 1e-5 * sv.ki,
                "∂u0/∂z: {fz} vs {}",
                out.du0_dz
            );
        }
        // a law exactly at zero commands a centred spool, with or without compensation
        for comp in [true, false] {
            let sv = damped(comp);
            let out = sv.command_with_slope(&ServoState { integral: 0.0 }, 0.3, 0.0, &at(0.3, 0.0));
            assert_eq!((out.u0, out.u), (0.0, 0.0), "comp {comp}");
        }
    }

    /// Conditional integration: the integrator runs on the error, and stops when the valve
    /// is saturated in the error's direction or the integral's share sits at its clamp with
    /// the error pushing it further (but runs back off the clamp).
    #[test]
    fn the_integrator_stops_at_saturation_and_at_its_clamp_only() {
        let sv = damped(true);
        // (ω_cmd = w: the feed-forward moves the command off saturation independently)
        let run3 = |z: f64, e: f64, w: f64| {
            sv.command_with_slope(&ServoState { integral: z }, 0.3 + e, w, &at(0.3, w))
        };
        let run = |z: f64, e: f64| run3(z, e, 0.0);
        let small = 1e-5;
        let free = run(0.0, small);
        assert!(free.integrating && (free.dz - small).abs() < 1e-15 && free.u.abs() < 1.0);
        // at the clamp (ki·z = 1.2), the feed-forward holding the valve at half opening (a
        // positive error would push the integral further: it stops; a negative one pulls it
        // back: it integrates)
        let z = 1.2 / sv.ki;
        let w = -0.5 / sv.kff;
        let pushed = run3(z, 1e-7, w);
        assert!(pushed.u < 1.0, "{pushed:?}");
        assert!(!pushed.integrating && pushed.dz == 0.0, "{pushed:?}");
        assert_eq!(pushed.du0_dz, 0.0);
        let back = run3(z, -1e-4, w);
        assert!(
            back.integrating && (back.dz + 1e-4).abs() < 1e-15,
            "{back:?}"
        );
        let pushed = run3(-z, -1e-7, -w);
        assert!(pushed.u > -1.0 && !pushed.integrating, "{pushed:?}");
        let back = run3(-z, 1e-4, -w);
        assert!(back.integrating, "{back:?}");
        // saturated by a large error, the integral well inside its clamp
        let sat = run(0.0, 1.0);
        assert_eq!(sat.u, 1.0);
        assert!(!sat.integrating && sat.dz == 0.0);
        let sat_back = run(0.0, -1.0);
        assert_eq!(sat_back.u, -1.0);
        assert!(!sat_back.integrating);
    }

    /// The encoder rounds to the nearest count; 0 is an ideal sensor.
    #[test]
    fn the_encoder_rounds_to_the_nearest_count() {
        let r = 1e-4;
        let enc = servo_on(
            2,
            ServoParams {
                encoder_resolution: r,
                ..ServoParams::default()
            },
        );
        for (theta, counts) in [(2.6, 3.0), (-2.4, -2.0), (0.49, 0.0), (1234.51, 1235.0)] {
            assert!(
                (enc.measure(theta * r) - counts * r).abs() < 1e-15,
                "{theta}"
            );
        }
        let ideal = servo_on(2, ServoParams::default());
        assert_eq!(ideal.measure(0.123456789), 0.123456789);
    }

    /// The limits of the sensing and design parameters, at their boundaries.
    #[test]
    fn sensing_and_design_limits_hold_at_their_boundaries() {
        let ok = ServoParams::default();
        let with = |f: fn(&mut ServoParams, f64), x: f64| {
            let mut p = ok.clone();
            f(&mut p, x);
            p.validate(0.3e6)
        };
        let enc = |p: &mut ServoParams, x: f64| p.encoder_resolution = x;
        let belief = |p: &mut ServoParams, x: f64| p.deadband_belief = x;
        let supply = |p: &mut ServoParams, x: f64| p.design_supply = x;
        for (f, good, bad) in [
            (
                enc as fn(&mut ServoParams, f64),
                &[0.0, 0.01][..],
                &[0.0100001, f64::INFINITY][..],
            ),
            (belief, &[0.0, 3.0], &[3.0000001, -1e-9, f64::INFINITY]),
            (
                supply,
                &[0.0, 0.3e6 + 1.0],
                &[0.3e6, f64::INFINITY, f64::NAN],
            ),
        ] {
            for &x in good {
                assert_eq!(with(f, x), Ok(()), "{x}");
            }
            for &x in bad {
                assert!(with(f, x).is_err(), "{x}");
            }
        }
    }

    /// The steady states the model starts from: with the integral `integral_for(u)` at zero
    /// error and speed the PI servo outputs u; a P-only servo outputs u at the error
    /// `droop_for(u)`; each is 0 for the other kind of servo.
    #[test]
    fn steady_states_output_the_command_asked_for() {
        let pi = servo_on(2, ServoParams::default());
        let p_only = servo_on(
            2,
            ServoParams {
                integral_time: 0.0,
                ..ServoParams::default()
            },
        );
        let rest = at(0.3, 0.0);
        for u in [0.02, -0.3, 0.6, 0.0151, -0.9] {
            let z = pi.integral_for(u);
            let out = pi.command_with_slope(&ServoState { integral: z }, 0.3, 0.0, &rest);
            assert!((out.u - u).abs() < 1e-12, "PI: {} vs {u}", out.u);
            assert_eq!(pi.droop_for(u), 0.0);
            let e = p_only.droop_for(u);
            assert!(e != 0.0);
            let out =
                p_only.command_with_slope(&ServoState::default(), 0.3 + e, 0.0, &at(0.3, 0.0));
            assert!((out.u - u).abs() < 1e-12, "P: {} vs {u}", out.u);
            assert_eq!(p_only.integral_for(u), 0.0);
        }
        let no_gain = servo_on(
            2,
            ServoParams {
                velocity_gain: 0.0,
                integral_time: 0.0,
                ..ServoParams::default()
            },
        );
        assert_eq!(
            no_gain.droop_for(0.5),
            0.0,
            "no finite error makes a zero gain open"
        );
    }
}
