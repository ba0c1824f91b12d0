//! One valve-controlled hydraulic rotary actuator: spool, two chamber pressures, motor and
//! reducer, with the valves that keep the chambers inside their physical range.
//!
//! | symbol | field | unit |
//! |---|---|---|
//! | τ_v | `spool_time_constant` | s |
//! | db | `deadband` | 1 (fraction of full command) |
//! | Q_N, Δp_N | `rated_flow`, `rated_pressure_drop` | m³/s, Pa (both lands together) |
//! | p_t | `tank_pressure` | Pa (absolute) |
//! | V_t, β, C_tm | `volume`, `bulk_modulus`, `leakage` | m³ (both chambers), Pa, m³/(s·Pa) |
//! | D_m, J_m, b_m | `displacement`, `motor_inertia`, `motor_viscous` | m³/rad, kg·m², N·m·s/rad |
//! | N, η | `ratio`, `efficiency` | 1 |
//! | p_r, Δp_r | `relief_pressure`, `relief_override` | Pa |
//! | Δp_m | `makeup_drop` | Pa |
//! | ω_s | `friction_velocity` | rad/s (link-referred) |
//! | F_c, F_s | `coulomb_torque`, `stiction_torque` | N·m (at the motor shaft) |
//! | ω_st | `stribeck_velocity` | rad/s (link-referred) |
//! | ω_d | `stick_velocity` | rad/s (link-referred) |
//! | f_s | `seal_friction` | 1 (per unit of pressure torque D_m·(p_A + p_B)) |
//! | x_u | `underlap` | 1 (fraction of full opening) |
//!
//! States x_v, p_A, p_B, ω, θ (θ and ω link-referred, θ_m = N·θ; pressures absolute).
//! The valve is a critical-centre 4-way valve of four matched lands, each passing
//! `q(x, Δp) = K·|x|·rsqrt(Δp)` with `K = Q_N·sqrt(2/Δp_N)` (so the pair passes Q_N at a
//! total drop Δp_N): for x ≥ 0 the lands P→A and B→T are open, for x < 0 P→B and A→T.
//! `rsqrt` is signed, so a land passes oil backwards when its drop reverses (a chamber
//! above the supply pushes oil back into it). The P port sees max(p_s, p_t): a failed supply
//! leaves the line at tank pressure ([`Actuator::supply_port`]).
//!
//! ```text
//! τ_v·ẋ_v          = db(sat(u)) − x_v
//! Q_A              = q_PA − q_AT           (net valve flow into A)
//! Q_B              = q_BT − q_PB           (net valve flow out of B)
//! (V_t/2β)·ṗ_A     = Q_A − D_m·N·ω − C_tm·p_L − Q_r + Q_mA
//! (V_t/2β)·ṗ_B     = −Q_B + D_m·N·ω + C_tm·p_L + Q_r + Q_mB,     p_L = p_A − p_B
//! Q_r              = G_r·(ramp(p_L − p_r) − ramp(−p_L − p_r)),   G_r = Q_N/Δp_r   (cross-port relief)
//! Q_mA             = G_m·ramp(p_t − p_A),                        G_m = Q_N/Δp_m   (make-up check valve)
//! J_m·N·ω̇          = D_m·p_L − τ_f − τ_c − b_m·N·ω − τ_load/N
//! τ_f              = (1 − η)·max(|D_m·p_L|, |τ_load/N|)·sw(ω)          (reducer mesh friction)
//! τ_c              = [F_c + (F_s − F_c)·exp(−(ω/ω_st)²) + f_s·D_m·(p_A + p_B)]·sw_d(ω)
//!                                                    (motor Coulomb, Stribeck and seal friction)
//! sw(ω)            = ω/sqrt(ω² + ω_s²),   sw_d: the same over ω_d (τ_c's regularisation)
//! θ̇                = ω
//! ```
//! With an underlap x_u the lands P→A and B→T open by max(x + x_u, 0) and P→B and A→T by
//! max(x_u − x, 0): at the null all four pass oil (the valve's null leakage, P→T through
//! both chambers) and the flow gain about the null doubles. x_u = 0 is the critical centre.
//! The dry friction is a mode ([`Friction`]): stuck (ω = 0 held while the drive is within
//! breakaway) or sliding either way with the full Stribeck level, switched at located events
//! (Karnopp's rule, [`Actuator::next_friction`]). [`Friction::Regularised`] is the smooth law
//! over ω_d ([`friction_torque`]) for integrations that cannot locate events: there a load τ
//! below breakaway creeps at ω_d·s/sqrt(1 − s²) with s = τ/F_s.
//! `ramp` is the C¹ ramp (0 below 0, x²/2ε up to ε = δ, x − ε/2 above). The mesh friction is
//! four-quadrant: when the motor drives the load (motoring) the larger torque is the
//! motor's and the load receives η·D_m·p_L; when the load drives the motor (lowering, or
//! pushed by a tool force) the larger torque is the load's and the motor receives
//! η·τ_load/N. The loss τ_f·N·ω is never negative whichever side drives. At rest the
//! friction vanishes (it is regularised over ω_s), so the actuator holds
//! τ_load = N·D_m·p_L. [`Actuator::power`] returns every power flow; their balance is exact.
//!
//! With p_A + p_B = p_s + p_t (the symmetric state a matched valve keeps) the load pressure
//! obeys the single-pressure model `(V_t/4β)·ṗ_L = Q_L − D_m·N·ω − C_tm·p_L` with
//! `Q_L = Q_N·x·rsqrt((p_s − p_t − sgn(x)·p_L)/Δp_N)`; the tests check this equivalence.
use crate::valve::{deadband, deadband_slope, ramp, regularized_sqrt, regularized_sqrt_slope};
use serde::{Deserialize, Serialize};
use std::fmt;

