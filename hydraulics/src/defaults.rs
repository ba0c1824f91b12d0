//! Default actuators of the five joints.
//!
//! J2 and J3 are the reference values of `docs/paper.md`. J1, J4 and J5 are
//! sized the same way: (1) holding capacity at ⅔ of the 21 MPa supply at least 1.5× the
//! joint's peak gravity (or, for J1, inertial) torque; (2) the rated flow gives 10 °/s
//! with margin under that load; (3) the trapped volume is that of the motor ports and
//! hoses of that size.
//!
//! | joint | N | D_m cm³/rev | capacity at 14 MPa N·m | Q_N L/min | V_t L | J_m kg·m² |
//! |---|---|---|---|---|---|---|
//! | J1 yaw | 100 | 32 | 6057 | 10 | 0.5 | 5e-4 |
//! | J2 | 100 | 32 | 6057 | 10 | 0.5 | 5e-4 |
//! | J3 | 80 | 12.5 | 1893 | 5 | 0.3 | 2e-4 |
//! | J4 roll | 60 | 4 | 454 | 2 | 0.2 | 1e-4 |
//! | J5 direct drive | 1 | 400 | 758 | 2 | 0.2 | 2e-2 |
//!
//! J1 carries no gravity; it gets the J2 actuator so that its oil stiffness at the
//! joint (2.9·10⁶ N·m/rad) matches its spring. J5 (peak gravity torque ≈ 13 N·m of the
//! drill assembly) is a direct-drive motor: without a reducer its oil stiffness is
//! 4βD²/V, so a 12.5 cm³/rev motor that would carry the torque gives only 111 N·m/rad
//! (13 N·m / 111 N·m/rad ≈ 0.12 rad of oil give while the servo catches up). It is sized for stiffness
//! instead: a 400 cm³/rev low-speed high-torque motor gives 1.1·10⁵ N·m/rad ≈ k5, and
//! 30× the torque it needs. Its leakage is that of a large motor, 1e-12 m³/(s·Pa).
use crate::actuator::ActuatorParams;
use std::f64::consts::PI;

const CM3_PER_REV: f64 = 1e-6 / (2.0 * PI);
const LPM: f64 = 1e-3 / 60.0;

/// The default supply and tank pressures (Pa).
pub const SUPPLY_PRESSURE: f64 = 21e6;
pub const TANK_PRESSURE: f64 = 0.3e6;
/// The cross-port relief valves' setting (load pressure, Pa): above what the supply can
/// drive (21 − 0.3 MPa), so they act only when the load overpowers a closed valve.
pub const RELIEF_PRESSURE: f64 = 24e6;

/// Default actuator parameters of joint `j` (1…5).
pub fn joint(j: usize) -> ActuatorParams {
    let (n, d_cc, q_lpm, v_l, jm, bm) = match j {
        1 | 2 => (100.0, 32.0, 10.0, 0.5, 5e-4, 0.01),
        3 => (80.0, 12.5, 5.0, 0.3, 2e-4, 0.005),
        4 => (60.0, 4.0, 2.0, 0.2, 1e-4, 0.002),
        _ => (1.0, 400.0, 2.0, 0.2, 0.02, 0.5),
    };
    ActuatorParams {
        spool_time_constant: 0.010,
        deadband: 0.015,
        rated_flow: q_lpm * LPM,
        rated_pressure_drop: 7e6,
        tank_pressure: TANK_PRESSURE,
        volume: v_l * 1e-3,
        bulk_modulus: 1.4e9,
        leakage: if j == 5 { 1e-12 } else { 5e-13 },
        displacement: d_cc * CM3_PER_REV,
        motor_inertia: jm,
        motor_viscous: bm,
        ratio: n,
        efficiency: 0.85,
        relief_pressure: RELIEF_PRESSURE,
        relief_override: 1e6,
        makeup_drop: 0.2e6,
        friction_velocity: 2e-3,
        coulomb_torque: 0.0,
        stiction_torque: 0.0,
        stribeck_velocity: STRIBECK_VELOCITY,
        stick_velocity: STICK_VELOCITY,
        seal_friction: 0.0,
        underlap: 0.0,
        regularization: 1e4,
    }
}

