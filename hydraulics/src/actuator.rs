//! One valve-controlled hydraulic rotary actuator: spool, load pressure, motor + reducer.
//!
//! | symbol | field | unit |
//! |---|---|---|
//! | τ_v | `spool_time_constant` | s |
//! | db | `deadband` | 1 (fraction of full command) |
//! | Q_N, Δp_N | `rated_flow`, `rated_pressure_drop` | m³/s, Pa |
//! | p_t | `tank_pressure` | Pa |
//! | V_t, β, C_tm | `volume`, `bulk_modulus`, `leakage` | m³, Pa, m³/(s·Pa) |
//! | D_m, J_m, b_m | `displacement`, `motor_inertia`, `motor_viscous` | m³/rad, kg·m², N·m·s/rad |
//! | N, η | `ratio`, `efficiency` | 1 |
//!
//! Equations (states x_v, p_L, ω, θ; θ and ω link-referred, θ_m = N·θ):
//!
//! ```text
//! τ_v·ẋ_v        = db(sat(u)) − x_v
//! Q_L            = Q_N·x_v·rsqrt((p_s − p_t − sgn(x_v)·p_L)/Δp_N)
//! (V_t/4β)·ṗ_L   = Q_L − D_m·N·ω − C_tm·p_L
//! J_m·N·ω̇        = η·D_m·p_L − b_m·N·ω − τ_load/N
//! θ̇              = ω
//! ```
//! with τ_load the torque the compliant joint applies at the reducer output. At rest
//! the actuator holds τ_load = N·η·D_m·p_L.
use crate::valve::{deadband, deadband_slope, orifice_flow, orifice_flow_partials};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One joint's valve, motor and reducer. As an FMU parameter block (value references are
/// offsets from the block's base; all fixed parameters):
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, fmu_src::Parameters)]
pub struct ActuatorParams {
    /// Spool time constant
    #[fmu(vr = 0, name = "tau_v", unit = "s", display = "ms", min = 1e-6)]
    pub spool_time_constant: f64,
    /// Valve deadband, half width as a fraction of full command
    #[fmu(vr = 1, unit = "1", display = "%", min = 0.0)]
    pub deadband: f64,
    /// Rated valve flow at the rated pressure drop
    #[fmu(vr = 2, name = "Q_N", unit = "m3/s", display = "L/min", min = 1e-9)]
    pub rated_flow: f64,
    /// Rated valve pressure drop
    #[fmu(vr = 3, name = "dp_N", unit = "Pa", display = "MPa", min = 1.0)]
    pub rated_pressure_drop: f64,
    /// Tank pressure
    #[fmu(vr = 12, name = "p_tank", unit = "Pa", display = "MPa", min = 0.0)]
    pub tank_pressure: f64,
    /// Trapped oil volume
    #[fmu(vr = 4, name = "V_t", unit = "m3", display = "L", min = 1e-9)]
    pub volume: f64,
    /// Oil bulk modulus
    #[fmu(vr = 5, name = "beta", unit = "Pa", display = "MPa", min = 1.0)]
    pub bulk_modulus: f64,
    /// Motor leakage coefficient
    #[fmu(vr = 6, name = "C_tm", unit = "m3/(s.Pa)", min = 0.0)]
    pub leakage: f64,
    /// Motor displacement
    #[fmu(
        vr = 7,
        name = "D_m",
        unit = "m3/rad",
        display = "cm3/rev",
        min = 1e-12
    )]
    pub displacement: f64,
    /// Motor inertia
    #[fmu(vr = 8, name = "J_m", unit = "kg.m2", min = 1e-9)]
    pub motor_inertia: f64,
    /// Motor viscous friction
    #[fmu(vr = 9, name = "b_m", unit = "N.m.s/rad", min = 0.0)]
    pub motor_viscous: f64,
    /// Reducer ratio
    #[fmu(vr = 10, name = "N", min = 1e-3)]
    pub ratio: f64,
    /// Reducer efficiency
    #[fmu(vr = 11, name = "eta", unit = "1", display = "%", min = 1e-3)]
    pub efficiency: f64,
    /// Pressure scale δ of the regularised square root (Pa).
    #[fmu(skip)]
    pub regularization: f64,
}