/// One joint's valve, motor and reducer. As an FMU parameter block (value references are
/// offsets from the block's base; all fixed parameters):
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, fmu_params::Parameters)]
pub struct ActuatorParams {
    /// Spool time constant
    #[fmu(vr = 0, name = "tau_v", unit = "s", display = "ms", min = 1e-6)]
    pub spool_time_constant: f64,
    /// Valve deadband, half width as a fraction of full command
    #[fmu(vr = 1, unit = "1", display = "%", min = 0.0)]
    pub deadband: f64,
    /// Rated valve flow at the rated pressure drop (both lands)
    #[fmu(vr = 2, name = "Q_N", unit = "m3/s", display = "L/min", min = 1e-9)]
    pub rated_flow: f64,
    /// Rated valve pressure drop (both lands)
    #[fmu(vr = 3, name = "dp_N", unit = "Pa", display = "MPa", min = 1.0)]
    pub rated_pressure_drop: f64,
    /// Tank pressure (absolute)
    #[fmu(vr = 12, name = "p_tank", unit = "Pa", display = "MPa", min = 0.0)]
    pub tank_pressure: f64,
    /// Trapped oil volume of both chambers and their lines
    #[fmu(vr = 4, name = "V_t", unit = "m3", display = "L", min = 1e-9)]
    pub volume: f64,
    /// Oil bulk modulus at 40 °C (the oil temperature moves it)
    #[fmu(vr = 5, name = "beta", unit = "Pa", display = "MPa", min = 1.0)]
    pub bulk_modulus: f64,
    /// Motor cross-port leakage coefficient at 40 °C (the oil temperature moves it)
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
    /// Motor viscous friction at 40 °C (the oil temperature moves it)
    #[fmu(vr = 9, name = "b_m", unit = "N.m.s/rad", min = 0.0)]
    pub motor_viscous: f64,
    /// Reducer ratio
    #[fmu(vr = 10, name = "N", min = 1e-3)]
    pub ratio: f64,
    /// Reducer efficiency (either direction of power flow)
    #[fmu(vr = 11, name = "eta", unit = "1", display = "%", min = 1e-3)]
    pub efficiency: f64,
    /// Cross-port relief valve setting (load pressure at which it cracks)
    #[fmu(vr = 13, name = "p_relief", unit = "Pa", display = "MPa", min = 1.0)]
    pub relief_pressure: f64,
    /// Pressure rise above the relief setting that passes the rated flow
    #[fmu(vr = 14, name = "dp_relief", unit = "Pa", display = "MPa", min = 1.0)]
    pub relief_override: f64,
    /// Chamber pressure below tank at which a make-up check valve passes the rated flow
    #[fmu(vr = 15, name = "dp_makeup", unit = "Pa", display = "MPa", min = 1.0)]
    pub makeup_drop: f64,
    /// Velocity over which the reducer's mesh friction is regularised (link-referred)
    #[fmu(
        vr = 16,
        name = "omega_s",
        unit = "rad/s",
        display = "deg/s",
        min = 1e-9
    )]
    pub friction_velocity: f64,
    /// Coulomb friction of the motor at its shaft (0: none; negative: the value of `preset`)
    #[fmu(vr = 50, name = "tau_coulomb", unit = "N.m", min = -1.0)]
    pub coulomb_torque: f64,
    /// Breakaway (static) friction of the motor at its shaft, at least the Coulomb friction (negative: the value of `preset`)
    #[fmu(vr = 51, name = "tau_stiction", unit = "N.m", min = -1.0)]
    pub stiction_torque: f64,
    /// Stribeck velocity: the breakaway friction decays to the Coulomb level over it (link-referred)
    #[fmu(
        vr = 52,
        name = "omega_stribeck",
        unit = "rad/s",
        display = "deg/s",
        min = 1e-9
    )]
    pub stribeck_velocity: f64,
    /// Velocity over which the dry friction of the motor and of the joint is regularised where it is not a stick/slip mode (an integration that cannot locate events; link-referred): a load just below breakaway creeps at about this rate there
    #[fmu(
        vr = 55,
        name = "omega_stick",
        unit = "rad/s",
        display = "deg/s",
        min = 1e-9
    )]
    pub stick_velocity: f64,
    /// Seal friction: the motor's friction torque per unit of pressure torque D_m·(p_A + p_B) (negative: the value of `preset`)
    #[fmu(vr = 53, unit = "1", display = "%", min = -1.0, max = 0.5)]
    pub seal_friction: f64,
    /// Spool underlap: every land is open by this much at the null (fraction of full opening; 0: critical centre; negative: the value of `preset`)
    #[fmu(vr = 54, unit = "1", display = "%", min = -1.0, max = 0.2)]
    pub underlap: f64,
    /// Pressure scale δ of the regularised square root and of the valves' ramps (Pa).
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
    /// Chamber A pressure, absolute (Pa).
    pub p_a: f64,
    /// Chamber B pressure, absolute (Pa).
    pub p_b: f64,
    /// Motor-side angular velocity, link-referred (rad/s).
    pub omega: f64,
    /// Motor-side angle, link-referred (rad).
    pub theta: f64,
}