/// The Stribeck velocity of the motors and joint bearings (rad/s at the joint, 0.57 °/s):
/// below the paper line's joint rates (0.02–0.05 rad/s), so the breakaway peak shows at
/// starts, stops and reversals.
pub const STRIBECK_VELOCITY: f64 = 0.01;

/// The regularisation velocity of the dry friction (rad/s at the joint): a joint loaded just
/// below its breakaway creeps at about this rate instead of sticking.
pub const STICK_VELOCITY: f64 = 1e-4;

/// The realistic preset's motor friction, as pressure equivalents (Pa): the Coulomb friction
/// of a gear or axial-piston motor costs about 0.2 MPa of its pressure torque D_m·Δp and
/// its breakaway about 0.3 MPa (starting torques 1–3 % below running torque at 14 MPa,
/// the range makers of such motors state).
pub const MOTOR_COULOMB_PRESSURE: f64 = 0.2e6;
pub const MOTOR_BREAKAWAY_PRESSURE: f64 = 0.3e6;
/// The realistic preset's seal friction: 1 % of the pressure torque D_m·(p_A + p_B).
pub const SEAL_FRICTION: f64 = 0.01;
/// The realistic preset's spool underlap: 1 % of full opening at each land (a servo valve's
/// null leakage of a few per cent of rated flow).
pub const UNDERLAP: f64 = 0.01;

/// Joint `j`'s actuator with every effect of the realistic preset on: motor Coulomb,
/// breakaway and seal friction, and the valve's underlap.
pub fn realistic(j: usize) -> ActuatorParams {
    let p = joint(j);
    ActuatorParams {
        coulomb_torque: p.displacement * MOTOR_COULOMB_PRESSURE,
        stiction_torque: p.displacement * MOTOR_BREAKAWAY_PRESSURE,
        seal_friction: SEAL_FRICTION,
        underlap: UNDERLAP,
        ..p
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::actuator::Actuator;

    #[test]
    fn every_default_is_valid_and_has_the_documented_capacity() {
        let want = [6057.0, 6057.0, 1893.0, 454.0, 758.0];
        for j in 1..=5 {
            let a = Actuator::new(joint(j)).unwrap();
            let cap = a.joint_torque(SUPPLY_PRESSURE * 2.0 / 3.0);
            assert!((cap / want[j - 1] - 1.0).abs() < 0.01, "J{j}: {cap}");
        }
        let j5 = Actuator::new(joint(5)).unwrap();
        assert!(
            (j5.hydraulic_stiffness() / 0.111e6 - 1.0).abs() < 0.03,
            "{}",
            j5.hydraulic_stiffness()
        );
        assert!(
            (Actuator::new(joint(2)).unwrap().hydraulic_stiffness() / 2.9e6 - 1.0).abs() < 0.02
        );
        // J5's leakage is a large motor's
        for j in 1..=5 {
            let want = if j == 5 { 1e-12 } else { 5e-13 };
            assert_eq!(joint(j).leakage, want, "J{j}");
        }
    }

    /// The realistic preset's motor friction as documented: Coulomb D_m·0.2 MPa, breakaway
    /// D_m·0.3 MPa (J2: 1.02 and 1.53 N·m at the motor), seal friction 1 %, underlap 1 %; the
    /// rest is the paper's actuator.
    #[test]
    fn the_realistic_effects_are_the_documented_ones() {
        for j in 1..=5 {
            let (p, r) = (joint(j), realistic(j));
            assert!((r.coulomb_torque / (p.displacement * 0.2e6) - 1.0).abs() < 1e-15);
            assert!((r.stiction_torque / (p.displacement * 0.3e6) - 1.0).abs() < 1e-15);
            assert_eq!((r.seal_friction, r.underlap), (0.01, 0.01));
            let paper = ActuatorParams {
                coulomb_torque: p.coulomb_torque,
                stiction_torque: p.stiction_torque,
                seal_friction: p.seal_friction,
                underlap: p.underlap,
                ..r.clone()
            };
            assert_eq!(paper, p, "J{j}: only the four effects differ");
            Actuator::new(r).unwrap();
        }
        let j2 = realistic(2);
        assert!(
            (j2.coulomb_torque - 1.02).abs() < 5e-3,
            "{}",
            j2.coulomb_torque
        );
        assert!(
            (j2.stiction_torque - 1.53).abs() < 5e-3,
            "{}",
            j2.stiction_torque
        );
    }
}