/// A parameter that cannot be right, named.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    pub name: String,
    pub value: f64,
    pub why: &'static str,
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} = {}: {}", self.name, self.value, self.why)
    }
}

impl std::error::Error for ParamError {}

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ActuatorState {
    /// Spool position, normalised to [−1, 1].
    pub spool: f64,
    /// Load pressure p_A − p_B (Pa).
    pub p_load: f64,
    /// Motor-side angular velocity, link-referred (rad/s).
    pub omega: f64,
    /// Motor-side angle, link-referred (rad).
    pub theta: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorInput {
    /// Valve command, nominally [−1, 1].
    pub command: f64,
    /// Supply pressure (Pa).
    pub p_supply: f64,
    /// Torque of the joint spring on the reducer output (N·m).
    pub tau_load: f64,
}

/// Time derivatives of the four states, in [`ActuatorState`] order.
pub type Derivative = [f64; 4];

/// ∂(derivative)/∂(state) plus the columns for the command and the load torque.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Jacobian {
    pub d_state: [[f64; 4]; 4],
    pub d_command: [f64; 4],
    pub d_tau_load: [f64; 4],
}

/// An actuator: validated parameters with derived constants.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Actuator {
    pub params: ActuatorParams,
}

impl ActuatorParams {
    pub fn validate(&self) -> Result<(), ParamError> {
        let positive = [
            (
                "spool_time_constant",
                self.spool_time_constant,
                "the spool time constant must be positive",
            ),
            ("rated_flow", self.rated_flow, "must be positive"),
            (
                "rated_pressure_drop",
                self.rated_pressure_drop,
                "must be positive",
            ),
            ("volume", self.volume, "the trapped volume must be positive"),
            (
                "bulk_modulus",
                self.bulk_modulus,
                "the bulk modulus must be positive",
            ),
            ("displacement", self.displacement, "must be positive"),
            ("motor_inertia", self.motor_inertia, "must be positive"),
            ("ratio", self.ratio, "the reducer ratio must be positive"),
            ("regularization", self.regularization, "must be positive"),
        ];
        for (name, value, why) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ParamError {
                    name: name.into(),
                    value,
                    why,
                });
            }
        }
        let nonneg = [
            ("leakage", self.leakage),
            ("motor_viscous", self.motor_viscous),
            ("tank_pressure", self.tank_pressure),
        ];
        for (name, value) in nonneg {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ParamError {
                    name: name.into(),
                    value,
                    why: "must be ≥ 0 and finite",
                });
            }
        }
        if !(self.deadband.is_finite() && (0.0..0.5).contains(&self.deadband)) {
            return Err(ParamError {
                name: "deadband".into(),
                value: self.deadband,
                why: "must be in [0, 0.5)",
            });
        }
        if !(self.efficiency.is_finite() && self.efficiency > 0.0 && self.efficiency <= 1.0) {
            return Err(ParamError {
                name: "efficiency".into(),
                value: self.efficiency,
                why: "must be in (0, 1]",
            });
        }
        Ok(())
    }
}

impl Actuator {
    pub fn new(params: ActuatorParams) -> Result<Actuator, ParamError> {
        params.validate()?;
        Ok(Actuator { params })
    }

    /// The supply must exceed the tank pressure.
    pub fn check_supply(&self, p_supply: f64) -> Result<(), ParamError> {
        if !(p_supply.is_finite() && p_supply > self.params.tank_pressure) {
            return Err(ParamError {
                name: "p_supply".into(),
                value: p_supply,
                why: "the supply pressure must exceed the tank pressure",
            });
        }
        Ok(())
    }

    /// Valve load flow (m³/s).
    pub fn load_flow(&self, s: &ActuatorState, p_supply: f64) -> f64 {
        let p = &self.params;
        orifice_flow(
            s.spool,
            s.p_load,
            p_supply,
            p.tank_pressure,
            p.rated_flow,
            p.rated_pressure_drop,
            p.regularization,
        )
    }