impl ActuatorState {
    /// Chambers at load pressure `p_load` about the mean (p_s + p_t)/2 that a matched valve
    /// keeps; everything else zero.
    pub fn with_load(p_load: f64, p_supply: f64, p_tank: f64) -> ActuatorState {
        let mean = 0.5 * (p_supply + p_tank);
        ActuatorState {
            p_a: mean + 0.5 * p_load,
            p_b: mean - 0.5 * p_load,
            ..Default::default()
        }
    }

    /// Load pressure p_A − p_B (Pa).
    pub fn p_load(&self) -> f64 {
        self.p_a - self.p_b
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActuatorInput {
    /// Valve command, nominally [−1, 1].
    pub command: f64,
    /// Supply pressure, absolute (Pa).
    pub p_supply: f64,
    /// Torque of the joint spring on the reducer output (N·m).
    pub tau_load: f64,
    /// The mode of the motor's dry friction.
    pub friction: Friction,
}

/// The motor's dry friction (Coulomb, breakaway and seal) as a mode, after Karnopp
/// ("Computer simulation of stick-slip friction in mechanical dynamic systems", ASME J.
/// Dyn. Syst. Meas. Control 107, 1985) written as a hybrid automaton: while the motor
/// slides, the friction opposes the direction of the mode with the full Stribeck curve
/// (no regularisation); while it sticks, the motor stands still (ω = 0, ω̇ = 0, θ̇ = 0: a
/// constraint, not a slow creep) whatever the drive torque τ_d = D_m·p_L − τ_load/N, until
/// |τ_d| reaches the breakaway level F_s + f_s·D_m·(p_A + p_B). The instants where a mode
/// ends are zeros of [`Actuator::switching`], to be located by the integration; the next
/// mode is [`Actuator::next_friction`]. [`Friction::Regularised`] is the smooth law over
/// ω_d, for integrations that cannot locate events (and the only law of a motor without
/// dry friction, where every mode is the same).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub enum Friction {
    /// `[F_c + (F_s − F_c)·exp(−(ω/ω_st)²) + f_s·D_m·(p_A + p_B)]·ω/sqrt(ω² + ω_d²)`.
    #[default]
    Regularised,
    /// Stuck: the motor stands still.
    Stick,
    /// Sliding forward (ω ≥ 0): the friction is the Stribeck level, against.
    Forward,
    /// Sliding backward (ω ≤ 0).
    Backward,
}

impl Friction {
    /// The direction of sliding: +1, −1, 0 (stuck or regularised).
    pub fn direction(self) -> f64 {
        match self {
            Friction::Forward => 1.0,
            Friction::Backward => -1.0,
            Friction::Stick | Friction::Regularised => 0.0,
        }
    }

    /// As an integer for an FMU variable: 0 regularised, 1 stuck, 2 forward, 3 backward.
    pub fn code(self) -> i32 {
        match self {
            Friction::Regularised => 0,
            Friction::Stick => 1,
            Friction::Forward => 2,
            Friction::Backward => 3,
        }
    }