    /// Flow drawn from the supply (m³/s): the flow through the metering land P→A or
    /// P→B, equal in magnitude to the load flow of a symmetric critical-centre valve.
    pub fn supply_flow(&self, s: &ActuatorState, p_supply: f64) -> f64 {
        self.load_flow(s, p_supply).abs()
    }

    /// Torque the actuator delivers at the reducer output at rest (N·m).
    pub fn joint_torque(&self, p_load: f64) -> f64 {
        let p = &self.params;
        p.ratio * p.efficiency * p.displacement * p_load
    }

    /// Load pressure that holds `tau` at the joint (Pa).
    pub fn holding_pressure(&self, tau: f64) -> f64 {
        let p = &self.params;
        tau / (p.ratio * p.efficiency * p.displacement)
    }

    /// Oil stiffness seen at the joint, 4β(N·D_m)²/V_t (N·m/rad).
    pub fn hydraulic_stiffness(&self) -> f64 {
        let p = &self.params;
        4.0 * p.bulk_modulus * (p.ratio * p.displacement).powi(2) / p.volume
    }

    /// Hydraulic natural frequency sqrt(4βD_m²/(V_t·J)) for a motor-side inertia J (rad/s).
    pub fn natural_frequency(&self, motor_side_inertia: f64) -> f64 {
        let p = &self.params;
        (4.0 * p.bulk_modulus * p.displacement * p.displacement / (p.volume * motor_side_inertia))
            .sqrt()
    }

    /// The right-hand side.
    pub fn derivative(&self, s: &ActuatorState, i: &ActuatorInput) -> Derivative {
        let p = &self.params;
        let u = deadband(i.command, p.deadband);
        let q = self.load_flow(s, i.p_supply);
        let c = 4.0 * p.bulk_modulus / p.volume;
        let n = p.ratio;
        [
            (u - s.spool) / p.spool_time_constant,
            c * (q - p.displacement * n * s.omega - p.leakage * s.p_load),
            (p.efficiency * p.displacement * s.p_load
                - p.motor_viscous * n * s.omega
                - i.tau_load / n)
                / (p.motor_inertia * n),
            s.omega,
        ]
    }

    /// The right-hand side and its analytic Jacobian.
    pub fn derivative_and_jacobian(
        &self,
        s: &ActuatorState,
        i: &ActuatorInput,
    ) -> (Derivative, Jacobian) {
        let p = &self.params;
        let u = deadband(i.command, p.deadband);
        let q = self.load_flow(s, i.p_supply);
        let (dq_dx, dq_dp, _) = orifice_flow_partials(
            s.spool,
            s.p_load,
            i.p_supply,
            p.tank_pressure,
            p.rated_flow,
            p.rated_pressure_drop,
            p.regularization,
        );
        let c = 4.0 * p.bulk_modulus / p.volume;
        let n = p.ratio;
        let jm = p.motor_inertia * n;
        let d = [
            (u - s.spool) / p.spool_time_constant,
            c * (q - p.displacement * n * s.omega - p.leakage * s.p_load),
            (p.efficiency * p.displacement * s.p_load
                - p.motor_viscous * n * s.omega
                - i.tau_load / n)
                / jm,
            s.omega,
        ];
        let j = Jacobian {
            d_state: [
                [-1.0 / p.spool_time_constant, 0.0, 0.0, 0.0],
                [
                    c * dq_dx,
                    c * (dq_dp - p.leakage),
                    -c * p.displacement * n,
                    0.0,
                ],
                [
                    0.0,
                    p.efficiency * p.displacement / jm,
                    -p.motor_viscous * n / jm,
                    0.0,
                ],
                [0.0, 0.0, 1.0, 0.0],
            ],
            d_command: [
                deadband_slope(i.command, p.deadband) / p.spool_time_constant,
                0.0,
                0.0,
                0.0,
            ],
            d_tau_load: [0.0, 0.0, -1.0 / (jm * n), 0.0],
        };
        (d, j)
    }
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)]
mod tests {
    use super::*;
    use crate::defaults;