    /// The mode of [`Friction::code`].
    pub fn from_code(c: i32) -> Option<Friction> {
        Some(match c {
            0 => Friction::Regularised,
            1 => Friction::Stick,
            2 => Friction::Forward,
            3 => Friction::Backward,
            _ => return None,
        })
    }
}

/// Number of actuator states.
pub const NS: usize = 5;

/// Time derivatives of the states, in [`ActuatorState`] order.
pub type Derivative = [f64; NS];

/// ∂(derivative)/∂(state) plus the columns for the command and the load torque.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Jacobian {
    pub d_state: [[f64; NS]; NS],
    pub d_command: [f64; NS],
    pub d_tau_load: [f64; NS],
}

/// The flows of one actuator (m³/s), each signed in its named direction.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Flows {
    /// Through the open supply land P→A or P→B (negative: pushed back into the supply).
    pub supply: f64,
    /// Into the tank: the open return land A→T or B→T, less what the make-up valves draw.
    pub tank: f64,
    /// Net valve flow into chamber A.
    pub into_a: f64,
    /// Net valve flow out of chamber B.
    pub out_of_b: f64,
    /// Load flow (into_a + out_of_b)/2.
    pub load: f64,
    /// Through the cross-port relief valves, A→B (negative: B→A).
    pub relief: f64,
    /// Through the make-up check valves from the tank into A and into B.
    pub makeup: [f64; 2],
    /// Cross-port leakage A→B.
    pub leakage: f64,
    /// Power dissipated in the four lands (W, never negative).
    pub throttling: f64,
}

/// Power flows of one actuator (W). `supply` = every other term, exactly:
/// losses (never negative), the power to the load and the rates of stored energy.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Power {
    /// Hydraulic power drawn, p_s·Q_supply − p_t·Q_tank.
    pub supply: f64,
    /// Dissipated across the valve lands.
    pub throttling: f64,
    /// Dissipated by cross-port leakage, C_tm·p_L².
    pub leakage: f64,
    /// Dissipated in the relief valves.
    pub relief: f64,
    /// Dissipated in the make-up check valves.
    pub makeup: f64,
    /// Dissipated by the reducer's mesh friction, τ_f·N·ω.
    pub mesh_friction: f64,
    /// Dissipated by the motor's viscous friction, b_m·(N·ω)².
    pub viscous: f64,
    /// Dissipated by the motor's Coulomb, Stribeck and seal friction, τ_c·N·ω.
    pub friction: f64,
    /// Delivered to the joint spring, τ_load·ω.
    pub to_load: f64,
    /// d/dt of the oil's compression energy, (V_t/2)(p_A² + p_B²)/(2β).
    pub oil_rate: f64,
    /// d/dt of the motor's kinetic energy, J_m·(N·ω)²/2.
    pub kinetic_rate: f64,
}

impl Power {
    /// Every dissipated term summed.
    pub fn losses(&self) -> f64 {
        self.throttling
            + self.leakage
            + self.relief
            + self.makeup
            + self.mesh_friction
            + self.viscous
            + self.friction
    }
}

/// An actuator: validated parameters with derived constants.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Actuator {
    pub params: ActuatorParams,
}

/// Dry friction with a Stribeck peak, regularised: the torque opposing a velocity `v`,
/// `[F_c + (F_s − F_c)·exp(−(v/v_st)²)]·v/sqrt(v² + v_s²)`, and its slope in v. `F_c` is the
/// Coulomb level, `F_s` the breakaway level (≥ F_c), `v_st` the Stribeck velocity and `v_s`
/// the regularisation velocity: below v_s the friction acts like a steep viscous damper
/// instead of sticking, which keeps the right-hand side Lipschitz for the error-controlled
/// integrator. Its power F·v is never negative.
pub fn friction_torque(v: f64, coulomb: f64, breakaway: f64, v_st: f64, v_s: f64) -> (f64, f64) {
    let (level, dlevel) = stribeck_level(v, coulomb, breakaway, v_st);
    let root = (v * v + v_s * v_s).sqrt();
    let sw = v / root;
    let dsw = v_s * v_s / (root * root * root);
    (level * sw, dlevel * sw + level * dsw)
}

/// The Stribeck curve `F_c + (F_s − F_c)·exp(−(v/v_st)²)` at velocity `v` and its slope in v:
/// the breakaway level at rest, decaying to the Coulomb level.
pub fn stribeck_level(v: f64, coulomb: f64, breakaway: f64, v_st: f64) -> (f64, f64) {
    let decay = libm::exp(-(v / v_st).powi(2));
    (
        coulomb + (breakaway - coulomb) * decay,
        -(breakaway - coulomb) * decay * 2.0 * v / (v_st * v_st),
    )
}

/// max(x, 0) and its slope (at x = 0 exactly either one-sided slope is right).
fn positive_part(x: f64) -> (f64, f64) {
    if x > 0.0 {
        (x, 1.0)
    } else {
        (0.0, 0.0)
    }
}

/// Everything the right-hand side, its Jacobian and the power books share.
struct Terms {
    u: f64,
    /// Land flows (m³/s) and their partials.
    q_pa: f64,
    q_bt: f64,
    q_pb: f64,
    q_at: f64,
    into_a: f64,
    out_of_b: f64,
    /// ∂into_a/∂(x, p_A), ∂out_of_b/∂(x, p_B)
    da: (f64, f64),
    db: (f64, f64),
    relief: f64,
    d_relief: f64,
    makeup: [f64; 2],
    d_makeup: [f64; 2],
    /// Mesh friction torque at the motor (N·m) and its partials.
    tau_f: f64,
    dtf_dw: f64,
    dtf_dpl: f64,
    dtf_dtau: f64,
    /// Motor friction (Coulomb, Stribeck, seal) at the motor (N·m) and its partials.
    tau_c: f64,
    dtc_dw: f64,
    /// ∂τ_c/∂p_A = ∂τ_c/∂p_B.
    dtc_dp: f64,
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
            (
                "relief_pressure",
                self.relief_pressure,
                "the relief setting must be positive",
            ),
            ("relief_override", self.relief_override, "must be positive"),
            ("makeup_drop", self.makeup_drop, "must be positive"),
            (
                "friction_velocity",
                self.friction_velocity,
                "must be positive",
            ),
            (
                "stribeck_velocity",
                self.stribeck_velocity,
                "must be positive",
            ),
            ("stick_velocity", self.stick_velocity, "must be positive"),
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
            ("coulomb_torque", self.coulomb_torque),
            ("stiction_torque", self.stiction_torque),
            ("seal_friction", self.seal_friction),
            ("underlap", self.underlap),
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
        if self.stiction_torque < self.coulomb_torque {
            return Err(ParamError {
                name: "stiction_torque".into(),
                value: self.stiction_torque,
                why: "the breakaway friction must be at least the Coulomb friction",
            });
        }
        if self.underlap > 0.2 {
            return Err(ParamError {
                name: "underlap".into(),
                value: self.underlap,
                why: "must be at most 0.2 (20 % of full opening)",
            });
        }
        if self.seal_friction > 0.5 {
            return Err(ParamError {
                name: "seal_friction".into(),
                value: self.seal_friction,
                why: "must be at most 0.5 (half the pressure torque)",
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

    /// The supply pressure must be a pressure: finite and ≥ 0 (absolute). Any such
    /// supply can be simulated; below the tank pressure the supply land passes oil
    /// backwards and the arm sinks onto its end stops.
    pub fn check_supply(&self, p_supply: f64) -> Result<(), ParamError> {
        if !(p_supply.is_finite() && p_supply >= 0.0) {
            return Err(ParamError {
                name: "p_supply".into(),
                value: p_supply,
                why: "the supply pressure (absolute) must be finite and ≥ 0",
            });
        }
        Ok(())
    }

    /// The pressure at the valve's P port for a supply of `p_supply`: never below the tank
    /// pressure. A power unit whose pump has stopped leaves its line at tank pressure (the
    /// pump's case drain and the unit's check valves connect it to the tank); a port below
    /// the tank would let the tank's pressure drive the motors.
    pub fn supply_port(&self, p_supply: f64) -> f64 {
        p_supply.max(self.params.tank_pressure)
    }

    /// Land coefficient K = Q_N·sqrt(2/Δp_N) (m³/(s·Pa^½)).
    fn land_gain(&self) -> f64 {
        self.params.rated_flow * (2.0 / self.params.rated_pressure_drop).sqrt()
    }

    fn terms(&self, s: &ActuatorState, i: &ActuatorInput) -> Terms {
        let p = &self.params;
        let u = deadband(i.command, p.deadband);
        let k = self.land_gain();
        let dl = 0.5 * p.regularization;
        let x = s.spool;
        let (ps, pt) = (self.supply_port(i.p_supply), p.tank_pressure);
        let land = |dp: f64| (regularized_sqrt(dp, dl), regularized_sqrt_slope(dp, dl));
        // the openings of the lands P→A, B→T (o1) and P→B, A→T (o2); an underlap x_u opens
        // all four at the null
        let xu = p.underlap;
        let (o1, o2) = ((x + xu).max(0.0), (xu - x).max(0.0));
        // their slopes in x (the critical centre's x = 0 belongs to the P→A side)
        let (g1, g2) = (
            if x + xu >= 0.0 { 1.0 } else { 0.0 },
            if xu - x > 0.0 { -1.0 } else { 0.0 },
        );
        // a shut land (o = 0, and g = 0 unless a small move opens it) contributes nothing
        let (r_pa, s_pa) = land(ps - s.p_a);
        let (r_bt, s_bt) = land(s.p_b - pt);
        let (r_pb, s_pb) = land(ps - s.p_b);
        let (r_at, s_at) = land(s.p_a - pt);
        let q_pa = k * o1 * r_pa;
        let q_bt = k * o1 * r_bt;
        let q_pb = k * o2 * r_pb;
        let q_at = k * o2 * r_at;
        let into_a = q_pa - q_at;
        let out_of_b = q_bt - q_pb;
        let da = (k * (g1 * r_pa - g2 * r_at), -k * (o1 * s_pa + o2 * s_at));
        let db = (k * (g1 * r_bt - g2 * r_pb), k * (o1 * s_bt + o2 * s_pb));
        let eps = p.regularization;
        let pl = s.p_load();
        let g_r = p.rated_flow / p.relief_override;
        let (r1, s1) = ramp(pl - p.relief_pressure, eps).value_and_slope();
        let (r2, s2) = ramp(-pl - p.relief_pressure, eps).value_and_slope();
        let g_m = p.rated_flow / p.makeup_drop;
        let (ma, sma) = ramp(pt - s.p_a, eps).value_and_slope();
        let (mb, smb) = ramp(pt - s.p_b, eps).value_and_slope();
        // mesh friction: (1 − η)·max(|D·p_L|, |τ_load/N|)·sw(ω)
        let tm = p.displacement * pl;
        let to = i.tau_load / p.ratio;
        let ws = p.friction_velocity;
        let root = (s.omega * s.omega + ws * ws).sqrt();
        let sw = s.omega / root;
        let dsw = ws * ws / (root * root * root);
        let loss = 1.0 - p.efficiency;
        let (big, dbig_dpl, dbig_dtau) = if tm.abs() >= to.abs() {
            (tm.abs(), p.displacement.copysign(tm), 0.0)
        } else {
            (to.abs(), 0.0, to.signum() / p.ratio)
        };
        // motor friction: [τ_c + (τ_st − τ_c)·exp(−(ω/ω_st)²) + f_s·D·(p_A + p_B)]·sw_d(ω)
        let wd = p.stick_velocity;
        // the seals feel the chambers' pressure sum, never a negative one (with no seal
        // friction f = 0: nothing either way)
        let f = p.seal_friction * p.displacement;
        let (sum, dsum) = positive_part(s.p_a + s.p_b);
        let (seal, dseal) = (f * sum, f * dsum);
        let (dry, ddry, sw_d, dsw_d) = match i.friction {
            Friction::Regularised => {
                let (dry, ddry) = friction_torque(
                    s.omega,
                    p.coulomb_torque,
                    p.stiction_torque,
                    p.stribeck_velocity,
                    wd,
                );
                let root_d = (s.omega * s.omega + wd * wd).sqrt();
                (
                    dry,
                    ddry,
                    s.omega / root_d,
                    wd * wd / (root_d * root_d * root_d),
                )
            }
            mode => {
                // sliding: the Stribeck level against the mode's direction; stuck: the
                // motor's equation is replaced by ω̇ = 0 (the friction is the reaction)
                let dir = mode.direction();
                let (level, dlevel) = stribeck_level(
                    s.omega,
                    p.coulomb_torque,
                    p.stiction_torque,
                    p.stribeck_velocity,
                );
                (dir * level, dir * dlevel, dir, 0.0)
            }
        };
        Terms {
            u,
            q_pa,
            q_bt,
            q_pb,
            q_at,
            into_a,
            out_of_b,
            da,
            db,
            relief: g_r * (r1 - r2),
            d_relief: g_r * (s1 + s2),
            makeup: [g_m * ma, g_m * mb],
            d_makeup: [-g_m * sma, -g_m * smb],
            tau_f: loss * big * sw,
            dtf_dw: loss * big * dsw,
            dtf_dpl: loss * dbig_dpl * sw,
            dtf_dtau: loss * dbig_dtau * sw,
            tau_c: dry + seal * sw_d,
            dtc_dw: ddry + seal * dsw_d,
            dtc_dp: dseal * sw_d,
        }
    }

    fn derivative_from(&self, s: &ActuatorState, i: &ActuatorInput, t: &Terms) -> Derivative {
        let p = &self.params;
        let c = 2.0 * p.bulk_modulus / p.volume;
        let n = p.ratio;
        let pl = s.p_load();
        let motor = p.displacement * n * s.omega;
        let leak = p.leakage * pl;
        if i.friction == Friction::Stick {
            // held by its friction: the motor neither turns nor accelerates
            return [
                (t.u - s.spool) / p.spool_time_constant,
                c * (t.into_a - motor - leak - t.relief + t.makeup[0]),
                c * (-t.out_of_b + motor + leak + t.relief + t.makeup[1]),
                0.0,
                0.0,
            ];
        }
        [
            (t.u - s.spool) / p.spool_time_constant,
            c * (t.into_a - motor - leak - t.relief + t.makeup[0]),
            c * (-t.out_of_b + motor + leak + t.relief + t.makeup[1]),
            (p.displacement * pl
                - t.tau_f
                - t.tau_c
                - p.motor_viscous * n * s.omega
                - i.tau_load / n)
                / (p.motor_inertia * n),
            s.omega,
        ]
    }

    /// The flows in state `s` with valve command `command` (the command only sets the
    /// spool's target; the flows depend on the spool itself).
    pub fn flows(&self, s: &ActuatorState, i: &ActuatorInput) -> Flows {
        self.flows_from(s, i, &self.terms(s, i))
    }

    fn flows_from(&self, s: &ActuatorState, i: &ActuatorInput, t: &Terms) -> Flows {
        let p = &self.params;
        let (ps, pt) = (self.supply_port(i.p_supply), p.tank_pressure);
        Flows {
            supply: t.q_pa + t.q_pb,
            tank: t.q_at + t.q_bt - t.makeup[0] - t.makeup[1],
            into_a: t.into_a,
            out_of_b: t.out_of_b,
            load: 0.5 * (t.into_a + t.out_of_b),
            relief: t.relief,
            makeup: t.makeup,
            leakage: p.leakage * s.p_load(),
            throttling: t.q_pa * (ps - s.p_a)
                + t.q_bt * (s.p_b - pt)
                + t.q_pb * (ps - s.p_b)
                + t.q_at * (s.p_a - pt),
        }
    }

    /// Load flow (m³/s): the mean of the valve's flow into A and out of B.
    pub fn load_flow(&self, s: &ActuatorState, p_supply: f64) -> f64 {
        self.flows(
            s,
            &ActuatorInput {
                command: 0.0,
                p_supply,
                tau_load: 0.0,
                friction: Friction::Regularised,
            },
        )
        .load
    }

    /// Every power flow of the actuator in state `s` (W).
    pub fn power(&self, s: &ActuatorState, i: &ActuatorInput) -> Power {
        self.derivative_and_power(s, i).1
    }

    /// The right-hand side and every power flow, from one evaluation of the valve terms.
    pub fn derivative_and_power(
        &self,
        s: &ActuatorState,
        i: &ActuatorInput,
    ) -> (Derivative, Power) {
        let t = self.terms(s, i);
        let d = self.derivative_from(s, i, &t);
        (d, self.power_from(s, i, &t, &d))
    }

    fn power_from(&self, s: &ActuatorState, i: &ActuatorInput, t: &Terms, d: &Derivative) -> Power {
        let f = self.flows_from(s, i, t);
        let p = &self.params;
        let n = p.ratio;
        let pt = p.tank_pressure;
        let pl = s.p_load();
        let wm = n * s.omega;
        Power {
            supply: self.supply_port(i.p_supply) * f.supply - pt * f.tank,
            throttling: f.throttling,
            leakage: f.leakage * pl,
            relief: f.relief * pl,
            makeup: f.makeup[0] * (pt - s.p_a) + f.makeup[1] * (pt - s.p_b),
            mesh_friction: t.tau_f * wm,
            viscous: p.motor_viscous * wm * wm,
            friction: t.tau_c * wm,
            to_load: i.tau_load * s.omega,
            oil_rate: 0.5 * p.volume / p.bulk_modulus * (s.p_a * d[1] + s.p_b * d[2]),
            kinetic_rate: p.motor_inertia * wm * n * d[3],
        }
    }

    /// Oil compression energy of both chambers, (V_t/2)(p_A² + p_B²)/(2β) (J).
    pub fn oil_energy(&self, s: &ActuatorState) -> f64 {
        let p = &self.params;
        0.25 * p.volume / p.bulk_modulus * (s.p_a * s.p_a + s.p_b * s.p_b)
    }

    /// Kinetic energy of the motor, J_m·(N·ω)²/2 (J).
    pub fn kinetic_energy(&self, s: &ActuatorState) -> f64 {
        let p = &self.params;
        0.5 * p.motor_inertia * (p.ratio * s.omega).powi(2)
    }

    /// Torque the actuator delivers at the reducer output while it drives the load
    /// (motoring: the mesh loses 1 − η of the motor's torque), N·m.
    pub fn joint_torque(&self, p_load: f64) -> f64 {
        let p = &self.params;
        p.ratio * p.efficiency * p.displacement * p_load
    }

    /// Torque the actuator withstands while the load back-drives it (the mesh friction
    /// helps: N·D_m·p_L/η), N·m.
    pub fn backdriven_torque(&self, p_load: f64) -> f64 {
        let p = &self.params;
        p.ratio * p.displacement * p_load / p.efficiency
    }

    /// Load pressure that holds `tau` at the joint at rest, where the regularised mesh
    /// friction vanishes: τ/(N·D_m) (Pa).
    pub fn holding_pressure(&self, tau: f64) -> f64 {
        let p = &self.params;
        tau / (p.ratio * p.displacement)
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

    /// Whether the motor has dry friction (a breakaway or a seal friction): without, every
    /// friction mode is the same and none is tracked ([`Friction::Regularised`]).
    pub fn has_dry_friction(&self) -> bool {
        self.params.stiction_torque > 0.0 || self.params.seal_friction > 0.0
    }

    /// The torque driving the motor at rest, D_m·p_L − τ_load/N (N·m at the shaft; the mesh
    /// friction and the viscous loss vanish at rest).
    pub fn drive_at_rest(&self, s: &ActuatorState, tau_load: f64) -> f64 {
        self.params.displacement * s.p_load() - tau_load / self.params.ratio
    }

    /// The breakaway level in state `s`, F_s + f_s·D_m·max(p_A + p_B, 0) (N·m at the shaft).
    pub fn breakaway(&self, s: &ActuatorState) -> f64 {
        let p = &self.params;
        p.stiction_torque + p.seal_friction * p.displacement * positive_part(s.p_a + s.p_b).0
    }

    /// The switching function of the friction mode in `i`: positive while the mode holds, its
    /// zero the instant it ends. Sliding: ω in the mode's direction (the motor stops);
    /// stuck: the breakaway level less |τ_d| (the drive breaks it loose). Regularised: 1.
    pub fn switching(&self, s: &ActuatorState, i: &ActuatorInput) -> f64 {
        match i.friction {
            Friction::Regularised => 1.0,
            Friction::Stick => self.breakaway(s) - self.drive_at_rest(s, i.tau_load).abs(),
            mode => mode.direction() * s.omega,
        }
    }

    /// The friction mode the motor enters in state `s` (Karnopp's rule): sliding in the
    /// direction of ω if it turns; at rest, stuck while |τ_d| is below breakaway, else
    /// sliding the way τ_d drives it. A motor without dry friction is always regularised.
    pub fn next_friction(&self, s: &ActuatorState, tau_load: f64) -> Friction {
        if !self.has_dry_friction() {
            return Friction::Regularised;
        }
        let drive = self.drive_at_rest(s, tau_load);
        if s.omega > 0.0 || (s.omega == 0.0 && drive > self.breakaway(s)) {
            Friction::Forward
        } else if s.omega < 0.0 || drive < -self.breakaway(s) {
            Friction::Backward
        } else {
            Friction::Stick
        }
    }

    /// The right-hand side.
    pub fn derivative(&self, s: &ActuatorState, i: &ActuatorInput) -> Derivative {
        let t = self.terms(s, i);
        self.derivative_from(s, i, &t)
    }

    /// The right-hand side and its analytic Jacobian.
    pub fn derivative_and_jacobian(
        &self,
        s: &ActuatorState,
        i: &ActuatorInput,
    ) -> (Derivative, Jacobian) {
        let p = &self.params;
        let t = self.terms(s, i);
        let d = self.derivative_from(s, i, &t);
        let c = 2.0 * p.bulk_modulus / p.volume;
        let n = p.ratio;
        let jm = p.motor_inertia * n;
        let dn = p.displacement * n;
        let ct = p.leakage;
        let j = Jacobian {
            d_state: [
                [-1.0 / p.spool_time_constant, 0.0, 0.0, 0.0, 0.0],
                [
                    c * t.da.0,
                    c * (t.da.1 - ct - t.d_relief + t.d_makeup[0]),
                    c * (ct + t.d_relief),
                    -c * dn,
                    0.0,
                ],
                [
                    -c * t.db.0,
                    c * (ct + t.d_relief),
                    c * (-t.db.1 - ct - t.d_relief + t.d_makeup[1]),
                    c * dn,
                    0.0,
                ],
                [
                    0.0,
                    (p.displacement - t.dtf_dpl - t.dtc_dp) / jm,
                    (-(p.displacement - t.dtf_dpl) - t.dtc_dp) / jm,
                    (-t.dtf_dw - t.dtc_dw - p.motor_viscous * n) / jm,
                    0.0,
                ],
                [0.0, 0.0, 0.0, 1.0, 0.0],
            ],
            d_command: [
                deadband_slope(i.command, p.deadband) / p.spool_time_constant,
                0.0,
                0.0,
                0.0,
                0.0,
            ],
            d_tau_load: [0.0, 0.0, 0.0, (-t.dtf_dtau - 1.0 / n) / jm, 0.0],
        };
        let mut j = j;
        if i.friction == Friction::Stick {
            j.d_state[3] = [0.0; NS];
            j.d_state[4] = [0.0; NS];
            j.d_tau_load[3] = 0.0;
        }
        (d, j)
    }
}

#[cfg(test)]
mod tests;