    fn j2() -> Actuator {
        Actuator::new(defaults::joint(2)).unwrap()
    }

    #[test]
    fn command_column_matches_finite_differences_including_zero_command() {
        // the valve without a deadband (slope 1 at u = 0, where the deadband's own
        // slope used to read 0) and with one (0 inside the band, 1/(1 − db) outside)
        for db in [0.0, 0.015] {
            let mut p = defaults::joint(2);
            p.deadband = db;
            let a = Actuator::new(p).unwrap();
            let s = ActuatorState {
                spool: 0.01,
                p_load: 4e6,
                omega: 0.0,
                theta: 0.5,
            };
            for u in [0.0, 1e-3, -0.2, 0.5, 0.014, 0.016, -0.99] {
                let inp = |u: f64| ActuatorInput {
                    command: u,
                    p_supply: 21e6,
                    tau_load: 0.0,
                };
                let (_, jac) = a.derivative_and_jacobian(&s, &inp(u));
                let h = 1e-7;
                let fd = (a.derivative(&s, &inp(u + h))[0] - a.derivative(&s, &inp(u - h))[0])
                    / (2.0 * h);
                let an = jac.d_command[0];
                assert!(
                    (fd - an).abs() <= 1e-6 * fd.abs().max(1.0),
                    "db {db}, u {u}: FD {fd} vs {an}"
                );
                for r in 1..4 {
                    assert_eq!(jac.d_command[r], 0.0);
                }
            }
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let a = j2();
        let states = [
            ActuatorState {
                spool: 0.2,
                p_load: 5e6,
                omega: 0.05,
                theta: 0.6,
            },
            ActuatorState {
                spool: -0.6,
                p_load: -3e6,
                omega: -0.1,
                theta: 1.0,
            },
            ActuatorState {
                spool: 0.9,
                p_load: 20.6e6,
                omega: 0.0,
                theta: 0.0,
            },
        ];
        let inputs = [0.3, -0.5, 0.95];
        for (s, u) in states.iter().zip(inputs) {
            let inp = ActuatorInput {
                command: u,
                p_supply: 21e6,
                tau_load: 900.0,
            };
            let (_, jac) = a.derivative_and_jacobian(s, &inp);
            let scale = [1e-6, 1.0, 1e-6, 1e-6];
            for k in 0..4 {
                let mut sp = *s;
                let mut sm = *s;
                let h = scale[k];
                match k {
                    0 => {
                        sp.spool += h;
                        sm.spool -= h
                    }
                    1 => {
                        sp.p_load += h;
                        sm.p_load -= h
                    }
                    2 => {
                        sp.omega += h;
                        sm.omega -= h
                    }
                    _ => {
                        sp.theta += h;
                        sm.theta -= h
                    }
                }
                let (dp, dm) = (a.derivative(&sp, &inp), a.derivative(&sm, &inp));
                for r in 0..4 {
                    let fd = (dp[r] - dm[r]) / (2.0 * h);
                    let an = jac.d_state[r][k];
                    assert!(
                        (fd - an).abs() <= 1e-6 * an.abs().max(1e-6 * fd.abs().max(1.0)),
                        "∂f{r}/∂s{k}: {fd} vs {an}"
                    );
                }
            }
            let h = 1e-3;
            let (tp, tm) = (
                a.derivative(
                    s,
                    &ActuatorInput {
                        tau_load: inp.tau_load + h,
                        ..inp
                    },
                ),
                a.derivative(
                    s,
                    &ActuatorInput {
                        tau_load: inp.tau_load - h,
                        ..inp
                    },
                ),
            );
            assert!(((tp[2] - tm[2]) / (2.0 * h) - jac.d_tau_load[2]).abs() < 1e-9);
        }
    }

    #[test]
    fn linearised_hydraulic_frequency_matches_the_formula() {
        // Motor alone (no load spring): the (p_L, ω) pair oscillates at sqrt(4βD²/(V J))
        // for a lossless reducer. With η < 1 applied to the torque the oil spring acts
        // through η, and the frequency is sqrt(η) lower: checked below as well.
        let mut p = defaults::joint(2);
        p.efficiency = 1.0;
        let a = Actuator::new(p).unwrap();
        let want = a.natural_frequency(a.params.motor_inertia);
        let (wn, imag) = mode_of(&a);
        assert!((wn / want - 1.0).abs() < 0.02, "ω_n {wn} vs {want}");
        assert!((imag / want - 1.0).abs() < 0.02, "damped {imag} vs {want}");
        let a = j2();
        let (wn, _) = mode_of(&a);
        let want = a.natural_frequency(a.params.motor_inertia) * a.params.efficiency.sqrt();
        assert!((wn / want - 1.0).abs() < 0.02, "ω_n {wn} vs {want}");
    }

    fn mode_of(a: &Actuator) -> (f64, f64) {
        let s = ActuatorState {
            spool: 0.0,
            p_load: 0.0,
            omega: 0.0,
            theta: 0.0,
        };
        let (_, j) = a.derivative_and_jacobian(
            &s,
            &ActuatorInput {
                command: 0.0,
                p_supply: 21e6,
                tau_load: 0.0,
            },
        );
        // eigenvalues of the 2×2 block [[a, b], [c, d]] (link-referred ω; same frequency)
        let (aa, b, c, d) = (
            j.d_state[1][1],
            j.d_state[1][2],
            j.d_state[2][1],
            j.d_state[2][2],
        );
        let tr = aa + d;
        let det = aa * d - b * c;
        let imag = (det - tr * tr / 4.0).sqrt();
        (det.sqrt(), imag)
    }

    #[test]
    fn spool_step_response_has_the_configured_time_constant() {
        let a = j2();
        let tau = a.params.spool_time_constant;
        let db = a.params.deadband;
        let u = 0.5 * (1.0 - db) + db; // opens to 0.5 after the deadband
        let mut s = ActuatorState::default();
        let inp = ActuatorInput {
            command: u,
            p_supply: 21e6,
            tau_load: 0.0,
        };
        let h = tau / 1000.0;
        let (mut t, mut t63) = (0.0, None);
        while t < 5.0 * tau {
            // the spool equation alone (RK4 on its linear first-order dynamics)
            let f = |x: f64| a.derivative(&ActuatorState { spool: x, ..s }, &inp)[0];
            let x = s.spool;
            let k1 = f(x);
            let k2 = f(x + 0.5 * h * k1);
            let k3 = f(x + 0.5 * h * k2);
            let k4 = f(x + h * k3);
            s.spool = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += h;
            if t63.is_none() && s.spool >= 0.5 * (1.0 - (-1.0f64).exp()) {
                t63 = Some(t);
            }
        }
        let t63 = t63.expect("reaches 63 %");
        assert!(
            (t63 / tau - 1.0).abs() < 0.01,
            "63 % at {t63} s, τ_v = {tau} s"
        );
        assert!((s.spool - 0.5).abs() < 0.01);
    }

    #[test]
    fn bad_parameters_are_named() {
        let mut p = defaults::joint(2);
        p.volume = -1e-4;
        assert_eq!(Actuator::new(p).unwrap_err().name, "volume");
        let mut p = defaults::joint(2);
        p.bulk_modulus = 0.0;
        assert_eq!(Actuator::new(p).unwrap_err().name, "bulk_modulus");
        let mut p = defaults::joint(2);
        p.spool_time_constant = 0.0;
        assert_eq!(Actuator::new(p).unwrap_err().name, "spool_time_constant");
        let a = j2();
        let e = a.check_supply(0.2e6).unwrap_err();
        assert_eq!(e.name, "p_supply");
        assert!(e.to_string().contains("tank"));
    }

    #[test]
    fn holding_4000_newton_metres_needs_about_9_2_mpa() {
        let a = j2();
        let p = a.holding_pressure(4000.0);
        assert!((p / 1e6 - 9.2).abs() < 0.1, "{}", p / 1e6);
        assert!(p < 21e6 - 0.3e6);
    }
}
